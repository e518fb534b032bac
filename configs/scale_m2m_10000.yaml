# 10,000 robots with M2M (docs/SCALE.md): warehouse-20-40-10-2-1 (the largest map in the data
# directory), pibt, 30% fill, 100 ticks, seed 1, configs/scale_study_1000.yaml's M2M settings
# (candidates 16, 20 LNS iterations a call) and the task stream of configs/scale.yaml (1,000
# tasks a tick, 12,000 open).
# Run: /usr/bin/time -v build/bin/m2m run configs/scale_m2m_10000.yaml -j 1
name: scale-m2m-10000
output: results/scale/scale_m2m_10000.json
seeds: [1]
ticks: 100
sweep:
  map: [$M2M_DATA_DIR/maps/movingai/warehouse-20-40-10-2-1.map]
  density: [0.3]
  agents: [10000]
  method: [m2m]
planner: {name: pibt}
methods:
  m2m: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
