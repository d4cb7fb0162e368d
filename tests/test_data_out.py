"""Data out: strict JSON from every command and the report, user text that cannot break
JUnit XML, a terminal or a figure title, and output files replaced as a whole."""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pytest

from stabkit import files
from stabkit.cli import main
from stabkit.examples import bundled_example
from stabkit.study import Study

ROOT = Path(__file__).resolve().parents[1]
OIL = str(bundled_example("oil_two_axial_groove"))


def _not_a_number(name):
    raise ValueError(f"non-strict JSON constant {name}")


def strict_loads(text: str):
    """JSON as a strict parser reads it: NaN, Infinity and -Infinity are errors."""
    return json.loads(text, parse_constant=_not_a_number)


def _named(tmp_path, name: str) -> Path:
    """The spindle with its film given, under the TOML string ``name`` (escapes allowed)."""
    text = bundled_example("spindle_film_given").read_text()
    old = next(line for line in text.splitlines() if line.startswith("name = "))
    path = tmp_path / "named.toml"
    path.write_text(text.replace(old, f'name = "{name}"'))
    return path


def test_overdamped_modes_are_strict_json_in_check_modes_and_threshold(tmp_path, capsys):
    """The bundled oil rotor has real (non-oscillating) modes: their infinite log
    decrement was printed as Infinity by check, modes and threshold."""
    assert main(["--quiet", "check", "--format", "json", OIL]) == 0
    modes = strict_loads(capsys.readouterr().out)["modes"]["modes"]
    real = [m for m in modes if m["damped_freq"] == 0]
    assert real and all(m["log_decrement"] is None and m["overdamped"] for m in real)
    assert all(not m["overdamped"] for m in modes if m["damped_freq"] > 0)
    assert main(["--quiet", "modes", "--json", OIL]) == 0
    out = strict_loads(capsys.readouterr().out)
    assert any(m["overdamped"] for m in out["rigid"]["modes"])
    assert main(["--quiet", "threshold", "--json", "-o", str(tmp_path), OIL]) == 0
    out = strict_loads(capsys.readouterr().out)
    assert any(m["overdamped"] and m["log_decrement"] is None
               for m in out["design_modes"]["modes"])
    assert {u["path"] for u in out["unknown"]} >= {
        f"/design_modes/modes[{i}]/log_decrement"
        for i, m in enumerate(out["design_modes"]["modes"]) if m["overdamped"]}


def test_stalled_optimizer_is_strict_json(monkeypatch, capsys):
    """A support design without a verified certificate has certified NaN: printed as
    [NaN] by optimize --json."""
    optimize = Study.optimize

    def stalled(self, **options):
        best = optimize(self, **options)
        return dataclasses.replace(best, status="stalled", certified=np.array([np.nan]),
                                   message="a certificate could not be verified at any "
                                   "back-off.")

    monkeypatch.setattr(Study, "optimize", stalled)
    assert main(["--quiet", "optimize", "--json",
                 str(bundled_example("spindle_film_given"))]) == 1
    out = strict_loads(capsys.readouterr().out)
    assert out["certified"] == [None] and out["status"] == "stalled"
    assert out["unknown"] == [{"path": "/certified[0]",
                               "reason": "not a finite number (nan)"}]


def test_report_json_states_its_nulls(tmp_path, capsys):
    """report.json turned the infinite log decrements into null without a word."""
    assert main(["--quiet", "report", OIL, "-o", str(tmp_path / "r")]) == 0
    data = strict_loads((tmp_path / "r" / "report.json").read_text())
    modes = data["check"]["modes"]["modes"]
    nulls = [f"/check/modes/modes[{i}]/log_decrement" for i, m in enumerate(modes)
             if m["log_decrement"] is None]
    assert nulls and all(m["overdamped"] for m in modes if m["log_decrement"] is None)
    assert set(nulls) <= {u["path"] for u in data["unknown"]}
    campbell = data["threshold"]["campbell"]
    assert all(d is not None or o for row_d, row_o in zip(campbell["log_decrements"],
                                                          campbell["overdamped"])
               for d, o in zip(row_d, row_o))


