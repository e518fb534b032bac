#!/usr/bin/python3
"""Throughput, simulation speed and allocation time against fleet size: one row of panels per
(map, planner), one line per method.

Usage: /usr/bin/python3 scripts/plot_scale.py RESULTS.json [RESULTS.json ...] OUT.png

Reads every run of the given results files (schema m2m.results.v1) and draws, for each (map,
planner, density), three panels against the number of robots: throughput (tasks per simulated
minute, mean and 95% t-interval over the seeds), ticks per second of wall time and the mean
allocation time per call (both log scale, means over the seeds). Needs Debian's
python3-matplotlib and python3-scipy (scripts/setup.sh --plots). Prints the table it plots.
"""
import json
import math
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter, ScalarFormatter  # noqa: E402
from scipy import stats  # noqa: E402

COLOURS = {"nearest": "tab:blue", "central": "tab:green", "m2m": "tab:red", "m2m-wsku": "tab:purple",
           "lns-pbs": "tab:orange"}
STYLES = ["-", "--", ":", "-."]


def half_width(values):
    n = len(values)
    if n < 2:
        return 0.0
    return stats.t.ppf(0.975, n - 1) * statistics.stdev(values) / math.sqrt(n)


def load(paths):
    """(map, planner, density) -> method -> agents -> [(throughput, ticks/s, alloc ms)]"""
    points = {}
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        if doc.get("schema") != "m2m.results.v1":
            sys.exit(f"{path}: not an m2m results file")
        for r in doc["runs"]:
            if r.get("status") != "ok":
                continue
            speed = r["ticks"] / r["wall_time_s"] if r.get("wall_time_s") else float("nan")
            alloc = r.get("alloc_time_s", {}).get("mean")
            alloc_ms = alloc * 1e3 if alloc is not None else float("nan")
            panel = (r["map"].rsplit("/", 1)[-1].removesuffix(".map"), r["planner"], r["density"])
            points.setdefault(panel, {}).setdefault(r["method"], {}).setdefault(
                r["agents"], []).append((r["throughput_per_min"], speed, alloc_ms))
    return points


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    *inputs, out = sys.argv[1:]
    points = load(inputs)
    panels = sorted(points)
    fig, axes = plt.subplots(len(panels), 3, figsize=(15, 4.2 * len(panels)), squeeze=False)
    print("map planner density method agents seeds throughput_per_min ci95 ticks_per_s alloc_ms")
    for row, panel in enumerate(panels):
        ax_t, ax_s, ax_a = axes[row]
        seen = {}  # base method -> its variants drawn so far: colour by method, style by variant
        for method, by_agents in sorted(points[panel].items()):
            base = method.split("@", 1)[0]
            style = STYLES[seen.get(base, 0) % len(STYLES)]
            seen[base] = seen.get(base, 0) + 1
            agents = sorted(by_agents)
            thr, ci, spd, alloc = [], [], [], []
            for a in agents:
                runs = by_agents[a]
                thr.append(statistics.fmean(p[0] for p in runs))
                ci.append(half_width([p[0] for p in runs]))
                spd.append(statistics.fmean(p[1] for p in runs))
                alloc.append(statistics.fmean(p[2] for p in runs))
                print(f"{panel[0]} {panel[1]} {panel[2]} {method} {a} {len(runs)} {thr[-1]:.2f} "
                      f"{ci[-1]:.2f} {spd[-1]:.2f} {alloc[-1]:.3f}")
            kw = dict(color=COLOURS.get(base, "grey"), linestyle=style, marker="o", label=method)
            ax_t.errorbar(agents, thr, yerr=ci, capsize=3, **kw)
            ax_s.plot(agents, spd, **kw)
            ax_a.plot(agents, alloc, **kw)
        title = f"{panel[0]}, {panel[1]}, fill {panel[2]:g}"
        fleet = sorted({a for by_agents in points[panel].values() for a in by_agents})
        for ax, ylabel in ((ax_t, "throughput (tasks / simulated min)"), (ax_s, "ticks / s (wall)"),
                           (ax_a, "allocation, ms a call (mean)")):
            ax.set_title(title, fontsize="medium")
            ax.set_xlabel("robots")
            ax.set_ylabel(ylabel)
            ax.set_xscale("log")
            ax.set_xticks(fleet)  # the fleet sizes run, as plain numbers
            ax.xaxis.set_major_formatter(ScalarFormatter())
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.grid(True, alpha=0.3)
        ax_s.set_yscale("log")
        ax_a.set_yscale("log")
        ax_t.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
