"""sumodrive.make_vec (experiments/python/sumodrive/vector.py) with 4 worker processes: the
batched spaces and the vector env checks, views of the workers' slots, next-step and
same-step autoreset, per-env seeds (two runs equal), a killed worker restarted with its
episode reported truncated; with cameras on (the images those of make's env); the step's
events and the episode's scores in the vector info, equal to make's for the same episode."""

import os
import signal
import unittest

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.utils.env_checker import data_equivalence

import sumodrive_testing as t  # noqa: F401  (skips without gymnasium)
import sumodrive

SHORT = dict(t.LIGHT, bev={"size": 64, "pixels_per_meter": 1.7})


def check_vector_env(test, env, steps=3):
    """Gymnasium's vector API as checked here: spaces hold what reset/step return, the same
    seed gives the same reset, per-step arrays of N, and each info key with a bool mask of N."""
    n = env.num_envs
    obs, info = env.reset(seed=5)
    test.assertTrue(env.observation_space.contains(obs))
    again, _ = env.reset(seed=5)
    test.assertTrue(data_equivalence({k: v.copy() for k, v in obs.items()}, again))
    for _ in range(steps):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        test.assertTrue(env.observation_space.contains(obs))
        for a, dtype in ((rew, np.float64), (term, np.bool_), (trunc, np.bool_)):
            test.assertEqual((a.shape, a.dtype), ((n,), dtype))
        for key in (k for k in info if not k.startswith("_")):
            test.assertEqual(len(info[key]), n, key)
            test.assertEqual((info["_" + key].shape, info["_" + key].dtype), ((n,), np.bool_), key)


def run(env, steps, seed):
    """Steps with a fixed action sequence; the rewards, dones and measurement sums."""
    obs, _ = env.reset(seed=seed)
    trace = [obs["measurements"].copy()]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        obs, r, term, trunc, _ = env.step(rng.uniform(-1, 1, (env.num_envs, 2)).astype(np.float32))
        trace += [r.copy(), term.copy(), trunc.copy(), obs["measurements"].copy(), obs["bev"].sum((1, 2, 3))]
    return trace


