"""The flexible (FE) rotor on gas films: the fitted impedance of each film joins the FE
model, as it joins the point-mass and rigid-rotor models."""

import json

import numpy as np
import pytest

from stabkit.design import parse_design
from stabkit.errors import InputError
from stabkit.fe import FERotor, Material
from stabkit.flexible import FlexibleSpeedSystem
from stabkit.fluids import Gas
from stabkit.bearing import JournalBearing
from stabkit.film.geometry import BearingGeometry
from stabkit.models import two_bearing_model
from stabkit.rotor import RigidRotor
from stabkit.study import Study

#: The seed's wave bearing (Waumans et al. 2011, section 4.2) on a coarse grid.
WAVE = JournalBearing(BearingGeometry.wave(6e-3, 6e-3, 10e-6, 5e-6), Gas.air(), grid=(48, 6))
SPEED = 3e4                                            # rad/s


def test_a_stiff_shaft_on_gas_films_has_the_modes_of_the_rigid_rotor():
    """The rigid-rotor limit: a shaft 1000 times stiffer than steel (bending modes about
    30 times higher) on the two films has the rigid rotor's modes, rotor and film states,
    to (f_rigid / f_bending)^2 ~ 1e-5; the rigid rotor (stabkit.models.two_bearing_model)
    is an independent assembly of the same films. Hermite elements with rotary inertia
    carry a rigid motion's mass, diametral and polar inertia exactly."""
    stiff = Material(1000 * 211e9, 7810.0, poisson_ratio=0.3)
    rotor = FERotor.uniform(30e-3, 6e-3, 6, material=stiff)
    system = FlexibleSpeedSystem(rotor, {0: WAVE, 6: WAVE}, np.zeros(rotor.n_dof), (),
                                 WAVE.grid)
    on_films = system.at(SPEED)
    rigid = RigidRotor.cylinder(6e-3, 30e-3, density=7810.0)
    z = on_films.impedances[0]
    reference = np.linalg.eigvals(np.asarray(two_bearing_model(rigid, SPEED, (z, z)).A))
    fe = on_films.modes().eigenvalues
    for s in reference[reference.imag >= 0]:
        nearest = fe[np.argmin(np.abs(fe - s))]
        assert abs(nearest - s) <= 1e-4 * abs(s)


def test_modes_of_a_gas_film_rotor_are_those_of_its_model():
    """The shapes come from the eigenvectors of the model with film states: every
    eigenvalue of the state matrix with Im(s) >= 0 is a mode, whirling ones with a
    direction."""
    rotor = FERotor.uniform(30e-3, 6e-3, 6)
    on_films = FlexibleSpeedSystem(rotor, {0: WAVE, 6: WAVE}, np.zeros(rotor.n_dof), (),
                                   WAVE.grid).at(SPEED)
    modes = on_films.modes()
    w = np.linalg.eigvals(np.asarray(on_films.model().A))
    assert len(modes.modes) == np.count_nonzero(w.imag >= -1e-12 * np.abs(w).max())
    assert {m.mode.whirl for m in modes.modes if m.mode.damped_freq > 0} <= {"forward",
                                                                            "backward"}


DESIGN = """\
[design]
name = "spindle as a flexible rotor on gas films"

[shaft]
length = "30 mm"
elements = 6
diameter = "6 mm"
bearing_nodes = [1, 7]

[operating]
speed = "300000 rpm"
whirl_ratio = 0.5
speed_range = ["100000 rpm", "900000 rpm"]

[bearing]
type = "wave"
length = "6 mm"
diameter = "6 mm"
clearance = "10 um"
amplitude = "5 um"
waves = 3
groove_width = "36 deg"
grid = [48, 6]

[lubricant]
gas = "air"
"""


def test_a_flexible_design_on_gas_films_runs_its_linear_analyses():
    study = Study(parse_design(DESIGN))
    result = study.run(["modes", "threshold"], threshold={"campbell_points": 6})
    assert study.flexible_system.is_gas
    json.dumps(result.to_dict(), allow_nan=False)
    assert "nonlinear_check" not in study.applicable()


def test_the_nonlinear_check_of_a_gas_film_is_refused_in_one_sentence():
    with pytest.raises(InputError, match=r"^lubricant.gas: not used with \[nonlinear_check\]"):
        parse_design(DESIGN + '\n[nonlinear_check]\nspeeds = ["300000 rpm"]\n')
