"""ROSS 3.x reference values for stabkit's journal-bearing benchmark.

Run this with the ROSS virtual environment, never with stabkit's:

    ~/.pyenv/versions/3.13.0/bin/python -m venv /work/ross-venv
    /work/ross-venv/bin/pip install ross-rotordynamics==3.1.0
    /work/ross-venv/bin/python benchmarks/ross_reference.py [options] > ross.json

(3.1.0 with numpy 2.5.5 and scipy 1.18.1 was used when this was written.)
It does not import stabkit, and ROSS is not a dependency of stabkit.

For an isothermal (``thermal_type=None``), constant-viscosity, rigid,
flooded bearing under a vertical load it solves the equilibrium and the
eight synchronous coefficients with ROSS's fluid-film engine
(``ross.bearings.fluid_film``), at ROSS's default grid and at a finer one,
and prints one JSON document on stdout. Options override the case; a JSON
object on stdin (``--stdin``) overrides them too, e.g.
``echo '{"load": 3000}' | .../python ross_reference.py --stdin``.

Cases:
  two_axial_groove   PlainJournal, 2 lands of (180 - groove) deg centred at
                     90 and 270 deg: grooves at the horizontal split, load
                     vertical between them.
  plain_seam         PartialArcBearing, one land of 359.9 deg centred at
                     270 deg: a 360 deg bore with a 0.1 deg zero-pressure
                     seam at the top, inside the cavitated zone. This is
                     how ROSS 3.1 can emulate a finite plain bearing.
  plain_360_oilseal  PlainJournal with n_pads=1, pad_arc=360 deg. ROSS 3.1
                     treats an exact 360 deg land as an "oil seal": it drops
                     circumferential pressure flow (k_x = 0), i.e. the
                     short-bearing (Ocvirk) model with p >= 0: its eps and
                     attitude match Ocvirk's formulas, but its K does not
                     (kxy is ~4.6 times the derivative of its own force),
                     so polishing converges only linearly. Shown only for
                     completeness; not a finite-length reference.

Every grid is given per land: total_ex_film circumferential and
total_ez_film axial (over the whole length L) bilinear elements,
total_ey_film cross-film elements (nested trapezoid integrals of the
generalized Reynolds equation: even at constant viscosity they carry an
O(1/ny^2) error, 1 % in those integrals and 0.4 % in eps at ny = 10)
and total_ey_pad (thermal only).

Frame (ROSS fluid_film): x horizontal, y vertical up; the film angle theta
runs from +x towards +y and the journal surface moves towards increasing
theta (counter-clockwise). The load is fys_load = -W. F is the film force
on the journal; K_ij = -dF_i/dq_j and C_ij = -dF_i/d(dq_j/dt) with
q = (x, y) the journal centre, matrices [[xx, xy], [yx, yy]]. The attitude
angle runs from the load direction (-y) towards +x, the sense of rotation.

"native" is what one ROSS solve returns: its Newton search stops at a
force residual below 2e-3 W, and K is the Jacobian of the last iterate
before that. "polished" re-solves at fixed journal positions
(equilibrium_type="match_eccentricity") with Newton steps until the
residual is below 1e-9 W, so eps, attitude, K and C belong to one point.
"""

import argparse
import contextlib
import json
import math
import os
import statistics
import sys
import time
import warnings

import numpy as np


