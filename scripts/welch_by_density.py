#!/usr/bin/python3
"""Change of each method's throughput between two fill densities, with Welch's 95% interval.

Usage: /usr/bin/python3 scripts/welch_by_density.py RESULTS.json LOW HIGH [--metric KEY]

Runs at different densities are different instances (their seeds draw other inventories), so the
change is unpaired: mean(HIGH) - mean(LOW) with Welch's t interval (Welch-Satterthwaite degrees of
freedom). Groups by map, robots, planner and method. Needs python3-scipy
(scripts/setup.sh --plots).
"""
import argparse
import json
import statistics

from scipy import stats


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results")
    parser.add_argument("low", type=float)
    parser.add_argument("high", type=float)
    parser.add_argument("--metric", default="throughput_per_min")
    args = parser.parse_args()
    metric, low, high = args.metric, args.low, args.high
    with open(args.results) as f:
        doc = json.load(f)
    groups = {}
    for r in doc["runs"]:
        if r.get("status") == "ok":
            key = (r["map"], r["agents"], r["planner"], r["method"])
            groups.setdefault(key, {}).setdefault(r["density"], []).append(r[metric])
    print(f"| map | robots | planner | method | {low:g} | {high:g} | change | Welch 95% CI |")
    print("|---|---|---|---|---|---|---|---|")
    for (map_name, agents, planner, method), by in sorted(groups.items()):
        a, b = by.get(low, []), by.get(high, [])
        if len(a) < 2 or len(b) < 2:
            continue
        va, vb = statistics.variance(a) / len(a), statistics.variance(b) / len(b)
        diff = statistics.fmean(b) - statistics.fmean(a)
        df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
        h = stats.t.ppf(0.975, df) * (va + vb) ** 0.5
        print(f"| {map_name.rsplit('/', 1)[-1]} | {agents} | {planner} | {method} | "
              f"{statistics.fmean(a):.2f} | {statistics.fmean(b):.2f} | {diff:+.2f} "
              f"({100 * diff / statistics.fmean(a):+.1f}%) | [{diff - h:.2f}, {diff + h:.2f}] |")


if __name__ == "__main__":
    main()
