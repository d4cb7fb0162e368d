"""Iso-damping maps over the support stiffness and damping (seed paper Fig. 4).

The least-stable damping ratio over a grid of supports comes from the affine structure of
the model (:class:`stabkit.models.AffineSupportModel`): one batched quartic solve for an
isotropic system, batched eigenvalues otherwise; the optimum is refined by Nelder-Mead on
the eigenvalues of the state matrix A0 + k_e A1 + c_e A2 of one support at a time.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1, eq. 17 and
   Fig. 4 (seed 002).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .models import AffineSupportModel, DimensionlessGroups, RotorBearingSystem
from .roots import damping_ratio

__all__ = ["IsoDampingMap", "iso_damping_map",
           "iso_damping_map_si", "rank_hardware", "RULE_BOX"]

#: The design-rule box of seed section 3.1: K_e <= 0.5 (better <= 0.3), 2 < C_e < 20.
RULE_BOX = {"K_e_max": 0.5, "K_e_better": 0.3, "C_e_min": 2.0, "C_e_max": 20.0}


@dataclass(frozen=True)
class IsoDampingMap:
    """Least-stable damping ratio over a grid of support stiffness and damping.

    Attributes
    ----------
    K_e : ndarray, shape (n_K,)
        Support stiffness ratio k_e / k_ii of the grid columns [-].
    C_e : ndarray, shape (n_C,)
        Support damping ratio c_e / c_ii of the grid rows [-].
    zeta : ndarray, shape (n_C, n_K)
        Least-stable damping ratio [-].
    groups : DimensionlessGroups
        kappa, zeta_n and M_b of the map (K_e, C_e of the design point when given).
    k_direct, c_direct : float
        Film k_ii [N/m] and c_ii [N s/m] that scale the axes (1 and 2 zeta_n for a
        dimensionless map).
    dimensional : bool
        Whether the map was asked for in physical (k_e, c_e).
    optimum : tuple
        (K_e, C_e, zeta) of the best support: the grid optimum refined by a local search on
        exact eigenvalues within the grid's range.
    grid_optimum : tuple
        (K_e, C_e, zeta) of the best grid point.
    elapsed : float
        Wall time of the evaluation [s].
    method : str
        How the values were computed.

    Examples
    --------
    >>> m = iso_damping_map(0.1, 0.5, 0.05, points=20)
    >>> round(m.stable_fraction, 3)
    0.343
    """

    K_e: np.ndarray
    C_e: np.ndarray
    zeta: np.ndarray
    groups: DimensionlessGroups
    k_direct: float
    c_direct: float
    dimensional: bool
    optimum: tuple[float, float, float]
    grid_optimum: tuple[float, float, float]
    elapsed: float
    method: str

    @property
    def design_point(self) -> tuple[float, float] | None:
        """(K_e, C_e) of the design, if any."""
        if self.groups.K_e is None:
            return None
        return (self.groups.K_e, self.groups.C_e)

    @property
    def k_e(self) -> np.ndarray:
        """Support stiffness of the grid columns [N/m]."""
        return self.K_e * self.k_direct

    @property
    def c_e(self) -> np.ndarray:
        """Support damping of the grid rows [N s/m]."""
        return self.C_e * self.c_direct

    @property
    def stable_fraction(self) -> float:
        """Fraction of grid points with zeta > 0 [-]."""
        return float(np.mean(self.zeta > 0))

    def stability_boundary(self) -> list[np.ndarray]:
        """The zeta = 0 lines as arrays of (K_e, C_e) points."""
        import contourpy

        gen = contourpy.contour_generator(np.log10(self.K_e), np.log10(self.C_e), self.zeta)
        return [10.0 ** line for line in gen.lines(0.0)]

    def to_dict(self) -> dict:
        """Summary for JSON (the grid itself is left out)."""
        g = self.groups
        return {"M_b": g.M_b, "kappa": g.kappa, "zeta_n": g.zeta_n,
                "K_e_range": [float(self.K_e[0]), float(self.K_e[-1])],
                "C_e_range": [float(self.C_e[0]), float(self.C_e[-1])],
                "points": [len(self.K_e), len(self.C_e)],
                "optimum": dict(zip(("K_e", "C_e", "zeta"), self.optimum)),
                "grid_optimum": dict(zip(("K_e", "C_e", "zeta"), self.grid_optimum)),
                "design_point": self.design_point, "stable_fraction": self.stable_fraction,
                "k_direct": self.k_direct, "c_direct": self.c_direct,
                "elapsed": self.elapsed, "method": self.method}

    def plot(self, ax=None, levels=None, rules: bool = True, hardware=None,
             design_label: str = "design"):
        """Lines of equal damping in the style of the seed's Fig. 4.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
        levels : sequence of float, optional
            Damping ratios to draw; default up to the optimum in steps of 0.1, 0.05 or 0.02
            (for optima above 0.4, above 0.1, below). The zeta = 0 line is always drawn.
        rules : bool
            Draw the design-rule box (K_e <= 0.5, dotted at 0.3; 2 < C_e < 20).
        hardware : SupportHardware, optional
            On a dimensional map: the stiffness options (e.g. O-ring preloads) as vertical
            lines, the damper oils as horizontal ones, labelled, with a dot where they meet.
        design_label : str
            Legend entry of the design point (e.g. with its damping ratio).

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(5.5, 4.5))
        x, y = (self.k_e * 1e-6, self.c_e) if self.dimensional else (self.K_e, self.C_e)
        sx, sy = (self.k_direct * 1e-6, self.c_direct) if self.dimensional else (1.0, 1.0)
        zmax = float(np.nanmax(self.zeta))
        if levels is None:
            step = 0.1 if zmax > 0.4 else (0.05 if zmax >= 0.1 else 0.02)
            levels = np.arange(step, zmax, step) if zmax > step else []
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.contourf(x, y, self.zeta, levels=[0, np.inf], colors=["0.92"])
        cs = ax.contour(x, y, self.zeta, levels=list(levels), colors="k", linewidths=0.7)
        ax.clabel(cs, fontsize=7, fmt="%.2f")
        ax.contour(x, y, self.zeta, levels=[0.0], colors="k", linewidths=1.8)
        if rules:
            kw = dict(color="0.35", lw=1.0)
            ax.plot([x[0], RULE_BOX["K_e_max"] * sx], [RULE_BOX["C_e_min"] * sy] * 2, **kw)
            ax.plot([x[0], RULE_BOX["K_e_max"] * sx], [RULE_BOX["C_e_max"] * sy] * 2, **kw)
            ax.plot([RULE_BOX["K_e_max"] * sx] * 2,
                    [RULE_BOX["C_e_min"] * sy, RULE_BOX["C_e_max"] * sy], **kw,
                    label="rules: K_e ≤ 0.5, 2 < C_e < 20")
            ax.plot([RULE_BOX["K_e_better"] * sx] * 2,
                    [RULE_BOX["C_e_min"] * sy, RULE_BOX["C_e_max"] * sy], ":", color="0.35",
                    lw=1.0, label="K_e ≤ 0.3")
        ko, co, zo = self.optimum
        ax.plot(ko * sx, co * sy, "*", color="k", ms=11, mfc="w",
                label=f"optimum ζ = {zo:.3f}")
        if self.design_point is not None:
            kd, cd = self.design_point
            ax.plot(kd * sx, cd * sy, "o", color="k", ms=7, label=design_label)
        if hardware is not None:
            self._plot_hardware(ax, hardware)
        if self.dimensional:
            ax.set_xlabel("support stiffness k_e [N/µm]")
            ax.set_ylabel("support damping c_e [N s/m]")
        else:
            ax.set_xlabel("support stiffness K_e = k_e/k_ii [-]")
            ax.set_ylabel("support damping C_e = c_e/c_ii [-]")
        g = self.groups
        ax.set_title(f"M_b = {g.M_b:.3g}, κ = {g.kappa:.3g}, ζ_n = {g.zeta_n:.3g}",
                     fontsize=10)
        ax.legend(fontsize=7, loc="lower right", framealpha=0.9)
        return ax


    def _plot_hardware(self, ax, hardware) -> None:
        if not self.dimensional:
            raise InputError("hardware is marked on a dimensional map (iso_damping_map_si).")
        kw = dict(color="tab:blue", lw=0.9, ls="--", alpha=0.8)
        for name, k in hardware.stiffness.items():
            ax.axvline(k * 1e-6, **kw)
            ax.annotate(name, (k * 1e-6, 1.0), xycoords=("data", "axes fraction"),
                        rotation=90, va="top", ha="right", fontsize=7, color="tab:blue")
        for name, c in hardware.damping().items():
            if c > 0:
                ax.axhline(c, **kw)
                ax.annotate(name, (1.0, c), xycoords=("axes fraction", "data"), ha="right",
                            va="bottom", fontsize=7, color="tab:blue")
        pts = [(o.stiffness * 1e-6, o.damping) for o in hardware.options() if o.damping > 0]
        if pts:
            ax.plot(*np.array(pts).T, "o", color="tab:blue", ms=4, ls="none",
                    label="hardware: O-ring stiffness x oil")


