"""Every verifier fed a wrong input that it must reject.

A check that passes a right answer proves little unless it also fails a wrong one: each
certificate condition is broken on its own (the others left valid), and each iteration that
reports convergence is stopped before it converges.
"""

import dataclasses

import numpy as np
import pytest

from stabkit import BearingGeometry, ConvergenceError, FilmCoefficients, RotorBearingSystem
from stabkit.film.compressible import GasFilmProblem
from stabkit.film.incompressible import ReynoldsProblem, equilibrium
from stabkit.optimize import Certificate, design_support, design_support_si
from stabkit.roots import polynomial_roots

BOUNDS = ((0.01, 10.0), (0.1, 100.0))
GROUPS = (0.1, (0.5, 0.05))           # M_b, (kappa, zeta_n): the reference case


@pytest.fixture(scope="module")
def damping_certificate():
    res = design_support(*GROUPS, *BOUNDS)
    assert res.status == "ok"
    (cert,) = res.certificates
    assert cert.kind == "damping" and cert.verify()
    return cert, res.value


@pytest.fixture(scope="module")
def decay_certificate():
    res = design_support(*GROUPS, *BOUNDS, objective="decay")
    (cert,) = res.certificates
    assert cert.kind == "decay" and cert.verify()
    return cert, res.value


def test_certificate_rejects_a_level_the_roots_do_not_reach(damping_certificate):
    """The Lyapunov condition alone fails: a damping ratio above the least-stable root's
    (the sector is too wide), with the Gram matrices and central polynomials untouched."""
    cert, value = damping_certificate
    wrong = dataclasses.replace(cert, level=0.5 * (value + 1.0))
    m = wrong.margins()
    assert m["gram"] > 0 and m["central_max_real"] < 0 and m["lyapunov"] < 0
    assert not wrong.verify()


def test_certificate_without_matrices_proves_nothing(damping_certificate):
    """Empty Gram matrices and central polynomials would make every margin vacuous."""
    cert, _ = damping_certificate
    empty = dataclasses.replace(cert, gram=cert.gram[:0], central=cert.central[:0],
                                region_polynomials=cert.region_polynomials[:0],
                                lyapunov=[], state_matrices=[], state_scaling=[])
    assert not empty.verify()


def test_certificate_of_a_damping_ratio_above_one_is_false(damping_certificate):
    """No root has a damping ratio above 1: the verifier says False, it does not raise."""
    cert, _ = damping_certificate
    assert not dataclasses.replace(cert, level=1.5).verify()


def test_certificate_rejects_a_decay_rate_the_roots_do_not_reach(decay_certificate):
    cert, value = decay_certificate
    wrong = dataclasses.replace(cert, level=1.5 * value)
    m = wrong.margins()
    assert m["gram"] > 0 and m["central_max_real"] < 0 and m["lyapunov"] < 0
    assert not wrong.verify()


def test_certificate_rejects_an_indefinite_gram_matrix(damping_certificate):
    """The Gram condition alone fails (Lyapunov matrices and central polynomials valid)."""
    cert, _ = damping_certificate
    wrong = dataclasses.replace(cert, gram=-cert.gram)
    m = wrong.margins()
    assert m["gram"] < 0 and m["central_max_real"] < 0 and m["lyapunov"] > 0
    assert not wrong.verify()


def test_certificate_rejects_an_unstable_central_polynomial(damping_certificate):
    """Central polynomials mirrored to the right half-plane: d(-sigma)."""
    cert, _ = damping_certificate
    mirrored = cert.central * (-1.0) ** np.arange(cert.central.shape[1])
    wrong = dataclasses.replace(cert, central=mirrored)
    m = wrong.margins()
    assert m["central_max_real"] > 0 and m["lyapunov"] > 0
    assert not wrong.verify()


def test_certificate_rejects_lyapunov_matrices_of_another_system(damping_certificate):
    """The state matrix shifted right until it is unstable: the stored P cannot prove it."""
    cert, _ = damping_certificate
    shifted = [A + np.abs(np.linalg.eigvals(A).real).max() * np.eye(A.shape[0])
               for A in cert.state_matrices]
    wrong = dataclasses.replace(cert, state_matrices=shifted)
    assert wrong.margins()["lyapunov"] < 0 and not wrong.verify()
    negated = dataclasses.replace(cert, lyapunov=[[-P for P in Ps] for Ps in cert.lyapunov])
    assert negated.margins()["lyapunov"] < 0 and not negated.verify()


@pytest.fixture(scope="module", params=["damping", "decay"])
def si_certificate(request):
    """A certificate of a physical model: time unit omega_0 in rad/s, not 1."""
    film = FilmCoefficients.isotropic(0.472e6, 0.077e6, 3.0)
    system = RotorBearingSystem(3.335e-3, film, 0.74e-3, 0.04e6, 17.0)
    res = design_support_si(system, (1e3, 1e6), (0.1, 300.0), objective=request.param)
    (cert,) = res.certificates
    assert cert.time_scale > 100 and cert.verify()
    return cert, res.value


