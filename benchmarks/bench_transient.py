"""Time integration of the seed paper's rotor (Viana et al. 2022) on its lobed oil bearings.

Run:  python benchmarks/bench_transient.py [--cases elliptical:0.25 three_lobe:0.8 ...]
                                           [--repeats 3] [--accuracy] [--figure orbits.png]

The rotor of :mod:`stabkit.examples.viana2022` at 35 Hz (next to its first bending mode)
with the 3 g x 37 mm unbalance, from rest in the static equilibrium, one second of simulated
time with the automatic step (the step error of the linear orbit at most 1 %). For each
bearing (elliptical and three-lobe, preload 0.25 and 0.8; film grid
``stabkit.fe_films.TRANSIENT_GRID``) it prints the median wall time over ``--repeats`` runs, after a
warm-up revolution, of the nonlinear run (a Reynolds solve with the squeeze term at both
bearings in every Newton iteration) and of the linear run (the eight coefficients at the
equilibrium), the Newton evaluations per step and the orbit at bearing 1 over the last ten
revolutions, with the machine's calibration figure (the python-control per-point loop of
benchmarks/bench_map.py, about 2.65 ms per point on the idle 2-core machine).
Targets: nonlinear at most 60 s, linear at most 2 s per simulated second; issue 15: the
nonlinear run of the first case at most 6 s on the idle machine.

``--accuracy`` adds, for the first case, the nonlinear orbit over 0.1 s on finer film grids
(with the same step) and with half the step: the change of the last revolution at bearing 1
over the orbit's size;
``--figure`` saves the linear and nonlinear orbits and full spectra of the first case.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from stabkit.examples import viana2022
from stabkit.progress import show_progress
from stabkit.spectrum import plot_comparison
from stabkit.fe_films import TRANSIENT_GRID

from bench_map import calibration_line

SPEED_HZ = 35.0
DURATION = 1.0
CASES = ("elliptical:0.25", "elliptical:0.8", "three_lobe:0.25", "three_lobe:0.8")


def case(text: str) -> tuple[str, float]:
    kind, preload = text.split(":")
    return kind, float(preload)


def run(kind: str, preload: float, linear: bool, duration: float = DURATION, grid=None,
        steps=None, repeats: int = 1):
    """The last result and the median wall time [s] of ``repeats`` runs after a warm-up
    revolution."""
    model = viana2022.model(kind, preload, SPEED_HZ, grid=grid or TRANSIENT_GRID)
    model.equilibrium()
    model.simulate(1.0 / SPEED_HZ, linear=linear, steps_per_revolution=steps)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = model.simulate(duration, linear=linear, steps_per_revolution=steps)
        times.append(time.perf_counter() - t0)
    return result, statistics.median(times)


def film_reference(kind: str, preload: float) -> float:
    """Median time of one film evaluation (solve with the squeeze term and perturbation) at
    bearing 1's equilibrium [s]: the machine's speed for the film work, to compare runs."""
    model = viana2022.model(kind, preload, SPEED_HZ)
    j = viana2022.BEARING_NODES[0]
    problem, e = model.problems[j], model.equilibrium().eccentricity[j]
    active = problem.solve(*e).cavitated.ravel()
    times = []
    for k in range(200):
        t0 = time.perf_counter()
        sol = problem.solve(e[0] + 1e-3 * np.sin(k), e[1], 1e-4, -1e-4, active=active)
        sol.state.perturbation(boundary=False)
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def describe(result, wall: float) -> str:
    o = result.orbit(viana2022.BEARING_NODES[0], 10)
    p = o.spectrum().peaks((-2, -1, 1, 2))
    peaks = ", ".join(f"{k:+g}x {v * 1e6:.3g}" for k, v in p.items())
    return (f"{result.label:>9}: {wall:6.2f} s  N = {result.steps_per_revolution} "
            f"(step error {result.step_error:.2%}), {result.iterations.size} steps, "
            f"Newton {result.iterations.mean():.2f} mean / {result.iterations.max()} max, "
            f"{result.film_solves} film solves, local error <= "
            f"{result.local_error.max() * 1e9:.3g} nm; bearing 1: amplitude "
            f"{o.amplitude * 1e6:.3g} um, periodicity {o.periodicity:.2g}, [um] {peaks}")


def change(a, b) -> float:
    """max |z_a - z_b| over b's orbit size at bearing 1 (last revolution, b's samples)."""
    j = viana2022.BEARING_NODES[0]
    oa, ob = a.orbit(j, 1), b.orbit(j, 1)
    step = oa.time.size // ob.time.size
    za, zb = (oa.x + 1j * oa.y)[::step], ob.x + 1j * ob.y
    return float(np.abs(za - zb).max() / np.abs(zb - zb.mean()).max())


def accuracy(kind: str, preload: float) -> None:
    print(f"accuracy, {kind} preload {preload:g}, nonlinear, 0.1 s at {SPEED_HZ:g} Hz:")
    base, wall = run(kind, preload, False, 0.1)
    n = base.steps_per_revolution
    print(f"  grid {TRANSIENT_GRID[0]} x {TRANSIENT_GRID[1]}, N = {n}: {wall:.1f} s")
    for grid in ((96, 8), (192, 12)):
        r, wall = run(kind, preload, False, 0.1, grid=grid, steps=n)
        print(f"  grid {grid[0]} x {grid[1]}: orbit change {change(base, r):.2%} "
              f"({wall:.1f} s)")
    half, wall = run(kind, preload, False, 0.1, steps=2 * n)
    print(f"  half step (N = {2 * n}): orbit change {change(half, base):.2%} ({wall:.1f} s)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", default=CASES, type=str)
    parser.add_argument("--repeats", default=3, type=int)
    parser.add_argument("--accuracy", action="store_true")
    parser.add_argument("--figure", default=None)
    args = parser.parse_args()
    show_progress(False)
    cases = [case(c) for c in args.cases]
    print(f"paper rotor at {SPEED_HZ:g} Hz, {DURATION:g} s simulated, film grid "
          f"{TRANSIENT_GRID[0]} x {TRANSIENT_GRID[1]} (targets: nonlinear <= 60 s, "
          f"linear <= 2 s), median of {args.repeats}")
    first = {}
    for kind, preload in cases:
        print(f"{kind}, preload {preload:g} (one film evaluation "
              f"{film_reference(kind, preload) * 1e3:.2f} ms):")
        for linear in (True, False):
            result, wall = run(kind, preload, linear, repeats=args.repeats)
            print("  " + describe(result, wall))
            if (kind, preload) == cases[0]:
                first[result.label] = result.orbit(viana2022.BEARING_NODES[0], 10)
    if args.accuracy:
        accuracy(*cases[0])
    if args.figure:
        fig = plot_comparison(first, clearance=True)
        fig.suptitle(f"{cases[0][0]}, preload {cases[0][1]:g}, {SPEED_HZ:g} Hz, bearing 1, "
                     f"{DURATION:g} s from rest (last 10 revolutions)", fontsize=10)
        fig.savefig(args.figure, dpi=120)
        print(f"figure: {args.figure}")
    print(calibration_line())


if __name__ == "__main__":
    main()
