"""Tests of stabkit.design and stabkit.schema: the example files, the schema and every kind
of input error; and the film a study solves from a design's [bearing]."""

import importlib.util
import json
import math
from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest

from stabkit.bearing import DEFAULT_GRID, JournalBearing
from stabkit.design import load_design, parse_design
from stabkit.errors import InputError
from stabkit.film.geometry import BearingGeometry
from stabkit.fluids import Gas, Oil
from stabkit.schema import (BEARING_TYPES, LIMIT_NAMES, LUBRICANT_MEDIA, RULE_NAMES, SCHEMA,
                            SECTIONS, convert)
from stabkit.study import Study

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = files("stabkit.examples")

BASE = """\
[design]
name = "test spindle"

[rotor]
mass = "6.67 g"
bearings = 2

[operating]
speed = "500000 rpm"
whirl_ratio = 0.5

[film]
k_direct = "0.472 N/um"
k_cross = "0.077 N/um"
c_direct = "3 N s/m"

[bush]
mass = "0.74 g"

[support]
stiffness = "0.04 N/um"
damping = "17 N s/m"
"""

RIGID = BASE.split("[bush]")[0]


def edited(old: str, new: str, text: str = BASE) -> str:
    """``text`` with ``old`` replaced by ``new`` (``old`` must occur)."""
    assert old in text
    return text.replace(old, new)


def error(text: str) -> str:
    """The message of the InputError that parsing ``text`` raises; checks it is one line."""
    with pytest.raises(InputError) as info:
        parse_design(text)
    message = str(info.value)
    assert "\n" not in message
    return message


def solve_error(text: str) -> str:
    """The message of the InputError that solving the film of ``text`` raises: the file
    reads, its study fails; checks it is one line."""
    study = Study(parse_design(text))
    with pytest.raises(InputError) as info:
        study.point
    message = str(info.value)
    assert "\n" not in message
    return message


# The example files.

SEED_SPEED = 500000 * math.pi / 30
SEED_WAVE = BearingGeometry.wave(6e-3, 6e-3, 10e-6, 5e-6, 3, math.radians(36.0),
                                 groove_position=1.0, first_max=0.0)


@pytest.fixture(scope="module")
def spindle():
    return load_design(EXAMPLES / "spindle.toml")


def test_spindle_example_solves_the_seed_wave_bearing(spindle):
    """The bundled spindle: the wave bearing of Waumans et al. (2011), table 2, in air at
    20 degC, centred, at 500 000 rpm and half-synchronous whirl. The study's film is
    compared with the reference JournalBearing computes directly on the same bore, air and
    grid, no design file in between (to 1e-9: the same computation), and is close to the
    paper's k_ii = 0.472 N/um and k_ij = 0.077 N/um (section 3.2). Its damping is not
    compared with the example file's rounded 3 N s/m of [film]: that number is an input
    of the other example, not a reference."""
    d = spindle
    assert d.name == "Waumans et al. (2011) spindle: wave bearing on nitrile O-rings, 22 cSt oil"
    assert d.rotor_mass == pytest.approx(6.67e-3) and d.bearings == 2
    assert d.speed == pytest.approx(SEED_SPEED) and d.whirl_ratio == 0.5
    assert d.bearing.type == "wave"
    assert same_bore(d.bearing.geometry, SEED_WAVE)
    assert d.bearing.fluid == Gas.air(293.15)
    assert d.bearing.is_gas and d.bearing.ambient_pressure == pytest.approx(101325.0)
    assert d.bearing.grid is None and d.film is None
    assert d.load is None and d.load_vector is None
    study = Study(d)
    assert study.bearing.grid == DEFAULT_GRID and study.equilibrium is None
    direct = JournalBearing(SEED_WAVE, Gas.air()).coefficients(
        SEED_SPEED, 0.5 * SEED_SPEED, eccentricity=(0.0, 0.0))
    film = study.film
    np.testing.assert_allclose(film.K, direct.K, rtol=1e-9)
    np.testing.assert_allclose(film.C, direct.C, rtol=1e-9)
    assert film.speed == d.speed
    assert film.whirl_freq == pytest.approx(0.5 * d.speed)
    assert film.is_isotropic
    assert film.k_direct == pytest.approx(0.472e6, rel=0.03)
    assert film.k_cross == pytest.approx(0.077e6, rel=0.05)
    assert d.bush_mass == pytest.approx(7.4e-4)
    np.testing.assert_allclose(d.support_stiffness, 4e4 * np.eye(2))
    np.testing.assert_allclose(d.support_damping, 17.0 * np.eye(2))
    assert d.rules == {"bush_mass_ratio": "advice"}


def test_spindle_film_given_example_in_si():
    d = load_design(EXAMPLES / "spindle_film_given.toml")
    assert d.name == ("Waumans et al. (2011) spindle, film given: wave bearing on nitrile "
                      "O-rings, 22 cSt oil")
    assert d.bearing is None
    assert d.rotor_mass == pytest.approx(6.67e-3)
    assert d.bearings == 2
    assert d.mass_per_bearing == pytest.approx(3.335e-3)
    assert d.speed == pytest.approx(52359.8776)
    assert d.whirl_ratio == 0.5
    assert d.film.speed == d.speed
    assert d.film.whirl_freq == pytest.approx(0.5 * d.speed)
    np.testing.assert_allclose(d.film.K, [[4.72e5, 7.7e4], [-7.7e4, 4.72e5]])
    np.testing.assert_allclose(d.film.C, [[3.0, 0.0], [0.0, 3.0]])
    assert d.film.is_isotropic
    assert d.bush_mass == pytest.approx(7.4e-4)
    assert d.bush_mass / d.mass_per_bearing == pytest.approx(0.2219, abs=1e-4)
    assert not d.rigid_support
    np.testing.assert_allclose(d.support_stiffness, 4e4 * np.eye(2))
    np.testing.assert_allclose(d.support_damping, 17.0 * np.eye(2))
    assert d.rules == {"bush_mass_ratio": "advice"}
    assert (d.map_K_e, d.map_C_e, d.map_points) == ((0.01, 10.0), (0.1, 100.0), 200)


