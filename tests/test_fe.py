"""FE rotor: element matrices, textbook examples, closed forms, mesh convergence, models.

Sources, one per test (see each docstring):
* Friswell et al., Dynamics of Rotating Machines (2010), Examples 5.9.1, 5.9.5, 5.9.9: their
  frequencies are the cases friswell2010/... of stabkit.validation (tests/test_validation.py);
  here the whirl directions;
* closed forms: Euler-Bernoulli pinned-pinned and free-free beams (Blevins, Formulas for
  Natural Frequency and Mode Shape, 1979, table 8-1); the simply supported Timoshenko beam,
  spinning or not (the frequency equation of the Timoshenko equations for sin/cos modes, as
  in Zu & Han, J. Appl. Mech. 59 (1992) S197); the cantilever tip flexibility and the
  Jeffcott rotor (strength of materials); Rayleigh damping zeta = alpha/(2 w) + beta w/2;
* independent paths: shape-function quadrature of the element matrices (Friedman &
  Kosmatka, Comput. Struct. 47 (1993) 473) and hand-assembled companion matrices for the
  python-control models.
"""

import numpy as np
import pytest
from helpers import match
from threadpoolctl import threadpool_limits

from stabkit import FilmCoefficients, InputError
from stabkit.campbell import CampbellDiagram
from stabkit.fe import (
    STEEL,
    Disk,
    FERotor,
    LinearBearing,
    Material,
    Shaft,
    beam_element,
    cowper_shear_coefficient,
)
from stabkit.fe_modes import fe_campbell, fe_rotor_modes
from stabkit.models import fe_rotor_bearing_model, fe_rotor_model, two_bearing_model
from stabkit.rotor import RigidRotor
from stabkit.validation.fe import example

MAT = Material(2.0e11, 7800.0, poisson_ratio=0.3)
RPM = np.pi / 30


@pytest.fixture(autouse=True, scope="module")
def one_blas_thread():
    """Dense eigenproblems of a few hundred states run fastest on one BLAS thread."""
    with threadpool_limits(limits=1, user_api="blas"):
        yield


def section(d):
    return np.pi * d**2 / 4, np.pi * d**4 / 64


def frequencies(modes, whirl=None):
    """Natural frequencies |s| [rad/s] of the modes above 1 rad/s (no rigid-body modes)."""
    return np.array([m.mode.natural_freq for m in modes.modes if m.mode.natural_freq > 1
                     and whirl in (None, m.mode.whirl)])


def order(errors):
    """Observed convergence orders from errors at element counts halving h."""
    e = np.abs(np.asarray(errors))
    return np.log2(e[:-1] / e[1:])


# --- element matrices -----------------------------------------------------------------

def iie_shape_functions(xi, L, phi):
    """Friedman & Kosmatka (1993): deflection N, rotation R and their z-derivatives."""
    c = 1 / (1 + phi)
    N = c * np.array([1 - 3 * xi**2 + 2 * xi**3 + phi * (1 - xi),
                      L * (xi - 2 * xi**2 + xi**3 + phi * (xi - xi**2) / 2),
                      3 * xi**2 - 2 * xi**3 + phi * xi,
                      L * (-xi**2 + xi**3 + phi * (xi**2 - xi) / 2)])
    R = c * np.array([6 * (xi**2 - xi) / L, 1 - 4 * xi + 3 * xi**2 + phi * (1 - xi),
                      -6 * (xi**2 - xi) / L, -2 * xi + 3 * xi**2 + phi * xi])
    dN = c * np.array([(-6 * xi + 6 * xi**2 - phi) / L,
                       1 - 4 * xi + 3 * xi**2 + phi * (1 - 2 * xi) / 2,
                       (6 * xi - 6 * xi**2 + phi) / L,
                       -2 * xi + 3 * xi**2 + phi * (2 * xi - 1) / 2])
    dR = c * np.array([6 * (2 * xi - 1) / L**2, (-4 + 6 * xi - phi) / L,
                       -6 * (2 * xi - 1) / L**2, (-2 + 6 * xi + phi) / L])
    return N, R, dN, dR