class Vector(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.env = sumodrive.make_vec(t.SMOKE, 4, **SHORT)

    @classmethod
    def tearDownClass(cls):
        cls.env.close()

    def test_spaces_and_gymnasium_checks(self):
        env = self.env
        self.assertIsInstance(env, VectorEnv)
        self.assertEqual(env.metadata["autoreset_mode"], AutoresetMode.NEXT_STEP)
        self.assertEqual(env.observation_space["bev"].shape, (4, 15, 64, 64))
        self.assertEqual(env.action_space.shape, (4, 2))
        obs, info = env.reset(seed=0)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertTrue(env.single_observation_space.contains({k: v[2] for k, v in obs.items()}))
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(rew.shape, (4,))
        self.assertEqual(term.dtype, np.bool_)
        self.assertEqual(info["route_completion"].shape, (4,))
        self.assertTrue(info["_route_completion"].all())
        self.assertEqual(info["events"].dtype, object)
        self.assertEqual(info["affected_by_red_light"].dtype, np.bool_)
        check_vector_env(self, env)

    def test_batched_observations_are_views_of_the_worker_slots(self):
        obs, _ = self.env.reset(seed=1)
        self.assertIs(obs["bev"].base, self.env._core)
        self.assertFalse(obs["bev"].flags.c_contiguous)  # strided over the slots, not gathered
        ptr = obs["bev"].__array_interface__["data"][0]
        obs2, *_ = self.env.step(np.zeros((4, 2), np.float32))
        self.assertEqual(obs2["bev"].__array_interface__["data"][0], ptr)
        self.assertTrue(np.array_equal(obs["measurements"], obs2["measurements"]))  # the same memory
        self.assertFalse(np.array_equal(obs2["bev"][0], obs2["bev"][1]))  # different envs

    def test_two_runs_with_the_same_seeds_are_equal(self):
        a = run(self.env, 30, seed=7)
        b = run(self.env, 30, seed=7)
        self.assertTrue(data_equivalence(a, b))
        c = run(self.env, 30, seed=8)
        self.assertFalse(data_equivalence(a, c))

    def test_next_step_autoreset(self):
        env = self.env
        env.reset(seed=2)
        off_road = np.tile(np.array([[1.0, 1.0]], np.float32), (4, 1))
        ended = None
        for _ in range(300):  # full throttle, full left: off the route (deviation) within seconds
            obs, rew, term, trunc, info = env.step(off_road)
            if (term | trunc).any():
                ended = np.flatnonzero(term | trunc)
                break
        self.assertIsNotNone(ended, "no episode ended")
        obs, rew, term, trunc, info = env.step(off_road)
        for i in ended:
            self.assertEqual(rew[i], 0.0)
            self.assertFalse(term[i] or trunc[i])
            self.assertEqual(info["tick"][i], 0)  # a fresh episode

    def test_a_killed_worker_is_restarted_and_its_episode_truncated(self):
        env = self.env
        env.reset(seed=3)
        before = env.restarts
        os.kill(env.worker_pid(1), signal.SIGKILL)
        obs, rew, term, trunc, info = env.step(np.zeros((4, 2), np.float32))
        self.assertTrue(trunc[1])
        self.assertTrue(info["worker_restarted"][1])
        self.assertIn("restarted", info["restart_reason"][1])
        self.assertEqual(env.restarts, before + 1)
        self.assertTrue(env.observation_space.contains(obs))
        obs, rew, term, trunc, info = env.step(np.zeros((4, 2), np.float32))
        self.assertFalse(trunc[1])
        self.assertGreater(int(obs["bev"][1].sum()), 0)  # the restarted worker's slot is mapped again

    def test_bad_actions_raise(self):
        self.env.reset(seed=0)
        with self.assertRaisesRegex(sumodrive.ConfigError, r"\(4, 2\)"):
            self.env.step(np.zeros((3, 2), np.float32))
        with self.assertRaisesRegex(sumodrive.ConfigError, "NaN"):
            self.env.step(np.full((4, 2), np.nan, np.float32))


OFF_ROAD = np.array([1.0, 1.0], np.float32)  # full throttle, full left: off the route within seconds


class Cameras(unittest.TestCase):
    def test_cameras_are_batched_views_equal_to_makes(self):
        cams = {"enabled": True, "detail": "low"}
        env = sumodrive.make_vec(t.SMOKE, 2, cameras=cams, **SHORT)
        self.assertEqual(env.single_observation_space["cameras"].shape, (3, 160, 320, 3))
        self.assertEqual(env.observation_space["cameras"].shape, (2, 3, 160, 320, 3))
        check_vector_env(self, env)
        obs, _ = env.reset(seed=[6, 7], options={"route": [1, 0]})
        self.assertIs(obs["cameras"].base, env._core)
        self.assertGreater(int(obs["cameras"][1].max()), 0)
        vec_cams = obs["cameras"][0].copy()
        obs, *_ = env.step(np.zeros((2, 2), np.float32))
        self.assertFalse(np.array_equal(obs["cameras"][0], obs["cameras"][1]))  # different routes
        env.close()
        single = sumodrive.make(t.SMOKE, cameras=cams, **SHORT)
        one, _ = single.reset(seed=6, options={"route": 1})
        self.assertTrue(np.array_equal(one["cameras"], vec_cams))
        single.close()


def off_road_episode(env, seed, route):
    """Drives env 0 off the road until its episode ends: per step its events, and the last info."""
    obs, info = env.reset(seed=[seed] * env.num_envs, options={"route": [route] * env.num_envs})
    events = []
    for _ in range(300):
        obs, rew, term, trunc, info = env.step(np.tile(OFF_ROAD, (env.num_envs, 1)))
        events.append(info["events"][0])
        if term[0] or trunc[0]:
            return events, info
    raise AssertionError("the off-road episode did not end")


class Events(unittest.TestCase):
    def test_an_episodes_events_and_scores_are_in_the_vector_info_as_in_makes(self):
        env = sumodrive.make_vec(t.SMOKE, 2, **SHORT)
        events, info = off_road_episode(env, seed=11, route=0)
        env.close()
        flat = [e for step in events for e in step]
        self.assertIn("outside_lanes", [e["type"] for e in flat])  # an infraction on the way
        for e in flat:
            self.assertLessEqual(e["t"], len(events) * env.dt + 1e-9)
            self.assertTrue(np.isfinite([e["x"], e["y"], e["ego_speed"]]).all())
        self.assertTrue(info["_driving_score"][0])
        self.assertAlmostEqual(info["driving_score"][0], info["route_completion"][0] * info["infraction_score"][0], 5)
        self.assertNotEqual(info["end"][0], "none")

        single = sumodrive.make(t.SMOKE, **SHORT)
        single.reset(seed=11, options={"route": 0})
        for step_events in events:
            _, _, term, trunc, one = single.step(OFF_ROAD)
            self.assertEqual(step_events, one["events"])
        self.assertTrue(term or trunc)
        self.assertAlmostEqual(float(info["driving_score"][0]), one["driving_score"], places=6)
        self.assertAlmostEqual(float(info["infraction_score"][0]), one["infraction_score"], places=6)
        single.close()

    def test_same_step_autoreset_gives_the_final_info(self):
        env = sumodrive.make_vec(t.SMOKE, 2, autoreset_mode=AutoresetMode.SAME_STEP, **SHORT)
        _, info = off_road_episode(env, seed=11, route=0)
        env.close()
        self.assertTrue(info["_final_info"][0])
        final = info["final_info"]
        self.assertTrue(final["_driving_score"][0])
        self.assertEqual(final["end"][0], "deviation")
        self.assertIn("route_deviation", [e["type"] for e in final["events"][0]])  # the ending's event
        self.assertEqual(info["tick"][0], 0)  # the top level is the next episode's
        self.assertEqual(info["events"][0], [])


class SameStep(unittest.TestCase):
    def test_same_step_autoreset_gives_the_final_obs(self):
        env = sumodrive.make_vec(t.SMOKE, 2, autoreset_mode=AutoresetMode.SAME_STEP, **SHORT)
        self.assertEqual(env.metadata["autoreset_mode"], AutoresetMode.SAME_STEP)
        env.reset(seed=4)
        off_road = np.tile(np.array([[1.0, 1.0]], np.float32), (2, 1))
        for _ in range(300):
            obs, rew, term, trunc, info = env.step(off_road)
            done = term | trunc
            if done.any():
                break
        self.assertTrue(done.any())
        i = int(np.flatnonzero(done)[0])
        self.assertTrue(info["_final_obs"][i])
        self.assertEqual(info["final_obs"][i]["bev"].shape, (15, 64, 64))
        self.assertFalse(np.array_equal(info["final_obs"][i]["bev"], obs["bev"][i]))  # obs: the next episode's
        env.close()


if __name__ == "__main__":
    t.main()
