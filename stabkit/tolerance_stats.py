"""The statistics of a tolerance study: how often the built rotors whirl, how their onset
speed and damping spread, and which tolerance drives them.

A tolerance study solves the design at N sampled values of its toleranced inputs; this
module summarises those outcomes (:func:`summarise`, :class:`ToleranceSummary`):

* the probability of instability below the top speed and the probability that each design
  rule fails, each a binomial proportion with a confidence interval by Clopper-Pearson
  (the default: exact) and Wilson (:func:`clopper_pearson`, :func:`wilson`,
  :class:`Proportion`);
* the distribution of the onset speed over the samples that whirl and of the least-stable
  damping ratio over all samples that solved: percentiles P1, P5, P50, P95 beside the
  nominal design's value (:class:`Distribution`);
* the sensitivity of each outcome to each input: Spearman's rank correlation with its
  p-value (:class:`Sensitivity`), drawn as a tornado chart.

Samples that failed to solve are counted with their reasons and left out of every
estimate; the summary says over how many samples each estimate is.

References
----------
.. [1] C. J. Clopper, E. S. Pearson, "The use of confidence or fiducial limits illustrated
   in the case of the binomial", Biometrika 26 (1934) 404-413.
.. [2] E. B. Wilson, "Probable inference, the law of succession, and statistical
   inference", J. Am. Stat. Assoc. 22 (1927) 209-212.
.. [3] L. D. Brown, T. T. Cai, A. DasGupta, "Interval estimation for a binomial
   proportion", Statistical Science 16 (2001) 101-133.
.. [4] R. J. Hyndman, Y. Fan, "Sample quantiles in statistical packages", The American
   Statistician 50 (1996) 361-365.
.. [5] C. Spearman, "The proof and measurement of association between two things",
   Am. J. Psychol. 15 (1904) 72-101.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
from numpy.typing import ArrayLike

from .errors import InputError
from .textout import clean_text, strict_data

__all__ = ["CONFIDENCE", "DEFAULT_INTERVAL", "INTERVAL_NOTE", "PERCENTILES",
           "MIN_RANK_SAMPLES", "clopper_pearson", "wilson", "Proportion", "proportion",
           "Distribution", "distribution", "Sensitivity", "rank_sensitivity",
           "ToleranceSummary", "summarise"]

_RPM = 30 / np.pi

#: Confidence of the intervals [-].
CONFIDENCE = 0.95

#: The interval a summary reports first.
DEFAULT_INTERVAL = "clopper-pearson"

#: Why :data:`DEFAULT_INTERVAL` is the default, in words (written into ``to_dict``).
INTERVAL_NOTE = ("Clopper-Pearson is the default: it is exact, its coverage is at least the "
                 "confidence for every true probability and sample count, so a bound such "
                 "as 'below 1 in 1,000' holds as stated, also with no unstable sample "
                 "(upper bound 1 - (alpha/2)^(1/n)); Wilson's interval is shorter and "
                 "covers close to the confidence on average, but less for some "
                 "probabilities, and is given beside it.")

#: The percentiles of a distribution [%].
PERCENTILES = (1, 5, 50, 95)

#: Fewest samples of which a rank correlation is computed: below, the p-value of
#: :func:`scipy.stats.spearmanr` (a t approximation) is not to be trusted.
MIN_RANK_SAMPLES = 10


def _check_proportion(count: int, n: int, confidence: float) -> None:
    if int(n) != n or n < 0 or int(count) != count or not 0 <= count <= n:
        raise InputError(f"a proportion needs integers 0 <= count <= n, got count {count} "
                         f"of n {n}.")
    if not 0 < confidence < 1:
        raise InputError(f"confidence must lie between 0 and 1, got {confidence}.")


def clopper_pearson(count: int, n: int, confidence: float = CONFIDENCE
                    ) -> tuple[float, float]:
    """Clopper-Pearson ("exact") confidence interval of a binomial proportion.

    The bounds are the probabilities p at which ``count`` or more (lower bound) and
    ``count`` or fewer (upper bound) successes in ``n`` trials have probability
    alpha/2 = (1 - confidence)/2, from the quantiles of the beta distribution:
    lower = B(alpha/2; count, n - count + 1), upper = B(1 - alpha/2; count + 1, n - count),
    with lower = 0 at count = 0 and upper = 1 at count = n.

    Parameters
    ----------
    count : int
        Successes (e.g. unstable samples).
    n : int
        Trials (the samples that solved); n = 0 gives the interval (0, 1).
    confidence : float
        Two-sided confidence [-].

    Returns
    -------
    (float, float)
        Lower and upper bound [-].

    Examples
    --------
    No unstable rotor in 1,000: the probability is below 0.37 % at 95 % confidence.

    >>> lo, hi = clopper_pearson(0, 1000)
    >>> lo, round(hi, 5)
    (0.0, 0.00368)
    """
    from scipy.stats import beta

    _check_proportion(count, n, confidence)
    alpha = 1.0 - confidence
    lo = 0.0 if count == 0 else float(beta.ppf(alpha / 2, count, n - count + 1))
    hi = 1.0 if count == n else float(beta.ppf(1 - alpha / 2, count + 1, n - count))
    return lo, hi


def wilson(count: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson score confidence interval of a binomial proportion.

    With p = count/n and z the normal quantile of 1 - alpha/2, the bounds are
    (p + z^2/(2n) -/+ z sqrt(p (1 - p)/n + z^2/(4 n^2))) / (1 + z^2/n): the p at which the
    normal approximation of the binomial puts ``count`` at z standard deviations.

    Parameters
    ----------
    count : int
        Successes.
    n : int
        Trials; n = 0 gives the interval (0, 1).
    confidence : float
        Two-sided confidence [-].

    Returns
    -------
    (float, float)
        Lower and upper bound [-].

    Examples
    --------
    >>> [round(v, 4) for v in wilson(10, 100)]
    [0.0552, 0.1744]
    """
    from scipy.stats import norm

    _check_proportion(count, n, confidence)
    if n == 0:
        return 0.0, 1.0
    z = float(norm.ppf(1 - (1.0 - confidence) / 2))
    p = count / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    # at 0 of n (n of n) the lower (upper) bound is 0 (1) exactly: centre and half agree
    lo = 0.0 if count == 0 else float(max(0.0, centre - half))
    hi = 1.0 if count == n else float(min(1.0, centre + half))
    return lo, hi


