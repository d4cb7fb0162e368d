"""Orbits and their full spectrum: the forward and backward whirl in a journal's motion.

An orbit is the path (x(t), y(t)) of a shaft centre in the plane of a node, with the shaft
turning from x towards y (:mod:`stabkit.fe`). Its full spectrum is the discrete Fourier
transform of the complex signal z = x + i y: a positive frequency is a forward (x -> y)
circular component, a negative one a backward component. An ellipse traversed once per
revolution is the sum of a forward circle at +1x and a backward one at -1x; harmonics of a
non-elliptical, periodic orbit appear at +-2x, +-3x, ... (Viana et al. 2022, section 3.2).

Scaling and window
------------------
Amplitudes are the radii of the circular components: for N samples z_n and a window w_n,

    Z_k = sum_n w_n z_n exp(-2 pi i k n / N) / sum_n w_n,

so z = r exp(i 2 pi f t) gives |Z| = r at +f and 0 at -f, and the ellipse x = a cos(wt),
y = b sin(wt) gives (a + b)/2 forward and |a - b|/2 backward. The default window is
rectangular: an orbit taken over a whole number of revolutions (as
:meth:`stabkit.transient.TransientResult.orbit` does) puts every harmonic of the speed
exactly on a bin, where the rectangular window has no leakage and no amplitude error. For
signals with components that are not harmonics of the record length (oil whirl, a record
of arbitrary length) the Hann window bounds the leakage, its amplitude falling by at most
15.1 % (1.42 dB) between bins (scalloping; 36 % for the rectangular window). The mean (the
orbit's centre) is taken out before the transform and kept as :attr:`FullSpectrum.mean`.

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   sections 3.1-3.2 (orbits, DFT full spectrum, Tables 1-4).
.. [2] P. Goldman, A. Muszynska, "Application of full spectrum to rotating machinery
   diagnostics", Orbit (Bently Nevada) 20 (1999) 17-21.
.. [3] F. J. Harris, "On the use of windows for harmonic analysis with the discrete Fourier
   transform", Proc. IEEE 66 (1978) 51-83.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from .errors import InputError, shown

__all__ = ["FullSpectrum", "Orbit", "full_spectrum", "plot_comparison"]

_WINDOWS = ("rectangular", "hann")
_STYLES = ("-", "--", "-.", ":")
_GREYS = ("k", "0.45", "0.25", "0.6")


def _signal(time, x, y) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Uniformly sampled, finite (t, x, y) of equal length (InputError otherwise)."""
    t, x, y = (np.asarray(a, dtype=float) for a in (time, x, y))
    if t.ndim != 1 or t.size < 4 or x.shape != t.shape or y.shape != t.shape:
        raise InputError(f"time, x and y must be 1-D arrays of one length (at least 4 "
                         f"samples), got shapes {t.shape}, {x.shape}, {y.shape}.")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise InputError("time, x and y must be finite.")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
        raise InputError("the full spectrum needs uniformly sampled, increasing times "
                         "(equal steps to 1e-6).")
    return t, x, y


def _speed(speed) -> float | None:
    if speed is None:
        return None
    s = float(speed)
    if not (np.isfinite(s) and s > 0):
        raise InputError(f"speed must be a finite positive number [rad/s], got {shown(speed)}.")
    return s


