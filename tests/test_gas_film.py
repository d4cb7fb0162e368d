"""Gas-film Reynolds solver: limits, perturbation against finite differences, the seed's
wave bearing, bad input."""

import numpy as np
import pytest

from stabkit import BearingGeometry, InputError
from stabkit.film.compressible import GasFilmProblem
from stabkit.film.incompressible import ReynoldsProblem

MU_AIR = 1.82e-5                          # Pa s, air near 20 C
R, L, C = 3e-3, 6e-3, 10e-6               # the seed's bearing (Waumans et al., Table 2)


def test_very_small_bearing_number_converges():
    """Newton stops at the round-off floor, which grows like 1/Lambda."""
    g = BearingGeometry.plain(L, 2 * R, C)
    w = 1e-3 * 101325.0 * C ** 2 / (6 * MU_AIR * R ** 2)
    sol = GasFilmProblem(g, MU_AIR, w, n_theta=144, n_z=12).solve(0.3, 0.1)
    assert sol.bearing_number == pytest.approx(1e-3) and sol.load > 0


def test_small_bearing_number_tends_to_incompressible_full_film():
    """As Lambda -> 0, P - 1 = Lambda p~ with p~ the incompressible full-film pressure in
    the units 6 mu omega (R/c)^2: forces agree to O(Lambda)."""
    g = BearingGeometry.plain(L, 2 * R, C)
    w = 100.0
    gas = GasFilmProblem(g, MU_AIR, w)
    assert gas.bearing_number < 0.01
    ps = 6 * MU_AIR * w * (R / C) ** 2
    oil = ReynoldsProblem(g, MU_AIR, w, gas.n_theta, gas.n_z, end_pressure=1e3 * ps)
    F_gas = gas.solve(0.2, 0.1).force
    F_inc = oil.solve(0.2, 0.1).force
    np.testing.assert_allclose(F_gas, F_inc, rtol=2 * gas.bearing_number)


@pytest.mark.parametrize("geometry", [BearingGeometry.plain(L, 2 * R, C),
                                      BearingGeometry.wave(L, 2 * R, C, 5e-6,
                                                           groove_position=1.0)])
def test_static_perturbation_equals_finite_differences(geometry):
    """Z(0) from the perturbation is the derivative of the nonlinear force (0.5 %)."""
    pr = GasFilmProblem(geometry, MU_AIR, 500000 * np.pi / 30)
    e = np.array([0.2, -0.1])
    sol = pr.solve(*e)
    K = sol.state.impedance([0.0])[0].real
    h = 1e-5
    Kfd = np.zeros((2, 2))
    for k in range(2):
        d = np.zeros(2)
        d[k] = h
        Kfd[:, k] = -(pr.solve(*(e + d)).force - pr.solve(*(e - d)).force) / (2 * h * C)
    assert np.abs(K - Kfd).max() <= 0.005 * np.abs(Kfd).max()


def seed_coefficients(rpm):
    g = BearingGeometry.wave(L, 2 * R, C, 5e-6, groove_position=1.0)
    w = rpm * np.pi / 30
    pr = GasFilmProblem(g, MU_AIR, w, n_theta=144)
    Z = pr.solve(0.0, 0.0).state.impedance([0.5])[0]
    return Z.real, Z.imag / (0.5 * w)


def test_seed_wave_bearing_is_isotropic_when_centred():
    """The centred three-wave film of Waumans et al. (2011) is isotropic (its k_ii and k_ij
    against the paper's are the cases waumans2011/wave_bearing/... of stabkit.validation)."""
    for rpm in (500000, 150000):
        K, Cm = seed_coefficients(rpm)
        assert K[0, 0] == pytest.approx(K[1, 1], rel=1e-9)
        assert K[0, 1] == pytest.approx(-K[1, 0], rel=1e-9)
        assert Cm[0, 0] == pytest.approx(Cm[1, 1], rel=1e-9)


def test_bad_gas_inputs():
    g = BearingGeometry.plain(L, 2 * R, C)
    with pytest.raises(InputError, match="ambient pressure"):
        GasFilmProblem(g, MU_AIR, 1000.0, ambient_pressure=0.0)
    with pytest.raises(InputError, match="viscosity"):
        GasFilmProblem(g, 0.0, 1000.0)
    with pytest.raises(InputError, match="too high for a grid.*beyond what the solver resolves"):
        GasFilmProblem(g, MU_AIR, 2e7, n_theta=36).solve(0.0, 0.0)


