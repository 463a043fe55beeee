"""experiments/python/sumodrive/config.py: config names and keyword overrides as the C++
reader takes them (no simulator is started)."""

import json
import os
import unittest

import sumodrive_testing as t  # noqa: F401  (skips without gymnasium)
from sumodrive.config import overrides_yaml, resolve_config


class Config(unittest.TestCase):
    def test_a_shipped_name_resolves_to_its_file(self):
        self.assertTrue(resolve_config("demo").endswith(os.path.join("experiments", "configs", "demo.yaml")))
        self.assertTrue(os.path.isfile(resolve_config("smoke")))
        self.assertEqual(resolve_config(t.SMOKE), os.path.abspath(t.SMOKE))
        self.assertTrue(resolve_config("no_such_config").endswith("no_such_config"))

    def test_overrides_nest_by_double_underscore_and_merge_dicts(self):
        y = json.loads(overrides_yaml({"traffic__vehicles": 3, "traffic": {"pedestrians": 4}, "dt": 0.05}))
        self.assertEqual(y, {"traffic": {"vehicles": 3, "pedestrians": 4}, "dt": 0.05})
        self.assertEqual(overrides_yaml({}), "")


if __name__ == "__main__":
    t.main()
