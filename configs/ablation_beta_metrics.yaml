# The explanatory metrics (utilization, release-to-pickup, not-nearest commitments,
# reassignments) for the runs of results/ablation/beta_m2m_restricted.json that were made before
# the metrics existed (the beta = 3 runs reused from Table III, and m2m@beta1 at 30%): seed 1,
# same settings as configs/ablation_beta.yaml, so its throughputs must equal those runs' exactly.
#   nice -n 10 build/bin/m2m run configs/ablation_beta_metrics.yaml -j 1
#   build/bin/m2m tables results/ablation/beta_metrics.json
name: ablation-beta-metrics
output: results/ablation/beta_metrics.json
seeds: [1]
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, lns-pbs, m2m@beta1]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@beta1: {beta: 1}
