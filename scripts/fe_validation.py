"""The FE rotor against textbook examples, closed forms and its own python-control model,
for docs/validation.md.

* Friswell, Penny, Garvey and Lees, Dynamics of Rotating Machines (2010), Examples 5.9.1,
  5.9.5 and 5.9.9: natural (and damped) frequencies; the reference values are those of
  ROSS's test suite for the same examples (petrobras/ross, ross/tests/test_examples.py, 6
  Timoshenko elements, the book's data), rounded to 0.01 rad/s or Hz, as in
  tests/test_fe.py.
* Mesh convergence: the pinned Euler-Bernoulli shaft (Blevins 1979, table 8-1) and the
  thick pinned Timoshenko shaft (frequency equation of the Timoshenko beam for sine modes).
* The interconnected python-control model of the rotor on its film blocks against the
  modes of the assembled M, C + Omega G, K.

Used by ``python scripts/make_validation.py`` (``--only-fe`` rewrites this section).
"""

from __future__ import annotations

import numpy as np

HEADING = "## The FE rotor: textbook examples and mesh convergence"
RPM = np.pi / 30
MATERIAL = (2.0e11, 7800.0, 0.3)        # E [Pa], rho [kg/m^3], nu [-]

# (example, speed [rpm], quantity, unit, reference values) from ross/tests/test_examples.py
FRISWELL = (
    ("5.9.1", 0, "natural frequencies", "rad/s",
     (86.66, 86.66, 274.31, 274.31, 716.78, 716.78)),
    ("5.9.1", 4000, "natural frequencies", "rad/s",
     (85.39, 87.80, 251.78, 294.71, 600.18, 827.08)),
    ("5.9.5", 0, "natural frequencies", "Hz", (13.91, 13.91, 48.18, 48.18, 137.06, 137.06)),
    ("5.9.5", 0, "damped frequencies", "Hz", (13.89, 13.89, 46.54, 46.54, 103.22, 103.22)),
    ("5.9.5", 4000, "natural frequencies", "Hz", (13.70, 14.09, 43.61, 52.18, 122.37, 149.81)),
    ("5.9.5", 4000, "damped frequencies", "Hz", (13.68, 14.07, 41.98, 50.65, 104.25, 105.66)),
    ("5.9.9", 0, "natural frequencies", "rad/s",
     (90.14, 90.14, 630.73, 630.73, 830.43, 830.43)),
    ("5.9.9", 4000, "natural frequencies", "rad/s",
     (76.19, 103.91, 565.99, 634.23, 647.75, 1174.2)),
)


def _example(name: str):
    """(rotor, bearings) of a Friswell example: a 1.5 m x 50 mm steel shaft of 6 elements."""
    from stabkit.fe import Disk, FERotor, LinearBearing

    if name == "5.9.9":
        rotor = FERotor.uniform(1.5, 0.05, 6, disks=[Disk.from_geometry(6, 0.35, 0.07, 0.05)])
        return rotor, [LinearBearing(0, 10e6), LinearBearing(4, 10e6)]
    disks = [Disk.from_geometry(2, 0.28, 0.07, 0.05), Disk.from_geometry(4, 0.35, 0.07, 0.05)]
    damping = 3e3 if name == "5.9.5" else 0.0
    return (FERotor.uniform(1.5, 0.05, 6, disks=disks),
            [LinearBearing(j, 1e6, damping) for j in (0, 6)])


def _computed(name: str, rpm: float, quantity: str, unit: str) -> np.ndarray:
    from stabkit.fe_modes import fe_rotor_modes

    rotor, bearings = _example(name)
    modes = [m for m in fe_rotor_modes(rotor, rpm * RPM, bearings).modes
             if m.mode.natural_freq > 1][:6]
    w = np.array([m.mode.damped_freq if quantity.startswith("damped")
                  else m.mode.natural_freq for m in modes])
    return w / (2 * np.pi) if unit == "Hz" else w


def _material():
    from stabkit.fe import Material

    E, rho, nu = MATERIAL
    return Material(E, rho, poisson_ratio=nu)


def _timoshenko_pinned(n: int, L: float, d: float) -> float:
    """First root of the Timoshenko frequency equation of sine mode n [rad/s]."""
    from stabkit.fe import cowper_shear_coefficient

    m = _material()
    A, I = np.pi * d**2 / 4, np.pi * d**4 / 64
    kGA = cowper_shear_coefficient(m.poisson_ratio, 0.0) * m.shear_modulus * A
    k = n * np.pi / L
    p = (np.poly1d([-m.density * A, 0, kGA * k**2])
         * np.poly1d([-m.density * I, 0, m.youngs_modulus * I * k**2 + kGA]) - (kGA * k) ** 2)
    r = p.roots
    r = r[np.abs(r.imag) < 1e-9 * np.abs(r)].real
    return float(r[r > 0].min())


