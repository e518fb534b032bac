# Ablation (issue 14) on the open 27x50 layout, the paper's other extreme beside restricted
# (results/ablation/beta_m2m_restricted.json, lns_budget_m2m_restricted.json): the sequence limit
# beta in {1, 2, 3} and the LNS budget in {0, 100 iterations} for m2m (1,000: see
# ablation_lns_long_budgets.yaml), beside nearest, lns-pbs and central; 30% and 90%, 40 robots,
# 8 simulated hours, 5 seeds.
# The m2m-wsku and lns-pbs beta variants and m2m@iters10 of ablation_beta.yaml /
# ablation_lns_budget.yaml were left out for time (docs/FINDINGS.md says what each costs).
# Run seed by seed so that a cut-short sweep still pairs every method (the runner orders seeds
# innermost):
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_open.yaml > /tmp/open_$s.yaml
#     build/bin/m2m run /tmp/open_$s.yaml -o /tmp/open_s$s.json; done
#   build/bin/m2m merge /tmp/open_s?.json -o results/ablation/open.json
#   build/bin/m2m compare results/ablation/open.json --baseline m2m
name: ablation-open
output: results/ablation/open.json
seeds: 5
ticks: 28800
sweep:
  map: [open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@beta1, m2m@beta2, m2m@iters0, nearest, lns-pbs, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@beta1: {beta: 1}
  m2m@beta2: {beta: 2}
  m2m@iters0: {budget: {iterations: 0, time_limit_s: 1.0}}
