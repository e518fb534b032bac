# The CI regression sweep: small and deterministic (iteration budgets only, wall-clock limits far
# out of reach), checked by scripts/test.sh against results/ci/baseline.json with
#   build/bin/m2m check build/ci.json --baseline results/ci/baseline.json
# Regenerate the baseline after an intended change of behaviour:
#   build/bin/m2m run configs/ci.yaml -o results/ci/baseline.json
name: ci
seeds: [1, 2]
ticks: 800
sweep:
  map: [restricted, open]
  density: [0.3]
  agents: [20]
  method: [nearest, central, lns-pbs, m2m, m2m-wsku]
planner: {name: pbs, budget: {iterations: 100000, time_limit_s: 30}}
methods:
  lns-pbs: {budget: {iterations: 100, time_limit_s: 30}}
  m2m: {budget: {iterations: 100, time_limit_s: 30}}
  m2m-wsku: {budget: {iterations: 100, time_limit_s: 30}}