@dataclass(frozen=True, eq=False)
class FullSpectrum:
    """Full spectrum of an orbit (module docstring for the scaling).

    Attributes
    ----------
    frequencies : ndarray (N,)
        Frequencies in increasing order [Hz]; positive: forward whirl, negative: backward.
    amplitudes : ndarray (N,)
        Radius of the circular component at each frequency [m].
    phases : ndarray (N,)
        Its phase at the first sample [rad].
    speed : float or None
        Shaft speed [rad/s] for orders (multiples of the running speed).
    window : str
        "rectangular" or "hann".
    mean : complex
        Orbit centre x + i y, taken out before the transform [m].
    duration : float
        Length of the record N dt [s].
    label : str
        Name for plots.

    Examples
    --------
    A forward circular orbit at the shaft speed is order +1 only:

    >>> t = np.arange(256) / 256
    >>> s = full_spectrum(t, np.cos(2 * np.pi * 4 * t), np.sin(2 * np.pi * 4 * t),
    ...                   speed=2 * np.pi * 4)
    >>> round(s.amplitude(1), 12), round(s.amplitude(-1), 12)
    (1.0, 0.0)
    """

    frequencies: np.ndarray
    amplitudes: np.ndarray
    phases: np.ndarray
    speed: float | None
    window: str
    mean: complex
    duration: float
    label: str = ""

    @property
    def resolution(self) -> float:
        """Bin width 1 / duration [Hz]."""
        return 1.0 / self.duration

    @property
    def orders(self) -> np.ndarray:
        """Frequencies as multiples of the running speed [-] (needs the speed)."""
        if self.speed is None:
            raise InputError("orders need the shaft speed: give speed to full_spectrum.")
        return self.frequencies / (self.speed / (2 * np.pi))

    def amplitude(self, order: float) -> float:
        """Amplitude at ``order`` x the running speed (the nearest bin) [m].

        Parameters
        ----------
        order : float
            Multiple of the running speed, negative for backward whirl (e.g. -1 for -1x).
        """
        target = order * self._running_frequency()
        k = int(np.argmin(np.abs(self.frequencies - target)))
        if abs(self.frequencies[k] - target) > 0.5 * self.resolution + 1e-9 * abs(target):
            raise InputError(f"order {order:g} lies outside the spectrum (up to "
                             f"{np.abs(self.frequencies).max():.6g} Hz).")
        return float(self.amplitudes[k])

    def peaks(self, orders: Sequence[float] = (-3, -2, -1, 1, 2, 3)) -> dict[float, float]:
        """Amplitudes at the given orders, as in Tables 1-4 of Viana et al. (2022) [m]."""
        return {float(o): self.amplitude(o) for o in orders}

    def _running_frequency(self) -> float:
        if self.speed is None:
            raise InputError("orders need the shaft speed: give speed to full_spectrum.")
        return self.speed / (2 * np.pi)

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON."""
        out = {"label": self.label, "window": self.window, "duration": self.duration,
               "speed": self.speed, "mean": [self.mean.real, self.mean.imag],
               "frequencies": self.frequencies.tolist(),
               "amplitudes": self.amplitudes.tolist(), "phases": self.phases.tolist()}
        if self.speed is not None:
            out["peaks"] = {f"{o:+g}x": a for o, a in self.peaks().items()}
        return out

    def plot(self, ax=None, max_order: float = 5.0, floor: float = 1e-3):
        """Stem plot of the forward (solid) and backward (dashed) components.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure by default.
        max_order : float
            Largest |order| shown when the speed is known (otherwise the whole range).
        floor : float
            Components below ``floor`` times the largest are left out [-].

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 3.5))
        x = self.orders if self.speed is not None else self.frequencies
        keep = self.amplitudes >= floor * max(self.amplitudes.max(), 1e-300)
        if self.speed is not None:
            keep &= np.abs(x) <= max_order + 0.5
        a = self.amplitudes * 1e6
        for sel, style, marker, name in ((x >= 0, "-", "o", "forward (> 0)"),
                                         (x < 0, "--", "s", "backward (< 0)")):
            s = keep & sel
            if s.any():
                ax.vlines(x[s], 0, a[s], colors="k", linestyles=style, lw=1.2, label=name)
                ax.plot(x[s], a[s], marker, color="k", ms=3,
                        mfc="k" if marker == "o" else "white")
        ax.axvline(0, color="0.7", lw=0.6)
        if self.speed is not None:
            ax.set_xlim(-max_order - 0.5, max_order + 0.5)
            ax.set_xticks(np.arange(-int(max_order), int(max_order) + 1))
            ax.set_xlabel("frequency [× running speed]")
        else:
            ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("amplitude [µm]")
        ax.set_ylim(bottom=0)
        if self.label:
            ax.set_title(self.label, fontsize=10)
        ax.legend(fontsize=8)
        return ax


