"""The FE rotor against textbook examples, closed forms and its own python-control model,
for docs/validation.md.

* Friswell, Penny, Garvey and Lees, Dynamics of Rotating Machines (2010), Examples 5.9.1,
  5.9.5 and 5.9.9: the cases of stabkit.validation.fe.
* Mesh convergence: the pinned Euler-Bernoulli shaft (Blevins 1979, table 8-1) and the
  thick pinned Timoshenko shaft (frequency equation of the Timoshenko beam for sine modes).
* The interconnected python-control model of the rotor on its film blocks against the
  modes of the assembled M, C + Omega G, K.

Run by ``python scripts/make_validation.py`` (``--only-fe`` rewrites this section).
"""

from __future__ import annotations

import numpy as np

HEADING = "## The FE rotor: textbook examples and mesh convergence"
RPM = np.pi / 30
MATERIAL = (2.0e11, 7800.0, 0.3)        # E [Pa], rho [kg/m^3], nu [-]

def _material():
    from ...fe import Material

    E, rho, nu = MATERIAL
    return Material(E, rho, poisson_ratio=nu)


def _timoshenko_pinned(n: int, L: float, d: float) -> float:
    """First root of the Timoshenko frequency equation of sine mode n [rad/s]."""
    from ...fe import cowper_shear_coefficient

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
    from ...fe import FERotor
    from ...fe_modes import fe_rotor_modes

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
        f = np.array([x.mode.natural_freq for x in fe_rotor_modes(rotor, 0.0, pinned=(0, n)).modes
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
    from ...fe import LinearBearing
    from ...fe_modes import fe_rotor_modes
    from ...film.coefficients import FilmCoefficients
    from ...models import fe_rotor_bearing_model
    from ..fe import example

    rotor, _ = example("5.9.1")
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


def section() -> list[dict]:
    """The blocks of the section: the Friswell cases of stabkit.validation.fe, the mesh
    convergence and the control-model check."""
    from ..render import markdown as md

    return [md([HEADING, "",
                "Friswell et al. (2010), Examples 5.9.1 (two disks on 1 MN/m bearings), 5.9.5 "
                "(the same with 3 kN s/m bearing damping) and 5.9.9 (an overhung disk, strong "
                "gyroscopic splitting): the first six frequencies of stabkit's Timoshenko "
                "rotor (6 elements, the book's data), cases `friswell2010/...` of "
                "`stabkit.validation`, against the values of ROSS's test suite for the same "
                "examples, since the book's tables were not at hand.", ""]),
            {"cases": "friswell2010/"},
            md(["Mesh convergence, pinned-pinned shaft, the first two bending frequencies "
                "against the closed forms (error relative to the exact value; the order is "
                "log2 of the error ratio when the elements are halved):", "",
                "Euler-Bernoulli elements, 1 m x 20 mm (Blevins 1979, table 8-1): fourth "
                "order, as cubic elements with a consistent mass give.", "",
                "| elements | error, mode 1 | error, mode 2 | observed order |",
                "|---|---|---|---|", *_convergence(1.0, 0.02, False), "",
                "Timoshenko elements, a thick 1 m x 200 mm shaft (L/d = 5; the frequency "
                "equation of the Timoshenko beam for sine modes): second order, the shear "
                "strain being constant in each element.", "",
                "| elements | error, mode 1 | error, mode 2 | observed order |",
                "|---|---|---|---|", *_convergence(1.0, 0.2, True), "",
                _control_check(), ""])]
