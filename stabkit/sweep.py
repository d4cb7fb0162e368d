"""Design sweeps: the onset speed, least-stable damping ratio and design rules over a grid
of design fields (full factorial) or a Latin hypercube of them, on the engine of the
tolerance studies (:func:`stabkit.tolerance.evaluate`, chunks on Dask).

A varied field is ``section.key=start:stop:count`` in the field's design-file unit
(:func:`stabkit.schema.display_unit`, e.g. N/um for ``support.stiffness``), spaced
logarithmically when ``log`` follows (``support.damping=2:40:10:log``).
"""

from __future__ import annotations

import csv
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .design import Design
from .errors import InputError
from .parallel import Chunk, Engine
from .schema import QUANTITY_KINDS, SCHEMA, display_unit, tolerable
from .study import Study
from .tolerance import SampleOutcome, evaluate
from .units import parse_quantity

__all__ = ["Varied", "Sweep", "sweep", "varied_field"]


@dataclass(frozen=True)
class Varied:
    """One varied field: its values as given (in ``unit``) and in SI."""

    field: str
    shown: np.ndarray = field(repr=False)
    values: np.ndarray = field(repr=False)
    unit: str
    log: bool = False


def varied_field(text: str) -> Varied:
    """A ``--vary`` option, ``section.key=start:stop:count[:log]``, read and checked.

    Raises
    ------
    InputError
        One sentence naming the option's field and what is wrong.
    """
    name, sep, spec = text.partition("=")
    name = name.strip()
    where = f"option --vary {name or text!r}"
    spec_field = next((f for f in SCHEMA if f.name == name and tolerable(f)), None)
    if not sep or spec_field is None:
        raise InputError(f"{where}: expected section.key=start:stop:count naming a single "
                         f"physical field, e.g. support.stiffness=0.02:0.5:20.")
    parts = spec.split(":")
    log = parts[-1].strip() == "log"
    if log:
        parts = parts[:-1]
    if len(parts) != 3:
        raise InputError(f"{where}: expected start:stop:count (and :log for log spacing), "
                         f"got {spec!r}.")
    unit = display_unit(spec_field)
    try:
        start, stop = (float(p) for p in parts[:2])
        count = int(parts[2])
    except ValueError:
        raise InputError(f"{where}: start and stop must be numbers in {unit or 'SI'} and "
                         f"count a whole number, got {spec!r}.") from None
    if count < 2 or count > 1000:
        raise InputError(f"{where}: count must be 2 to 1000, got {count}.")
    if log and (start <= 0 or stop <= 0):
        raise InputError(f"{where}: a log spacing needs start and stop above 0.")
    shown = (np.geomspace if log else np.linspace)(start, stop, count)
    kind = QUANTITY_KINDS[spec_field.kind]
    values = np.array([parse_quantity(f"{float(x)!r} {unit}" if unit else float(x), kind, name)
                       for x in shown])
    return Varied(name, shown, values, unit, log)


