"""Config names and keyword overrides, as the C++ config reader takes them."""

import json
import os

from sumodrive import _core


def resolve_config(config):
    """A config path, or the name of a shipped one ("demo" -> experiments/configs/demo.yaml)."""
    config = os.fspath(config)
    if os.path.exists(config):
        return os.path.abspath(config)
    shipped = _core.data_path(os.path.join("experiments", "configs", config + ".yaml"))
    if os.sep not in config and not config.endswith((".yaml", ".yml")) and os.path.exists(shipped):
        return shipped
    return os.path.abspath(config)  # the C++ reader names the missing file


def _nest(overrides):
    """Keyword overrides as one nested mapping: `traffic__vehicles=10` and `traffic={"vehicles": 10}`."""
    out = {}
    for key, value in overrides.items():
        node = out
        parts = key.split("__")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        if isinstance(value, dict) and isinstance(node.get(parts[-1]), dict):
            node[parts[-1]].update(value)
        else:
            node[parts[-1]] = value
    return out


def overrides_yaml(overrides):
    """The overrides as YAML (JSON is YAML) for the C++ reader; "" when there are none."""
    return json.dumps(_nest(overrides)) if overrides else ""