@pytest.mark.parametrize("phi", [0.0, 0.08, 0.7, 3.0])
def test_element_matrices_are_shape_function_integrals(phi):
    L, EI, rA, rI = 0.3, 2.0e3, 3.0, 0.5e-3
    kGA = 12 * EI / (phi * L**2) if phi else None
    x, w = np.polynomial.legendre.leggauss(6)     # exact for these degree-6 integrands
    K, Mt, Mr = (np.zeros((4, 4)) for _ in range(3))
    for xi, wq in zip((x + 1) / 2, w * L / 2, strict=True):
        N, R, dN, dR = iie_shape_functions(xi, L, phi)
        K += wq * EI * np.outer(dR, dR)
        if kGA:
            K += wq * kGA * np.outer(dN - R, dN - R)
        Mt += wq * rA * np.outer(N, N)
        Mr += wq * rI * np.outer(R, R)
    for ours, ref in zip(beam_element(L, EI, rA, rI, phi), (K, Mt, Mr), strict=True):
        np.testing.assert_allclose(ours, ref, rtol=1e-12, atol=1e-14 * np.abs(ref).max())


def test_euler_bernoulli_element_is_the_classical_one():
    # consistent mass rho A L / 420 [156, 22 L, 54, -13 L; ...] (Przemieniecki 1968)
    L = 0.4
    K, Mt, Mr = beam_element(L, 1.0, 420 / L, 0.0, 0.0)
    np.testing.assert_allclose(Mt[0], [156, 22 * L, 54, -13 * L])
    np.testing.assert_allclose(Mt[1], [22 * L, 4 * L**2, 13 * L, -3 * L**2])
    np.testing.assert_allclose(K[1] * L**3, [6 * L, 4 * L**2, -6 * L, 2 * L**2])
    assert not Mr.any()


def test_cowper_shear_coefficient():
    # Cowper (1966) table 1: solid circle 6(1+nu)/(7+6nu); thin tube 2(1+nu)/(4+3nu)
    assert cowper_shear_coefficient(0.3, 0.0) == pytest.approx(6 * 1.3 / 8.8)
    assert cowper_shear_coefficient(0.3, 1.0) == pytest.approx(2 * 1.3 / 4.9)


# --- textbook rotors --------------------------------------------------------------------

def test_friswell_example_5_9_1_whirl_directions():
    """Example 5.9.1 at 4000 rpm: the first six modes alternate backward and forward whirl
    (their frequencies are the cases friswell2010/... of stabkit.validation)."""
    rotor, bearings = example("5.9.1")
    modes = fe_rotor_modes(rotor, 4000 * RPM, bearings)
    assert [m.mode.whirl for m in modes.modes[:6]] == ["backward", "forward"] * 3


# --- closed forms and mesh convergence ----------------------------------------------------

def test_pinned_euler_bernoulli_shaft_and_h4_convergence():
    """w_n = (n pi / L)^2 sqrt(E I / rho A) (Blevins table 8-1), Euler-Bernoulli elements."""
    L, d = 1.0, 0.02
    A, I = section(d)
    exact = (np.arange(1, 4) * np.pi / L) ** 2 * np.sqrt(MAT.youngs_modulus * I
                                                         / (MAT.density * A))
    errors = []
    for n in (4, 8, 16):
        rotor = FERotor.uniform(L, d, n, material=MAT, shear_deformation=False,
                                rotary_inertia=False)
        f = frequencies(fe_rotor_modes(rotor, 0.0, pinned=(0, n)))[0:6:2]
        errors.append(f / exact - 1)
    assert np.all(np.abs(errors[-1]) < 1e-4)             # 16 elements: within 0.01 %
    assert np.all(np.asarray(errors) > 0)                # consistent mass: from above
    np.testing.assert_allclose(order([e[0] for e in errors]), 4.0, atol=0.1)
    np.testing.assert_allclose(order([e[1] for e in errors]), 4.0, atol=0.2)


def test_free_free_euler_bernoulli_shaft_and_h4_convergence():
    """beta_n L = 4.73004, 7.85320 (Blevins table 8-1); 4 rigid-body modes near zero."""
    L, d = 0.8, 0.03
    A, I = section(d)
    exact = (np.array([4.730040745, 7.853204624]) / L) ** 2 \
        * np.sqrt(MAT.youngs_modulus * I / (MAT.density * A))
    errors = []
    for n in (4, 8, 16):
        rotor = FERotor.uniform(L, d, n, material=MAT, shear_deformation=False,
                                rotary_inertia=False)
        modes = fe_rotor_modes(rotor)
        rigid = [m for m in modes.modes if m.mode.natural_freq < 1e-4 * exact[0]]
        assert len(rigid) >= 4
        errors.append(frequencies(modes)[[0, 2]] / exact - 1)
    assert np.all(np.abs(errors[-1]) < 5e-5)
    np.testing.assert_allclose(order([e[0] for e in errors]), 4.0, atol=0.4)


