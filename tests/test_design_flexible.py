"""Tests of the flexible rotor of a design file: [shaft], [[disk]] and [nonlinear_check]."""

import json
import math
import re
from importlib.resources import files

import numpy as np
import pytest

from stabkit.design import NonlinearCheckSettings, load_design, parse_design
from stabkit.errors import InputError
from stabkit.examples import viana2022
from stabkit.fe import Shaft
from stabkit.fe_films import TRANSIENT_GRID
from stabkit.study import Study
from stabkit.transient import TransientModel

EXAMPLES = files("stabkit.examples")

SLEEVE = """
[[disk]]
node = 10
diameter = "40 mm"
length = "20 mm"
"""

FLEX = """\
[design]
name = "test flexible rotor"

[shaft]
length = "700 mm"
elements = 18
diameter = "15 mm"
bearing_nodes = [3, 17]

[[disk]]
node = 7
diameter = "94.7 mm"
length = "47 mm"
unbalance = "111 g mm"
""" + SLEEVE + """
[operating]
speed = "35 Hz"

[bearing]
type = "elliptical"
length = "20 mm"
diameter = "31 mm"
clearance = "90 um"
preload = 0.25
grid = [36, 4]

[lubricant]
viscosity = "27.622 mPa s"
density = "863 kg/m^3"

[nonlinear_check]
speeds = ["35 Hz"]
"""

POINT_MASS = """\
[design]
name = "test point mass"

[rotor]
mass = "1 kg"

[operating]
speed = "35 Hz"

[film]
k_direct = "1 N/um"
k_cross = "0.1 N/um"
c_direct = "300 N s/m"
"""


def edited(old: str, new: str, text: str = FLEX) -> str:
    """``text`` with ``old`` replaced by ``new`` (``old`` must occur once)."""
    assert text.count(old) == 1
    return text.replace(old, new)


def relative_close(a: np.ndarray, b: np.ndarray, rtol: float = 1e-12) -> bool:
    """Equal to ``rtol`` relative to the largest entry."""
    return bool(np.all(np.abs(a - b) <= rtol * np.abs(b).max()))


@pytest.fixture(scope="module")
def example():
    return load_design(EXAMPLES / "viana2022.toml")


def test_example_is_the_rotor_of_viana2022(example):
    """The example file builds the FE rotor of stabkit/examples/viana2022.py."""
    mine, theirs = example.fe_rotor.assemble(), viana2022.rotor().assemble()
    for name in ("M", "K", "G"):
        assert relative_close(getattr(mine, name), getattr(theirs, name)), name
    assert example.fe_rotor.alpha == 0.0 and example.fe_rotor.beta == pytest.approx(1.5e-5)


def test_example_unbalance_and_static_force(example):
    (u,) = example.unbalance
    assert u.node == viana2022.UNBALANCE.node
    assert u.magnitude == pytest.approx(viana2022.UNBALANCE.magnitude, rel=1e-12)
    assert u.phase == viana2022.UNBALANCE.phase
    assert relative_close(example.static_force, viana2022.static_force(viana2022.rotor()))
    assert not example.static_force.flags.writeable


def test_example_point_mass_view(example):
    """rotor_mass is the FE mass, two bearings share it, and the film is solved under half
    the total static force along -y."""
    rotor = example.fe_rotor
    assert example.rotor_mass == rotor.mass and example.bearings == 2
    total = -np.sum(example.static_force[1::4])
    assert total == pytest.approx(rotor.mass * 9.80665 + 200.0, rel=1e-3)
    assert example.load == pytest.approx(total / 2, rel=1e-12)
    assert example.load_angle == -0.5 * math.pi
    assert Study(example).equilibrium.load == pytest.approx((0.0, -example.load), abs=1e-9)


