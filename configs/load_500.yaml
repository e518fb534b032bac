# Load test (issue #7): 500 robots on the 125x150 restricted layout for 2,000 ticks with M2M and
# windowed PBS (RHCR-style, w = 10, replanning every 5 ticks). The map has 279 home cells; the
# other 221 robots start and park on free travel cells (lib/sim/robot_starts.hpp).
# Run: build/bin/m2m run configs/load_500.yaml   (prints time per tick; peak memory: /usr/bin/time -v)
name: load-500
output: results/load/load_500.json
seeds: [1]
ticks: 2000
sweep:
  map: [restricted-125x150]
  density: [0.3]
  agents: [500]
  method: [m2m]
planner: {name: pbs, window: 10, replan_every: 5}
tasks: {release_per_tick: 8, max_active: 600, skus: 30}