@dataclass(frozen=True)
class Sweep:
    """The points of a sweep and their outcomes.

    Attributes
    ----------
    design : Design
    fields : tuple of Varied
    points : ndarray (m, k)
        The varied fields' values at each point [SI].
    outcomes : tuple of SampleOutcome
    plan : str
        "full factorial" or "Latin hypercube".
    engine : str
    elapsed : float
        Wall time [s].
    """

    design: Design
    fields: tuple[Varied, ...]
    points: np.ndarray = field(repr=False)
    outcomes: tuple[SampleOutcome, ...] = field(repr=False)
    plan: str
    engine: str
    elapsed: float

    @property
    def shown_points(self) -> np.ndarray:
        """:attr:`points` in the fields' display units."""
        columns = []
        for j, v in enumerate(self.fields):        # unit conversions are affine: exact
            order = np.argsort(v.values)
            columns.append(np.interp(self.points[:, j], v.values[order], v.shown[order]))
        return np.column_stack(columns)

    def best(self) -> int:
        """Index of the point with the largest least-stable damping ratio."""
        zeta = np.array([o.damping_ratio for o in self.outcomes])
        if np.all(np.isnan(zeta)):
            raise InputError("no point of the sweep could be solved.")
        return int(np.nanargmax(zeta))

    def lines(self) -> list[str]:
        """The sweep in a few lines."""
        failed = sum(o.failure is not None for o in self.outcomes)
        whirl = sum(o.failure is None and math.isfinite(o.onset_speed) for o in self.outcomes)
        b = self.best()
        at = ", ".join(f"{v.field} = {self.shown_points[b, j]:.4g} {v.unit}".rstrip()
                       for j, v in enumerate(self.fields))
        return [f"{len(self.outcomes)} points ({self.plan}) of "
                f"{', '.join(v.field for v in self.fields)} on {self.engine}, "
                f"{self.elapsed:.1f} s; {failed} could not be solved",
                f"{whirl} points whirl below the top speed",
                f"largest least-stable damping ratio {self.outcomes[b].damping_ratio:.4g} "
                f"at {at}"]

    def write_csv(self, path) -> Path:
        """Every point: its values (display units), onset speed [rpm], damping ratio, rules
        failed, failure [path written]."""
        path = Path(path)
        rules = sorted({r for o in self.outcomes for r in o.rules_failed})
        with path.open("w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow([*(f"{v.field} [{v.unit or '-'}]" for v in self.fields),
                        "onset [rpm]", "damping ratio", *(f"{r} fails" for r in rules),
                        "failure"])
            for row, o in zip(self.shown_points, self.outcomes, strict=True):
                onset = ("" if math.isnan(o.onset_speed) else "stable"
                         if math.isinf(o.onset_speed) else f"{o.onset_speed * 30 / math.pi:.6g}")
                w.writerow([*(f"{x:.6g}" for x in row), onset,
                            "" if math.isnan(o.damping_ratio) else f"{o.damping_ratio:.6g}",
                            *(o.rules_failed.get(r, "") for r in rules), o.failure or ""])
        return path

    def plot(self, ax=None):
        """Where two fields vary on a full grid: the least-stable damping ratio over them
        (filled contours, the zeta = 0 line thick, the best point starred)."""
        import matplotlib.pyplot as plt

        if len(self.fields) != 2 or self.plan != "full factorial":
            raise InputError("a sweep's map needs two fields varied on a full grid.")
        a, b = self.fields
        zeta = np.array([o.damping_ratio for o in self.outcomes]).reshape(
            a.values.size, b.values.size)
        if ax is None:
            _, ax = plt.subplots(figsize=(5.5, 4.5))
        cs = ax.contourf(a.shown, b.shown, zeta.T, levels=12, cmap="viridis")
        ax.figure.colorbar(cs, ax=ax, label="least-stable damping ratio ζ [-]")
        if np.nanmin(zeta) < 0 < np.nanmax(zeta):
            ax.contour(a.shown, b.shown, zeta.T, levels=[0.0], colors="k", linewidths=1.8)
        k = self.best()
        ax.plot(*self.shown_points[k], "*", color="w",
                mec="k", ms=12, label=f"best ζ = {self.outcomes[k].damping_ratio:.3f}")
        from matplotlib.ticker import FuncFormatter, NullFormatter

        for axis, set_scale, v in ((ax.xaxis, ax.set_xscale, a), (ax.yaxis, ax.set_yscale, b)):
            if v.log:
                set_scale("log")
                axis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
                axis.set_minor_formatter(NullFormatter())
        ax.set_xlabel(f"{a.field} [{a.unit or '-'}]")
        ax.set_ylabel(f"{b.field} [{b.unit or '-'}]")
        ax.legend(fontsize=7, loc="best")
        return ax


def sweep(design: Design, fields: list[Varied], latin: int | None = None, seed: int = 0,
          engine: Engine | None = None, chunk_size: int | None = None) -> Sweep:
    """The outcomes of ``design`` over the varied fields.

    Parameters
    ----------
    design : Design
    fields : list of Varied
        From :func:`varied_field`.
    latin : int, optional
        A Latin hypercube of this many points, uniform over each field's range, instead of
        the full grid.
    seed : int
        Seed of the Latin hypercube.
    engine : Engine, optional
        Default a local Dask cluster.
    chunk_size : int, optional
        Points per chunk; default about four chunks per worker, at most 50 points.
    """
    if not fields:
        raise InputError("a sweep needs at least one --vary section.key=start:stop:count.")
    if len({v.field for v in fields}) != len(fields):
        raise InputError("each field is varied once.")
    t0 = time.perf_counter()
    if latin is None:
        grids = np.meshgrid(*(v.values for v in fields), indexing="ij")
        points = np.stack([g.ravel() for g in grids], axis=1)
        plan = "full factorial"
    else:
        from scipy.stats import qmc

        if int(latin) != latin or latin < 2:
            raise InputError(f"a Latin hypercube needs 2 or more points, got {latin}.")
        unit = qmc.LatinHypercube(d=len(fields), seed=seed).random(int(latin))
        lo = np.array([v.values.min() for v in fields])
        hi = np.array([v.values.max() for v in fields])
        points = lo + unit * (hi - lo)
        plan = "Latin hypercube"
    Study(design).point                          # the nominal design solves, or one error
    engine = engine if engine is not None else Engine()
    size = chunk_size or max(1, min(50, math.ceil(len(points) / (4 * max(engine.workers, 1)))))
    names = tuple(v.field for v in fields)
    chunks = [Chunk(f"sweep-{a}", (design, names, points[a:a + size]))
              for a in range(0, len(points), size)]
    with engine:
        outcomes = [o for part in engine.map(evaluate, chunks, description="points")
                    for o in part]
    return Sweep(design, tuple(fields), points, tuple(outcomes), plan, engine.describe(),
                 time.perf_counter() - t0)
