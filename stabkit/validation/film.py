"""Oil-film validation cases: Raimondi and Boyd (1958), Lund and Thomsen (1978) and the
Someya (1989) databook, every row of every table in ``stabkit/validation/data``.

Every compared quantity is dimensionless, so one generic bearing sets the scales
(:data:`DIAMETER`, :data:`CLEARANCE`, :data:`SPEED`, :data:`OIL`); each row is computed on
the default grid of :class:`~stabkit.bearing.JournalBearing`. Coefficients are compared in
the tables' load frame (x along the load, y ninety degrees ahead in the direction of
rotation) as K c / W and B = C c omega / W.
"""

from __future__ import annotations

import csv
from functools import cache
from pathlib import Path

import numpy as np

from ..bearing import JournalBearing
from ..film.coefficients import FilmCoefficients
from ..film.geometry import BearingGeometry
from ..fluids import Oil
from .case import Case

__all__ = ["CLEARANCE", "COMPUTATIONS", "DATA", "DIAMETER", "OIL", "SPEED", "cases",
           "lund_thomsen_elliptical", "lund_thomsen_two_axial_groove", "raimondi_boyd",
           "read_table", "someya_two_axial_groove", "someya_two_lobe"]

DATA = Path(__file__).resolve().parent / "data"
DIAMETER = 0.1          # D [m]
CLEARANCE = 100e-6      # c [m]
SPEED = 100.0           # omega [rad/s]
OIL = Oil(0.02)         # mu [Pa s]
COEFFICIENTS = ("Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byx", "Byy")

RAIMONDI_BOYD = ("A. A. Raimondi and J. Boyd, \"A solution for the finite journal bearing "
                 "and its application to analysis and design\", ASLE Trans. 1 (1958) "
                 "159-209, as reprinted in Shigley and Hamrock (data/raimondi_boyd_1958.csv)")
LUND_THOMSEN = ("J. W. Lund and K. K. Thomsen, \"A calculation method and data for the "
                "dynamic coefficients of oil-lubricated journal bearings\", ASME (1978) 1-28, "
                "as copied by the DTU course and ROSS (data/README.md)")
SOMEYA = ("T. Someya (ed.), Journal-Bearing Databook, Springer (1989), as copied by the DTU "
          "course (data/README.md); definitions not stated by the copies, assumed as in "
          "data/README.md")

RB_DIGITS = ("the table prints three significant figures (rounding up to 0.5 %) and comes "
             "from a 1958 relaxation solution on a coarse grid whose error is not stated: "
             "2 % on S, (r/c) f and Q and 0.5 deg on the attitude is the agreement it can "
             "support")
LT_DIGITS = ("eps printed to 0.001, phi to 0.01 deg, coefficients to 0.01 (rounding up to "
             "0.3 % of the largest entry); Lund's grid is not stated, so 0.005 in eps, 0.5 deg "
             "in phi and 3 % of the largest entry are what the table can confirm")
SOMEYA_DIGITS = ("three significant figures printed and the databook's grid not stated: "
                 "3 % on eps, 0.5 deg on phi and 3 % of the largest entry, as for Lund and "
                 "Thomsen's table")

RB_MISSES = {
    (1.0, 0.4, "attitude"): (
        "0.53 deg off, while every other row of the L/D = 1 table is within 0.16 deg and "
        "this row's S is also the one most off (1.7 %, the others within 0.7 %): a smooth "
        "solver error would not single out one row, so the printed row (or its reprint) is "
        "the likelier cause"),
    (0.25, 0.97, "S"): (
        "2.7 % off; on grids up to 288 x 48 stabkit's value moves by less than 0.4 %, so the "
        "difference is the table's (a 1958 relaxation grid for a film of minimum thickness "
        "0.03 c), not stabkit's grid error"),
    (0.25, 0.97, "friction"): (
        "2.6 % off, with S of the same row: the table's coarse grid at a minimum film of "
        "0.03 c (stabkit's value settled to 0.4 % on grids up to 288 x 48)"),
}
LT_ELLIPTICAL_MISSES = {
    (0.161, "attitude"): ("ROSS flags the printed 83.29 deg as off the column's smooth trend "
                          "(near 85 deg); the other three rows agree within 0.03 deg"),
}
SOMEYA_COEFFICIENTS = (
    "the databook's coefficients come from a film that stays nearly complete near the "
    "centre (Kyx close to -Kxy, its P column close to 1): its film or perturbation model is "
    "not stabkit's nor Lund and Thomsen's (which stabkit matches), so this table cannot "
    "validate coefficients")