def test_example_bearing_and_nonlinear_check(example):
    paper = viana2022.bearing("elliptical", 0.25)
    mine = example.bearing
    assert mine.fluid.viscosity == pytest.approx(paper.fluid.viscosity, rel=1e-12)
    assert mine.fluid.density == paper.fluid.density
    for a, b in zip(mine.geometry.lobes, paper.geometry.lobes, strict=True):
        assert (a.start, a.end, a.preload, a.offset) == pytest.approx(
            (b.start, b.end, b.preload, b.offset), rel=1e-12)
    assert (mine.geometry.length, mine.geometry.diameter, mine.geometry.clearance) \
        == pytest.approx((0.020, 0.031, 90e-6), rel=1e-12)
    assert example.speed == pytest.approx(2 * math.pi * 35)
    assert example.nonlinear == NonlinearCheckSettings(
        (2 * math.pi * 35, 2 * math.pi * 60), 1.5, 10, 2, None)     # the transient's grid


def test_example_transient_model(example):
    study = Study(example)
    model = study.transient_model(2 * math.pi * 35)
    assert isinstance(model, TransientModel)
    assert model.bearing_nodes == (2, 16) == example.bearing_nodes
    assert all(b is study.bearing for b in model.bearings.values())
    assert model.grid == TRANSIENT_GRID and model.unbalance == example.unbalance
    assert study.transient_model(100.0, grid=(24, 4)).grid == (24, 4)
    assert study.design_dict()["nonlinear_check"]["grid"] == list(TRANSIENT_GRID)


def test_example_to_dict(example):
    d = json.loads(json.dumps(example.to_dict()))
    shaft = d["shaft"]
    assert shaft["bearing_nodes"] == [3, 17] and len(shaft["nodes"]) == 19
    assert shaft["material"]["youngs_modulus"] == 2e11
    assert [disk["node"] for disk in shaft["disks"]] == [7, 3, 17]
    assert shaft["unbalance"] == [{"node": 7, "magnitude": pytest.approx(1.11e-4),
                                   "phase": 0.0}]
    assert d["nonlinear_check"]["node"] == 3 and d["bearings"] == 2


def test_uniform_shaft_and_disk_defaults():
    d = parse_design(FLEX)
    shaft = d.fe_rotor.shaft
    uniform = Shaft.uniform(0.7, 0.015, 18, material=shaft.material[0])
    assert np.allclose(shaft.nodes, uniform.nodes, rtol=1e-12, atol=0)
    material = shaft.material[0]
    assert (material.youngs_modulus, material.density, material.poisson_ratio) \
        == (2e11, 7800.0, 0.3)
    sleeve = d.fe_rotor.disks[1]        # bored to the shaft, at the shaft's density
    mass = 7800.0 * math.pi * (0.040**2 - 0.015**2) * 0.020 / 4
    assert sleeve.node == 9 and sleeve.mass == pytest.approx(mass, rel=1e-12)
    assert relative_close(d.static_force, d.fe_rotor.gravity_force())    # no forces
    assert d.nonlinear.node == 2 and d.nonlinear.duration == 1.0
    assert d.nonlinear.speeds == pytest.approx((2 * math.pi * 35,))


def test_transient_model_needs_a_shaft():
    with pytest.raises(InputError, match=r"^\[shaft\]: "):
        Study(parse_design(POINT_MASS)).transient_model(100.0)


NODES_FORM = 'nodes = ["0 mm", "350 mm", "300 mm", "700 mm"]'
LENGTH = 'length = "700 mm"\nelements = 18'
OIL = 'viscosity = "27.622 mPa s"\ndensity = "863 kg/m^3"'
BEARING = FLEX[FLEX.index("[bearing]"):FLEX.index("[nonlinear_check]")]
FILM = POINT_MASS[POINT_MASS.index("[film]"):]
SHAFT_AND_DISKS = FLEX[FLEX.index("[shaft]"):FLEX.index("[operating]")]

