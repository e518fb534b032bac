seeds: [1, 2]
ticks: 10
sweep: {map: [open], density: [0.5], agents: [3], method: [m2m, lns-pbs]}
methods: {m2m: {beta: 2, budget: {iterations: 5}}}
planner: {name: pbs, window: 5}
tasks: {skus: 3}
