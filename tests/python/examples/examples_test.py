"""The examples of experiments/python/examples/ run as a user runs them: random_agent.py,
inspect_episode.py (its two PNGs) and ppo_torch.py (a few updates on make_vec, < 60 s)."""

import os
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import sumodrive_testing as t  # noqa: E402  (skips without gymnasium)

EXAMPLES = os.path.join(t.SOURCE_DIR, "experiments", "python", "examples")


def run(script, *args, timeout=120):
    start = time.monotonic()
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], capture_output=True, text=True,
                       timeout=timeout)
    return p, time.monotonic() - start


class Examples(unittest.TestCase):
    def test_random_agent(self):
        p, _ = run("random_agent.py", "--config", t.SMOKE, "--steps", "100")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertRegex(p.stdout, r"route town01_test_0[01]: \d+ steps, return -?\d")

    def test_inspect_episode_writes_its_plots(self):
        out = t.temp_dir()
        p, _ = run("inspect_episode.py", "--config", t.SMOKE, "--out", out, "--max-steps", "150")
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ("bev_planes.png", "speed_events.png"):
            path = os.path.join(out, name)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(path), 2000)
        self.assertRegex(p.stdout, r"150 steps, mean speed [1-9]")  # the autopilot drove

    def test_ppo_torch_runs_a_few_updates_in_under_a_minute(self):
        p, seconds = run("ppo_torch.py", "--config", t.SMOKE, "--envs", "4", "--updates", "3", timeout=90)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout.count("update "), 3, p.stdout)
        self.assertLess(seconds, 60)


if __name__ == "__main__":
    t.main()
