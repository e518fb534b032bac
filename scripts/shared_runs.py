#!/usr/bin/env python3
"""Which runs of a committed results file today's results reproduce.

    scripts/shared_runs.py OLD.json NEW.json [NEW2.json ...]

For the runs OLD shares with the NEW files (same map, density, robots, method, seed and task
file), prints how many there are, how many have the same throughput to 1e-9 tasks/min, and the
largest difference. Where a NEW file's settings differ from OLD's in anything but the extent (as
`m2m merge` and `--resume` decide), a line names the first such setting: a different `ticks` or
`tasks` makes the comparison meaningless, while a `planner` or `methods.X` difference may be only
a parameter the echo gained since OLD was written (identical runs then show that nothing else
changed). Exit 2 on a file that cannot be read.
"""
import json
import sys


def key(run):
    return (run["map"], run["density"], run["agents"], run["method"], run["seed"],
            run.get("task_file", ""))


# Config keys that only say how much of a sweep a file holds (results.cpp, differing_setting).
EXTENT = {"name", "output", "paper", "seeds", "sweep", "methods", "record", "distance_cache_mb"}


def differing_setting(a, b):
    for k in sorted(set(a) | set(b)):
        if k not in EXTENT and a.get(k) != b.get(k):
            return k
    for method, params in b.get("methods", {}).items():
        if method in a.get("methods", {}) and a["methods"][method] != params:
            return "methods." + method
    return ""


def read(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"{path}: cannot read a results file: {e}", file=sys.stderr)
        sys.exit(2)


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    old = read(argv[1])
    new = {}
    for path in argv[2:]:
        doc = read(path)
        differs = differing_setting(old.get("config", {}), doc.get("config", {}))
        if differs:
            print(f"note: {path}'s '{differs}' differs from {argv[1]}'s")
        for run in doc["runs"]:
            new[key(run)] = run
    shared = identical = 0
    largest = (0.0, None)
    for run in old["runs"]:
        k = key(run)
        if k not in new:
            continue
        shared += 1
        d = new[k]["throughput_per_min"] - run["throughput_per_min"]
        identical += abs(d) < 1e-9
        if abs(d) > abs(largest[0]):
            largest = (d, k)
    commit = old.get("generator", {}).get("git", "?")
    line = f"{argv[1]} ({commit}): {shared} shared runs, {identical} identical"
    if largest[1] is not None:
        m, rho, agents, method, seed, _ = largest[1]
        line += f", largest difference {largest[0]:+.3f} tasks/min ({m} {rho} M={agents} {method} seed {seed})"
    print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
