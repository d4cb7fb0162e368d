"""Bearing bore geometry: film thickness h(theta) and the regions held at a fixed pressure.

Angles theta are measured on the bore from +x towards +y, the direction of rotation. The
journal centre sits at (e_x, e_y) from the bearing centre. A bore is a set of lobes (circular
arcs) and grooves:

* a **lobe** spans [start, end]; its centre of curvature is displaced from the bearing
  centre by m c away from the lobe's middle line theta_k = start + offset (end - start),
  with m the preload and c the lobe (machined) clearance, so that

      h(theta) = c - m c cos(theta - theta_k) - e_x cos(theta) - e_y sin(theta).

  This one rule gives the plain bore (one 360 degree lobe, m = 0), partial arcs, the
  elliptical (two-lobe), three-lobe and four-lobe bearings (offset 0.5) and the offset
  halves (two lobes with offset 1). The lobed-bearing paper's lobe eccentricities and
  angles (Viana et al. 2022, eqs. 4-7) are its two- and three-lobe cases rewritten about
  each lobe's centre: n_k e^{i alpha_k} = (e - d_k)/c with d_k = -m c e^{i theta_k}.
* a **groove** spans [center - width/2, center + width/2] and is held at its supply
  pressure; a groove of zero width is a feed line. Angles covered by no lobe (the gaps of a
  partial-arc bearing) are held at ambient pressure.

The eccentricity ratio of a lobed bearing is e/c with c the lobe clearance, as in Viana et al.;
the assembled (minimum) clearance is (1 - m) c.

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   eqs. 2, 4-7 (seed 001).
.. [2] D. E. Sneck, J. H. Vohr, CRC Handbook of Lubrication Vol. II (1983), Fig. 13
   (bearing types) (seed 000).
.. [3] P. E. Allaire, R. D. Flack, "Design of journal bearings for rotating machinery",
   Proc. 10th Turbomachinery Symposium (1981): preload and offset definitions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = ["Lobe", "Groove", "BearingGeometry", "Segment"]

TWO_PI = 2.0 * np.pi


def _finite(name: str, value: float) -> float:
    v = float(value)
    if not np.isfinite(v):
        raise InputError(f"{name} must be finite, got {value}.")
    return v


@dataclass(frozen=True)
class Lobe:
    """A circular arc of the bore.

    Parameters
    ----------
    start, end : float
        Angular extent [rad], end > start, at most 2 pi long.
    preload : float
        Preload m in [0, 1) [-].
    offset : float
        Position of the lobe's middle line as a fraction of its arc, 0.5 when centred and
        1 for offset halves [-], in [0, 1].
    wave_amplitude : float
        Amplitude a_w / c of a sinusoidal film profile added to the lobe, as in the
        wave-shaped bush of Waumans et al. [-].
    waves : int
        Number of waves around the full circumference.
    wave_phase : float
        Angle of a largest film thickness of the wave [rad].

    Examples
    --------
    An elliptical bore is two lobes of 180 degrees with a preload (seed 001, Fig. 2):

    >>> g = BearingGeometry.elliptical(length=0.05, diameter=0.1, clearance=100e-6, preload=0.5)
    >>> [round(lobe.preload, 2) for lobe in g.lobes]
    [0.5, 0.5]
    """

    start: float
    end: float
    preload: float = 0.0
    offset: float = 0.5
    wave_amplitude: float = 0.0
    waves: int = 0
    wave_phase: float = 0.0

    def __post_init__(self) -> None:
        s, e = _finite("lobe start", self.start), _finite("lobe end", self.end)
        if not 0 < e - s <= TWO_PI + 1e-12:
            raise InputError(f"lobe end must exceed its start by at most 360 deg, got "
                             f"{np.degrees(s):.4g} to {np.degrees(e):.4g} deg.")
        if not 0 <= self.preload < 1:
            raise InputError(f"preload must be in [0, 1), got {self.preload}.")
        if not 0 <= self.offset <= 1:
            raise InputError(f"lobe offset must be in [0, 1], got {self.offset}.")
        if not 0 <= self.wave_amplitude < 1:
            raise InputError(f"wave amplitude a_w/c must be in [0, 1), got "
                             f"{self.wave_amplitude}.")
        if int(self.waves) != self.waves or self.waves < 0:
            raise InputError(f"number of waves must be a non-negative integer, got "
                             f"{self.waves}.")

    @property
    def middle(self) -> float:
        """Angle theta_k of the lobe's middle line [rad]."""
        return self.start + self.offset * (self.end - self.start)


