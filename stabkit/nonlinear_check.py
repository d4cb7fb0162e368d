"""The nonlinear check: does the linearised film describe the rotor's unbalance response?

At each speed asked for, the FE rotor on its oil bearings (:class:`TransientModel`) is
integrated twice over the same time, from the same state: with the eight film coefficients
at the static equilibrium (linear) and with the Reynolds equation solved at every step at
the journals' positions and velocities (nonlinear). Both start on the discrete steady
orbit of the linear model (:meth:`TransientModel.harmonic_start`), on which the linear run
is periodic from its first step and near which the nonlinear one settles. The orbits over
the last revolutions and their full spectra are compared at one node.

Where the linear model holds, the two orbits coincide: the same size, the same forward 1x
component and nothing else in the spectrum. The check reports, at each speed,

* the size ratio, nonlinear over linear orbit amplitude (largest distance from the
  orbit's centre);
* the content of the nonlinear spectrum that the linear model cannot produce: the largest
  component other than +1x and -1x (harmonics at +-2x, +-3x, sub-synchronous whirl), over
  the forward 1x component;
* the shift of the orbit's centre from the static equilibrium, over the bearing clearance;
* the smallest film thickness along each orbit (the linear orbit may leave the bore,
  which the linear model cannot see);
* whether the nonlinear run stopped because a journal touched its bore
  (:class:`JournalContact`).

The linear model is taken to agree when it is stable at the speed (an unstable linear
model has no settled orbit), the size ratio lies within ``tolerance`` of 1, the other
content is below ``tolerance`` of the 1x component, the linear orbit stays inside the bore
and no run touched. The
tolerance (10 % by default) is a choice of what "the same orbit" means for a design
review, not a number from the literature; Viana et al. show differences from a few percent
away from the critical speed to a factor of two next to it (their Tables 1-4).

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   sections 3.1-3.2 (orbits and full spectra of the linear and nonlinear models).
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .errors import InputError, JournalContact, shown
from .errors import positive as _positive
from .fe_modes import modes_on_films
from .film.geometry import BearingGeometry
from .film.incompressible import minimum_film_thickness
from .spectrum import Orbit, plot_comparison
from .transient import TransientModel, TransientResult

__all__ = ["NonlinearCheck", "SpeedCheck", "check_speed", "nonlinear_check"]

_MODELS = ("linear", "nonlinear")
_BORE_SCALE = 0.1       # orbits smaller than this fraction of the clearance: no bore drawn


@dataclass(frozen=True, eq=False)
class SpeedCheck:
    """Linear against nonlinear unbalance response at one speed.

    Nodes are counted from 0 here, from 1 in :attr:`finding` and the plots (as in the
    design file).

    Attributes
    ----------
    speed : float
        Shaft speed [rad/s].
    node : int
        Node of the orbits (from 0).
    revolutions : int
        Revolutions at the end of each run that make the orbit.
    results : dict of str to TransientResult
        "linear" and "nonlinear" runs that reached the end.
    contact : dict of str to JournalContact
        Runs stopped by a journal touching its bore: model -> the error (time, node,
        minimum film thickness).
    geometry : BearingGeometry or None
        The bore of the oil bearing at ``node``; None elsewhere.
    tolerance : float
        Agreement tolerance [-] (module docstring).
    linear_damping_ratio : float
        Least damping ratio of the linear model's modes at the speed [-]; negative when
        it is unstable (its orbit then grows without bound, and the two runs compare only
        over their length).
    """

    speed: float
    node: int
    revolutions: int
    results: dict[str, TransientResult]
    contact: dict[str, JournalContact]
    geometry: BearingGeometry | None
    tolerance: float
    linear_damping_ratio: float = np.inf

    @cached_property
    def orbits(self) -> dict[str, Orbit]:
        """The orbit of each run that reached the end, by model."""
        return {name: r.orbit(self.node, self.revolutions)
                for name, r in self.results.items()}

    @property
    def amplitude_ratio(self) -> float | None:
        """Nonlinear over linear orbit amplitude [-]; None if a run stopped."""
        o = self.orbits
        if len(o) < 2:
            return None
        return o["nonlinear"].amplitude / o["linear"].amplitude

    @cached_property
    def other_content(self) -> float | None:
        """Largest full-spectrum component of the nonlinear orbit other than +-1x, over its
        +1x component [-]; None if the nonlinear run stopped."""
        orbit = self.orbits.get("nonlinear")
        if orbit is None:
            return None
        s = orbit.spectrum()
        k = np.rint(s.orders * 1e6) / 1e6
        one = s.amplitude(1.0)
        other = s.amplitudes[(k != 1.0) & (k != -1.0)]
        return float(other.max() / one) if other.size else 0.0

    @property
    def center_shift(self) -> float | None:
        """Distance of the nonlinear orbit's centre from the linear one's (the static
        equilibrium), over the clearance [-]; None without both orbits or a bearing at the
        node."""
        o = self.orbits
        if len(o) < 2 or self.geometry is None:
            return None
        return float(np.hypot(*(o["nonlinear"].center - o["linear"].center))
                     / self.geometry.clearance)

    @cached_property
    def min_film_thickness(self) -> dict[str, float]:
        """Smallest film thickness along each orbit of the journal in its bore (in its
        bush, if it floats) [m], at a bearing node (empty elsewhere); negative where the
        linear orbit leaves the bore."""
        if self.geometry is None:
            return {}
        c = self.geometry.clearance
        out = {}
        for name, r in self.results.items():
            o = r.orbit(self.node, self.revolutions, relative=True)
            out[name] = c * float(minimum_film_thickness(self.geometry, o.x / c,
                                                         o.y / c).min())
        return out

    @property
    def periodicity(self) -> dict[str, float]:
        """:attr:`Orbit.periodicity` of each orbit (how settled it is) [-]."""
        return {name: o.periodicity for name, o in self.orbits.items()
                if self.revolutions >= 2}

    @property
    def agrees(self) -> bool:
        """Whether the linear model describes the motion (module docstring)."""
        ratio, other = self.amplitude_ratio, self.other_content
        inside = self.min_film_thickness.get("linear", 1.0) > 0
        return (not self.contact and ratio is not None and inside
                and self.linear_damping_ratio > 0
                and abs(ratio - 1.0) <= self.tolerance and other <= self.tolerance)

    @property
    def finding(self) -> str:
        """The result in words."""
        hz = self.speed / (2 * np.pi)
        if self.contact:
            return "; ".join(
                f"at {hz:.4g} Hz the {name} run stopped: the journal at node {e.node + 1} "
                f"touches its bore at t = {e.time:.4g} s (minimum film thickness "
                f"{e.film_thickness * 1e6:.3g} um, below {e.limit * 1e6:.3g} um)"
                for name, e in self.contact.items()) + "."
        ratio, other = self.amplitude_ratio, self.other_content
        words = (f"at {hz:.4g} Hz the nonlinear orbit is {ratio:.3f} times the linear "
                 f"one, its content other than +-1x {100 * other:.2g} % of 1x")
        h = self.min_film_thickness.get("linear")
        if h is not None and h <= 0:
            words += "; the linear orbit leaves the bore"
        if self.linear_damping_ratio <= 0:
            words += (f"; the linear model is unstable (damping ratio "
                      f"{self.linear_damping_ratio:.3g}): its orbit grows without bound")
        return words + ("; the linear model holds." if self.agrees
                        else "; the linear model does not describe the motion.")

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON: the measures, and each orbit's last
        revolution with its full-spectrum peaks."""
        runs = {}
        for name, r in self.results.items():
            o = r.orbit(self.node, self.revolutions)
            last = r.orbit(self.node, 1)
            runs[name] = {"amplitude": o.amplitude, "center": o.center.tolist(),
                          "peaks": {f"{k:+g}x": v for k, v in o.spectrum().peaks().items()},
                          "x": last.x.tolist(), "y": last.y.tolist(),
                          "steps_per_revolution": r.steps_per_revolution,
                          "duration": float(r.time[-1]), "elapsed": r.elapsed,
                          "film_solves": r.film_solves}
        return {"speed": self.speed, "speed_Hz": self.speed / (2 * np.pi),
                "node": self.node, "revolutions": self.revolutions, "runs": runs,
                "contact": {name: {"time": e.time, "node": e.node,
                                   "film_thickness": e.film_thickness, "limit": e.limit}
                            for name, e in self.contact.items()},
                "amplitude_ratio": self.amplitude_ratio,
                "other_content": self.other_content, "center_shift": self.center_shift,
                "min_film_thickness": self.min_film_thickness,
                "linear_damping_ratio": self.linear_damping_ratio,
                "periodicity": self.periodicity, "agrees": self.agrees,
                "finding": self.finding}

    def plot(self, ax=None):
        """Both orbits overlaid with the bore, and their full spectra
        (:func:`~stabkit.spectrum.plot_comparison`).

        Parameters
        ----------
        ax : sequence of matplotlib.axes.Axes, optional
            The orbit panel and one spectrum panel per orbit; a new figure by default.

        Returns
        -------
        ndarray or sequence of matplotlib.axes.Axes
            The panels drawn on: the orbits, then one spectrum per orbit.
        """
        import matplotlib.pyplot as plt

        orbits = self.orbits
        if not orbits:
            raise InputError(f"no orbit to plot at {self.speed / (2 * np.pi):.4g} Hz: "
                             f"{self.finding}")
        axes = ax
        if axes is None:
            _, axes = plt.subplots(1, len(orbits) + 1, figsize=(4.6 + 3.6 * len(orbits), 4.0),
                                   constrained_layout=True)
        # the bore where it is on the orbits' scale
        bore = self.geometry is not None and max(
            o.amplitude for o in orbits.values()) > _BORE_SCALE * self.geometry.clearance
        plot_comparison(orbits, clearance=bore, axes=axes)
        axes[0].set_title(f"{self.speed / (2 * np.pi):.4g} Hz, orbit at node {self.node + 1}",
                          fontsize=10)
        return axes


