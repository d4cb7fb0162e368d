"""The stabkit command on the bundled designs."""

import json
import math
import re
import subprocess
import sys

import pytest

from stabkit.cli import main
from stabkit.examples import bundled_example


def test_check_passes_on_bundled_spindle(capsys):
    assert main(["check"]) == 0
    out = capsys.readouterr().out
    assert "result: pass" in out and "stability" in out


def test_check_passes_on_the_spindle_with_its_film_given(capsys):
    assert main(["check", str(bundled_example("spindle_film_given"))]) == 0
    out = capsys.readouterr().out
    assert "result: pass" in out and "film given" in out


def test_check_fails_on_rule_violation(capsys):
    assert main(["check", str(bundled_example("rule_violation"))]) == 1
    assert "FAIL" in capsys.readouterr().out


def test_check_invalid_design_one_line(capsys):
    assert main(["check", str(bundled_example("invalid"))]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "rotor.mass" in err


def test_check_json(capsys):
    assert main(["check", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["passed"] and d["zeta_design"] > 0
    assert {r["rule"] for r in d["rules"]} >= {"bush_mass_ratio", "stability"}


def test_map_writes_image(tmp_path, capsys):
    out = tmp_path / "map.png"
    assert main(["map", "-o", str(out)]) == 0
    assert out.stat().st_size > 10_000
    assert "optimum" in capsys.readouterr().out
    assert list(tmp_path.iterdir()) == [out]          # no temporary files left


def test_map_bad_output_is_input_error(tmp_path, capsys):
    assert main(["map", "-o", str(tmp_path / "nowhere" / "map.png")]) == 2
    assert main(["map", "-o", str(tmp_path / "map.txt")]) == 2


def test_modes(capsys):
    assert main(["modes"]) == 0
    out = capsys.readouterr().out
    assert "rigid mount" in out and "forward" in out


@pytest.mark.parametrize("argv", [["check", "missing.toml"], ["nonsense"], []])
def test_user_mistakes_exit_2_without_traceback(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_console_script_exit_status():
    # the exit statuses 0 and 1 are checked through main() above; this runs the module
    # as a program once, for the status it hands to the shell
    bad = subprocess.run([sys.executable, "-m", "stabkit.cli", "check",
                          str(bundled_example("invalid"))], capture_output=True, text=True)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1


# Designs whose film is solved from [bearing].

BEARING_LINE = re.compile(r"^bearing: (?P<kind>[a-z-]+), eps = (?P<eps>[0-9.]+), "
                          r"attitude (?P<att>-?[0-9.]+) deg$", re.MULTILINE)


@pytest.mark.parametrize(("example", "kind"), [("oil_two_axial_groove", "two-axial-groove"),
                                               ("lobed_elliptical", "elliptical")])
def test_check_and_modes_print_the_bearing_equilibrium(example, kind, capsys):
    path = str(bundled_example(example))
    assert main(["check", path]) == 0       # both pass every rule on a rigid mount
    out = capsys.readouterr().out
    assert "result: pass" in out
    match = BEARING_LINE.search(out)
    assert match and match["kind"] == kind
    assert main(["modes", "--json", path]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["supported"] is None and d["rigid"]["modes"]
    eq = d["bearing"]["equilibrium"]
    assert d["bearing"]["bearing"]["type"] == kind.replace("-", "_")
    assert float(match["eps"]) == pytest.approx(eq["eccentricity_ratio"], abs=5e-4)
    assert float(match["att"]) == pytest.approx(math.degrees(eq["attitude_angle"]), abs=0.05)


def test_modes_text_of_a_solved_bearing(capsys):
    assert main(["modes", str(bundled_example("lobed_elliptical"))]) == 0
    out = capsys.readouterr().out
    assert BEARING_LINE.search(out)["kind"] == "elliptical"
    assert "rigid mount" in out and "forward" in out


def test_load_the_bearing_cannot_carry_exits_2(tmp_path, capsys):
    text = bundled_example("lobed_elliptical").read_text(encoding="utf-8")
    bad = tmp_path / "overloaded.toml"
    bad.write_text(text.replace('load = "150 N"', 'load = "150 kN"'), encoding="utf-8")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "operating.load" in err and "eps" in err


def test_gas_bearing_under_a_load_prints_its_equilibrium(tmp_path, capsys):
    """The bundled spindle (a centred wave bearing in air) under the rotor weight: check
    and modes print the equilibrium of the gas film, as for an oil bearing."""
    text = bundled_example("spindle").read_text(encoding="utf-8")
    loaded = tmp_path / "loaded.toml"
    loaded.write_text(text.replace("whirl_ratio = 0.5", 'whirl_ratio = 0.5\nload = "32.7 mN"'),
                      encoding="utf-8")
    assert main(["check", str(loaded)]) == 0
    out = capsys.readouterr().out
    assert "result: pass" in out
    match = BEARING_LINE.search(out)
    assert match and match["kind"] == "wave" and float(match["eps"]) < 0.01
    assert main(["modes", "--json", str(loaded)]) == 0
    d = json.loads(capsys.readouterr().out)
    eq = d["bearing"]["equilibrium"]
    assert d["bearing"]["bearing"]["lubricant"]["name"] == "air"
    assert float(match["eps"]) == pytest.approx(eq["eccentricity_ratio"], abs=5e-4)
    assert float(match["att"]) == pytest.approx(math.degrees(eq["attitude_angle"]), abs=0.05)


def test_gas_bearing_without_whirl_ratio_exits_2(tmp_path, capsys):
    text = bundled_example("spindle").read_text(encoding="utf-8")
    bad = tmp_path / "no_whirl.toml"
    bad.write_text(text.replace("whirl_ratio = 0.5\n", ""), encoding="utf-8")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "operating.whirl_ratio" in err


def _fast_spindle(tmp_path, **replace):
    """The bundled spindle on a coarse grid with a narrow speed range (a quick threshold)."""
    text = bundled_example("spindle").read_text()
    text = text.replace('groove_width = "36 deg"', 'groove_width = "36 deg"\ngrid = [48, 6]')
    text = text.replace('whirl_ratio = 0.5',
                        'whirl_ratio = 0.5\nspeed_range = ["20000 rpm", "600000 rpm"]')
    for old, new in replace.items():
        text = text.replace(old, new)
    path = tmp_path / "spindle.toml"
    path.write_text(text)
    return path


def test_threshold_prints_onset_and_writes_figures(tmp_path, capsys):
    # table 3 row: k_e = 0.14 N/um without oil whirls (at 120 540 rpm in the test)
    design = _fast_spindle(tmp_path, **{'"0.04 N/um"': '"0.14 N/um"',
                                        '"17 N s/m"': '"0 N s/m"'})
    out = tmp_path / "figs"
    out.mkdir()
    assert main(["threshold", str(design), "-o", str(out)]) == 1     # unstable at 500 krpm
    text = capsys.readouterr().out
    onset = re.search(r"onset speed: ([\d,]+) rpm", text)
    assert onset and 50000 < int(onset.group(1).replace(",", "")) < 200000
    assert "whirl frequency:" in text and "critical mode: forward whirl" in text
    assert "BELOW the design speed" in text
    assert sorted(p.name for p in out.iterdir()) == ["campbell.png", "root_locus.png"]


def test_threshold_json_stable_design(tmp_path, capsys):
    design = _fast_spindle(tmp_path)
    assert main(["threshold", str(design), "-o", str(tmp_path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["onset_speed_rpm"] is None and d["margin_is_lower_bound"]
    assert d["margin"] == pytest.approx(600000 / 500000 - 1)
    assert d["stable_at_design_speed"]


def test_threshold_needs_a_bearing(tmp_path, capsys):
    assert main(["threshold", str(bundled_example("spindle_film_given")),
                 "-o", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "needs a [bearing]" in err
    assert main(["threshold", "-o", str(tmp_path / "missing")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_check_junit_for_ci(capsys):
    from xml.etree import ElementTree as ET

    assert main(["check", str(bundled_example("rule_violation")), "--format", "junit"]) == 1
    root = ET.fromstring(capsys.readouterr().out)
    suite = root.find("testsuite")
    cases = {c.get("name"): c for c in suite.iter("testcase")}
    failed = sorted(n for n, c in cases.items() if c.find("failure") is not None)
    assert int(suite.get("failures")) == len(failed) > 0
    assert main(["check", str(bundled_example("rule_violation")), "--json"]) == 1
    rules = json.loads(capsys.readouterr().out)["rules"]
    assert failed == sorted(r["rule"] for r in rules if r["status"] == "fail")
    assert main(["--quiet", "check", "--format", "junit"]) == 0
    suite = ET.fromstring(capsys.readouterr().out).find("testsuite")
    assert suite.get("failures") == "0"
    assert "advice:" in suite.find("testcase[@name='bush_mass_ratio']/system-out").text


def test_rule_limits_of_a_company_standard(tmp_path, capsys):
    """[rules] limits: a standard asking for a damping ratio above 0.5 fails the bundled
    spindle (0.3537 at its design point), one asking for 0.3 passes it."""
    base = bundled_example("spindle_film_given").read_text()
    strict = tmp_path / "strict.toml"
    strict.write_text(base + "damping_ratio_min = 0.5\nsupport_damping_ratio_range = [1, 30]\n")
    assert main(["check", str(strict), "--json"]) == 1
    rules = {r["rule"]: r for r in json.loads(capsys.readouterr().out)["rules"]}
    assert rules["stability"]["status"] == "fail" and rules["stability"]["limit"] == "> 0.5"
    assert rules["support_damping_ratio"]["limit"] == "> 1 and < 30"
    loose = tmp_path / "loose.toml"
    loose.write_text(base + "damping_ratio_min = 0.3\n")
    assert main(["check", str(loose)]) == 0
    capsys.readouterr()
    bad = tmp_path / "bad.toml"
    bad.write_text(base + "support_stiffness_ratio_advice = 0.8\n")
    assert main(["check", str(bad)]) == 2
    assert "support_stiffness_ratio_advice" in capsys.readouterr().err


def test_optimize_nominal_and_robust(tmp_path, capsys):
    path = tmp_path / "path.png"
    assert main(["optimize", str(bundled_example("spindle_film_given")), "-o", str(path),
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "ok" and d["certified"][0] <= d["damping"][0]
    assert path.exists()
    # the optimum beats the design's own support (least-stable damping 0.3537)
    assert d["damping"][0] > 0.3537
    design = _fast_spindle(tmp_path)
    assert main(["optimize", str(design), "--robust", "--within-rules"]) == 0
    text = capsys.readouterr().out
    assert text.count("certified >=") == 5 and "convex hull" in text
    assert "with the film solved over frequency" in text
    assert main(["optimize", str(bundled_example("spindle_film_given")), "--robust"]) == 2
    assert "needs a [bearing]" in capsys.readouterr().err
