# Issue 11, lifelong: 100 robots on the 61x100 restricted and open_top warehouses at 30% inventory
# density, M2M with full PBS on the astar low level, 2,000 ticks. Tasks are released fast enough
# (8 per tick, up to 300 open) that the release rate does not cap throughput. The figure of
# interest is planner_failures / planner_calls (issue target: <= 1%).
name: lifelong_61x100_astar
output: results/planners/lifelong_61x100_astar.json
seeds: [1]
ticks: 2000
sweep:
  map: [restricted-61x100, open_top-61x100]
  density: [0.3]
  agents: [100]
  method: [m2m]
planner: {name: pbs, low_level: astar}
tasks: {release_per_tick: 8, max_active: 300, skus: 30}
