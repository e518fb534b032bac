# Ablation for the gap to the paper's LNS-PBS row (issue #5): lns-pbs with the 'shared' conversion
# rule (lib/alloc/one_to_one.hpp) instead of the default 'exclusive' one. Compare with the seed-1
# lns-pbs runs of results/paper/table3.json (same seeds, same everything else).
name: ablation-conversion-shared
output: results/ablation/conversion_shared.json
seeds: [1]
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [lns-pbs]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  lns-pbs: {conversion: shared}