def timoshenko_pinned(n, L, d, material, speed=0.0):
    """(forward, backward) frequencies [rad/s] of mode n of a simply supported (spinning)
    Timoshenko shaft: w = W sin(k z), psi = Psi cos(k z), k = n pi / L, in the whirl
    coordinates give (kGA k^2 - rho A w^2)(EI k^2 + kGA - rho I w^2 + rho I_p Omega w)
    = (kGA k)^2, forward whirl w > 0, backward w < 0 (Zu & Han 1992)."""
    A, I = section(d)
    E, G, rho = material.youngs_modulus, material.shear_modulus, material.density
    kGA = cowper_shear_coefficient(material.poisson_ratio, 0.0) * G * A
    k = n * np.pi / L
    p = (np.poly1d([-rho * A, 0, kGA * k**2])
         * np.poly1d([-rho * I, 2 * rho * I * speed, E * I * k**2 + kGA]) - (kGA * k) ** 2)
    r = p.roots
    r = r[np.abs(r.imag) < 1e-9 * np.abs(r)].real
    return r[r > 0].min(), -r[r < 0].max()


def test_thick_timoshenko_shaft_closed_form_and_convergence():
    """L/d = 5: shear and rotary inertia lower the first two frequencies by 4 and 14 % from
    Euler-Bernoulli; 16 elements are within 0.02 % and 0.2 %. The error falls as h^2, not
    h^4: the
    shear strain w' - psi is constant in each element."""
    L, d = 1.0, 0.2
    A, I = section(d)
    exact = np.array([timoshenko_pinned(n, L, d, MAT)[0] for n in (1, 2)])
    eb = (np.arange(1, 3) * np.pi / L) ** 2 * np.sqrt(MAT.youngs_modulus * I
                                                      / (MAT.density * A))
    assert exact[0] < 0.97 * eb[0] and exact[1] < 0.9 * eb[1]
    errors = []
    for n in (4, 8, 16):
        f = frequencies(fe_rotor_modes(FERotor.uniform(L, d, n, material=MAT), 0.0,
                                       pinned=(0, n)))
        errors.append(f[[0, 2]] / exact - 1)
    assert abs(errors[-1][0]) < 2e-4 and abs(errors[-1][1]) < 2e-3
    np.testing.assert_allclose(order([e[0] for e in errors]), 2.0, atol=0.15)


def test_slender_timoshenko_shaft_is_euler_bernoulli():
    """L/d = 100: within 1e-5 of the Timoshenko closed form, 0.02 % below Euler-Bernoulli."""
    L, d, n = 2.0, 0.02, 16
    A, I = section(d)
    eb = (np.pi / L) ** 2 * np.sqrt(STEEL.youngs_modulus * I / (STEEL.density * A))
    f = frequencies(fe_rotor_modes(FERotor.uniform(L, d, n), 0.0, pinned=(0, n)))[0]
    assert f == pytest.approx(timoshenko_pinned(1, L, d, STEEL)[0], rel=1e-5)
    assert 0 < 1 - f / eb < 2e-4


@pytest.mark.parametrize("speed", [3e3, 2e4])
def test_spinning_timoshenko_shaft_forward_and_backward_whirl(speed):
    """The gyroscopic matrix: forward whirl stiffens, backward softens, as the closed form
    (16 elements: first mode within 0.05 %, second within 0.25 %, the h^2 shear error)."""
    L, d, n = 1.0, 0.2, 16
    modes = fe_rotor_modes(FERotor.uniform(L, d, n, material=MAT), speed, pinned=(0, n))
    fwd, bwd = frequencies(modes, "forward"), frequencies(modes, "backward")
    for mode, tol in ((1, 5e-4), (2, 2.5e-3)):
        f_ref, b_ref = timoshenko_pinned(mode, L, d, MAT, speed)
        assert f_ref > b_ref
        assert fwd[mode - 1] == pytest.approx(f_ref, rel=tol)
        assert bwd[mode - 1] == pytest.approx(b_ref, rel=tol)


