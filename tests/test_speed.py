"""Speed-dependent systems: film cache, threshold speed with frequency-dependent gas films,
Campbell diagram, root loci and the threshold summary."""

import control as ct
import matplotlib
import numpy as np
import pytest

from stabkit import (BearingGeometry, FilmCoefficients, Gas, InputError, JournalBearing,
                     RotorBearingSystem, modal_analysis)
from stabkit.campbell import campbell_diagram, mechanical_eigenvalues, support_root_locus
from stabkit.speed import SpeedDependentSystem
from stabkit.stability import whirl_consistent_mode
from stabkit.threshold import threshold_summary

matplotlib.use("Agg")

RPM = np.pi / 30
M, MB = 3.335e-3, 0.74e-3                       # seed 002, section 4.1 and table 3


@pytest.fixture(scope="module")
def spindle():
    """The seed's wave bearing on a coarse grid, k_e = 0.14 N/um, no oil (table 3 row)."""
    geometry = BearingGeometry.wave(6e-3, 6e-3, 10e-6, 5e-6, groove_position=1.0)
    bearing = JournalBearing(geometry, Gas.air(), grid=(48, 6))
    return SpeedDependentSystem(bearing, M, MB, 0.14e6, 0.0, eccentricity=(0.0, 0.0))


@pytest.fixture(scope="module")
def onset(spindle):
    return spindle.threshold((20000 * RPM, 600000 * RPM))


def test_threshold_is_marginal_with_directly_computed_coefficients(spindle, onset):
    """Second method: at the onset found on the fitted (rational) film, the film solved
    directly at the onset whirl frequency, as constant coefficients, must give a mode on
    the imaginary axis at that frequency. The rational fit is the only approximation
    between the two, so the tolerance is its fit error."""
    w, nu = onset.speed, onset.whirl_freq
    film = spindle.bearing.coefficients(w, nu, eccentricity=(0.0, 0.0))
    s = modal_analysis(RotorBearingSystem(M, film, MB, 0.14e6, 0.0).model()) \
        .least_stable.eigenvalue
    tol = spindle.film(w)[1].fit_error
    assert abs(s.real) / nu < tol
    assert abs(s.imag / nu - 1) < tol
    # the whirl-frequency iteration at that speed agrees
    it = whirl_consistent_mode(lambda f: RotorBearingSystem(
        M, spindle.bearing.coefficients(w, f, eccentricity=(0.0, 0.0)), MB, 0.14e6, 0.0),
        0.5 * w)
    assert abs(it.whirl_freq / nu - 1) < tol


def test_threshold_does_not_depend_on_the_starting_grid(spindle, onset):
    other = spindle.threshold((20000 * RPM, 600000 * RPM), points=5)
    assert other.speed == pytest.approx(onset.speed, rel=1e-5)
    assert other.whirl_freq == pytest.approx(onset.whirl_freq, rel=1e-5)


def test_cache_is_shared_and_reused(spindle, onset):
    solves = spindle.cache.solves
    again = spindle.threshold((20000 * RPM, 600000 * RPM))
    assert spindle.cache.solves == solves                  # every film from the cache
    assert again.speed == onset.speed
    damped = spindle.with_support(0.14e6, 5.0)
    assert damped.cache is spindle.cache
    th = damped.threshold((20000 * RPM, 600000 * RPM))
    assert spindle.cache.solves - solves < th.evaluations  # the grid came from the cache
    # more support damping raises the onset (seed table 3, k_e = 0.14 N/um rows)
    assert th.stable_range or th.speed > onset.speed


def test_campbell_diagram_against_the_models_eigenvalues(spindle, onset):
    speeds = np.array([40000, 90000, 150000]) * RPM
    cd = campbell_diagram(spindle.at, speeds, onset)
    assert cd.eigenvalues.shape == (3, 4)                  # rotor and bush, fwd and bwd
    for w, row in zip(speeds, cd.eigenvalues, strict=True):
        every = np.linalg.eigvals(np.asarray(spindle.at(w).model().A))
        for s in row:
            assert np.min(np.abs(every - s)) < 1e-9 * abs(s)
    # the least-stable mechanical mode changes sign across the onset
    assert cd.damping_ratios[0].min() > 0 > cd.damping_ratios[2].min()
    assert cd.log_decrements[0].min() > 0
    assert cd.plot().get_xlabel() == "speed [rpm]"
    assert cd.root_locus().plot().get_title() == "root locus against speed"


