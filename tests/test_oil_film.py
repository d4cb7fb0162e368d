"""Oil-film Reynolds solver against closed forms and a second method (the published tables
are cases of stabkit.validation, asserted by tests/test_validation.py)."""

import numpy as np
import pytest

from stabkit import BearingGeometry, ConvergenceError, InputError, JournalBearing, Oil
from stabkit.film import FilmCoefficients
from stabkit.film.short_bearing import short_bearing
from stabkit.film.geometry import Groove, Lobe

MU, SPEED, D, C = 0.02, 100.0, 0.1, 100e-6          # Pa s, rad/s, m, m
R = D / 2
N = SPEED / (2 * np.pi)


def load_frame(film: FilmCoefficients, W: float, load_angle: float):
    K, Cm = film.in_load_frame(load_angle)
    return K * C / W, Cm * C * SPEED / W


# --------------------------------------------------------------------------- closed forms
@pytest.mark.parametrize("eps", [0.1, 0.3, 0.5, 0.8])
def test_short_bearing_limit(eps):
    """L/D = 1/16 approaches Ocvirk's short bearing (film.short_bearing): load and the eight
    coefficients within 1 %, what the limit supports (the neglected circumferential
    pressure flow is of order (L/D)^2 = 0.4 %, times a factor that grows with eps;
    docs/validation-film.md, section 4)."""
    LD = 1 / 16
    bearing = JournalBearing(BearingGeometry.plain(LD * D, D, C), Oil(MU))
    sol = bearing.solve((eps, 0.0), SPEED)
    film = bearing.coefficients(SPEED, eccentricity=(eps, 0.0))
    W = sol.load
    ref = short_bearing(eps, LD)
    S = MU * N * LD * D * D * (R / C) ** 2 / W
    assert S == pytest.approx(ref.sommerfeld, rel=0.01)
    load_angle = np.arctan2(-sol.force[1], -sol.force[0])
    Kb, Cb = load_frame(film, W, load_angle)
    # each coefficient within 1 % of the largest coefficient of its matrix
    assert np.abs(Kb - ref.K).max() <= 0.01 * np.abs(ref.K).max()
    assert np.abs(Cb - ref.C).max() <= 0.01 * np.abs(ref.C).max()


# --------------------------------------------------------------------------- second method
@pytest.mark.parametrize("eps, grid", [(0.3, None), (0.6, None), (0.85, (288, 24))])
def test_perturbation_matches_finite_difference(eps, grid):
    """Linear perturbation and central differences of the force (handbook eq. 31) agree
    within 1 % of the largest coefficient of each matrix: on the default grid up to
    eps = 0.6, on a grid twice as fine at eps = 0.85 (docs/validation-film.md)."""
    bearing = JournalBearing(BearingGeometry.axial_groove(0.05, D, C), Oil(MU),
                             **({"grid": grid} if grid else {}))
    e = eps * np.array([np.cos(-1.2), np.sin(-1.2)])
    pt = bearing.coefficients(SPEED, eccentricity=e)
    fd = bearing.coefficients(SPEED, eccentricity=e, method="finite_difference")
    assert np.abs(pt.K - fd.K).max() <= 0.01 * np.abs(fd.K).max()
    assert np.abs(pt.C - fd.C).max() <= 0.01 * np.abs(fd.C).max()


def test_damping_is_symmetric_and_centred_stiffness_skew():
    bearing = JournalBearing(BearingGeometry.plain(0.05, D, C), Oil(MU))
    film = bearing.coefficients(SPEED, eccentricity=(0.3, -0.4))
    assert film.C[0, 1] == pytest.approx(film.C[1, 0], rel=1e-10)
    # eps -> 0: the direct stiffness vanishes like eps, the cross terms stay: skew-symmetric
    small = bearing.coefficients(SPEED, eccentricity=(1e-4, 0.0))
    k = small.k_cross
    # to the 1 % accuracy of the coefficients on the default grid
    assert abs(small.K[0, 1] + small.K[1, 0]) < 1e-2 * abs(k)
    assert abs(small.K[0, 0]) < 1e-2 * abs(k) and abs(small.K[1, 1]) < 1e-2 * abs(k)


