"""Collection rules for ``pytest --doctest-modules ilrl tests``: the doctests of a module that needs an
optional extra are skipped when the extra is not installed (its tests skip themselves)."""

import importlib.util

collect_ignore = [] if importlib.util.find_spec("highway_env") else ["ilrl/envs/highway.py"]
