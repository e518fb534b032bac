#!/usr/bin/env python3
"""Per planner, map and method: the planning figures of lifelong results files, means over seeds.

Usage: scripts/planner_summary.py RESULTS.json...   (e.g. results/planners/lifelong_*.json)

Prints a Markdown table: runs, throughput (tasks/min), planning wall ms per call
(plan_time_s.mean), failed rounds (planner_failures / planner_calls: the rounds that went to the
emergency plan), windowed rounds (windowed_plans / planner_calls: plans valid for a bounded
window), the slowest round (plan_time_s.max) and the run's wall seconds.
"""
import json
import sys
from collections import OrderedDict


def main(paths):
    groups = OrderedDict()
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        for run in doc["runs"]:
            if run.get("status") != "ok":
                continue
            key = (run["planner"], run["map"], run["method"])
            groups.setdefault(key, []).append(run)
    print("| planner | map | method | runs | tasks/min | plan ms/call | failed rounds | "
          "windowed rounds | slowest round s | wall s/run |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (planner, map_name, method), runs in groups.items():
        n = len(runs)
        calls = sum(r["planner_calls"] for r in runs)
        failed = sum(r["planner_failures"] for r in runs)
        windowed = sum(r["windowed_plans"] for r in runs)
        print(f"| {planner} | {map_name} | {method} | {n} | "
              f"{sum(r['throughput_per_min'] for r in runs) / n:.2f} | "
              f"{1000 * sum(r['plan_time_s']['mean'] for r in runs) / n:.2f} | "
              f"{failed} of {calls} ({100 * failed / calls:.3f}%) | "
              f"{100 * windowed / calls:.1f}% | "
              f"{max(r['plan_time_s']['max'] for r in runs):.2f} | "
              f"{sum(r.get('wall_time_s', 0.0) for r in runs) / n:.0f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
