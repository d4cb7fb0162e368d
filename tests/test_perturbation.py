"""Perturbation coefficients of every bore against central differences of the film force.

The handbook's eq. 31 defines the coefficients as derivatives of the film force,
K_ij = -dF_i/dx_j and C_ij = -dF_i/dxdot_j. The linear perturbation of the discrete film
(``coefficients_at(..., boundary=False)``) is the exact derivative of the discrete force on
the cavitated set of the static solution, so it must agree with central differences of the
same discrete force (the full solver, started from that set) up to the differences' own
error, not up to a discretisation error:

- truncation: (h^2 / 6) F''' with h = 1e-5 of the clearance, about 1e-11 of |F|/c;
- round-off: the direct (Cholesky) solves give the force to about 1e-13 of |F|, divided
  by 2 h: about 1e-8 of |F|/c.

A tolerance of 1e-5 of the largest coefficient of each matrix is therefore a thousand
times the error of the check, and about a thousand times smaller than any error a wrong
term of the perturbation makes (a sign, a missing factor: of the order of the term itself).
The damping is linear in the velocity on a fixed cavitated set, so its differences are
exact up to round-off.

The gas film's static stiffness (the impedance at whirl ratio 0) is checked the same way
against central differences of the steady gas-film force; Newton stops at a residual of
1e-11, so the step is 1e-4 there (error about 1e-7 of |F|/c) with the same tolerance.

A feed line at the largest film (Raimondi and Boyd's condition) is a hole in the housing:
the handbook's eq. 31 shifts the journal in a bore that stays where it is, so the feed line
stays at the angle of the static position's largest film while the journal is shifted
(``feed_position`` of the solve). Earlier the coefficients turned the feed line with the
journal and were checked against differences that moved it; that is the derivative of the
static force as the equilibrium Newton sees it (``feed_follows=True``, checked as such), not
the dynamic coefficients.

The grids are small (36 x 6 cells): the identity holds on any grid. There is no rotation
direction option (angles are taken in the direction of rotation); a reversed shaft is the
mirrored bore.
"""

import numpy as np
import pytest

from stabkit import BearingGeometry, Gas, Groove, JournalBearing, Lobe
from stabkit.film.incompressible import ReynoldsProblem, coefficients_at, equilibrium

MU, SPEED, L, D, C = 0.02, 100.0, 0.05, 0.1, 100e-6       # Pa s, rad/s, m, m, m
GRID = (36, 6)
STEP = 1e-5                                                 # of the clearance
TOL = 1e-5                                                  # of the largest coefficient
P_SCALE = 6 * MU * SPEED * (D / 2 / C) ** 2                 # pressure scale p* [Pa]

GEOMETRIES = {
    "plain": BearingGeometry.plain(L, D, C),
    "plain, feed at largest film": BearingGeometry.plain(L, D, C, feed_at_max_film=True),
    "two axial grooves": BearingGeometry.axial_groove(L, D, C),
    "three axial grooves, supply pressure": BearingGeometry.axial_groove(
        L, D, C, grooves=3, first_groove=np.radians(30.0), supply_pressure=0.02 * P_SCALE),
    "partial arc": BearingGeometry.partial_arc(L, D, C, np.radians(200.0),
                                               np.radians(340.0)),
    "elliptical": BearingGeometry.elliptical(L, D, C, preload=0.5),
    "three-lobe": BearingGeometry.three_lobe(L, D, C, preload=0.4,
                                             groove_width=np.radians(15.0)),
    "four-lobe, load between pads": BearingGeometry.four_lobe(
        L, D, C, preload=0.3, first_lobe=-np.pi / 4, offset=0.6),
    "offset halves": BearingGeometry.offset_halves(L, D, C, preload=0.5),
    "wave": BearingGeometry.wave(L, D, C, amplitude=0.2 * C, groove_width=np.radians(20.0)),
}
# journal positions / c: below the centre and ahead of the load, clear of every bore
POSITIONS = [(0.25, -0.35), (-0.1, -0.2)]


def relative_error(A, B):
    return np.abs(A - B).max() / np.abs(B).max()


def central_differences(problem, e, active, feed_follows=False):
    """-dF/dx and -dF/dxdot by central differences of the solved force (handbook eq. 31),
    a feed line at the largest film held at the angle of e unless it follows."""
    c, w = problem.geometry.clearance, problem.omega_ref
    K, Cm = np.zeros((2, 2)), np.zeros((2, 2))
    feed = None if feed_follows else e
    for j in range(2):
        d = np.zeros(2)
        d[j] = STEP
        plus, minus = (problem.solve(*(e + s * d), active=active, feed_position=feed)
                       for s in (1, -1))
        # the check needs one cavitated set on both sides (a set change is a kink)
        assert np.array_equal(plus.cavitated, minus.cavitated)
        K[:, j] = -(plus.force - minus.force) / (2 * STEP * c)
        v = d * c * w
        fp = problem.solve(*e, *v, active=active).force
        fm = problem.solve(*e, *(-v), active=active).force
        Cm[:, j] = -(fp - fm) / (2 * STEP * c * w)
    return K, Cm


def check(problem, e, feed_follows=False):
    e = np.asarray(e, dtype=float)
    sol, K, Cm = coefficients_at(problem, *e, boundary=False, feed_follows=feed_follows)
    K_fd, C_fd = central_differences(problem, e, sol.cavitated.ravel(), feed_follows)
    assert relative_error(K, K_fd) < TOL
    assert relative_error(Cm, C_fd) < TOL
    return sol, K, Cm


