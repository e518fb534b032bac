# A short rerun of configs/paper_table2.yaml that keeps results/paper/table2.json honest: seed 1
# of lns-pbs and m2m on the open map (the largest gap of Table II), every other setting equal.
# Each rerun must lie within the committed cell's 95% CI of the committed run of its seed (ctest
# paper_tables_check):
#   build/bin/m2m run configs/paper_table2_check.yaml -o T2.json
#   build/bin/m2m check T2.json --baseline results/paper/table2.json --same-seeds
name: paper-table2-check
seeds: [1]
ticks: 28800
sweep:
  map: [open]
  density: [0.3]
  agents: [40]
  method: [lns-pbs, m2m]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