def full_spectrum(time, x, y, speed: float | None = None, window: str = "rectangular",
                  label: str = "") -> FullSpectrum:
    """Full spectrum of the orbit (x(t), y(t)).

    Parameters
    ----------
    time : array_like (N,)
        Uniformly spaced sample times [s].
    x, y : array_like (N,)
        Orbit coordinates [m] (y 90 degrees ahead of x in the direction of rotation).
    speed : float, optional
        Shaft speed [rad/s], to express frequencies as orders.
    window : {"rectangular", "hann"}
        Rectangular for records of a whole number of revolutions (exact amplitudes at the
        harmonics), Hann otherwise (module docstring).
    label : str
        Name for plots.

    Returns
    -------
    FullSpectrum

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(256) / 256
    >>> s = full_spectrum(t, 2 * np.cos(2 * np.pi * 4 * t), np.sin(2 * np.pi * 4 * t),
    ...                   speed=2 * np.pi * 4)
    >>> round(s.amplitude(1), 12), round(s.amplitude(-1), 12)
    (1.5, 0.5)
    """
    t, x, y = _signal(time, x, y)
    if window not in _WINDOWS:
        raise InputError(f"window must be one of {_WINDOWS}, got {window!r}.")
    n = t.size
    dt = (t[-1] - t[0]) / (n - 1)
    z = x + 1j * y
    mean = complex(z.mean())
    w = np.ones(n) if window == "rectangular" else np.hanning(n + 1)[:-1]   # periodic Hann
    Z = np.fft.fftshift(np.fft.fft((z - mean) * w)) / w.sum()
    f = np.fft.fftshift(np.fft.fftfreq(n, dt))
    return FullSpectrum(f, np.abs(Z), np.angle(Z), _speed(speed), window, mean, n * dt,
                        label)


@dataclass(frozen=True, eq=False)
class Orbit:
    """The path of a shaft centre in the plane of a node.

    Attributes
    ----------
    time : ndarray (N,)
        Uniform sample times [s].
    x, y : ndarray (N,)
        Coordinates of the shaft centre, from the bearing centre at a bearing node [m].
    speed : float or None
        Shaft speed [rad/s].
    node : int or None
        FE node of the orbit.
    boundary : ndarray (k, 2) or None
        Where the journal centre would touch the bore, as a closed polygon [m] (the
        clearance circle of a plain bore, the lobed outline of a lobed one).
    label : str
        Name for plots (e.g. "linear", "nonlinear").

    Examples
    --------
    >>> t = np.arange(256) / 256
    >>> orbit = Orbit(t, 2e-6 * np.cos(2 * np.pi * 4 * t), 1e-6 * np.sin(2 * np.pi * 4 * t),
    ...               speed=2 * np.pi * 4)
    >>> round(orbit.spectrum().amplitude(1) * 1e6, 12), round(orbit.spectrum().amplitude(-1) * 1e6, 12)
    (1.5, 0.5)
    """

    time: np.ndarray
    x: np.ndarray
    y: np.ndarray
    speed: float | None = None
    node: int | None = None
    boundary: np.ndarray | None = field(default=None, repr=False)
    label: str = ""

    def __post_init__(self) -> None:
        t, x, y = _signal(self.time, self.x, self.y)
        for name, v in (("time", t), ("x", x), ("y", y)):
            object.__setattr__(self, name, v)
        object.__setattr__(self, "speed", _speed(self.speed))

    @property
    def center(self) -> np.ndarray:
        """Mean position (x, y) [m]."""
        return np.array([self.x.mean(), self.y.mean()])

    @property
    def amplitude(self) -> float:
        """Largest distance from the centre [m]."""
        return float(np.hypot(self.x - self.x.mean(), self.y - self.y.mean()).max())

    @property
    def periodicity(self) -> float:
        """How far the last revolution is from the one before, max |z(t) - z(t - T)|, over
        the orbit's amplitude [-]: 0 for a settled synchronous orbit (needs the speed and
        two revolutions)."""
        if self.speed is None:
            raise InputError("the periodicity of an orbit needs the shaft speed.")
        dt = (self.time[-1] - self.time[0]) / (self.time.size - 1)
        per = 2 * np.pi / self.speed / dt
        n = round(per)
        if abs(per - n) > 1e-6 * per or 2 * n > self.time.size:
            raise InputError("the periodicity needs two revolutions of a whole number of "
                             "samples each.")
        z = self.x + 1j * self.y
        return float(np.abs(z[-n:] - z[-2 * n:-n]).max() / max(self.amplitude, 1e-300))

    def spectrum(self, window: str = "rectangular") -> FullSpectrum:
        """Full spectrum of the orbit (:func:`full_spectrum`)."""
        return full_spectrum(self.time, self.x, self.y, self.speed, window, self.label)

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON."""
        return {"label": self.label, "node": self.node, "speed": self.speed,
                "time": self.time.tolist(), "x": self.x.tolist(), "y": self.y.tolist(),
                "center": self.center.tolist(), "amplitude": self.amplitude}

    def plot(self, ax=None, clearance: bool = False, style: str = "-", color: str = "k"):
        """The orbit in the x-y plane, equal scales, in micrometres.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure by default.
        clearance : bool
            Also draw :attr:`boundary` (where the journal would touch the bore).
        style, color : str
            Line style and colour.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(4.8, 4.8))
        ax.plot(self.x * 1e6, self.y * 1e6, style, color=color, lw=1.0,
                label=self.label or None)
        ax.plot(self.x[-1] * 1e6, self.y[-1] * 1e6, "o", color=color, ms=3)
        if clearance and self.boundary is not None:
            b = np.vstack([self.boundary, self.boundary[:1]]) * 1e6
            ax.plot(b[:, 0], b[:, 1], color="0.6", lw=0.8, label="bore (journal contact)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [µm]")
        ax.set_ylabel("y [µm]")
        if self.node is not None:
            ax.set_title(f"orbit at node {self.node}", fontsize=10)
        if self.label or (clearance and self.boundary is not None):
            ax.legend(fontsize=8)
        return ax


