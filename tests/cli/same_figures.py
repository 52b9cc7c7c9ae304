"""Whether two JSON reports hold the same figures, timings and run facts apart: exit 0 if so,
else 1 naming the top-level keys that differ. The joined report of a sharded run is compared
with one unsharded run's this way (evaluate, pseudogt and reconstruct --batch).

Usage: same_figures.py A.json B.json
"""
import json
import sys

# Keys of how a run ran, not of what it found.
RUN_FACTS = {"this_run", "seconds", "seconds_per_item", "wall_seconds",
             "seconds_per_computed_item", "items_per_second", "threads"}


def figures(value):
    if isinstance(value, dict):
        return {k: figures(v) for k, v in value.items() if k not in RUN_FACTS}
    return [figures(v) for v in value] if isinstance(value, list) else value


a, b = (figures(json.load(open(path))) for path in sys.argv[1:3])
if a != b:
    keys = [k for k in set(a) | set(b) if a.get(k) != b.get(k)]
    sys.exit(f"{sys.argv[1]} and {sys.argv[2]} differ in {sorted(keys)}")
