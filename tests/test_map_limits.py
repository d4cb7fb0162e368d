"""Iso-damping maps: broadcasting, the refined optimum at the edges of the box, defaults.

The optimum is the grid optimum refined by a local search "within the grid's range"
(IsoDampingMap.optimum): when the best support lies outside the box the refined point must
stay on the box, and its value must be the least-stable damping there (python-control
poles).
"""

import time

import numpy as np
import pytest

from stabkit import DimensionlessGroups, FilmCoefficients, InputError, RotorBearingSystem
from stabkit.maps import iso_damping_map, iso_damping_map_si
from stabkit.models import AffineSupportModel
from stabkit.stability import damping_ratio

from helpers import match

M_B, KAPPA, ZETA_N = 0.1, 0.5, 0.05
ANISOTROPIC = RotorBearingSystem(
    3.3e-3, FilmCoefficients([[0.5e6, 0.08e6], [-0.06e6, 0.4e6]],
                             [[3.0, 0.4], [-0.2, 2.5]]), 0.7e-3, 0.04e6, 17.0)


def poles_damping(system):
    return damping_ratio(system.model().poles()).min()


@pytest.mark.parametrize("isotropic", [True, False])
def test_eigenvalues_broadcast_over_a_grid(isotropic):
    system = (RotorBearingSystem.from_groups(DimensionlessGroups(KAPPA, ZETA_N, M_B))
              if isotropic else ANISOTROPIC)
    model = AffineSupportModel.from_system(system)
    assert model.isotropic == isotropic
    k = np.array([0.2, 1.0, 3.0]) * system.film.k_direct
    c = np.array([[0.5], [4.0]]) * system.film.c_direct
    w = model.eigenvalues(k, c)
    assert w.shape == (2, 3, 8)
    zeta = model.least_stable_damping(k, c)
    assert zeta.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            ref = system.with_support(k[j], c[i, 0]).model().poles()
            np.testing.assert_allclose(match(ref, w[i, j]), ref, rtol=1e-9, atol=1e-9)
            assert zeta[i, j] == pytest.approx(damping_ratio(ref).min(), abs=1e-10)


@pytest.fixture(scope="module")
def free_optimum():
    return iso_damping_map(M_B, KAPPA, ZETA_N, points=40).optimum


# boxes beside the free optimum (K_e, C_e) = (K0, C0), each with the best support on
# one edge: (K_e range / K0, C_e range / C0)
EDGES = [((2, 10), (0.1, 10)), ((0.1, 0.5), (0.1, 10)), ((0.1, 10), (2, 10)),
         ((0.1, 10), (0.1, 0.5))]


@pytest.mark.parametrize("box", EDGES)
def test_refined_optimum_on_an_edge_of_the_box(free_optimum, box):
    """The refined optimum lies in the box, is at least as good as every point of a
    300 x 300 grid over the box (a local search constrained to the box reaches the edge's
    maximum; one that leaves the box and is projected back does not), and its value is
    the python-control damping at that support."""
    K0, C0, _ = free_optimum
    K_rng, C_rng = np.multiply(box[0], K0), np.multiply(box[1], C0)
    imap = iso_damping_map(M_B, KAPPA, ZETA_N, K_e=K_rng, C_e=C_rng, points=12)
    K, C, z = imap.optimum
    assert K_rng[0] * (1 - 1e-12) <= K <= K_rng[1] * (1 + 1e-12)
    assert C_rng[0] * (1 - 1e-12) <= C <= C_rng[1] * (1 + 1e-12)
    dense = iso_damping_map(M_B, KAPPA, ZETA_N, K_e=K_rng, C_e=C_rng, points=300)
    assert z >= dense.zeta.max()
    g = DimensionlessGroups(KAPPA, ZETA_N, M_B, K, C)
    assert z == pytest.approx(poles_damping(RotorBearingSystem.from_groups(g)), abs=1e-10)


def test_refined_optimum_is_converged(free_optimum):
    """Nelder-Mead to xatol 1e-6 in log10: no support within 1e-4 (relative) is better by
    more than the second-order change of a maximum, about 1e-8 here."""
    K, C, z = free_optimum
    model = AffineSupportModel.from_system(
        RotorBearingSystem.from_groups(DimensionlessGroups(KAPPA, ZETA_N, M_B)))
    f = np.array([1 - 1e-4, 1.0, 1 + 1e-4])
    around = model.least_stable_damping(K * f[None, :], C * f[:, None] * 2 * ZETA_N)
    assert around.max() <= z + 1e-8