def test_si_certificate_rejects_a_level_the_roots_do_not_reach(si_certificate):
    """A damping ratio or decay rate [1/s] above the design's: with the level converted to
    the model's time unit the Lyapunov condition fails."""
    cert, value = si_certificate
    wrong = dataclasses.replace(cert, level=0.5 * (value + 1.0) if cert.kind == "damping"
                                else 1.5 * value)
    assert wrong.margins()["lyapunov"] < 0 and not wrong.verify()


def test_margins_are_the_documented_quantities(damping_certificate):
    """central_max_real is the largest real part of the central polynomials' roots; the
    Lyapunov margin is relative (unchanged when every P is scaled); the Gram matrices are
    matched to the coefficients before their eigenvalues are taken, so that a change of
    the centre entries of the anti-diagonals (which only moves the Hankel sums) is undone."""
    cert, _ = damping_certificate
    m = cert.margins()
    roots = [np.polynomial.polynomial.polyroots(d) for d in cert.central]
    assert m["central_max_real"] == pytest.approx(max(r.real.max() for r in roots),
                                                  rel=1e-9)
    for scale in (1e-6, 1e6):
        scaled = dataclasses.replace(cert, lyapunov=[[scale * P for P in Ps]
                                                     for Ps in cert.lyapunov])
        assert scaled.margins()["lyapunov"] == pytest.approx(m["lyapunov"], rel=1e-6)
    n = cert.gram.shape[-1]
    centres = np.eye(n) + np.eye(n, k=1) + np.eye(n, k=-1)
    moved = dataclasses.replace(cert, gram=cert.gram + np.abs(cert.gram).max() * centres)
    assert moved.margins()["gram"] == pytest.approx(m["gram"], rel=1e-6)


@pytest.mark.parametrize("margins, ok", [
    ({"gram": 1e-9, "central_max_real": -1e-3, "lyapunov": 1e-9}, True),
    ({"gram": 1e-12, "central_max_real": -1e-3, "lyapunov": 1e-9}, False),
    ({"gram": 1e-9, "central_max_real": 0.0, "lyapunov": 1e-9}, False),
    ({"gram": 1e-9, "central_max_real": 0.5, "lyapunov": 1e-9}, False),
    ({"gram": 1e-9, "central_max_real": -1e-3, "lyapunov": 1e-12}, False),
])
def test_verify_decision_rule(damping_certificate, margins, ok, monkeypatch):
    """Positive definite means a relative margin above 1e-12, Hurwitz a largest real part
    below 0 (strictly, both)."""
    cert, _ = damping_certificate
    monkeypatch.setattr(Certificate, "margins", lambda self: margins)
    assert cert.verify() is ok


def test_design_stopped_early_is_not_ok():
    res = design_support(*GROUPS, *BOUNDS, max_iter=1)
    assert res.status == "stalled" and "limit" in res.message


GROOVED = BearingGeometry.axial_groove(0.05, 0.1, 100e-6)


def test_active_set_stopped_early_raises():
    """A cavitating film settles in k active-set steps: a limit of k is enough, k - 1 is
    not, and the error carries the iteration count and the last iterate."""
    settled = ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6).solve(0.5, -0.5)
    k = settled.iterations
    assert k > 1
    assert ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6, max_iterations=k).solve(
        0.5, -0.5).iterations == k
    with pytest.raises(ConvergenceError, match="Swift-Stieber active-set iteration did "
                       "not settle") as err:
        ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6, max_iterations=k - 1).solve(0.5, -0.5)
    assert err.value.iterations == k - 1 and err.value.residual > 0
    assert err.value.last_iterate.shape == (settled.pressure.size,)


def test_full_film_settles_in_one_active_set_step():
    """With the groove pressure far above the film's own, nothing cavitates: the first
    solve is already the answer, one iteration."""
    g = BearingGeometry.axial_groove(0.05, 0.1, 100e-6, supply_pressure=1e8)
    sol = ReynoldsProblem(g, 0.02, 100.0, 36, 6).solve(0.3, -0.3)
    assert not sol.cavitated.any() and sol.iterations == 1


def test_active_set_ignores_a_start_of_another_size():
    """A cavitated set from another grid is no start: the solve begins from none."""
    problem = ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6)
    cold = problem.solve(0.5, -0.5)
    other = problem.solve(0.5, -0.5, active=np.zeros(10, bool))
    np.testing.assert_array_equal(other.pressure, cold.pressure)
    assert other.iterations == cold.iterations


def test_settled_film_satisfies_swift_stieber():
    """The accepted solution: P >= 0 everywhere, P = 0 exactly on the cavitated set and
    positive off it, with a complementarity residual at round-off."""
    sol = ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6).solve(0.5, -0.5)
    assert sol.cavitated.any() and (~sol.cavitated).any()
    assert np.all(sol.pressure >= 0)
    assert np.all(sol.pressure[sol.cavitated] == 0)
    assert np.all(sol.pressure[~sol.cavitated] > 0)
    assert sol.residual < 1e-12