def test_junit_and_text_with_control_characters_in_the_name(tmp_path, capsys):
    """A control character in design.name made the JUnit XML ill-formed, and the text
    output printed terminal escapes raw."""
    design = _named(tmp_path, r"spindle \u001b[31mred\u001b[0m bell\u0007 nul\u0000")
    assert main(["--quiet", "check", "--format", "junit", str(design)]) == 0
    suite = ET.fromstring(capsys.readouterr().out).find("testsuite")
    assert "spindle red bell\\x07 nul\\x00" in suite.get("name")
    assert main(["--quiet", "check", str(design)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out and "\x00" not in out
    assert "design: spindle red bell\\x07 nul\\x00" in out


def test_dollar_in_the_design_name_does_not_crash_the_map(tmp_path, capsys):
    """A '$' in design.name went to the figure title as mathtext: ParseSyntaxException."""
    design = _named(tmp_path, "spindle $x_{$")
    out = tmp_path / "x.png"
    assert main(["--quiet", "map", "-o", str(out), str(design)]) == 0
    assert out.stat().st_size > 10_000



def test_dollar_in_the_design_name_does_not_crash_threshold_or_optimize(tmp_path, capsys):
    """The same mathtext ParseSyntaxException in the titles of threshold's Campbell
    diagram and root locus and of optimize's map."""
    design = _named(tmp_path, "spindle $x_{$")
    assert main(["--quiet", "optimize", "-o", str(tmp_path / "opt.png"), str(design)]) == 0
    assert (tmp_path / "opt.png").stat().st_size > 10_000
    oil = tmp_path / "oil.toml"
    text = bundled_example("oil_two_axial_groove").read_text()
    old = next(line for line in text.splitlines() if line.startswith("name = "))
    oil.write_text(text.replace(old, 'name = "rotor $x_{$"'))
    assert main(["--quiet", "threshold", "-o", str(tmp_path), str(oil)]) == 0
    assert "design: rotor $x_{$" in capsys.readouterr().out
    for name in ("campbell.png", "root_locus.png"):
        assert (tmp_path / name).stat().st_size > 10_000

def _old_pair(folder: Path) -> dict:
    contents = {"report.html": "old html", "report.json": "old json", "notes.txt": "mine"}
    for name, text in contents.items():
        (folder / name).write_text(text)
    return contents


def test_report_pair_is_replaced_together_or_not_at_all(tmp_path, monkeypatch):
    """The pair was renamed file by file: a failure between the renames left a new
    report.html beside the old report.json."""
    old = _old_pair(tmp_path)
    replace, calls = os.replace, []

    def fails_second(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError("disk gone")
        replace(src, dst)

    monkeypatch.setattr(os, "replace", fails_second)
    with pytest.raises(OSError, match="disk gone"), \
            files.replacing(tmp_path / "report.html", tmp_path / "report.json") as temps:
        for tmp, text in zip(temps, ("new html", "new json")):
            Path(tmp).write_text(text)
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == old
    monkeypatch.setattr(os, "replace", replace)
    with files.replacing(tmp_path / "report.html", tmp_path / "report.json") as temps:
        for tmp, text in zip(temps, ("new html", "new json")):
            Path(tmp).write_text(text)
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == {
        **old, "report.html": "new html", "report.json": "new json"}


def test_sigterm_while_writing_leaves_no_temporary_files(tmp_path):
    """SIGTERM killed the process in the middle of writing: the .report.* temporary files
    stayed in the folder."""
    old = _old_pair(tmp_path)
    script = textwrap.dedent(f"""
        import sys, time
        from pathlib import Path
        from stabkit.files import replacing
        folder = Path({str(tmp_path)!r})
        with replacing(folder / "report.html", folder / "report.json") as (html, js):
            Path(html).write_text("new html, half")
            print("writing", flush=True)
            time.sleep(60)
    """)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                            text=True, env=env)
    assert proc.stdout.readline() == "writing\n"
    proc.send_signal(signal.SIGTERM)
    status = proc.wait(timeout=30)
    proc.stdout.close()
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == old
    assert status == 128 + signal.SIGTERM


def test_sigterm_between_the_renames_waits_for_the_pair(tmp_path):
    """SIGTERM arriving between the two renames killed the process with a new
    report.html beside the old report.json."""
    old = _old_pair(tmp_path)
    script = textwrap.dedent(f"""
        import os, signal
        from pathlib import Path
        from stabkit.files import replacing
        folder = Path({str(tmp_path)!r})
        replace = os.replace

        def terminated_after(src, dst):
            replace(src, dst)
            os.kill(os.getpid(), signal.SIGTERM)

        os.replace = terminated_after
        with replacing(folder / "report.html", folder / "report.json") as temps:
            for tmp, text in zip(temps, ("new html", "new json")):
                Path(tmp).write_text(text)
    """)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    status = subprocess.run([sys.executable, "-c", script], env=env, timeout=60).returncode
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == {
        **old, "report.html": "new html", "report.json": "new json"}
    assert status == 128 + signal.SIGTERM
