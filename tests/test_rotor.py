"""Rigid rotor on two bearings against one-mass models, closed forms and hand assembly."""

import numpy as np
import pytest
from helpers import match

from stabkit import FilmCoefficients, InputError, RotorBearingSystem
from stabkit.film.impedance import RationalImpedance
from stabkit.models import rigid_rotor_block, two_bearing_model
from stabkit.rigid_modes import RigidRotorSystem, rigid_rotor_modes
from stabkit.rotor import RigidRotor

FILM = FilmCoefficients.isotropic(0.47e6, 0.08e6, 3.0)
SUPPORT = {"bush_mass": 0.74e-3, "support_stiffness": 0.04e6, "support_damping": 17.0}


def spectrum(modes):
    """Every eigenvalue of a list of RigidRotorMode (conjugates added back)."""
    s = [m.mode.eigenvalue for m in modes]
    return np.array(s + [np.conj(v) for v in s if v.imag > 0])


def assert_same_spectrum(actual, expected, rtol=1e-10):
    assert actual.size == expected.size
    np.testing.assert_allclose(match(expected, actual), expected, rtol=rtol)


@pytest.mark.parametrize("support", [{}, SUPPORT], ids=["rigid mount", "bush on support"])
def test_symmetric_rotor_separates_into_one_mass_models(support):
    # speed 0: no gyroscopics; bearings at +-a on identical films
    a = 12e-3
    rotor = RigidRotor(6.7e-3, 3.0e-8, 5.1e-7, (-a, a))
    result = RigidRotorSystem(rotor, (FILM, FILM), **support).modes(0.0)
    cyl = RotorBearingSystem(rotor.mass / 2, FILM, **support).model().poles()
    con = RotorBearingSystem(rotor.diametral_inertia / (2 * a**2), FILM, **support).model()
    assert rotor.conical_mass == pytest.approx(rotor.diametral_inertia / (2 * a**2))
    assert_same_spectrum(spectrum(result.of_kind("cylindrical")), cyl)
    assert_same_spectrum(spectrum(result.of_kind("conical")), con.poles())
    for m in result.modes:
        assert m.translation_fraction == pytest.approx(float(m.kind == "cylindrical"), abs=1e-12)


@pytest.mark.parametrize("speed", [3e3, 2e4])
def test_conical_frequencies_split_with_gyroscopics(speed):
    # undamped rotor on isotropic springs k at +-a: I_d w^2 -+ Omega I_p w - 2 k a^2 = 0
    k, a = 2e5, 10e-3
    rotor = RigidRotor(5e-3, 4e-7, 3e-7, (-a, a))
    spring = FilmCoefficients(k * np.eye(2), np.zeros((2, 2)))
    result = RigidRotorSystem(rotor, (spring, spring)).modes(speed)
    g, kr, idia = speed * rotor.polar_inertia, 2 * k * a**2, rotor.diametral_inertia
    root = np.sqrt(g**2 + 4 * idia * kr)
    expected = {"forward": (g + root) / (2 * idia), "backward": (-g + root) / (2 * idia)}
    conical = result.of_kind("conical")
    assert sorted(m.whirl for m in conical) == ["backward", "forward"]
    for m in conical:
        assert m.mode.damped_freq == pytest.approx(expected[m.whirl], rel=1e-10)
        assert abs(m.mode.eigenvalue.real) <= 1e-10 * abs(m.mode.eigenvalue)
    for m in result.of_kind("cylindrical"):
        assert m.mode.damped_freq == pytest.approx(np.sqrt(2 * k / rotor.mass), rel=1e-10)


def random_film(rng):
    """An anisotropic, cross-coupled film with positive-definite damping."""
    K = rng.uniform(-0.5, 0.5, (2, 2)) * 1e6
    K[np.diag_indices(2)] = rng.uniform(0.2, 2, 2) * 1e6
    L = rng.uniform(-1, 1, (2, 2))
    return FilmCoefficients(K, (L @ L.T + 0.3 * np.eye(2)) * 5 + rng.uniform(-0.5, 0.5, (2, 2)))


