# A short rerun of configs/paper_table3.yaml that keeps results/paper/table3.json honest: seed 1
# of lns-pbs and m2m at 90% inventory density (Table III's headline gap), every other setting
# equal. Checked like configs/paper_table2_check.yaml (ctest paper_tables_check):
#   build/bin/m2m run configs/paper_table3_check.yaml -o T3.json
#   build/bin/m2m check T3.json --baseline results/paper/table3.json --same-seeds
name: paper-table3-check
seeds: [1]
ticks: 28800
sweep:
  map: [restricted]
  density: [0.9]
  agents: [40]
  method: [lns-pbs, m2m]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
