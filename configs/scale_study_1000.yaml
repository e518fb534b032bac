# The paper's comparison at 1,000 robots (docs/SCALE.md, docs/FINDINGS.md): warehouse-20-40-10-2-1,
# pibt, 30% and 90% fill, 5 paired seeds, 2,000 ticks, the task stream of configs/scale.yaml.
# M2M and M2M-wSKU keep each task group's 16 nearest candidate cells (`candidates: 16`) and run
# 20 LNS iterations a call (0 against 100 iterations: configs/scale_study_bound.yaml); M2M also
# with beta = 1. LNS-PBS and CENTRAL with their defaults.
# Run: build/bin/m2m run configs/scale_study_1000.yaml -j 2
#      build/bin/m2m tables results/scale/scale_study_1000.json
#      build/bin/m2m compare results/scale/scale_study_1000.json --baseline lns-pbs
name: scale-study-1000
output: results/scale/scale_study_1000.json
seeds: 5
ticks: 2000
sweep:
  map: [$M2M_DATA_DIR/maps/movingai/warehouse-20-40-10-2-1.map]
  density: [0.3, 0.9]
  agents: [1000]
  method: [central, lns-pbs, m2m, m2m@beta1, m2m-wsku]
planner: {name: pibt}
methods:
  m2m: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
  m2m@beta1: {beta: 1, candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
  m2m-wsku: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
