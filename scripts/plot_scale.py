#!/usr/bin/python3
"""Throughput and simulation speed against fleet size, one line per (map, planner, method).

Usage: /usr/bin/python3 scripts/plot_scale.py RESULTS.json [RESULTS.json ...] OUT.png

Reads every run of the given results files (schema m2m.results.v1), averages the seeds of each
(map, planner, method, agents) and draws two panels: throughput (tasks per simulated minute) and ticks
per second of wall time, both against the number of robots. Needs Debian's python3-matplotlib
(scripts/setup.sh --plots). Prints the table it plots.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


COLOURS = {"nearest": "tab:blue", "central": "tab:green", "m2m": "tab:red", "m2m-wsku": "tab:purple",
           "lns-pbs": "tab:orange"}
STYLES = ["-", "--", ":", "-."]
MARKERS = {"pibt": "o", "pbs": "s", "ecbs": "^", "pp": "v"}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    *inputs, out = sys.argv[1:]
    points = {}  # (map, planner, method) -> agents -> [(throughput, ticks_per_s)]
    for path in inputs:
        with open(path) as f:
            doc = json.load(f)
        if doc.get("schema") != "m2m.results.v1":
            sys.exit(f"{path}: not an m2m results file")
        for r in doc["runs"]:
            if r.get("status") != "ok":
                continue
            speed = r["ticks"] / r["wall_time_s"] if r.get("wall_time_s") else float("nan")
            map_name = r["map"].rsplit("/", 1)[-1].removesuffix(".map")
            key = (map_name, r["planner"], r["method"])
            points.setdefault(key, {}).setdefault(r["agents"], []).append(
                (r["throughput_per_min"], speed)
            )
    sorted_maps = sorted({k[0] for k in points})
    fig, (ax_t, ax_s) = plt.subplots(1, 2, figsize=(12, 6))
    print("map planner method agents throughput_per_min ticks_per_s")
    for (map_name, planner, method), by_agents in sorted(points.items()):
        agents = sorted(by_agents)
        thr = [sum(p[0] for p in by_agents[a]) / len(by_agents[a]) for a in agents]
        spd = [sum(p[1] for p in by_agents[a]) / len(by_agents[a]) for a in agents]
        for a, t, s in zip(agents, thr, spd):
            print(f"{map_name} {planner} {method} {a} {t:.2f} {s:.2f}")
        label = f"{method} + {planner}, {map_name}"
        # Colour by method, line style by map, marker by planner: 11 lines stay tellable.
        style = dict(
            color=COLOURS.get(method, "grey"),
            linestyle=STYLES[sorted_maps.index(map_name) % len(STYLES)],
            marker=MARKERS.get(planner, "x"),
            label=label,
        )
        ax_t.plot(agents, thr, **style)
        ax_s.plot(agents, spd, **style)
    ax_t.set_xlabel("robots")
    ax_t.set_ylabel("throughput (tasks / simulated min)")
    ax_s.set_xlabel("robots")
    ax_s.set_ylabel("ticks / s (wall)")
    ax_s.set_yscale("log")
    for ax in (ax_t, ax_s):
        ax.grid(True, alpha=0.3)
    handles, labels = ax_t.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize="small")
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
