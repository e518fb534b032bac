# Seed 1 only of the paper's Table II (three 27x50 layouts at 30% density): 40 robots, 8 simulated hours,
# the paper's default budgets. A quick look at the comparison (minutes, not hours);
# the full table is paper_table2.yaml (10 seeds).
# Reproduce: build/bin/m2m run configs/paper_table2_seed1.yaml -j 2
name: paper-table2-seed1
output: results/paper/table2_seed1.json
seeds: [1]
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