def hand_assembled(rotor, speed, films, bushes=None):
    """Eigenvalues of M q'' + (C + Omega G) q' + K q = 0, q = (x, y, theta_x, theta_y[,
    bush 1 x, y, bush 2 x, y]), without python-control."""
    m, idia, ip = rotor.mass, rotor.diametral_inertia, rotor.polar_inertia
    n = 4 if bushes is None else 8
    M, K, C = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    M[:4, :4] = np.diag([m, m, idia, idia])
    C[2, 3], C[3, 2] = speed * ip, -speed * ip
    for j, (z, film) in enumerate(zip(rotor.bearing_positions, films, strict=True)):
        # journal (u, v) = (x + z theta_y, y - z theta_x); minus the bush motion on a support
        T = np.zeros((2, n))
        T[:, :2] = np.eye(2)
        T[0, 3], T[1, 2] = z, -z
        if bushes is not None:
            m_b, k_e, c_e = bushes[j]
            b = slice(4 + 2 * j, 6 + 2 * j)
            T[:, b] = -np.eye(2)
            M[b, b] = m_b * np.eye(2)
            K[b, b] += k_e
            C[b, b] += c_e
        K += T.T @ film.K @ T
        C += T.T @ film.C @ T
    # the standard (balanced) eigenproblem of M^-1 [K C]: the generalised pencil is solved
    # unbalanced by LAPACK and loses digits on these SI-scaled matrices
    Minv = np.linalg.inv(M)
    return np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)],
                                       [-Minv @ K, -Minv @ C]]))


@pytest.mark.parametrize("seed", range(3))
def test_interconnect_matches_hand_assembled(seed):
    rng = np.random.default_rng(seed)
    rotor = RigidRotor(rng.uniform(1e-3, 1e-2), 2e-7, 4e-7,
                       (-rng.uniform(5e-3, 2e-2), rng.uniform(5e-3, 2e-2)))
    films = (random_film(rng), random_film(rng))
    speed = rng.uniform(1e3, 5e4)
    w = two_bearing_model(rotor, speed, films).poles()
    ref = hand_assembled(rotor, speed, films)
    np.testing.assert_allclose(match(ref, w), ref, rtol=1e-10)
    # different bushes and anisotropic supports at the two bearings
    bushes = [(rng.uniform(1e-4, 1e-3), np.diag(rng.uniform(1e4, 1e5, 2)),
               np.diag(rng.uniform(1, 20, 2))) for _ in range(2)]
    m_b, k_e, c_e = zip(*bushes, strict=True)
    w = RigidRotorSystem(rotor, films, m_b, k_e, c_e).model(speed).poles()
    ref = hand_assembled(rotor, speed, films, bushes)
    np.testing.assert_allclose(match(ref, w), ref, rtol=1e-10)


def test_impedance_film_without_elements_is_a_spring():
    rotor = RigidRotor(5e-3, 1e-7, 3e-7, (-8e-3, 12e-3))
    K = np.array([[3e5, 5e4], [-4e4, 2e5]])
    gas = RationalImpedance(K, np.zeros((0, 2, 2)), np.zeros(0), np.zeros(0), 0.0)
    spring = FilmCoefficients(K, np.zeros((2, 2)))
    w = RigidRotorSystem(rotor, (FILM, spring), film_models=(None, gas)).model(1e4).poles()
    ref = two_bearing_model(rotor, 1e4, (FILM, spring)).poles()
    np.testing.assert_allclose(match(ref, w), ref, rtol=1e-12)


def test_block_signals_and_force_lever():
    rotor = RigidRotor(2.0, 0.1, 0.5, (-0.2, 0.3))
    block = rigid_rotor_block(rotor, 0.0)
    assert block.input_labels == ["Fx_film1", "Fy_film1", "Fx_film2", "Fy_film2",
                                  "Fx_ext", "Fy_ext", "Mx_ext", "My_ext"]
    assert block.output_labels[:4] == ["x1", "y1", "vx1", "vy1"]
    # a force F_y at z = 0.3 accelerates y by F/m and theta_x by -z F / I_d
    acc = block.B[4:, 3]
    np.testing.assert_allclose(acc, [0.0, 1 / 2.0, -0.3 / 0.5, 0.0])
    # displacement at bearing 1 from theta_y: u = z theta_y
    np.testing.assert_allclose(block.C[0, :4], [1.0, 0.0, 0.0, -0.2])