def _grid(name: str, rng, points: int) -> np.ndarray:
    lo, hi = (float(v) for v in rng)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise InputError(f"{name} range must be two finite numbers 0 < lo < hi, got {rng}.")
    return np.logspace(np.log10(lo), np.log10(hi), points)


def _points(points) -> tuple[int, int]:
    n = (points, points) if np.ndim(points) == 0 else tuple(points)
    if len(n) != 2 or any(int(v) != v or v < 2 for v in n):
        raise InputError(f"points must be an integer >= 2 or a pair of them, got {points}.")
    return int(n[0]), int(n[1])


def _refine(model: AffineSupportModel, k_scale: float, c_scale: float,
            start: tuple[float, float], bounds: tuple[np.ndarray, np.ndarray]):
    """Local maximum of the least-stable damping from a grid point (Nelder-Mead in log).

    Each step is one support, whose state matrix's eigenvalues (LAPACK, about 20 us) cost
    less than the fixed cost of the batched quartic (about 0.1 ms).
    """
    from scipy.optimize import minimize

    lo = np.log10([bounds[0][0], bounds[1][0]])
    hi = np.log10([bounds[0][-1], bounds[1][-1]])

    def f(u: np.ndarray) -> float:
        u = np.clip(u, lo, hi)
        A = model.state_matrix(10 ** u[0] * k_scale, 10 ** u[1] * c_scale)
        return -float(damping_ratio(np.linalg.eigvals(A)).min())

    res = minimize(f, np.log10(start), method="Nelder-Mead",
                   options=dict(xatol=1e-6, fatol=1e-10, maxiter=400))
    u = np.clip(res.x, lo, hi)
    return float(10 ** u[0]), float(10 ** u[1]), -f(u)


