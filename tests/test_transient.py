"""Time integration (stabkit.transient): Newmark's known behaviour, the linear model against
the frequency response, step halving, the nonlinear film against its linearisation, the
paper's rotor, bad input."""

import json

import matplotlib.pyplot as plt
import numpy as np
import pytest

from stabkit import (
    BearingGeometry,
    ConvergenceError,
    FilmCoefficients,
    Gas,
    InputError,
    JournalBearing,
)
from stabkit.errors import JournalContact
from stabkit.examples import viana2022
from stabkit.fe import Disk, FERotor, Unbalance
from stabkit.fe_films import CONTACT_LIMIT, LinearSupport
from stabkit.film.incompressible import equilibrium, minimum_film_thickness
from stabkit.spectrum import plot_comparison
from stabkit.transient import TransientModel, frequency_error, newmark


def short_rotor():
    """A stiff 300 mm x 30 mm rotor with a disk in the middle: its modes on the films are
    well damped, so an orbit settles within a few revolutions."""
    disk = Disk.from_geometry(3, 0.09, 0.03, inner_diameter=0.03)
    return FERotor.uniform(0.3, 0.03, 6, disks=[disk], beta=1.5e-5)


def short_model(unbalance=1e-5, bearing=("elliptical", 0.25)):
    r = short_rotor()
    b = viana2022.bearing(*bearing)
    return TransientModel(r, 2 * np.pi * 50, {0: b, 6: b},
                          r.gravity_force() + r.point_force(3, fy=-150.0),
                          (Unbalance(3, unbalance),))


def whirl(orbit):
    return orbit.x + 1j * orbit.y


def rel_diff(a, b):
    """max |a - b| over the size of b's orbit (its largest distance from its centre)."""
    return float(np.abs(a - b).max() / np.abs(b - b.mean()).max())


# --- the scheme --------------------------------------------------------------------------

def energy(M, K, q, v):
    return 0.5 * np.einsum("ti,ij,tj->t", v, M, v) + 0.5 * np.einsum("ti,ij,tj->t", q, K, q)


def test_energy_is_conserved_without_damping_and_balanced_with_it():
    """Average acceleration conserves the energy of an undamped linear system exactly,
    gyroscopic coupling included (Hughes 2000, section 9.3), however coarse the step for
    the high modes; with damping the discrete energy falls by exactly dt v_m^T C v_m per
    step (v_m the mean velocity of the step)."""
    rotor = FERotor.uniform(0.7, 0.015, 18, disks=[Disk.from_geometry(6, 0.0947, 0.047)])
    m = rotor.assemble()
    springs = [LinearSupport(j, [[2e6, 3e5], [3e5, 1e6]], np.zeros((2, 2))) for j in (2, 16)]
    K = m.K.copy()
    for s in springs:
        K[4 * s.node:4 * s.node + 2, 4 * s.node:4 * s.node + 2] += s.K
    rng = np.random.default_rng(3)
    q0 = rotor.static_deflection(rotor.point_force(6, fx=50.0, fy=-80.0),
                                 pinned=(2, 16)).ravel()
    v0 = rng.normal(size=rotor.n_dof) * 1e-3
    dt, speed = 2e-4, 2 * np.pi * 35                        # omega dt >> 1 for high modes
    h = newmark(m.M, speed * m.G, m.K, lambda t: np.zeros(rotor.n_dof), springs, q0, v0,
                dt, 1500)
    E = energy(m.M, K, h.q, h.v)
    assert np.abs(E / E[0] - 1).max() < 1e-10
    C = 1e-5 * m.K
    h = newmark(m.M, C + speed * m.G, m.K, lambda t: np.zeros(rotor.n_dof), springs, q0, v0,
                dt, 300)
    E = energy(m.M, K, h.q, h.v)
    vm = 0.5 * (h.v[1:] + h.v[:-1])
    loss = dt * np.einsum("ti,ij,tj->t", vm, C, vm)
    assert np.all(np.diff(E) < 0)
    np.testing.assert_allclose(-np.diff(E), loss, rtol=1e-8, atol=1e-12 * E[0])


