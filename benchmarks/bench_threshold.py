"""Threshold speed of the bundled spindle with frequency-dependent gas-film coefficients.

Run:  python benchmarks/bench_threshold.py

The seed's spindle (Waumans et al. 2011; ``stabkit/examples/spindle.toml``): wave bearing,
air, centred journal, the film a fitted rational impedance at every speed the search asks
for; rotor 3.335 g per bearing, bush 0.74 g. Three figures, medians of 3 runs:

1. from scratch (new bearing, empty film cache): the threshold search of the bundled design
   (k_e = 0.04 N/um, c_e = 17 N s/m, stable up to the top of its range, so the search is
   the starting grid only; target: at most 0.3 s) and of the table 3 support k_e = 0.14
   N/um without oil, which whirls (grid, bracket and Brent's method; target: at most 10 s).
2. a second search with another support (k_e = 0.38 N/um, 5.3 cSt: c_e = 4.1 N s/m) on the
   film cache of the first. Target: under 1 s.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from bench_map import calibration_line

from stabkit.design import load_design
from stabkit.examples import bundled_example
from stabkit.study import Study

RPM = np.pi / 30
RANGE = (20000 * RPM, 1500000 * RPM)


def fresh():
    """The bundled spindle with a new bearing (its Reynolds problems) and film cache."""
    return Study(load_design(bundled_example("spindle"))).speed_system


def timed(fn) -> tuple[float, object]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main() -> None:
    scratch_design, scratch_whirl, second = [], [], []
    for _ in range(3):
        system = fresh()
        t, design = timed(lambda s=system: s.threshold(RANGE))
        scratch_design.append(t)
        whirling = fresh().with_support(0.14e6, 0.0)
        t, onset = timed(lambda s=whirling: s.threshold(RANGE))
        scratch_whirl.append(t)
        other = whirling.with_support(0.38e6, 4.1)
        t, onset2 = timed(lambda s=other: s.threshold(RANGE))
        second.append(t)
    print("bundled spindle, wave bearing in air, frequency-dependent film (medians of 3)")
    print(f"  from scratch, design support (no onset up to 1.5 Mrpm, "
          f"{design.evaluations} evaluations): {statistics.median(scratch_design):6.2f} s"
          f"  (target <= 0.3 s)")
    print(f"  from scratch, k_e 0.14 N/um no oil: onset {onset.speed / RPM:,.0f} rpm at "
          f"{onset.whirl_freq / 2 / np.pi:,.0f} Hz, {onset.evaluations} evaluations: "
          f"{statistics.median(scratch_whirl):6.2f} s  (target <= 10 s)")
    print(f"  second support on the cache, k_e 0.38 N/um c_e 4.1 N s/m: onset "
          f"{onset2.speed / RPM:,.0f} rpm: {statistics.median(second):6.2f} s"
          f"  (target < 1 s)")


if __name__ == "__main__":
    main()
    print(calibration_line())