def _evaluate(system: RotorBearingSystem, K_e: np.ndarray, C_e: np.ndarray,
              groups: DimensionlessGroups, dimensional: bool) -> IsoDampingMap:
    t0 = time.perf_counter()
    model = AffineSupportModel.from_system(system)
    k_s, c_s = system.film.k_direct, system.film.c_direct
    zeta = model.least_stable_damping(K_e[None, :] * k_s, C_e[:, None] * c_s)
    i, j = np.unravel_index(np.argmax(zeta), zeta.shape)
    grid_opt = (float(K_e[j]), float(C_e[i]), float(zeta[i, j]))
    opt = _refine(model, k_s, c_s, grid_opt[:2], (K_e, C_e))
    if opt[2] < grid_opt[2]:
        opt = grid_opt
    method = ("whirl-coordinate quartic, batched closed form with Newton polish"
              if model.isotropic else "batched eigenvalues of the 8x8 state matrix")
    return IsoDampingMap(K_e, C_e, zeta, groups, k_s, c_s, dimensional, opt, grid_opt,
                         time.perf_counter() - t0, method)


def iso_damping_map(M_b: float, kappa: float, zeta_n: float,
                    K_e=(0.01, 10.0), C_e=(0.1, 100.0), points=200,
                    design: tuple[float, float] | None = None) -> IsoDampingMap:
    """Iso-damping map of the dimensionless model (seed eq. 17, Fig. 4).

    Parameters
    ----------
    M_b : float
        Bush mass ratio m_b/m [-].
    kappa : float
        Cross-coupling ratio k_ij/k_ii [-].
    zeta_n : float
        Film damping ratio c_ii/(2 m omega_n) [-].
    K_e, C_e : (float, float)
        Log-spaced ranges of the support stiffness and damping ratios [-].
    points : int or (int, int)
        Grid points along K_e and C_e.
    design : (float, float), optional
        Design point (K_e, C_e) to mark.

    Returns
    -------
    IsoDampingMap

    Examples
    --------
    The least-stable damping ratio over the support's (K_e, C_e), seed Fig. 4:

    >>> m = iso_damping_map(M_b=0.1, kappa=0.16, zeta_n=0.04, points=30)
    >>> m.zeta.shape
    (30, 30)
    >>> bool(m.optimum[2] > 0)
    True
    """
    nk, nc = _points(points)
    groups = DimensionlessGroups(kappa, zeta_n, M_b, *(design or (None, None)))
    system = RotorBearingSystem.from_groups(groups)
    return _evaluate(system, _grid("K_e", K_e, nk), _grid("C_e", C_e, nc), groups, False)


