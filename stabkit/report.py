"""The stability-threshold report of a design: one self-contained HTML file and a JSON file.

:func:`build_report` lays out the :class:`~stabkit.study.StudyResult` of a design's study
(design rules and the damping at the design point, the iso-damping map, the film
coefficients against speed, the threshold speed with the Campbell diagram and root locus,
the recommended support within the rules, the nonlinear check) and keeps every number;
:meth:`Report.html` lays them out with the figures embedded as PNG data, so the page needs
no network and prints to PDF from a browser; :func:`write_report` writes both files
atomically (temporary files renamed into place only when everything has been computed and
written). The report computes nothing: the numbers are the study's.

Examples
--------
>>> from stabkit import Study, load_design
>>> from stabkit.examples import bundled_example
>>> from stabkit.report import build_report
>>> result = Study(load_design(bundled_example("spindle"))).run()    # doctest: +SKIP
>>> build_report(result).summary_lines()[0]                         # doctest: +SKIP
'Is it stable? Yes at 500,000 rpm: ...'

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014 (seed 002): the model,
   the criteria, the design rules and the spindle.
"""

from __future__ import annotations

import base64
import html
import io
import platform
import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import numpy as np

from .design import Design
from .errors import InputError
from .files import replacing
from .flexible import FlexibleStability
from .study import FilmsOverSpeed, StudyResult
from .textout import clean_text, strict_json
from .version import __version__

__all__ = ["Report", "build_report", "write_report"]

_RPM = 30 / np.pi
_PACKAGES = ("stabkit", "numpy", "scipy", "control", "cvxpy", "clarabel", "matplotlib")
REFERENCES = [
    "T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, \"Aerodynamic journal bearing with a "
    "flexible, damped support operating at 7.2 million DN\", J. Micromech. Microeng. 21 "
    "(2011) 104014: stability criterion (eqs. 1-13), rotor-bush-support model (eqs. 14-17), "
    "design rules (section 3.1), the spindle (sections 3.2, 4).",
    "D. E. Sneck, J. H. Vohr, \"Hydrodynamic lubrication\", CRC Handbook of Lubrication, "
    "Vol. II (1983): Reynolds equation, dynamic coefficients, threshold of instability "
    "(eqs. 29-31, 56-58).",
    "C. A. A. Viana, D. S. Alves, T. H. Machado, \"Linear and nonlinear performance "
    "analysis of hydrodynamic journal bearings with different geometries\", Appl. Sci. 12 "
    "(2022) 3215: FE rotor, Newmark with Reynolds forces, orbits and full spectra (the "
    "nonlinear check).",
    "D. Henrion, M. Sebek, V. Kucera, \"Positive polynomials and robust stabilization with "
    "fixed-order controllers\", IEEE Trans. Autom. Control 48 (2003) 1178-1186: the "
    "positive-realness condition of the support optimiser.",
]


