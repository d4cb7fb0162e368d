"""Oil-film solver in limits where the answer is known exactly."""

import warnings

import numpy as np
import pytest

from stabkit import BearingGeometry
from stabkit.film.incompressible import ReynoldsProblem, coefficients_at

MU, SPEED, L, D, C = 0.02, 100.0, 0.05, 0.1, 100e-6       # Pa s, rad/s, m, m, m
GRID = (36, 6)


def test_centred_plain_bore_holds_the_end_pressure():
    """A centred journal has H = 1 everywhere, so the rotation generates no pressure: the
    film of an ungrooved bore is the end pressure, uniform, and carries no load."""
    p_end = 2e4
    sol = ReynoldsProblem(BearingGeometry.plain(L, D, C), MU, SPEED, *GRID,
                          end_pressure=p_end).solve(0.0, 0.0)
    np.testing.assert_allclose(sol.pressure, p_end, rtol=1e-12)
    assert np.abs(sol.force).max() < 1e-9 * p_end * L * D


def test_turbulence_model_is_laminar_below_the_vortex_onset():
    """Handbook transition rule: laminar (G = 1/12) for Re <= 41.2 sqrt(R/c), here 921; the
    largest local Re_h = rho omega R h / mu is about 35, so the film with the turbulence
    model is the laminar film to round-off."""
    g = BearingGeometry.axial_groove(L, D, C)
    turbulent = ReynoldsProblem(g, MU, SPEED, *GRID, density=870.0)
    assert turbulent.reynolds_number * 1.7 < 41.2 * np.sqrt(D / 2 / C)
    laminar = ReynoldsProblem(g, MU, SPEED, *GRID)
    e = (0.3, -0.5)
    a, Ka, Ca = coefficients_at(turbulent, *e)
    b, Kb, Cb = coefficients_at(laminar, *e)
    np.testing.assert_allclose(a.force, b.force, rtol=1e-13)
    np.testing.assert_allclose(Ka, Kb, rtol=1e-12, atol=1e-12 * np.abs(Kb).max())


def test_feed_line_bore_centred():
    """Fed at its largest film and centred, the feed line has no direction; the
    coefficients are still those of a film (finite)."""
    problem = ReynoldsProblem(BearingGeometry.plain(L, D, C, feed_at_max_film=True), MU,
                              SPEED, *GRID)
    _, K, Cm = coefficients_at(problem, 0.0, 0.0)
    assert np.all(np.isfinite(K)) and np.all(np.isfinite(Cm))


@pytest.mark.parametrize("e", [(0.5, -0.5), (0.1, -0.8)])
def test_film_boundary_placement_is_warning_free(e):
    """Placing the film boundary divides by pressure differences that vanish in cavitated
    rows; those rows are masked, and no floating-point warning escapes."""
    problem = ReynoldsProblem(BearingGeometry.axial_groove(L, D, C), MU, SPEED, 72, 8)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sol, K, _ = coefficients_at(problem, *e)
    assert sol.cavitated.any() and np.all(np.isfinite(K))


def test_gas_film_at_a_vanishing_bearing_number_is_the_incompressible_film():
    """As Lambda -> 0 the gas film's gauge pressure is the incompressible full film
    (pressure far above cavitation: ambient ends at p_a); the difference is the
    compressibility, of order (p - p_a) / p_a ~ Lambda P = 1e-4 here, so within 1e-3. At
    this Lambda the cell Peclet number (6e-5) takes the series branch of the exponential
    fitting."""
    from stabkit.film.compressible import GasFilmProblem

    g = BearingGeometry.plain(0.012, 0.012, 6e-6)
    gas = GasFilmProblem(g, 1.85e-5, 0.3, n_theta=36, n_z=6)
    assert gas.bearing_number * 2 * np.pi / 36 < 1e-4
    oil = ReynoldsProblem(g, 1.85e-5, 0.3, 36, 6, end_pressure=gas.ambient_pressure)
    e = (0.3, -0.2)
    incompressible = oil.solve(*e)
    assert not incompressible.cavitated.any()
    np.testing.assert_allclose(gas.solve(*e).force, incompressible.force, rtol=1e-3)
