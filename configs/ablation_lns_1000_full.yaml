# Ablation (issue 14): 1,000 LNS iterations per m2m allocation call at full length (28,800 ticks,
# 8 simulated hours), restricted 27x50, 30%, 40 robots, 5 seeds, PBS on SIPP. A run costs about
# 25 min of CPU (30-50 ms per call against 2.6 ms for the default 100), so only this condition is
# run at full length; configs/ablation_lns_long_budgets.yaml has all four conditions at 2,000
# ticks. Its runs pair with m2m and m2m@iters0 of results/ablation/restricted.json (same binary,
# seeds and settings), so compare pools the two files:
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_lns_1000_full.yaml > /tmp/c_$s.yaml
#     build/bin/m2m run /tmp/c_$s.yaml -j 1 -o /tmp/c_s$s.json; done
#   build/bin/m2m merge /tmp/c_s?.json -o results/ablation/lns_1000_full.json
#   build/bin/m2m compare results/ablation/restricted.json results/ablation/lns_1000_full.json --baseline m2m
name: ablation-lns-1000-full
output: results/ablation/lns_1000_full.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m@iters1000]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters1000: {budget: {iterations: 1000, time_limit_s: 1.0}}