def test_free_vibration_has_the_trapezoidal_frequency():
    """One undamped oscillator: q_n = cos(w_d n dt) with tan(w_d dt/2) = w dt/2, the
    inverse of the frequency map behind frequency_error."""
    w, dt = 2 * np.pi * 10.0, 0.01
    h = newmark(np.eye(1), np.zeros((1, 1)), np.eye(1) * w**2, lambda t: np.zeros(1), [],
                [1.0], [0.0], dt, 200)
    wd = 2 / dt * np.arctan(w * dt / 2)
    np.testing.assert_allclose(h.q[:, 0], np.cos(wd * h.time), atol=1e-11)
    x = w * dt
    assert frequency_error(x) == pytest.approx(np.tan(x / 2) / (x / 2) - 1)
    assert frequency_error(1e-3) == pytest.approx(1e-6 / 12, rel=1e-5)


class Wall:
    """A support that cannot be evaluated beyond |u_i| = a, like a film beyond the bore:
    f_i = -k u_i / (1 - (u_i/a)^2), stiffening without bound as a film does, or, with
    ``soft``, f_i = -k u_i, which cannot carry more than k a."""

    def __init__(self, k, a, soft=False):
        self.node, self.k, self.a, self.soft, self.u = 0, k, a, soft, np.zeros(2)

    def force(self, u, v):
        if np.any(np.abs(u) >= self.a):
            raise InputError("the journal touches the bore")
        self.u = np.array(u, dtype=float)
        return -self.k * self.u / (1 - (0 if self.soft else (self.u / self.a) ** 2))

    def jacobian(self):
        r = 0 if self.soft else (self.u / self.a) ** 2
        return np.diag(self.k * (1 + r) / (1 - r) ** 2 * np.ones(2)), np.zeros((2, 2))

    def check(self, u, t):
        pass


class CountedWall(Wall):
    """A Wall that counts its Jacobian evaluations (the film's perturbations)."""

    def __init__(self, k, a):
        super().__init__(k, a)
        self.jacobians = 0

    def jacobian(self):
        self.jacobians += 1
        return super().jacobian()


def test_newton_evaluates_the_jacobian_at_the_first_and_at_every_missed_iterate():
    """The stiffening support under a sudden load needs several Newton iterations per step
    at first: its Jacobian is evaluated once at t = 0, at the first iterate of every step
    and at every later iterate that misses the tolerance, never at a converged iterate
    after the first; the steps converge all the same."""
    k, a, load = 1e6, 1e-5, 20.0
    wall = CountedWall(k, a)
    h = newmark(np.eye(4) * 0.1, np.eye(4) * 50.0, np.eye(4) * 1e3,
                lambda t: np.array([load, -load, 0.0, 0.0]), [wall], np.zeros(4),
                np.zeros(4), 1e-3, 60)
    assert h.iterations.max() >= 3 and h.residual <= 1e-9
    assert wall.jacobians == 1 + np.sum(1 + np.maximum(h.iterations - 2, 0))


def test_newton_steps_back_from_where_the_film_cannot_be_solved():
    """A sudden load that the linearised support would carry only three times beyond the
    wall: the predictor lands beyond it, the step is halved back, Newton converges inside.
    A load the support cannot carry is a ConvergenceError at the first step."""
    k, a, load = 1e6, 1e-5, 30.0
    h = newmark(np.eye(4) * 0.1, np.eye(4) * 50.0, np.eye(4) * 1e3,
                lambda t: np.array([load, -load, 0.0, 0.0]), [Wall(k, a)], np.zeros(4),
                np.zeros(4), 1e-3, 60)
    assert np.all(np.abs(h.q[:, :2]) < a) and np.abs(h.q[:, :2]).max() > 0.7 * a
    assert h.residual <= 1e-9
    with pytest.raises(ConvergenceError, match="t = 0.001 s") as info:
        newmark(np.eye(4) * 0.1, np.eye(4) * 50.0, np.eye(4) * 1e3,
                lambda t: np.array([load, -load, 0.0, 0.0]), [Wall(k, a, soft=True)],
                np.zeros(4), np.zeros(4), 1e-3, 60)
    assert info.value.iterations >= 1 and info.value.residual > 0
    with pytest.raises(InputError, match="support nodes"):
        newmark(np.eye(4), np.zeros((4, 4)), np.eye(4), lambda t: np.zeros(4),
                [Wall(k, a), Wall(k, a)], np.zeros(4), np.zeros(4), 1e-3, 1)


# --- linear model ------------------------------------------------------------------------

