"""The HTML/JSON report: sections and figures in headless Chromium, no network requests,
the JSON against the design's own analysis, atomic writing."""

import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from stabkit.cli import main
from stabkit.design import load_design
from stabkit.examples import bundled_example
from stabkit.models import RotorBearingSystem
from stabkit.stability import modal_analysis
from stabkit.study import Study

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SECTIONS = ["verdict", "design", "film", "threshold", "map", "rules", "recommendation",
            "assumptions", "references", "versions"]
FIGURES = ["fig-film", "fig-campbell", "fig-root_locus", "fig-map"]


def fast_spindle(folder: Path) -> Path:
    """The bundled spindle on a coarse grid and a narrow speed range (a quick report)."""
    text = bundled_example("spindle").read_text()
    text = text.replace('groove_width = "36 deg"', 'groove_width = "36 deg"\ngrid = [48, 6]')
    text = text.replace('whirl_ratio = 0.5',
                        'whirl_ratio = 0.5\nspeed_range = ["100000 rpm", "800000 rpm"]')
    path = folder / "spindle.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    folder = tmp_path_factory.mktemp("report")
    design = fast_spindle(folder)
    out = folder / "out"
    assert main(["--quiet", "report", str(design), "-o", str(out)]) == 0
    return design, out


def test_files_are_written_and_nothing_else(report):
    _, out = report
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "report.json"]


def test_json_against_the_designs_own_analysis(report):
    design_path, out = report
    data = json.loads((out / "report.json").read_text())
    design = load_design(design_path)
    study = Study(design)
    system = RotorBearingSystem(design.mass_per_bearing, study.film, design.bush_mass,
                                design.support_stiffness, design.support_damping)
    zeta = modal_analysis(system.model()).least_stable.damping_ratio
    assert data["check"]["zeta_constant_coefficients"] == pytest.approx(zeta, rel=1e-10)
    speed = study.speed_system
    w = design.speed
    frequency = modal_analysis(speed.at(w).model()).least_stable
    th = data["threshold"]
    assert th["design_modes"]["modes"][0]["damping_ratio"] == pytest.approx(
        frequency.damping_ratio, rel=1e-8)
    # one governing number: the film solved over frequency, in the check as in the threshold
    assert data["check"]["zeta_design"] == pytest.approx(frequency.damping_ratio, rel=1e-8)
    stability = next(r for r in data["check"]["rules"] if r["rule"] == "stability")
    assert stability["value"] == data["check"]["zeta_design"]
    assert "solved over frequency" in data["check"]["zeta_model"]
    assert th["design_speed_rpm"] == pytest.approx(500000)
    rec = data["recommendation"]
    assert rec["status"] == "ok" and rec["certified"] <= rec["zeta"]
    better = system.with_support(rec["k_e"], rec["c_e"]).model().poles()
    assert rec["zeta"] == pytest.approx(float(np.min(-better.real / abs(better))), abs=1e-6)
    assert data["versions"]["control"] and data["references"]



def test_which_support_is_best_labels_the_designs_pair(report):
    """Issue 14: the report line "the design has 0.0844, 5.88" named no quantity."""
    _, out = report
    data = json.loads((out / "report.json").read_text())
    g = data["check"]["groups"]
    details = data["recommendation"]["details"]
    assert details.endswith(f"the design has K_e = {g['K_e']:.3g}, C_e = {g['C_e']:.3g}.")
    assert "Which support is best?" in (out / "report.html").read_text()

@pytest.mark.skipif(CHROMIUM is None and not os.environ.get("STABKIT_REQUIRE_BROWSER"),
                    reason="needs chromium (installed by .ci/run, which requires it)")
def test_page_in_headless_chromium_without_network(report):
    from playwright.sync_api import sync_playwright

    assert CHROMIUM is not None, "chromium is not installed"
    _, out = report
    requests = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=[
            "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--no-first-run"])
        page = browser.new_page(viewport={"width": 1200, "height": 900})
        page.on("request", lambda r: requests.append(r.url))
        page.goto((out / "report.html").as_uri())
        page.wait_for_load_state("load")
        ids = page.eval_on_selector_all("section[id]", "els => els.map(e => e.id)")
        figures = page.eval_on_selector_all(
            "figure img", "els => els.map(e => [e.parentElement.id, e.naturalWidth])")
        verdict = page.inner_text("#verdict")
        first_screen = page.eval_on_selector("#verdict",
                                             "e => e.getBoundingClientRect().bottom")
        browser.close()
    assert ids == SECTIONS
    assert [f for f, _ in figures] == FIGURES and all(width > 100 for _, width in figures)
    for question in ("Is it stable?", "How far from the threshold?", "Which support is best?"):
        assert question in verdict
    assert first_screen < 900                          # answered on the first screen
    assert [u for u in requests if not u.startswith("file://")] == []


def test_invalid_design_writes_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["report", str(bundled_example("invalid")), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()


def test_failure_while_writing_leaves_no_partial_report(tmp_path, monkeypatch):
    from stabkit import report as rp

    design = load_design(bundled_example("spindle_film_given"))
    rep = rp.build_report(Study(design).run())
    monkeypatch.setattr(rp.Report, "to_json", lambda self: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        rp.write_report(rep, tmp_path)
    assert list(tmp_path.iterdir()) == []