def _versions() -> dict:
    out = {"python": platform.python_version(), "stabkit": __version__}
    for name in _PACKAGES[1:]:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def _png(fig) -> str:
    """A matplotlib figure as a base64 PNG (the figure is closed)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


@dataclass(frozen=True)
class Report:
    """Everything a stability-threshold report shows.

    Attributes
    ----------
    result : StudyResult
        The study rendered.
    data : dict
        Every number of the report (JSON-ready; speeds in rpm, frequencies in Hz, SI
        otherwise).
    figures : dict of str to str
        Figure name -> base64 PNG.
    """

    result: StudyResult
    data: dict
    figures: dict = field(repr=False)

    @property
    def design(self) -> Design:
        """The design studied."""
        return self.result.design

    def to_json(self) -> str:
        """The numbers as strict JSON (:func:`stabkit.textout.strict_json`): a number that
        is not finite is null, with its meaning in a field beside it and its path under
        ``"unknown"``."""
        return strict_json(self.data)

    def html(self) -> str:
        """The report as one self-contained HTML page."""
        return _page(self)

    def summary_lines(self) -> list[str]:
        """The first screen of the report as text."""
        return [f"{q} {a} {d}" for q, a, d, _ in verdict(self.data, self.design.speed)]


# --------------------------------------------------------------------------- the numbers

def _film_table(films: FilmsOverSpeed) -> dict | None:
    """Film coefficients at every speed solved, as table rows (speeds in rpm)."""
    rows = [{"speed_rpm": w * _RPM, "k_direct": f.k_direct, "k_cross": f.k_cross,
             "c_direct": f.c_direct, "c_cross": f.c_cross, "kappa": f.k_cross / f.k_direct}
            for w, f in zip(films.speeds, films.films, strict=True)]
    return {"whirl_ratio": films.whirl_ratio, "rows": rows} if rows else None


def _film_figure(table: dict):
    import matplotlib.pyplot as plt

    rpm = np.array([r["speed_rpm"] for r in table["rows"]])
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    a.plot(rpm, [r["k_direct"] * 1e-6 for r in table["rows"]], "k-o", ms=3, label="k_ii")
    a.plot(rpm, [r["k_cross"] * 1e-6 for r in table["rows"]], "k--s", ms=3, label="k_ij")
    a.set_ylabel("stiffness [N/µm]")
    b.plot(rpm, [r["c_direct"] for r in table["rows"]], "k-o", ms=3, label="c_ii")
    b.plot(rpm, [r["c_cross"] for r in table["rows"]], "k--s", ms=3, label="c_ij")
    b.set_ylabel("damping [N s/m]")
    for ax in (a, b):
        ax.set_xlabel("speed [rpm]")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.legend(fontsize=8)
    return fig


def _warnings(result: StudyResult) -> list[str]:
    design, check = result.design, result.check
    out = ["Linear model: the film is replaced by its stiffness and damping about the "
           "static position, valid for whirl amplitudes small against the clearance; beyond "
           "the threshold the orbit grows until nonlinear film forces limit it, which this "
           "model does not predict."]
    if design.bearing is not None and design.bearing.is_gas:
        out.append("Gas film: isothermal, compressible Reynolds equation; its "
                   "frequency-dependent impedance is a fitted rational model (fit error "
                   "reported per speed in the JSON).")
        if design.load is None:
            out.append("No static load given: the gas film is solved with the journal "
                       "centred (the rotor weight is neglected).")
        error = result.impedance_fit_error
        if error is not None and error > 5e-3:
            out.append(f"The rational fit of the gas-film impedance reaches an error of "
                       f"{100 * error:.2g} % of its largest value at some speed.")
    elif design.bearing is not None:
        out.append("Oil film: laminar, isoviscous, Swift-Stieber cavitation; the solver "
                   "warns when a speed is past the laminar limit.")
    if design.fe_rotor is not None:
        out.append("Flexible rotor: the stability answers, the threshold and the Campbell "
                   "diagram are those of the FE rotor on the eight coefficients of each "
                   "bearing at its own static reaction, and so is the 'stability' row of the "
                   "design rules; the other rules (the support rules and the rigid-support "
                   "criterion) use the point-mass model of half the rotor mass on one film at "
                   "the mean bearing load, as the rules are defined.")
        out.append("Film coefficients against speed: the bearing at node "
                   f"{design.bearing_nodes[0] + 1}, at the static equilibrium of the flexible "
                   "rotor at each speed.")
    if not design.rigid_support:
        out.append("Support: a constant stiffness and damping; the damping of the elastomer "
                   "itself is not known unless given, and is taken as zero.")
    for n in check.notes:
        out.append(n[0].upper() + n[1:])
    return out


def _nonlinear_notes(result: StudyResult) -> list[str]:
    """A note for each speed of the nonlinear check whose nonlinear orbit is not settled."""
    unsettled = [f'{p.speed / (2 * np.pi):.4g} Hz ({p.periodicity["nonlinear"]:.1%})'
                 for p in result.nonlinear_check.unsettled()]
    return [f"nonlinear check: the nonlinear orbit still changes over its last revolution "
            f"at {', '.join(unsettled)}; a longer nonlinear_check.duration settles it."
            ] if unsettled else []


def build_report(result: StudyResult) -> Report:
    """Lay out the numbers and figures of a study.

    Parameters
    ----------
    result : StudyResult
        The result of :meth:`stabkit.study.Study.run` with at least the check; the
        threshold, the support design (within the rules' box) and the nonlinear check
        are shown when it has them (``Study(design).run()`` runs all that apply).

    Returns
    -------
    Report
    """
    if result.check is None:
        raise InputError("a report needs the design check: run the study with \"check\".")
    t0 = time.perf_counter()
    check, threshold = result.check, result.threshold
    figures, data = {}, {"design": result.design_dict, "check": check.to_dict()}
    if threshold is not None:
        data["threshold"] = threshold.to_dict()
        if isinstance(threshold, FlexibleStability):
            diagram, campbell = threshold.diagram, threshold.plot()
        else:
            diagram = threshold.campbell
            campbell = diagram.plot()
        figures["campbell"] = _png(campbell.figure)
        figures["root_locus"] = _png(diagram.root_locus().plot().figure)
        data["film_table"] = _film_table(result.films_over_speed)
        if data["film_table"]:
            figures["film"] = _png(_film_figure(data["film_table"]))
    if check.map is not None:
        figures["map"] = _png(check.plot().figure)
    if result.optimize is not None:
        data["recommendation"] = result.support_advice.to_dict()
    notes = []
    if result.nonlinear_check is not None:
        data["nonlinear_check"] = result.nonlinear_check.to_dict()
        if any(p.results for p in result.nonlinear_check.points):
            figures["nonlinear"] = _png(result.nonlinear_check.plot()[0, 0].figure)
        notes = _nonlinear_notes(result)
    data["warnings"] = _warnings(result) + list(result.warnings) + notes
    data["references"] = REFERENCES
    data["versions"] = _versions()
    data["elapsed_s"] = result.elapsed + time.perf_counter() - t0
    return Report(result, data, figures)


# --------------------------------------------------------------------------- the page

_CSS = """
body { font-family: system-ui, sans-serif; max-width: 60rem; margin: 1.5rem auto;
       padding: 0 1rem; color: #111; line-height: 1.4; }
h1 { font-size: 1.5rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.15rem; border-bottom: 1px solid #999; margin-top: 2rem; }
table { border-collapse: collapse; margin: 0.5rem 0; font-size: 0.9rem; }
th, td { border: 1px solid #bbb; padding: 0.2rem 0.5rem; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.verdict { border: 2px solid #111; padding: 0.6rem 1rem; margin: 1rem 0; }
.verdict p { margin: 0.3rem 0; font-size: 1.05rem; }
.fail { color: #a00; font-weight: bold; } .pass { color: #060; font-weight: bold; }
.advice { color: #850; font-weight: bold; } .plain { font-weight: bold; }
img { max-width: 100%; } figure { margin: 0.8rem 0; }
figcaption { font-size: 0.85rem; color: #333; }
.small { font-size: 0.85rem; color: #333; }
@media print { body { max-width: none; margin: 0; } h2 { page-break-after: avoid; }
               figure, table { page-break-inside: avoid; } }
"""


def _e(text) -> str:
    """``text`` for HTML: escaped, its control characters visible (``clean_text``)."""
    return html.escape(clean_text(str(text)))


def _num(v, fmt: str = ".4g") -> str:
    return "–" if v is None else format(v, fmt)


def _table(rows: list[tuple[str, str]]) -> str:
    """A two-column table of (name, value) rows; values are HTML already."""
    return "<table>" + "".join(f"<tr><th>{_e(k)}</th><td>{v}</td></tr>"
                               for k, v in rows) + "</table>"


def _figure(report: Report, name: str, caption: str) -> str:
    if name not in report.figures:
        return ""
    return (f'<figure id="fig-{name}"><img alt="{_e(caption)}" src="data:image/png;base64,'
            f'{report.figures[name]}"><figcaption>{_e(caption)}</figcaption></figure>')


def verdict(data: dict, speed: float) -> list[tuple[str, str, str, str]]:
    """The report's first screen: (question, short answer, details, status) for "is it
    stable", "how far from the threshold", "which support is best" and the design rules.

    Parameters
    ----------
    data : dict
        :attr:`Report.data`.
    speed : float
        Design speed [rad/s].
    """
    chk, th, rec = data["check"], data.get("threshold"), data.get("recommendation")
    zeta = chk["zeta_design"]          # of the design's fullest model (Study.check)
    out = [("Is it stable?", "Yes" if zeta > 0 else "No",
            f"at {speed * _RPM:,.0f} rpm: least-stable damping ratio {zeta:.4g} (of "
            f"{chk['zeta_model']}).", "pass" if zeta > 0 else "fail")]
    if th is not None:
        m = 100 * th["margin"]
        if th["onset_speed_rpm"] is None:
            out.append(("How far from the threshold?", f"more than {m:.0f} % above",
                        f"the design speed: no onset of instability up to "
                        f"{th['speed_range_rpm'][1]:,.0f} rpm.", "pass"))
        else:
            out.append(("How far from the threshold?",
                        f"{abs(m):.1f} % {'above' if m >= 0 else 'below'}",
                        f"the design speed: onset of instability at "
                        f"{th['onset_speed_rpm']:,.0f} rpm, "
                        f"{th['whirl_frequency_Hz']:,.0f} Hz whirl, "
                        f"{th['critical_mode']['description']}.",
                        "pass" if m > 0 else "fail"))
    if rec is not None:
        out.append(("Which support is best?", rec["short"], rec["details"], ""))
    nl = data.get("nonlinear_check")
    if nl is not None:
        bad = [f'{p["speed_Hz"]:.4g} Hz' for p in nl["points"] if not p["agrees"]]
        out.append(("Does the linear model hold?", "Yes" if not bad else "No",
                    "at every speed of the nonlinear check." if not bad else
                    f"at {', '.join(bad)} (see the nonlinear check).",
                    "pass" if not bad else "advice"))
    passed = chk["passed"]
    advice = sum(r["status"] == "advice" for r in chk["rules"])
    out.append(("Design rules:", "pass" if passed else "FAIL", f"({advice} advice).",
                "pass" if passed else "fail"))
    return out


def _verdict(report: Report) -> str:
    lines = "".join(
        f'<p><b>{_e(q)}</b> <span class="{c or "plain"}">{_e(a)}</span> {_e(d)}</p>'
        for q, a, d, c in verdict(report.data, report.design.speed))
    return f'<section class="verdict" id="verdict">{lines}</section>'


def _design_section(report: Report) -> str:
    d = report.design
    rows = [("rotor mass", f"{d.rotor_mass * 1e3:.4g} g on {d.bearings} bearing(s)"),
            ("speed", f"{d.speed * _RPM:,.0f} rpm")]
    if d.fe_rotor is not None:
        sh = d.fe_rotor.shaft
        rows.append(("flexible rotor", (
            f"{sh.n_elements} Timoshenko elements, {(sh.nodes[-1] - sh.nodes[0]) * 1e3:.4g} "
            f"mm long, {sh.outer_diameter.max() * 1e3:.4g} mm diameter; "
            f"{len(d.fe_rotor.disks)} disk(s); bearings at nodes "
            f"{d.bearing_nodes[0] + 1} and {d.bearing_nodes[1] + 1} (from 1), each under "
            f"its own static reaction; the point-mass rows below use half the rotor mass "
            f"and the mean bearing load {d.load:.4g} N")))
    if d.bearing is not None:
        g = d.bearing.geometry
        rows += [("bearing", f"{_e(d.bearing.type or g.name)}: L = {g.length * 1e3:.4g} mm, "
                             f"D = {2 * g.radius * 1e3:.4g} mm, c = {g.clearance * 1e6:.4g} µm"),
                 ("lubricant", _e(getattr(d.bearing.fluid, "name", "")))]
    f = report.result.point.film
    rows.append(("film at the design point", f"k_ii = {f.k_direct * 1e-6:.4g} N/µm, k_ij = "
                 f"{f.k_cross * 1e-6:.4g} N/µm, c_ii = {f.c_direct:.4g} N s/m, c_ij = "
                 f"{f.c_cross:.4g} N s/m"))
    if not d.rigid_support:
        rows += [("bush mass", f"{d.bush_mass * 1e3:.4g} g"),
                 ("support", f"k_e = {np.trace(d.support_stiffness) / 2e6:.4g} N/µm, "
                             f"c_e = {np.trace(d.support_damping) / 2:.4g} N s/m")]
    else:
        rows.append(("support", "rigid mount"))
    g = report.data["check"]["groups"]
    rows.append(("dimensionless groups", ", ".join(
        f"{k} = {_num(v)}" for k, v in g.items())))
    return (f'<section id="design"><h2>Design</h2><p class="small">{_e(d.description)} '
            f'(from {_e(d.source)})</p>{_table(rows)}</section>')


def _film_section(report: Report) -> str:
    t = report.data.get("film_table")
    if t is None:
        return ('<section id="film"><h2>Film coefficients</h2><p>The coefficients are '
                'given in the design file ([film]); they hold at the design speed only.'
                '</p></section>')
    head = ("<tr><th>speed [rpm]</th><th>k_ii [N/µm]</th><th>k_ij [N/µm]</th>"
            "<th>c_ii [N s/m]</th><th>c_ij [N s/m]</th><th>κ [-]</th></tr>")
    body = "".join(
        f'<tr><td class="num">{r["speed_rpm"]:,.0f}</td>'
        f'<td class="num">{r["k_direct"] * 1e-6:.4g}</td>'
        f'<td class="num">{r["k_cross"] * 1e-6:.4g}</td>'
        f'<td class="num">{r["c_direct"]:.4g}</td><td class="num">{r["c_cross"]:.4g}</td>'
        f'<td class="num">{r["kappa"]:.4g}</td></tr>' for r in t["rows"])
    note = (f" at the whirl frequency {t['whirl_ratio']:g} x speed"
            if t["whirl_ratio"] else "")
    return (f'<section id="film"><h2>Film coefficients against speed</h2>'
            f'{_figure(report, "film", "Film stiffness and damping against speed" + note)}'
            f'<table>{head}{body}</table></section>')


def _threshold_section(report: Report) -> str:
    th = report.data.get("threshold")
    if th is None:
        return ('<section id="threshold"><h2>Threshold speed</h2><p>No threshold speed: '
                'the design gives film coefficients at one speed only; give a [bearing] '
                'for a speed sweep.</p></section>')
    rows = [("model", _e(th.get("model", "rotor (point mass), bush and support on the "
                                            "film solved at each speed"))),
            ("design speed", f'{th["design_speed_rpm"]:,.0f} rpm'),
            ("speeds searched", f'{th["speed_range_rpm"][0]:,.0f} to '
                                f'{th["speed_range_rpm"][1]:,.0f} rpm')]
    if "critical_speeds_rpm" in th:
        crit = th["critical_speeds_rpm"]
        rows.append(("critical speeds (forward, amplification factor >= 2.5)",
                     ", ".join(f"{v:,.0f} rpm ({v / 60:.4g} Hz)" for v in crit) or "none"))
    if th["onset_speed_rpm"] is None:
        rows += [("onset speed", "none in the range"),
                 ("margin", f'more than {100 * th["margin"]:.1f} %')]
    else:
        rows += [("onset speed", f'{th["onset_speed_rpm"]:,.0f} rpm'),
                 ("whirl frequency", f'{th["whirl_frequency_Hz"]:,.1f} Hz '
                                     f'({th["whirl_ratio"]:.3f} x speed)'),
                 ("critical mode", _e(th["critical_mode"]["description"])),
                 ("margin", f'{100 * th["margin"]:+.1f} % (onset relative to the design '
                            f'speed)')]
    return (f'<section id="threshold"><h2>Threshold speed</h2>{_table(rows)}'
            f'{_figure(report, "campbell", "Campbell diagram: damped natural frequencies of the rotor and bush modes against speed, coloured by the logarithmic decrement (red: unstable)")}'
            f'{_figure(report, "root_locus", "Root locus of the rotor and bush modes against speed")}'
            f'</section>')


def _map_section(report: Report) -> str:
    if "map" not in report.figures:
        return ('<section id="map"><h2>Iso-damping map</h2><p>A rigidly mounted bearing has '
                'no support to tune.</p></section>')
    return ('<section id="map"><h2>Iso-damping map of the support</h2>'
            + _figure(report, "map", "Least-stable damping ratio over the support stiffness "
                      "and damping: design point, rules' box and optimum")
            + "</section>")


def _rules_section(report: Report) -> str:
    rows = "".join(
        f'<tr><td class="{r["status"]}">{_e(r["status"])}</td><td>{_e(r["rule"])}</td>'
        f'<td class="num">{_num(r["value"])}</td><td>{_e(r["limit"])}</td>'
        f'<td>{_e(r["source"])}</td><td>{_e(r["note"])}</td></tr>'
        for r in report.data["check"]["rules"])
    return ('<section id="rules"><h2>Design rules</h2><table><tr><th>status</th>'
            '<th>rule</th><th>value</th><th>limit</th><th>source</th><th>note</th></tr>'
            f'{rows}</table></section>')


def _recommendation_section(report: Report) -> str:
    rec = report.data.get("recommendation")
    if rec is None:
        return ""
    cert = rec["result"].get("certificates") or []
    scope = _e(cert[0]["scope"]) if cert and isinstance(cert[0], dict) and "scope" in cert[0] \
        else "the design point"
    return ('<section id="recommendation"><h2>Recommended support</h2>'
            f'<p>{_e(rec["summary"])}</p><p class="small">Found by {_e(rec["method"])}; '
            f'status {_e(rec["status"])}. The certificate (Gram matrices of the '
            f'positive-realness condition and rotated-Lyapunov matrices, checked with '
            f'eigvalsh) covers {scope}.</p></section>')


def _um(v) -> str:
    return "–" if v is None else f"{v * 1e6:.3g}"


def _nonlinear_section(report: Report) -> str:
    nl = report.data.get("nonlinear_check")
    if nl is None:
        return ""
    rows = []
    for p in nl["points"]:
        runs, h = p["runs"], p["min_film_thickness"]
        per = p["periodicity"].get("nonlinear")
        rows.append(
            f'<tr><td class="num">{p["speed_Hz"]:.4g}</td>'
            f'<td class="num">{_um(runs.get("linear", {}).get("amplitude"))}</td>'
            f'<td class="num">{_um(runs.get("nonlinear", {}).get("amplitude"))}</td>'
            f'<td class="num">{_num(p["amplitude_ratio"], ".3f")}</td>'
            f'<td class="num">{_num(None if p["other_content"] is None else 100 * p["other_content"], ".2g")}</td>'
            f'<td class="num">{_num(None if p["center_shift"] is None else 100 * p["center_shift"], ".2g")}</td>'
            f'<td class="num">{_um(h.get("linear"))} / {_um(h.get("nonlinear"))}</td>'
            f'<td class="num">{_num(p["linear_damping_ratio"], ".3g")}</td>'
            f'<td class="num">{_num(per, ".1e")}</td>'
            f'<td class="{"pass" if p["agrees"] else "advice"}">'
            f'{"holds" if p["agrees"] else "differs"}</td><td>{_e(p["finding"])}</td></tr>')
    first = nl["points"][0]
    head = ("<tr><th>speed [Hz]</th><th>linear orbit [µm]</th><th>nonlinear orbit [µm]</th>"
            "<th>ratio</th><th>other than ±1x [% of 1x]</th><th>centre shift [% of c]</th>"
            "<th>min. film, linear / nonlinear [µm]</th><th>linear damping ratio</th>"
            "<th>periodicity</th>"
            "<th>linear model</th><th>finding</th></tr>")
    return ('<section id="nonlinear"><h2>Nonlinear check</h2>'
            f'<p>The flexible rotor on its oil bearings, integrated for {nl["duration"]:g} s '
            'at each speed with the eight film coefficients (linear) and with the Reynolds '
            'equation solved at the journals\' positions and velocities at every step '
            '(nonlinear), both from the linear steady orbit. Orbits over the last '
            f'{first["revolutions"]} revolutions at node {first["node"] + 1}; orbit size is '
            'the largest distance from the orbit\'s centre; periodicity is the change of '
            'the nonlinear orbit over its last revolution (0: settled). The linear model '
            f'holds where it is stable, the sizes agree within {100 * nl["tolerance"]:g} %, '
            'the nonlinear '
            f'orbit has less than {100 * nl["tolerance"]:g} % of its 1x component elsewhere '
            'in its full spectrum, the linear orbit stays inside the bore and no journal '
            'touched it. Computed in '
            f'{nl["elapsed"]:.0f} s.</p>'
            f'<table>{head}{"".join(rows)}</table>'
            + _figure(report, "nonlinear", "Orbits (linear solid, nonlinear dashed; the bore "
                      "where the journal would touch it) and their full spectra (forward "
                      "whirl positive), one row per speed")
            + "</section>")


def _notes_section(report: Report) -> str:
    d = report.data
    warn = "".join(f"<li>{_e(w)}</li>" for w in d["warnings"])
    refs = "".join(f"<li>{_e(r)}</li>" for r in d["references"])
    vers = ", ".join(f"{_e(k)} {_e(v)}" for k, v in d["versions"].items())
    return (f'<section id="assumptions"><h2>Assumptions and validity</h2><ul>{warn}</ul>'
            f'</section><section id="references"><h2>References</h2><ol>{refs}</ol>'
            f'</section><section id="versions"><h2>Versions</h2><p class="small">{vers}; '
            f'report computed in {d["elapsed_s"]:.1f} s.</p></section>')


def _page(report: Report) -> str:
    d = report.design
    body = "".join([_verdict(report), _design_section(report), _film_section(report),
                    _threshold_section(report), _map_section(report),
                    _rules_section(report), _recommendation_section(report),
                    _nonlinear_section(report), _notes_section(report)])
    return ('<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
            '<meta http-equiv="Content-Security-Policy" content="default-src \'none\'; '
            'img-src data:; style-src \'unsafe-inline\'">'
            f'<title>stabkit report: {_e(d.name)}</title><style>{_CSS}</style></head>'
            f'<body><h1>Stability report: {_e(d.name)}</h1>'
            f'<p class="small">stabkit {_e(report.data["versions"]["stabkit"])}</p>'
            f'{body}</body></html>\n')


# --------------------------------------------------------------------------- writing

def write_report(report: Report, folder) -> tuple[Path, Path]:
    """Write ``report.html`` and ``report.json`` into ``folder``, atomically.

    Both files are written into a temporary folder inside ``folder`` first and renamed
    into place as a pair only when both are complete (:func:`stabkit.files.replacing`), so
    a failure, SIGINT or SIGTERM leaves the previous pair (or none) and no temporary files;
    the other files of ``folder`` are kept.

    Returns
    -------
    (Path, Path)
        The HTML and JSON paths.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"output folder {folder} does not exist.")
    texts = {folder / "report.html": report.html(), folder / "report.json": report.to_json()}
    with replacing(*texts) as temps:
        for tmp, text in zip(temps, texts.values()):
            with open(tmp, "w", encoding="utf-8") as fh:
                fh.write(text)
    return folder / "report.html", folder / "report.json"