def test_overhung_disk_gyroscopic_closed_form():
    """A disk (m, I_d, I_p) at the tip of a massless clamped shaft: with the cantilever tip
    stiffness K = inv([[L^3/3, L^2/2], [L^2/2, L]] / EI) on (w, psi), the whirl frequencies
    solve det([[k11 - m w^2, k12], [k12, k22 - I_d w^2 + I_p Omega w]]) = 0."""
    L, d, m, idia, ip, speed = 0.4, 0.02, 5.0, 0.02, 0.035, 800.0
    light = Material(2.1e11, 1e-4, poisson_ratio=0.3)         # shaft mass 1e-8 kg
    rotor = FERotor.uniform(L, d, 1, material=light, disks=[Disk(1, m, ip, idia)],
                            shear_deformation=False, rotary_inertia=False)
    EI = light.youngs_modulus * section(d)[1]
    k = np.linalg.inv(np.array([[L**3 / 3, L**2 / 2], [L**2 / 2, L]]) / EI)
    p = (np.poly1d([-m, 0, k[0, 0]]) * np.poly1d([-idia, ip * speed, k[1, 1]])
         - k[0, 1] ** 2)
    r = np.sort(p.roots.real)
    modes = fe_rotor_modes(rotor, speed, clamped=(0,))
    np.testing.assert_allclose(np.sort(frequencies(modes, "forward"))[:2], r[r > 0],
                               rtol=1e-6)
    np.testing.assert_allclose(np.sort(frequencies(modes, "backward"))[:2],
                               np.sort(-r[r < 0]), rtol=1e-6)


def test_rayleigh_damping_ratio():
    """C = alpha M + beta K: zeta = alpha / (2 w) + beta w / 2 for every mode at rest."""
    alpha, beta, n = 2.0, 2e-6, 8
    rotor = FERotor.uniform(1.0, 0.03, n, alpha=alpha, beta=beta)
    for mode in fe_rotor_modes(rotor, 0.0, pinned=(0, n)).modes[:6]:
        w = mode.mode.natural_freq
        assert mode.mode.damping_ratio == pytest.approx(alpha / (2 * w) + beta * w / 2,
                                                        rel=1e-8)


# --- forces ------------------------------------------------------------------------------

def test_gravity_sag_of_pinned_shaft():
    """Midspan sag 5 q L^4/(384 EI) + q L^2/(8 kappa G A) (bending plus shear); the
    consistent loads make the nodes exact."""
    L, d, n = 1.0, 0.05, 8
    rotor = FERotor.uniform(L, d, n)
    A, I = section(d)
    q = STEEL.density * A * 9.80665
    kGA = cowper_shear_coefficient(STEEL.poisson_ratio, 0.0) * STEEL.shear_modulus * A
    sag = 5 * q * L**4 / (384 * STEEL.youngs_modulus * I) + q * L**2 / (8 * kGA)
    g = rotor.gravity_force()
    assert g[1::4].sum() == pytest.approx(-rotor.mass * 9.80665)
    u = rotor.static_deflection(g, pinned=(0, n))
    assert u[n // 2, 1] == pytest.approx(-sag, rel=1e-10)
    assert np.abs(u[:, [0, 3]]).max() == 0.0
    # end slope dv/dz = -theta_x = -q L^3 / (24 EI)
    assert -u[0, 2] == pytest.approx(-q * L**3 / (24 * STEEL.youngs_modulus * I), rel=1e-10)


def test_cantilever_tip_load():
    """Tip deflection P L^3/(3 EI) + P L/(kappa G A) and slope P L^2/(2 EI) of a clamped
    Timoshenko shaft; a tip moment turns the tip by M L / EI."""
    L, d, n, P, Mo = 0.5, 0.03, 5, 100.0, 20.0
    rotor = FERotor.uniform(L, d, n)
    A, I = section(d)
    EI = STEEL.youngs_modulus * I
    kGA = cowper_shear_coefficient(STEEL.poisson_ratio, 0.0) * STEEL.shear_modulus * A
    tip = rotor.static_deflection(rotor.point_force(n, fx=P, mx=Mo), clamped=(0,))[n]
    assert tip[0] == pytest.approx(P * L**3 / (3 * EI) + P * L / kGA, rel=1e-10)
    assert tip[3] == pytest.approx(P * L**2 / (2 * EI), rel=1e-10)      # du/dz = theta_y
    assert tip[2] == pytest.approx(Mo * L / EI, rel=1e-10)
    assert rotor.dof(n, "theta_y") == 4 * n + 3


def test_unbalance_response_of_jeffcott_rotor():
    """A point mass m at midspan of a (nearly) massless pinned shaft: forward circular orbit
    of radius m e Omega^2 / (48 EI / L^3 - m Omega^2)."""
    L, d, m, me = 1.0, 0.02, 10.0, 1e-4
    light = Material(2.1e11, 1e-4, poisson_ratio=0.3)
    rotor = FERotor.uniform(L, d, 2, material=light, disks=[Disk(1, m, 0.0, 0.0)],
                            shear_deformation=False)
    k = 48 * light.youngs_modulus * section(d)[1] / L**3
    for speed in (0.5 * np.sqrt(k / m), 2.0 * np.sqrt(k / m)):
        q = rotor.harmonic_response(rotor.unbalance_force(1, me, speed), speed,
                                    pinned=(0, 2))[1]
        x, y = q[0], q[1]
        assert x == pytest.approx(me * speed**2 / (k - m * speed**2), rel=1e-6)
        assert y == pytest.approx(-1j * x)                  # x -> y: forward whirl
    f = rotor.unbalance_force(1, me, 100.0, phase=np.pi / 2)
    assert f[4:6] == pytest.approx([1j * me * 1e4, me * 1e4])


# --- python-control models ---------------------------------------------------------------

def paper_rotor(**kwargs):
    """The seed paper's rotor: 700 mm x 15 mm shaft, 18 elements, a 94.7 mm x 47 mm disk."""
    disk = Disk.from_geometry(6, 0.0947, 0.047, inner_diameter=0.015)
    return FERotor.uniform(0.7, 0.015, 18, disks=[disk], **kwargs)


def companion_eigenvalues(M, C, K):
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    return np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)],
                                       [-Minv @ K, -Minv @ C]]))


