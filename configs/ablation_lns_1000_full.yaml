# Ablation (issue 14): 1,000 LNS iterations per m2m allocation call at full length (28,800 ticks,
# 8 simulated hours), 40 robots, 5 seeds, PBS on SIPP. Its runs pair with m2m (100 iterations)
# and m2m@iters0 of results/ablation/restricted.json (restricted) and with m2m of
# results/planners/lifelong_pbs.json (open 30%): same settings and seeds, so compare pools them.
# A run costs ~6 min of CPU at 30% (12 ms per call) and ~20 min at 90%; session 8 ran restricted
# 30% and 90% and open 30% (results/ablation/lns_1000_full.json), condition by condition and
# seed by seed; `--resume` on the merged file adds open 90% (~30 min per run).
#   for c in "restricted 0.3" "restricted 0.9" "open 0.3"; do set -- $c; for s in 1 2 3 4 5; do
#     sed "s/^seeds: 5/seeds: [$s]/; s/^  map: .*/  map: [$1]/; s/^  density: .*/  density: [$2]/" \
#       configs/ablation_lns_1000_full.yaml > /tmp/c.yaml
#     build/bin/m2m run /tmp/c.yaml -j 1 -o /tmp/c_$1$2_s$s.json; done; done
#   build/bin/m2m merge /tmp/c_*.json -o results/ablation/lns_1000_full.json
#   build/bin/m2m compare results/ablation/restricted.json results/ablation/lns_1000_full.json --baseline m2m
name: ablation-lns-1000-full
output: results/ablation/lns_1000_full.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted, open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m@iters1000]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters1000: {budget: {iterations: 1000, time_limit_s: 1.0}}
