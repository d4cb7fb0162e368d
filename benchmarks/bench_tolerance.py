"""A tolerance study of the bundled spindle: its wall time on a local Dask cluster of one and
of two workers, and the Dask overhead per sample against the same samples run in this
process.

Run:  python benchmarks/bench_tolerance.py [-n 1000] [--seed 1]

The spindle (``stabkit/examples/spindle.toml``) with four toleranced fields: the bearing
clearance (+/-2 um, uniform), the wave amplitude (+/-0.5 um), the O-ring stiffness (a
factor 0.5 to 3, log-uniform: the dynamic stiffness of the rubber may be several times the
static estimate, seed 002 Table 3 note a) and the support damping (a factor 0.6 to 1.6,
log-uniform: the damper oil's viscosity over its temperature range; the design gives the
damping, not the oil). Targets (issue 16): 1,000 samples in at most 5 minutes on this
2-core machine, two workers at least 1.7 times as fast as one, the Dask overhead below 5 %
of the compute per sample.
"""

from __future__ import annotations

import argparse
import time

from bench_map import calibration_line

from stabkit.design import parse_design
from stabkit.examples import bundled_example
from stabkit.parallel import Engine
from stabkit.progress import show_progress
from stabkit.tolerance import tolerance_study

TOLERANCE = """
[tolerance]
bearing.clearance = { tol = "+/-2 um" }
bearing.amplitude = { tol = "+/-0.5 um" }
support.stiffness = { factor = [0.5, 3] }
support.damping = { factor = [0.6, 1.6] }
"""


def timed(design, n: int, seed: int, workers: int):
    t0 = time.perf_counter()
    study = tolerance_study(design, n, seed, engine=Engine(workers=workers))
    return time.perf_counter() - t0, study


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=1000, help="samples (default 1000)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    show_progress(False)
    design = parse_design(bundled_example("spindle").read_text() + TOLERANCE)
    n = args.n
    t_serial, serial = timed(design, n, args.seed, 0)
    t_one, _ = timed(design, n, args.seed, 1)
    t_two, two = timed(design, n, args.seed, 2)
    print(f"bundled spindle, {n} samples of clearance, wave amplitude, O-ring stiffness and "
          f"support damping (Monte Carlo, seed {args.seed})")
    print(f"  in this process:        {t_serial:7.1f} s  ({t_serial / n * 1e3:.0f} ms per sample)")
    print(f"  local cluster, 1 worker: {t_one:6.1f} s  (Dask overhead "
          f"{(t_one - t_serial) / t_serial * 100:+.1f} % of the compute; target < 5 %)")
    print(f"  local cluster, 2 workers: {t_two:5.1f} s  ({t_one / t_two:.2f} x one worker; "
          f"target >= 1.7 x; {n} samples target <= 300 s)")
    print(f"  the same outcomes on both: {serial.summary.to_dict() == two.summary.to_dict()}")
    for line in two.lines():
        print(f"  {line}")
    print(calibration_line())


if __name__ == "__main__":
    main()
