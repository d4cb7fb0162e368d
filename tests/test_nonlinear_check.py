"""The nonlinear check (stabkit.nonlinear_check): linear against nonlinear orbits at a speed,
on the short rotor of tests/test_transient.py (its modes on the films are well damped, so
its orbits settle within a few revolutions)."""

import json
from importlib.resources import files

import matplotlib.pyplot as plt
import pytest
from test_transient import rel_diff, short_model, whirl

from stabkit import InputError
from stabkit.design import load_design
from stabkit.nonlinear_check import NonlinearCheck, check_speed
from stabkit.study import Study

RUN = {"revolutions": 2, "steps_per_revolution": 60}
C = 90e-6


def test_small_unbalance_the_linear_model_holds():
    """A 1 g mm unbalance (orbit 3e-4 c): the two orbits coincide, nothing but +-1x in the
    spectrum, the linear run periodic from the first step."""
    p = check_speed(short_model(unbalance=1e-6), 0.1, **RUN)
    assert p.agrees and not p.contact
    assert p.amplitude_ratio == pytest.approx(1.0, abs=1e-3)
    assert p.other_content < 1e-3 and p.center_shift < 1e-4
    o = p.orbits
    assert rel_diff(whirl(o["nonlinear"]), whirl(o["linear"])) < 2e-3
    assert p.periodicity["linear"] < 1e-9
    assert {r.start for r in p.results.values()} == {"harmonic"}
    # the centred-lobe film is 0.75 c thin at the bottom, less the static eccentricity
    assert 0 < p.min_film_thickness["nonlinear"] < 0.75 * C
    assert "the linear model holds" in p.finding and "node" not in p.finding
    json.dumps(p.to_dict())


def test_large_unbalance_the_linear_orbit_leaves_the_bore():
    """4 kg mm: the linear orbit passes through the bore, so a harmonic start would put the
    nonlinear journal inside it and that run starts from rest; the nonlinear orbit is half
    the linear one with harmonics of 13 % of 1x, and the check says the linear model does
    not hold."""
    p = check_speed(short_model(unbalance=4e-3), 0.1, **RUN)
    assert not p.agrees and not p.contact
    assert p.results["nonlinear"].start == "rest" and p.results["linear"].start == "harmonic"
    assert p.min_film_thickness["linear"] < 0 < p.min_film_thickness["nonlinear"]
    assert p.amplitude_ratio < 0.9 and p.other_content > 0.1
    assert "the linear orbit leaves the bore" in p.finding
    assert "does not describe the motion" in p.finding
    assert NonlinearCheck((p,), 0.1).plot().shape == (1, 3)


def test_plots_draw_on_the_given_axes():
    """The check's grid of panels (one row per speed) and one speed's row: the orbits,
    then one spectrum per run."""
    p = check_speed(short_model(unbalance=1e-6), 0.1, **RUN)
    _, given = plt.subplots(1, 3, squeeze=False)
    assert NonlinearCheck((p,), 0.1).plot(ax=given) is given
    assert given[0, 0].get_title().endswith(f"orbit at node {p.node + 1}")
    _, row = plt.subplots(1, 3)
    assert p.plot(ax=row) is row and all(a.has_data() for a in row)


def test_contact_stops_the_nonlinear_run_and_is_reported():
    """With a contact limit of 10 % of the clearance the nonlinear journal touches at
    20 kg mm: the finding gives the time, the node as the design file counts it, and the
    film thickness; the linear orbit is still there to plot."""
    p = check_speed(short_model(unbalance=2e-2), 0.1, contact_limit=0.1 * C, **RUN)
    e = p.contact["nonlinear"]
    assert not p.agrees and set(p.results) == {"linear"}
    assert p.amplitude_ratio is None and p.other_content is None
    assert f"t = {e.time:.4g} s" in p.finding and f"node {e.node + 1}" in p.finding
    assert p.to_dict()["contact"]["nonlinear"]["film_thickness"] == e.film_thickness
    check = NonlinearCheck((p,), 0.1)
    assert not check.agrees and check.plot().shape == (1, 2)
    json.dumps(check.to_dict())


def test_unsettled_orbits_are_listed():
    p = check_speed(short_model(unbalance=4e-3), 0.1, **RUN)
    check = NonlinearCheck((p,), 0.1)
    limit = 0.5 * p.periodicity["nonlinear"]
    assert check.unsettled(limit) == [p] and check.unsettled(1.0) == []


@pytest.mark.parametrize("kwargs, match", [
    ({"revolutions": 10}, "revolutions: 10 asked for, but 0.03 s is 2 revolutions"),
    ({"revolutions": 0}, "expected an integer from 1 to 2"),
    ({"node": 99}, "node must be one of the rotor's nodes 0 to 6"),
    ({"tolerance": 0.0}, "tolerance"),
])
def test_bad_arguments(kwargs, match):
    with pytest.raises(InputError, match=match):
        check_speed(short_model(unbalance=1e-6), 0.03, **{**RUN, **kwargs})


def test_a_design_without_a_nonlinear_check_needs_speeds_and_duration():
    study = Study(load_design(files("stabkit.examples") / "spindle.toml"))
    with pytest.raises(InputError, match=r"no \[nonlinear_check\]"):
        study.nonlinear_check()
    with pytest.raises(InputError, match=r"^\[shaft\]: .* to integrate in time"):
        study.nonlinear_check([100.0], 0.1)


def test_an_unstable_linear_model_does_not_hold():
    """The linear model's least damping ratio at the speed is that of the python-control
    model of the rotor on its film blocks; were it negative (oil whip), the linear model
    would have no settled orbit, and the check says it does not hold whatever the two runs
    show over their length."""
    import dataclasses

    import numpy as np

    from stabkit.models import fe_rotor_bearing_model

    model = short_model(unbalance=1e-6)
    p = check_speed(model, 0.03, **{**RUN, "revolutions": 1})
    films = model.equilibrium().films
    poles = np.linalg.eigvals(np.asarray(fe_rotor_bearing_model(model.rotor, model.speed,
                                                                films).A))
    zeta = np.min(-poles.real / np.abs(poles))
    assert p.linear_damping_ratio == pytest.approx(zeta, rel=1e-8) and p.agrees
    whirling = dataclasses.replace(p, linear_damping_ratio=-0.01)
    assert not whirling.agrees and "the linear model is unstable" in whirling.finding
