"""Threshold speed of the bundled spindle with frequency-dependent gas-film coefficients.

Run:  python benchmarks/bench_threshold.py

The seed's spindle (Waumans et al. 2011; ``stabkit/examples/spindle.toml``): wave bearing,
air, centred journal, the film a fitted rational impedance at every speed the search asks
for; rotor 3.335 g per bearing, bush 0.74 g. Three figures, medians of 3 runs:

1. from scratch (new bearing, empty film cache): the threshold search of the bundled design
   (k_e = 0.04 N/um, c_e = 17 N s/m, stable up to the top of its range, so the search is
   the starting grid only) and of the table 3 support k_e = 0.14 N/um without oil, which
   whirls (grid, bracket and Brent's method). Target: at most 10 s.
2. a second search with another support (k_e = 0.38 N/um, 5.3 cSt: c_e = 4.1 N s/m) on the
   film cache of the first. Target: under 1 s.
3. the impedance fit alone (17 whirl ratios, the film solved once beforehand) at 127 241 rpm
   (two elements) and at 20 000 rpm (the lowest speed of the search, eight elements), median
   of 7 after a warm-up, with the fit error.

The calibration figure of the same run (the python-control per-point loop of
bench_map.py; about 2.65 ms per point on an idle machine) is printed first, so that figures
from a busy machine can be scaled.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
from bench_map import time_loop_per_point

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


def fit_alone(rpm: float) -> tuple[float, object]:
    """Median time [s] of fitting the spindle's film impedance at ``rpm``, and the model."""
    from stabkit.film.impedance import fit_impedance

    system = fresh()
    w = rpm * RPM
    ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
    Z = system.bearing.impedance(w, ratios, eccentricity=system.eccentricity)
    fit_impedance(ratios * w, Z, tol=2e-3)
    times = [timed(lambda: fit_impedance(ratios * w, Z, tol=2e-3))[0] for _ in range(7)]
    return statistics.median(times), fit_impedance(ratios * w, Z, tol=2e-3)


def main() -> None:
    print(f"calibration: python-control loop "
          f"{statistics.median(time_loop_per_point()) * 1e3:.2f} ms per point")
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
          f"  (target <= 10 s)")
    print(f"  from scratch, k_e 0.14 N/um no oil: onset {onset.speed / RPM:,.0f} rpm at "
          f"{onset.whirl_freq / 2 / np.pi:,.0f} Hz, {onset.evaluations} evaluations: "
          f"{statistics.median(scratch_whirl):6.2f} s  (target <= 10 s)")
    print(f"  second support on the cache, k_e 0.38 N/um c_e 4.1 N s/m: onset "
          f"{onset2.speed / RPM:,.0f} rpm: {statistics.median(second):6.2f} s"
          f"  (target < 1 s)")
    for rpm in (127241, 20000):
        t, model = fit_alone(rpm)
        print(f"  impedance fit alone at {rpm:,} rpm, 17 whirl ratios: {t * 1e3:6.1f} ms "
              f"({model.poles.size} elements, fit error {model.fit_error:.3e})")


if __name__ == "__main__":
    main()
