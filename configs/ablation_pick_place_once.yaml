# Ablation for the gap to the paper's numbers (issue #5): one tick to pick and one to place
# (configs/ablation_pick_place.yaml) and lns-pbs fixing each task's (s, d) once, at its first
# conversion (lib/alloc/one_to_one.hpp, rule 'once'). Compare with results/ablation/pick_place.json.
name: ablation-pick-place-once
output: results/ablation/pick_place_once.json
seeds: [1]
ticks: 28800
pick_ticks: 1
place_ticks: 1
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [lns-pbs]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  lns-pbs: {conversion: once}
