"""sumodrive.make (experiments/python/sumodrive/env.py): spaces, reset/step, info, render, the
expert, Gymnasium's env checker on the demo config (with and without cameras) and on a
config with predicted sources, and bad inputs raising sumodrive.ConfigError."""

import gc

import numpy as np
from gymnasium.utils.env_checker import check_env

import sumodrive_testing as t  # noqa: F401  (skips without gymnasium)
import sumodrive
import unittest


class Env(unittest.TestCase):
    def test_spaces_follow_the_config(self):
        env = sumodrive.make(t.SMOKE, **t.LIGHT)
        bev = env.observation_space["bev"]
        self.assertEqual(bev.shape, (15, 192, 192))
        self.assertEqual(bev.dtype, np.uint8)
        self.assertEqual(env.observation_space["measurements"].shape, (6,))
        self.assertNotIn("cameras", env.observation_space.spaces)
        self.assertEqual(env.action_space.shape, (2,))
        self.assertEqual(env.action_space.dtype, np.float32)
        env.close()
        env = sumodrive.make(t.SMOKE, observation={"stop_zone": "measurement_binary"}, bev={"size": 64}, **t.LIGHT)
        self.assertEqual(env.observation_space["bev"].shape, (11, 64, 64))
        self.assertEqual(env.observation_space["measurements"].shape, (7,))
        env.close()

    def test_steps_until_an_end_with_scores_in_info(self):
        env = sumodrive.make(t.SMOKE, termination="leaderboard", **t.LIGHT)
        obs, info = env.reset(seed=3, options={"route": "town01_test_00"})
        self.assertEqual(info["route"], "town01_test_00")
        self.assertTrue(env.observation_space.contains(obs))
        self.assertGreater(int(obs["bev"][0].sum()), 0)  # the road plane has road on it
        first_rc = None
        for _ in range(3000):
            obs, reward, terminated, truncated, info = env.step(env.expert_action())
            first_rc = info["route_completion"] if first_rc is None else first_rc
            self.assertIsInstance(reward, float)
            for e in info["events"]:
                self.assertIn("type", e)
                self.assertIn("actor", e)
            if terminated or truncated:
                break
        self.assertTrue(terminated or truncated)
        self.assertGreater(info["route_completion"], first_rc)
        for k in ("driving_score", "infraction_score", "infractions"):
            self.assertIn(k, info)
        self.assertAlmostEqual(info["driving_score"], env.score()["driving_score"])
        self.assertGreater(env.ego_speed, -1)
        env.close()

    def test_render_is_the_colour_bev(self):
        env = sumodrive.make(t.SMOKE, render_mode="rgb_array", **t.LIGHT)
        env.reset(seed=0)
        img = env.render()
        self.assertEqual(img.shape, (192, 192, 3))
        self.assertEqual(img.dtype, np.uint8)
        self.assertGreater(len(np.unique(img.reshape(-1, 3), axis=0)), 2)
        env.close()

    def test_check_env_demo(self):
        env = sumodrive.make(t.DEMO, **t.LIGHT)
        check_env(env.unwrapped, skip_render_check=True)
        env.close()

    def test_check_env_demo_with_cameras(self):
        env = sumodrive.make(t.DEMO, render_mode="rgb_array",
                             cameras={"enabled": True, "detail": "low"}, **t.LIGHT)
        self.assertEqual(env.observation_space["cameras"].shape, (3, 160, 320, 3))
        check_env(env.unwrapped)
        obs, _ = env.reset(seed=1)
        self.assertGreater(int(obs["cameras"].max()), 0)
        self.assertEqual(env.render().shape[0], 192)
        env.close()

    def test_check_env_predicted_sources(self):
        env = sumodrive.make(t.DEMO, observation={"route": "heatmap"}, **t.LIGHT)
        check_env(env.unwrapped, skip_render_check=True)
        env.close()

    def test_check_env_learned_predictors(self):
        # The shipped BEV model (road, lane) and stop classifier on the low-detail cameras.
        observation = {"road": "predicted", "lane": "predicted", "stop_zone": "predicted_binary",
                       "models": {"bev": t.model("bev_static.pt"), "stop": t.model("stop.pt")}}
        env = sumodrive.make(t.DEMO, cameras={"enabled": True, "detail": "low"}, observation=observation, **t.LIGHT)
        self.assertEqual(env.observation_space["bev"].shape, (15, 192, 192))
        check_env(env.unwrapped, skip_render_check=True)
        obs, _ = env.reset(seed=2, options={"route": 0})
        for _ in range(5):
            obs, *_ = env.step(env.expert_action())
        self.assertGreater(int(obs["bev"][0].sum()), 0)  # the predicted road plane shows road
        env.close()

    def test_bad_inputs_raise_config_error_with_the_cpp_message(self):
        with self.assertRaisesRegex(sumodrive.ConfigError, "trafic"):
            sumodrive.make(t.SMOKE, trafic={"vehicles": 3})
        with self.assertRaisesRegex(sumodrive.ConfigError, "vehicles"):
            sumodrive.make(t.SMOKE, traffic={"vehicles": "many"})
        with self.assertRaisesRegex(sumodrive.ConfigError, "nope.yaml"):
            sumodrive.make("/nonexistent/nope.yaml")
        env = sumodrive.make(t.SMOKE, **t.LIGHT)
        with self.assertRaisesRegex(sumodrive.ConfigError, "before reset"):
            env.step(np.zeros(2, np.float32))
        env.reset(seed=0)
        with self.assertRaisesRegex(sumodrive.ConfigError, r"shape \(2,\).*\(3\)"):
            env.step(np.zeros(3, np.float32))
        with self.assertRaisesRegex(sumodrive.ConfigError, "NaN"):
            env.step(np.array([np.nan, 0.0]))
        with self.assertRaisesRegex(sumodrive.ConfigError, "town01_test_01"):
            env.reset(seed=0, options={"route": "no_such_route"})
        env.step(np.zeros(2, np.float32))  # still usable after the errors
        env.close()

    def tearDown(self):
        gc.collect()  # the env (its libsumo) is gone before the next test makes one


if __name__ == "__main__":
    t.main()
