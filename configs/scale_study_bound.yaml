# What the settings of configs/scale_study_1000.yaml cost M2M at 1,000 robots: the candidate
# bound (m2m@all_cells: every cell of every set) and the LNS budget (m2m@lns100: the paper's 100
# iterations a call), both against scale_study_1000.yaml's m2m (candidates 16, 20 iterations).
# Same map, stream, planner, 30% fill, seeds and ticks.
# Run: build/bin/m2m run configs/scale_study_bound.yaml -j 2
#      build/bin/m2m compare results/scale/scale_study_bound.json --baseline m2m
name: scale-study-bound
output: results/scale/scale_study_bound.json
seeds: 5
ticks: 2000
sweep:
  map: [$M2M_DATA_DIR/maps/movingai/warehouse-20-40-10-2-1.map]
  density: [0.3]
  agents: [1000]
  method: [m2m, m2m@all_cells, m2m@lns100]
planner: {name: pibt}
methods:
  m2m: {candidates: 16, budget: {iterations: 20, time_limit_s: 1.0}}
  m2m@all_cells: {budget: {iterations: 20, time_limit_s: 1.0}}
  m2m@lns100: {candidates: 16, budget: {iterations: 100, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