def plot_comparison(orbits: Mapping[str, Orbit], clearance: bool = False,
                    max_order: float = 4.0, axes=None):
    """Orbits overlaid and their full spectra side by side (e.g. linear and nonlinear), in
    the manner of Viana et al. (2022), Figs. 5-12.

    Parameters
    ----------
    orbits : mapping str -> Orbit
        Orbits by label, drawn in order (solid, dashed, ...).
    clearance : bool
        Draw the bore boundary of the first orbit that has one.
    max_order : float
        Largest |order| in the spectra.
    axes : sequence of matplotlib.axes.Axes, optional
        The orbit panel and one spectrum panel per orbit, e.g. a row of a larger figure;
        a new figure by default.

    Returns
    -------
    matplotlib.figure.Figure
        The orbit panel first, then one full-spectrum panel per orbit (common scale).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> t = np.arange(256) / 256
    >>> orbit = Orbit(t, np.cos(2 * np.pi * 4 * t), np.sin(2 * np.pi * 4 * t), speed=8 * np.pi)
    >>> fig = plot_comparison({"linear": orbit, "nonlinear": orbit})
    >>> len(fig.axes)
    3
    """
    import matplotlib.pyplot as plt

    if not orbits:
        raise InputError("plot_comparison needs at least one orbit.")
    n = len(orbits)
    if axes is None:
        _, axes = plt.subplots(1, n + 1, figsize=(4.6 + 3.6 * n, 4.0),
                               constrained_layout=True)
    elif len(axes) != n + 1:
        raise InputError(f"plot_comparison needs {n + 1} axes for {n} orbits, got "
                         f"{len(axes)}.")
    drawn = False
    spectra = []
    for k, (label, orbit) in enumerate(orbits.items()):
        orbit = _relabel(orbit, label)
        show = clearance and not drawn and orbit.boundary is not None
        orbit.plot(axes[0], clearance=show, style=_STYLES[k % 4], color=_GREYS[k % 4])
        drawn |= show
        spectra.append(orbit.spectrum())
    top = max(s.amplitudes.max() for s in spectra) * 1e6 * 1.08
    for ax, s in zip(axes[1:], spectra, strict=True):
        s.plot(ax, max_order=max_order)
        ax.set_ylim(0, top)
    return axes[0].figure


def _relabel(orbit: Orbit, label: str) -> Orbit:
    return Orbit(orbit.time, orbit.x, orbit.y, orbit.speed, orbit.node, orbit.boundary,
                 label)
