# The demo: 40 robots on the paper's 27x50 restricted warehouse at 30% inventory density,
# comparing the greedy test baseline with the paper's M2M and M2M-wSKU.
name: demo
output: out/demo.json
seeds: [1]
ticks: 2000
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [nearest, m2m, m2m-wsku]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
