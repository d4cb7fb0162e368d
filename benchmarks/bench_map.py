"""Speed of the iso-damping map against building a python-control model per point.

Run:  python benchmarks/bench_map.py

Prints the median time of a 300 x 300 map for (M_b, kappa, zeta_n) = (0.1, 0.5, 0.05),
the median time per point of a loop that builds the interconnected python-control model and
calls ``poles()`` at each point (timed on a subsample; the calibration figure of the
machine, about 2.65 ms per point on an idle one), and their ratio. Targets: the map at most
0.05 s on an idle 2-core machine (issue 15) and at least 100 times faster than the loop.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from stabkit import DimensionlessGroups, RotorBearingSystem
from stabkit.maps import iso_damping_map
from stabkit.stability import damping_ratio

GROUPS = dict(M_b=0.1, kappa=0.5, zeta_n=0.05)
N = 300


def time_map(repeats: int = 7) -> list[float]:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        iso_damping_map(points=N, **GROUPS)
        times.append(time.perf_counter() - t0)
    return times


def time_loop_per_point(samples: int = 300) -> list[float]:
    rng = np.random.default_rng(0)
    K = np.logspace(-2, 1, N)[rng.integers(N, size=samples)]
    C = np.logspace(-1, 2, N)[rng.integers(N, size=samples)]
    times = []
    for k, c in zip(K, C):
        t0 = time.perf_counter()
        g = DimensionlessGroups(GROUPS["kappa"], GROUPS["zeta_n"], GROUPS["M_b"], k, c)
        damping_ratio(RotorBearingSystem.from_groups(g).model().poles()).min()
        times.append(time.perf_counter() - t0)
    return times


def calibration_line(samples: int = 300) -> str:
    """The machine's calibration figure as printed beside every benchmark's times: the
    median of :func:`time_loop_per_point` (about 2.65 ms per point on an idle machine)."""
    t = statistics.median(time_loop_per_point(samples))
    return (f"calibration: python-control loop {t * 1e3:.2f} ms per point "
            f"(about 2.65 ms on an idle machine)")


def main() -> None:
    t_map = statistics.median(time_map())
    t_point = statistics.median(time_loop_per_point())
    t_loop = t_point * N * N
    print(f"iso-damping map {N} x {N}, (M_b, kappa, zeta_n) = (0.1, 0.5, 0.05)")
    print(f"  map (median of 7):                 {t_map:8.3f} s   (target <= 0.05 s)")
    print(f"  python-control loop, per point:    {t_point * 1e3:8.3f} ms (median of 300)")
    print(f"  {calibration_line()}")
    print(f"  python-control loop, extrapolated: {t_loop:8.1f} s")
    print(f"  speed-up:                          {t_loop / t_map:8.0f} x  (target >= 100 x)")


if __name__ == "__main__":
    main()
