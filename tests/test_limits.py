"""Limits of the inputs: a film grid is refused before it is solved when its solve would
exhaust the machine (issue 14: [1000, 1000] took 21.6 GB before the kernel killed it), and
the gas film's grid advice stays inside the grid a design file may have."""

import re
import tracemalloc

import numpy as np
import pytest

from stabkit import BearingGeometry, Gas, InputError, JournalBearing, Oil
from stabkit.design import parse_design
from stabkit.examples import bundled_example
from stabkit.film.compressible import GasFilmProblem
from stabkit.film.mesh import MAX_GRID_CELLS
from stabkit.limits import MAX_FILM_MEMORY, film_memory

OIL_DESIGN = bundled_example("oil_two_axial_groove").read_text(encoding="utf-8")


def with_grid(grid: str) -> str:
    return OIL_DESIGN.replace('clearance = "100 um"', f'clearance = "100 um"\ngrid = {grid}')


def test_a_grid_that_would_exhaust_the_machine_is_refused_when_read():
    with pytest.raises(InputError, match=r"^bearing\.grid: \[1000, 1000\] needs about [\d.]+ GiB"
                                         r".*e\.g\. \[1000, \d+\]\.$") as info:
        parse_design(with_grid("[1000, 1000]"))
    suggested = [int(n) for n in re.findall(r"\[(\d+), (\d+)\]\.$", str(info.value))[0]]
    assert film_memory(suggested) <= MAX_FILM_MEMORY
    with pytest.raises(InputError, match=r"^nonlinear_check\.grid: "):
        parse_design(bundled_example("viana2022").read_text(encoding="utf-8").replace(
            "[nonlinear_check]", "[nonlinear_check]\ngrid = [1000, 500]"))


def test_the_python_api_refuses_the_same_grid():
    with pytest.raises(InputError, match=r"^grid: \[1000, 1000\]"):
        JournalBearing(BearingGeometry.plain(0.05, 0.1, 100e-6), Oil.iso_vg(32),
                       grid=(1000, 1000))


def test_the_memory_estimate_bounds_a_measured_solve():
    """The estimate is above the peak of the allocations of a real solve (tracemalloc, which
    numpy reports to) and within a factor of two of it, so the limit refuses what would not
    fit without refusing what would: an oil equilibrium with its coefficients and a gas
    film's coefficients at one whirl frequency."""
    oil = JournalBearing(BearingGeometry.plain(0.05, 0.1, 100e-6), Oil.iso_vg(32),
                         grid=(200, 100))
    gas = JournalBearing(BearingGeometry.plain(6e-3, 6e-3, 10e-6), Gas.air(), grid=(200, 50))
    for bearing, solve in ((oil, lambda: oil.equilibrium((0.0, -2000.0), 300.0)),
                           (gas, lambda: gas.coefficients(5e4, 2.5e4, eccentricity=(0.3, 0.0)))):
        tracemalloc.start()
        try:
            solve()
            used = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        assert used <= film_memory(bearing.grid, bearing.is_gas) <= 2 * used


def test_gas_grid_advice_stays_within_the_schema():
    """At a bearing number no grid of at most MAX_GRID_CELLS cells resolves, the message says
    so instead of advising n_theta >= 7948601."""
    problem = GasFilmProblem(BearingGeometry.plain(6e-3, 6e-3, 0.01e-6), Gas.air().viscosity,
                             1e5, n_theta=48, n_z=4)
    with pytest.raises(InputError) as info:
        problem.mesh
    message = str(info.value)
    advised = [int(n) for n in re.findall(r"n_theta >= (\d+)", message)]
    assert all(n <= MAX_GRID_CELLS for n in advised)
    assert "beyond what the solver resolves" in message


BEARING = JournalBearing(BearingGeometry.axial_groove(0.05, 0.1, 100e-6),
                         Oil.iso_vg(32, density=863.0))
SPEED = 314.16


def test_a_tiny_load_finds_its_near_centred_equilibrium():
    """1e-6 N was refused as "the film cannot carry" (issue 14): the residual cannot fall
    below the round-off of the film force. Near the centre the film is linear, so the
    eccentricity is the one under 1 N scaled by the load, to O(eps^2) ~ 1e-7 here."""
    one = BEARING.equilibrium((0.0, -1.0), SPEED).eccentricity_ratio
    tiny = BEARING.equilibrium((0.0, -1e-6), SPEED)
    assert tiny.eccentricity_ratio == pytest.approx(1e-6 * one, rel=1e-5)


def test_a_one_nanometre_clearance_follows_the_sommerfeld_scaling():
    """The film force at a given eccentricity ratio scales as 1 / c^2 (Sommerfeld number
    S = mu N L D (R / c)^2 / W): 4905 N on a 1 nm clearance is the eccentricity of
    4905 (1e-9 / 1e-4)^2 N on 100 um, in the linear range (was refused, issue 14)."""
    narrow = JournalBearing(BearingGeometry.axial_groove(0.05, 0.1, 1e-9),
                            Oil.iso_vg(32, density=863.0))
    eq = narrow.equilibrium((0.0, -4905.0), SPEED)
    same = BEARING.equilibrium((0.0, -4905.0 * (1e-9 / 100e-6) ** 2), SPEED)
    assert eq.eccentricity_ratio == pytest.approx(same.eccentricity_ratio, rel=1e-4)


def test_an_overload_states_the_force_the_film_carried():
    from stabkit import ConvergenceError

    with pytest.raises(ConvergenceError, match=r"cannot carry 5e\+06 N .*it carried [\d.e+]+ N"):
        BEARING.equilibrium((0.0, -5e6), SPEED)


