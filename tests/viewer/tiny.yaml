# The browser test's run (scripts/viewer/test_viewer.sh): small enough to record in a second.
name: viewer-test
seeds: [1]
ticks: 150
sweep: {map: [restricted], density: [0.5], agents: [16], method: [nearest]}
planner: pbs
