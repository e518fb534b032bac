# An 8-hour shift at 1,000 robots (docs/SCALE.md): warehouse-20-40-10-2-1, pibt, 30% fill,
# 28,800 ticks, seed 1, M2M with configs/scale_study_1000.yaml's settings (candidates 16, 20 LNS
# iterations a call) and the task stream of configs/scale.yaml.
# Run: /usr/bin/time -v build/bin/m2m run configs/scale_long_1000.yaml -j 1
name: scale-long-1000
output: results/scale/scale_long_1000.json
seeds: [1]
ticks: 28800
sweep:
  map: [$M2M_DATA_DIR/maps/movingai/warehouse-20-40-10-2-1.map]
  density: [0.3]
  agents: [1000]
  method: [m2m]
planner: {name: pibt}
methods:
  m2m: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