@contextlib.contextmanager
def _stdout_to_stderr():
    """ROSS's dependency ccp prints a REFPROP notice on stdout at import."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


with _stdout_to_stderr(), warnings.catch_warnings():
    warnings.simplefilter("ignore")
    import ross
    import scipy
    from ross.bearings.fixed_geometry import PartialArcBearing
    from ross.bearings.fluid_film import driver
    from ross.bearings.plain_journal import PlainJournal

# ROSS computes a convergence flag (hd_converged) but does not return it;
# copy it into the outputs without changing anything else.
_assemble_outputs = driver._assemble_outputs


def _assemble_outputs_with_flag(g, hp, reduced):
    out = _assemble_outputs(g, hp, reduced)
    out["hd_converged"] = [int(g.get("hd_converged", -1))]
    return out


driver._assemble_outputs = _assemble_outputs_with_flag

CASES = ("two_axial_groove", "plain_seam", "plain_360_oilseal")
SEAM_DEG = 0.1


def land_arc_deg(case, p):
    return {"two_axial_groove": 180.0 - p["groove_deg"],
            "plain_seam": 360.0 - SEAM_DEG,
            "plain_360_oilseal": 360.0}[case]


def build(case, p, grid, **extra):
    """Construct (and so solve) one ROSS bearing; grid=None keeps ROSS's."""
    lubricant = {  # equal viscosities at both temperatures: constant mu
        "liquid_viscosity1": p["mu"], "temperature1": 313.15,
        "liquid_viscosity2": p["mu"], "temperature2": 373.15,
        "liquid_density": p["rho"], "liquid_specific_heat": 1950.0,
        "liquid_thermal_conductivity": 0.13,
    }
    common = dict(
        n=0, journal_diameter=p["D"], radial_clearance=p["c"],
        pad_thickness=p["D"] / 4, speed=[p["rpm"] * math.pi / 30],
        fys_load=-p["load"], lubricant=lubricant,
        oil_supply_temperature=313.15, oil_flow_v=1e-3, thermal_type=None,
        **(grid or {}), **extra,
    )
    arc = math.radians(land_arc_deg(case, p))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if case == "plain_seam":
            return PartialArcBearing(pad_arc=arc, arc_center=1.5 * math.pi,
                                     pad_axial_length=[p["L"]], preload=0.0,
                                     **common)
        n_pads = 2 if case == "two_axial_groove" else 1
        return PlainJournal(pad_axial_length=p["L"], n_pads=n_pads,
                            pad_arc=arc, **common)


def state(b, p):
    """Equilibrium, coefficients and ROSS's convergence data of one solve."""
    o = b._results.outputs[0]
    w, c, omega = p["load"], p["c"], p["rpm"] * math.pi / 30
    K = [[b.kxx[0], b.kxy[0]], [b.kyx[0], b.kyy[0]]]
    C = [[b.cxx[0], b.cxy[0]], [b.cyx[0], b.cyy[0]]]
    residual = math.hypot(o["fx_hydro"][0], o["fy_hydro"][0] - w) / w
    return {
        "eps": o["eccentricity"][0],
        "attitude_deg": math.degrees(o["attitude"][0]),
        "x_over_c": o["xj_cb"][0], "y_over_c": o["yj_cb"][0],
        "K": K, "C": C,
        "K_bar": (np.array(K) * c / w).tolist(),  # K c / W
        "C_bar": (np.array(C) * c * omega / w).tolist(),  # C c omega / W
        "ross_convergence": {
            "hd_converged": o["hd_converged"][0],
            "force_residual_over_W": residual,
            "non_convergence_message": o["non_convergence"][0],
            "sommerfeld_ross": o["x_som_m"][0],
        },
    }


def polish(case, p, grid, x, y, tol=1e-9, max_steps=10):
    """Newton on fixed-position ROSS solves until |F_film + F_load| < tol W."""
    for step in range(max_steps + 1):
        b = build(case, p, grid, equilibrium_type="match_eccentricity",
                  initial_position=(x, y))
        o = b._results.outputs[0]
        r = np.array([o["fx_hydro"][0], o["fy_hydro"][0] - p["load"]])
        if np.hypot(*r) < tol * p["load"]:
            break
        K = np.array([[b.kxx[0], b.kxy[0]], [b.kyx[0], b.kyy[0]]])
        dx, dy = np.linalg.solve(K, r) / p["c"]  # F(q + d) = F(q) - K d
        x, y = x + dx, y + dy
    out = state(b, p)
    residual = float(np.hypot(*r)) / p["load"]
    out["ross_convergence"] = {"newton_steps": step, "converged": residual < tol,
                               "force_residual_over_W": residual}
    return out