def test_spindle_to_dict_is_json(spindle):
    data = json.loads(json.dumps(spindle.to_dict()))
    assert data["rotor_mass"] == pytest.approx(6.67e-3)
    assert data["support_stiffness"] == [[4e4, 0.0], [0.0, 4e4]]
    assert data["film"] is None and data["bearing"]["grid"] is None
    assert "equilibrium" not in data
    data = json.loads(json.dumps(Study(spindle).design_dict()))
    assert data["film"]["K"] == Study(spindle).film.K.tolist()
    assert data["bearing"]["grid"] == list(DEFAULT_GRID)
    assert data["map_K_e"] == [0.01, 10.0]
    bearing = data["bearing"]
    assert bearing["type"] == "wave" and len(bearing["grooves"]) == 3
    assert bearing["lobes"][0]["waves"] == 3
    assert bearing["lobes"][0]["wave_amplitude"] == pytest.approx(5e-6)
    assert bearing["lubricant"] == {"name": "air", "gas": True,
                                    "viscosity": Gas.air().viscosity,
                                    "temperature": pytest.approx(293.15),
                                    "ambient_pressure": pytest.approx(101325.0)}
    assert data["load"] is None and data["equilibrium"] is None


def test_film_given_to_dict_is_json():
    data = json.loads(json.dumps(load_design(EXAMPLES / "spindle_film_given.toml").to_dict()))
    assert data["film"]["K"][0] == [4.72e5, 7.7e4]
    assert data["bearing"] is None


def test_rule_violation_example():
    d = load_design(EXAMPLES / "rule_violation.toml")
    np.testing.assert_allclose(d.support_stiffness, 3.8e5 * np.eye(2))
    np.testing.assert_allclose(d.support_damping, 0.5 * np.eye(2))
    assert d.rules == {}


def test_invalid_example_names_rotor_mass():
    with pytest.raises(InputError, match=r"^rotor\.mass: .*6\.67 m.*a mass is expected"):
        load_design(EXAMPLES / "invalid.toml")


def test_support_arrays_are_read_only(spindle):
    d = spindle
    with pytest.raises(ValueError):
        d.support_stiffness[0, 0] = 0.0


# Loading from paths and text.

def test_load_accepts_str_path_and_parse_takes_text():
    path = EXAMPLES / "spindle.toml"
    assert load_design(str(path)).source == str(path)
    assert parse_design(path.read_text(encoding="utf-8")).source == "<string>"