SOMEYA_ATTITUDE = (
    "the databook's film model (see its coefficients) also moves the attitude, by up to "
    "2.5 deg, while eps(S) agrees within 3 % in every row")
SOMEYA_PAGE41 = (
    "with the assumed definitions the L/D = 0.5, mp = 1/2 table (p. 41) is not matched (10 % "
    "and more): its lobe arc, groove width or preload definition is not the assumed one")
SOMEYA_PAGE53 = (
    "the L/D = 1, mp = 2/3 table (p. 53) agrees within 3 % over most of its range with the "
    "assumed definitions (lobe arc and groove width are not stated); at the ends of the "
    "table (S = 0.192, and S <= 0.05) it differs by up to 4 % in eps, 1.1 deg and 6 %")

#: Known misses of the Someya tables: row -> the quantities that miss (data/README.md: the
#: copies do not state the definitions, which are assumed).
SOMEYA_TWO_GROOVE_MISSES = {
    "LD0.5-S5.96": "K", "LD0.5-S4.43": "attitude K", "LD0.5-S2.07": "attitude K",
    "LD0.5-S1.24": "K B", "LD0.5-S0.798": "K B", "LD0.5-S0.517": "K", "LD0.5-S0.323": "K",
    "LD0.5-S0.187": "K B", "LD0.5-S0.135": "B", "LD0.5-S0.0926": "B", "LD0.5-S0.0582": "B",
    "LD0.5-S0.0315": "B", "LD0.5-S0.00499": "K B", "LD1-S2.95": "attitude K",
    "LD1-S1.96": "K", "LD1-S1.45": "attitude K", "LD1-S0.689": "attitude K",
    "LD1-S0.424": "attitude K", "LD1-S0.284": "K", "LD1-S0.194": "K", "LD1-S0.131": "K",
    "LD1-S0.0828": "K B", "LD1-S0.0469": "K B", "LD1-S0.0195": "attitude K B",
    "LD1-S0.00866": "K B"}
SOMEYA_TWO_LOBE_MISSES = {
    "LD0.5-mp0.5-S4.79": "eps attitude K B", "LD0.5-mp0.5-S3.06": "eps attitude K B",
    "LD0.5-mp0.5-S1.93": "eps attitude K B", "LD0.5-mp0.5-S0.993": "eps attitude K B",
    "LD0.5-mp0.5-S0.496": "eps attitude K B", "LD0.5-mp0.5-S0.306": "eps attitude K B",
    "LD0.5-mp0.5-S0.209": "eps attitude K", "LD0.5-mp0.5-S0.105": "attitude K B",
    "LD0.5-mp0.5-S0.0507": "eps attitude K B", "LD0.5-mp0.5-S0.0303": "eps attitude K B",
    "LD0.5-mp0.5-S0.0207": "eps attitude K B", "LD0.5-mp0.5-S0.0100": "attitude K B",
    "LD1-mp0.667-S0.192": "eps", "LD1-mp0.667-S0.0513": "B", "LD1-mp0.667-S0.0202": "attitude",
    "LD1-mp0.667-S0.0104": "attitude K B"}


def _someya_miss(table: dict, slug: str, key: str) -> str | None:
    """The reason a Someya case is a known miss, or None."""
    if key not in table.get(slug, "").split():
        return None
    if table is SOMEYA_TWO_LOBE_MISSES:
        return SOMEYA_PAGE41 if slug.startswith("LD0.5") else SOMEYA_PAGE53
    return SOMEYA_COEFFICIENTS if key in ("K", "B") else SOMEYA_ATTITUDE


def read_table(name: str) -> list[dict]:
    """The rows of ``data/<name>.csv`` as dicts of strings."""
    with open(DATA / f"{name}.csv", newline="") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def _number(text: str) -> float | None:
    return float(text) if text else None


def _load_frame(K, C, load) -> list[float]:
    """(K c / W, C c omega / W) in the load frame of ``load``, flat: Kxx .. Byy."""
    W = float(np.hypot(*load))
    Kl, Cl = FilmCoefficients(K, C, speed=SPEED).in_load_frame(float(np.arctan2(load[1],
                                                                                 load[0])))
    return [float(x) for x in np.concatenate([(Kl * CLEARANCE / W).ravel(),
                                               (Cl * CLEARANCE * SPEED / W).ravel()])]