def test_linear_unbalance_orbit_equals_frequency_response():
    """From rest in the static equilibrium, the settled orbit of the linearised model equals
    FERotor.harmonic_response within 1 % at every node, and its error is the step's
    predicted error (TransientModel.step_error)."""
    model = short_model()
    result = model.simulate(0.3, linear=True)
    assert result.steps_per_revolution == 55              # resolves 3x to 1 %
    eq, Q = model.equilibrium(), model.harmonic_response()
    errors = []
    for node in range(model.rotor.n_nodes):
        o = result.orbit(node, 2)
        ref = (eq.deflection[node, 0] + 1j * eq.deflection[node, 1]
               + (Q[node, 0] * np.exp(1j * model.speed * o.time)).real
               + 1j * (Q[node, 1] * np.exp(1j * model.speed * o.time)).real)
        errors.append(rel_diff(whirl(o), ref))
    assert max(errors) < 0.01
    assert max(errors) == pytest.approx(result.step_error, rel=0.3)
    assert result.iterations.max() == 1                    # the linear step is exact


def test_harmonic_start_is_periodic_from_the_first_step():
    """Started on the discrete steady orbit (TransientModel.harmonic_start), the linear run
    repeats itself revolution after revolution to round-off, and its orbit is the frequency
    response at the warped frequency (exact for average acceleration); an unknown start is
    an input error."""
    model = short_model()
    n = 56
    result = model.simulate(3 * 2 * np.pi / model.speed, linear=True,
                            steps_per_revolution=n, start="harmonic")
    z = result.displacement[:, :, 0] + 1j * result.displacement[:, :, 1]
    size = np.abs(z - z.mean(axis=0)).max()
    assert np.abs(z[n:2 * n] - z[:n]).max() < 1e-9 * size
    assert np.abs(z[2 * n:3 * n] - z[:n]).max() < 1e-9 * size
    assert result.to_dict()["start"] == "harmonic"
    rest = model.simulate(3 * 2 * np.pi / model.speed, linear=True, steps_per_revolution=n)
    zr = rest.displacement[:, :, 0] + 1j * rest.displacement[:, :, 1]
    assert np.abs(zr[n:2 * n] - zr[:n]).max() > 1e-3 * size      # from rest it is not
    with pytest.raises(InputError, match="start must be one of 'rest', 'harmonic'"):
        model.simulate(0.1, start="steady")


def test_halving_the_step_changes_the_paper_orbit_by_less_than_1_percent():
    """The paper's rotor at 35 Hz, next to its lightly damped first bending mode (the worst
    case for the frequency error), linear films, the automatic step and half of it."""
    model = viana2022.model("elliptical", 0.25, 35.0)
    a = model.simulate(0.2, linear=True)
    b = model.simulate(0.2, linear=True, steps_per_revolution=2 * a.steps_per_revolution)
    assert a.step_error <= 0.01 and b.step_error < a.step_error / 3.5
    for node in viana2022.BEARING_NODES + (viana2022.DISK_NODE,):
        oa, ob = a.orbit(node, 1), b.orbit(node, 1)
        np.testing.assert_allclose(oa.time, ob.time[::2], atol=1e-12)
        assert rel_diff(whirl(oa), whirl(ob)[::2]) < 0.01


# --- nonlinear model ---------------------------------------------------------------------

def test_nonlinear_film_tends_to_its_linearisation_at_small_amplitude():
    """With a tiny unbalance (orbit 3e-4 c) the Reynolds solve at every step gives the motion
    of the eight coefficients (the derivative of the same discrete film force) to 0.1 % from
    the start: an independent check of the squeeze term, its units and the Newton
    Jacobian."""
    model = short_model(unbalance=1e-6)
    lin = model.simulate(0.06, linear=True, steps_per_revolution=56)
    nl = model.simulate(0.06, steps_per_revolution=56)
    for node in (0, 3, 6):
        assert rel_diff(whirl(nl.orbit(node, 3)), whirl(lin.orbit(node, 3))) < 1e-3
    assert nl.film_solves == 2 * (nl.iterations.sum() + 1)       # and one at t = 0
    assert nl.residual <= 1e-5 * 90e-6


