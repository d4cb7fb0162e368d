"""The stability-threshold summary of a design: onset speed, whirl frequency, critical mode
and margin at the design speed, with the Campbell diagram and the root locus against speed.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 4.3 and Table 3
   (seed 002): threshold speed and whirl frequency of the spindle.
.. [2] D. E. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II (1983), eqs. 56-58 (seed 000): threshold of instability and whirl frequency.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .campbell import CampbellDiagram, campbell_diagram
from .errors import InputError, positive
from .speed import SpeedDependentSystem
from .stability import ModalAnalysis, Mode, ThresholdSpeed, modal_analysis

__all__ = ["ThresholdSummary", "threshold_summary", "describe_mode"]

_RPM = 30 / np.pi


def describe_mode(mode: Mode) -> str:
    """'forward whirl of the rotor (bush amplitude 0.35 of the rotor's)' and the like."""
    shape = mode.shape
    rotor = np.hypot(abs(shape.get("rotor_x", 0)), abs(shape.get("rotor_y", 0)))
    bush = np.hypot(abs(shape.get("bush_x", 0)), abs(shape.get("bush_y", 0)))
    whirl = f"{mode.whirl} whirl" if mode.whirl != "none" else "non-oscillating mode"
    if "bush_x" not in shape:
        return f"{whirl} of the rotor"
    if rotor >= bush:
        return f"{whirl} of the rotor (bush amplitude {bush / rotor:.2f} of the rotor's)"
    return f"{whirl} of the bush (rotor amplitude {rotor / bush:.2f} of the bush's)"


class OnsetMargin:
    """The margin and the onset lines of a threshold summary; the class using it has
    ``design_speed`` [rad/s], ``speed_range`` [rad/s] and ``threshold`` (ThresholdSpeed)."""

    @property
    def margin(self) -> float:
        """(onset speed - design speed) / design speed [-]; a lower bound
        (hi / design - 1) when no onset was found up to the top of the range."""
        onset = self.speed_range[1] if self.threshold.stable_range else self.threshold.speed
        return onset / self.design_speed - 1.0

    def onset_lines(self, critical_mode: str) -> list[str]:
        """Onset speed, whirl frequency, the critical mode (described) and the margin, as
        text lines."""
        th, rpm = self.threshold, _RPM
        if th.stable_range:
            return [f"onset speed: none in the range (stable up to "
                    f"{self.speed_range[1] * rpm:,.0f} rpm)",
                    f"margin: more than {100 * self.margin:.1f} % above the design speed"]
        word = "above" if self.margin >= 0 else "BELOW"
        return [f"onset speed: {th.speed * rpm:,.0f} rpm",
                f"whirl frequency: {th.whirl_freq / (2 * np.pi):,.1f} Hz "
                f"({th.whirl_ratio:.3f} x speed)",
                f"critical mode: {critical_mode}",
                f"margin: onset {abs(100 * self.margin):.1f} % {word} the design speed"]