def test_equilibrium_stopped_early_raises():
    problem = ReynoldsProblem(GROOVED, 0.02, 100.0, 36, 6)
    with pytest.raises(ConvergenceError, match="did not converge"):
        equilibrium(problem, (0.0, -1000.0), max_iterations=1)
    eq = equilibrium(problem, (0.0, -1000.0))
    assert eq.residual < 1e-10
    np.testing.assert_allclose(eq.solution.force, [0.0, 1000.0], atol=1e-7)


def test_gas_film_stopped_early_raises():
    problem = GasFilmProblem(BearingGeometry.plain(0.012, 0.012, 6e-6), 1.85e-5,
                             2 * np.pi * 1000, n_theta=36, n_z=6, max_iterations=1)
    with pytest.raises(ConvergenceError, match="did not converge"):
        problem.solve(0.5, -0.3)


QUARTICS = np.array([[1.0, -10.0, 35.0, -50.0, 24.0],          # roots 1, 2, 3, 4
                     [2.0, 1.0, 3.0, 0.5, 0.25],
                     [1.0, 0.0, 5.0, 0.0, 4.0],                 # biquadratic: +-i, +-2i
                     [1.0, 2 + 1j, 3.0, -1j, 0.5],
                     # resolvent cubic with P = 0: one of Cardano's two cube roots is 0
                     [1.0, 0.0, 6.0, 1.0, -3.0],
                     [1.0, 0.0, 3.0, 0.0, -0.75]])


def sorted_roots(r):
    return np.sort_complex(np.round(r, 12))


def reference_roots():
    return np.array([np.roots(c) for c in QUARTICS])


def test_roots_every_check_failed_falls_back_to_eigenvalues():
    """rtol = 0 rejects every closed-form root: all come from the companion matrix."""
    r = polynomial_roots(QUARTICS, rtol=0.0)
    for got, ref in zip(r, reference_roots(), strict=True):
        np.testing.assert_allclose(sorted_roots(got), sorted_roots(ref), rtol=1e-10,
                                   atol=1e-12)


@pytest.mark.parametrize("newton_steps", [0, 1])
def test_roots_closed_form_alone_is_accurate(newton_steps):
    """rtol = inf accepts every finite closed-form root, so the fallback cannot hide an
    error of Ferrari's formula: simple roots agree with numpy.roots to 1e-10."""
    r = polynomial_roots(QUARTICS, rtol=np.inf, newton_steps=newton_steps)
    for got, ref in zip(r, reference_roots(), strict=True):
        np.testing.assert_allclose(sorted_roots(got), sorted_roots(ref), rtol=1e-10,
                                   atol=1e-12)


def test_roots_higher_degree_and_backward_error():
    c = np.array([[1.0, -15.0, 85.0, -225.0, 274.0, -120.0]])      # roots 1..5
    np.testing.assert_allclose(np.sort(polynomial_roots(c)[0].real), np.arange(1, 6),
                               rtol=1e-10)
    r = polynomial_roots(QUARTICS)
    p = np.array([np.polyval(c, x) for c, x in zip(QUARTICS, r, strict=True)])
    bound = np.array([np.polyval(np.abs(c), np.abs(x)) for c, x in zip(QUARTICS, r,
                                                                         strict=True)])
    assert np.all(np.abs(p) <= 1e-10 * bound)


def spread_quartics(n=2000):
    """Monic quartics with normal coefficients scaled over six decades (seeded)."""
    rng = np.random.default_rng(0)
    scale = 10 ** rng.uniform(-3, 3, (n, 4))
    return np.hstack([np.ones((n, 1)), rng.normal(size=(n, 4)) * scale])


def backward_error(c, x):
    """max over the roots of |p(r)| / sum |c_k| |r|^k."""
    p = np.array([np.polyval(ci, xi) for ci, xi in zip(c, x, strict=True)])
    b = np.array([np.polyval(np.abs(ci), np.abs(xi)) for ci, xi in zip(c, x, strict=True)])
    return (np.abs(p) / b).max(axis=1)


def test_roots_meet_their_backward_error_bound():
    """The documented guarantee: every returned root has backward error <= rtol, also for
    coefficients spread so widely that the closed form alone misses by up to 1e-2."""
    c = spread_quartics()
    assert backward_error(c, polynomial_roots(c, rtol=np.inf, newton_steps=0)).max() > 1e-4
    assert backward_error(c, polynomial_roots(c)).max() <= 1e-10


def test_one_newton_step_reaches_round_off():
    """From closed-form roots with backward error 1e-13 to 1e-9, one Newton step (quadratic
    convergence) leaves only the round-off of evaluating the quartic, n eps = 8.9e-16
    (Horner, degree n = 4)."""
    c = spread_quartics()
    e0 = backward_error(c, polynomial_roots(c, rtol=np.inf, newton_steps=0))
    hard = c[(e0 > 1e-13) & (e0 < 1e-9)]
    assert len(hard) > 100
    e1 = backward_error(hard, polynomial_roots(hard, rtol=np.inf, newton_steps=1))
    assert e1.max() <= 4 * np.finfo(float).eps