def random_film(rng):
    K = rng.uniform(-0.4, 0.4, (2, 2)) * 1e5
    K[np.diag_indices(2)] = rng.uniform(1, 5, 2) * 1e5
    L = rng.uniform(-1, 1, (2, 2))
    return FilmCoefficients(K, (L @ L.T + 0.5 * np.eye(2)) * 40)


def test_block_eigenvalues_equal_assembled_matrices():
    rng = np.random.default_rng(1)
    rotor, speed = paper_rotor(alpha=0.3, beta=2e-6), 400.0
    films = {2: random_film(rng), 16: random_film(rng)}
    bearings = [LinearBearing.from_film(j, f) for j, f in films.items()]
    block = fe_rotor_model(rotor, speed, [2, 6, 16], bearings=bearings)
    m = rotor.assemble()
    np.testing.assert_allclose(m.C, 0.3 * m.M + 2e-6 * m.K)
    np.testing.assert_allclose(m.G, -m.G.T)
    K, C = m.K.copy(), m.C + speed * m.G
    for j, f in films.items():
        K[4 * j:4 * j + 2, 4 * j:4 * j + 2] += f.K
        C[4 * j:4 * j + 2, 4 * j:4 * j + 2] += f.C
    ref = companion_eigenvalues(m.M, C, K)
    np.testing.assert_allclose(match(ref, block.poles()), ref, rtol=1e-9)
    assert block.input_labels == ["Fx_2", "Fy_2", "Fx_6", "Fy_6", "Fx_16", "Fy_16"]
    assert block.output_labels[4:8] == ["x_6", "y_6", "vx_6", "vy_6"]
    # a force Fy at node 6 accelerates the dofs by M^-1 e_y6
    n = rotor.n_dof
    np.testing.assert_allclose(block.B[n:, 3], np.linalg.solve(m.M, np.eye(n)[:, 25]))


