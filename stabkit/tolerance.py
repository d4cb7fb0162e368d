"""Tolerance studies: what fraction of the rotors built to a drawing whirl below the top
speed, which tolerance drives that, and how the damping and the onset speed spread.

The design file's ``[tolerance]`` gives a distribution to each toleranced field
(:class:`stabkit.design.Tolerance`); :func:`stabkit.sampling.draw` draws N samples of them
(plain Monte Carlo or scrambled Sobol points, the same bit for bit for a seed), and every
sample is a design of its own (:meth:`stabkit.design.Design.varied`) whose onset speed over
the speed range (:meth:`stabkit.study.Study.onset`), least-stable damping ratio at the
design speed and design rules (:meth:`stabkit.study.Study.check`) are computed. The samples
run in chunks on Dask (:class:`stabkit.parallel.Engine`): each chunk is a pure function of
the design and its samples' values, so the outcomes do not depend on where or in what order
the chunks ran. :func:`stabkit.tolerance_stats.summarise` turns the outcomes into the
probabilities with their confidence intervals, the percentiles and the sensitivities.

A sample that cannot be solved (a clearance the film cannot carry the load with, a film
that does not converge) is kept with its reason and counted, never dropped.
"""

from __future__ import annotations

import csv
import hashlib
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .design import Design
from .errors import ConvergenceError, InputError, SearchRangeError
from .parallel import Chunk, Engine
from .sampling import draw
from .study import Study
from .tolerance_stats import ToleranceSummary, summarise

__all__ = ["SampleOutcome", "ToleranceStudy", "evaluate", "sample_outcome",
           "tolerance_study"]


@dataclass(frozen=True)
class SampleOutcome:
    """What one sample's design gives.

    Attributes
    ----------
    onset_speed : float
        Onset speed of instability [rad/s]; inf when stable over the speed range, the
        range's lowest speed when unstable there already, NaN when the sample failed.
    damping_ratio : float
        Least-stable damping ratio at the design speed [-] (of the design's fullest model:
        :attr:`stabkit.study.Study.governing_damping` where there is one); NaN when failed.
    rules_failed : dict of str to bool
        Whether each design rule that applies fails.
    failure : str or None
        Why the sample could not be solved, or None.
    """

    onset_speed: float
    damping_ratio: float
    rules_failed: dict = field(default_factory=dict)
    failure: str | None = None


def sample_outcome(design: Design) -> SampleOutcome:
    """Onset speed, least-stable damping ratio and design rules of one design."""
    study = Study(design)
    try:
        check = study.check()
        governing = check.governing
        damping = (governing.damping_ratio if governing is not None
                   else check.modes.least_stable.damping_ratio)
        try:
            onset = study.onset()
            speed = math.inf if onset.stable_range else float(onset.speed)
        except SearchRangeError:             # whirls from the lowest speed of the range
            speed = float(study.speed_range[0])
    except (InputError, ConvergenceError) as err:
        return SampleOutcome(math.nan, math.nan, {}, str(err))
    rules = {r.rule: r.status == "fail" for r in check.results
             if r.status not in ("n/a", "off")}
    return SampleOutcome(speed, float(damping), rules)


def evaluate(design: Design, fields: tuple[str, ...], values: np.ndarray
             ) -> list[SampleOutcome]:
    """The outcomes of the samples ``values`` (m, k) of the fields ``fields`` [SI]: the
    pure function each chunk of a study runs."""
    out = []
    for row in np.atleast_2d(values):
        try:
            sample = design.varied(dict(zip(fields, (float(v) for v in row), strict=True)))
        except InputError as err:
            out.append(SampleOutcome(math.nan, math.nan, {}, str(err)))
            continue
        out.append(sample_outcome(sample))
    return out


