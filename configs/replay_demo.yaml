# Issue 13's demo of a recorded run: one paper-length run (28,800 ticks = 8 simulated hours) of 40
# robots with M2M on the restricted warehouse, for `m2m run configs/replay_demo.yaml --record DIR`
# and `m2m replay DIR/restricted_rho0.3_M40_m2m_pbs_seed1.m2mr -o PAGE.html` (docs/VIEWER.md).
name: replay-demo
seeds: [1]
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
