# Ablation for the gap to the paper's numbers (issue #5): one tick to pick and one to place
# (DESIGN.md: a config option, default 0). The paper's M2M and M2M-wSKU rows are ~11% below ours
# as well as its LNS-PBS row, which points at the simulator rather than at an allocator.
# Compare with seed 1 of results/paper/table2.json (same seeds, same everything else).
name: ablation-pick-place
output: results/ablation/pick_place.json
seeds: [1]
ticks: 28800
pick_ticks: 1
place_ticks: 1
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [lns-pbs, m2m]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