def test_paper_rotor_nonlinear_smoke():
    """A revolution of the paper's rotor at 35 Hz on three-lobe bearings (preload 0.25)
    with Reynolds forces in both bearings: Newton converges in about one film solve per
    bearing and step, the results serialise and plot."""
    model = viana2022.model("three_lobe", 0.25, 35.0)
    nl = model.simulate(1 / 35.0)
    assert nl.revolutions == 1
    assert nl.iterations.mean() <= 1.5 and nl.iterations.max() <= 3
    assert nl.residual <= 1e-5 * 90e-6
    assert np.all(np.isfinite(nl.displacement))
    d = json.loads(json.dumps(nl.to_dict()))
    assert d["linear"] is False and set(d["bearings"]) == {"2", "16"}
    o = nl.orbit(2, 1)
    assert o.boundary is not None and o.boundary.shape == (360, 2)
    # the bore outline of a three-lobe bearing: (1 - m) c on the lobe lines, more between
    r = np.hypot(*o.boundary.T)
    c = model.bearings[2].geometry.clearance
    assert r.min() == pytest.approx(0.75 * c, rel=1e-3) and 0.8 * c < r.max() < c
    lin = model.simulate(1 / 35.0, linear=True)
    fig = plot_comparison({"linear": lin.orbit(2, 1), "nonlinear": o}, clearance=True)
    assert len(fig.axes) == 3
    assert nl.plot().get_xlabel() == "time [s]"
    assert model.equilibrium().plot(z=model.rotor.shaft.nodes).get_ylabel().startswith(
        "static")
    plt.close("all")


def test_static_equilibrium_of_the_paper_rotor():
    """The films carry the rotor's weight and the 200 N; each journal sits where its film
    alone carries the statically determinate reaction."""
    model = viana2022.model("elliptical", 0.8, 30.0)
    eq = model.equilibrium()
    weight = model.rotor.mass * 9.80665 + 200.0
    total = sum(f for f in eq.force.values())
    assert total == pytest.approx([0.0, weight], abs=1e-7 * weight)
    assert eq.iterations == 0 and eq.residual < 1e-10
    for j in viana2022.BEARING_NODES:
        alone = equilibrium(model.problems[j], -eq.force[j])
        np.testing.assert_allclose(eq.eccentricity[j], alone.eccentricity, atol=1e-9)
        np.testing.assert_allclose(eq.position[j], eq.deflection[j, :2], atol=1e-15)
    json.dumps(eq.to_dict())


def test_coefficient_supports_and_no_static_load():
    """FilmCoefficients bearings are linear supports about the bearing centre: without
    static loads the rotor stays centred, and the unbalance response is harmonic."""
    r = short_rotor()
    film = FilmCoefficients([[5e6, 1e6], [-1e6, 5e6]], [[3e3, 0.0], [0.0, 3e3]])
    model = TransientModel(r, 2 * np.pi * 50, {0: film, 6: film}, None,
                           (Unbalance(3, 1e-5),))
    eq = model.equilibrium()
    assert np.abs(eq.deflection).max() == 0.0 and eq.films[0] is film
    result = model.simulate(0.2, linear=False)
    Q = model.harmonic_response()
    o = result.orbit(3, 2)
    ref = (Q[3, 0] * np.exp(1j * model.speed * o.time)).real \
        + 1j * (Q[3, 1] * np.exp(1j * model.speed * o.time)).real
    assert rel_diff(whirl(o), ref) < 0.01


# --- bad input ---------------------------------------------------------------------------

def test_a_step_too_large_for_the_highest_frequency_of_interest():
    model = short_model()
    with pytest.raises(InputError, match="too large .* use at least 55 steps"):
        model.simulate(0.1, steps_per_revolution=40)
    with pytest.raises(InputError, match="beyond Nyquist"):
        model.simulate(0.1, steps_per_revolution=5)
    # 6x: the smallest N with a frequency error of at most 1 % there
    assert frequency_error(2 * np.pi * 6 / 110) <= 0.01 < frequency_error(2 * np.pi * 6 / 109)
    with pytest.raises(InputError, match="6 x 50 Hz.* at least 110 steps"):
        model.simulate(0.1, steps_per_revolution=60, max_harmonic=6)


def test_newton_that_cannot_converge_reports_time_residual_and_iterations():
    model = short_model()
    with pytest.raises(ConvergenceError, match="t = ") as info:
        model.simulate(0.1, tol=1e-30, max_iterations=2)
    assert info.value.iterations == 2 and info.value.residual > 0


