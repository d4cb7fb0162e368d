"""Write docs/design-file.md, the reference of the design file, from stabkit.schema.SCHEMA.

Usage: ``python scripts/make_design_reference.py [output]`` (default ``docs/design-file.md``
next to this script's repository).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

from docs_output import write_page  # noqa: E402
from stabkit.schema import (BEARING_TYPES, INTEGER_PAIR, LIST, PAIR,  # noqa: E402
                            PHYSICAL_RANGE, QUANTITY_KINDS, SCALAR, SCHEMA, SECTIONS,
                            SEVERITIES, Field, Section, display_unit, tolerable)
from stabkit.units import quote  # noqa: E402

EXAMPLES = [(ROOT / "stabkit" / "examples" / name, title) for name, title in (
    ("spindle.toml", "Complete example: a gas bearing, its film solved"),
    ("oil_two_axial_groove.toml", "Complete example: an oil bearing under load"),
    ("spindle_film_given.toml", "Complete example: film coefficients given"),
    ("viana2022.toml", "Complete example: a flexible rotor with a nonlinear check"),
    ("spindle_tolerance.toml", "Complete example: the tolerances of a tolerance study"),
)]

#: The [tolerance] of the docs, for the bundled spindle (stabkit/examples/spindle.toml);
#: tests/test_tolerance_spec.py reads the spindle with it.
TOLERANCE_EXAMPLE = """\
[tolerance]
bearing.clearance = { tol = "+/-2 um" }          # uniform on 8 to 12 um
bearing.amplitude = { tol = "+0.5/-1 um" }       # uniform on 4 to 5.5 um
support.stiffness = { factor = [0.5, 3] }        # log-uniform on 0.02 to 0.12 N/um
support.damping = { low = "12 N s/m", high = "20 N s/m" }   # uniform
lubricant.temperature = { sigma = "5 degC" }     # normal about 20 degC, truncated at -30 and 250 degC
rotor.mass = { sigma = "0.05 g" }                # normal about 6.67 g, truncated at 0
"""


def _code(text: str) -> str:
    """Inline code in a table cell (pipes escaped)."""
    return "`" + text.replace("|", "\\|") + "`"


def _names(names) -> str:
    """'`a`, `b` and `c`'."""
    codes = [_code(n) for n in names]
    return codes[0] if len(codes) == 1 else f"{', '.join(codes[:-1])} and {codes[-1]}"


def _need(field: Field) -> str:
    """The 'required / default' cell."""
    form = f" ({field.form} form)" if field.form else ""
    default = None if field.default is None else _code(quote(field.default))
    if field.required:
        text = "required" + (f" with [{field.with_section}]" if field.with_section else "")
    elif field.required_when:
        text = f"required with {field.required_when[2]}, otherwise optional"
    elif field.required_for:
        forms = any(f.form for f in SCHEMA if f.section == field.section)
        text = "required for " + _names(field.required_for) + (" form" if forms else "")
        if default is not None:
            text += f", otherwise default {default}"
    elif default is not None:
        text = "default " + default
        by_value: dict[str, list[str]] = {}
        for variant, value in field.defaults_for:
            by_value.setdefault(_code(quote(value)), []).append(variant)
        for value, variants in by_value.items():
            text += f", {value} for {_names(variants)}"
    else:
        text = "optional"
    if field.only and tuple(field.only) != tuple(field.required_for):
        kinds = _variants(field.section)
        others = [k for k in kinds if k not in field.only]
        suffix = "" if any(f.key == "type" for f in SCHEMA if f.section == field.section) \
            else " form" if len(field.only) == 1 else " forms"
        text += (f"; only {_names(field.only)}{suffix}" if len(field.only) <= len(others)
                 else f"; not for {_names(others)}{suffix}")
    if field.with_section and not field.required:
        text += f"; only with [{field.with_section}]"
    if field.not_with:
        text += f"; not with [{field.not_with[0]}]"
    return text + form


def _variants(section: str) -> tuple[str, ...]:
    """The variants of a section: the choices of its ``type``, or its forms."""
    kinds = next((f.choices for f in SCHEMA if f.section == section and f.key == "type"),
                 None)
    if kinds is not None:
        return tuple(kinds)
    return tuple(dict.fromkeys(f.form for f in SCHEMA if f.section == section and f.form))


def _kind(field: Field) -> str:
    """The 'unit or type' cell."""
    if field.kind == "severity":
        return " / ".join(_code(quote(s)) for s in SEVERITIES)
    if field.kind == "choice":
        return "string, see below" if field.key == "type" else "string"
    if field.kind in ("string", "integer"):
        text = field.kind
    elif field.kind == "dimensionless":
        text = "number"
    elif field.kind == "toleranced":
        text = "value of the field"
    else:
        text = f"{field.kind.replace('_', ' ')} [{QUANTITY_KINDS[field.kind].si_unit} in SI]"
    if field.shape == PAIR:
        text = f"[low, high] of {text}s"
    elif field.shape == INTEGER_PAIR:
        text = "[a, b] of integers"
    elif field.shape == LIST:
        text = f"[a, b, ...], each {_article(text)}"
    elif field.shape != SCALAR:
        text = f"{text}, {field.shape}"
    example = f", e.g. {_code(quote(field.example))}" if field.example is not None else ""
    return text + example


def _range(field: Field) -> str:
    """The 'allowed range' cell."""
    if field.choices:
        return "one of " + ", ".join(_code(quote(c)) for c in field.choices)
    text = field.range_text()
    if field.shape == PAIR:
        return f"each {text}, low < high"
    if field.shape in (INTEGER_PAIR, LIST) and text:
        return f"each {text}" + (", at least one" if field.shape == LIST else "")
    if text and field.shape != SCALAR:
        return f"{text} (direct entries)"
    if text:
        return text
    return "any finite value" if field.kind in QUANTITY_KINDS else "-"


def _table(section: str) -> list[str]:
    lines = ["| key | required / default | unit or type | allowed range | description |",
             "|---|---|---|---|---|"]
    for f in SCHEMA:
        if f.section == section:
            lines.append(f"| {_code(f.key)} | {_need(f)} | {_kind(f)} | {_range(f)} "
                         f"| {f.description} |")
    return lines


def _types() -> list[str]:
    """The bearing types of [bearing] and the keys each one takes."""
    fields = [f for f in SCHEMA if f.section == "bearing" and f.key != "type"]
    lines = ["The keys by bearing type (`type`, `length`, `diameter` and `clearance` are "
             "required for all; a key that a type does not use is an error):", "",
             "| type | bore | other keys |", "|---|---|---|"]
    for kind, description in BEARING_TYPES.items():
        keys = [f.key for f in fields if f.only and f.used_by(kind)]
        lines.append(f"| {_code(quote(kind))} | {description} | "
                     f"{', '.join(_code(k) for k in keys + ['grid'])} |")
    return lines


def _tolerable() -> list[str]:
    """The fields that [tolerance] can name, and its example."""
    names = [f"{_code(f.name)} [{display_unit(f) or '-'}]" for f in SCHEMA if tolerable(f)]
    return ["The fields that can be toleranced, each in the unit it is shown in (a field "
            "that the design's type or form does not use, or whose section is absent, is "
            "refused; `support.stiffness` and `support.damping` only as a single value): "
            + ", ".join(names) + ".", "",
            "A uniform (`tol`, `low` and `high`) or log-uniform (`factor`) band that leaves "
            "the allowed range of its field is refused; a normal distribution (`sigma`) is "
            "truncated at it. The samples are drawn by `stabkit.sampling.draw` (plain Monte "
            "Carlo or scrambled Sobol points, reproducible bit for bit for a seed), and "
            "`Design.varied` gives the design of one sample, read again through every check "
            "of a design file; `Design.toml()` writes it as a design file that reads back to "
            "the same design. For the bundled spindle:", "",
            "```toml", TOLERANCE_EXAMPLE.rstrip(), "```"]


def _heading(section: Section) -> str:
    if section.required:
        need = "required"
    elif section.alternative:
        need = f"required, or [{section.alternative}] instead"
    elif section.required_with:
        need = f"required with [{section.required_with}]"
    elif section.only_with:
        need = f"optional, only with [{section.only_with[0]}]"
    else:
        need = "optional"
    return f"## {section.heading} ({need})"


def _article(text: str) -> str:
    """'a length [m in SI]', 'an integer'."""
    return f"{'an' if text[:1] in 'aeiou' else 'a'} {text}"


def reference() -> str:
    """The Markdown text of the design-file reference."""
    lines = [
        "# The design file",
        "",
        "<!-- Written by scripts/make_design_reference.py from stabkit.schema.SCHEMA; "
        "edit the schema, not this file. -->",
        "",
        "A design file is TOML. Physical values are strings with a unit, such as "
        '`"6.67 g"`, `"0.472 N/um"`, `"17 N s/m"` or `"500000 rpm"`; a bare number is '
        "taken as SI (kg, N/m, N s/m, rad/s, ...). Compound units are written with spaces, "
        '`*` or `.` between factors and `/` before the denominator (`"kg/m^3"`); '
        "exponents as `^2`, `**2` or a trailing digit. Rotational speeds and frequencies "
        "(rpm, krpm, Hz, kHz, rev/s, rad/s) are held in rad/s.",
        "",
        "Load a file with `stabkit.design.load_design(path)`. Any mistake (unknown key, "
        "missing key, wrong unit, value out of range) is reported as one sentence that "
        "names the field as `section.key`.",
        "",
        "The film coefficients of a bearing come either from `[film]`, as numbers, or from "
        "`[bearing]` and `[lubricant]`: reading the file only checks it, and the study "
        "(`stabkit.study.Study`) then solves the film (`stabkit.bearing.JournalBearing`) "
        "and takes the linearised coefficients. An oil film is solved for the static "
        "equilibrium of the journal under `operating.load` at `operating.speed`; `stabkit "
        "check` and `stabkit modes` print the eccentricity ratio and attitude angle found. "
        "If the film cannot carry the load, the error names `operating.load`.",
        "",
        "A gas film (`lubricant.gas = \"air\"` or `\"helium\"`, or "
        "`lubricant.gas_viscosity`) is compressible, and its coefficients depend on the "
        "whirl frequency: they are evaluated at `operating.whirl_ratio` times "
        "`operating.speed` (required with a gas), with the journal centred when "
        "`operating.load` is left out, or at the static equilibrium under it when it is "
        "given. Keys of an oil and of a gas may not be mixed in `[lubricant]`.",
        "",
        "The rotor is either a point mass in `[rotor]` or a flexible rotor in `[shaft]`: a "
        "shaft of Timoshenko elements (`stabkit.fe.FERotor`) with rigid disks, one "
        "`[[disk]]` entry each, on two equal `[bearing]` at `shaft.bearing_nodes` (nodes "
        "numbered from 1). Its film (oil, or gas with its fitted impedance) is solved "
        "under the mean bearing load, half the rotor's weight and disk forces, which the "
        "point-mass analyses use with half its mass; a `[nonlinear_check]` integrates the "
        "whole rotor in time on the nonlinear oil films (`Study.transient_model`), each "
        "bearing under its own reaction.",
        "",
        "Every physical value must be finite, and a value other than 0 must have a "
        "magnitude within the range of its kind below (`stabkit.schema.PHYSICAL_RANGE`: "
        "wide enough for any machine, narrow enough that no computation overflows), besides "
        "the range of its field in the tables further down.",
        "",
        "| kind | magnitudes [SI] |",
        "|---|---|",
        *(f"| {QUANTITY_KINDS[kind].noun} | {lo:g} to {hi:g} "
          f"{QUANTITY_KINDS[kind].si_unit} |" for kind, (lo, hi) in PHYSICAL_RANGE.items()),
        "",
    ]
    for section in SECTIONS:
        lines += [_heading(section), "",
                  section.description[0].upper() + section.description[1:] + ".", ""]
        lines += _table(section.name) + [""]
        if section.name == "bearing":
            lines += _types() + [""]
        if section.by_field:
            lines += _tolerable() + [""]
    for example, title in EXAMPLES:
        lines += [f"## {title}", "",
                  f"`stabkit/examples/{example.name}`:", "", "```toml",
                  example.read_text(encoding="utf-8").rstrip(), "```", ""]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    out = Path(argv[1]) if len(argv) > 1 else ROOT / "docs" / "design-file.md"
    write_page(out, reference())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