def test_a_density_that_makes_the_oil_out_of_range_is_named():
    """Found by the design-file fuzzer: a denormal lubricant.density made the dynamic
    viscosity 0 Pa s, and the message named "oil viscosity", a key the file does not have;
    the density is now refused at the boundary, in its own unit."""
    text = OIL_DESIGN.replace('density = "863 kg/m^3"', 'density = "5e-324 kg/m^3"')
    with pytest.raises(InputError, match=r'^lubricant\.density: "5e-324 kg/m\^3" is out of '
                                         r'range; expected a density of magnitude '):
        parse_design(text)


@pytest.mark.parametrize("old, new, field", [
    ('mass = "1000 kg"', "mass = inf", "rotor.mass"),
    ('speed = "3000 rpm"', 'speed = "5e-324 rpm"', "operating.speed"),
    ('length = "50 mm"', 'length = "1e308 mm"', "bearing.length"),
    ('load = "4.905 kN"', 'load = "nan kN"', "operating.load"),
    ('diameter = "100 mm"', 'diameter = "1e308 mm"', "bearing.diameter"),
])
def test_values_no_machine_has_are_refused_by_their_field(old, new, field):
    """Issue 14: inf, denormal and huge values reached the solvers (LinAlgError,
    OverflowError, ZeroDivisionError, "M_b must be a finite positive number, got inf")."""
    assert old in OIL_DESIGN
    with pytest.raises(InputError, match=rf"^{re.escape(field)}: "):
        parse_design(OIL_DESIGN.replace(old, new))


FILM_GIVEN = bundled_example("spindle_film_given").read_text(encoding="utf-8")


@pytest.mark.parametrize("old, new, field", [
    ('k_direct = "0.472 N/um"', 'k_direct = "1e308 N/m"', "film.k_direct"),
    ('c_direct = "3 N s/m"', 'c_direct = "1e308 N s/m"', "film.c_direct"),
    ('damping = "17 N s/m"', 'damping = "1e308 N s/m"', "support.damping"),
    ('mass = "0.74 g"', 'mass = "1e308 kg"', "bush.mass"),
    ("[rules]", "[map]\nK_e = [1e-300, 1e300]\n\n[rules]", "map.K_e[0]"),
    ("[rules]", "[map]\nC_e = [0.1, 1e300]\n\n[rules]", "map.C_e[1]"),
])
def test_values_of_a_given_film_and_support_no_machine_has_are_refused(old, new, field):
    """Issue 14: 1e308 in a film or support value ended in a LinAlgError traceback, a
    bush.mass of 1e308 kg in "M_b must be a finite positive number, got inf" (no field),
    and [map] K_e = [1e-300, 1e300] in a crash of the map."""
    assert old in FILM_GIVEN
    with pytest.raises(InputError, match=rf"^{re.escape(field)}: "):
        parse_design(FILM_GIVEN.replace(old, new, 1))


def test_a_film_table_entry_no_machine_has_is_refused():
    """1e308 N/m in film.K passed the schema and ended in a LinAlgError traceback."""
    text = re.sub(r"^k_(direct|cross) = .*\n", "", FILM_GIVEN, flags=re.M).replace(
        'c_direct = "3 N s/m"', 'K = [["1e308 N/m", "0.1 N/um"], ["-0.05 N/um", "0.3 N/um"]]\n'
        'C = [["3 N s/m", "0.2 N s/m"], ["0.2 N s/m", "2 N s/m"]]')
    with pytest.raises(InputError, match=r"^film\.K\[x\]\[x\]: "):
        parse_design(text)


def test_a_stalled_equilibrium_is_not_called_a_load_the_film_cannot_carry():
    """Issue 14's offset-halves bearing, preload 0.99, under a 1000 kg rotor (the bundled
    lobed design's 150 N load). Was: "the film cannot carry 150 N (it carried 630.2 N ...)",
    the film force's magnitude above the load it said the film could not carry. The
    iteration stalls next to the wall with a film force larger than the load but pointing
    sideways: a solver that could not answer (exit 3), its parts against and across the
    load stated; only a film force below the load is "cannot carry" (exit 2)."""
    from stabkit import CapacityExceeded, ConvergenceError
    from stabkit.study import Study

    text = bundled_example("lobed_elliptical").read_text(encoding="utf-8")
    for old, new in [('type = "elliptical"', 'type = "offset_halves"'),
                     ("preload = 0.25", "preload = 0.99"), ('"3.547 kg"', '"1000 kg"')]:
        assert old in text
        text = text.replace(old, new)
    design = parse_design(text)
    with pytest.raises(ConvergenceError) as info:
        Study(design).bearing.equilibrium(design.load_vector, design.speed)
    assert not isinstance(info.value, CapacityExceeded)
    message = str(info.value)
    load = float(np.hypot(*design.load_vector))
    parts = re.search(r"film force of ([\d.e+]+) N, (-?[\d.e+]+) N against the load and "
                      r"([\d.e+]+) N across it", message)
    total, against, across = (float(v) for v in parts.groups())
    assert total >= load and "cannot carry" not in message
    assert np.hypot(against, across) == pytest.approx(total, rel=1e-3)


def test_a_load_above_the_capacity_is_invalid_input(tmp_path, capsys):
    """The film carries at most 8.6e5 N near the wall: 6000 kN is more than it can carry,
    an answer about the design (exit 2, naming operating.load), the force carried below
    the load."""
    from stabkit.cli import main

    path = tmp_path / "over.toml"
    path.write_text(bundled_example("oil_two_axial_groove").read_text().replace(
        'load = "4.905 kN"', 'load = "6000 kN"'))
    assert main(["--quiet", "check", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("stabkit: error: operating.load: ")
    carried = float(re.search(r"it carried ([\d.e+]+) N", err).group(1))
    assert carried < 6e6
