"""The rational fit of a gas film's impedance (17 whirl ratios), one film and over speed.

Run:  python benchmarks/bench_impedance.py

The bundled spindle's film (``stabkit/examples/spindle.toml``: wave bearing in air, centred
journal) is solved once per speed, at the whirl ratios of
:meth:`stabkit.JournalBearing.impedance_model` (0 and 16 log-spaced from 0.05 to 2), and
:func:`stabkit.film.impedance.fit_impedance` fits it to the model's target error (2e-3).
Two figures, each a median after a warm-up:

1. one film, at the design speed 500,000 rpm (median of 21 fits);
2. the films of the 25 speeds of the spindle's Campbell diagram, 25,000 to 1,500,000 rpm
   (sum over the speeds of the median of 3 fits each), with the element count and the fit
   error of every speed, so that two versions can be compared speed by speed.

Run it with ``PYTHONPATH=<another checkout>`` to measure another version of the fit on the
same films (the film solves are not timed).
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from bench_map import calibration_line

from stabkit.design import load_design
from stabkit.examples import bundled_example
from stabkit.film.impedance import fit_impedance
from stabkit.study import Study

RPM = np.pi / 30
RATIOS = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
TARGET = 2e-3                       # JournalBearing.impedance_model's default


def film_data(speeds_rpm) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """(speed [rpm], whirl frequencies [rad/s], impedance [N/m]) of the spindle's film."""
    system = Study(load_design(bundled_example("spindle"))).speed_system
    where = ({"load": system.load} if system.load is not None
             else {"eccentricity": system.eccentricity})
    out = []
    for n in speeds_rpm:
        w = n * RPM
        out.append((n, RATIOS * w, system.bearing.impedance(w, RATIOS, **where)))
    return out


def timed_fit(nu, Z, repeats: int) -> tuple[float, object]:
    fit_impedance(nu, Z, tol=TARGET)                 # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        model = fit_impedance(nu, Z, tol=TARGET)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), model


def main() -> None:
    (n0, nu0, Z0), = film_data([500000.0])
    t_one, model = timed_fit(nu0, Z0, 21)
    print("bundled spindle's gas film, 17 whirl ratios, target fit error 2e-3")
    print(f"  one film at {n0:,.0f} rpm (median of 21):   {t_one * 1e3:7.2f} ms; "
          f"{model.poles.size} elements, fit error {model.fit_error:.4e}")
    speeds = np.linspace(25000.0, 1500000.0, 25)
    total, rows = 0.0, []
    for n, nu, Z in film_data(speeds):
        t, model = timed_fit(nu, Z, 3)
        total += t
        rows.append((n, model.poles.size, model.fit_error, t))
    met = sum(err <= TARGET for _, _, err, _ in rows)
    print(f"  25 films, 25,000 to 1,500,000 rpm (sum of medians of 3): {total:6.3f} s; "
          f"{met} of 25 meet the target, {sum(r[1] for r in rows)} elements in all")
    print("    rpm        elements  fit error   time [ms]")
    for n, k, err, t in rows:
        print(f"    {n:>9,.0f}  {k:8d}  {err:9.3e}  {t * 1e3:9.2f}")
    print(calibration_line())


if __name__ == "__main__":
    main()