@pytest.mark.parametrize("e", POSITIONS)
@pytest.mark.parametrize("name", list(GEOMETRIES))
def test_perturbation_is_the_derivative_of_the_force(name, e):
    sol, _, _ = check(ReynoldsProblem(GEOMETRIES[name], MU, SPEED, *GRID), e)
    assert sol.cavitated.any()         # the film ruptures: the boundary terms take part


# journal positions / c whose largest film (opposite the displacement) lies on a cell face
# of the 36-cell grid (at 180 and 70 deg), so that a bore with a feed line cut there has
# the same cells
FEED_POSITIONS = [(0.4, 0.0), tuple(0.4 * np.array([np.cos(np.radians(250.0)),
                                                    np.sin(np.radians(250.0))]))]


@pytest.mark.parametrize("e", FEED_POSITIONS)
def test_feed_line_fixed_in_the_housing(e):
    """Fed at its largest film, the dynamic coefficients hold the feed line where the
    static position puts it: they are the differences of the force of a plain bore with
    an ambient feed line (a groove of zero width) cut at that angle of the housing, which
    cannot move, on the same cells. A turning feed line (the earlier coefficients) makes
    the cross column the turned force J F / |e| instead, differing by tens of % here."""
    e = np.asarray(e)
    problem = ReynoldsProblem(GEOMETRIES["plain, feed at largest film"], MU, SPEED, *GRID)
    sol, K, Cm = coefficients_at(problem, *e, boundary=False)
    feed = float(np.arctan2(-e[1], -e[0]))         # the largest film, opposite e
    housing = BearingGeometry(L, D, C, (Lobe(feed, feed + 2 * np.pi),),
                              grooves=(Groove(feed, 0.0),))
    reference = ReynoldsProblem(housing, MU, SPEED, *GRID)
    np.testing.assert_allclose(reference.solve(*e).force, sol.force, rtol=1e-9)
    K_fd, C_fd = central_differences(reference, e, sol.cavitated.ravel())
    assert relative_error(K, K_fd) < TOL
    assert relative_error(Cm, C_fd) < TOL


def test_equilibrium_newton_follows_the_feed_line():
    """The static equilibrium places the feed line at the largest film of the equilibrium
    position (the iterates' Jacobian turns it with the journal, checked by differences that
    move it), and its coefficients are those of the feed line fixed there."""
    problem = ReynoldsProblem(GEOMETRIES["plain, feed at largest film"], MU, SPEED, *GRID)
    check(problem, (0.4, 0.0), feed_follows=True)
    W = -problem.solve(0.3, -0.2).force
    eq = equilibrium(problem, W)
    np.testing.assert_allclose(eq.eccentricity, (0.3, -0.2), atol=1e-8)
    np.testing.assert_array_equal(eq.K, eq.solution.state.perturbation()[0])
    theta = eq.solution.mesh.face_theta
    assert np.isclose(np.min(np.abs((theta - BearingGeometry.feed_angle(*eq.eccentricity)
                                     + np.pi) % (2 * np.pi) - np.pi)), 0.0, atol=1e-12)


def test_full_film_boundary_placement_changes_nothing():
    """Without a cavitated cell there is no film boundary to place: the default
    perturbation (boundary placed between cells) is then the exact derivative as well."""
    g = BearingGeometry.axial_groove(L, D, C, supply_pressure=50 * P_SCALE)
    problem = ReynoldsProblem(g, MU, SPEED, *GRID)
    e = np.array([0.2, -0.3])
    sol, K, Cm = coefficients_at(problem, *e)
    assert not sol.cavitated.any()
    K_fd, C_fd = central_differences(problem, e, sol.cavitated.ravel())
    assert relative_error(K, K_fd) < TOL
    assert relative_error(Cm, C_fd) < TOL


def test_end_pressure():
    problem = ReynoldsProblem(GEOMETRIES["two axial grooves"], MU, SPEED, *GRID,
                              end_pressure=0.05 * P_SCALE)
    check(problem, (0.3, -0.4))


def test_turbulent_film():
    """Linearised turbulence: the flow factors depend on the local Reynolds number
    rho omega R h / mu, so on H; their derivative enters the perturbation. At
    Re = 2950 (turbulent, above the handbook's transition near 2000)."""
    g = BearingGeometry.axial_groove(0.2, 0.4, 0.3e-3)
    speed = 2 * np.pi * 90
    problem = ReynoldsProblem(g, 0.01, speed, *GRID, density=870.0)
    assert 2500 < problem.reynolds_number < 3500
    check(problem, (0.3, -0.5))


GAS_GEOMETRIES = {
    "plain": BearingGeometry.plain(0.012, 0.012, 6e-6),
    "wave": BearingGeometry.wave(0.012, 0.012, 6e-6, amplitude=1.5e-6),
}


@pytest.mark.parametrize("name", list(GAS_GEOMETRIES))
def test_gas_static_stiffness_is_the_derivative_of_the_force(name):
    bearing = JournalBearing(GAS_GEOMETRIES[name], Gas("air", 1.85e-5), grid=GRID)
    speed = 2 * np.pi * 1000.0                               # bearing number about 3.7
    e, step = np.array([0.2, -0.3]), 1e-4
    K = bearing.impedance(speed, [0.0], eccentricity=e)[0]
    assert np.abs(K.imag).max() == 0
    K_fd = np.zeros((2, 2))
    for j in range(2):
        d = np.zeros(2)
        d[j] = step
        plus, minus = (bearing.solve(e + s * d, speed).force for s in (1, -1))
        K_fd[:, j] = -(plus - minus) / (2 * step * bearing.geometry.clearance)
    assert relative_error(K.real, K_fd) < TOL