def _equilibrium(geometry: BearingGeometry, S: float, start=None) -> dict:
    bearing = JournalBearing(geometry, OIL)
    W = bearing.load_for_sommerfeld(S, SPEED)
    eq = bearing.equilibrium((0.0, -W), SPEED, start=start)
    coefficients = _load_frame(eq.K, eq.C, (0.0, -W))
    return {"eps": float(eq.eccentricity_ratio),
            "attitude": float(np.degrees(eq.attitude_angle)),
            "K": coefficients[:4], "B": coefficients[4:]}


@cache
def raimondi_boyd(L_over_D: float, eps: float) -> dict:
    """Plain bore fed at its maximum film, journal placed at (eps, 0) (the inverse problem):
    S, attitude [deg], (r/c) f and Q / (r c N L)."""
    g = BearingGeometry.plain(L_over_D * DIAMETER, DIAMETER, CLEARANCE, feed_at_max_film=True)
    b = JournalBearing(g, OIL)
    sol = b.solve((eps, 0.0), SPEED)
    W, N = sol.load, SPEED / (2 * np.pi)
    return {"S": float(b.sommerfeld(W, SPEED)),
            "attitude": float(np.degrees(sol.attitude_angle)),
            "friction": float(sol.friction_force * g.radius / (CLEARANCE * W)),
            "flow": float(sol.inlet_flow / (g.radius * CLEARANCE * N * g.length))}


@cache
def lund_thomsen_two_axial_groove(L_over_D: float, S: float) -> dict:
    """Two 20 deg axial grooves at 0 and 180 deg, equilibrium under a vertical load."""
    return _equilibrium(BearingGeometry.axial_groove(L_over_D * DIAMETER, DIAMETER,
                                                     CLEARANCE), S)


@cache
def lund_thomsen_elliptical(L_over_D: float, preload: float, S: float) -> dict:
    """Elliptical bore with 20 deg grooves at the split; Newton starts at eps = 0.14, 45 deg
    ahead of the load."""
    g = BearingGeometry.elliptical(L_over_D * DIAMETER, DIAMETER, CLEARANCE, preload,
                                   groove_width=np.radians(20.0))
    return _equilibrium(g, S, start=(0.1, -0.1))


@cache
def someya_two_axial_groove(L_over_D: float, S: float) -> dict:
    """Assumed: 10 deg grooves at 0 and 180 deg, ambient supply, load between the grooves."""
    return _equilibrium(BearingGeometry.axial_groove(L_over_D * DIAMETER, DIAMETER, CLEARANCE,
                                                     groove_width=np.radians(10.0)), S)


@cache
def someya_two_lobe(L_over_D: float, preload: float, S: float) -> dict:
    """Assumed: two 180 deg lobes, 10 deg grooves at the split; S, K, B on the pad
    clearance and eps on the assembled clearance (1 - preload) c."""
    g = BearingGeometry.elliptical(L_over_D * DIAMETER, DIAMETER, CLEARANCE, preload,
                                   groove_width=np.radians(10.0))
    out = _equilibrium(g, S, start=(0.05, -0.05))
    out["eps"] /= 1 - preload
    return out


COMPUTATIONS = {f.__name__: f for f in (raimondi_boyd, lund_thomsen_two_axial_groove,
                                        lund_thomsen_elliptical, someya_two_axial_groove,
                                        someya_two_lobe)}


def _raimondi_boyd_cases() -> list[Case]:
    out = []
    columns = (("S", "S", "S [-]", "relative", 0.02),
               ("phi_deg", "attitude", "attitude [deg]", "absolute", 0.5),
               ("r_over_c_f", "friction", "(r/c) f [-]", "relative", 0.02),
               ("Q_over_rcNL", "flow", "Q/(r c N L) [-]", "relative", 0.02))
    for r in read_table("raimondi_boyd_1958"):
        LD, eps = float(r["L_over_D"]), float(r["eps"])
        for column, key, quantity, kind, tol in columns:
            if not r[column]:
                continue
            out.append(Case(
                f"raimondi_boyd_1958/LD{LD:g}/eps{eps:g}/{key}", RAIMONDI_BOYD,
                f"full bearing, L/D = {LD:g}", f"eps = {eps:g}", quantity,
                {"L_over_D": LD, "eps": eps}, float(r[column]), tol, kind, RB_DIGITS,
                "raimondi_boyd", key, RB_MISSES.get((LD, eps, key)), fast=True))
    return out


