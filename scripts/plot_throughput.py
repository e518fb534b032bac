#!/usr/bin/python3
"""Rolling mean and std band of throughput per method, one panel per map (the paper's Figure 4).

Usage: /usr/bin/python3 scripts/plot_throughput.py RESULTS.json OUT.png [--window N] [--density D]

Reads the per-window throughput series of every run (results schema m2m.results.v1), averages the
seeds of each (map, method), smooths with a rolling mean over N windows, and draws mean +- std
over seeds. Needs Debian's python3-matplotlib (scripts/setup.sh --plots).
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rolling(values, n):
    out = []
    for i in range(len(values)):
        lo = max(0, i - n + 1)
        window = values[lo : i + 1]
        out.append(sum(window) / len(window))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("out")
    ap.add_argument("--window", type=int, default=3, help="rolling mean over N series windows")
    ap.add_argument("--density", type=float, default=None, help="only runs at this density")
    args = ap.parse_args()
    with open(args.results) as f:
        doc = json.load(f)
    if doc.get("schema") != "m2m.results.v1":
        sys.exit(f"{args.results}: not an m2m results file")
    series = {}  # map -> method -> list of per-seed series
    window_ticks = 600
    for run in doc["runs"]:
        if run.get("status") != "ok":
            continue
        if args.density is not None and abs(run["density"] - args.density) > 1e-9:
            continue
        window_ticks = run["throughput_series"]["window_ticks"]
        s = rolling(run["throughput_series"]["per_min"], args.window)
        series.setdefault(run["map"], {}).setdefault(run["method"], []).append(s)
    if not series:
        sys.exit(f"{args.results}: no finished runs to plot")
    maps = list(series)
    fig, axes = plt.subplots(1, len(maps), figsize=(5 * len(maps), 3.6), squeeze=False)
    for ax, m in zip(axes[0], maps):
        for method, runs in series[m].items():
            n = min(len(r) for r in runs)
            mean = [sum(r[i] for r in runs) / len(runs) for i in range(n)]
            std = [(sum((r[i] - mean[i]) ** 2 for r in runs) / max(1, len(runs) - 1)) ** 0.5
                   for i in range(n)]
            hours = [(i + 1) * window_ticks / 3600 for i in range(n)]
            ax.plot(hours, mean, label=method)
            ax.fill_between(hours, [a - b for a, b in zip(mean, std)],
                            [a + b for a, b in zip(mean, std)], alpha=0.25)
        ax.set_title(m)
        ax.set_xlabel("simulated time (h)")
        ax.set_ylabel("throughput (tasks/min)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