@dataclass(frozen=True)
class Proportion:
    """A probability estimated from samples, with its confidence intervals.

    Attributes
    ----------
    count : int
        Samples with the event (unstable, or the rule failed).
    samples : int
        Samples it is estimated over (those that solved).
    confidence : float
        Two-sided confidence of the intervals [-].
    clopper_pearson : (float, float)
        Clopper-Pearson interval [-] (the default, :data:`INTERVAL_NOTE`).
    wilson : (float, float)
        Wilson interval [-].

    Examples
    --------
    >>> p = proportion(3, 200)
    >>> p.estimate, [round(v, 4) for v in p.interval]
    (0.015, [0.0031, 0.0432])
    """

    count: int
    samples: int
    confidence: float
    clopper_pearson: tuple[float, float]
    wilson: tuple[float, float]

    @property
    def estimate(self) -> float:
        """count / samples [-]; NaN when no sample solved."""
        return self.count / self.samples if self.samples else float("nan")

    @property
    def interval(self) -> tuple[float, float]:
        """The interval of :data:`DEFAULT_INTERVAL` [-]."""
        return self.clopper_pearson

    def text(self) -> str:
        """'0.0120 (12 of 998), 95 % interval 0.0062 to 0.0209 (Clopper-Pearson; Wilson
        ...)' and the like."""
        if not self.samples:
            return "unknown (no sample solved)"
        (lo, hi), (wl, wh) = self.clopper_pearson, self.wilson
        return (f"{self.estimate:.4g} ({self.count} of {self.samples}), "
                f"{100 * self.confidence:g} % interval {lo:.4g} to {hi:.4g} "
                f"(Clopper-Pearson; Wilson {wl:.4g} to {wh:.4g})")

    def to_dict(self) -> dict:
        """Plain-Python form for JSON (the estimate None when no sample solved)."""
        return {"count": self.count, "samples": self.samples,
                "estimate": self.estimate if self.samples else None,
                "interval": list(self.interval), "interval_method": DEFAULT_INTERVAL,
                "clopper_pearson": list(self.clopper_pearson), "wilson": list(self.wilson),
                "confidence": self.confidence}


