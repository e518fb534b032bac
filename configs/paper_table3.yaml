# The paper's Table III: throughput on the 27x50 restricted map at 30%, 60% and 90% inventory
# density, 40 robots, 8 simulated hours, 10 seeds, the paper's default budgets. The paper's three
# methods; `central` at 30% is in Table II's file, at 90% in results/ablation/restricted.json.
# Reproduce: build/bin/m2m run configs/paper_table3.yaml && build/bin/m2m tables results/paper/table3.json
name: paper-table3
output: results/paper/table3.json
seeds: 10
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.6, 0.9]
  agents: [40]
  method: [lns-pbs, m2m-wsku, m2m]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
paper:   # Table III, mean throughput (tasks/min)
  restricted:
    0.3: {lns-pbs: 121.22, m2m-wsku: 125.75, m2m: 127.53}
    0.6: {lns-pbs: 120.63, m2m-wsku: 122.17, m2m: 123.59}
    0.9: {lns-pbs: 72.82, m2m-wsku: 118.84, m2m: 118.93}