@pytest.mark.parametrize("support", [False, True], ids=["rigid mount", "bush on support"])
def test_bearing_system_eigenvalues_equal_assembled_matrices(support):
    rng = np.random.default_rng(2)
    rotor, speed = paper_rotor(beta=1e-6), 350.0
    films = {2: random_film(rng), 16: random_film(rng)}
    bush = {2: (0.05, 2e5, 30.0), 16: (0.08, 1e5, 60.0)}
    if support:
        mb, ke, ce = ({j: b[i] for j, b in bush.items()} for i in range(3))
        model = fe_rotor_bearing_model(rotor, speed, films, mb, ke, ce)
    else:
        model = fe_rotor_bearing_model(rotor, speed, films)
    m, n = rotor.assemble(), rotor.n_dof
    nb = 2 * len(bush) if support else 0
    M, K, C = (np.zeros((n + nb, n + nb)) for _ in range(3))
    M[:n, :n], K[:n, :n], C[:n, :n] = m.M, m.K, m.C + speed * m.G
    for k, (j, f) in enumerate(films.items()):
        T = np.zeros((2, n + nb))
        T[:, 4 * j:4 * j + 2] = np.eye(2)
        if support:
            b = slice(n + 2 * k, n + 2 * k + 2)
            T[:, b] = -np.eye(2)
            M[b, b] = bush[j][0] * np.eye(2)
            K[b, b] += bush[j][1] * np.eye(2)
            C[b, b] += bush[j][2] * np.eye(2)
        K += T.T @ f.K @ T
        C += T.T @ f.C @ T
    ref = companion_eigenvalues(M, C, K)
    w = model.poles()
    assert w.size == ref.size
    np.testing.assert_allclose(match(ref, w), ref, rtol=1e-9)
    assert model.input_labels == ["Fx_6", "Fy_6"]
    assert model.output_labels[:6] == ["x_2", "y_2", "x_6", "y_6", "x_16", "y_16"]
    assert ("xb_16" in model.output_labels) == support


def lowest(w, count=6):
    w = w[w.imag > 0]
    return w[np.argsort(np.abs(w))][:count]


def test_modal_reduction_converges_to_full_model():
    """Craig-Bampton (bearing-node translations plus pinned modes): the six lowest modes
    approach those of the full model as modes are added."""
    rng = np.random.default_rng(3)
    rotor, speed = paper_rotor(alpha=0.5, beta=1e-5), 300.0
    films = {2: random_film(rng), 16: random_film(rng)}
    full = lowest(fe_rotor_bearing_model(rotor, speed, films).poles())
    errors = []
    for count in (2, 8, 16):
        model = fe_rotor_bearing_model(rotor, speed, films, modal=count)
        assert model.nstates == 4 * (3 + count)
        errors.append(np.max(np.abs(lowest(model.poles()) - full) / np.abs(full)))
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] < 1e-4 and errors[2] < 1e-5
    block = fe_rotor_model(rotor, speed, [2, 16], modal=4)
    assert block.state_labels[:4] == ["n2_x", "n2_y", "n16_x", "n16_y"]


def test_modal_reduction_without_modes_is_the_rigid_rotor():
    """With no pinned modes, the constraint modes of two end nodes are the rigid-body
    motions and the consistent mass is exact for them: the reduced model is the rigid
    cylinder of :mod:`stabkit.rotor` (m, I_d = m (3 r^2 + L^2)/12, I_p = m d^2/8), at any
    shaft stiffness and speed."""
    L, d, n, speed = 0.3, 0.04, 6, 2e3
    rotor = FERotor.uniform(L, d, n, start=-L / 2)
    films = (FilmCoefficients.isotropic(1e6, 2e5, 300.0),
             FilmCoefficients([[3e6, 1e5], [-4e5, 2e6]], [[500.0, 20.0], [10.0, 400.0]]))
    bearings = [LinearBearing.from_film(j, f) for j, f in zip((0, n), films, strict=True)]
    reduced = fe_rotor_model(rotor, speed, [0, n], 0, bearings=bearings).poles()
    rigid = RigidRotor.cylinder(d, L, density=STEEL.density)
    ref = two_bearing_model(rigid, speed, films).poles()
    assert reduced.size == ref.size == 8
    np.testing.assert_allclose(match(ref, reduced), ref, rtol=1e-9)


# --- seed-paper rotor, Campbell, results ----------------------------------------------------

def test_paper_rotor_first_critical_speed_is_of_the_order_of_37_hz():
    """Informative: the seed paper reports a first critical speed near 37 Hz; the rotor
    pinned at nodes 2 and 16 (paper nodes 3 and 17 if those count from 1) has it at
    about 44 Hz (the paper's bearings are not rigid)."""
    rotor = paper_rotor()
    campbell = fe_campbell(rotor, np.linspace(0.0, 2 * np.pi * 80, 17), pinned=(2, 16),
                           count=4)
    crit = campbell.critical_speeds() / (2 * np.pi)
    assert crit.size == 1 and 30 < crit[0] < 55
    # at the critical speed the forward mode's frequency equals the speed
    modes = fe_rotor_modes(rotor, crit[0] * 2 * np.pi, pinned=(2, 16))
    assert frequencies(modes, "forward")[0] / (2 * np.pi) == pytest.approx(crit[0], rel=2e-3)


