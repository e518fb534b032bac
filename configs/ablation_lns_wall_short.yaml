# The paper's LNS budget (1 s of wall time per allocation call, no iteration cap) against
# 100 iterations, at REDUCED LENGTH: 1,200 ticks (20 simulated minutes) instead of 28,800, because
# a 1 s budget costs ~1 s of wall time per tick (a full run would take ~8 h). Results of
# `m2m@wall1s` depend on the machine's speed and load (each run records its LNS iterations per
# call). Restricted, 30%, 40 robots. Run in session 8 seed by seed with -j 1, beside one other
# single-threaded sweep (results/ablation/lns_wall_short.{json,md}):
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_lns_wall_short.yaml > /tmp/w_$s.yaml
#     build/bin/m2m run /tmp/w_$s.yaml -j 1 -o /tmp/w_s$s.json; done
#   build/bin/m2m merge /tmp/w_s?.json -o results/ablation/lns_wall_short.json
#   build/bin/m2m compare results/ablation/lns_wall_short.json --baseline m2m
name: ablation-lns-wall-short
output: results/ablation/lns_wall_short.json
seeds: 5
ticks: 1200
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m@wall1s]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@wall1s: {budget: {iterations: 9223372036854775807, time_limit_s: 1.0}}
