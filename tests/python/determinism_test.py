"""sumodrive/determinism.py and the zero-copy rule: the same seed and route give the same
observations, rewards and events through the Python API as straight from the C++ DrivingEnv
(equal hashes), and observations are views of the env's buffers unless copy=True."""

import gc
import unittest

import numpy as np

import sumodrive_testing as t  # noqa: F401  (skips without gymnasium)
import sumodrive
from sumodrive import _core
from sumodrive.config import overrides_yaml
from sumodrive.determinism import episode_hash

STEPS = 150


def actions():
    rng = np.random.default_rng(5)  # seeded: both sides get the same sequence
    a = rng.uniform(-0.3, 1.0, (STEPS, 2))
    a[:, 1] *= 0.2
    return a


class Determinism(unittest.TestCase):
    def test_python_episode_equals_the_cpp_reference(self):
        env = sumodrive.make(t.SMOKE, **t.LIGHT)
        py = episode_hash(env, "town01_test_01", 11, actions())
        py_again = episode_hash(env, "town01_test_01", 11, actions())
        other_route = episode_hash(env, "town01_test_00", 11, actions())
        env.close()
        del env
        gc.collect()  # libsumo: one simulation per process
        cpp = _core.reference_episode_hash(t.SMOKE, overrides_yaml(t.LIGHT), "training", 1, 11, actions())
        self.assertEqual(py["steps"], cpp["steps"])
        self.assertEqual(py["hash"], cpp["hash"])
        self.assertEqual(py["hash"], py_again["hash"])
        self.assertGreater(py["steps"], 20)
        self.assertNotEqual(py["hash"], other_route["hash"])  # the hash sees the episode

    def test_observations_are_views_of_the_env_buffers(self):
        env = sumodrive.make(t.SMOKE, **t.LIGHT)
        obs, _ = env.reset(seed=0)
        core = env.unwrapped._core
        self.assertIs(obs["bev"].base, core)
        self.assertIs(obs["measurements"].base, core)
        self.assertFalse(obs["bev"].flags.owndata)
        ptr = obs["bev"].__array_interface__["data"][0]
        before = obs["measurements"].copy()
        obs2, *_ = env.step(np.array([1.0, 0.0], np.float32))
        for _ in range(10):
            obs2, *_ = env.step(np.array([1.0, 0.0], np.float32))
        self.assertEqual(obs2["bev"].__array_interface__["data"][0], ptr)  # the same buffer every step
        self.assertFalse(np.array_equal(obs["measurements"], before))  # the old view shows the new state
        env.close()
        del env, obs, obs2, core
        gc.collect()
        env = sumodrive.make(t.SMOKE, copy=True, **t.LIGHT)
        obs, _ = env.reset(seed=0)
        self.assertTrue(obs["bev"].flags.owndata)
        kept = obs["measurements"].copy()
        obs2, *_ = env.step(np.array([1.0, 0.0], np.float32))
        self.assertNotEqual(obs2["bev"].__array_interface__["data"][0], obs["bev"].__array_interface__["data"][0])
        np.testing.assert_array_equal(obs["measurements"], kept)  # a copy does not change
        env.close()


if __name__ == "__main__":
    t.main()
