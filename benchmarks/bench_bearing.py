"""Speed of equilibrium plus the eight coefficients of a two-axial-groove bearing.

Run:  python benchmarks/bench_bearing.py [--ross /work/ross-venv/bin/python]

Case: L/D = 1/2 (D = 100 mm, L = 50 mm), c = 100 um, mu = 0.02 Pa s, 3000 rpm, vertical load
2500 N (S = 0.5, eps about 0.5), 20 deg grooves at the horizontal split. Prints the median
wall time of stabkit at its default grid (a new JournalBearing each repeat: grid, solve,
equilibrium by Newton and the perturbation coefficients), the accuracy of eps, attitude and
the coefficients against stabkit on a 4 x finer grid, and, when a ROSS 3.x environment is
given, ROSS's time and accuracy on the same case measured in the same run
(benchmarks/ross_reference.py runs in that environment; ROSS is not a dependency).
The machine's calibration figure (the python-control per-point loop of bench_map.py, about
2.65 ms on an idle machine) is printed beside it, so that figures from a busy machine can be
scaled. Target (issue 15): at most 5 ms, and at least 30 times faster than ROSS at equal or
better accuracy.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from bench_map import calibration_line
from stabkit import BearingGeometry, JournalBearing, Oil

CASE = dict(D=0.1, L=0.05, c=100e-6, mu=0.02, rpm=3000.0, load=2500.0, groove_deg=20.0)


def stabkit_solve(grid=None):
    g = BearingGeometry.axial_groove(CASE["L"], CASE["D"], CASE["c"],
                                     groove_width=np.radians(CASE["groove_deg"]))
    bearing = JournalBearing(g, Oil(CASE["mu"]), **({"grid": grid} if grid else {}))
    speed = CASE["rpm"] * np.pi / 30
    eq = bearing.equilibrium((0.0, -CASE["load"]), speed)
    return eq


def summary(eps, attitude_deg, K, C):
    return {"eps": float(eps), "attitude_deg": float(attitude_deg),
            "K": np.asarray(K, float).tolist(), "C": np.asarray(C, float).tolist()}


def errors(result: dict, ref: dict) -> dict:
    """Errors against the reference: eps, attitude [deg], and the largest coefficient error
    relative to the largest coefficient of each matrix."""
    K, C = np.array(result["K"]), np.array(result["C"])
    Kr, Cr = np.array(ref["K"]), np.array(ref["C"])
    return {"eps": abs(result["eps"] - ref["eps"]),
            "attitude_deg": abs(result["attitude_deg"] - ref["attitude_deg"]),
            "K": float(np.abs(K - Kr).max() / np.abs(Kr).max()),
            "C": float(np.abs(C - Cr).max() / np.abs(Cr).max())}


ROSS_GRIDS = "40x20x20,60x30x20,60x30x30"   # per land, between its default and fine grids


def run_ross(python: str) -> dict:
    script = Path(__file__).with_name("ross_reference.py")
    args = [python, str(script), "--cases", "two_axial_groove", "--D", str(CASE["D"]),
            "--L", str(CASE["L"]), "--c", str(CASE["c"]), "--mu", str(CASE["mu"]),
            "--rpm", str(CASE["rpm"]), "--load", str(CASE["load"]),
            "--groove-deg", str(CASE["groove_deg"]), "--grids", ROSS_GRIDS]
    out = subprocess.run(args, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def ross_at_equal_accuracy(case: dict, ref: dict, ours_errors: dict, t_ours: float) -> None:
    """Print every ROSS grid against stabkit's reference ``ref`` and against ROSS's own finest grid,
    and the cheapest ROSS grid whose own discretisation error (its difference from its
    finest grid, which flatters ROSS: the finest grid has an error of its own) is at most
    stabkit's default-grid error in eps, attitude, K and C."""
    grids = [("default_grid", case["default_grid"]), *case["more_grids"].items(),
             ("fine_grid", case["fine_grid"])]
    finest = case["fine_grid"]["polished"]
    finest = summary(finest["eps"], finest["attitude_deg"], finest["K"], finest["C"])
    equal = None
    for name, grid in grids:
        r = grid["polished"]
        res = summary(r["eps"], r["attitude_deg"], r["K"], r["C"])
        t = grid["wall_time_s"]["median"]
        cells = grid["grid_per_land"]
        own = errors(res, finest)
        if equal is None and all(own[k] <= ours_errors[k] for k in own):
            equal = (name, t)
        print(f"  ROSS {cells['total_ex_film']:>3} x {cells['total_ez_film']:>2} x "
              f"{cells['total_ey_film']:>2} per land ({name}): {t * 1e3:7.1f} ms median, "
              f"{t / t_ours:6.1f} x stabkit; errors "
              f"{json.dumps({k: round(v, 5) for k, v in errors(res, ref).items()})}; "
              f"against ROSS's finest grid "
              f"{json.dumps({k: round(v, 5) for k, v in own.items()})}")
    name, t = equal
    print(f"  ROSS at equal or better accuracy than stabkit's default grid (its own error at "
          f"most {json.dumps({k: round(v, 5) for k, v in ours_errors.items()})}): "
          f"the {name.replace('_', ' ')} or finer, {t * 1e3:.1f} ms: "
          f"{t / t_ours:.1f} x stabkit (target >= 30 x)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ross", help="python of a ROSS 3.x virtual environment")
    ap.add_argument("--repeats", type=int, default=31)
    args = ap.parse_args()
    stabkit_solve()                                     # import and first-call costs
    times, eq = [], None
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        eq = stabkit_solve()
        times.append(time.perf_counter() - t0)
    fine = stabkit_solve(grid=(576, 48))
    ref = summary(fine.eccentricity_ratio, np.degrees(fine.attitude_angle), fine.K, fine.C)
    ours = summary(eq.eccentricity_ratio, np.degrees(eq.attitude_angle), eq.K, eq.C)
    t_ours = statistics.median(times)
    print("two-axial-groove bearing, L/D = 1/2, S = 0.5; reference: stabkit on 576 x 48")
    print(f"  {calibration_line()}")
    print(f"  stabkit default grid: {t_ours * 1e3:7.2f} ms median of {args.repeats} "
          f"(target <= 5 ms); eps {ours['eps']:.4f}, attitude {ours['attitude_deg']:.2f} deg")
    print(f"    errors: {json.dumps({k: round(v, 5) for k, v in errors(ours, ref).items()})}")
    print(f"  reference: eps {ref['eps']:.4f}, attitude {ref['attitude_deg']:.2f} deg")
    if not args.ross:
        print("  ROSS: not run (give --ross PYTHON of a ROSS 3.x environment)")
        return
    ross = run_ross(args.ross)
    print(f"  ROSS {ross['versions'].get('ross', '?')} (its own frame: {ross['frame'][:40]}...)")
    ross_at_equal_accuracy(ross["cases"]["two_axial_groove"], ref, errors(ours, ref), t_ours)


if __name__ == "__main__":
    sys.exit(main())
