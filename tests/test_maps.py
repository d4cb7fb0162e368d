"""Iso-damping maps against single-point python-control poles, and the root kernel."""

import numpy as np
import pytest

from stabkit import DimensionlessGroups, FilmCoefficients, InputError, RotorBearingSystem
from stabkit.film.impedance import RationalImpedance
from stabkit.maps import iso_damping_map, iso_damping_map_si
from stabkit.models import AffineSupportModel
from stabkit.roots import polynomial_roots
from stabkit.stability import damping_ratio

from helpers import match


def poles_damping(system):
    """Least-stable damping ratio from python-control's poles() of the built model."""
    return damping_ratio(system.model().poles()).min()


@pytest.mark.parametrize("groups", [(0.1, 0.5, 0.05), (0.5, 0.163, 0.038), (0.02, 1.2, 0.2)])
def test_map_equals_single_point_poles(groups):
    M_b, kappa, zeta_n = groups
    imap = iso_damping_map(M_b, kappa, zeta_n, points=(40, 50))
    rng = np.random.default_rng(1)
    for _ in range(50):
        i, j = rng.integers(50), rng.integers(40)
        g = DimensionlessGroups(kappa, zeta_n, M_b, imap.K_e[j], imap.C_e[i])
        ref = poles_damping(RotorBearingSystem.from_groups(g))
        assert imap.zeta[i, j] == pytest.approx(ref, abs=1e-10)


def test_dimensional_map_of_anisotropic_system_equals_poles():
    # anisotropic film with cross-coupled damping: the 8x8 eigenvalue path
    film = FilmCoefficients([[0.5e6, 0.08e6], [-0.06e6, 0.4e6]], [[3.0, 0.4], [-0.2, 2.5]])
    system = RotorBearingSystem(3.3e-3, film, 0.7e-3, 0.04e6, 17.0)
    imap = iso_damping_map_si(system, (1e3, 1e6), (0.1, 300.0), points=(30, 30))
    assert "8x8" in imap.method and imap.dimensional
    rng = np.random.default_rng(2)
    for _ in range(50):
        i, j = rng.integers(30), rng.integers(30)
        ref = poles_damping(system.with_support(imap.k_e[j], imap.c_e[i]))
        assert imap.zeta[i, j] == pytest.approx(ref, abs=1e-10)
    assert imap.design_point == pytest.approx((0.04e6 / film.k_direct, 17.0 / film.c_direct))


@pytest.mark.parametrize("film_states", [False, True])
def test_affine_state_matrix_equals_the_model(film_states):
    """Closing the model with its support cut open gives the state matrix and states of the
    python-control model at every support, also with a film model that has states."""
    film = FilmCoefficients([[0.5e6, 0.08e6], [-0.06e6, 0.4e6]], [[3.0, 0.4], [-0.2, 2.5]])
    fit = (RationalImpedance(film.K, (1e5 * np.eye(2))[None], np.array([3e3]),
                             np.array([1.0]), 0.0) if film_states else None)
    system = RotorBearingSystem(3.3e-3, film, 0.7e-3, 0.04e6, 17.0, film_model=fit)
    model = AffineSupportModel.from_system(system)
    for k, c in ((0.0, 0.0), (1e4, 0.0), (0.0, 30.0), (2e5, 5.0)):
        ref = system.with_support(k, c).model()
        A = np.asarray(ref.A)
        np.testing.assert_allclose(model.state_matrix(k, c), A, rtol=1e-12,
                                   atol=1e-12 * np.abs(A).max())
        assert model.state_labels == list(ref.state_labels)
    assert len(model.state_labels) == (10 if film_states else 8)     # one element: x, y


def test_whirl_polynomial_gives_full_spectrum():
    g = DimensionlessGroups(0.4, 0.07, 0.2, 0.3, 5.0)
    system = RotorBearingSystem.from_groups(g)
    model = AffineSupportModel.from_system(system)
    assert model.isotropic
    w = model.eigenvalues(0.3, 5.0 * 2 * 0.07)
    ref = system.model().poles()
    np.testing.assert_allclose(match(ref, w), ref, rtol=1e-10, atol=1e-12)


def test_map_optimum_is_a_local_maximum():
    imap = iso_damping_map(0.1, 0.5, 0.05, points=60)
    K, C, z = imap.optimum
    assert z >= imap.grid_optimum[2]
    model = AffineSupportModel.from_system(
        RotorBearingSystem.from_groups(DimensionlessGroups(0.5, 0.05, 0.1)))
    for dK, dC in ((1.01, 1), (0.99, 1), (1, 1.01), (1, 0.99)):
        assert model.least_stable_damping(K * dK, C * dC * 0.1) <= z + 1e-12


def test_stability_boundary_separates_signs():
    imap = iso_damping_map(0.1, 0.5, 0.05, points=80)
    lines = imap.stability_boundary()
    assert lines
    model = AffineSupportModel.from_system(
        RotorBearingSystem.from_groups(DimensionlessGroups(0.5, 0.05, 0.1)))
    pts = np.vstack(lines)
    z = model.least_stable_damping(pts[:, 0], pts[:, 1] * 0.1)
    assert np.abs(z).max() < 0.02          # linear interpolation on an 80 x 80 log grid


def test_map_plot_and_dict():
    imap = iso_damping_map(0.1, 0.5, 0.05, points=40, design=(0.2, 5.0))
    ax = imap.plot()
    assert "K_e" in ax.get_xlabel() and ax.get_xscale() == "log"
    d = imap.to_dict()
    assert d["design_point"] == (0.2, 5.0) and d["points"] == [40, 40]


def test_map_input_errors():
    with pytest.raises(InputError, match="K_e range"):
        iso_damping_map(0.1, 0.5, 0.05, K_e=(1.0, 0.1))
    with pytest.raises(InputError, match="points"):
        iso_damping_map(0.1, 0.5, 0.05, points=1)
    with pytest.raises(InputError, match="rigidly mounted"):
        iso_damping_map_si(RotorBearingSystem(1.0, FilmCoefficients.isotropic(1, 0, 1)))


def test_polynomial_roots_against_numpy_roots():
    rng = np.random.default_rng(3)
    c = rng.normal(size=(500, 5)) + 1j * rng.normal(size=(500, 5))
    r = polynomial_roots(c)
    for ci, ri in zip(c, r):
        ref = np.roots(ci)
        np.testing.assert_allclose(match(ref, ri), ref, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("roots", [[1, 1, 2j, 2j], [0, 0, 0, 0], [1, -1, 1j, -1j],
                                   [3, 3, 3, 1], [1e3, 1e-3, -2 + 1j, 5j]])
def test_polynomial_roots_multiple_and_spread(roots):
    r = polynomial_roots(np.poly(roots)[None, :])[0]
    # a root of multiplicity k is determined to about eps^(1/k) (here k <= 3)
    np.testing.assert_allclose(match(np.array(roots, complex), r), roots, atol=2e-5, rtol=1e-9)


def test_polynomial_roots_other_degree_uses_companion():
    r = polynomial_roots(np.poly([1, 2, 3])[None, :])[0]
    np.testing.assert_allclose(np.sort(r.real), [1, 2, 3], rtol=1e-12)