def test_file_not_found(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_design(tmp_path / "missing.toml")


def test_toml_syntax_error_gives_the_line():
    message = error(edited('bearings = 2', 'bearings 2'))
    assert "invalid TOML" in message and "line 6" in message


# Forms and defaults.

def test_rigid_support_and_defaults():
    d = parse_design(RIGID)
    assert d.rigid_support
    assert d.bush_mass is None and d.support_stiffness is None and d.support_damping is None
    assert d.description == "" and d.rules == {}
    assert d.film.c_cross == 0.0


def test_bearings_default_and_whirl_ratio_optional():
    d = parse_design(edited("bearings = 2\n", "", edited("whirl_ratio = 0.5\n", "")))
    assert d.bearings == 1 and d.mass_per_bearing == d.rotor_mass
    assert d.whirl_ratio is None and d.film.whirl_freq is None


def test_anisotropic_film():
    film = ('K = [["0.5 N/um", "0.1 N/um"], ["-0.05 N/um", "0.3 N/um"]]\n'
            'C = [["3 N s/m", "0.2 N s/m"], ["0.2 N s/m", "2 N s/m"]]\n')
    text = edited('k_direct = "0.472 N/um"\nk_cross = "0.077 N/um"\nc_direct = "3 N s/m"\n', film)
    d = parse_design(text)
    np.testing.assert_allclose(d.film.K, [[5e5, 1e5], [-5e4, 3e5]])
    np.testing.assert_allclose(d.film.C, [[3.0, 0.2], [0.2, 2.0]])
    assert not d.film.is_isotropic


def test_support_as_tables():
    text = edited('stiffness = "0.04 N/um"',
                  'stiffness = [["0.04 N/um", "0 N/um"], ["0 N/um", "0.05 N/um"]]')
    d = parse_design(text)
    np.testing.assert_allclose(d.support_stiffness, [[4e4, 0.0], [0.0, 5e4]])


def test_map_and_rules_sections():
    text = (BASE + "\n[map]\nK_e = [0.1, 1]\nC_e = [1, 10]\npoints = 50\n"
            '\n[rules]\nstability = "off"\n')
    d = parse_design(text)
    assert (d.map_K_e, d.map_C_e, d.map_points) == ((0.1, 1.0), (1.0, 10.0), 50)
    assert d.rules == {"stability": "off"}


# Errors: structure.

def test_unknown_key_did_you_mean():
    message = error(edited('mass = "6.67 g"', 'mas = "6.67 g"'))
    assert message.startswith("rotor.mas: unknown key")
    assert 'did you mean "mass"' in message


def test_unknown_section_did_you_mean():
    message = error(edited("[rotor]", "[rotr]"))
    assert message.startswith("[rotr]: unknown section") and "did you mean [rotor]" in message


def test_unknown_rule_did_you_mean():
    message = error(BASE + '\n[rules]\nbush_mass = "off"\n')
    assert message.startswith("rules.bush_mass:") and '"bush_mass_ratio"' in message


def test_missing_required_key():
    message = error(edited('speed = "500000 rpm"\n', ""))
    assert message.startswith("operating.speed: required key is missing")


def test_missing_required_section():
    assert error(BASE.split("[rotor]")[0]).startswith("[rotor]: required section is missing")


def test_section_that_is_not_a_table():
    message = error("rotor = 5\n" + BASE.replace("[rotor]", "[x]"))
    assert message.startswith("rotor: 5 is not a table")


def test_support_without_bush_and_bush_without_support():
    no_bush = edited('[bush]\nmass = "0.74 g"\n', "")
    assert error(no_bush).startswith("support: [support] is given without [bush]")
    no_support = edited('[support]\nstiffness = "0.04 N/um"\ndamping = "17 N s/m"\n', "")
    assert error(no_support).startswith("bush: [bush] is given without [support]")


def test_mixed_isotropic_and_anisotropic_film_rejected():
    text = edited('c_direct = "3 N s/m"\n',
                  'c_direct = "3 N s/m"\nK = [["1 N/um", "0 N/um"], ["0 N/um", "1 N/um"]]\n')
    message = error(text)
    assert message.startswith("film: give either") and "found k_direct and K" in message


def test_film_without_coefficients():
    text = edited('k_direct = "0.472 N/um"\nk_cross = "0.077 N/um"\nc_direct = "3 N s/m"\n', "")
    assert error(text).startswith("film: no coefficients given")


def test_incomplete_isotropic_film():
    assert error(edited('k_cross = "0.077 N/um"\n', "")).startswith("film.k_cross: required")


def test_bad_table_shape():
    text = edited('stiffness = "0.04 N/um"', 'stiffness = ["0.04 N/um", "0.04 N/um"]')
    assert error(text).startswith("support.stiffness: ") and "2x2 table" in error(text)


# Errors: values.

def test_wrong_unit_names_field():
    message = error(edited('damping = "17 N s/m"', 'damping = "17 N/m"'))
    assert message.startswith('support.damping: "17 N/m" has unit N/m (stiffness)')


def test_entry_of_a_table_is_named():
    text = edited('stiffness = "0.04 N/um"',
                  'stiffness = [["0.04 N/um", "0 N/um"], ["0 N/um", "0.05 N s/m"]]')
    assert error(text).startswith("support.stiffness[y][y]: ")


@pytest.mark.parametrize(("old", "new", "field"), [
    ("bearings = 2", "bearings = 2.5", "rotor.bearings"),
    ("bearings = 2", 'bearings = "2"', "rotor.bearings"),
    ("bearings = 2", "bearings = true", "rotor.bearings"),
    ('name = "test spindle"', "name = 5", "design.name"),
    ('name = "test spindle"', 'name = " "', "design.name"),
    ("whirl_ratio = 0.5", "whirl_ratio = true", "operating.whirl_ratio"),
    ("whirl_ratio = 0.5", 'whirl_ratio = "0.5 Hz"', "operating.whirl_ratio"),
    ('mass = "6.67 g"', "mass = nan", "rotor.mass"),
    ('mass = "6.67 g"', "mass = inf", "rotor.mass"),
])
def test_wrong_type_names_field(old, new, field):
    assert error(edited(old, new)).startswith(f"{field}: ")


def test_bearings_not_an_integer_message():
    assert error(edited("bearings = 2", "bearings = 2.5")) == (
        "rotor.bearings: 2.5 is not an integer; expected an integer >= 1.")


def test_unknown_severity():
    message = error(BASE + '\n[rules]\nstability = "warn"\n')
    assert message.startswith('rules.stability: "warn" is not a severity')


# Range checks at their limits.

@pytest.mark.parametrize(("old", "new"), [
    ('stiffness = "0.04 N/um"', 'stiffness = "0 N/um"'),
    ('damping = "17 N s/m"', 'damping = "0 N s/m"'),
    ('k_cross = "0.077 N/um"', 'k_cross = "-0.077 N/um"'),
    ("bearings = 2", "bearings = 1"),
    ('mass = "6.67 g"', 'mass = "1e-6 g"'),     # 1 ug, the lower end of PHYSICAL_RANGE
])
def test_range_limits_accepted(old, new):
    parse_design(edited(old, new))


@pytest.mark.parametrize(("old", "new", "field", "allowed"), [
    ('stiffness = "0.04 N/um"', 'stiffness = "-1e-9 N/um"', "support.stiffness",
     "from 0 N/um to 100000 N/um"),
    ('stiffness = "0.04 N/um"', 'stiffness = "2e5 N/um"', "support.stiffness",
     "from 0 N/um to 100000 N/um"),
    ('damping = "17 N s/m"', 'damping = "-1 N s/m"', "support.damping", ">= 0 N s/m"),
    ('[rotor]\nmass = "6.67 g"', '[rotor]\nmass = "0 g"', "rotor.mass", "> 0 kg"),
    ('mass = "0.74 g"', 'mass = "0 g"', "bush.mass", "> 0 kg"),
    ('k_direct = "0.472 N/um"', 'k_direct = "0 N/um"', "film.k_direct", "> 0 N/m"),
    ('c_direct = "3 N s/m"', 'c_direct = "0 N s/m"', "film.c_direct", "> 0 N s/m"),
    ('speed = "500000 rpm"', 'speed = "0 rpm"', "operating.speed", "> 0 rad/s"),
    ("whirl_ratio = 0.5", "whirl_ratio = 0", "operating.whirl_ratio", "> 0"),
    ("bearings = 2", "bearings = 0", "rotor.bearings", ">= 1"),
])
def test_range_limits_rejected(old, new, field, allowed):
    message = error(edited(old, new))
    assert message.startswith(f"{field}: ") and "out of range" in message
    assert message.endswith(f"{allowed}.")


@pytest.mark.parametrize(("points", "ok"), [(9, False), (10, True), (2000, True), (2001, False)])
def test_map_points_limits(points, ok):
    text = BASE + f"\n[map]\npoints = {points}\n"
    if ok:
        assert parse_design(text).map_points == points
    else:
        assert error(text) == (f"map.points: {points} is out of range; "
                               "expected an integer from 10 to 2000.")


@pytest.mark.parametrize(("pair", "field"), [
    ("[0, 10]", "map.K_e[0]"), ("[1, 1]", "map.K_e"), ("[10, 1]", "map.K_e"),
    ("[1]", "map.K_e"), ("[1, 2, 3]", "map.K_e"), ('["1 m", 2]', "map.K_e[0]"),
])
def test_map_range_rejected(pair, field):
    assert error(BASE + f"\n[map]\nK_e = {pair}\n").startswith(f"{field}: ")


def test_map_range_as_strings_accepted():
    assert parse_design(BASE + '\n[map]\nC_e = ["0.5", "50"]\n').map_C_e == (0.5, 50.0)


# The schema and its generated reference.

def test_schema_covers_sections_and_rules():
    names = {s.name for s in SECTIONS}
    assert {f.section for f in SCHEMA} == names
    assert tuple(f.key for f in SCHEMA if f.section == "rules") == RULE_NAMES + LIMIT_NAMES
    from stabkit.rules import DEFAULT_LIMITS
    defaults = {f.key: f.default for f in SCHEMA if f.key in LIMIT_NAMES}
    assert {k: tuple(v) if isinstance(v, list) else v for k, v in defaults.items()} \
        == DEFAULT_LIMITS                      # the schema documents the rules' own limits
    assert all(f.description and "\n" not in f.description for f in SCHEMA)


@pytest.mark.parametrize("field", [f for f in SCHEMA if f.example is not None
                                   and f.kind != "toleranced"], ids=lambda f: f.name)
def test_schema_examples_and_defaults_are_valid(field):
    """(The examples of [tolerance], values of the field they tolerance, are checked in
    tests/test_tolerance_spec.py.)"""
    for value in (field.example, field.default, *(v for _, v in field.defaults_for)):
        if value is not None:
            convert(field, value)


def test_schema_variants_are_bearing_types_or_forms():
    forms = {f.form for f in SCHEMA if f.form}
    for f in SCHEMA:
        variants = set(BEARING_TYPES) if f.section == "bearing" else forms
        assert set(f.only) <= variants
        assert set(f.required_for) <= variants
        assert {v for v, _ in f.defaults_for} <= set(f.only or variants)
        if f.required_when is not None:
            section, when, words = f.required_when
            assert set(when) <= forms and f"[{section}]" in words
    assert set(LUBRICANT_MEDIA["oil"]) | set(LUBRICANT_MEDIA["gas"]) == {
        f.form for f in SCHEMA if f.section == "lubricant" and f.form}


def test_design_reference_is_up_to_date():
    spec = importlib.util.spec_from_file_location(
        "make_design_reference", ROOT / "scripts" / "make_design_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert (ROOT / "docs" / "design-file.md").read_text(encoding="utf-8") == module.reference()


# Bearings solved from [bearing] and [lubricant].

OIL = """\
[design]
name = "test oil rotor"

[rotor]
mass = "400 kg"

[operating]
speed = "3000 rpm"
load = "2 kN"

[bearing]
type = "two_axial_groove"
length = "50 mm"
diameter = "100 mm"
clearance = "100 um"
grid = [36, 4]

[lubricant]
iso_vg = 32
"""

L, D, C = 0.05, 0.1, 100e-6
CST = 1e-6


def same_bore(a: BearingGeometry, b: BearingGeometry) -> bool:
    """Equal bores, lengths to rounding ("100 um" is 9.999999999999999e-05 m)."""
    def numbers(g):
        return [g.length, g.diameter, g.clearance,
                *[v for lb in g.lobes for v in (lb.start, lb.end, lb.preload, lb.offset,
                                                 lb.wave_amplitude, lb.waves, lb.wave_phase)],
                *[v for gr in g.grooves for v in (gr.center, gr.width, gr.pressure)]]
    return (a.name == b.name and len(a.lobes) == len(b.lobes)
            and len(a.grooves) == len(b.grooves) and a.feed_at_max_film == b.feed_at_max_film
            and numbers(a) == pytest.approx(numbers(b), rel=1e-12, abs=1e-15))


@pytest.fixture(scope="module")
def oil_example():
    return load_design(EXAMPLES / "oil_two_axial_groove.toml")


def test_oil_example_film_is_the_solved_bearing(oil_example):
    d = oil_example
    assert (d.rotor_mass, d.bearings, d.load) == (1000.0, 2, pytest.approx(4905.0))
    assert d.load_angle == pytest.approx(-math.pi / 2) and d.rigid_support
    assert d.speed == pytest.approx(100 * math.pi)
    assert d.bearing.type == "two_axial_groove"
    assert same_bore(d.bearing.geometry, BearingGeometry.axial_groove(L, D, C))
    assert d.bearing.grid is None and Study(d).bearing.grid == DEFAULT_GRID
    assert d.bearing.fluid.viscosity == pytest.approx(32 * CST * 863.0, rel=1e-12)
    direct = JournalBearing(BearingGeometry.axial_groove(L, D, C),
                            Oil.iso_vg(32, density=863.0)).coefficients(
        100 * math.pi, load=(4905.0 * math.cos(-math.pi / 2), -4905.0))
    study = Study(d)
    np.testing.assert_allclose(study.film.K, direct.K, rtol=1e-9)
    np.testing.assert_allclose(study.film.C, direct.C, rtol=1e-9)
    assert study.film.speed == d.speed and study.film.whirl_freq is None
    eq = study.equilibrium
    assert 0 < eq.eccentricity_ratio < 1 and 0 < eq.attitude_angle < math.pi / 2
    np.testing.assert_allclose(eq.load, d.load_vector)


def test_oil_example_to_dict_is_json(oil_example):
    study = Study(oil_example)
    data = json.loads(json.dumps(study.design_dict()))
    assert data["bearing"]["type"] == "two_axial_groove"
    assert data["bearing"]["lubricant"]["density"] == 863.0
    assert len(data["bearing"]["grooves"]) == 2
    assert data["load"] == pytest.approx(4905.0)
    assert data["equilibrium"]["eccentricity_ratio"] == pytest.approx(
        study.equilibrium.eccentricity_ratio)
    assert data["film"]["K"] == study.film.K.tolist()


def test_lobed_example_is_the_paper_bearing():
    d = load_design(EXAMPLES / "lobed_elliptical.toml")
    assert same_bore(d.bearing.geometry,
                     BearingGeometry.elliptical(0.020, 0.031, 90e-6, 0.25))
    assert d.bearing.fluid.viscosity == pytest.approx(2.7622e-2)
    assert d.speed == pytest.approx(60 * math.pi) and d.load == pytest.approx(150.0)
    assert d.rotor_mass == pytest.approx(3.547) and d.rigid_support
    study = Study(d)
    assert 0 < study.equilibrium.eccentricity_ratio < 1
    np.testing.assert_allclose(study.film.K, study.equilibrium.K, rtol=1e-9)


def test_film_designs_have_no_bearing():
    d = parse_design(BASE)
    assert d.bearing is None and d.load is None
    assert d.load_vector is None
    assert Study(d).equilibrium is None and Study(d).film is d.film
    data = Study(d).design_dict()
    assert data["bearing"] is None and data["equilibrium"] is None


DEG = math.pi / 180


@pytest.mark.parametrize(("bearing", "lubricant", "geometry", "oil"), [
    ('type = "plain"', 'viscosity = "20 mPa s"',
     BearingGeometry.plain(L, D, C), Oil(0.020, 870.0)),
    (('type = "axial_groove"\ngrooves = 3\ngroove_width = "30 deg"\n'
      'first_groove = "90 deg"\nsupply_pressure = "1 bar"'),
     'kinematic_viscosity = "22 cSt"\ndensity = "850 kg/m^3"',
     BearingGeometry.axial_groove(L, D, C, 3, 30 * DEG, 90 * DEG, 1e5),
     Oil.from_kinematic(22 * CST, 850.0)),
    ('type = "two_axial_groove"\ngroove_width = "30 deg"', 'iso_vg = 46',
     BearingGeometry.axial_groove(L, D, C, 2, 30 * DEG), Oil.iso_vg(46)),
    ('type = "partial_arc"\narc_start = "180 deg"\narc_end = "360 deg"',
     'iso_vg = 32\ntemperature = "60 degC"\nviscosity_100C = "5.4 cSt"',
     BearingGeometry.partial_arc(L, D, C, 180 * DEG, 360 * DEG),
     Oil.iso_vg(32, 333.15, 870.0, 5.4 * CST)),
    ('type = "elliptical"\npreload = 0.5', 'iso_vg = 32',
     BearingGeometry.elliptical(L, D, C, 0.5), Oil.iso_vg(32)),
    (('type = "three_lobe"\npreload = 0.5\ngroove_width = "10 deg"\n'
      'supply_pressure = "0.5 bar"'), 'iso_vg = 32',
     BearingGeometry.three_lobe(L, D, C, 0.5, groove_width=10 * DEG, supply_pressure=5e4),
     Oil.iso_vg(32)),
    ('type = "four_lobe"\npreload = 0.3\noffset = 0.6', 'iso_vg = 32',
     BearingGeometry.four_lobe(L, D, C, 0.3, offset=0.6), Oil.iso_vg(32)),
    ('type = "offset_halves"\npreload = 0.5', 'iso_vg = 32',
     BearingGeometry.offset_halves(L, D, C, 0.5), Oil.iso_vg(32)),
    ('type = "offset_halves"\npreload = 0.5\noffset = 0.6', 'iso_vg = 32',
     BearingGeometry.lobed(L, D, C, 2, 0.5, 0.6, first_lobe=-math.pi / 2,
                           name="offset halves"), Oil.iso_vg(32)),
], ids=lambda v: v.split("\n")[0] if isinstance(v, str) else None)
def test_each_bearing_type_and_lubricant_form(bearing, lubricant, geometry, oil):
    text = edited('type = "two_axial_groove"', bearing,
                  edited("iso_vg = 32", lubricant, OIL))
    d = parse_design(text)
    assert same_bore(d.bearing.geometry, geometry)
    assert d.bearing.fluid.viscosity == pytest.approx(oil.viscosity, rel=1e-12)
    assert d.bearing.fluid.density == oil.density
    assert d.bearing.grid == (36, 4) and Study(d).bearing.grid == (36, 4)
    assert d.bearing.type == bearing.split('"')[1]


def test_iso_vg_at_40C_is_grade_times_density():
    d = parse_design(edited("iso_vg = 32", 'iso_vg = 68\ndensity = "880 kg/m^3"', OIL))
    assert d.bearing.fluid.viscosity == pytest.approx(68 * CST * 880.0, rel=1e-12)
    assert d.bearing.fluid.name == "ISO VG 68"


def test_load_angle_sets_the_load_direction():
    d = parse_design(edited('load = "2 kN"', 'load = "2 kN"\nload_angle = "0 deg"', OIL))
    np.testing.assert_allclose(d.load_vector, [2000.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(Study(d).equilibrium.load, [2000.0, 0.0], atol=1e-9)


def test_load_too_high_names_operating_load():
    """The file reads; its study finds no equilibrium and names the field of the load."""
    message = solve_error(edited('load = "2 kN"', 'load = "2000 kN"', OIL))
    assert message.startswith('operating.load: the bearing finds no static equilibrium '
                              'under "2000 kN" at 3000 rpm')
    assert "eps" in message


def test_key_of_another_bearing_type_is_named():
    assert error(edited("grid = [36, 4]", "grid = [36, 4]\npreload = 0.5", OIL)).startswith(
        "bearing.preload: not used by a two_axial_groove bearing; the keys of a "
        "two_axial_groove bearing are type, length, diameter, clearance, groove_width, "
        "supply_pressure and grid.")


@pytest.mark.parametrize(("old", "new", "field"), [
    ('type = "two_axial_groove"', 'type = "two_axial"', "bearing.type"),
    ('type = "two_axial_groove"', "type = 2", "bearing.type"),
    ('type = "two_axial_groove"\n', "", "bearing.type"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\ngrooves = 3', "bearing.grooves"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\nfirst_groove = "9 deg"',
     "bearing.first_groove"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\narc_start = "9 deg"',
     "bearing.arc_start"),
    ('type = "two_axial_groove"', 'type = "elliptical"', "bearing.preload"),
    ('type = "two_axial_groove"', 'type = "elliptical"\npreload = 1', "bearing.preload"),
    ('type = "two_axial_groove"', 'type = "elliptical"\npreload = -0.1', "bearing.preload"),
    ('type = "two_axial_groove"', 'type = "three_lobe"\npreload = 0.5\noffset = 1.5',
     "bearing.offset"),
    ('type = "two_axial_groove"', 'type = "three_lobe"\npreload = 0.5\nsupply_pressure = "1 bar"',
     "bearing.supply_pressure"),
    ('type = "two_axial_groove"', 'type = "three_lobe"\npreload = 0.5\ngroove_width = "120 deg"',
     "bearing.groove_width"),
    ('type = "two_axial_groove"', 'type = "axial_groove"\ngrooves = 0', "bearing.grooves"),
    ('type = "two_axial_groove"', 'type = "axial_groove"\ngrooves = 18', "bearing.groove_width"),
    ('type = "two_axial_groove"', 'type = "partial_arc"\narc_start = "180 deg"',
     "bearing.arc_end"),
    ('type = "two_axial_groove"', 'type = "partial_arc"\narc_start = "180 deg"\narc_end = "90 deg"',
     "bearing.arc_end"),
    ('type = "two_axial_groove"', 'type = "partial_arc"\narc_start = "0 deg"\narc_end = "400 deg"',
     "bearing.arc_end"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\ngroove_width = "360 deg"',
     "bearing.groove_width"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\ngroove_width = "190 deg"',
     "bearing.groove_width"),
    ('type = "two_axial_groove"', 'type = "two_axial_groove"\nsupply_pressure = "-1 bar"',
     "bearing.supply_pressure"),
    ('length = "50 mm"', 'length = "0 mm"', "bearing.length"),
    ('diameter = "100 mm"', 'diameter = "100 N"', "bearing.diameter"),
    ('clearance = "100 um"', 'clearance = "6 mm"', "bearing.clearance"),
    ('clearance = "100 um"', 'clearance = "-1 um"', "bearing.clearance"),
    ('clearance = "100 um"', 'clearnce = "100 um"', "bearing.clearnce"),
    ("grid = [36, 4]", "grid = [4, 4]", "bearing.grid[0]"),
    ("grid = [36, 4]", "grid = [36, 1]", "bearing.grid[1]"),
    ("grid = [36, 4]", "grid = [36, 4.5]", "bearing.grid[1]"),
    ("grid = [36, 4]", "grid = [36]", "bearing.grid"),
    ('load = "2 kN"', 'load = "0 kN"', "operating.load"),
    ('load = "2 kN"', 'load = "2 kg"', "operating.load"),
    ('load = "2 kN"\n', "", "operating.load"),
    ('load = "2 kN"', 'load = "2 kN"\nload_angle = "90 m"', "operating.load_angle"),
    ("iso_vg = 32", "iso_vg = 30", "lubricant.iso_vg"),
    ("iso_vg = 32", "iso_vg = 32.0", "lubricant.iso_vg"),
    ("iso_vg = 32", 'iso_vg = 32\ntemperature = "60 degC"', "lubricant.viscosity_100C"),
    ("iso_vg = 32", 'iso_vg = 32\ntemperature = "60 degC"\nviscosity_100C = "40 cSt"',
     "lubricant.viscosity_100C"),
    ("iso_vg = 32", 'iso_vg = 32\nviscosity_100C = "0.2 cSt"', "lubricant.viscosity_100C"),
    ("iso_vg = 32", 'iso_vg = 32\ntemperature = "600 degC"', "lubricant.temperature"),
    ("iso_vg = 32", 'temperature = "60 degC"', "lubricant"),
    ("iso_vg = 32", 'viscosity = "27 cSt"', "lubricant.viscosity"),
    ("iso_vg = 32", 'viscosity = "0 Pa s"', "lubricant.viscosity"),
    ("iso_vg = 32", 'viscosity = "27 mPa s"\ndensity = "0 kg/m^3"', "lubricant.density"),
    ("iso_vg = 32", 'kinematic_viscosity = "22 cSt"', "lubricant.density"),
    ("iso_vg = 32", 'iso_vg = 32\nviscosty = "2 Pa s"', "lubricant.viscosty"),
])
def test_bearing_errors_name_the_field(old, new, field):
    assert error(edited(old, new, OIL)).startswith(f"{field}: ")


def test_bearing_error_messages():
    assert error(edited('type = "two_axial_groove"', 'type = "two_axial"', OIL)).startswith(
        'bearing.type: "two_axial" is not one of the allowed values (did you mean '
        '"two_axial_groove"?)')
    assert "did you mean 32?" in error(edited("iso_vg = 32", "iso_vg = 30", OIL))
    assert error(edited('type = "two_axial_groove"', 'type = "elliptical"', OIL)) == (
        "bearing.preload: required key is missing for an elliptical bearing; expected a "
        "plain number, e.g. preload = 0.25.")
    assert error(edited('clearance = "100 um"', 'clearance = "6 mm"', OIL)) == (
        'bearing.clearance: "6 mm" is out of range; expected a length below 0.05 D = 5 mm '
        "(c/D < 0.05).")


def test_lubricant_forms_may_not_be_mixed():
    message = error(edited("iso_vg = 32", 'iso_vg = 32\nviscosity = "27 mPa s"', OIL))
    assert message.startswith("lubricant: give the keys of one form only")
    assert message.endswith("found viscosity and iso_vg.")
    assert error(edited("iso_vg = 32", 'density = "870 kg/m^3"', OIL)).startswith(
        "lubricant: no viscosity given")


FILM_SECTION = '[film]\nk_direct = "1 N/um"\nk_cross = "0.1 N/um"\nc_direct = "3 N s/m"\n'


def test_film_or_bearing_sections():
    no_bearing = OIL.split("[bearing]")[0]
    both = edited("[bearing]", FILM_SECTION + "\n[bearing]", OIL)
    assert error(both).startswith("bearing: [film] and [bearing] are both given")
    assert error(no_bearing).startswith("[film]: required section is missing")
    assert error(OIL.split("[lubricant]")[0]).startswith(
        "[lubricant]: required section is missing with [bearing]")
    film_and_oil = no_bearing + FILM_SECTION + "\n[lubricant]\niso_vg = 32\n"
    assert error(film_and_oil).startswith("lubricant: [lubricant] is given without [bearing]")
    with_film = no_bearing + FILM_SECTION
    assert error(with_film).startswith("operating.load: only used with [bearing]")
    angle = edited('load = "2 kN"', 'load_angle = "0 deg"', with_film)
    assert error(angle).startswith("operating.load_angle: only used with [bearing]")
    assert parse_design(edited('load = "2 kN"\n', "", with_film)).bearing is None


# Gas bearings: [bearing] with a gas in [lubricant].

GAS = """\
[design]
name = "test gas rotor"

[rotor]
mass = "6.67 g"
bearings = 2

[operating]
speed = "500000 rpm"
whirl_ratio = 0.5

[bearing]
type = "wave"
length = "6 mm"
diameter = "6 mm"
clearance = "10 um"
amplitude = "5 um"
grid = [72, 8]

[lubricant]
gas = "air"
"""

R_GAS, L_GAS, C_GAS = 3e-3, 6e-3, 10e-6


def gas_film(geometry, gas, whirl_ratio=0.5, ambient_pressure=101325.0, **where):
    """The film of JournalBearing computed directly on the test grid (centred by default)."""
    bearing = JournalBearing(geometry, gas, grid=(72, 8), ambient_pressure=ambient_pressure)
    where = where or {"eccentricity": (0.0, 0.0)}
    return bearing.coefficients(SEED_SPEED, whirl_ratio * SEED_SPEED, **where)


@pytest.mark.parametrize(("bearing", "lubricant", "geometry", "gas", "pa"), [
    ('type = "wave"', 'gas = "air"',
     BearingGeometry.wave(L_GAS, 2 * R_GAS, C_GAS, 5e-6, groove_position=1.0), Gas.air(),
     101325.0),
    (('type = "wave"\nwaves = 4\ngroove_width = "30 deg"\ngroove_position = 0.5\n'
      'first_max = "10 deg"'), 'gas = "helium"\ntemperature = "80 degC"',
     BearingGeometry.wave(L_GAS, 2 * R_GAS, C_GAS, 5e-6, 4, 30 * DEG, 0.5, 10 * DEG),
     Gas.helium(353.15), 101325.0),
    ('type = "wave"\ngroove_width = "60 deg"', 'gas = "air"\nambient_pressure = "2 bar"',
     BearingGeometry.wave(L_GAS, 2 * R_GAS, C_GAS, 5e-6, 3, 60 * DEG, 1.0), Gas.air(),
     2e5),
    ('type = "plain"', 'gas_viscosity = "1.82e-5 Pa s"',
     BearingGeometry.plain(L_GAS, 2 * R_GAS, C_GAS), Gas.from_viscosity(1.82e-5), 101325.0),
    ('type = "three_lobe"\npreload = 0.3', 'gas_viscosity = "0.0182 mPa s"',
     BearingGeometry.three_lobe(L_GAS, 2 * R_GAS, C_GAS, 0.3), Gas.from_viscosity(1.82e-5),
     101325.0),
], ids=["air wave", "helium 4-wave", "wide grooves 2 bar", "plain constant", "three-lobe"])
def test_gas_bearing_film_is_the_direct_solution(bearing, lubricant, geometry, gas, pa):
    text = GAS if "wave" in bearing else edited('amplitude = "5 um"\n', "", GAS)
    d = parse_design(edited('gas = "air"', lubricant, edited('type = "wave"', bearing, text)))
    assert same_bore(d.bearing.geometry, geometry)
    assert d.bearing.fluid.viscosity == pytest.approx(gas.viscosity, rel=1e-12)
    assert d.bearing.is_gas and d.bearing.ambient_pressure == pytest.approx(pa)
    study = Study(d)
    assert d.load is None and study.equilibrium is None
    direct = gas_film(geometry, gas, ambient_pressure=pa)
    np.testing.assert_allclose(study.film.K, direct.K, rtol=1e-9)
    np.testing.assert_allclose(study.film.C, direct.C, rtol=1e-9)
    assert study.film.whirl_freq == pytest.approx(0.5 * d.speed)


def test_gas_defaults_air_at_20C_and_one_atmosphere():
    d = parse_design(GAS)
    assert d.bearing.fluid == Gas.air(293.15)
    assert d.bearing.ambient_pressure == 101325.0
    g = d.bearing.geometry
    assert [lb.waves for lb in g.lobes] == [3] and [lb.wave_phase for lb in g.lobes] == [0.0]
    assert [gr.width for gr in g.grooves] == pytest.approx([36 * DEG] * 3)
    assert d.bearing.type == "wave"


def test_gas_whirl_ratio_sets_the_whirl_frequency():
    d = parse_design(edited("whirl_ratio = 0.5", "whirl_ratio = 1.5", GAS))
    geometry = BearingGeometry.wave(L_GAS, 2 * R_GAS, C_GAS, 5e-6, groove_position=1.0)
    direct = gas_film(geometry, Gas.air(), whirl_ratio=1.5)
    film = Study(d).film
    np.testing.assert_allclose(film.K, direct.K, rtol=1e-9)
    np.testing.assert_allclose(film.C, direct.C, rtol=1e-9)
    assert film.whirl_freq == pytest.approx(1.5 * d.speed)
    assert not np.allclose(film.K, Study(parse_design(GAS)).film.K, rtol=1e-3)


def test_gas_bearing_under_a_load_is_at_its_equilibrium():
    """With operating.load the gas film is taken at the static equilibrium under it (the
    same as JournalBearing.coefficients with the load), at the whirl frequency."""
    d = parse_design(edited("whirl_ratio = 0.5", 'whirl_ratio = 0.5\nload = "1 N"', GAS))
    geometry = BearingGeometry.wave(L_GAS, 2 * R_GAS, C_GAS, 5e-6, groove_position=1.0)
    direct = gas_film(geometry, Gas.air(), load=(1.0 * math.cos(-math.pi / 2), -1.0))
    study = Study(d)
    np.testing.assert_allclose(study.film.K, direct.K, rtol=1e-7)
    np.testing.assert_allclose(study.film.C, direct.C, rtol=1e-7)
    eq = study.equilibrium
    np.testing.assert_allclose(eq.load, [0.0, -1.0], atol=1e-12)
    np.testing.assert_allclose(eq.solution.force, [0.0, 1.0], atol=1e-8)
    assert 0 < eq.eccentricity_ratio < 0.5
    # the attitude angle from the load (-y) to the line of centres, towards rotation (+)
    e = eq.eccentricity
    expected = math.atan2(e[1], e[0]) + math.pi / 2
    assert eq.attitude_angle == pytest.approx(expected)
    assert 0 < eq.attitude_angle < math.pi / 2
    data = json.loads(json.dumps(study.design_dict()))
    assert data["equilibrium"]["attitude_angle"] == pytest.approx(expected)
    assert data["load"] == 1.0


def test_gas_load_angle_without_load_is_allowed_and_unused():
    d = parse_design(edited("whirl_ratio = 0.5", 'whirl_ratio = 0.5\nload_angle = "0 deg"',
                            GAS))
    assert Study(d).equilibrium is None and d.load is None


@pytest.mark.filterwarnings("ignore::RuntimeWarning")    # the solver far from convergence
def test_gas_load_too_high_names_operating_load():
    message = solve_error(edited("whirl_ratio = 0.5", 'whirl_ratio = 0.5\nload = "1 kN"',
                                 GAS))
    assert message.startswith('operating.load: ') and '"1 kN" at 500000 rpm' in message


def test_oil_bearing_of_wave_type():
    """A wave bore with an oil: solved under its load like any other oil bearing."""
    text = edited('gas = "air"', "iso_vg = 32", edited(
        "whirl_ratio = 0.5", 'load = "1 N"', edited('"500000 rpm"', '"10000 rpm"', GAS)))
    d = parse_design(text)
    assert d.bearing.type == "wave" and not d.bearing.is_gas
    study = Study(d)
    assert study.film.whirl_freq is None and 0 < study.equilibrium.eccentricity_ratio < 1


@pytest.mark.parametrize(("old", "new", "field"), [
    ('amplitude = "5 um"\n', "", "bearing.amplitude"),
    ('amplitude = "5 um"', 'amplitude = "0 um"', "bearing.amplitude"),
    ('amplitude = "5 um"', 'amplitude = "10 um"', "bearing.amplitude"),
    ('amplitude = "5 um"', 'amplitude = "5 N"', "bearing.amplitude"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\nwaves = 0', "bearing.waves"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\nwaves = 2.5', "bearing.waves"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\nwaves = 6', "bearing.groove_width"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\ngroove_width = "61 deg"',
     "bearing.groove_width"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\ngroove_width = "-1 deg"',
     "bearing.groove_width"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\ngroove_position = 1.5',
     "bearing.groove_position"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\ngroove_position = -0.1',
     "bearing.groove_position"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\nfirst_max = "9 mm"', "bearing.first_max"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\nsupply_pressure = "1 bar"',
     "bearing.supply_pressure"),
    ('amplitude = "5 um"', 'amplitude = "5 um"\npreload = 0.2', "bearing.preload"),
    ('type = "wave"', 'type = "plain"', "bearing.amplitude"),
    ('type = "wave"', 'type = "wave"\ngrooves = 3', "bearing.grooves"),
    ('gas = "air"', 'gas = "argon"', "lubricant.gas"),
    ('gas = "air"', "gas = 1", "lubricant.gas"),
    ('gas = "air"', 'gas = "air"\ntemperature = "600 degC"', "lubricant.temperature"),
    ('gas = "air"', 'gas = "air"\nambient_pressure = "0 kPa"', "lubricant.ambient_pressure"),
    ('gas = "air"', 'gas = "air"\nambient_pressure = "1 m"', "lubricant.ambient_pressure"),
    ('gas = "air"', 'gas_viscosity = "0 Pa s"', "lubricant.gas_viscosity"),
    ('gas = "air"', 'gas_viscosity = "18 cSt"', "lubricant.gas_viscosity"),
    ('gas = "air"', 'gas_viscosity = "1.8e-5 Pa s"\ntemperature = "20 degC"',
     "lubricant.temperature"),
    ('gas = "air"', 'ambient_pressure = "1 bar"', "lubricant"),
    ('gas = "air"', 'gas = "air"\ngas_viscosity = "1.8e-5 Pa s"', "lubricant"),
    ('whirl_ratio = 0.5\n', "", "operating.whirl_ratio"),
    ('whirl_ratio = 0.5', "whirl_ratio = 0", "operating.whirl_ratio"),
    ('whirl_ratio = 0.5', 'whirl_ratio = 0.5\nload = "0 N"', "operating.load"),
    ("grid = [72, 8]", "grid = [4, 8]", "bearing.grid[0]"),
])
def test_gas_bearing_errors_name_the_field(old, new, field):
    assert error(edited(old, new, GAS)).startswith(f"{field}: ")


@pytest.mark.parametrize(("lubricant", "field", "medium", "first"), [
    ('gas = "air"\nviscosity = "27 mPa s"', "viscosity", "an oil", 'gas = "air"'),
    ('viscosity = "27 mPa s"\ngas = "air"', "gas", "a gas", 'viscosity = "27 mPa s"'),
    ('gas = "air"\niso_vg = 32', "iso_vg", "an oil", 'gas = "air"'),
    ('kinematic_viscosity = "22 cSt"\ngas_viscosity = "1.8e-5 Pa s"', "gas_viscosity",
     "a gas", 'kinematic_viscosity = "22 cSt"'),
    ('gas = "air"\nviscosity_100C = "5.4 cSt"', "viscosity_100C", "an oil", 'gas = "air"'),
])
def test_oil_and_gas_forms_may_not_be_mixed(lubricant, field, medium, first):
    other = "a gas" if medium == "an oil" else "an oil"
    assert error(edited('gas = "air"', lubricant, GAS)) == (
        f"lubricant.{field}: a key of {medium}, but {first} gives {other}; give either an "
        "oil (viscosity, iso_vg or kinematic_viscosity) or a gas (gas or gas_viscosity), "
        "not both.")


def test_oil_key_with_a_gas_and_gas_key_with_an_oil():
    assert error(edited('gas = "air"', 'gas = "air"\ndensity = "1.2 kg/m^3"', GAS)) == (
        'lubricant.density: a key of an oil, but gas = "air" gives a gas; leave density '
        "out, or give an oil instead (viscosity, iso_vg or kinematic_viscosity).")
    oil = edited("iso_vg = 32", 'iso_vg = 32\nambient_pressure = "1 bar"', OIL)
    assert error(oil) == (
        "lubricant.ambient_pressure: a key of a gas, but iso_vg = 32 gives an oil; leave "
        "ambient_pressure out, or give a gas instead (gas or gas_viscosity).")


def test_gas_error_messages():
    assert error(edited("whirl_ratio = 0.5\n", "", GAS)) == (
        "operating.whirl_ratio: required key is missing with a gas [lubricant]; expected a "
        "plain number, e.g. whirl_ratio = 0.5.")
    assert error(edited('amplitude = "5 um"', 'amplitude = "12 um"', GAS)) == (
        'bearing.amplitude: "12 um" is out of range; expected a length below the clearance '
        "c = 10 um (0 < a_w < c).")
    assert error(edited('amplitude = "5 um"', 'amplitude = "5 um"\nwaves = 6', GAS)) == (
        'bearing.groove_width: "36 deg" is too wide for 6 waves; expected at most the '
        "diverging part of a wave, 180 deg / 6 = 30 deg.")
    assert error(edited('gas = "air"', 'gas = "ar"', GAS)) == (
        'lubricant.gas: "ar" is not one of the allowed values (did you mean "air"?); '
        'expected one of "air" or "helium".')
    assert error(edited('gas = "air"', 'gas_viscosity = "1.8e-5 Pa s"\n'
                        'temperature = "20 degC"', GAS)) == (
        'lubricant.temperature: not used in the gas_viscosity form (gas_viscosity = '
        '"1.8e-5 Pa s"); the keys of the gas_viscosity form are gas_viscosity and '
        "ambient_pressure.")
    assert error(edited('gas = "air"', 'temperature = "20 degC"', GAS)) == (
        "lubricant: no viscosity given; expected an oil (viscosity, iso_vg or "
        "kinematic_viscosity) or a gas (gas or gas_viscosity).")
    assert error(edited('gas = "air"', 'gas = "air"\ngas_viscosity = "1.8e-5 Pa s"', GAS)) == (
        "lubricant: give either gas (gas form) or gas_viscosity (gas_viscosity form), not "
        "both; found gas and gas_viscosity.")


def test_oil_bearing_still_needs_a_load():
    assert error(edited('load = "2 kN"\n', "", OIL)) == (
        "operating.load: required key is missing with an oil [lubricant]; expected a "
        'force, e.g. load = "5 kN".')
    # a gas [lubricant] makes whirl_ratio required, an oil does not
    assert parse_design(OIL).whirl_ratio is None


# What reading a design may use.

def test_reading_a_design_imports_no_solver():
    """stabkit.design and stabkit.schema import only value objects: no Reynolds solver
    (stabkit.bearing, stabkit.film.incompressible), no transient, no model or analysis."""
    import ast

    allowed = {"errors", "units", "fluids", "limits", "schema", "film.geometry", "film.mesh",
               "film.coefficients", "fe", "tomlfile"}
    for name in ("design", "schema"):
        tree = ast.parse((ROOT / "stabkit" / f"{name}.py").read_text(encoding="utf-8"))
        used = {node.module for node in ast.walk(tree)
                if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module}
        assert used <= allowed, (name, used - allowed)
        assert not any(isinstance(node, ast.ImportFrom) and node.level == 1
                       and node.module is None for node in ast.walk(tree)), name