@pytest.mark.parametrize("change, match", [
    ({"speed": -1.0}, "speed"),
    ({"bearings": {}}, "mapping"),
    ({"bearings": {40: FilmCoefficients(np.eye(2), np.eye(2))}}, "does not exist"),
    ({"bearings": {0: "oil"}}, "JournalBearing or FilmCoefficients"),
    ({"bearings": {0: JournalBearing(BearingGeometry.plain(0.02, 0.03, 30e-6),
                                      Gas.air())}}, "gas film"),
    ({"static_force": np.zeros(5)}, "static force"),
    ({"unbalance": (Unbalance(99, 1e-5),)}, "does not exist"),
    ({"grid": (4, 2)}, "grid"),
])
def test_bad_models_are_input_errors(change, match):
    r = short_rotor()
    args = {"rotor": r, "speed": 300.0, "bearings": {0: viana2022.bearing()},
            "static_force": None, "unbalance": ()}
    args.update(change)
    with pytest.raises(InputError, match=match):
        TransientModel(**args)


def test_a_journal_that_touches_its_bore_stops_the_run_with_time_and_film_thickness():
    """An unbalance of 20 kg mm on the short rotor throws the journals to 7 % of the
    clearance from their bores within the first revolutions: with a contact limit of 10 %
    of the clearance (9 um) the run stops at the step where the minimum film thickness
    falls below it, with the time, the node and the thickness. The linear model goes on,
    and a limit of 1 um lets the nonlinear run go on too. By default the
    limit is CONTACT_LIMIT (1 %) of the clearance."""
    c = 90e-6
    model = short_model(unbalance=2e-2)
    with pytest.raises(JournalContact) as info:
        model.simulate(0.06, steps_per_revolution=60, contact_limit=0.1 * c)
    err = info.value
    assert 0 < err.time < 0.06 and err.node in (0, 6)
    assert err.film_thickness < err.limit == pytest.approx(0.1 * c)
    assert err.film_thickness > 0.05 * c                  # the step where it crossed
    assert f"t = {err.time:.6g} s" in str(err) and "minimum film thickness" in str(err)
    lin = model.simulate(0.06, linear=True, steps_per_revolution=60, contact_limit=0.1 * c)
    assert lin.revolutions == 3                            # a linear film has no bore
    result = model.simulate(0.06, steps_per_revolution=60, contact_limit=1e-6)
    assert result.revolutions == 3
    assert [s.contact_limit for s in model.supports()] == [CONTACT_LIMIT * c] * 2
    with pytest.raises(InputError, match="contact limit"):
        model.simulate(0.1, contact_limit=-1.0)


def test_minimum_film_thickness_of_lobed_bores():
    """h_min/c: 1 - m for the centred lobed journal, 1 - e for a plain bore, 0 on the
    contact outline."""
    geo = viana2022.bearing("elliptical", 0.25).geometry
    assert minimum_film_thickness(geo, 0.0, 0.0) == pytest.approx(0.75, abs=1e-6)
    plain = BearingGeometry.plain(0.02, 0.031, 90e-6)
    assert minimum_film_thickness(plain, 0.3, -0.4) == pytest.approx(0.5, abs=1e-5)
    assert minimum_film_thickness(geo, 0.0, -0.75) == pytest.approx(0.0, abs=1e-6)
    np.testing.assert_allclose(minimum_film_thickness(plain, [0.3, 0.0], [-0.4, 0.9]),
                               [0.5, 0.1], atol=1e-5)


def test_bad_simulation_arguments():
    model = short_model()
    with pytest.raises(InputError, match="duration"):
        model.simulate(0.0)
    with pytest.raises(InputError, match="max_harmonic"):
        model.simulate(0.1, max_harmonic=0)
    with pytest.raises(InputError, match="unbalance"):
        Unbalance(3, -1.0)
    result = model.simulate(0.05, linear=True)
    with pytest.raises(InputError, match="whole revolutions"):
        result.orbit(0, 10)


# --- floating bushes on supports -----------------------------------------------------------

def bush_model(unbalance=1e-5, **support):
    r = short_rotor()
    b = viana2022.bearing("elliptical", 0.25)
    kwargs = {"bush_mass": 0.05, "support_stiffness": 2e6, "support_damping": 500.0}
    kwargs.update(support)
    return TransientModel(r, 2 * np.pi * 50, {0: b, 6: b},
                          r.gravity_force() + r.point_force(3, fy=-150.0),
                          (Unbalance(3, unbalance),), **kwargs)


