# Ablation: the simulation with DESIGN.md §2's PBS-failure rule alone (retry with idle robots
# sent home, else keep the previous joint plan), without the deadlock breaking this project adds.
# Compare with seed 1 of results/paper/table3.json (same seeds, same everything else).
name: ablation-no-deadlock-breaking
output: results/ablation/no_deadlock_breaking.json
seeds: [1]
ticks: 28800
deadlock_breaking: false
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [lns-pbs, m2m]
planner: pbs