def run_grid(case, p, grid):
    build(case, p, grid)  # warm-up (numba JIT and caches)
    times = []
    for _ in range(p["repeats"]):
        t0 = time.perf_counter()
        b = build(case, p, grid)
        times.append(time.perf_counter() - t0)
    native = state(b, p)
    mesh = {k: int(getattr(b, k)) for k in
            ("total_ex_film", "total_ez_film", "total_ey_film", "total_ey_pad")}
    return {
        "grid_per_land": mesh,
        "n_lands": int(b.n_pads),
        "wall_time_s": {"median": statistics.median(times), "min": min(times),
                        "repeats": p["repeats"]},
        "native": native,
        "polished": polish(case, p, grid, native["x_over_c"], native["y_over_c"]),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--D", type=float, default=0.1, help="journal diameter, m")
    ap.add_argument("--L", type=float, default=0.05, help="length, m")
    ap.add_argument("--c", type=float, default=100e-6, help="radial clearance, m")
    ap.add_argument("--mu", type=float, default=0.02, help="viscosity, Pa s")
    ap.add_argument("--rho", type=float, default=870.0, help="density, kg/m3")
    ap.add_argument("--rpm", type=float, default=3000.0)
    ap.add_argument("--load", type=float, default=2500.0, help="vertical load W, N")
    ap.add_argument("--groove-deg", type=float, default=20.0)
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--fine-dtheta-deg", type=float, default=2.0,
                    help="fine grid: circumferential element size")
    ap.add_argument("--fine-nz", type=int, default=40)
    ap.add_argument("--fine-ny", type=int, default=30,
                    help="cross-film elements; keep h_min/ny above ~1 um, "
                    "ROSS's absolute tolerances misbehave below")
    ap.add_argument("--grids", default="",
                    help="more grids per land between the default and the fine one, "
                    "e.g. 40x20x20,60x30x30 (circumferential x axial x cross-film)")
    ap.add_argument("--stdin", action="store_true",
                    help="read a JSON object of overrides from stdin")
    p = vars(ap.parse_args())
    if p.pop("stdin"):
        p.update(json.load(sys.stdin))

    omega = p["rpm"] * math.pi / 30
    result = {
        "versions": {"ross": ross.__version__, "numpy": np.__version__,
                     "scipy": scipy.__version__, "python": sys.version.split()[0]},
        "inputs": p,
        "sommerfeld": p["mu"] * (p["rpm"] / 60) * (p["D"] / 2 / p["c"]) ** 2
        / (p["load"] / (p["L"] * p["D"])),
        "frame": ("x horizontal, y vertical up, rotation counter-clockwise "
                  "(from +x to +y); load fys_load=-W; K_ij=-dF_i/dq_j, "
                  "C_ij=-dF_i/dqdot_j, F = film force on journal, "
                  "[[xx, xy], [yx, yy]]; attitude from -y towards +x"),
        "K_units": "N/m", "C_units": "N s/m",
        "nondimensional": "K_bar = K c / W, C_bar = C c omega / W, omega = %.6g rad/s" % omega,
        "cases": {},
    }
    for case in p["cases"].split(","):
        n_x = 2 * round(land_arc_deg(case, p) / p["fine_dtheta_deg"] / 2)
        fine = {"total_ex_film": n_x, "total_ez_film": p["fine_nz"],
                "total_ey_film": p["fine_ny"], "total_ey_pad": 10}
        more = {}
        for text in filter(None, p["grids"].split(",")):
            nx, nz, ny = (int(v) for v in text.split("x"))
            more[text] = {"total_ex_film": nx, "total_ez_film": nz, "total_ey_film": ny,
                          "total_ey_pad": 10}
        result["cases"][case] = {"land_arc_deg": land_arc_deg(case, p), "more_grids": {}}
        for name, grid in (("default_grid", None), *more.items(), ("fine_grid", fine)):
            print(f"{case} {name} ...", file=sys.stderr, flush=True)
            target = result["cases"][case] if grid is None or grid is fine else \
                result["cases"][case]["more_grids"]
            target[name] = run_grid(case, p, grid)
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