def iso_damping_map_si(system: RotorBearingSystem, k_e=None, c_e=None, points=200,
                       ) -> IsoDampingMap:
    """Iso-damping map over physical support stiffness and damping.

    Parameters
    ----------
    system : RotorBearingSystem
        Rotor, film and bush; its support is the design point marked on the map.
    k_e : (float, float), optional
        Range of support stiffness [N/m]; default 0.01 to 10 times k_ii.
    c_e : (float, float), optional
        Range of support damping [N s/m]; default 0.1 to 100 times c_ii.
    points : int or (int, int)
        Grid points along k_e and c_e.

    Returns
    -------
    IsoDampingMap
        With ``dimensional=True``; ``k_e`` and ``c_e`` give the physical axes. Films with
        cross-coupled damping or anisotropy are handled exactly (no eq. 17 reduction).

    Examples
    --------
    The map of a rotor-bearing system in SI units:

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> spindle = RotorBearingSystem(3.335e-3, film, bush_mass=0.74e-3,
    ...                              support_stiffness=0.04e6, support_damping=17.0)
    >>> m = iso_damping_map_si(spindle, points=30)
    >>> bool(m.optimum[2] > modal_analysis(spindle.model()).least_stable.damping_ratio)
    True
    """
    nk, nc = _points(points)
    k_s, c_s = system.film.k_direct, system.film.c_direct
    K_rng = (0.01, 10.0) if k_e is None else (k_e[0] / k_s, k_e[1] / k_s)
    C_rng = (0.1, 100.0) if c_e is None else (c_e[0] / c_s, c_e[1] / c_s)
    return _evaluate(system, _grid("K_e", K_rng, nk), _grid("C_e", C_rng, nc),
                     system.groups(), True)


def rank_hardware(system: RotorBearingSystem, hardware) -> list[tuple]:
    """Every support the hardware can make, best first.

    Parameters
    ----------
    system : RotorBearingSystem
        Rotor, film and bush (its own support is not used).
    hardware : SupportHardware
        Stiffness options and damper oils.

    Returns
    -------
    list of (HardwareOption, float)
        Each option with the least-stable damping ratio it gives [-], in decreasing order.

    Examples
    --------
    Rank the support hardware on offer by the damping it gives:

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> spindle = RotorBearingSystem(3.335e-3, film, bush_mass=0.74e-3,
    ...                              support_stiffness=0.04e6, support_damping=17.0)
    >>> sfd = SqueezeFilmDamper(3.8e-3, 4.3e-3, 100e-6, Oil.silicone(1))
    >>> offers = SupportHardware({"soft": 0.02e6, "stiff": 0.4e6}, sfd,
    ...                          {"22 cSt": Oil.from_kinematic(22e-6, 950.0)})
    >>> best, zeta = rank_hardware(spindle, offers)[0]
    >>> bool(zeta > modal_analysis(spindle.model()).least_stable.damping_ratio)
    True
    """
    options = hardware.options()
    model = AffineSupportModel.from_system(system)
    zeta = model.least_stable_damping([o.stiffness for o in options],
                                      [o.damping for o in options])
    return sorted(zip(options, (float(z) for z in zeta), strict=True), key=lambda t: -t[1])
