"""Stability of the flexible rotor over speed (stabkit.flexible) and the report of the
bundled flexible rotor, on a coarse film grid: the threshold found on the python-control
model against the FE modes of the assembled matrices, the critical speed, the report's
flexible-rotor answers and its nonlinear check section."""

import json
import math

import numpy as np
import pytest

from stabkit import InputError
from stabkit.cli import main
from stabkit.design import load_design, parse_design
from stabkit.examples import bundled_example
from stabkit.flexible import flexible_stability
from stabkit.study import Study


def fast_rotor(folder=None, nonlinear=True):
    """The bundled Viana et al. rotor on a 48 x 6 film grid, with a short nonlinear check
    at 60 Hz (well damped there, so 0.3 s settle it); written to ``folder`` or parsed."""
    text = bundled_example("viana2022").read_text()
    text = text.replace("preload = 0.25", "preload = 0.25\ngrid = [48, 6]")
    text = text.replace('speeds = ["35 Hz", "60 Hz"]', 'speeds = ["60 Hz"]')
    text = text.replace('duration = "1.5 s"', 'duration = "0.3 s"\nrevolutions = 6')
    if not nonlinear:
        text = text[:text.index("[nonlinear_check]")]
    if folder is None:
        return parse_design(text)
    path = folder / "rotor.toml"
    path.write_text(text)
    return path


def stability_of(design, **options):
    """:func:`flexible_stability` of a design's flexible rotor at its speed."""
    return flexible_stability(Study(design).flexible_system, design.speed,
                              design.speed_range, **options)


@pytest.fixture(scope="module")
def stability():
    return stability_of(fast_rotor(nonlinear=False), campbell_points=6)


def test_onset_found_on_the_control_model_is_neutral_in_the_fe_modes(stability):
    """At the onset found by Brent's method on the python-control model of the rotor on its
    film blocks, the modes of the assembled M, C + Omega G, K with the films added have a
    neutral mode (damping ratio 0 to 1e-6) at the whirl frequency found, a forward whirl
    near the first bending frequency (oil whip); below it every mode is damped."""
    th = stability.threshold
    assert not th.stable_range
    modes = stability.system.at(th.speed).modes().modes
    neutral = min(modes, key=lambda m: abs(m.mode.damping_ratio))
    assert abs(neutral.mode.damping_ratio) < 1e-6
    assert neutral.mode.damped_freq == pytest.approx(th.whirl_freq, rel=1e-6)
    assert neutral.mode.whirl == "forward"
    below = stability.system.at(0.95 * th.speed).modes().modes
    assert min(m.mode.damping_ratio for m in below) > 0
    assert stability.margin == pytest.approx(th.speed / stability.design_speed - 1)


def test_control_model_and_fe_modes_agree_at_the_design_speed(stability):
    s = stability.system.at(stability.design_speed)
    a = np.sort_complex(np.linalg.eigvals(np.asarray(s.model().A)))
    b = np.sort_complex(s.modes().eigenvalues)
    np.testing.assert_allclose(a, b, rtol=1e-7, atol=1e-6 * np.abs(b).max())


def test_equilibrium_from_the_nearest_speed_is_the_one_found_cold():
    """Continuation over speed: the equilibrium at 40 Hz started from the one at 35 Hz is
    the one found from scratch, to the Newton iterations' tolerance (force residual 1e-10
    of the load): journal positions to 1e-8, the eight coefficients to 1e-6."""
    design = fast_rotor(nonlinear=False)
    w0, w1 = 2 * np.pi * 35.0, 2 * np.pi * 40.0
    system = Study(design).flexible_system
    system.at(w0).films
    warm = system.at(w1).on_films
    cold = Study(design).flexible_system.at(w1).on_films
    assert warm.start == {w0: system.at(w0).on_films.equilibrium()} and not cold.start
    a, b = warm.equilibrium(), cold.equilibrium()
    for j in a.position:
        np.testing.assert_allclose(a.position[j], b.position[j], rtol=1e-8)
        for name in ("K", "C"):
            x, y = getattr(a.films[j], name), getattr(b.films[j], name)
            np.testing.assert_allclose(x, y, atol=1e-6 * np.abs(y).max())