@dataclass(frozen=True)
class ThresholdSummary(OnsetMargin):
    """Is the design stable at its speed, and how far is it from the threshold?

    Attributes
    ----------
    design_speed : float
        Operating speed [rad/s].
    speed_range : (float, float)
        Speeds searched [rad/s].
    threshold : ThresholdSpeed
        Onset of instability in the range (``stable_range`` when there is none).
    design_modes : ModalAnalysis
        Modes at the design speed.
    campbell : CampbellDiagram
        Rotor and bush modes against speed.
    film_solves : int
        Films solved (the rest came from the cache).
    elapsed : float
        Wall time [s].

    Examples
    --------
    The summary of a design's threshold, from its study:

    >>> from stabkit.examples import bundled_example
    >>> study = Study(load_design(bundled_example("oil_two_axial_groove")))
    >>> study.threshold(campbell_points=5).stable_at_design_speed
    True
    """

    design_speed: float
    speed_range: tuple[float, float]
    threshold: ThresholdSpeed
    design_modes: ModalAnalysis
    campbell: CampbellDiagram
    film_solves: int
    elapsed: float

    @property
    def stable_at_design_speed(self) -> bool:
        """True when every mode is damped at the design speed."""
        return self.design_modes.stable

    def lines(self) -> list[str]:
        """The summary as text lines."""
        th, rpm = self.threshold, _RPM
        out = [f"design speed: {self.design_speed * rpm:,.0f} rpm; searched "
               f"{self.speed_range[0] * rpm:,.0f} to {self.speed_range[1] * rpm:,.0f} rpm"]
        out += self.onset_lines("" if th.stable_range else describe_mode(th.mode))
        out.append(th.search_line())
        ls = self.design_modes.least_stable
        out.append(f"at the design speed: least-stable mode {ls}; "
                   + ("stable" if self.stable_at_design_speed else "UNSTABLE"))
        return out

    def to_dict(self) -> dict:
        """Plain-Python form for JSON (speeds in rpm, frequencies in Hz)."""
        th = self.threshold
        return {
            "design_speed_rpm": self.design_speed * _RPM,
            "speed_range_rpm": [v * _RPM for v in self.speed_range],
            "onset_speed_rpm": None if th.stable_range else th.speed * _RPM,
            "whirl_frequency_Hz": None if th.stable_range else th.whirl_freq / (2 * np.pi),
            "whirl_ratio": None if th.stable_range else th.whirl_ratio,
            "critical_mode": None if th.stable_range else {**th.mode.to_dict(),
                                                          "description":
                                                          describe_mode(th.mode)},
            "margin": self.margin, "margin_is_lower_bound": th.stable_range,
            "search": th.search_dict(),
            "stable_at_design_speed": self.stable_at_design_speed,
            "design_modes": self.design_modes.to_dict(),
            "campbell": self.campbell.to_dict(),
            "film_solves": self.film_solves, "elapsed_s": self.elapsed,
        }

    def plot(self, ax=None):
        """Campbell diagram and root locus against speed side by side.

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            The Campbell panel and the root-locus panel; a new figure by default.

        Returns
        -------
        ndarray or sequence of matplotlib.axes.Axes
            The two panels drawn on (Campbell diagram, root locus).
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(1, 2, figsize=(13, 4.5), layout="constrained")
        a, b = ax
        self.campbell.plot(ax=a).axvline(self.design_speed * _RPM, color="0.4", lw=0.8)
        self.campbell.root_locus().plot(ax=b)
        return ax


def threshold_summary(system: SpeedDependentSystem, design_speed: float,
                      speed_range=None, points: int = 8, campbell_points: int = 25
                      ) -> ThresholdSummary:
    """Onset speed, whirl frequency, critical mode and margin of a design.

    Parameters
    ----------
    system : SpeedDependentSystem
        Rotor, bearing (film solved at each speed), bush and support.
    design_speed : float
        Operating speed [rad/s].
    speed_range : (float, float), optional
        Speeds to search [rad/s]; default 0.05 to 3 times the design speed.
    points : int
        Starting grid of the threshold search.
    campbell_points : int
        Speeds of the Campbell diagram (linearly spaced over the range, with the threshold
        and the design speed added).

    Returns
    -------
    ThresholdSummary

    Examples
    --------
    Oil whip of a heavy rotor on a plain bearing: the onset at a whirl of half the speed.

    >>> bearing = JournalBearing(BearingGeometry.plain(0.05, 0.1, 100e-6), Oil.iso_vg(32),
    ...                          grid=(48, 4))
    >>> system = SpeedDependentSystem(bearing, 50.0, load=(0.0, -2000.0))
    >>> summary = threshold_summary(system, 300.0, (50.0, 3000.0), campbell_points=5)
    >>> summary.stable_at_design_speed, round(summary.threshold.whirl_ratio, 1)
    (True, 0.5)
    """
    t0 = time.perf_counter()
    w = positive("design speed", design_speed, "rad/s")
    lo, hi = (0.05 * w, 3.0 * w) if speed_range is None else (float(v) for v in speed_range)
    if int(campbell_points) != campbell_points or campbell_points < 2:
        raise InputError(f"campbell_points must be an integer >= 2, got {campbell_points}.")
    solves = system.cache.solves
    onset = system.threshold((lo, hi), points=points)
    modes = modal_analysis(system.at(w).model())
    extra = [w] + ([] if onset.stable_range else [onset.speed])
    speeds = np.unique(np.concatenate([np.linspace(lo, hi, int(campbell_points)), extra]))
    campbell = campbell_diagram(system.at, speeds, onset)
    return ThresholdSummary(w, (lo, hi), onset, modes, campbell,
                            system.cache.solves - solves, time.perf_counter() - t0)
