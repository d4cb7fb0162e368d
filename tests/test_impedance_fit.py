"""The rational fit of a frequency-dependent impedance (stabkit.film.impedance): it recovers
a known rational impedance exactly, never gets worse with more elements, and meets its
target on the bundled spindle's film over the whole speed range of its Campbell diagram."""

import numpy as np
import pytest

from stabkit.design import load_design
from stabkit.examples import bundled_example
from stabkit.film.impedance import RATE_RATIO, RationalImpedance, fit_impedance
from stabkit.study import Study

RATIOS = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])   # impedance_model's default


def known(poles, speed=5e4):
    """A film-like rational impedance with the given rates p_k / speed: a centred film's
    isotropic residues [[a, b], [-b, a]], spring and cross-coupling of either sign."""
    rng = np.random.default_rng(7)
    A0 = np.array([[2e5, 4e4], [-4e4, 2e5]])
    A = np.array([[[a, b], [-b, a]] for a, b in rng.uniform([1e5, -5e4], [8e5, 5e4],
                                                               (len(poles), 2))])
    return RationalImpedance(A0, A, np.asarray(poles) * speed, RATIOS * speed, 0.0), speed


@pytest.mark.parametrize("rates", [[0.3], [0.2, 1.1], [0.1, 0.5, 1.6]])
def test_a_rational_impedance_is_recovered_exactly(rates):
    """Data made by n Maxwell elements are fitted by n elements, to rounding: the rates
    and residues are those of the data."""
    truth, w = known(rates)
    nu = RATIOS * w
    fit = fit_impedance(nu, truth(nu), tol=1e-9)
    assert fit.poles.size == len(rates)
    assert fit.fit_error < 1e-9
    np.testing.assert_allclose(fit.poles, truth.poles, rtol=1e-6)
    np.testing.assert_allclose(fit.A, truth.A, rtol=1e-5, atol=1e-5 * np.abs(truth.A).max())
    np.testing.assert_allclose(fit.A0, truth.A0, rtol=1e-6)


def test_more_elements_never_fit_worse():
    """The best model of up to n elements is at least as good as that of up to n - 1, on
    data that no small model fits exactly (a film whose damping falls as 1/sqrt(nu))."""
    nu = RATIOS * 5e4
    Z = (3e5 + 2e5 * np.sqrt(1j * nu / 5e4))[:, None, None] * np.eye(2)
    errors = [fit_impedance(nu, Z, tol=0.0, max_elements=n).fit_error for n in range(1, 6)]
    assert all(b <= a for a, b in zip(errors, errors[1:]))
    assert errors[-1] < errors[0] / 10


@pytest.fixture(scope="module")
def spindle_films():
    """The bundled spindle's film at the speeds of its Campbell diagram, on a coarse grid."""
    system = Study(load_design(bundled_example("spindle"))).speed_system
    bearing = system.bearing.with_grid((96, 6))
    films = []
    for n in (20000.0, 578125.0, 1069792.0, 1500000.0):
        w = n * np.pi / 30
        films.append((w, bearing.impedance(w, RATIOS, eccentricity=system.eccentricity)))
    return films


def test_the_spindle_film_meets_the_target_with_few_elements(spindle_films):
    """At the design target of impedance_model (2e-3) three elements or fewer suffice from
    the lowest speed of a threshold search (where the film is nearly a spring and a damper
    and the rates crowd at the top of their range) to the top of the Campbell diagram; the
    rates are RATE_RATIO apart; the fit's error is what it says (recomputed)."""
    for w, Z in spindle_films:
        nu = RATIOS * w
        fit = fit_impedance(nu, Z, tol=2e-3)
        assert fit.fit_error <= 2e-3 and fit.poles.size <= 3
        assert np.all(fit.poles > 0)
        assert np.all(fit.poles[1:] / fit.poles[:-1] >= RATE_RATIO * (1 - 1e-12))
        error = np.abs(fit(nu) - Z).max() / np.abs(Z).max()
        assert error == pytest.approx(fit.fit_error, rel=1e-9)