def test_critical_speed_is_the_first_bending_mode(stability):
    """One forward critical speed in the range once critically damped modes (the journals
    moving in their films, damping ratio near 0.9) are left out: the first bending mode,
    between 34 and 37 Hz on this grid (35.0 Hz on the default grid, docs/validation.md)."""
    crit = stability.critical_speeds / (2 * math.pi)
    assert crit.size == 1 and 34.0 < crit[0] < 37.0
    assert stability.campbell.critical_speeds().size > crit.size
    d = stability.to_dict()
    assert d["critical_speeds_rpm"] == pytest.approx([crit[0] * 60])
    assert d["design_modes"]["modes"][0]["damping_ratio"] == pytest.approx(
        stability.least_stable.mode.damping_ratio)
    json.dumps(d)
    assert stability.plot().figure is not None


def test_point_mass_design_has_no_flexible_rotor():
    with pytest.raises(InputError, match=r"^\[shaft\]"):
        Study(load_design(bundled_example("spindle"))).flexible_system


def test_report_of_the_flexible_rotor(tmp_path):
    """The report answers from the flexible rotor and has the nonlinear check: its
    numbers in the JSON, its table and figure in the page, its answer on the first
    screen."""
    out = tmp_path / "out"
    assert main(["--quiet", "report", str(fast_rotor(tmp_path)), "-o", str(out)]) == 0
    data = json.loads((out / "report.json").read_text())
    th, nl = data["threshold"], data["nonlinear_check"]
    assert th["model"].startswith("flexible rotor")
    assert th["design_modes"]["modes"][0]["damping_ratio"] < 0.02     # first bending mode
    point = nl["points"][0]
    assert point["speed_Hz"] == pytest.approx(60.0) and not point["contact"]
    assert point["agrees"] and point["periodicity"]["nonlinear"] < 0.01
    assert set(point["runs"]) == {"linear", "nonlinear"}
    page = (out / "report.html").read_text()
    assert 'id="nonlinear"' in page and 'id="fig-nonlinear"' in page
    assert "Does the linear model hold?" in page
    assert any("point-mass model" in w for w in data["warnings"])


def test_threshold_command_on_the_flexible_rotor(tmp_path, capsys):
    path = fast_rotor(tmp_path, nonlinear=False)
    assert main(["--quiet", "threshold", str(path), "-o", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "flexible rotor on the eight coefficients" in out and "critical speeds: " in out
    assert (tmp_path / "campbell.png").stat().st_size > 1000
    assert (tmp_path / "root_locus.png").stat().st_size > 1000


def test_modes_command_lists_the_flexible_rotors_modes(capsys):
    path = bundled_example("viana2022")
    assert main(["--quiet", "modes", str(path)]) == 0
    out = capsys.readouterr().out
    assert "the flexible rotor on the eight coefficients of each bearing" in out
    assert len([line for line in out.splitlines() if line.rstrip().endswith("ward")]) == 8


def test_flexible_rotor_on_squeeze_film_supports(tmp_path):
    """The bundled rotor with each bearing in a 100 g bush on a 1 N/um, 2000 N s/m support:
    the design's transient model carries the bushes, its modes equal the eigenvalues of the
    python-control model of rotor, film, bush and support blocks, and the report runs on
    it: the support more than doubles the damping of the first bending mode, and at 60 Hz
    the linear and nonlinear models agree."""
    text = fast_rotor(tmp_path).read_text().replace(
        "[nonlinear_check]", '[bush]\nmass = "100 g"\n\n[support]\nstiffness = "1 N/um"\n'
        'damping = "2000 N s/m"\n\n[nonlinear_check]')
    path = tmp_path / "bush.toml"
    path.write_text(text)
    design = load_design(path)
    study = Study(design)
    model = study.transient_model(design.speed, grid=(48, 6))
    assert set(model.bushes) == {2, 16} and model.bushes[2][0] == pytest.approx(0.1)
    s = study.flexible_system.at(design.speed)
    a = np.sort_complex(np.linalg.eigvals(np.asarray(s.model().A)))
    b = np.sort_complex(s.modes().eigenvalues)
    np.testing.assert_allclose(a, b, rtol=1e-7, atol=1e-6 * np.abs(b).max())
    out = tmp_path / "out"
    # exit 1: the point-mass rule C_e = c_e / c_ii > 2 fails against the oil film's c_ii
    assert main(["--quiet", "report", str(path), "-o", str(out)]) == 1
    data = json.loads((out / "report.json").read_text())
    failed = [r["rule"] for r in data["check"]["rules"] if r["status"] == "fail"]
    assert failed == ["support_damping_ratio"]
    rigid = stability_of(fast_rotor(nonlinear=False), campbell_points=3)
    zeta = data["threshold"]["design_modes"]["modes"][0]["damping_ratio"]
    assert zeta > 2 * rigid.least_stable.mode.damping_ratio     # the support damps it
    assert data["nonlinear_check"]["points"][0]["agrees"]
