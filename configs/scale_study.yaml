# Throughput and cost against fleet size, 250 to 5,000 robots (docs/SCALE.md): warehouse-20-40-
# 10-2-1, pibt, 30% fill, 5 paired seeds, 2,000 ticks, the task stream of configs/scale.yaml;
# M2M with scale_study_1000.yaml's settings (candidates 16, 20 LNS iterations a call), with
# beta = 3 and beta = 1. M2M-wSKU and the 90% fill: configs/scale_study_1000.yaml (1,000 robots).
# Run: build/bin/m2m run configs/scale_study.yaml -j 2
#      build/bin/m2m tables results/scale/scale_study.json
#      build/bin/m2m compare results/scale/scale_study.json --baseline lns-pbs
#      /usr/bin/python3 scripts/plot_scale.py results/scale/scale_study.json \
#        results/scale/scale_study.png
name: scale-study
output: results/scale/scale_study.json
seeds: 5
ticks: 2000
sweep:
  map: [$M2M_DATA_DIR/maps/movingai/warehouse-20-40-10-2-1.map]
  density: [0.3]
  agents: [250, 500, 1000, 2000, 5000]
  method: [central, lns-pbs, m2m, m2m@beta1]
planner: {name: pibt}
methods:
  m2m: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
  m2m@beta1: {beta: 1, candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
