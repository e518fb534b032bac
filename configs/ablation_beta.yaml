# Ablation (issue 14): the sequence limit beta (paper §IV: beta = 3) for the three sequence-based
# allocators, beside the one-task greedy `nearest` and `central`; restricted and open maps at 30%
# and 90%, 40 robots, 8 simulated hours, 5 seeds, the paper's default budgets otherwise.
# A method name `BASE@LABEL` is a variant of allocator BASE with the parameters given below
# (experiments/config.hpp), so every setting lands in one file and `m2m compare` pairs them:
#   build/bin/m2m compare results/ablation/beta.json --baseline m2m
# The beta = 3 runs (m2m, m2m-wsku, lns-pbs, central on restricted) equal those of
# results/paper/table3.json, seeds 1-5: `cp results/paper/table3.json results/ablation/beta.json`
# and `m2m run configs/ablation_beta.yaml --resume` reuses them (resume checks every setting).
# Full sweep: 2 maps x 2 densities x 11 methods x 5 seeds = 220 runs, about 4 h with -j 2 on an
# idle 2-core machine (m2m runs take 1-2 min each); results/ablation/beta_m2m_restricted.json
# holds the part that was run (configs/ablation_beta_m2m_restricted.yaml).
name: ablation-beta
output: results/ablation/beta.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted, open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@beta1, m2m@beta2, m2m-wsku, m2m-wsku@beta1, m2m-wsku@beta2,
           lns-pbs, lns-pbs@beta1, lns-pbs@beta2, nearest, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@beta1: {beta: 1}
  m2m@beta2: {beta: 2}
  m2m-wsku@beta1: {beta: 1}
  m2m-wsku@beta2: {beta: 2}
  lns-pbs@beta1: {beta: 1}
  lns-pbs@beta2: {beta: 2}