def proportion(count: int, samples: int, confidence: float = CONFIDENCE) -> Proportion:
    """The :class:`Proportion` of ``count`` events in ``samples``, with both intervals.

    Examples
    --------
    >>> proportion(0, 50).interval[1] == clopper_pearson(0, 50)[1]
    True
    """
    return Proportion(int(count), int(samples), float(confidence),
                      clopper_pearson(count, samples, confidence),
                      wilson(count, samples, confidence))


@dataclass(frozen=True)
class Distribution:
    """Percentiles of an outcome over the samples, beside the nominal design's value.

    The percentiles are those of :func:`numpy.percentile` with its default (linear)
    interpolation between order statistics, Hyndman and Fan's type 7. P1 and P99 of fewer
    than about 100 samples are little more than the extreme sample.

    Attributes
    ----------
    quantity : str
        What is distributed ("onset speed", "least-stable damping ratio").
    samples : int
        Samples the percentiles are over.
    p1, p5, p50, p95 : float
        Percentiles, in the quantity's SI unit (NaN with no sample).
    nominal : float
        The nominal design's value (inf for an onset speed when the nominal design does not
        whirl below the top speed).

    Examples
    --------
    >>> d = distribution("least-stable damping ratio", np.arange(101) / 1000, 0.05)
    >>> d.p5, d.p50, d.nominal
    (0.005, 0.05, 0.05)
    """

    quantity: str
    samples: int
    p1: float
    p5: float
    p50: float
    p95: float
    nominal: float

    @property
    def percentiles(self) -> dict[str, float]:
        """{"P1": ..., "P5": ..., "P50": ..., "P95": ...}."""
        return {f"P{p}": getattr(self, f"p{p}") for p in PERCENTILES}

    def to_dict(self, scale: float = 1.0) -> dict:
        """Plain-Python form for JSON, every value multiplied by ``scale`` (e.g. rad/s to
        rpm); a value that is not finite is left for :func:`stabkit.textout.strict_data`
        to write as None."""
        return {"samples": self.samples,
                **{k: v * scale for k, v in self.percentiles.items()},
                "nominal": self.nominal * scale}


def distribution(quantity: str, values: ArrayLike, nominal: float) -> Distribution:
    """The :class:`Distribution` of ``values`` (finite, one per sample).

    Examples
    --------
    >>> distribution("onset speed", [], np.inf).p50
    nan
    """
    v = np.asarray(values, dtype=float)
    p = np.percentile(v, PERCENTILES) if v.size else np.full(len(PERCENTILES), np.nan)
    return Distribution(quantity, int(v.size), *(float(x) for x in p), float(nominal))


@dataclass(frozen=True)
class Sensitivity:
    """Spearman rank correlation of one input with one outcome.

    The rank correlation rho is the correlation of the ranks of the input and of the
    outcome over the samples: +1 when the outcome rises with the input in every sample
    (whatever the shape of the rise), -1 when it falls, near 0 when it has no monotone
    trend. It measures monotone effects only: an effect with a minimum inside the range
    (U-shaped), or one that shows only together with another input, can give rho near 0.
    It does not split the variance between the inputs (Sobol indices would).

    Attributes
    ----------
    input : str
        The input's field name.
    unit : str
        The input's unit, for display.
    outcome : str
        "damping_ratio" or "onset_speed".
    rho : float
        Rank correlation [-] (NaN when the input or the outcome is constant over the
        samples, or too few samples).
    p_value : float
        Two-sided p-value of :func:`scipy.stats.spearmanr` for rho = 0 [-]: the
        probability of a correlation at least this strong from an input that has no
        effect.
    samples : int
        Samples correlated.
    level : float
        The p-value below which the input is called significant [-] (1 - confidence over
        the number of inputs, Bonferroni's correction for testing them all).
    note : str
        Why rho is NaN, when it is.

    Examples
    --------
    A damping ratio that rises with the input in every sample, however unevenly:

    >>> c = np.arange(1.0, 13.0)
    >>> s = rank_sensitivity(c[:, None], ["c_ii"], ["N s/m"], np.sqrt(c) - 3.0,
    ...                      "damping_ratio")[0]
    >>> s.rho, s.significant
    (1.0, True)
    """

    input: str
    unit: str
    outcome: str
    rho: float
    p_value: float
    samples: int
    level: float
    note: str = ""

    @property
    def significant(self) -> bool:
        """True when the p-value is below :attr:`level`."""
        return bool(self.p_value < self.level)

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"input": self.input, "unit": self.unit, "outcome": self.outcome,
                "rho": self.rho, "p_value": self.p_value, "samples": self.samples,
                "significant": self.significant, "note": self.note}