def test_campbell_forward_rises_backward_falls():
    rotor, bearings = example("5.9.1")
    c = fe_campbell(rotor, np.linspace(0, 4000 * RPM, 5), bearings, count=4)
    f = c.frequencies
    assert f.shape == (5, 4)
    assert c.whirl[-1].tolist() == ["backward", "forward", "backward", "forward"]
    assert f[-1, 1] > f[0, 1] and f[-1, 0] < f[0, 0]
    assert isinstance(c.diagram, CampbellDiagram)
    ax = c.plot()
    assert "rpm" in ax.get_xlabel() and "Hz" in ax.get_ylabel()
    assert c.to_dict()["frequencies_Hz"][0][0] == pytest.approx(f[0, 0])


@pytest.mark.parametrize("speed", [0.0, 4000 * RPM])
def test_the_lowest_oscillating_modes_alone_are_those_of_all_modes(speed):
    """The ``count`` modes a Campbell diagram keeps (eigenvalues alone, then their vectors by
    inverse iteration; at rest, where whirl pairs repeat, the eigenvectors LAPACK chooses)
    are the first oscillating ones of the full eigendecomposition: eigenvalues to round-off
    of the largest (1e-12 of it), whirl alike, shapes to 1e-9 up to the phase (the largest
    translation of a circular whirl is x or y by round-off)."""
    rotor, bearings = example("5.9.1")
    full = [m for m in fe_rotor_modes(rotor, speed, bearings).modes
            if m.mode.whirl != "none"][:6]
    kept = fe_rotor_modes(rotor, speed, bearings, count=6)
    assert len(kept.modes) == 6
    top = np.abs(kept.eigenvalues).max()
    for a, b in zip(full, kept.modes, strict=True):
        assert abs(a.mode.eigenvalue - b.mode.eigenvalue) < 1e-12 * top
        assert a.mode.whirl == b.mode.whirl
        if speed:                     # a repeated pair has no one shape
            phase = np.vdot(b.shape, a.shape)
            np.testing.assert_allclose(b.shape * phase / abs(phase), a.shape, atol=1e-9)


def test_modes_plot_and_dict():
    rotor, bearings = example("5.9.1")
    modes = fe_rotor_modes(rotor, 4000 * RPM, bearings)
    m = modes.modes[0]
    assert m.shape.shape == (7, 4)
    assert np.abs(m.shape[:, :2]).max() == pytest.approx(1.0)
    assert np.abs(m.deflection()).max() == pytest.approx(1.0)
    ax = modes.plot(count=3)
    assert len(ax.lines) >= 3 and "[mm]" in ax.get_xlabel()
    assert modes.to_dict()["bearing_nodes"] == [0, 6]
    assert fe_rotor_modes(FERotor.uniform(1.0, 0.02, 4)).plot().get_legend() is not None


# --- input errors ------------------------------------------------------------------------

def test_bearing_at_missing_node():
    rotor = paper_rotor()
    message = "bearing at node 19, which does not exist: the rotor has nodes 0 to 18"
    with pytest.raises(InputError, match=message):
        fe_rotor_modes(rotor, 0.0, [LinearBearing(19, 1e6)])
    film = FilmCoefficients.isotropic(1e6, 0.0, 100.0)
    with pytest.raises(InputError, match=message):
        fe_rotor_bearing_model(rotor, 0.0, {2: film, 19: film})
    with pytest.raises(InputError, match=message):
        fe_rotor_model(rotor, 0.0, [2, 19])
    with pytest.raises(InputError, match="disk at node 7, which does not exist"):
        FERotor.uniform(1.0, 0.02, 6, disks=[Disk(7, 1.0, 0.01, 0.01)])
    with pytest.raises(InputError, match="pinned at node -1"):
        fe_rotor_modes(rotor, 0.0, pinned=(-1,))
    with pytest.raises(InputError, match="must be an integer node index"):
        fe_rotor_modes(rotor, 0.0, [LinearBearing(2.5, 1e6)])