@dataclass(frozen=True)
class ToleranceStudy:
    """The samples of a tolerance study, their outcomes and their summary.

    Attributes
    ----------
    design : Design
        The nominal design, with its ``[tolerance]``.
    seed : int
        Seed of the samples.
    qmc : bool
        Scrambled Sobol points (True) or plain Monte Carlo (False).
    fields, units : tuple of str
        The toleranced fields ("section.key") and the units they are shown in.
    values : ndarray (n, k)
        The samples' values [SI].
    outcomes : tuple of SampleOutcome
        One per sample.
    nominal : SampleOutcome
        The nominal design's.
    summary : ToleranceSummary
        Probabilities, percentiles and sensitivities.
    engine : str
        Where the samples ran.
    elapsed : float
        Wall time [s].
    """

    design: Design
    seed: int
    qmc: bool
    fields: tuple[str, ...]
    units: tuple[str, ...]
    values: np.ndarray = field(repr=False)
    outcomes: tuple[SampleOutcome, ...] = field(repr=False)
    nominal: SampleOutcome
    summary: ToleranceSummary = field(repr=False)
    engine: str
    elapsed: float

    def sample_design(self, index: int) -> Design:
        """The design of sample ``index`` (0-based), which reproduces its outcome."""
        return self.design.varied(dict(zip(self.fields, map(float, self.values[index]),
                                           strict=True)))

    def write_worst(self, folder, k: int = 5) -> list[Path]:
        """Design files of the ``k`` least-damped samples, ``worst-1.toml`` (the worst)
        and on, each reproducing its sample exactly [paths written]."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        paths = []
        for rank, index in enumerate(self.summary.worst(k), start=1):
            path = folder / f"worst-{rank}.toml"
            o = self.outcomes[index]
            head = (f"# sample {index} of the tolerance study of {self.design.name} "
                    f"(seed {self.seed}{', Sobol' if self.qmc else ''}): least-stable "
                    f"damping ratio {o.damping_ratio:.4g}\n")
            path.write_text(head + self.sample_design(int(index)).toml(), encoding="utf-8")
            paths.append(path)
        return paths

    def write_csv(self, path) -> Path:
        """Every sample: its values [SI], onset speed [rpm], damping ratio, the rules it
        fails and why it failed to solve [path written]."""
        path = Path(path)
        rules = sorted({r for o in self.outcomes for r in o.rules_failed})
        with path.open("w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["sample", *(f"{n} [SI]" for n in self.fields), "onset [rpm]",
                        "damping ratio", *(f"{r} fails" for r in rules), "failure"])
            for i, (row, o) in enumerate(zip(self.values, self.outcomes, strict=True)):
                onset = ("" if math.isnan(o.onset_speed) else
                         "stable" if math.isinf(o.onset_speed) else
                         f"{o.onset_speed * 30 / math.pi:.6g}")
                w.writerow([i, *(f"{v:.9g}" for v in row), onset,
                            "" if math.isnan(o.damping_ratio) else f"{o.damping_ratio:.6g}",
                            *(o.rules_failed.get(r, "") for r in rules), o.failure or ""])
        return path

    def to_dict(self) -> dict:
        """The study's settings and its summary (strict-JSON ready)."""
        return {"design": self.design.name, "samples": len(self.outcomes),
                "seed": self.seed, "sampling": "scrambled Sobol" if self.qmc
                else "Monte Carlo", "fields": list(self.fields), "engine": self.engine,
                "elapsed_s": self.elapsed, **self.summary.to_dict()}

    def lines(self) -> list[str]:
        """The summary as text lines, with the study's settings first."""
        sampling = "scrambled Sobol" if self.qmc else "Monte Carlo"
        head = (f"{len(self.outcomes)} samples ({sampling}, seed {self.seed}) of "
                f"{', '.join(self.fields)} on {self.engine}, {self.elapsed:.1f} s")
        return [head, *self.summary.lines()]

    def plot(self, ax=None):
        """Tornado chart of the sensitivities (:meth:`ToleranceSummary.plot`)."""
        return self.summary.plot(ax)


def _fingerprint(design: Design, seed: int, qmc: bool) -> str:
    """A name of the study's samples: its design file, seed and kind of sampling."""
    text = f"{design.toml()}\n{seed}\n{qmc}".encode()
    return hashlib.sha256(text).hexdigest()[:12]


def tolerance_study(design: Design, n: int, seed: int = 0, qmc: bool = False,
                    engine: Engine | None = None, folder=None,
                    chunk_size: int | None = None) -> ToleranceStudy:
    """The tolerance study of ``design``: N samples of its ``[tolerance]``.

    Parameters
    ----------
    design : Design
        A design with a ``[tolerance]`` section.
    n : int
        Number of samples.
    seed : int
        Seed of the samples (the same seed gives the same samples and outcomes).
    qmc : bool
        Scrambled Sobol points instead of plain Monte Carlo.
    engine : Engine, optional
        Where the chunks run; default a local Dask cluster of the core count's workers.
    folder : path, optional
        Folder that keeps every finished chunk; a study with the same design, seed and
        samples resumes from it.
    chunk_size : int, optional
        Samples per chunk; default about four chunks per worker, at most 50 samples.

    Returns
    -------
    ToleranceStudy
    """
    if not design.tolerances:
        raise InputError(f"{design.source}: a tolerance study needs a [tolerance] section "
                         f"giving the distribution of at least one field.")
    t0 = time.perf_counter()
    values = draw(design.tolerances, n, seed, qmc)
    fields = tuple(t.field for t in design.tolerances)
    nominal = sample_outcome(design)
    if nominal.failure is not None:
        raise InputError(f"{design.source}: the nominal design cannot be solved: "
                         f"{nominal.failure}")
    engine = engine if engine is not None else Engine()
    size = chunk_size or max(1, min(50, math.ceil(n / (4 * max(engine.workers, 1)))))
    name = _fingerprint(design, seed, qmc)
    chunks = [Chunk(f"{name}-{a}-{min(a + size, n)}", (design, fields, values[a:a + size]))
              for a in range(0, n, size)]
    with engine:
        outcomes = [o for part in engine.map(evaluate, chunks, folder=folder,
                                             description="samples") for o in part]
    top = Study(design).speed_range[1]
    rules = sorted({r for o in (*outcomes, nominal) for r in o.rules_failed})
    summary = summarise(
        values, fields, tuple(t.unit for t in design.tolerances),
        [o.onset_speed for o in outcomes], [o.damping_ratio for o in outcomes], top,
        nominal.onset_speed, nominal.damping_ratio,
        {r: [bool(o.rules_failed.get(r, False)) for o in outcomes] for r in rules},
        [o.failure for o in outcomes],
        nominal_rules_failed={r: bool(nominal.rules_failed.get(r, False)) for r in rules})
    return ToleranceStudy(design, int(seed), bool(qmc), fields,
                          tuple(t.unit for t in design.tolerances), values, tuple(outcomes),
                          nominal, summary, engine.describe(), time.perf_counter() - t0)