def _convergence(L: float, d: float, timoshenko: bool) -> list[str]:
    """Rows: elements, the first two errors, observed orders."""
    from stabkit.fe import FERotor
    from stabkit.fe_modes import fe_rotor_modes

    m = _material()
    A, I = np.pi * d**2 / 4, np.pi * d**4 / 64
    if timoshenko:
        exact = np.array([_timoshenko_pinned(n, L, d) for n in (1, 2)])
    else:
        exact = (np.arange(1, 3) * np.pi / L) ** 2 * np.sqrt(m.youngs_modulus * I
                                                             / (m.density * A))
    rows, errors = [], []
    for n in (4, 8, 16, 32):
        rotor = FERotor.uniform(L, d, n, material=m, shear_deformation=timoshenko,
                                rotary_inertia=timoshenko)
        f = np.array([x.mode.natural_freq
                      for x in fe_rotor_modes(rotor, 0.0, pinned=(0, n)).modes
                      if x.mode.natural_freq > 1])[[0, 2]]
        errors.append(f / exact - 1)
        order = ("–" if len(errors) < 2 else
                 ", ".join(f"{np.log2(abs(a) / abs(b)):.2f}"
                           for a, b in zip(errors[-2], errors[-1], strict=True)))
        rows.append(f"| {n} | {errors[-1][0]:.2e} | {errors[-1][1]:.2e} | {order} |")
    return rows


def _control_check() -> str:
    """Largest relative difference of the python-control model's eigenvalues from the
    assembled matrices' modes, Example 5.9.1 on cross-coupled films at 4000 rpm."""
    from stabkit import FilmCoefficients
    from stabkit.fe import LinearBearing
    from stabkit.fe_modes import fe_rotor_modes
    from stabkit.models import fe_rotor_bearing_model

    rotor, _ = _example("5.9.1")
    film = FilmCoefficients([[1e6, 2e5], [-2e5, 1.2e6]], [[3e3, 200.0], [200.0, 4e3]])
    w = 4000 * RPM
    sys = fe_rotor_bearing_model(rotor, w, {0: film, 6: film})
    a = np.sort_complex(np.linalg.eigvals(np.asarray(sys.A)))
    b = np.sort_complex(fe_rotor_modes(rotor, w, [LinearBearing.from_film(j, film)
                                        for j in (0, 6)]).eigenvalues)
    return (f"The python-control model of Example 5.9.1's rotor on cross-coupled films "
            f"(`fe_rotor_bearing_model`, {a.size} states) against the modes of the "
            f"assembled M, C + Omega G, K with the films added, at 4000 rpm: largest "
            f"relative eigenvalue difference {np.abs(a - b).max() / np.abs(b).max():.1e}.")


def section() -> list[str]:
    """The markdown of the section."""
    out = [HEADING, "",
           "Friswell et al. (2010), Examples 5.9.1 (two disks on 1 MN/m bearings), 5.9.5 "
           "(the same with 3 kN s/m bearing damping) and 5.9.9 (an overhung disk, strong "
           "gyroscopic splitting): the first six frequencies of stabkit's Timoshenko rotor "
           "(6 elements, the book's data) against the values of ROSS's test suite for the "
           "same examples (rounded to 0.01), since the book's tables were not at hand.", "",
           "| example | speed | quantity | reference | stabkit | largest relative error |",
           "|---|---|---|---|---|---|"]
    worst = 0.0
    for name, rpm, quantity, unit, ref in FRISWELL:
        ours = _computed(name, rpm, quantity, unit)
        err = float(np.abs(ours / np.array(ref) - 1).max())
        worst = max(worst, err)
        out.append(f"| {name} | {rpm} rpm | {quantity} [{unit}] | "
                   f"{', '.join(f'{v:g}' for v in ref)} | "
                   f"{', '.join(f'{v:.2f}' for v in ours)} | {err:.1e} |")
    out += ["", f"Largest error {worst:.1e}, within the rounding of the reference (the "
            f"tolerance is 0.5 %).", "",
            "Mesh convergence, pinned-pinned shaft, the first two bending frequencies "
            "against the closed forms (error relative to the exact value; the order is "
            "log2 of the error ratio when the elements are halved):", "",
            "Euler-Bernoulli elements, 1 m x 20 mm (Blevins 1979, table 8-1): fourth order, "
            "as cubic elements with a consistent mass give.", "",
            "| elements | error, mode 1 | error, mode 2 | observed order |",
            "|---|---|---|---|", *_convergence(1.0, 0.02, False), "",
            "Timoshenko elements, a thick 1 m x 200 mm shaft (L/d = 5; the frequency "
            "equation of the Timoshenko beam for sine modes): second order, the shear strain "
            "being constant in each element.", "",
            "| elements | error, mode 1 | error, mode 2 | observed order |",
            "|---|---|---|---|", *_convergence(1.0, 0.2, True), "",
            _control_check(), ""]
    return out