@dataclass(frozen=True)
class Groove:
    """An axial groove held at its supply pressure.

    Parameters
    ----------
    center : float
        Angle of the groove centre [rad].
    width : float
        Angular width [rad], >= 0 (0: a feed line).
    pressure : float
        Supply pressure above ambient [Pa].

    Examples
    --------
    >>> g = BearingGeometry.axial_groove(length=0.05, diameter=0.1, clearance=100e-6)
    >>> len(g.grooves)
    2
    """

    center: float
    width: float
    pressure: float = 0.0

    def __post_init__(self) -> None:
        _finite("groove center", self.center)
        w = _finite("groove width", self.width)
        if not 0 <= w < TWO_PI:
            raise InputError(f"groove width must be in [0, 360) deg, got {np.degrees(w):.4g}.")
        _finite("groove pressure", self.pressure)


@dataclass(frozen=True)
class Segment:
    """A piece of the circumference: lubricated (a lobe) or held at a fixed pressure.

    Attributes
    ----------
    start, end : float
        Extent [rad], 0 <= start < end <= 2 pi (start = end for a feed line).
    lobe : int
        Index of the lobe for a lubricated segment, -1 for a fixed-pressure one.
    pressure : float
        Fixed pressure above ambient [Pa] (fixed-pressure segments).
    """

    start: float
    end: float
    lobe: int
    pressure: float = 0.0


