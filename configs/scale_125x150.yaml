# Scale sweep (issue 12, docs/SCALE.md) on the paper's large layouts (125x150, restricted and
# open, 9,129 endpoints): they hold at most 900 robots on restricted (279 home cells + 621 free
# travel cells), so the fleet goes 250 / 500 / 750. nearest and m2m with the pibt planner, task
# release scaled with the fleet as in configs/scale.yaml (10 a tick and at most 120 open tasks per
# 100 robots).
# Run: nice -n 10 /usr/bin/time -v build/bin/m2m run configs/scale_125x150.yaml -j 1
name: scale-125x150
output: results/scale/scale_125x150.json
seeds: [1]
ticks: 500
sweep:
  map: [restricted-125x150, open-125x150]
  density: [0.3]
  agents: [250, 500, 750]
  method: [nearest, central, m2m]
planner: {name: pibt}
methods:
  m2m: {budget: {iterations: 100, time_limit_s: 1.0}}
tasks: {skus: 30, release_per_100_robots: 10, max_active_per_100_robots: 120}