def test_bush_equilibrium_and_response_against_the_python_control_model():
    """With each film in a 50 g bush on a 2 N/um, 500 N s/m support: the bush sits where
    its support carries the film force, the films carry the pinned-rotor reactions, and the
    unbalance response of the augmented matrices equals the frequency response of the
    python-control model of the rotor on film, bush and support blocks
    (fe_rotor_bearing_model) at the journals, the disk and the bushes."""
    import control as ct

    from stabkit.models import fe_rotor_bearing_model

    model = bush_model()
    eq = model.equilibrium()
    for j in (0, 6):
        scale = np.abs(eq.force[j]).max()
        np.testing.assert_allclose(2e6 * eq.bush_position[j], -eq.force[j], rtol=0,
                                   atol=1e-9 * scale)
    rigid = short_model()
    for j in (0, 6):
        ref = rigid.equilibrium()
        np.testing.assert_allclose(eq.force[j], ref.force[j], rtol=0,
                                   atol=1e-6 * np.abs(ref.force[j]).max())
        np.testing.assert_allclose(eq.position[j], ref.position[j], rtol=0,
                                   atol=1e-6 * np.abs(ref.position[j]).max())
    sys = fe_rotor_bearing_model(model.rotor, model.speed, eq.films, 0.05, 2e6, 500.0)
    H = ct.frequency_response(sys, [model.speed]).complex[..., 0]
    F = model.unbalance_force[4 * 3:4 * 3 + 2]
    out = dict(zip(sys.output_labels, H @ F, strict=True))
    Q = model.harmonic_response()
    full = model._response()
    for j in (0, 3, 6):
        np.testing.assert_allclose(Q[j, :2], [out[f"x_{j}"], out[f"y_{j}"]], rtol=1e-8)
    for j in (0, 6):
        np.testing.assert_allclose(full[model.rotor_on_films.bush_dofs(j)],
                                   [out[f"xb_{j}"], out[f"yb_{j}"]], rtol=1e-8)


def test_bush_linear_run_is_periodic_and_nonlinear_tends_to_it():
    """Started on the discrete steady orbit, the linear run with bushes repeats itself; at a
    1 g mm unbalance the Reynolds film between journal and bush gives the same motion to
    1e-3, in space and relative to the bush; the bore outline belongs to the relative
    orbit only."""
    model = bush_model(unbalance=1e-6)
    n = 56
    T = 2 * np.pi / model.speed
    lin = model.simulate(3 * T, linear=True, steps_per_revolution=n, start="harmonic")
    z = lin.displacement[:, :, 0] + 1j * lin.displacement[:, :, 1]
    assert np.abs(z[2 * n:3 * n] - z[:n]).max() < 1e-9 * np.abs(z - z.mean(axis=0)).max()
    assert lin.bush_displacement.shape == (3 * n + 1, 2, 2)
    nl = model.simulate(3 * T, steps_per_revolution=n, start="harmonic")
    for relative in (False, True):
        a, b = nl.orbit(0, 2, relative=relative), lin.orbit(0, 2, relative=relative)
        assert rel_diff(whirl(a), whirl(b)) < 1e-3
    assert nl.orbit(0, relative=True).boundary is not None
    assert nl.orbit(0).boundary is None


def test_a_stiff_support_is_the_rigid_housing():
    """A 1e10 N/m support under a 1 g bush moves the orbits of the short rotor by less than
    1e-3 of their size (its 0.3 um static sag aside)."""
    stiff = bush_model(bush_mass=1e-3, support_stiffness=1e10, support_damping=1e3)
    rigid = short_model()
    a, b = stiff.harmonic_response(), rigid.harmonic_response()
    assert np.abs(a[:, :2] - b[:, :2]).max() < 1e-3 * np.abs(b[:, :2]).max()


@pytest.mark.parametrize("support, match", [
    ({"support_damping": None}, "given together"),
    ({"bush_mass": -1.0}, "bush mass must be"),
    ({"support_stiffness": 1e12}, "stiffer than any physical support"),
    ({"bush_mass": {0: 0.05}}, "bearing nodes"),
])
def test_bad_bush_input(support, match):
    with pytest.raises(InputError, match=match):
        bush_model(**support)