BAD = [
    ("bearing node 0", edited("[3, 17]", "[0, 17]"), "shaft.bearing_nodes[0]", "1 to 19"),
    ("bearing node 20", edited("[3, 17]", "[3, 20]"), "shaft.bearing_nodes[1]", "1 to 19"),
    ("equal bearing nodes", edited("[3, 17]", "[3, 3]"), "shaft.bearing_nodes", "twice"),
    ("nodes not increasing", edited(LENGTH, NODES_FORM), "shaft.nodes[2]", "increasing"),
    ("one node", edited(LENGTH, 'nodes = ["0 mm"]'), "shaft.nodes", "at least two"),
    ("both forms", edited(LENGTH, LENGTH + "\n" + NODES_FORM), "shaft", "not both"),
    ("inner diameter", edited('diameter = "15 mm"', 'diameter = "15 mm"\n'
                              'inner_diameter = "15 mm"'), "shaft.inner_diameter", "below"),
    ("disk as a table", edited("[[disk]]", "[disk]", edited(SLEEVE, "")), "disk", "[[disk]]"),
    ("disk node", edited("node = 10", "node = 25"), "disk[2].node", "1 to 19"),
    ("disk unknown key", edited('diameter = "40 mm"', 'diametr = "40 mm"'), "disk[2].diametr",
     'did you mean "diameter"'),
    ("disk bore", edited('diameter = "40 mm"', 'diameter = "12 mm"'), "disk[2].diameter",
     "shaft diameter"),
    ("shaft and rotor", edited("[shaft]", '[rotor]\nmass = "1 kg"\n\n[shaft]'), "shaft",
     "[rotor] and [shaft] are both given"),
    ("neither rotor nor shaft", edited(SHAFT_AND_DISKS, ""), "[rotor]",
     "[rotor], or a flexible rotor in [shaft]"),
    ("shaft with film", edited(BEARING, FILM), "film", "[bearing]"),
    ("shaft without bearing", edited(BEARING, ""), "[bearing]", "[shaft]"),
    ("load with shaft", edited('speed = "35 Hz"\n', 'speed = "35 Hz"\nload = "100 N"\n'),
     "operating.load", "not used with [shaft]"),
    ("load angle with shaft", edited('speed = "35 Hz"\n', 'speed = "35 Hz"\n'
                                     'load_angle = "0 deg"\n'), "operating.load_angle",
     "not used with [shaft]"),
    ("gas with nonlinear check", edited(OIL, 'gas = "air"'), "lubricant.gas",
     "oil films in time"),
    ("nonlinear check without shaft", POINT_MASS + '\n[nonlinear_check]\nspeeds = ["35 Hz"]\n',
     "nonlinear_check", "without [shaft]"),
    ("disk without shaft", POINT_MASS + SLEEVE, "disk", "without [shaft]"),
    ("speeds empty", edited('speeds = ["35 Hz"]', "speeds = []"), "nonlinear_check.speeds",
     "empty"),
    ("speeds unit", edited('speeds = ["35 Hz"]', 'speeds = ["35 Hz", "35 mm"]'),
     "nonlinear_check.speeds[1]", "rotational speed"),
    ("duration 0", edited('speeds = ["35 Hz"]', 'speeds = ["35 Hz"]\nduration = "0 s"'),
     "nonlinear_check.duration", "out of range"),
    ("revolutions beyond duration", edited('speeds = ["35 Hz"]', 'speeds = ["35 Hz"]\n'
                                           'duration = "0.2 s"'),
     "nonlinear_check.revolutions", "0.2 s"),
    ("coarse grid", edited('speeds = ["35 Hz"]', 'speeds = ["35 Hz"]\ngrid = [8, 4]'),
     "nonlinear_check.grid[0]", "12"),
]


@pytest.mark.parametrize("text, field, words", [case[1:] for case in BAD],
                         ids=[case[0] for case in BAD])
def test_bad_flexible_input(text, field, words):
    """One InputError, one sentence, naming the field first."""
    with pytest.raises(InputError) as info:
        parse_design(text)
    message = str(info.value)
    assert message.startswith(f"{field}: "), message
    assert words in message, message
    assert "\n" not in message and message.endswith(".")
    assert not re.search(r"\. [A-Z]", message), message       # one sentence