def test_mechanical_modes_are_those_of_a_constant_film():
    """Without film states every mode is mechanical: the selection returns all of them."""
    film = FilmCoefficients.isotropic(0.4e6, 0.07e6, 3.0)
    model = RotorBearingSystem(M, film, MB, 0.05e6, 10.0).model()
    s = mechanical_eigenvalues(model.A, list(model.state_labels))
    poles = model.poles()
    assert np.allclose(np.sort_complex(s), np.sort_complex(poles[poles.imag >= 0]))


def test_support_root_locus_against_python_control_poles():
    film = FilmCoefficients.isotropic(0.4e6, 0.07e6, 3.0)
    system = RotorBearingSystem(M, film, MB, 0.05e6, 10.0)
    values = np.geomspace(0.1, 100, 7)
    rl = support_root_locus(system, "damping", values)
    for c, row in zip(values, rl.loci, strict=True):
        poles = system.with_support(0.05e6, c).model().poles()
        assert np.allclose(np.sort_complex(row), np.sort_complex(poles), rtol=1e-9)
    assert rl.design == pytest.approx(10.0)
    data = rl.data()
    assert isinstance(data, ct.PoleZeroData)
    assert rl.plot().get_title() == "root locus against support damping"
    k = support_root_locus(system, "stiffness", [1e4, 1e5])
    assert k.unit == "N/m"


def test_threshold_summary(spindle, onset):
    summary = threshold_summary(spindle, 300000 * RPM, (20000 * RPM, 600000 * RPM),
                                campbell_points=4)
    assert summary.threshold.speed == pytest.approx(onset.speed, rel=1e-6)
    assert not summary.stable_at_design_speed
    assert summary.margin == pytest.approx(onset.speed / (300000 * RPM) - 1)
    text = "\n".join(summary.lines())
    assert "BELOW" in text and "UNSTABLE" in text and "forward whirl" in text
    d = summary.to_dict()
    assert d["onset_speed_rpm"] == pytest.approx(onset.speed / RPM)
    assert summary.plot() is not None


def test_threshold_summary_plot_draws_on_the_given_axes(spindle):
    import matplotlib.pyplot as plt

    summary = threshold_summary(spindle, 300000 * RPM, (20000 * RPM, 600000 * RPM),
                                campbell_points=4)
    _, given = plt.subplots(1, 2)
    axes = summary.plot(ax=given)
    assert axes is given
    assert given[0].get_title() == "Campbell diagram"
    assert given[1].get_title() == "root locus against speed"


@pytest.mark.parametrize("kwargs, match", [
    ({"rotor_mass": 0.0}, "rotor mass"),
    ({"eccentricity": None}, "either the load"),
    ({"support_stiffness": 1e13}, "stiffer than any physical support"),
    ({"whirl_ratio": -0.5}, "whirl ratio"),
])
def test_bad_input(spindle, kwargs, match):
    args = dict(bearing=spindle.bearing, rotor_mass=M, bush_mass=MB, support_stiffness=0.1e6,
                support_damping=1.0, eccentricity=(0.0, 0.0))
    args.update(kwargs)
    with pytest.raises(InputError, match=match):
        SpeedDependentSystem(**args)


def test_bad_input_sweeps(spindle):
    with pytest.raises(InputError, match="speeds must be"):
        campbell_diagram(spindle.at, [1.0])
    film = FilmCoefficients.isotropic(0.4e6, 0.07e6, 3.0)
    with pytest.raises(InputError, match="parameter must be"):
        support_root_locus(RotorBearingSystem(M, film, MB, 1e5, 1.0), "mass", [1, 2])
    with pytest.raises(InputError, match="needs a bush"):
        support_root_locus(RotorBearingSystem(M, film), "damping", [1, 2])


def test_oil_threshold_equals_critical_mass_at_onset():
    """Second method for an oil film: at the onset speed found by the search, the rigid-rotor
    threshold of the eight coefficients there (handbook eqs. 56-58, generalised) gives a
    critical mass equal to the rotor mass, and its whirl frequency equals the onset's."""
    from stabkit.design import load_design
    from stabkit.examples import bundled_example
    from stabkit.stability import rigid_rotor_threshold
    from stabkit.study import Study

    design = load_design(bundled_example("oil_two_axial_groove"))
    system = Study(design).speed_system
    assert system.bush_mass is None                      # rigidly mounted oil bearings
    onset = system.threshold((0.1 * design.speed, 3 * design.speed))
    film = system.film(onset.speed)[0]
    th = rigid_rotor_threshold(film)
    assert th.critical_mass == pytest.approx(design.mass_per_bearing, rel=1e-5)
    assert th.whirl_freq == pytest.approx(onset.whirl_freq, rel=1e-5)