def test_spindle_cylinder():
    """The uniform cylinder of the seed's spindle (its mass and polar inertia against the
    paper's are the cases waumans2011/rotor/... of stabkit.validation)."""
    rotor = RigidRotor.cylinder(6e-3, 30e-3, density=7850)
    assert rotor.mass == pytest.approx(7850 * np.pi * 3e-3**2 * 30e-3, rel=1e-12)
    assert rotor.polar_inertia == pytest.approx(rotor.mass * 3e-3**2 / 2, rel=1e-12)
    assert rotor.diametral_inertia == pytest.approx(rotor.mass * (3 * 3e-3**2 + 0.03**2) / 12)
    assert rotor.bearing_positions == (-15e-3, 15e-3)
    assert rotor.cylindrical_mass == pytest.approx(rotor.mass / 2)
    assert RigidRotor.cylinder(6e-3, 30e-3, mass=5e-3).mass == 5e-3


@pytest.mark.parametrize("kwargs, message", [
    ({"mass": 0.0}, "rotor mass must be a finite positive number"),
    ({"mass": -1.0}, "rotor mass"),
    ({"diametral_inertia": np.nan}, "diametral inertia"),
    ({"polar_inertia": 2.0}, r"polar inertia must lie in \[0, 2 \* diametral inertia\]"),
    ({"bearing_positions": (0.1, 0.1)}, "distinct and ordered"),
    ({"bearing_positions": (0.1,)}, "two axial positions"),
])
def test_bad_rotor_input(kwargs, message):
    args = {"mass": 1.0, "polar_inertia": 0.1, "diametral_inertia": 0.5,
            "bearing_positions": (-0.1, 0.1)} | kwargs
    with pytest.raises(InputError, match=message):
        RigidRotor(**args)


def test_bad_system_input():
    rotor = RigidRotor(1.0, 0.1, 0.5, (-0.1, 0.1))
    with pytest.raises(InputError, match="two films .one per bearing., got 1"):
        two_bearing_model(rotor, 0.0, [FILM])
    with pytest.raises(InputError, match="two films .one per bearing., got 3"):
        RigidRotorSystem(rotor, (FILM, FILM, FILM))
    with pytest.raises(InputError, match="must be given together"):
        two_bearing_model(rotor, 0.0, (FILM, FILM), bush_mass=1e-3)
    with pytest.raises(InputError, match="must be given together"):
        RigidRotorSystem(rotor, (FILM, FILM), support_stiffness=1e5)
    with pytest.raises(InputError, match="support damping must be one value for both"):
        RigidRotorSystem(rotor, (FILM, FILM), 1e-3, 1e5, (1.0, 2.0, 3.0))
    with pytest.raises(InputError, match="bush mass must be a finite positive number"):
        RigidRotorSystem(rotor, (FILM, FILM), (1e-3, 0.0), 1e5, 1.0)
    with pytest.raises(InputError, match="FilmCoefficients or RationalImpedance, got dict"):
        two_bearing_model(rotor, 0.0, (FILM, {}))
    with pytest.raises(InputError, match="speed must be a finite number"):
        two_bearing_model(rotor, np.inf, (FILM, FILM))
    with pytest.raises(InputError, match="density or its mass, not both"):
        RigidRotor.cylinder(6e-3, 30e-3, density=7850, mass=1e-3)
    with pytest.raises(InputError, match="no rigid-rotor states"):
        rigid_rotor_modes(rotor, RotorBearingSystem(1.0, FILM).model())


def test_modes_plot_and_dict():
    rotor = RigidRotor(6.7e-3, 3.0e-8, 5.1e-7, (-10e-3, 14e-3))
    result = RigidRotorSystem(rotor, (FILM, FILM), **SUPPORT).modes(5e4)
    assert {m.kind for m in result.modes} == {"cylindrical", "conical"}
    ax = result.plot(count=3)
    assert len(ax.lines) >= 3 and "[mm]" in ax.get_xlabel()
    data = result.to_dict()
    assert len(data["modes"]) == len(result.modes) and data["speed"] == 5e4
