"""The stabkit command at its edges: exit statuses, one-line messages, output paths checked
before the work, closed pipes, Ctrl-C, an ASCII terminal, and design files as people have
them (a byte-order mark, an empty argument, a newline in a path)."""

import io
import re
import os
import subprocess
import sys

import pytest

from stabkit.cli import main
from stabkit.design import load_design
from stabkit.errors import ConvergenceError, JournalContact
from stabkit.examples import bundled_example
from stabkit.study import Study

FILM_GIVEN = bundled_example("spindle_film_given")


def _one_line(err: str) -> str:
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def _not_reached(*args, **kwargs):
    pytest.fail("the computation started before the output path was checked")


@pytest.fixture
def no_computation(monkeypatch):
    """Every analysis that writes a file fails the test when it is reached."""
    for method in ("run", "threshold", "map", "optimize"):
        monkeypatch.setattr(Study, method, _not_reached)


# Output paths are checked before anything is computed.

@pytest.mark.parametrize("command", ["report", "threshold"])
def test_output_folder_naming_a_file_is_refused_at_once(command, tmp_path, no_computation,
                                                        capsys):
    # report computed everything, then raised FileExistsError
    existing = tmp_path / "report"
    existing.write_text("not a folder")
    assert main([command, "-o", str(existing)]) == 2
    err = _one_line(capsys.readouterr().err)
    assert 'option -o "' in err and "is a file" in err
    assert existing.read_text() == "not a folder"


@pytest.mark.parametrize("command", ["map", "optimize"])
def test_output_image_naming_a_folder_is_refused_at_once(command, tmp_path, no_computation,
                                                         capsys):
    # map computed the map, then failed to rename its image onto the folder
    folder = tmp_path / "map.png"
    folder.mkdir()
    assert main([command, str(FILM_GIVEN), "-o", str(folder)]) == 2
    err = _one_line(capsys.readouterr().err)
    assert 'option -o "' in err and "is a folder" in err


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0,
                    reason="the superuser may write into any folder")
def test_output_folder_not_writable_is_refused_at_once(tmp_path, no_computation, capsys):
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    try:
        assert main(["report", "-o", str(locked / "report")]) == 2
    finally:
        locked.chmod(0o700)
    err = _one_line(capsys.readouterr().err)
    assert 'option -o "' in err and "not writable" in err


# Exit statuses 3 (the solver could not answer), 4 (internal error), 130 (Ctrl-C).

@pytest.mark.parametrize("exc", [
    ConvergenceError("the equilibrium search did not converge", residual=1e-3, iterations=50),
    JournalContact(time=0.01, node=3, film_thickness=1e-7, limit=2e-7),
    MemoryError("Unable to allocate 21.6 GiB for an array with shape (1000, 1000, 2900)"),
], ids=["convergence", "contact", "memory"])
def test_a_solver_that_cannot_answer_exits_3_in_one_line(exc, monkeypatch, capsys):
    # a ConvergenceError in threshold or report ended in a traceback with status 1
    def fail(self):
        raise exc

    monkeypatch.setattr(Study, "check", fail)
    assert main(["check", str(FILM_GIVEN)]) == 3
    err = _one_line(capsys.readouterr().err)
    assert err.startswith("stabkit: the solver could not answer: ")
    if isinstance(exc, ConvergenceError):
        assert "residual 0.001 after 50 iterations" in err
    assert str(exc).split(":")[0] in err


def test_an_internal_error_exits_4_with_please_report(monkeypatch, capsys):
    def fail(self):
        raise RuntimeError("an unexpected state")

    monkeypatch.setattr(Study, "check", fail)
    assert main(["check", str(FILM_GIVEN)]) == 4
    err = _one_line(capsys.readouterr().err)
    name = load_design(FILM_GIVEN).name
    assert err == (f'stabkit: internal error in check on design "{name}": RuntimeError: an '
                   f"unexpected state; please report it (run with --debug for the "
                   f"traceback)\n")


