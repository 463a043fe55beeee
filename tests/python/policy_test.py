"""sumodrive.load_policy (experiments/python/sumodrive/policy.py): the shipped PPO expert as a
callable on single and batched observations, and bad checkpoints or shapes raising
sumodrive.ConfigError with the C++ message."""

import os
import unittest

import numpy as np

import sumodrive_testing as t  # noqa: F401  (skips without gymnasium)
import sumodrive


class Policy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.policy = sumodrive.load_policy(t.EXPERT)

    def test_acts_on_env_observations(self):
        b = self.policy.observation["bev"]  # the checkpoint's BEV geometry
        env = sumodrive.make(t.SMOKE, bev={"size": b["width"], "pixels_per_meter": b["pixels_per_meter"]}, **t.LIGHT)
        obs, _ = env.reset(seed=0)
        a = self.policy(obs)
        self.assertEqual(a.shape, (2,))
        self.assertEqual(a.dtype, np.float32)
        self.assertTrue(np.all(np.abs(a) <= 1))
        for _ in range(5):
            obs, *_ = env.step(a)
            a = self.policy(obs)
        batch = {k: np.stack([v, v]) for k, v in obs.items()}
        np.testing.assert_allclose(self.policy(batch), np.stack([a, a]), atol=1e-6)
        blank = {"bev": np.zeros_like(obs["bev"]), "measurements": np.zeros_like(obs["measurements"])}
        self.assertFalse(np.allclose(self.policy(blank), a))  # the action depends on the observation
        env.close()

    def test_meta_records_the_observation(self):
        self.assertIn("sources", self.policy.observation)

    def test_bad_checkpoints_and_shapes_raise(self):
        with self.assertRaisesRegex(sumodrive.ConfigError, "no_such.pt.*no such file"):
            sumodrive.load_policy("/nonexistent/no_such.pt")
        junk = os.path.join(t.temp_dir(), "junk.pt")
        with open(junk, "wb") as f:
            f.write(b"not a checkpoint")
        with self.assertRaisesRegex(sumodrive.ConfigError, "junk.pt"):
            sumodrive.load_policy(junk)
        with self.assertRaisesRegex(sumodrive.ConfigError, "trained for 15x96x96"):
            self.policy({"bev": np.zeros((15, 64, 64), np.uint8), "measurements": np.zeros(6, np.float32)})


if __name__ == "__main__":
    t.main()
