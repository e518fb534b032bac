# Seed 1 only of the paper's Table III (27x50 restricted at 60% and 90%; 30% is in paper_table2_seed1.yaml): 40 robots, 8 simulated hours,
# the paper's default budgets. A quick look at the comparison (minutes, not hours);
# the full table is paper_table3.yaml (10 seeds).
# Reproduce: build/bin/m2m run configs/paper_table3_seed1.yaml -j 2
name: paper-table3-seed1
output: results/paper/table3_seed1.json
seeds: [1]
ticks: 28800
sweep:
  map: [restricted]
  density: [0.6, 0.9]   # 0.3 is in paper_table2_seed1.yaml
  agents: [40]
  method: [lns-pbs, m2m-wsku, m2m, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
paper:   # Table III, mean throughput (tasks/min)
  restricted:
    0.3: {lns-pbs: 121.22, m2m-wsku: 125.75, m2m: 127.53}
    0.6: {lns-pbs: 120.63, m2m-wsku: 122.17, m2m: 123.59}
    0.9: {lns-pbs: 72.82, m2m-wsku: 118.84, m2m: 118.93}