@dataclass(frozen=True, eq=False)
class NonlinearCheck:
    """The nonlinear check over speeds (module docstring).

    Attributes
    ----------
    points : tuple of SpeedCheck
        One per speed, in the order asked for.
    duration : float
        Simulated time of each run [s].
    tolerance : float
        Agreement tolerance [-] (module docstring).
    elapsed : float
        Wall time [s].
    """

    points: tuple[SpeedCheck, ...]
    duration: float
    tolerance: float = 0.1
    elapsed: float = field(default=0.0)

    def unsettled(self, limit: float = 0.01) -> list[SpeedCheck]:
        """Speeds whose nonlinear orbit changes by more than ``limit`` of its size over
        its last revolution [-]."""
        return [p for p in self.points if p.periodicity.get("nonlinear", 0.0) > limit]

    @property
    def agrees(self) -> bool:
        """Whether the linear model holds at every speed."""
        return all(p.agrees for p in self.points)

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON."""
        return {"duration": self.duration, "tolerance": self.tolerance,
                "elapsed": self.elapsed, "agrees": self.agrees,
                "points": [p.to_dict() for p in self.points]}

    def plot(self, ax=None):
        """One row per speed: the orbits and their full spectra.

        Parameters
        ----------
        ax : 2-D array of matplotlib.axes.Axes, optional
            One row per speed with a run that reached its end, 1 + (most runs at a speed)
            columns, as ``plt.subplots(rows, cols, squeeze=False)`` gives; a new figure by
            default.

        Returns
        -------
        ndarray of matplotlib.axes.Axes
            The 2-D array of panels drawn on (unused panels switched off).
        """
        import matplotlib.pyplot as plt

        rows = [p for p in self.points if p.results]
        if not rows:
            raise InputError("no run of the nonlinear check reached its end: "
                             + " ".join(p.finding for p in self.points))
        cols = 1 + max(len(p.results) for p in rows)
        axes = ax
        if axes is None:
            _, axes = plt.subplots(len(rows), cols, figsize=(4.6 + 3.6 * (cols - 1),
                                                             4.0 * len(rows)),
                                   constrained_layout=True, squeeze=False)
        for p, row in zip(rows, axes, strict=True):
            p.plot(ax=row[:1 + len(p.results)])
            for a in row[1 + len(p.results):]:
                a.set_axis_off()
        return axes


def _run(model: TransientModel, duration: float, linear: bool, simulate: dict
         ) -> TransientResult:
    """One run; a harmonic start that puts a journal of the nonlinear model into its bore
    (the linear orbit leaving it) falls back to a start from rest."""
    try:
        return model.simulate(duration, linear=linear, **simulate)
    except JournalContact as exc:
        if exc.time > 0 or simulate["start"] != "harmonic":
            raise
    return model.simulate(duration, linear=linear, **{**simulate, "start": "rest"})


def check_speed(model: TransientModel, duration: float, *, node: int | None = None,
                revolutions: int = 10, tolerance: float = 0.1,
                **simulate) -> SpeedCheck:
    """Run the linear and the nonlinear model at the model's speed and compare them.

    Parameters
    ----------
    model : TransientModel
        The rotor on its oil bearings at one speed.
    duration : float
        Simulated time of each run [s].
    node : int, optional
        Node of the orbits (from 0); the first bearing node by default.
    revolutions : int
        Revolutions at the end of each run that make the orbit.
    tolerance : float
        Agreement tolerance [-] (module docstring).
    **simulate
        Further arguments of :meth:`TransientModel.simulate` (``steps_per_revolution``,
        ``contact_limit``, ...); ``start`` is "harmonic" unless given, and a nonlinear run
        whose harmonic start would put a journal into its bore starts from rest
        (:attr:`TransientResult.start` says which).

    Returns
    -------
    SpeedCheck
    """
    tol = _positive("tolerance", tolerance, "-")
    j = model.bearing_nodes[0] if node is None else node
    if j not in range(model.rotor.n_nodes):
        raise InputError(f"node must be one of the rotor's nodes 0 to "
                         f"{model.rotor.n_nodes - 1}, got {shown(node)}.")
    whole = int(np.ceil(_positive("duration", duration, "s") * model.speed / (2 * np.pi)
                        - 1e-9))                 # simulate's whole revolutions
    if isinstance(revolutions, bool) or not isinstance(revolutions, (int, np.integer)) \
            or not 1 <= revolutions <= whole:
        raise InputError(f"revolutions: {shown(revolutions)} asked for, but {duration:g} s is "
                         f"{whole} revolutions at {model.speed / (2 * np.pi):.4g} Hz; "
                         f"expected an integer from 1 to {whole}.")
    simulate.setdefault("start", "harmonic")
    results, contact = {}, {}
    for name in _MODELS:
        try:
            results[name] = _run(model, duration, name == "linear", simulate)
        except JournalContact as exc:
            contact[name] = exc
    bearing = model.bearings.get(j)
    zeta = min(m.mode.damping_ratio for m in modes_on_films(model.rotor_on_films).modes)
    return SpeedCheck(model.speed, j, revolutions, results, contact,
                      getattr(bearing, "geometry", None), tol, zeta)


def nonlinear_check(models: Callable[[float], TransientModel], speeds: Sequence[float],
                    duration: float,
                    *, node: int | None = None, revolutions: int = 10,
                    tolerance: float = 0.1, **simulate) -> NonlinearCheck:
    """The nonlinear check of a flexible rotor on its oil bearings.

    Parameters
    ----------
    models : callable
        Speed [rad/s] -> the rotor on the nonlinear films of its bearings at that speed,
        integrated there (:meth:`stabkit.study.Study.transient_model` of a design with
        ``[shaft]``, on the film grid of its transient).
    speeds : sequence of float
        Shaft speeds [rad/s].
    duration : float
        Simulated time of each run [s].
    node : int, optional
        Node of the orbits (from 0); the first bearing node by default.
    revolutions : int
        Revolutions at the end of each run that make the orbit.
    tolerance : float
        Agreement tolerance [-] (module docstring).
    **simulate
        Further arguments of :meth:`TransientModel.simulate`.

    Returns
    -------
    NonlinearCheck
    """
    t0 = _time.perf_counter()
    points = tuple(check_speed(models(w), duration, node=node,
                               revolutions=revolutions, tolerance=tolerance, **simulate)
                   for w in speeds)
    return NonlinearCheck(points, float(duration), float(tolerance),
                          _time.perf_counter() - t0)
