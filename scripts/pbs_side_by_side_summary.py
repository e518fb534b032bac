#!/usr/bin/env python3
"""Summarises scripts/pbs_side_by_side.sh's CSV as the Markdown tables of
results/planners/one_shot.md and one_shot_ecbs_pp.md: per class and planner the solve rate, the
median and p90 time over all instances (an unsolved instance counts as the time limit), the
median's ratio to a public solver (the baseline, "ref" = the public PBS unless --ref names another
planner, e.g. eecbs), the sum of costs against the baseline's on the instances that both solved,
and, where the CSV has lower bounds, the largest cost / lower bound.
  scripts/pbs_side_by_side_summary.py CSV [LIMIT_SECONDS] [--ref PLANNER]"""
import csv
import sys
from collections import defaultdict


def percentile(values, q):
    v = sorted(values)
    k = min(len(v) - 1, int(q * (len(v) - 1) + 0.5))
    return v[k]


def main(path, limit, base):
    runs = defaultdict(dict)  # (class, planner) -> instance -> (ok, seconds, soc, lower bound)
    classes, planners = [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            c, p = r["class"], r["planner"]
            if c not in classes:
                classes.append(c)
            if p not in planners:
                planners.append(p)
            ok = r["success"] == "1"
            secs = float(r["seconds"] or 0) if ok else limit
            lb = r.get("lower_bound") or ""
            runs[(c, p)][r["instance"]] = (ok, secs, int(float(r["soc"])) if ok else None,
                                           float(lb) if ok and lb else None)
    print(f"| class | planner | solved | median s | p90 s | {base} median / median | "
          f"SOC, {base} SOC (both solved) | SOC vs {base} | max SOC / LB |")
    print("|---|---|---|---|---|---|---|---|---|")
    for c in classes:
        ref = runs.get((c, base))
        ref_med = percentile([x[1] for x in ref.values()], 0.5) if ref else None
        for p in [p for p in planners if (c, p) in runs]:
            xs = runs[(c, p)]
            solved = sum(1 for x in xs.values() if x[0])
            times = [x[1] for x in xs.values()]
            med, p90 = percentile(times, 0.5), percentile(times, 0.9)
            speed = soc_cell = soc_ratio = ""
            if ref and p != base:
                speed = f"{ref_med / med:.2f}"
                both = [i for i, x in xs.items() if x[0] and i in ref and ref[i][0]]
                if both:
                    soc = sum(xs[i][2] for i in both)
                    ref_soc = sum(ref[i][2] for i in both)
                    soc_cell = f"{soc}, {ref_soc} ({len(both)} inst.)"
                    soc_ratio = f"{100.0 * (soc - ref_soc) / ref_soc:+.2f}%"
            bounds = [x[2] / x[3] for x in xs.values() if x[0] and x[3]]
            gap = f"{max(bounds):.3f}" if bounds else ""
            print(f"| {c} | {p} | {solved}/{len(xs)} | {med:.3f} | {p90:.3f} | {speed} | "
                  f"{soc_cell} | {soc_ratio} | {gap} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    base = "ref"
    if "--ref" in args:
        k = args.index("--ref")
        base = args[k + 1]
        del args[k:k + 2]
    main(args[0], float(args[1]) if len(args) > 1 else 60.0, base)