def test_film_with_a_negative_direct_stiffness_is_a_bearing():
    """An oil film's k_xx can be negative (a lobed bore at high speed and light load): the
    bearing is accepted, and the modes are the eigenvalues of the assembled state matrix
    with it."""
    K = np.array([[-8.6e4, 9.1e6], [-7.6e6, 7.6e6]])
    C = np.array([[2e4, 1e3], [1e3, 3e4]])
    rotor = FERotor.uniform(0.3, 0.03, 4)
    speed = 100.0
    modes = fe_rotor_modes(rotor, speed,
                           [LinearBearing(0, K, C), LinearBearing(4, 1e7, 1e3)])
    m = rotor.assemble()
    Kt, Ct = m.K.copy(), m.C + speed * m.G
    Kt[:2, :2] += K
    Ct[:2, :2] += C
    Kt[16:18, 16:18] += 1e7 * np.eye(2)
    Ct[16:18, 16:18] += 1e3 * np.eye(2)
    n = rotor.n_dof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(m.M, Kt), -np.linalg.solve(m.M, Ct)]])
    np.testing.assert_allclose(np.sort_complex(modes.eigenvalues),
                               np.sort_complex(np.linalg.eigvals(A)), rtol=1e-6)


@pytest.mark.parametrize("build, message", [
    (lambda: Material(2e11, 7800), "shear modulus or its Poisson's ratio"),
    (lambda: Material(2e11, 7800, 8e10, 0.3), "shear modulus or its Poisson's ratio"),
    (lambda: Material(2e11, 7800, poisson_ratio=0.6), r"Poisson's ratio must lie in"),
    (lambda: Material(-2e11, 7800, poisson_ratio=0.3), "Young's modulus must be"),
    (lambda: Shaft([0.0, 0.2, 0.1], 0.02), "strictly increasing"),
    (lambda: Shaft([0.0, 0.1], 0.02, 0.03), r"inner diameters must lie in \[0, outer"),
    (lambda: Shaft([0.0, 0.1, 0.2], [0.02, 0.02, 0.02]), "one per element .2."),
    (lambda: FERotor.uniform(1.0, 0.02, 0), "number of elements must be a positive"),
    (lambda: Disk(0, 1.0, 0.5, 0.1), r"0 <= I_p <= 2 I_d"),
    (lambda: Disk.from_geometry(0, 0.1, 0.01, 0.2), "disk inner diameter must lie"),
    (lambda: FERotor.uniform(1.0, 0.02, 4, alpha=-1.0), "damping alpha must be"),
    (lambda: LinearBearing(0, 1e6, [[1.0, 0.0], [0.0, -1.0]]),
     "bearing damping must have a non-negative diagonal"),
])
def test_bad_input(build, message):
    with pytest.raises(InputError, match=message):
        build()


def test_bad_model_input():
    rotor = paper_rotor()
    film = FilmCoefficients.isotropic(1e6, 0.0, 100.0)
    with pytest.raises(InputError, match="at least two interface nodes"):
        fe_rotor_model(rotor, 0.0, [2], modal=4)
    with pytest.raises(InputError, match="modal must be a number of modes"):
        fe_rotor_model(rotor, 0.0, [2, 16], modal=500)
    with pytest.raises(InputError, match="must be given together"):
        fe_rotor_bearing_model(rotor, 0.0, {2: film, 16: film}, bush_mass=0.05)
    with pytest.raises(InputError, match="given for the bearing nodes"):
        fe_rotor_bearing_model(rotor, 0.0, {2: film, 16: film}, {2: 0.05}, 1e5, 10.0)
    with pytest.raises(InputError, match="FilmCoefficients or RationalImpedance"):
        fe_rotor_bearing_model(rotor, 0.0, {2: film, 16: "oil"})
    with pytest.raises(InputError, match="do not hold the rotor"):
        rotor.static_deflection(rotor.gravity_force())
    with pytest.raises(InputError, match="speed must be a finite number"):
        fe_rotor_modes(rotor, np.nan)
    with pytest.raises(InputError, match="force must be a finite vector of length 76"):
        rotor.harmonic_response(np.zeros(10), 100.0)
    with pytest.raises(InputError, match="speeds must be at least two"):
        fe_campbell(rotor, [100.0, 50.0])