def _seed_film(rpm, n_theta=96):
    from stabkit.film.impedance import fit_impedance

    g = BearingGeometry.wave(L, 2 * R, C, 5e-6, groove_position=1.0)
    w = rpm * np.pi / 30
    state = GasFilmProblem(g, MU_AIR, w, n_theta=n_theta).solve(0.0, 0.0).state
    ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
    fit = fit_impedance(ratios * w, state.impedance(ratios), tol=0.005)
    return w, state, fit


def test_rational_film_model_reproduces_impedance():
    """The fitted spring / Maxwell-element model stays within 2 % of Z(nu) over the fitted
    range, also between the fitted frequencies."""
    w, state, fit = _seed_film(500000)
    assert fit.fit_error < 0.02
    between = np.array([0.07, 0.33, 0.9, 1.7])
    Z = state.impedance(between)
    assert np.abs(fit(between * w) - Z).max() <= 0.02 * np.abs(Z).max()


def test_threshold_speed_rational_model_matches_iterated_whirl_frequency():
    """Rotor of the seed's spindle (3.335 g per bearing) on a rigidly mounted wave bearing:
    the speed at which the least-stable mode loses its damping is the same (within 1 %)
    with the rational film model (eigenvalues over all frequencies at once) and with the
    film evaluated at the mode's own whirl frequency (iterated to consistency)."""
    from scipy.optimize import brentq

    from stabkit import FilmCoefficients, RotorBearingSystem, modal_analysis
    from stabkit.stability import whirl_consistent_mode

    m = 3.335e-3

    def growth_rational(rpm):
        w, state, fit = _seed_film(rpm)
        z = state.impedance([0.5])[0]
        film = FilmCoefficients(z.real, z.imag / (0.5 * w), speed=w)
        return modal_analysis(RotorBearingSystem(m, film, film_model=fit).model()
                              ).least_stable.eigenvalue.real

    def growth_iterated(rpm):
        w, state, _ = _seed_film(rpm)

        def system_at(nu):
            z = state.impedance([nu / w])[0]
            return RotorBearingSystem(m, FilmCoefficients(z.real, z.imag / nu, speed=w))

        return whirl_consistent_mode(system_at, 0.5 * w).mode.eigenvalue.real

    lo, hi = 100000, 250000
    n_r = brentq(growth_rational, lo, hi, xtol=100)
    n_i = brentq(growth_iterated, lo, hi, xtol=100)
    assert n_r == pytest.approx(n_i, rel=0.01)


def test_journal_bearing_gas_coefficients_and_equilibrium():
    """JournalBearing with a gas: coefficients at a whirl frequency equal the solver's
    impedance; a light load moves the journal a little; whirl_freq is required."""
    from stabkit import JournalBearing
    from stabkit.fluids import Gas

    b = JournalBearing(BearingGeometry.wave(L, 2 * R, C, 5e-6, groove_position=1.0),
                       Gas.air(), grid=(96, 12))
    w = 500000 * np.pi / 30
    film = b.coefficients(w, 0.5 * w, eccentricity=(0.0, 0.0))
    Z = b.impedance(w, [0.5], eccentricity=(0.0, 0.0))[0]
    np.testing.assert_allclose(film.K, Z.real, rtol=1e-12)
    np.testing.assert_allclose(film.C * 0.5 * w, Z.imag, rtol=1e-12)
    W = 3.335e-3 * 9.81
    eq = b.equilibrium((0.0, -W), w)
    np.testing.assert_allclose(eq.solution.force, (0.0, W), atol=1e-8 * W)
    assert 0 < eq.eccentricity_ratio < 0.05
    with pytest.raises(InputError, match="whirl"):
        b.coefficients(w, eccentricity=(0.0, 0.0))
    model = b.impedance_model(w, eccentricity=(0.0, 0.0))
    assert model.fit_error <= 2e-3


@pytest.mark.parametrize("L_over_D", [1.0, 0.5])
@pytest.mark.parametrize("bearing_number", [0.1, 1.0, 5.0, 20.0])
def test_centred_plain_bearing_matches_first_order_theory(L_over_D, bearing_number):
    """Small-eccentricity (first-order) analytic solution of the plain gas bearing
    (gas_first_order.first_order_gas_bearing, derived in docs/gas-first-order.md): the
    solver's impedance at the centre is within 0.5 % (of the largest coefficient) for
    whirl ratios 0, 0.5 and 1, and the error falls as the square of the grid spacing."""
    from stabkit.film.gas_first_order import first_order_gas_bearing

    pa, mu = 101325.0, 1.8e-5
    w = bearing_number * pa * C ** 2 / (6 * mu * R ** 2)
    g = BearingGeometry.plain(L_over_D * 2 * R, 2 * R, C)
    scale = pa * R * L_over_D * 2 * R / C
    ratios = np.array([0.0, 0.5, 1.0])
    ref = first_order_gas_bearing(bearing_number, L_over_D, ratios)
    Zref = (ref.K + 1j * ratios[:, None, None] * ref.C) * scale
    errors = []
    for grid in ((72, 12), (144, 24)):
        Z = GasFilmProblem(g, mu, w, ambient_pressure=pa, n_theta=grid[0],
                           n_z=grid[1]).solve(0.0, 0.0).state.impedance(ratios)
        Z[0] = Z[0].real                       # no damping term at zero whirl
        errors.append(np.abs(Z - Zref).max() / np.abs(Zref).max())
    assert errors[1] <= 0.005
    assert np.log2(errors[0] / errors[1]) == pytest.approx(2.0, abs=0.3)