@dataclass(frozen=True)
class BearingGeometry:
    """Bore of a journal bearing.

    Parameters
    ----------
    length : float
        Bearing length L [m].
    diameter : float
        Journal diameter D [m].
    clearance : float
        Radial (lobe) clearance c [m].
    lobes : tuple of Lobe
        The lubricated arcs.
    grooves : tuple of Groove
        Axial grooves.
    feed_at_max_film : bool
        Put an ambient feed line at the largest film thickness of a plain bore (the
        condition of Raimondi and Boyd's tables). The feed line follows the static
        position: a film solved at a journal position, and so the Newton iteration of the
        static equilibrium, places it at that position's largest film (:meth:`feed_angle`).
        A feed hole is fixed in the housing, so the dynamic coefficients hold it there: the
        journal is shifted about its static position in a bore that does not move
        (handbook eqs. 29-31), the feed line staying at the angle the static position
        gave it; K and C are the derivatives of the film force with the feed line held at
        that angle (``feed_position`` of
        :meth:`stabkit.film.incompressible.ReynoldsProblem.solve`).
    name : str
        Bearing type, for reports.

    Notes
    -----
    Use the constructors :meth:`plain`, :meth:`axial_groove`, :meth:`partial_arc`,
    :meth:`lobed`, :meth:`elliptical`, :meth:`three_lobe`, :meth:`four_lobe` and
    :meth:`offset_halves`.

    Examples
    --------
    >>> g = BearingGeometry.plain(length=0.05, diameter=0.1, clearance=100e-6)
    >>> g.radius, len(g.lobes)
    (0.05, 1)
    >>> g.film_thickness(np.array([0.0, np.pi]), np.array([0, 0]), 0.5, 0.0)  # h / c
    array([0.5, 1.5])
    """

    length: float
    diameter: float
    clearance: float
    lobes: tuple[Lobe, ...]
    grooves: tuple[Groove, ...] = ()
    feed_at_max_film: bool = False
    name: str = "custom"

    def __post_init__(self) -> None:
        for name in ("length", "diameter", "clearance"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"bearing {name} must be a finite positive number, got {v}.")
        if self.clearance >= 0.05 * self.diameter:
            raise InputError(f"bearing clearance {self.clearance:.3g} m is not small against "
                             f"the diameter {self.diameter:.3g} m (c/D must be below 0.05).")
        if not self.lobes:
            raise InputError("a bearing needs at least one lobe.")
        if self.feed_at_max_film and (len(self.lobes) != 1 or self.grooves
                                      or self.lobes[0].preload != 0):
            raise InputError("a feed line at the largest film needs a plain 360 deg bore "
                             "without grooves.")
        object.__setattr__(self, "lobes", tuple(self.lobes))
        object.__setattr__(self, "grooves", tuple(self.grooves))
        self._check_grooves()
        self._check_lobes()

    # ------------------------------------------------------------------ constructors
    @classmethod
    def plain(cls, length: float, diameter: float, clearance: float,
              feed_at_max_film: bool = False) -> "BearingGeometry":
        """Plain 360 degree bore (optionally fed at its largest film thickness)."""
        return cls(length, diameter, clearance, (Lobe(0.0, TWO_PI),),
                   feed_at_max_film=feed_at_max_film, name="plain")

    @classmethod
    def axial_groove(cls, length: float, diameter: float, clearance: float,
                     grooves: int = 2, groove_width: float = np.radians(20.0),
                     first_groove: float = 0.0, supply_pressure: float = 0.0
                     ) -> "BearingGeometry":
        """Circular bore with equally spaced axial grooves.

        The default is the two-axial-groove bearing with 20 degree grooves at the horizontal
        split (0 and 180 deg), so that a vertical load sits between them.

        Parameters
        ----------
        grooves : int
            Number of grooves (>= 1).
        groove_width : float
            Width of each groove [rad].
        first_groove : float
            Angle of the first groove centre [rad].
        supply_pressure : float
            Groove pressure above ambient [Pa].
        """
        if int(grooves) != grooves or grooves < 1:
            raise InputError(f"number of grooves must be an integer >= 1, got {grooves}.")
        centers = first_groove + TWO_PI * np.arange(grooves) / grooves
        gs = tuple(Groove(float(c), groove_width, supply_pressure) for c in centers)
        return cls(length, diameter, clearance, (Lobe(0.0, TWO_PI),), gs,
                   name=f"{grooves}-axial-groove")

    @classmethod
    def partial_arc(cls, length: float, diameter: float, clearance: float, start: float,
                    end: float) -> "BearingGeometry":
        """Partial arc from ``start`` to ``end`` [rad]; ambient pressure elsewhere."""
        return cls(length, diameter, clearance, (Lobe(start, end),), name="partial arc")

    @classmethod
    def lobed(cls, length: float, diameter: float, clearance: float, lobes: int,
              preload: float, offset: float = 0.5, first_lobe: float | None = None,
              groove_width: float = 0.0, supply_pressure: float = 0.0,
              name: str | None = None) -> "BearingGeometry":
        """Bore of ``lobes`` equal lobes; grooves (if any) at the lobe junctions.

        Parameters
        ----------
        lobes : int
            Number of lobes (>= 2).
        preload : float
            Preload m in [0, 1).
        offset : float
            Lobe offset in [0, 1] (0.5: symmetric lobes).
        first_lobe : float, optional
            Angle of the middle of the first lobe for a centred lobe [rad]; default -90 deg
            (a lobe at the bottom, under a gravity load).
        groove_width : float
            Width of the grooves at the junctions [rad]; 0 for none (lobes meet directly).
        supply_pressure : float
            Groove pressure above ambient [Pa].
        """
        if int(lobes) != lobes or lobes < 2:
            raise InputError(f"number of lobes must be an integer >= 2, got {lobes}.")
        arc = TWO_PI / lobes
        mid0 = -np.pi / 2 if first_lobe is None else first_lobe
        starts = mid0 - arc / 2 + arc * np.arange(lobes)
        lobe_set = tuple(Lobe(float(s), float(s + arc), preload, offset) for s in starts)
        grooves = ()
        if groove_width > 0:
            grooves = tuple(Groove(float(s % TWO_PI), groove_width, supply_pressure)
                            for s in starts)
        return cls(length, diameter, clearance, lobe_set, grooves,
                   name=name or f"{lobes}-lobe")

    @classmethod
    def elliptical(cls, length: float, diameter: float, clearance: float, preload: float,
                   **kwargs) -> "BearingGeometry":
        """Two-lobe (elliptical) bore: lobes at the bottom and top, split horizontal."""
        return cls.lobed(length, diameter, clearance, 2, preload, name="elliptical",
                         **kwargs)

    @classmethod
    def three_lobe(cls, length: float, diameter: float, clearance: float, preload: float,
                   **kwargs) -> "BearingGeometry":
        """Three-lobe bore with a lobe at the bottom."""
        return cls.lobed(length, diameter, clearance, 3, preload, name="three-lobe", **kwargs)

    @classmethod
    def four_lobe(cls, length: float, diameter: float, clearance: float, preload: float,
                  **kwargs) -> "BearingGeometry":
        """Four-lobe bore (load on a lobe by default)."""
        return cls.lobed(length, diameter, clearance, 4, preload, name="four-lobe", **kwargs)

    @classmethod
    def wave(cls, length: float, diameter: float, clearance: float, amplitude: float,
             waves: int = 3, groove_width: float = np.radians(36.0),
             groove_position: float = 1.0, first_max: float = 0.0,
             supply_pressure: float = 0.0) -> "BearingGeometry":
        """Wave-shaped bore h = c + a_w cos(n (theta - theta_max)) with a relief groove in
        every diverging part (Waumans et al. 2011, Table 2, Fig. 6).

        Parameters
        ----------
        amplitude : float
            Wave amplitude a_w [m] (< c).
        waves : int
            Number of waves n (sections of 360/n degrees).
        groove_width : float
            Width of each relief groove [rad].
        groove_position : float
            Where the groove sits in the diverging part, from its start (the smallest film,
            0) to its end (the next largest film, 1), as the fraction of the free length
            before the groove [-]: 0 puts the groove right after the smallest film, 1 right
            before the largest, 0.5 in the middle. The default 1 (the film starts at the
            groove edge, at its largest thickness) is the reading of the paper that
            reproduces its k_ii and k_ij at 500 000 rpm and k_ii at 150 000 rpm within 1 %
            and 3 % (docs/validation-gas.md).
        first_max : float
            Angle of the first largest film thickness [rad].
        supply_pressure : float
            Groove pressure above ambient [Pa].
        """
        if int(waves) != waves or waves < 1:
            raise InputError(f"number of waves must be an integer >= 1, got {waves}.")
        if not 0 < amplitude < clearance:
            raise InputError(f"wave amplitude must be in (0, c), got {amplitude} m.")
        section = TWO_PI / waves
        diverging = section / 2            # from a smallest film to the next largest
        if not 0 <= groove_width <= diverging:
            raise InputError(f"relief groove width must be at most the diverging part, "
                             f"{np.degrees(diverging):.4g} deg, got "
                             f"{np.degrees(groove_width):.4g} deg.")
        if not 0 <= groove_position <= 1:
            raise InputError(f"groove position must be in [0, 1], got {groove_position}.")
        lobe = Lobe(0.0, TWO_PI, wave_amplitude=amplitude / clearance, waves=int(waves),
                    wave_phase=first_max)
        centers = (first_max + diverging + groove_position * (diverging - groove_width)
                   + groove_width / 2 + section * np.arange(waves))
        grooves = tuple(Groove(float(cc % TWO_PI), groove_width, supply_pressure)
                        for cc in centers)
        return cls(length, diameter, clearance, (lobe,), grooves, name="wave")

    @classmethod
    def offset_halves(cls, length: float, diameter: float, clearance: float,
                      preload: float, **kwargs) -> "BearingGeometry":
        """Offset-halves bore: two lobes split horizontally, each with offset 1."""
        kwargs.setdefault("first_lobe", -np.pi / 2)
        return cls.lobed(length, diameter, clearance, 2, preload, offset=1.0,
                         name="offset halves", **kwargs)

    # ------------------------------------------------------------------ properties
    @property
    def radius(self) -> float:
        """Journal radius R [m]."""
        return 0.5 * self.diameter

    @property
    def assembled_clearance(self) -> float:
        """Smallest clearance of the centred journal, (1 - m) c for the largest preload [m]."""
        return self.clearance * (1.0 - max(lobe.preload for lobe in self.lobes))

    # ------------------------------------------------------------------ film
    def film_thickness(self, theta: np.ndarray, lobe: np.ndarray, e_x: float,
                       e_y: float) -> np.ndarray:
        """Dimensionless film thickness H = h/c.

        Parameters
        ----------
        theta : ndarray
            Angles [rad].
        lobe : ndarray of int
            Lobe index at each angle.
        e_x, e_y : float
            Journal eccentricity ratios e_x/c, e_y/c [-].
        """
        m = self._preload[lobe]
        mid = self._middle[lobe]
        h = 1.0 - m * np.cos(theta - mid) - e_x * np.cos(theta) - e_y * np.sin(theta)
        a = self._wave[0][lobe]
        if np.any(a):
            h = h + a * np.cos(self._wave[1][lobe] * (theta - self._wave[2][lobe]))
        return h

    @property
    def _wave(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return (np.array([lb.wave_amplitude for lb in self.lobes]),
                np.array([lb.waves for lb in self.lobes]),
                np.array([lb.wave_phase for lb in self.lobes]))

    def lobe_index(self, theta: np.ndarray) -> np.ndarray:
        """Index of the lobe covering each angle, -1 where none does."""
        theta = np.asarray(theta, dtype=float)
        out = np.full(theta.shape, -1)
        for k, lb in enumerate(self.lobes):
            inside = (theta - lb.start) % TWO_PI <= lb.end - lb.start
            out = np.where((out < 0) & inside, k, out)
        return out

    @property
    def _preload(self) -> np.ndarray:
        return np.array([lobe.preload for lobe in self.lobes])

    @property
    def _middle(self) -> np.ndarray:
        return np.array([lobe.middle for lobe in self.lobes])

    @staticmethod
    def feed_angle(e_x: float, e_y: float) -> float:
        """Angle of the largest film thickness of a plain bore, where a bore fed at its
        largest film has its feed line, for the journal at (e_x, e_y) / c [rad].

        Examples
        --------
        >>> round(float(np.degrees(BearingGeometry.feed_angle(0.0, -0.5))), 6)
        90.0
        """
        return float(np.arctan2(-e_y, -e_x) % TWO_PI)

    def segments(self, e_x: float = 0.0, e_y: float = 0.0) -> list[Segment]:
        """The circumference split into lubricated and fixed-pressure segments.

        Parameters
        ----------
        e_x, e_y : float
            Journal eccentricity ratios; only used to place the feed line of a bore fed at its
            largest film thickness.

        Returns
        -------
        list of Segment
            Ordered by angle over [0, 2 pi).
        """
        if self.feed_at_max_film:     # one film all round, from the feed line to itself
            feed = self.feed_angle(e_x, e_y)
            return [Segment(feed, feed, -1), Segment(feed, feed + TWO_PI, 0),
                    Segment(feed + TWO_PI, feed + TWO_PI, -1)]
        fixed = [(g.center - g.width / 2, g.center + g.width / 2, g.pressure)
                 for g in self.grooves]
        cuts = {0.0, TWO_PI}
        for a, b, _ in fixed:
            cuts.update((a % TWO_PI, b % TWO_PI))
        for k, lobe in enumerate(self.lobes):
            cuts.update((lobe.start % TWO_PI, lobe.end % TWO_PI))
        cuts = np.unique(np.round(np.array(sorted(cuts)), 14))
        segs: list[Segment] = []
        for a, b in zip(cuts[:-1], cuts[1:], strict=True):
            if b - a < 1e-12:
                continue
            mid = 0.5 * (a + b)
            groove = next((p for s, e, p in fixed if _inside(mid, s, e)), None)
            if groove is not None:
                segs.append(Segment(a, b, -1, groove))
                continue
            lobe = next((k for k, lb in enumerate(self.lobes)
                         if _inside(mid, lb.start, lb.end)), -1)
            segs.append(Segment(a, b, lobe, 0.0))
        lines = sorted((s % TWO_PI, p) for s, e, p in fixed if e - s < 1e-12)
        out: list[Segment] = []
        for seg in segs:       # split lubricated segments at feed lines
            start = seg.start
            for ang, p in lines:
                if seg.lobe >= 0 and seg.start + 1e-12 < ang < seg.end - 1e-12:
                    out.append(Segment(start, ang, seg.lobe))
                    out.append(Segment(ang, ang, -1, p))
                    start = ang
                elif seg.lobe >= 0 and abs(ang - seg.start) < 1e-12:
                    out.append(Segment(ang, ang, -1, p))
            out.append(Segment(start, seg.end, seg.lobe, seg.pressure))
        return _merge(out)

    def _check_grooves(self) -> None:
        if sum(g.width for g in self.grooves) >= TWO_PI:
            raise InputError("the grooves cover the whole circumference.")
        spans = sorted(((g.center - g.width / 2) % TWO_PI, g.width) for g in self.grooves)
        for k, (start, width) in enumerate(spans):
            if len(spans) < 2:
                break
            nxt = spans[(k + 1) % len(spans)][0] + (TWO_PI if k == len(spans) - 1 else 0.0)
            if start + width > nxt + 1e-12:
                raise InputError(f"grooves overlap: the groove from {np.degrees(start):.4g} "
                                 f"deg, {np.degrees(width):.4g} deg wide, reaches into the "
                                 f"next one at {np.degrees(nxt % TWO_PI):.4g} deg.")

    def _check_lobes(self) -> None:
        spans = sorted((lb.start % TWO_PI, lb.end - lb.start) for lb in self.lobes)
        total = sum(s for _, s in spans)
        if total > TWO_PI + 1e-9:
            raise InputError("lobes overlap: their arcs add up to more than 360 deg.")
        for (a, wa), (b, _) in zip(spans, spans[1:], strict=False):
            if a + wa > b + 1e-9:
                raise InputError(f"lobes overlap at {np.degrees(b):.4g} deg.")


def _inside(angle: float, start: float, end: float) -> bool:
    """Whether ``angle`` lies in the arc [start, end] (angles taken modulo 2 pi)."""
    return (angle - start) % TWO_PI < (end - start) - 1e-15 or end - start >= TWO_PI


def _merge(segs: list[Segment]) -> list[Segment]:
    """Join neighbouring segments of the same lobe or of the same fixed pressure."""
    out: list[Segment] = []
    for s in segs:
        if (out and s.lobe == out[-1].lobe and s.pressure == out[-1].pressure
                and abs(s.start - out[-1].end) < 1e-12 and s.end > s.start
                and out[-1].end > out[-1].start):
            out[-1] = Segment(out[-1].start, s.end, s.lobe, s.pressure)
        else:
            out.append(s)
    return out
