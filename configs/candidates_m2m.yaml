# The candidate bound (`candidates: 16`, lib/alloc/candidate_bound.hpp) against the paper's
# method (every cell of every set) at the paper's scale: 27x50 restricted, 30% fill, 40 robots,
# the Table II task stream and budget, 10 paired seeds, one simulated hour (3,600 ticks).
# Run: build/bin/m2m run configs/candidates_m2m.yaml -j 2
#      build/bin/m2m compare results/scale/candidates_m2m.json --baseline m2m
name: candidates-m2m
output: results/scale/candidates_m2m.json
seeds: 10
ticks: 3600
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m@k16]
planner: pbs
methods:
  m2m@k16: {candidates: 16}
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