def test_transient_of_nonlinear_film_reproduces_impedance():
    """A small harmonic motion of the journal (1e-3 c along x at nu = omega/2), integrated in
    time with the nonlinear film equations (BDF2), gives a force whose fundamental matches
    the perturbation's K(nu) and C(nu) within 1 % (of the largest entry of each)."""
    from stabkit.film.compressible import transient_forces

    pa, mu = 101325.0, 1.8e-5
    w = 5.0 * pa * C ** 2 / (6 * mu * R ** 2)              # Lambda = 5
    pr = GasFilmProblem(BearingGeometry.plain(L, 2 * R, C), mu, w, pa, 72, 12)
    nu, amp = 0.5 * w, 1e-3
    Z = pr.solve(0.0, 0.0).state.impedance([0.5])[0]
    periods, per_period = 6, 64
    T = 2 * np.pi / nu
    t, F = transient_forces(pr, lambda t: (amp * np.sin(nu * t), 0.0), periods * T,
                            periods * per_period)
    last = t >= (periods - 1) * T - 1e-15
    tt, FF = t[last][:-1], F[last][:-1]
    Fh = 2 * np.mean(FF * np.exp(-1j * nu * tt)[:, None], axis=0)
    column = Fh / (1j * amp * C)           # x = Re(-i a c e^{i nu t}), f = -Z x
    K, Cm = Z.real, Z.imag / nu
    assert np.abs(column.real - K[:, 0]).max() <= 0.01 * np.abs(K).max()
    assert np.abs(column.imag / nu - Cm[:, 0]).max() <= 0.01 * np.abs(Cm).max()


def test_frequency_table_matches_single_points():
    from stabkit import JournalBearing
    from stabkit.fluids import Gas

    b = JournalBearing(BearingGeometry.wave(L, 2 * R, C, 5e-6, groove_position=1.0),
                       Gas.air(), grid=(72, 12))
    speeds = np.array([2e5, 5e5]) * np.pi / 30
    tab = b.frequency_table(speeds, [0.0, 0.5], load=(0.0, -0.0327))
    w = speeds[1]
    one = b.coefficients(w, 0.5 * w, eccentricity=tab.eccentricity[1])
    np.testing.assert_allclose(tab.K[1, 1], one.K, rtol=1e-10)
    np.testing.assert_allclose(tab.C[1, 1], one.C, rtol=1e-10)
    assert np.all(tab.C[:, 0, 0, 0] > tab.C[:, 1, 0, 0])     # damping falls with frequency


@pytest.mark.parametrize("geometry, rpm", [
    (BearingGeometry.wave(L, 2 * R, C, 5e-6, groove_position=1.0), 500000),
    (BearingGeometry.plain(L, 2 * R, C), 6000000)])
def test_impedance_at_many_whirl_ratios_equals_single_ratio_solves(geometry, rpm):
    """Seventeen whirl ratios share one Krylov space of the perturbation, solved to a
    residual of 1e-12 (Z within 1e-10 of the largest); one ratio alone is a direct banded
    solve. At Lambda = 61 the plain bearing's largest ratios are beyond the space's 17
    blocks and are solved directly."""
    state = GasFilmProblem(geometry, MU_AIR, rpm * np.pi / 30).solve(0.1, -0.2).state
    ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
    Z = state.impedance(ratios)
    one = np.array([state.impedance([r])[0] for r in ratios])
    assert np.abs(Z - one).max() <= 1e-10 * np.abs(one).max()


def test_frequency_table_plot_draws_on_the_given_axes():
    import matplotlib.pyplot as plt

    from stabkit.bearing import FrequencyTable

    n, m = 3, 2
    table = FrequencyTable(np.array([100.0, 200.0, 300.0]), np.array([0.0, 0.5]),
                           np.zeros((n, 2)), np.ones((n, m, 2, 2)), np.ones((n, m, 2, 2)))
    _, given = plt.subplots(1, 2)
    assert table.plot(ax=given) is given
    assert all(len(a.get_lines()) == 2 * m for a in given)   # direct and cross per ratio
