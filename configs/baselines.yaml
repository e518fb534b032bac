# Issue 5's figures: the one-to-one baselines beside the paper's LNS-PBS row (Table III) on the
# 27x50 restricted map, 40 robots, 8 simulated hours, 2 seeds.
name: baselines
output: results/baselines/baselines.json
seeds: 2
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.6, 0.9]
  agents: [40]
  method: [lns-pbs, central, nearest]
planner: pbs
paper:
  restricted:
    0.3: {lns-pbs: 121.22}
    0.6: {lns-pbs: 120.63}
    0.9: {lns-pbs: 72.82}