def test_default_map():
    imap = iso_damping_map(M_B, KAPPA, ZETA_N)
    assert imap.zeta.shape == (200, 200) and imap.dimensional is False
    assert imap.K_e[[0, -1]] == pytest.approx([0.01, 10.0], rel=1e-14)
    assert imap.C_e[[0, -1]] == pytest.approx([0.1, 100.0], rel=1e-14)


def test_dimensional_ranges():
    system = RotorBearingSystem.from_groups(DimensionlessGroups(KAPPA, ZETA_N, M_B, 1.0, 5.0))
    k_s, c_s = system.film.k_direct, system.film.c_direct
    default = iso_damping_map_si(system)
    assert default.zeta.shape == (200, 200) and default.dimensional is True
    assert default.K_e[[0, -1]] == pytest.approx([0.01, 10.0], rel=1e-14)
    assert default.C_e[[0, -1]] == pytest.approx([0.1, 100.0], rel=1e-14)
    given = iso_damping_map_si(system, (0.05 * k_s, 2.0 * k_s), (0.3 * c_s, 30.0 * c_s),
                               points=(5, 6))
    assert given.k_e[[0, -1]] == pytest.approx([0.05 * k_s, 2.0 * k_s], rel=1e-12)
    assert given.c_e[[0, -1]] == pytest.approx([0.3 * c_s, 30.0 * c_s], rel=1e-12)
    assert given.zeta.shape == (6, 5)


def test_range_errors_name_the_axis():
    with pytest.raises(InputError, match="K_e range"):
        iso_damping_map(M_B, KAPPA, ZETA_N, K_e=(1.0, 0.5))
    with pytest.raises(InputError, match="C_e range"):
        iso_damping_map(M_B, KAPPA, ZETA_N, C_e=(0.0, 5.0))
    system = RotorBearingSystem.from_groups(DimensionlessGroups(KAPPA, ZETA_N, M_B, 1.0, 5.0))
    with pytest.raises(InputError, match="K_e range"):
        iso_damping_map_si(system, k_e=(-1.0, 5.0))
    with pytest.raises(InputError, match="C_e range"):
        iso_damping_map_si(system, c_e=(5.0, 1.0))


def test_symmetric_cross_coupling_is_not_isotropic():
    """Equal direct terms but k_xy = +k_yx: no whirl-coordinate reduction exists (that
    needs k_xy = -k_yx as well); the map takes the 8x8 eigenvalues and equals the poles."""
    film = FilmCoefficients([[0.5e6, 0.08e6], [0.08e6, 0.5e6]], [[3.0, 0.0], [0.0, 3.0]])
    system = RotorBearingSystem(3.3e-3, film, 0.7e-3, 0.04e6, 17.0)
    model = AffineSupportModel.from_system(system)
    assert not model.isotropic
    assert model.state_labels == list(system.model().state_labels)
    imap = iso_damping_map_si(system, (1e3, 1e6), (0.1, 300.0), points=(6, 5))
    assert "8x8" in imap.method
    for i, j in ((0, 0), (4, 5), (2, 3)):
        ref = poles_damping(system.with_support(imap.k_e[j], imap.c_e[i]))
        assert imap.zeta[i, j] == pytest.approx(ref, abs=1e-10)


def test_dimensional_optimum_is_the_damping_there():
    """The refined optimum of a physical map (k_ii, c_ii not 1) improves on the grid and
    is the python-control damping at its support; the method and the wall time are
    reported."""
    film = FilmCoefficients.isotropic(0.472e6, 0.077e6, 3.0)
    system = RotorBearingSystem(3.335e-3, film, 0.74e-3, 0.04e6, 17.0)
    t0 = time.perf_counter()
    imap = iso_damping_map_si(system, points=(30, 30))
    wall = time.perf_counter() - t0
    assert "quartic" in imap.method and 0 <= imap.elapsed <= wall
    K, C, z = imap.optimum
    assert z > imap.grid_optimum[2]              # the search refines a 30 x 30 grid
    ref = poles_damping(system.with_support(K * film.k_direct, C * film.c_direct))
    assert z == pytest.approx(ref, abs=1e-10)