def test_debug_lets_the_exception_propagate(monkeypatch):
    def fail(self):
        raise RuntimeError("an unexpected state")

    monkeypatch.setattr(Study, "check", fail)
    with pytest.raises(RuntimeError, match="an unexpected state"):
        main(["--debug", "check", str(FILM_GIVEN)])


def test_ctrl_c_prints_interrupted_and_exits_130(monkeypatch, capsys):
    def interrupt(self):
        raise KeyboardInterrupt

    monkeypatch.setattr(Study, "check", interrupt)
    try:
        status = main(["check", str(FILM_GIVEN)])
    except KeyboardInterrupt:
        pytest.fail("KeyboardInterrupt propagated (a traceback in the shell)")
    assert status == 130
    assert capsys.readouterr().err == "stabkit: interrupted\n"


def test_ctrl_c_while_the_numerical_modules_load_prints_interrupted():
    """Was: a KeyboardInterrupt traceback when Ctrl-C came during the two seconds that
    ``import stabkit`` took; the command now parses its arguments and then imports the
    numerical modules inside its own error handling."""
    import signal
    import time

    code = ("import sys, time; sys.argv = ['stabkit', 'check', sys.argv[1]]; "
            "print('started', flush=True); time.sleep(0.5); "
            "from stabkit.cli import main; sys.exit(main())")
    proc = subprocess.Popen([sys.executable, "-c", code, str(FILM_GIVEN)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout.readline() == "started\n"
    time.sleep(0.6)                    # past the sleep: importing the numerical modules
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert "Traceback" not in err
    if proc.returncode != 130:        # a machine fast enough to finish first
        assert proc.returncode == 0 and "result: pass" in out
        pytest.skip("the command had finished before the interrupt")
    assert err == "stabkit: interrupted\n"


def test_the_package_imports_no_numerical_module_until_asked():
    code = ("import sys, stabkit, stabkit.cli; "
            "print(sorted(m for m in ('numpy', 'scipy', 'control', 'matplotlib') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out == "[]\n"


def test_help_lists_the_exit_statuses(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--help"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert "exit status:" in out and "--debug" in out
    for status in ("0", "1", "2", "3", "4", "130"):
        assert f"\n  {status} " in out


# The terminal: a closed pipe and an ASCII stdout.

def test_closed_pipe_is_silent():
    # stabkit check | head -1 printed a BrokenPipeError traceback
    child = subprocess.Popen([sys.executable, "-m", "stabkit.cli", "--quiet", "check",
                              str(FILM_GIVEN)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
    child.stdout.close()                # the reader has gone before the first line
    err = child.stderr.read().decode()
    child.stderr.close()
    assert child.wait(timeout=120) == 0
    assert err == ""


def test_ascii_stdout_gets_escaped_text(tmp_path, monkeypatch):
    # "µ" on an ASCII stdout raised UnicodeEncodeError
    text = FILM_GIVEN.read_text(encoding="utf-8")
    design = tmp_path / "micro.toml"
    design.write_text(text.replace('name = "', 'name = "10 µm clearance: ', 1), encoding="utf-8")
    stdout = io.TextIOWrapper(io.BytesIO(), encoding="ascii")
    monkeypatch.setattr(sys, "stdout", stdout)
    assert main(["check", str(design)]) == 0
    assert b"design: 10 \\xb5m clearance: " in stdout.buffer.getvalue()


# Design files as people have them.

def test_utf8_file_with_a_byte_order_mark_is_read(tmp_path, capsys):
    # Notepad's UTF-8 with BOM was "invalid TOML"
    bom = tmp_path / "notepad.toml"
    bom.write_text(FILM_GIVEN.read_text(encoding="utf-8"), encoding="utf-8-sig")
    assert bom.read_bytes().startswith(b"\xef\xbb\xbf")
    assert main(["check", str(bom)]) == 0
    assert "result: pass" in capsys.readouterr().out


def test_an_empty_design_argument_is_invalid_input(no_computation, capsys):
    # stabkit check "$DESIGN" with DESIGN unset checked the bundled example: pass, exit 0
    assert main(["check", ""]) == 2
    err = _one_line(capsys.readouterr().err)
    assert "design file: an empty path was given" in err


def test_a_path_with_a_newline_is_a_path(tmp_path, capsys):
    # a str holding a newline was parsed as TOML text
    odd = tmp_path / "two\nlines.toml"
    odd.write_text(FILM_GIVEN.read_text(encoding="utf-8"), encoding="utf-8")
    assert load_design(str(odd)).source == str(odd)
    assert main(["check", str(odd)]) == 0
    capsys.readouterr()
    assert main(["check", str(tmp_path / "no\nsuch.toml")]) == 2
    err = _one_line(capsys.readouterr().err)
    assert "not found" in err and "no\\nsuch.toml" in err


def test_threshold_refuses_a_load_the_film_cannot_carry_as_check_does(tmp_path, capsys):
    # check said "operating.load: ... no static equilibrium" (exit 2), threshold ended in a
    # ConvergenceError traceback
    text = bundled_example("lobed_elliptical").read_text(encoding="utf-8")
    for old, new in [('type = "elliptical"', 'type = "offset_halves"'),
                     ("preload = 0.25", "preload = 0.99"), ('"3.547 kg"', '"1000 kg"'),
                     ('load = "150 N"', 'load = "2500 N"')]:
        text = text.replace(old, new)
    design = tmp_path / "overloaded.toml"
    design.write_text(text, encoding="utf-8")
    assert main(["check", str(design)]) == 2
    from_check = _one_line(capsys.readouterr().err)
    assert main(["threshold", str(design), "-o", str(tmp_path)]) == 2
    from_threshold = _one_line(capsys.readouterr().err)
    assert "operating.load: the bearing finds no static equilibrium" in from_threshold
    assert from_threshold.split(" (residual")[0] == from_check.split(" (residual")[0]


def test_a_crashing_input_ends_in_one_line_and_a_documented_status(tmp_path, capsys):
    # a support damping of 1e308 N s/m ended in a LinAlgError traceback with status 1, the
    # status of a failing rule
    design = tmp_path / "huge.toml"
    design.write_text(FILM_GIVEN.read_text(encoding="utf-8").replace(
        '"17 N s/m"', '"1e308 N s/m"'), encoding="utf-8")
    status = main(["check", str(design)])
    err = capsys.readouterr().err
    assert status in (2, 3, 4) and "Traceback" not in err
    assert err.splitlines()[-1].startswith("stabkit: ")


def test_physics_caveats_are_one_note_line_and_no_python_warning(tmp_path, capsys):
    """Issue 14: Python warnings reached stderr ("bearing.py:219: FlowRegimeWarning: ...",
    and the source line under it); a physics caveat is one ``note:`` line."""
    text = bundled_example("oil_two_axial_groove").read_text(encoding="utf-8")
    path = tmp_path / "fast.toml"
    path.write_text(text.replace('speed = "3000 rpm"', 'speed = "100000 rpm"'),
                    encoding="utf-8")
    main(["--quiet", "check", str(path)])
    err = capsys.readouterr().err
    assert "Warning" not in err
    notes = [line for line in err.splitlines() if line.startswith("stabkit: note: ")]
    assert len(notes) == 1 and "Taylor vortices" in notes[0]


def test_a_film_that_fails_at_a_search_speed_names_the_field_and_the_speed(tmp_path, capsys):
    """Was: "the solver could not answer: no equilibrium: ..." with neither the speed nor
    the field to change: a load that the film carries at the design speed but not at the
    lowest speed of the threshold search."""
    text = bundled_example("oil_two_axial_groove").read_text().replace(
        'load = "4.905 kN"', 'load = "60 kN"')
    design = tmp_path / "heavy.toml"
    design.write_text(text)
    assert main(["--quiet", "check", str(design)]) == 0
    capsys.readouterr()
    assert main(["--quiet", "threshold", str(design), "-o", str(tmp_path)]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "operating.speed_range" in err and "operating.load" in err
    assert "at 150 rpm" in err and "residual" in err
    assert not (tmp_path / "campbell.png").exists()


def test_arrays_nested_two_thousand_deep_are_invalid_toml(tmp_path, no_computation, capsys):
    # a 2,000-deep nested array ended in a RecursionError traceback
    design = tmp_path / "nested.toml"
    design.write_text(FILM_GIVEN.read_text(encoding="utf-8").replace(
        "[design]", "nest = " + "[" * 2000 + "]" * 2000 + "\n[design]", 1), encoding="utf-8")
    assert main(["check", str(design)]) == 2
    err = _one_line(capsys.readouterr().err)
    assert "invalid TOML: arrays or tables nested too deeply" in err


def test_physics_caveats_before_an_error_are_notes_and_no_python_warning(tmp_path, capsys):
    """Issue 14: Python warnings (FlowRegimeWarning) printed before the one-line error: a
    fast heavy oil rotor warns at its design speed, then the threshold search finds no
    equilibrium at its lowest speed."""
    text = bundled_example("oil_two_axial_groove").read_text(encoding="utf-8")
    for old, new in [('speed = "3000 rpm"',
                      'speed = "100000 rpm"\nspeed_range = ["1000 rpm", "200000 rpm"]'),
                     ('load = "4.905 kN"', 'load = "600 kN"')]:
        text = text.replace(old, new)
    design = tmp_path / "fast_heavy.toml"
    design.write_text(text, encoding="utf-8")
    assert main(["--quiet", "threshold", str(design), "-o", str(tmp_path)]) == 3
    *notes, error = capsys.readouterr().err.splitlines()
    assert "Warning" not in "".join(notes) + error and "Traceback" not in error
    assert notes and all(n.startswith("stabkit: note: ") for n in notes)
    assert error.startswith("stabkit: the solver could not answer: operating.speed_range")


def test_a_failed_write_names_the_users_file_not_a_temporary_one(tmp_path, monkeypatch,
                                                                  capsys):
    """Issue 14: errors named internal temporary files. A full disk while the map is
    written: "internal error ... No space left on device: '.../.map.k2x9/map.png'"."""
    import errno

    from matplotlib.figure import Figure

    def disk_full(self, fname, *args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(fname))

    monkeypatch.setattr(Figure, "savefig", disk_full)
    out = tmp_path / "map.png"
    status = main(["--quiet", "map", str(FILM_GIVEN), "-o", str(out)])
    err = _one_line(capsys.readouterr().err)
    assert str(out) in err and "internal error" not in err and status in (2, 3)
    assert list(tmp_path.iterdir()) == []


def test_one_caveat_at_many_speeds_is_one_note_and_a_count(tmp_path, capsys):
    """Was: 29 note lines, one per speed of the threshold search, some identical, for an
    oil film past the laminar limit over most of the range."""
    text = bundled_example("oil_two_axial_groove").read_text().replace(
        'speed = "3000 rpm"', 'speed = "100000 rpm"').replace('load = "4.905 kN"',
                                                               'load = "600 kN"')
    design = tmp_path / "fast.toml"
    design.write_text(text)
    assert main(["--quiet", "threshold", str(design), "-o", str(tmp_path)]) == 0
    notes = [line for line in capsys.readouterr().err.splitlines()
             if line.startswith("stabkit: note: ")]
    assert len(notes) == 2 and "laminar film theory does not apply" in notes[0]
    count = int(re.search(r"note: (\d+) more notes of this kind \(FlowRegimeWarning\)",
                          notes[1]).group(1))
    assert count > 10