def _static_and_coefficient_cases(name, r, source, table, row, computation, inputs,
                                  eps_case, tolerance_source, misses) -> list[Case]:
    """eps, attitude, K and B of one row of a dynamic-coefficient table."""
    eps_kind, eps_tol = eps_case
    specs = (("eps", "eps [-]", float(r["eps"]), eps_tol, eps_kind),
             ("attitude", "attitude [deg]", float(r["phi_deg"]), 0.5, "absolute"),
             ("K", "K c / W [-] (Kxx, Kxy, Kyx, Kyy)",
              tuple(_number(r.get(c, "")) for c in COEFFICIENTS[:4]), 0.03, "of_largest"),
             ("B", "B c omega / W [-] (Bxx, Bxy, Byx, Byy)",
              tuple(_number(r.get(c, "")) for c in COEFFICIENTS[4:]), 0.03, "of_largest"))
    slug = row.replace("L/D = ", "LD").replace(" = ", "").replace(", ", "-")
    return [Case(f"{name}/{slug}/{key}", source, table, row, quantity, inputs, ref, tol, kind,
                 tolerance_source, computation, key, misses(slug, key))
            for key, quantity, ref, tol, kind in specs]


def _lund_thomsen_cases() -> list[Case]:
    out = []
    for r in read_table("lund_thomsen_1978_two_axial_groove"):
        LD, S = float(r["L_over_D"]), float(r["S"])
        out += _static_and_coefficient_cases(
            "lund_thomsen_1978/two_axial_groove", r, LUND_THOMSEN,
            f"two-axial-groove bearing, L/D = {LD:g} ({r['transcribed_from']})",
            f"L/D = {LD:g}, S = {r['S']}", "lund_thomsen_two_axial_groove",
            {"L_over_D": LD, "S": S}, ("absolute", 0.005), LT_DIGITS, lambda slug, key: None)
    for r in read_table("lund_thomsen_1978_elliptical"):
        LD, m, S = float(r["L_over_D"]), float(r["preload"]), float(r["S"])
        out += _static_and_coefficient_cases(
            "lund_thomsen_1978/elliptical", r, LUND_THOMSEN,
            f"elliptical bearing, preload {m:g}, L/D = {LD:g} (ROSS)", f"S = {r['S']}",
            "lund_thomsen_elliptical", {"L_over_D": LD, "preload": m, "S": S},
            ("absolute", 0.005), LT_DIGITS,
            lambda slug, key, S=S: LT_ELLIPTICAL_MISSES.get((S, key)))
    return out


def _someya_cases() -> list[Case]:
    out = []
    for r in read_table("someya_1989_two_axial_groove"):
        LD, S = float(r["L_over_D"]), float(r["S"])
        out += _static_and_coefficient_cases(
            "someya_1989/two_axial_groove", r, SOMEYA,
            f"two-axial-groove bearing, L/D = {LD:g}, p. {r['databook_page']}",
            f"L/D = {LD:g}, S = {r['S']}", "someya_two_axial_groove",
            {"L_over_D": LD, "S": S}, ("relative", 0.03), SOMEYA_DIGITS,
            lambda slug, key: _someya_miss(SOMEYA_TWO_GROOVE_MISSES, slug, key))
    for r in read_table("someya_1989_two_lobe"):
        LD, S = float(r["L_over_D"]), float(r["S"])
        m = 2.0 / 3.0 if r["preload_mp"] == "0.667" else float(r["preload_mp"])
        out += _static_and_coefficient_cases(
            "someya_1989/two_lobe", r, SOMEYA,
            f"two-lobe bearing, L/D = {LD:g}, mp = {r['preload_mp']}, "
            f"p. {r['databook_page']}",
            f"L/D = {LD:g}, mp = {r['preload_mp']}, S = {r['S']}", "someya_two_lobe",
            {"L_over_D": LD, "preload": m, "S": S}, ("relative", 0.03), SOMEYA_DIGITS,
            lambda slug, key: _someya_miss(SOMEYA_TWO_LOBE_MISSES, slug, key))
    return out


def cases() -> list[Case]:
    """Every oil-film case, table by table and row by row."""
    return _raimondi_boyd_cases() + _lund_thomsen_cases() + _someya_cases()
