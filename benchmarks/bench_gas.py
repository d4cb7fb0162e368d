"""Speed of the gas-film solver on the seed's wave bearing.

Run:  python benchmarks/bench_gas.py

Waumans et al. (2011) wave bearing (r = 3 mm, L = 6 mm, c = 10 um, a_w = 5 um, three waves,
36 deg relief grooves), air at 20 C. Prints the median time of one equilibrium (the 3.335 g
rotor's weight) plus the coefficients at (500 000 rpm, nu = omega/2) at the default grid, and
of a table of 20 speeds x 5 whirl ratios. Targets: at most 0.2 s and 5 s on a 2-core machine.
Also the film part of the bundled spindle's threshold from scratch (benchmarks/
bench_threshold.py): the centred film and its impedance at the 17 whirl ratios of the
rational fit at each of the search's 8 starting speeds (no target of its own; the threshold's
is 0.3 s).
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from bench_map import calibration_line

from stabkit import BearingGeometry, JournalBearing
from stabkit.fluids import Gas

GEOMETRY = BearingGeometry.wave(6e-3, 6e-3, 10e-6, 5e-6, groove_position=1.0)
LOAD = (0.0, -3.335e-3 * 9.81)


def one_point() -> None:
    bearing = JournalBearing(GEOMETRY, Gas.air())
    w = 500000 * np.pi / 30
    eq = bearing.equilibrium(LOAD, w)
    bearing.coefficients(w, 0.5 * w, eccentricity=eq.eccentricity)


def table() -> None:
    bearing = JournalBearing(GEOMETRY, Gas.air())
    speeds = np.linspace(100000, 1200000, 20) * np.pi / 30
    bearing.frequency_table(speeds, [0.0, 0.25, 0.5, 0.75, 1.0], load=LOAD)


def threshold_films() -> None:
    bearing = JournalBearing(GEOMETRY, Gas.air())
    ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
    for w in np.geomspace(20000, 1500000, 8) * np.pi / 30:
        bearing.impedance(w, ratios, eccentricity=(0.0, 0.0))


def median_time(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    grid = JournalBearing(GEOMETRY, Gas.air()).grid
    print(f"seed's wave bearing, air, default grid {grid[0]} x {grid[1]}")
    print(f"  equilibrium + coefficients at one (speed, nu): "
          f"{median_time(one_point, 7) * 1e3:7.1f} ms (target <= 200 ms)")
    print(f"  table, 20 speeds x 5 whirl ratios:           "
          f"{median_time(table, 3):7.2f} s  (target <= 5 s)")
    print(f"  threshold's films, 8 speeds x 17 whirl ratios: "
          f"{median_time(threshold_films, 7) * 1e3:5.0f} ms")


if __name__ == "__main__":
    main()
    print(calibration_line())