def rank_sensitivity(values: ArrayLike, names: Sequence[str], units: Sequence[str],
                     outcome: ArrayLike, outcome_name: str, confidence: float = CONFIDENCE
                     ) -> tuple[Sensitivity, ...]:
    """The rank correlation of every input (column of ``values``) with ``outcome``.

    Parameters
    ----------
    values : array_like (n, k)
        Sampled inputs of the n samples correlated.
    names, units : sequence of str
        Field name and unit of each input.
    outcome : array_like (n,)
        The outcome of each sample (finite).
    outcome_name : str
        "damping_ratio" or "onset_speed".
    confidence : float
        1 - confidence, over k, is the p-value below which an input is significant [-].

    Returns
    -------
    tuple of Sensitivity
        In the order of the inputs.

    Examples
    --------
    The second input is the first in reverse order except for one swapped pair:

    >>> a = np.arange(10.0)
    >>> b = np.array([9.0, 8, 7, 6, 5, 4, 3, 2, 0, 1])
    >>> sens = rank_sensitivity(np.c_[a, b], ["a", "b"], ["", ""], a ** 3, "onset_speed")
    >>> [round(s.rho, 4) for s in sens]
    [1.0, -0.9879]
    """
    from scipy.stats import spearmanr

    y = np.asarray(outcome, dtype=float)
    x = np.asarray(values, dtype=float)
    if y.ndim != 1 or x.shape != (y.size, len(names)) or len(units) != len(names):
        raise InputError(f"values must be (samples, inputs) = ({y.size}, {len(names)}) with "
                         f"a unit per input, got shape {x.shape} and {len(units)} units.")
    level = (1.0 - confidence) / max(len(names), 1)
    out = []
    for j, (name, unit) in enumerate(zip(names, units)):
        note = ""
        if y.size < MIN_RANK_SAMPLES:
            note = f"{y.size} samples, fewer than {MIN_RANK_SAMPLES}: not computed"
        elif np.ptp(x[:, j]) == 0:
            note = "the input is constant over the samples"
        elif np.ptp(y) == 0:
            note = "the outcome is constant over the samples"
        if note:
            rho, p = float("nan"), float("nan")
        else:
            res = spearmanr(x[:, j], y)
            rho, p = float(res.statistic), float(res.pvalue)
        out.append(Sensitivity(name, unit, outcome_name, rho, p, int(y.size), level, note))
    return tuple(out)


def _as_vector(name: str, value: ArrayLike, n: int) -> np.ndarray:
    v = np.asarray(value, dtype=float)
    if v.shape != (n,):
        raise InputError(f"{name} must have one value per sample ({n}), got shape "
                         f"{v.shape}.")
    return v


