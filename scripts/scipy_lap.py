#!/usr/bin/python3
"""Times SciPy's linear_sum_assignment on the matrices of bench/lap_bench.cpp (LAP/<n>).

Matrix n: splitmix64 seeded with n; entry (i, j) is the (i*n + j)-th draw mapped to [0, 1) as
(x >> 11) * 2**-53, exactly as the benchmark builds it. Prints per size the median wall and CPU
time over repeats (ms; compare CPU time with the benchmark's CPU column on a busy machine) and the optimal cost, which must equal the benchmark's `cost` counter.

Run with Debian's interpreter: /usr/bin/python3 scripts/scipy_lap.py  (apt-get install python3-scipy)
"""
import sys
import time

import numpy as np
import scipy
from scipy.optimize import linear_sum_assignment


def splitmix_matrix(n):
    with np.errstate(over="ignore"):
        k = np.arange(1, n * n + 1, dtype=np.uint64)
        z = np.uint64(n) + k * np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z ^= z >> np.uint64(31)
    return ((z >> np.uint64(11)).astype(np.float64) * 2.0**-53).reshape(n, n)


def main():
    sizes = [int(a) for a in sys.argv[1:]] or [100, 300, 1000]
    print(f"scipy {scipy.__version__} linear_sum_assignment")
    for n in sizes:
        cost = splitmix_matrix(n)
        repeats = max(3, int(2000 / n))
        wall, cpu = [], []
        for _ in range(repeats):
            w0, c0 = time.perf_counter(), time.process_time()
            rows, cols = linear_sum_assignment(cost)
            cpu.append(time.process_time() - c0)
            wall.append(time.perf_counter() - w0)
        wall.sort()
        cpu.sort()
        print(f"LAP/{n}: {wall[repeats // 2] * 1e3:.3f} ms wall, {cpu[repeats // 2] * 1e3:.3f} ms CPU "
              f"(medians of {repeats}), cost={cost[rows, cols].sum():.6f}")


if __name__ == "__main__":
    main()
