# The paper's Table II: throughput on the three 27x50 layouts at 30% inventory density,
# 40 robots, 8 simulated hours, 10 seeds, the paper's default budgets.
# Reproduce: build/bin/m2m run configs/paper_table2.yaml && build/bin/m2m tables results/paper/table2.json
name: paper-table2
output: results/paper/table2.json
seeds: 10
ticks: 28800
sweep:
  map: [restricted, open_top, open]
  density: [0.3]
  agents: [40]
  method: [lns-pbs, m2m-wsku, m2m, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
paper:   # Table II, mean throughput (tasks/min)
  restricted: {0.3: {lns-pbs: 121.22, m2m-wsku: 125.75, m2m: 127.53}}
  open_top: {0.3: {lns-pbs: 122.47, m2m-wsku: 128.24, m2m: 130.07}}
  open: {0.3: {lns-pbs: 131.75, m2m-wsku: 129.96, m2m: 131.78}}
