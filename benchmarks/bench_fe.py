"""FE rotor of the seed paper: modes, Campbell diagram, python-control models.

Run:  python benchmarks/bench_fe.py

The rotor: 700 mm x 15 mm steel shaft, 18 Timoshenko elements (76 dofs), a 94.7 mm x 47 mm
disk at node 6, films (1 MN/m, 200 N s/m, cross-coupled 0.2 MN/m) at nodes 2 and 16. Medians
of 5 runs of: the modes at one speed (152 states), a Campbell diagram over 50 speeds on the
pinned rotor, the interconnected python-control model (full and reduced to 8 pinned modes
per plane) and its eigenvalues (python-control's ``poles``, timed on one BLAS thread and on
the default threads: on a busy 2-core machine multithreaded LAPACK is far slower for these
few-hundred-state problems; ``fe_rotor_modes`` runs on one thread itself). Then the bundled
flexible rotor over speed (``Study.threshold``, medians of 3 after a warm-up): films at
each speed's static equilibrium, threshold search and Campbell diagram. Last the machine's
calibration figure (the python-control per-point loop of bench_map.py, about 2.65 ms on the
quiet machine) to scale figures from a busy one.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
from threadpoolctl import threadpool_limits

from bench_map import calibration_line

from stabkit import FilmCoefficients
from stabkit.design import load_design
from stabkit.examples import bundled_example
from stabkit.fe import Disk, FERotor
from stabkit.fe_modes import fe_campbell, fe_rotor_modes
from stabkit.study import Study
from stabkit.models import fe_rotor_bearing_model
from stabkit.progress import show_progress

ROTOR = FERotor.uniform(0.7, 0.015, 18, beta=1e-5,
                        disks=[Disk.from_geometry(6, 0.0947, 0.047, inner_diameter=0.015)])
FILM = FilmCoefficients.isotropic(1e6, 2e5, 200.0)
FILMS = {2: FILM, 16: FILM}
SPEED = 2 * np.pi * 50


def timed(fn, runs: int = 5) -> tuple[float, object]:
    times, out = [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    show_progress(False)
    t, modes = timed(lambda: fe_rotor_modes(ROTOR, SPEED, pinned=(2, 16)))
    print(f"modes, pinned at nodes 2 and 16 (152 states): {t * 1e3:7.1f} ms; first "
          f"{modes.frequencies[:2].round(2)} Hz")
    speeds = np.linspace(0, 2 * np.pi * 80, 50)
    t, campbell = timed(lambda: fe_campbell(ROTOR, speeds, pinned=(2, 16), count=6))
    print(f"Campbell, 50 speeds:                          {t * 1e3:7.1f} ms "
          f"({t / speeds.size * 1e3:.2f} ms per speed); forward critical speeds "
          f"{(campbell.critical_speeds() / 2 / np.pi).round(2)} Hz")
    for modal in (None, 8):
        t, model = timed(lambda m=modal: fe_rotor_bearing_model(ROTOR, SPEED, FILMS,
                                                                modal=m))
        with threadpool_limits(limits=1, user_api="blas"):
            te, poles = timed(model.poles)
        tm, _ = timed(model.poles)
        least = poles[np.argmin(-poles.real / np.abs(poles))]
        print(f"films at nodes 2, 16, modal={modal!s:>4} ({model.nstates:3d} states): build "
              f"{t * 1e3:6.1f} ms, eigenvalues {te * 1e3:6.1f} ms (default threads "
              f"{tm * 1e3:6.1f} ms); least damped {least.imag / 2 / np.pi:.2f} Hz, "
              f"zeta {-least.real / abs(least):.4f}")
    design = load_design(bundled_example("viana2022"))
    Study(design).threshold()                                       # warm-up
    t, flex = timed(lambda: Study(design).threshold(), runs=3)
    print(f"flexible rotor over speed (stabkit/examples/viana2022.toml, films on their own "
          f"192 x 12 grid at {len(flex.system.models)} speeds, threshold and 27-speed "
          f"Campbell): {t:6.2f} s; onset {flex.threshold.speed * 30 / np.pi:,.0f} rpm, "
          f"critical speeds {(flex.critical_speeds / 2 / np.pi).round(2)} Hz")
    print(calibration_line())


if __name__ == "__main__":
    main()