@dataclass(frozen=True)
class ToleranceSummary:
    """What a tolerance study found: probabilities, distributions and sensitivities.

    Every probability and distribution is over the samples that solved (:attr:`solved`
    of :attr:`samples`); the failed ones are in :attr:`failures` with their reasons.

    Attributes
    ----------
    names, units : tuple of str
        The inputs' field names and units (for display).
    samples : int
        Samples drawn.
    solved : int
        Samples that solved.
    failures : dict
        Reason -> indices of the samples that failed for it.
    top_speed : float
        Top of the speed range [rad/s]: instability means an onset below it.
    instability : Proportion
        Probability of an onset of instability below the top speed.
    rules : dict
        Rule name -> Proportion that the rule fails.
    nominal_rules_failed : dict
        Rule name -> whether the rule fails for the nominal design (empty when not given).
    whirl : int
        Solved samples with an onset below the top speed.
    onset : Distribution
        Onset speed [rad/s] over the :attr:`whirl` samples that whirl.
    damping : Distribution
        Least-stable damping ratio at the design speed [-] over the solved samples.
    sensitivity : tuple of Sensitivity
        Rank correlation of each input with the damping ratio, then (when at least
        :data:`MIN_RANK_SAMPLES` samples whirl) with the onset speed.
    damping_ratio : ndarray (samples,)
        Least-stable damping ratio of each sample [-] (NaN for a failed one).
    confidence : float
        Confidence of the intervals [-].

    Examples
    --------
    Twelve samples of a damping that rises with the input; none whirls:

    >>> from stabkit.tolerance_stats import summarise
    >>> c = np.linspace(2.0, 4.0, 12)
    >>> s = summarise(c[:, None], ["c_ii"], ["N s/m"], np.full(12, np.inf), 0.01 * c,
    ...               top_speed=2000.0, nominal_onset_speed=np.inf, nominal_damping_ratio=0.03)
    >>> s.instability.count, round(s.instability.interval[1], 4), s.sensitivity[0].rho
    (0, 0.2646, 1.0)
    >>> s.to_dict()["onset_speed_rpm"]["P50"] is None
    True
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    samples: int
    solved: int
    failures: dict[str, tuple[int, ...]]
    top_speed: float
    instability: Proportion
    rules: dict[str, Proportion]
    nominal_rules_failed: dict[str, bool]
    whirl: int
    onset: Distribution
    damping: Distribution
    sensitivity: tuple[Sensitivity, ...]
    damping_ratio: np.ndarray
    confidence: float

    @property
    def failed(self) -> int:
        """Samples that failed to solve."""
        return self.samples - self.solved

    @property
    def stable(self) -> int:
        """Solved samples without an onset below the top speed."""
        return self.solved - self.whirl

    def worst(self, k: int) -> np.ndarray:
        """Indices of the ``k`` least-damped samples that solved, least damped first (ties
        in sample order); fewer when fewer solved.

        Examples
        --------
        >>> from stabkit.tolerance_stats import summarise
        >>> s = summarise(np.array([[1.0], [2.0], [3.0]]), ["c"], ["N s/m"],
        ...               [np.inf, np.inf, np.inf], [0.03, -0.01, 0.02], 1000.0,
        ...               np.inf, 0.02)
        >>> s.worst(2).tolist()
        [1, 2]
        """
        if int(k) != k or k < 0:
            raise InputError(f"worst(k) needs an integer k >= 0, got {k}.")
        solved = np.flatnonzero(np.isfinite(self.damping_ratio))
        order = np.argsort(self.damping_ratio[solved], kind="stable")
        return solved[order[: int(k)]]

    def _by_outcome(self, outcome: str) -> tuple[Sensitivity, ...]:
        return tuple(s for s in self.sensitivity if s.outcome == outcome)

    def lines(self) -> list[str]:
        """The summary as text lines (speeds in rpm; the failure reasons with their control
        characters made visible, :func:`stabkit.textout.clean_text`)."""
        rpm = _RPM
        out = [f"tolerance study: {self.samples:,} samples, {self.solved:,} solved, "
               f"{self.failed:,} failed; probabilities and percentiles over the "
               f"{self.solved:,} that solved"]
        for reason, idx in self.failures.items():
            shown = ", ".join(str(i) for i in idx[:10]) + (", ..." if len(idx) > 10 else "")
            out.append(f"  failed: {len(idx)} x {clean_text(reason)} (samples {shown})")
        out.append(f"probability of instability below {self.top_speed * rpm:,.0f} rpm: "
                   f"{self.instability.text()}")
        for rule, p in self.rules.items():
            nominal = self.nominal_rules_failed.get(rule)
            beside = "" if nominal is None else \
                f"; nominal design {'fails' if nominal else 'passes'}"
            out.append(f"probability that rule {rule} fails: {p.text()}{beside}")
        o = self.onset
        nominal = ("none below the top speed" if not np.isfinite(o.nominal)
                   else f"{o.nominal * rpm:,.0f} rpm")
        head = (f"onset speed over the {self.whirl:,} samples that whirl below the top "
                f"speed ({self.stable:,} stable up to it)")
        if self.whirl:
            out.append(f"{head}: " + ", ".join(f"{k} {v * rpm:,.0f}" for k, v in
                                               o.percentiles.items())
                       + f" rpm; nominal {nominal}")
        else:
            out.append(f"{head}; nominal {nominal}")
        d = self.damping
        if d.samples:
            out.append("least-stable damping ratio at the design speed: " + ", ".join(
                f"{k} {v:.4g}" for k, v in d.percentiles.items())
                + f"; nominal {d.nominal:.4g}")
        for outcome, words in (("damping_ratio", "the least-stable damping ratio"),
                               ("onset_speed", "the onset speed")):
            sens = self._by_outcome(outcome)
            if not sens:
                continue
            out.append(f"sensitivity: Spearman rank correlation with {words} over "
                       f"{sens[0].samples:,} samples (* significant, p < {sens[0].level:.2g})")
            for s in sorted(sens, key=lambda s: -abs(np.nan_to_num(s.rho))):
                label = f"{s.input} [{s.unit}]" if s.unit else s.input
                if s.note:
                    out.append(f"  {label}: {s.note}")
                else:
                    out.append(f"  {label}: rho = {s.rho:+.3f} (p = {s.p_value:.2g})"
                               + (" *" if s.significant else ""))
        if self.whirl and self.whirl < MIN_RANK_SAMPLES:
            out.append(f"sensitivity of the onset speed: not computed, {self.whirl} samples "
                       f"whirl (fewer than {MIN_RANK_SAMPLES})")
        return out

    def to_dict(self) -> dict:
        """Strict-JSON form (speeds in rpm): every value that is not a finite number is
        None, with its path and reason listed under ``"unknown"``
        (:func:`stabkit.textout.strict_data`) and, where it has a meaning, a field
        saying it (an onset percentile with no sample that whirls, a nominal design
        stable below the top speed)."""
        rpm = _RPM
        onset = self.onset.to_dict(rpm)
        onset.update(stable_below_top_speed=self.stable,
                     nominal_whirls=bool(np.isfinite(self.onset.nominal)),
                     note=("over the samples that whirl below the top speed; the nominal "
                           "is null when the nominal design does not whirl below it"
                           + ("; no sample whirls, so the percentiles are null"
                              if not self.whirl else "")))
        sens = {
            "method": "Spearman rank correlation",
            "note": ("rank correlation of each input with the outcome over the samples: "
                     "+1 or -1 for a monotone effect, near 0 for none; monotone effects "
                     "only (a U-shaped effect or an interaction can give 0); an input is "
                     "significant when its p-value (scipy.stats.spearmanr, two-sided) is "
                     "below 1 - confidence over the number of inputs (Bonferroni)"),
            "damping_ratio": [s.to_dict() for s in self._by_outcome("damping_ratio")],
            "onset_speed": [s.to_dict() for s in self._by_outcome("onset_speed")],
        }
        if not sens["onset_speed"]:
            sens["onset_speed_note"] = (f"{self.whirl} samples whirl below the top speed, "
                                        f"fewer than {MIN_RANK_SAMPLES}: not computed")
        return strict_data({
            "inputs": [{"name": n, "unit": u} for n, u in zip(self.names, self.units)],
            "samples": self.samples, "solved": self.solved, "failed": self.failed,
            "failures": [{"reason": r, "count": len(i), "samples": list(i)}
                         for r, i in self.failures.items()],
            "over": (f"every probability and percentile is over the {self.solved} samples "
                     f"that solved; the {self.failed} failed ones are under failures"),
            "top_speed_rpm": self.top_speed * rpm,
            "confidence": self.confidence,
            "interval_method": DEFAULT_INTERVAL, "interval_note": INTERVAL_NOTE,
            "instability_below_top_speed": self.instability.to_dict(),
            "rules_fail": {r: {**p.to_dict(),
                               "nominal_fails": self.nominal_rules_failed.get(r)}
                           for r, p in self.rules.items()},
            "onset_speed_rpm": onset,
            "damping_ratio": {**self.damping.to_dict(),
                              "note": "least-stable damping ratio at the design speed over "
                                      "the samples that solved"},
            "sensitivity": sens,
            "least_damped_samples": self.worst(10).tolist(),
        })

    def plot(self, ax=None, outcome: str = "damping_ratio"):
        """Tornado chart of the sensitivities: a bar of rank correlation per input, the
        strongest at the top, those not significant in light grey.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
        outcome : str
            "damping_ratio" or "onset_speed".

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if outcome not in ("damping_ratio", "onset_speed"):
            raise InputError(f"outcome must be 'damping_ratio' or 'onset_speed', got "
                             f"{outcome!r}.")
        sens = sorted(self._by_outcome(outcome), key=lambda s: abs(np.nan_to_num(s.rho)))
        if ax is None:
            _, ax = plt.subplots(figsize=(6.0, 1.2 + 0.4 * max(len(sens), 1)))
        y = np.arange(len(sens))
        rho = np.array([np.nan_to_num(s.rho) for s in sens])
        colours = ["0.2" if s.significant else "0.8" for s in sens]
        ax.barh(y, rho, color=colours, edgecolor="k", lw=0.6)
        for yi, s, r in zip(y, sens, rho):       # the value on the other side of zero
            text = s.note or f"{s.rho:+.2f} (p = {s.p_value:.1g})"
            ax.annotate(text, (0.0, yi), xytext=(-4 if r >= 0 else 4, 0),
                        textcoords="offset points", va="center", fontsize=7,
                        ha="right" if r >= 0 else "left")
        ax.set_yticks(y, [f"{s.input} [{s.unit}]" if s.unit else s.input for s in sens])
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlim(-1.05, 1.05)
        words = "least-stable damping ratio" if outcome == "damping_ratio" else "onset speed"
        ax.set_xlabel(f"Spearman rank correlation with the {words} [-]")
        level = sens[0].level if sens else (1 - self.confidence)
        ax.set_title(f"sensitivity over {sens[0].samples if sens else 0} samples "
                     f"(grey: not significant, p >= {level:.2g})", fontsize=9)
        return ax

    def plot_distribution(self, ax=None):
        """Histogram of the least-stable damping ratio over the solved samples, with the
        nominal value and the P5 and P95 lines.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.0, 4.0))
        zeta = self.damping_ratio[np.isfinite(self.damping_ratio)]
        ax.hist(zeta, bins="auto", color="0.75", edgecolor="k", lw=0.5)
        d = self.damping
        ax.axvline(d.nominal, color="k", lw=1.5, label=f"nominal ζ = {d.nominal:.4g}")
        ax.axvline(d.p5, color="k", lw=1.0, ls="--", label=f"P5 = {d.p5:.4g}")
        ax.axvline(d.p95, color="k", lw=1.0, ls=":", label=f"P95 = {d.p95:.4g}")
        ax.set_xlabel("least-stable damping ratio at the design speed ζ [-]")
        ax.set_ylabel("samples")
        ax.set_title(f"{self.solved} of {self.samples} samples solved", fontsize=9)
        ax.legend(fontsize=8)
        return ax


def summarise(values: ArrayLike, names: Sequence[str], units: Sequence[str],
              onset_speed: ArrayLike, damping_ratio: ArrayLike, top_speed: float, nominal_onset_speed: float,
              nominal_damping_ratio: float, rules_failed: Mapping[str, Sequence[bool]]
              | None = None, failure: Sequence[str | None] | None = None, *,
              nominal_rules_failed: Mapping[str, bool] | None = None,
              confidence: float = CONFIDENCE) -> ToleranceSummary:
    """Summarise the outcomes of the samples of a tolerance study.

    Parameters
    ----------
    values : array_like (n, k)
        The sampled inputs, one row per sample.
    names, units : sequence of str
        Field name and unit (for display) of each of the k inputs.
    onset_speed : array_like (n,)
        Onset speed of instability of each sample [rad/s]; inf when stable over the
        searched range (NaN for a failed sample).
    damping_ratio : array_like (n,)
        Least-stable damping ratio of each sample at the design speed [-] (NaN for a
        failed sample).
    top_speed : float
        Top of the speed range [rad/s]: a sample is unstable when its onset is below it.
    nominal_onset_speed, nominal_damping_ratio : float
        The nominal design's onset speed [rad/s] (inf when stable over the range) and
        least-stable damping ratio [-].
    rules_failed : dict, optional
        Rule name -> whether the rule fails, per sample (n,).
    failure : sequence of str or None, optional
        Per sample: why it failed to solve, or None when it solved. A sample that
        solved must have a finite damping ratio and an onset speed that is not NaN.
    nominal_rules_failed : dict, optional
        Rule name -> whether the rule fails for the nominal design.
    confidence : float
        Two-sided confidence of the intervals [-].

    Returns
    -------
    ToleranceSummary

    Raises
    ------
    InputError
        On arrays of the wrong shape, an input that is not finite, a nominal outcome that
        is not a number, or a sample with a NaN outcome and no reason.

    Notes
    -----
    Each probability has two intervals at ``confidence``; Clopper-Pearson's is the default
    (:data:`INTERVAL_NOTE`): it is exact, never covering less than the confidence, which
    a bound on a rare event (1 in 1,000) needs, and Wilson's shorter one is given beside
    it. The sensitivities are Spearman rank correlations with their p-values
    (:class:`Sensitivity`: monotone effects only).

    Examples
    --------
    Five samples of one input, one of which failed:

    >>> from stabkit.tolerance_stats import summarise
    >>> s = summarise(np.array([[1.0], [2.0], [3.0], [4.0], [5.0]]), ["c_ii"], ["N s/m"],
    ...               [900.0, np.inf, np.inf, np.nan, np.inf], [-0.01, 0.01, 0.02, np.nan, 0.04],
    ...               top_speed=1000.0, nominal_onset_speed=np.inf, nominal_damping_ratio=0.02,
    ...               failure=[None, None, None, "film did not converge", None])
    >>> s.solved, s.instability.count, s.failures
    (4, 1, {'film did not converge': (3,)})
    >>> s.lines()[0]
    'tolerance study: 5 samples, 4 solved, 1 failed; probabilities and percentiles over the 4 that solved'
    """
    x = np.asarray(values, dtype=float)
    if x.ndim != 2 or x.shape[1] != len(names) or len(units) != len(names):
        raise InputError(f"values must be (samples, inputs) with a name and a unit per "
                         f"input, got shape {x.shape}, {len(names)} names, {len(units)} "
                         f"units.")
    if not np.all(np.isfinite(x)):
        raise InputError("values: every sampled input must be a finite number.")
    if np.isnan(nominal_onset_speed) or not np.isfinite(nominal_damping_ratio):
        raise InputError(f"the nominal design's onset speed ({nominal_onset_speed}) and "
                         f"damping ratio ({nominal_damping_ratio}) must be numbers (the "
                         f"onset inf when it is stable over the range).")
    n = x.shape[0]
    onset = _as_vector("onset_speed", onset_speed, n)
    zeta = _as_vector("damping_ratio", damping_ratio, n)
    reasons = [None] * n if failure is None else list(failure)
    if len(reasons) != n:
        raise InputError(f"failure must have one entry per sample ({n}), got "
                         f"{len(reasons)}.")
    ok = np.array([r is None for r in reasons], dtype=bool)
    for i in np.flatnonzero(ok):
        if not np.isfinite(zeta[i]) or np.isnan(onset[i]):
            raise InputError(f"sample {i} has no failure reason but its damping ratio "
                             f"{zeta[i]} or onset speed {onset[i]} is not a number; give "
                             f"the reason it failed.")
    failures: dict[str, list[int]] = {}
    for i in np.flatnonzero(~ok):
        if not isinstance(reasons[i], str) or not reasons[i].strip():
            raise InputError(f"sample {i}: a failure reason must be a non-empty string, "
                             f"got {reasons[i]!r}.")
        failures.setdefault(reasons[i], []).append(int(i))
    top = float(top_speed)
    solved = int(ok.sum())
    whirls = ok & (onset < top)
    rules = {}
    for rule, flags in (rules_failed or {}).items():
        f = np.asarray(flags)
        if f.shape != (n,):
            raise InputError(f"rules_failed[{rule!r}] must have one value per sample ({n}), "
                             f"got shape {f.shape}.")
        rules[rule] = proportion(int(np.sum(f.astype(bool) & ok)), solved, confidence)
    nominal_onset = float(nominal_onset_speed)
    sens = rank_sensitivity(x[ok], names, units, zeta[ok], "damping_ratio", confidence)
    if whirls.sum() >= MIN_RANK_SAMPLES:
        sens += rank_sensitivity(x[whirls], names, units, onset[whirls], "onset_speed",
                                 confidence)
    return ToleranceSummary(
        names=tuple(names), units=tuple(units), samples=n, solved=solved,
        failures={r: tuple(i) for r, i in failures.items()}, top_speed=top,
        instability=proportion(int(whirls.sum()), solved, confidence), rules=rules,
        nominal_rules_failed={r: bool(v) for r, v in (nominal_rules_failed or {}).items()},
        whirl=int(whirls.sum()),
        onset=distribution("onset speed", onset[whirls],
                           nominal_onset if nominal_onset < top else np.inf),
        damping=distribution("least-stable damping ratio", zeta[ok], nominal_damping_ratio),
        sensitivity=sens, damping_ratio=np.where(ok, zeta, np.nan),
        confidence=float(confidence))
