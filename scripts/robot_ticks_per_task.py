#!/usr/bin/env python3
"""Splits each condition's robot-ticks per completed task by the utilization shares.

Usage: scripts/robot_ticks_per_task.py RESULTS.json...   (markdown table on stdout)

robot-ticks per task = robots x ticks / tasks completed; times a utilization share
(moving loaded, moving empty, waiting while busy, idle: docs/RESULTS_SCHEMA.md) it gives how many
robot-ticks of each kind one completed task costs. Means over the seeds of a condition
(map, density, robots, planner, method); runs without the utilization metrics are skipped.
docs/FINDINGS.md reads the beta and LNS ablations with it.
"""
import collections
import json
import statistics
import sys


def main(paths):
    groups = collections.defaultdict(list)
    for path in paths:
        with open(path) as f:
            for run in json.load(f)["runs"]:
                if run.get("status") == "ok" and "utilization" in run and run["tasks_completed"]:
                    key = (run["map"], run["density"], run["agents"], run["planner"], run["method"])
                    groups[key].append(run)
    print("| map | density | method | seeds | tasks/min | robot-ticks per task | loaded | empty "
          "| waiting | idle | release -> pickup | pickup -> drop | reassignments per task |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key in sorted(groups):
        runs = groups[key]

        def mean(f):
            return statistics.mean(f(r) for r in runs)

        def per_task(r):
            return r["agents"] * r["ticks"] / r["tasks_completed"]

        def share(name):
            return mean(lambda r: r["utilization"][name] * per_task(r))

        print(f"| {key[0]} | {key[1] * 100:g}% | {key[4]} | {len(runs)} "
              f"| {mean(lambda r: r['throughput_per_min']):.2f} | {mean(per_task):.2f} "
              f"| {share('moving_loaded'):.2f} | {share('moving_empty'):.2f} "
              f"| {share('waiting_busy'):.2f} | {share('idle'):.2f} "
              f"| {mean(lambda r: r['release_to_pickup_ticks']['mean']):.1f} "
              f"| {mean(lambda r: r['pickup_to_drop_ticks']['mean']):.1f} "
              f"| {mean(lambda r: r['reassignments_per_task']):.2f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
