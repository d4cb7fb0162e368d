"""Campbell diagrams and root loci: the modes of a rotor-bearing system against speed or
against one support parameter.

* :func:`campbell_diagram`: damped frequency of every rotor and bush mode against speed, with
  the damping ratio or logarithmic decrement as colour, and the root locus against speed.
* :func:`support_root_locus`: the eigenvalues against the support stiffness or damping, on
  the affine structure A0 + k_e A1 + c_e A2 of :class:`~stabkit.models.AffineSupportModel`
  (one python-control build for the whole sweep). python-control's own root locus varies
  a feedback gain of a single-input system; these loci use its data object
  (:class:`control.PoleZeroData`) and its pole-zero axes instead.

Modes of a frequency-dependent film model (the relaxation states of its Maxwell elements)
are left out of both: the rotor and bush modes are those whose eigenvectors lie mostly in
the rotor and bush displacements.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3 (seed 002):
   the least-stable mode against the support parameters.
.. [2] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), section 3.6: Campbell diagrams and
   root loci against speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from .errors import InputError
from .models import AffineSupportModel, RotorBearingSystem
from .progress import progress
from .stability import ThresholdSpeed, damping_ratio

__all__ = ["CampbellDiagram", "RootLocus", "campbell_diagram", "support_root_locus"]

_MECHANICAL = ("rotor_x", "rotor_y", "bush_x", "bush_y")
_VELOCITIES = ("rotor_vx", "rotor_vy", "bush_vx", "bush_vy")
_RPM = 30 / np.pi


def mechanical_eigenvalues(A: np.ndarray, labels: list[str]) -> np.ndarray:
    """Eigenvalues (Im s >= 0) of the rotor and bush modes of a state matrix.

    Of the eigenvalues with Im(s) >= 0, the n with the largest share of the rotor and bush
    displacements in their eigenvector are kept, n being the number of those displacements
    (two per mass: one forward and one backward whirl mode each); the share is taken among
    all displacement-like states (the rotor and bush displacements and the deflections of
    the Maxwell elements of a fitted film or support).

    Parameters
    ----------
    A : ndarray (n, n)
        State matrix.
    labels : list of str
        Its state names (``rotor_x``, ``bush_vy``, ...).

    Returns
    -------
    ndarray (n,), complex
    """
    mech = [i for i, name in enumerate(labels) if name in _MECHANICAL]
    disp = [i for i, name in enumerate(labels) if name not in _VELOCITIES]
    w, V = np.linalg.eig(np.asarray(A, dtype=float))
    upper = np.flatnonzero(w.imag >= -1e-12 * np.abs(w).max())
    power = np.abs(V[:, upper]) ** 2
    share = power[mech].sum(axis=0) / power[disp].sum(axis=0)
    return w[upper[np.argsort(-share, kind="stable")[:len(mech)]]]


@dataclass(frozen=True)
class RootLocus:
    """Eigenvalues of the rotor and bush modes against one parameter.

    Attributes
    ----------
    parameter : str
        What varies ("speed", "support stiffness", "support damping").
    unit : str
        Its unit ("rpm", "N/m", "N s/m").
    values : ndarray (n,)
        The parameter values, in ``unit``.
    loci : ndarray (n, m), complex
        Eigenvalues at each value [rad/s], conjugates included.
    design : float or None
        The design value of the parameter, marked on the plot.

    Examples
    --------
    >>> locus = RootLocus("damping", "N s/m", np.array([1.0, 10.0]),
    ...                   np.array([[-1 + 5j], [-3 + 5j]]))
    >>> sorted(locus.to_dict())[:4]
    ['design', 'imag', 'parameter', 'real']
    """

    parameter: str
    unit: str
    values: np.ndarray
    loci: np.ndarray
    design: float | None = None

    def data(self) -> ct.PoleZeroData:
        """The loci as python-control's pole-zero data (eigenvalues in Hz)."""
        loci = self.loci / (2 * np.pi)
        return ct.PoleZeroData(loci[0], np.zeros(0), self.values, loci,
                               sysname=f"{self.parameter} [{self.unit}]")

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"parameter": self.parameter, "unit": self.unit,
                "values": self.values.tolist(),
                "real": self.loci.real.tolist(), "imag": self.loci.imag.tolist(),
                "design": self.design}

    def plot(self, ax=None):
        """The loci on python-control's pole-zero axes (Hz), start and end marked.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 4.5))
        ct.pole_zero_plot(self.data(), ax=ax, interactive=False, title="",
                          legend_loc=False, color="k")
        s = self.loci / (2 * np.pi)

        def value(v: float) -> str:
            return f"{v:,.0f}" if self.unit == "rpm" else f"{v:.4g}"

        marks = [ax.plot(s[0].real, s[0].imag, "x", color="k", ms=7, ls="none",
                         label=f"{self.parameter} = {value(self.values[0])} {self.unit}")[0],
                 ax.plot(s[-1].real, s[-1].imag, "s", mfc="none", color="k", ms=6,
                         ls="none",
                         label=f"{self.parameter} = {value(self.values[-1])} {self.unit}")[0]]
        if self.design is not None and self.values[0] <= self.design <= self.values[-1]:
            i = int(np.argmin(np.abs(self.values - self.design)))
            marks.append(ax.plot(s[i].real, s[i].imag, "o", color="k", ms=5, ls="none",
                                 label=f"design, {value(self.design)} {self.unit}")[0])
        ax.axvline(0, color="0.3", lw=0.8)
        ax.axis("auto")
        ax.set_xlabel("real part / 2π [Hz]")
        ax.set_ylabel("imaginary part / 2π [Hz]")
        ax.set_title(f"root locus against {self.parameter}")
        ax.legend(handles=marks, fontsize=8, loc="best")
        return ax


@dataclass(frozen=True)
class CampbellDiagram:
    """Rotor and bush modes against speed.

    Attributes
    ----------
    speeds : ndarray (n,)
        Speeds [rad/s].
    eigenvalues : ndarray (n, m), complex
        Eigenvalues of the rotor and bush modes with Im(s) >= 0 at each speed [rad/s].
    threshold : ThresholdSpeed or None
        The onset of instability, marked on the plot when given.

    Examples
    --------
    Eigenvalues against speed; a root crossing the imaginary axis changes the sign of its
    damping ratio:

    >>> c = CampbellDiagram(np.array([0.0, 100.0]), np.array([[-1 + 10j], [1 + 10j]]))
    >>> c.damping_ratios.ravel().round(4)
    array([ 0.0995, -0.0995])
    """

    speeds: np.ndarray
    eigenvalues: np.ndarray
    threshold: ThresholdSpeed | None = None

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies [Hz]."""
        return self.eigenvalues.imag / (2 * np.pi)

    @property
    def damping_ratios(self) -> np.ndarray:
        """Damping ratios -Re s / |s| [-]."""
        return damping_ratio(self.eigenvalues)

    @property
    def log_decrements(self) -> np.ndarray:
        """Logarithmic decrements -2 pi Re s / Im s [-] (inf for a real eigenvalue)."""
        s = self.eigenvalues
        with np.errstate(divide="ignore"):
            return np.where(np.abs(s.imag) > 0, -2 * np.pi * s.real / np.abs(s.imag), np.inf)

    def root_locus(self) -> RootLocus:
        """The same eigenvalues as a root locus against speed (rpm)."""
        s = self.eigenvalues
        return RootLocus("speed", "rpm", self.speeds * _RPM,
                         np.concatenate([s, s.conj()], axis=1))

    def to_dict(self) -> dict:
        """Plain-Python form for JSON; ``overdamped`` is True where the eigenvalue is real
        (a non-oscillating mode), whose log decrement is None."""
        return {"speeds_rpm": (self.speeds * _RPM).tolist(),
                "frequencies_Hz": self.frequencies.tolist(),
                "damping_ratios": self.damping_ratios.tolist(),
                "log_decrements": np.where(np.isfinite(self.log_decrements),
                                           self.log_decrements, None).tolist(),
                "overdamped": (self.eigenvalues.imag == 0).tolist()}

    def plot(self, ax=None, colour: str = "log_decrement"):
        """Frequencies against speed, coloured by the log decrement or the damping ratio.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
        colour : {"log_decrement", "damping_ratio"}

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt
        from matplotlib.colors import TwoSlopeNorm
        from matplotlib.ticker import FuncFormatter, MaxNLocator

        if colour not in ("log_decrement", "damping_ratio"):
            raise InputError(f"colour must be \"log_decrement\" or \"damping_ratio\", got "
                             f"{colour!r}.")
        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 4.5))
        value = self.log_decrements if colour == "log_decrement" else self.damping_ratios
        rpm = np.broadcast_to((self.speeds * _RPM)[:, None], value.shape)
        osc = np.isfinite(value) & (self.frequencies > 0)
        v = value[osc]
        # colour scale: symmetric about zero, saturating at log decrement 1 (damping ratio
        # 0.16) so that the modes near the threshold stand out
        clip = 1.0 if colour == "log_decrement" else 0.16
        norm = TwoSlopeNorm(vcenter=0.0, vmin=-clip, vmax=clip)
        for k in range(value.shape[1]):
            ax.plot(rpm[:, k], np.where(osc[:, k], self.frequencies[:, k], np.nan),
                    color="0.75", lw=0.8, zorder=1)
        sc = ax.scatter(rpm[osc], self.frequencies[osc], c=np.clip(v, -clip, clip),
                        cmap="coolwarm_r", norm=norm, s=14, edgecolors="k",
                        linewidths=0.3, zorder=2)
        top = np.nanmax(np.where(osc, self.frequencies, np.nan)) if osc.any() else 1.0
        x = self.speeds * _RPM
        ax.plot(x, x / 60, "k--", lw=0.8, label="1x")
        ax.plot(x, x / 120, "k:", lw=0.8, label="0.5x")
        ax.set_ylim(0, 1.1 * top)
        ax.xaxis.set_major_locator(MaxNLocator(nbins=5))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))
        th = self.threshold
        if th is not None and not th.stable_range:
            ax.plot(th.speed * _RPM, th.whirl_freq / (2 * np.pi), "*", color="k", ms=12,
                    label=f"onset {th.speed * _RPM:,.0f} rpm, "
                          f"{th.whirl_freq / (2 * np.pi):,.0f} Hz")
        name = "log decrement" if colour == "log_decrement" else "damping ratio"
        plt.colorbar(sc, ax=ax, label=f"{name} [-] (negative: unstable)")
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("damped natural frequency [Hz]")
        ax.set_title("Campbell diagram")
        ax.legend(fontsize=8, loc="upper left")
        return ax


def _speeds(speeds) -> np.ndarray:
    w = np.asarray(speeds, dtype=float)
    if w.ndim != 1 or w.size < 2 or not np.all(np.isfinite(w)) or np.any(w <= 0) \
            or np.any(np.diff(w) <= 0):
        raise InputError("speeds must be at least two finite, positive, increasing values "
                         "in rad/s.")
    return w


def campbell_diagram(system_at, speeds, threshold: ThresholdSpeed | None = None
                     ) -> CampbellDiagram:
    """Rotor and bush modes at each of a set of speeds.

    Parameters
    ----------
    system_at : callable
        speed [rad/s] -> RotorBearingSystem (e.g. :meth:`SpeedDependentSystem.at`).
    speeds : array_like
        Increasing speeds [rad/s].
    threshold : ThresholdSpeed, optional
        The onset of instability, to mark.

    Returns
    -------
    CampbellDiagram

    Examples
    --------
    >>> def system_at(speed):
    ...     film = FilmCoefficients.isotropic(k_direct=1e6, k_cross=0.5 * 200.0 * speed,
    ...                                       c_direct=200.0)
    ...     return RotorBearingSystem(1.0, film)
    >>> c = campbell_diagram(system_at, np.linspace(100.0, 3000.0, 5))
    >>> c.frequencies.shape[0], bool(c.damping_ratios[-1].min() < 0 < c.damping_ratios[0].min())
    (5, True)
    """
    w = _speeds(speeds)
    rows = []
    for speed in progress(w, "Campbell diagram"):
        model = system_at(speed).model()
        s = mechanical_eigenvalues(model.A, list(model.state_labels))
        rows.append(s[np.argsort(s.imag)])
    return CampbellDiagram(w, np.array(rows), threshold)


def support_root_locus(system: RotorBearingSystem, parameter: str, values) -> RootLocus:
    """Eigenvalues against the support stiffness or damping, the other held at its design
    value.

    Parameters
    ----------
    system : RotorBearingSystem
        Rotor, film, bush and support (the design point).
    parameter : {"stiffness", "damping"}
        Which support parameter varies.
    values : array_like
        Its values [N/m] or [N s/m], at least two, finite and non-negative.

    Returns
    -------
    RootLocus

    Examples
    --------
    The eigenvalues as the support damping moves:

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> spindle = RotorBearingSystem(3.335e-3, film, bush_mass=0.74e-3,
    ...                              support_stiffness=0.04e6, support_damping=17.0)
    >>> locus = support_root_locus(spindle, "damping", np.geomspace(1.0, 100.0, 4))
    >>> locus.loci.shape[0]
    4
    """
    if parameter not in ("stiffness", "damping"):
        raise InputError(f"parameter must be \"stiffness\" or \"damping\", got "
                         f"{parameter!r}.")
    v = np.asarray(values, dtype=float)
    if v.ndim != 1 or v.size < 2 or not np.all(np.isfinite(v)) or np.any(v < 0):
        raise InputError(f"support {parameter} values must be at least two finite, "
                         f"non-negative numbers.")
    if system.rigid_support or not isinstance(system.support_stiffness, np.ndarray):
        raise InputError("a support root locus needs a bush on a support of constant "
                         "stiffness and damping.")
    model = AffineSupportModel.from_system(system)
    k0 = float(0.5 * np.trace(system.support_stiffness))
    c0 = float(0.5 * np.trace(system.support_damping))
    k, c = (v, np.full_like(v, c0)) if parameter == "stiffness" else (np.full_like(v, k0), v)
    unit = "N/m" if parameter == "stiffness" else "N s/m"
    loci = []
    for kv, cv in zip(k, c, strict=True):
        s = mechanical_eigenvalues(model.A0 + kv * model.A1 + cv * model.A2,
                                   model.state_labels)
        loci.append(np.concatenate([s, s.conj()]))
    return RootLocus(f"support {parameter}", unit, v, np.array(loci),
                     k0 if parameter == "stiffness" else c0)