def test_full_film_grid_convergence_is_second_order():
    """Without cavitation (supply pressure high enough) the discretisation is second order."""
    ps = 6 * MU * SPEED * (R / C) ** 2
    g = BearingGeometry.axial_groove(0.05, D, C, supply_pressure=50 * ps)
    values = [JournalBearing(g, Oil(MU), grid=(n, n // 6)).solve((0.3, -0.5), SPEED).force[1]
              for n in (36, 72, 144)]
    order = np.log2(abs(values[0] - values[1]) / abs(values[1] - values[2]))
    assert 1.7 < order < 2.3


# --------------------------------------------------------------------------- bad input
def test_bad_geometry_inputs():
    with pytest.raises(InputError, match="clearance"):
        BearingGeometry.plain(0.05, D, 0.0)
    with pytest.raises(InputError, match="length"):
        BearingGeometry.plain(-0.05, D, C)
    with pytest.raises(InputError, match="preload"):
        BearingGeometry.elliptical(0.05, D, C, preload=1.0)
    with pytest.raises(InputError, match="grooves overlap"):
        BearingGeometry(0.05, D, C, (Lobe(0, 2 * np.pi),),
                        (Groove(0.0, np.radians(40)), Groove(np.radians(25), np.radians(20))))
    bearing = JournalBearing(BearingGeometry.plain(0.05, D, C), Oil(MU))
    with pytest.raises(InputError, match="eccentricity ratio must be below 1"):
        bearing.solve((1.0, 0.0), SPEED)
    with pytest.raises(InputError, match="speed"):
        bearing.solve((0.5, 0.0), -1.0)


def test_load_beyond_capacity_names_eps_reached():
    bearing = JournalBearing(BearingGeometry.axial_groove(0.05, D, C), Oil(MU))
    W = bearing.load_for_sommerfeld(1e-5, SPEED)
    with pytest.raises(ConvergenceError, match=r"reached eps = 0\.9"):
        bearing.equilibrium((0.0, -W), SPEED)


def test_cold_start_equilibrium_up_to_high_eccentricity():
    bearing = JournalBearing(BearingGeometry.axial_groove(0.05, D, C), Oil(MU))
    for S in (2.0, 0.2, 0.02, 0.004):
        eq = bearing.equilibrium((0.0, -bearing.load_for_sommerfeld(S, SPEED)), SPEED)
        assert eq.residual < 1e-8
    assert eq.eccentricity_ratio > 0.95


def test_turbulence_option_raises_load_and_keeps_perturbation_exact():
    """Linearised turbulence (Ng-Pan / Elrod-Ng): a turbulent film carries more load than
    the laminar one at the same position, and the perturbation stays the derivative of
    the discrete force (checked against finite differences)."""
    import warnings

    from stabkit.film.flow_regime import FlowRegimeWarning

    g = BearingGeometry.axial_groove(0.2, 0.4, 0.3e-3)
    oil = Oil(0.01, 870.0)
    speed = 2 * np.pi * 60                      # Re = rho omega R c / mu = 1968
    with pytest.warns(FlowRegimeWarning):
        laminar = JournalBearing(g, oil).solve((0.3, -0.5), speed)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        turbulent = JournalBearing(g, oil, turbulence=True)
        sol = turbulent.solve((0.3, -0.5), speed)
    assert sol.load > 1.05 * laminar.load
    pt = turbulent.coefficients(speed, eccentricity=(0.3, -0.5))
    fd = turbulent.coefficients(speed, eccentricity=(0.3, -0.5), method="finite_difference")
    assert np.abs(pt.K - fd.K).max() <= 0.01 * np.abs(fd.K).max()


@pytest.mark.parametrize("eps", [0.2, 0.6])
def test_long_bearing_limit(eps):
    """As L/D grows the plain bearing fed at its largest film approaches the infinitely
    long Swift-Stieber bearing (film.long_bearing, "reynolds"). End effects fall as
    D/L, so the values at L/D = 16 and 32 are extrapolated to D/L = 0 (Richardson); S within
    2 %, attitude within 0.5 deg, the eight coefficients within 2 % of the largest. The
    closed form's film starts at the line of largest film of the displaced journal, so its
    stiffness is compared with differences of the static force with the feed line moving
    with the journal (``solve`` places it at each position's largest film), not with the
    dynamic coefficients, which hold it in the housing; a velocity moves no feed line."""
    from stabkit.film.long_bearing import long_bearing

    ref = long_bearing(eps, "reynolds")
    values = []
    for LD in (16, 32):
        bearing = JournalBearing(BearingGeometry.plain(LD * D, D, C, feed_at_max_film=True),
                                 Oil(MU), grid=(288, 16))
        sol = bearing.solve((eps, 0.0), SPEED)
        W = sol.load
        S = MU * N * D * (R / C) ** 2 / (W / (LD * D))          # per unit length
        film = bearing.coefficients(SPEED, eccentricity=(eps, 0.0), method="finite_difference")
        step = 1e-3
        e = np.array([eps, 0.0])
        K = np.column_stack([-(bearing.solve(e + d, SPEED).force
                               - bearing.solve(e - d, SPEED).force) / (2 * step * C)
                             for d in step * np.eye(2)])
        Kb, Cb = load_frame(FilmCoefficients(K, film.C), W,
                            np.arctan2(-sol.force[1], -sol.force[0]))
        values.append((S, sol.attitude_angle, Kb, Cb))
    S, phi, Kb, Cb = (2 * b - a for a, b in zip(*values, strict=True))
    assert S == pytest.approx(float(ref.sommerfeld), rel=0.02)
    assert np.degrees(phi) == pytest.approx(np.degrees(float(ref.attitude)), abs=0.5)
    assert np.abs(Kb - ref.K).max() <= 0.02 * np.abs(ref.K).max()
    assert np.abs(Cb - ref.C).max() <= 0.02 * np.abs(ref.C).max()


def test_table_over_speed_continues_from_each_equilibrium():
    bearing = JournalBearing(BearingGeometry.axial_groove(0.05, D, C), Oil(MU))
    W = bearing.load_for_sommerfeld(0.58, SPEED)
    speeds = np.array([0.5, 1.0, 2.0]) * SPEED
    table = bearing.table(speeds, (0.0, -W))
    one = bearing.equilibrium((0.0, -W), speeds[1])
    np.testing.assert_allclose(table.eccentricity[1], one.eccentricity, atol=1e-8)
    np.testing.assert_allclose(table.K[1], one.K, rtol=1e-6)
    assert np.all(np.diff(table.eccentricity_ratio) < 0)         # faster: more centred
    np.testing.assert_allclose(table.sommerfeld, 0.58 * speeds / SPEED, rtol=1e-12)


def test_coefficient_table_plot_draws_on_the_given_axes():
    import matplotlib.pyplot as plt

    from stabkit.bearing import CoefficientTable

    n = 3
    table = CoefficientTable(np.array([100.0, 200.0, 300.0]), np.array([0.0, -10.0]),
                             np.zeros((n, 2)), np.ones((n, 2, 2)), np.ones((n, 2, 2)),
                             np.ones(n), name="test")
    _, given = plt.subplots(1, 2)
    assert table.plot(ax=given) is given
    assert all(len(a.get_legend().get_texts()) == 4 for a in given)   # xx, xy, yx, yy
    assert given[0].get_title() == "test"


def test_wrapping_film_system_in_zigzag_order_equals_a_dense_solve():
    """The film of an ungrooved bore wraps round the seam; in the zig-zag order of its theta
    cells its matrix has bandwidth 2 n_z, and the banded Cholesky solution with cavitated
    unknowns held at zero equals numpy's dense solve of the same matrix, as does its
    matrix-vector product."""
    from stabkit.film.incompressible import MatrixStructure, ReynoldsMatrix

    rng = np.random.default_rng(7)
    cells, nz = 12, 3
    n = cells * nz
    g_t = rng.uniform(1.0, 2.0, (cells, nz))        # conductance to the next theta cell
    g_z = rng.uniform(1.0, 2.0, (cells, nz - 1))    # to the next axial cell
    A = np.zeros((n, n))
    idx = np.arange(n).reshape(cells, nz)
    circumferential, axial = [], []                  # (row, column, value) entries
    for i in range(cells):
        for z in range(nz):
            a, b = idx[i, z], idx[(i + 1) % cells, z]
            A[a, b] = A[b, a] = -g_t[i, z]
            circumferential.append((a, b, -g_t[i, z]))
            if z < nz - 1:
                A[a, a + 1] = A[a + 1, a] = -g_z[i, z]
                axial.append((a, a + 1, -g_z[i, z]))
    diag = -A.sum(axis=1) + rng.uniform(0.5, 1.0, n)   # diagonally dominant: SPD
    entries = [np.array(e).T for e in (circumferential, axial)]
    structure = MatrixStructure.ordered([(e[0].astype(int), e[1].astype(int))
                                         for e in entries], n, zigzag=nz)
    system = ReynoldsMatrix(structure, diag, np.concatenate([e[2] for e in entries]))
    np.fill_diagonal(A, diag)
    assert structure.bandwidth == 2 * nz
    x = rng.normal(size=n)
    np.testing.assert_allclose(system.matvec(x), A @ x, rtol=1e-13)
    cav = np.zeros(n, bool)
    cav[[4, 5, 17, 30]] = True
    b = rng.normal(size=n)
    free = ~cav
    expected = np.zeros(n)
    expected[free] = np.linalg.solve(A[np.ix_(free, free)], b[free])
    np.testing.assert_allclose(system.factor(cav).solve(b), expected, rtol=1e-12, atol=1e-14)
