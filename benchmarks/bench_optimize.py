"""Wall time of the certified support design (stabkit.optimize).

Run:  python benchmarks/bench_optimize.py

Prints the median time (and the first, cold call, which also compiles the cvxpy programs)
of

* a nominal design, (M_b, kappa, zeta_n) = (0.1, 0.5, 0.05), from an unstable start
  (K_e, C_e) = (1, 1): target at most 10 s on a 2-core machine;
* a robust design over five operating points (kappa 0.3 ... 0.7, zeta_n 0.03 ... 0.07, one
  physical support) with a +/-3 % tolerance box in the certificate: target at most 30 s.
"""

from __future__ import annotations

import statistics
import time

from bench_map import calibration_line

from stabkit.optimize import design_support

NOMINAL = {"M_b": 0.1, "operating_points": (0.5, 0.05), "start": (1.0, 1.0)}
ROBUST = {"M_b": 0.1, "tolerance": 0.03,
          "operating_points": [(0.3, 0.03), (0.4, 0.04), (0.5, 0.05), (0.6, 0.06),
                               (0.7, 0.07)]}


def timed(kwargs: dict, repeats: int = 5):
    times, res = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        res = design_support(**kwargs)
        times.append(time.perf_counter() - t0)
    return times, res


def report(name: str, target: float, times: list[float], res) -> None:
    med = statistics.median(times)
    print(f"{name}")
    print(f"  median of {len(times)}: {med:8.3f} s   (first, cold: {times[0]:.3f} s; "
          f"target <= {target:g} s)")
    print(f"  status {res.status}; worst-case damping ratio {res.value:.5f}, certified "
          f"{min(res.certified):.5f}; {res.n_sdp} SDPs, {res.iterations} convex steps")


def main() -> None:
    report("nominal design, (M_b, kappa, zeta_n) = (0.1, 0.5, 0.05), start (1, 1)", 10.0,
           *timed(NOMINAL))
    report("robust design, five operating points, +/-3 % tolerance box", 30.0,
           *timed(ROBUST))


if __name__ == "__main__":
    main()
    print(calibration_line())
