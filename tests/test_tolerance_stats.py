"""The statistics of a tolerance study (stabkit.tolerance_stats), against independent facts:
the definition of the Clopper-Pearson interval (scipy.stats.binom), its and Wilson's
published values (Newcombe 1998, Table II), the zero-failure bound and the rule of three,
Wilson's interval as the roots of its quadratic, percentiles against numpy, rank
correlations computable by hand; and the probability of instability of a rotor whose
stable set is known in closed form (the rigid-support criterion kappa <= 2 zeta_n), from
the eigenvalues of stabkit's model of each sample.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.stats import binom, norm

from stabkit.errors import InputError
from stabkit.film.coefficients import FilmCoefficients
from stabkit.models import RotorBearingSystem
from stabkit.rules import evaluate_rules
from stabkit.stability import modal_analysis, rigid_support_criterion, threshold_speed
from stabkit.tolerance_stats import (DEFAULT_INTERVAL, MIN_RANK_SAMPLES, clopper_pearson,
                                     distribution, proportion, rank_sensitivity, summarise,
                                     wilson)

ALPHA = 0.05


# --- Clopper-Pearson -------------------------------------------------------------------

@pytest.mark.parametrize("count, n", [(1, 10), (3, 50), (12, 998), (81, 263), (49, 50)])
def test_clopper_pearson_meets_its_definition(count, n):
    """The lower bound is the p at which P(X >= count) = alpha/2, the upper the p at which
    P(X <= count) = alpha/2 (Clopper and Pearson 1934)."""
    lo, hi = clopper_pearson(count, n, 1 - ALPHA)
    assert binom.sf(count - 1, n, lo) == pytest.approx(ALPHA / 2, rel=1e-9)
    assert binom.cdf(count, n, hi) == pytest.approx(ALPHA / 2, rel=1e-9)


@pytest.mark.parametrize("n", [1, 10, 100, 1000])
def test_clopper_pearson_with_no_or_only_events(n):
    """With no event P(X <= 0) = (1 - p)^n = alpha/2 gives 1 - (alpha/2)^(1/n); with only
    events the lower bound is (alpha/2)^(1/n)."""
    assert clopper_pearson(0, n) == (0.0, pytest.approx(1 - (ALPHA / 2) ** (1 / n),
                                                         rel=1e-12))
    assert clopper_pearson(n, n) == (pytest.approx((ALPHA / 2) ** (1 / n), rel=1e-12), 1.0)


def test_rule_of_three():
    """No event in n: the one-sided 95 % upper bound (the two-sided 90 % interval's) is
    about 3/n for n large (Hanley and Lippman-Hand 1983), exactly -ln(0.05)/n = 2.996/n
    in the limit; the two-sided 95 % one tends to -ln(0.025)/n = 3.689/n."""
    n = 100_000
    upper90 = clopper_pearson(0, n, 0.90)[1]
    assert n * upper90 == pytest.approx(3.0, rel=2e-3)
    assert n * upper90 == pytest.approx(-np.log(0.05), rel=1e-4)
    assert n * clopper_pearson(0, n)[1] == pytest.approx(-np.log(0.025), rel=1e-4)


# Newcombe (1998), Table II: the "exact" (Clopper-Pearson, method 5) and score (Wilson,
# method 3) 95 % intervals, to the four decimals printed
NEWCOMBE = [((81, 263), (0.2527, 0.3676), (0.2553, 0.3662)),
            ((15, 148), (0.0578, 0.1617), (0.0624, 0.1605)),
            ((0, 20), (0.0000, 0.1684), (0.0000, 0.1611)),
            ((1, 29), (0.0009, 0.1776), (0.0061, 0.1718))]


@pytest.mark.parametrize("case, exact, score", NEWCOMBE)
def test_intervals_against_published_values(case, exact, score):
    assert clopper_pearson(*case) == pytest.approx(exact, abs=5e-5)
    assert wilson(*case) == pytest.approx(score, abs=5e-5)


# --- Wilson ----------------------------------------------------------------------------

@pytest.mark.parametrize("count, n", [(0, 20), (1, 29), (15, 148), (500, 1000), (20, 20)])
def test_wilson_bounds_are_the_roots_of_its_quadratic(count, n):
    """Wilson's bounds are the p with (count/n - p)^2 = z^2 p (1 - p)/n (Wilson 1927)."""
    z = norm.ppf(1 - ALPHA / 2)
    ph = count / n
    # (1 + z^2/n) p^2 - (2 ph + z^2/n) p + ph^2 = 0
    roots = np.sort(np.roots([1 + z * z / n, -(2 * ph + z * z / n), ph * ph]).real)
    assert wilson(count, n) == pytest.approx(tuple(roots), abs=1e-12)


def coverage(interval, n: int, p: float) -> float:
    """The probability that ``interval`` of X ~ Bin(n, p) contains p, summed exactly."""
    k = np.arange(n + 1)
    inside = [lo <= p <= hi for lo, hi in (interval(int(i), n) for i in k)]
    return float(np.sum(binom.pmf(k, n, p) * np.array(inside)))


def test_coverage_of_the_intervals():
    """What the docs claim of the two intervals (Brown, Cai and DasGupta 2001): the
    Clopper-Pearson interval covers p with probability at least 95 % for every p; Wilson's
    covers close to 95 % on average but less for some p."""
    n, ps = 50, np.linspace(0.01, 0.99, 99)
    cp = [coverage(clopper_pearson, n, p) for p in ps]
    wi = [coverage(wilson, n, p) for p in ps]
    assert min(cp) >= 0.95
    assert min(wi) < 0.95 and abs(np.mean(wi) - 0.95) < abs(np.mean(cp) - 0.95)


def test_intervals_are_refused_for_impossible_counts():
    for count, n in ((3, 2), (-1, 5), (1.5, 4)):
        with pytest.raises(InputError):
            clopper_pearson(count, n)
    with pytest.raises(InputError):
        wilson(1, 10, confidence=1.0)


def test_proportion_reports_both_intervals_with_the_default():
    p = proportion(12, 998)
    d = p.to_dict()
    assert DEFAULT_INTERVAL == "clopper-pearson"
    assert d["interval_method"] == DEFAULT_INTERVAL and d["interval"] == d["clopper_pearson"]
    assert d["wilson"] == list(wilson(12, 998))
    assert p.estimate == 12 / 998


# --- percentiles -----------------------------------------------------------------------

def test_percentiles_of_a_known_sample():
    """0, 1, ..., 100: the k-th percentile is k; a random sample against numpy."""
    d = distribution("x", np.arange(101.0), 50.0)
    assert (d.p1, d.p5, d.p50, d.p95) == (1.0, 5.0, 50.0, 95.0)
    x = np.random.default_rng(3).normal(size=257)
    d = distribution("x", x, 0.0)
    assert [d.p1, d.p5, d.p50, d.p95] == list(np.percentile(x, [1, 5, 50, 95]))
    assert d.samples == 257


# --- rank correlation ------------------------------------------------------------------

def test_spearman_by_hand():
    """Neighbouring pairs swapped in ten samples: every rank differs by 1, so
    rho = 1 - 6 * 10 / (10 (10^2 - 1)) = 31/33."""
    x = np.arange(1.0, 11.0)
    y = np.array([2.0, 1, 4, 3, 6, 5, 8, 7, 10, 9])
    s = rank_sensitivity(x[:, None], ["x"], [""], y, "damping_ratio")[0]
    assert s.rho == pytest.approx(31 / 33, rel=1e-12)


def test_monotone_transform_and_independent_input():
    rng = np.random.default_rng(20261218)
    x = rng.uniform(1.0, 2.0, size=(500, 2))
    zeta = np.exp(3 * x[:, 0]) - 20.0             # monotone in x0, independent of x1
    sens = rank_sensitivity(x, ["x0", "x1"], ["mm", "K"], zeta, "damping_ratio")
    assert sens[0].rho == pytest.approx(1.0, abs=1e-12) and sens[0].significant
    assert abs(sens[1].rho) < 0.1 and sens[1].p_value > 0.05 and not sens[1].significant
    assert sens[0].level == pytest.approx(0.05 / 2)


def test_rank_correlation_not_computed_where_it_means_nothing():
    x = np.c_[np.arange(12.0), np.ones(12)]
    sens = rank_sensitivity(x, ["a", "b"], ["", ""], np.arange(12.0), "damping_ratio")
    assert np.isnan(sens[1].rho) and "constant" in sens[1].note and not sens[1].significant
    few = rank_sensitivity(x[:MIN_RANK_SAMPLES - 1], ["a", "b"], ["", ""],
                           np.arange(MIN_RANK_SAMPLES - 1.0), "damping_ratio")
    assert all(np.isnan(s.rho) and "fewer" in s.note for s in few)


# --- the summary -----------------------------------------------------------------------

def synthetic(n=200, seed=5, failed=(7, 19, 23)):
    """A study of two inputs where the damping falls with the first and the onset is
    below the top speed when the damping at the design speed is low."""
    rng = np.random.default_rng(seed)
    x = np.c_[rng.uniform(-2, 2, n), rng.uniform(0.5, 3.0, n)]
    zeta = 0.05 - 0.02 * x[:, 0] + 0.002 * rng.normal(size=n)
    onset = np.where(zeta < 0.03, 1000.0 * (1 + zeta), np.inf)
    reasons = [None] * n
    for i in failed:
        zeta[i] = onset[i] = np.nan
        reasons[i] = "film did not converge" if i != 23 else "bush contact"
    rules = {"stability": zeta < 0.0, "cross_coupling_ratio": np.zeros(n, bool)}
    return x, zeta, onset, reasons, rules


def test_summary_counts_failed_samples_with_their_reasons():
    x, zeta, onset, reasons, rules = synthetic()
    s = summarise(x, ["clearance", "o_ring_factor"], ["um", "-"], onset, zeta, 1100.0,
                  np.inf, 0.05, rules, reasons)
    assert s.samples == 200 and s.solved == 197 and s.failed == 3
    assert s.failures == {"film did not converge": (7, 19), "bush contact": (23,)}
    ok = np.array([r is None for r in reasons])
    assert s.instability.samples == 197
    assert s.instability.count == int(np.sum(onset[ok] < 1100.0))
    assert s.rules["stability"].count == int(np.sum(zeta[ok] < 0))
    text = "\n".join(s.lines())
    assert "3 failed" in text and "2 x film did not converge (samples 7, 19)" in text
    assert "over the 197 that solved" in text
    assert "instability below 10,504 rpm" in text        # 1100 rad/s = 10,504 rpm
    d = s.to_dict()
    assert d["failed"] == 3 and {f["reason"]: f["count"] for f in d["failures"]} == \
        {"film did not converge": 2, "bush contact": 1}


def test_a_nan_outcome_without_its_reason_is_refused():
    x, zeta, onset, reasons, rules = synthetic()
    reasons[7] = None
    with pytest.raises(InputError, match="sample 7"):
        summarise(x, ["a", "b"], ["", ""], onset, zeta, 1100.0, np.inf, 0.05, rules, reasons)


def test_inputs_and_nominal_must_be_numbers():
    x, zeta, onset, reasons, rules = synthetic()
    with pytest.raises(InputError, match="nominal"):
        summarise(x, ["a", "b"], ["", ""], onset, zeta, 1100.0, np.nan, 0.05, rules, reasons)
    x[0, 1] = np.nan
    with pytest.raises(InputError, match="finite"):
        summarise(x, ["a", "b"], ["", ""], onset, zeta, 1100.0, np.inf, 0.05, rules, reasons)


def test_distributions_and_worst_samples():
    x, zeta, onset, reasons, rules = synthetic()
    s = summarise(x, ["a", "b"], ["um", "-"], onset, zeta, 1100.0, 1030.0, 0.05, rules,
                  reasons)
    ok = np.isfinite(zeta)
    whirl = ok & (onset < 1100.0)
    assert s.whirl == whirl.sum() and s.stable == ok.sum() - whirl.sum()
    assert [s.damping.p1, s.damping.p5, s.damping.p50, s.damping.p95] == \
        list(np.percentile(zeta[ok], [1, 5, 50, 95]))
    assert [s.onset.p1, s.onset.p95] == list(np.percentile(onset[whirl], [1, 95]))
    assert s.onset.nominal == 1030.0 and s.damping.nominal == 0.05
    worst = s.worst(5)
    assert list(worst) == list(np.flatnonzero(ok)[np.argsort(zeta[ok])][:5])
    assert s.worst(500).size == 197


def test_sensitivity_of_both_outcomes():
    x, zeta, onset, reasons, rules = synthetic()
    s = summarise(x, ["a", "b"], ["um", "-"], onset, zeta, 1100.0, np.inf, 0.05, rules,
                  reasons)
    by = {(t.outcome, t.input): t for t in s.sensitivity}
    assert by["damping_ratio", "a"].rho < -0.9 and by["damping_ratio", "a"].significant
    assert not by["damping_ratio", "b"].significant
    assert ("onset_speed", "a") in by and by["onset_speed", "a"].samples == s.whirl


def test_to_dict_is_strict_json():
    """Nothing whirls, the nominal is stable, an input is constant: nulls with notes."""
    rng = np.random.default_rng(1)
    x = np.c_[rng.uniform(size=30), np.full(30, 2.0)]
    zeta = 0.05 + 0.01 * x[:, 0]
    s = summarise(x, ["a", "b"], ["", ""], np.full(30, np.inf), zeta, 1000.0, np.inf, 0.05)
    d = s.to_dict()
    text = json.dumps(d, allow_nan=False)
    assert json.loads(text) == d
    assert d["onset_speed_rpm"]["P50"] is None and d["onset_speed_rpm"]["nominal"] is None
    assert not d["onset_speed_rpm"]["nominal_whirls"]
    assert "no sample whirls" in d["onset_speed_rpm"]["note"]
    assert {u["path"] for u in d["unknown"]} >= {"/onset_speed_rpm/P50",
                                                 "/onset_speed_rpm/nominal"}
    assert d["interval_method"] == "clopper-pearson" and "exact" in d["interval_note"]
    assert d["sensitivity"]["damping_ratio"][1]["rho"] is None
    assert "onset_speed_note" in d["sensitivity"]


def test_plots():
    x, zeta, onset, reasons, rules = synthetic()
    s = summarise(x, ["a", "b"], ["um", "-"], onset, zeta, 1100.0, np.inf, 0.05, rules,
                  reasons)
    ax = s.plot()
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels == ["b [-]", "a [um]"]              # strongest at the top
    bars = ax.patches
    assert bars[1].get_width() < -0.9
    assert bars[0].get_facecolor()[:3] == pytest.approx((0.8, 0.8, 0.8))   # grey
    assert s.plot(outcome="onset_speed").get_xlabel().endswith("onset speed [-]")
    ax = s.plot_distribution()
    assert ax.get_xlabel().startswith("least-stable damping ratio")
    lines = [line.get_xdata()[0] for line in ax.get_lines()]
    assert lines == [0.05, s.damping.p5, s.damping.p95]


# --- the exact case --------------------------------------------------------------------

M, K, TOP = 1.0, 1e6, 3000.0          # kg, N/m, rad/s: omega_n = 1000 rad/s
KAPPA_TOP = 0.2                       # k_ij / k_ii at the top speed
C_RANGE = (150.0, 350.0)              # uniform direct film damping c_ii [N s/m]


def system_at(c_ii: float):
    """The rigidly mounted rotor on a film whose cross-coupled stiffness grows with speed
    (as a plain journal bearing's, k_ij ~ c omega / 2): speed [rad/s] -> system."""
    def at(speed: float) -> RotorBearingSystem:
        film = FilmCoefficients.isotropic(K, KAPPA_TOP * K * speed / TOP, c_ii)
        return RotorBearingSystem(M, film)
    return at


def test_probability_of_instability_of_an_exact_case():
    """kappa(omega) = 0.2 omega / omega_top and zeta_n = c_ii / (2 m omega_n): the rotor
    whirls below the top speed exactly when 0.2 > 2 zeta_n (Waumans et al. 2011, eq. 12),
    c_ii < 200 N s/m; with c_ii uniform on [150, 350] N s/m the probability is exactly
    50/200 = 1/4. Each sample's onset and damping come from the eigenvalues of stabkit's
    model, not from the criterion."""
    rng = np.random.default_rng(16)
    n = 400
    c = rng.uniform(*C_RANGE, size=n)
    unrelated = rng.uniform(-1.0, 1.0, size=n)       # an input the model does not see
    onset = np.empty(n)
    zeta = np.empty(n)
    growth = np.empty(n)
    rules = {"rigid_support_criterion": np.zeros(n, bool), "stability": np.zeros(n, bool)}
    for i, ci in enumerate(c):
        at = system_at(ci)
        th = threshold_speed(at, (TOP / 100, TOP))
        onset[i] = np.inf if th.stable_range else th.speed
        system = at(TOP)
        modes = modal_analysis(system.model())
        zeta[i] = modes.least_stable.damping_ratio
        growth[i] = modes.eigenvalues.real.max()
        for r in evaluate_rules(system.groups(), zeta[i]):
            if r.rule in rules:
                rules[r.rule][i] = r.status == "fail"
    nominal = modal_analysis(system_at(250.0)(TOP).model()).least_stable.damping_ratio
    s = summarise(np.c_[c, unrelated], ["film.c_direct", "unrelated"], ["N s/m", "-"],
                  onset, zeta, TOP, np.inf, nominal, rules)

    exact = (200.0 - C_RANGE[0]) / (C_RANGE[1] - C_RANGE[0])
    lo, hi = s.instability.clopper_pearson
    assert lo < exact < hi
    wl, wh = s.instability.wilson
    assert wl < exact < wh
    for rule in rules:
        assert s.rules[rule].count == s.instability.count

    # the criterion's boundary is the eigenvalues' sign change, sample by sample
    away = np.abs(c - 200.0) > 1e-6 * 200.0
    criterion = np.array([rigid_support_criterion(M, system_at(ci)(TOP).film).stable
                          for ci in c])
    assert np.all((growth[away] < 0) == criterion[away])
    assert np.all((onset[away] < TOP) == ~criterion[away])
    # and the onset where kappa(omega) = 2 zeta_n: omega = 15 c_ii [rad/s]
    whirl = onset < TOP
    assert onset[whirl] == pytest.approx(TOP * 2 * (c[whirl] / 2000.0) / KAPPA_TOP,
                                         rel=1e-6)

    by = {(t.outcome, t.input): t for t in s.sensitivity}
    assert by["damping_ratio", "film.c_direct"].rho > 0.99
    assert by["damping_ratio", "film.c_direct"].significant
    assert not by["damping_ratio", "unrelated"].significant
    assert by["onset_speed", "film.c_direct"].rho == pytest.approx(1.0)


def test_wilson_bounds_are_exact_at_none_and_all():
    """At 0 of n the Wilson interval starts at 0 exactly, at n of n it ends at 1 (the
    closed form's centre and half-width agree there; rounding must not show 3e-17)."""
    for n in (1, 12, 16, 1000):
        assert wilson(0, n)[0] == 0.0 and wilson(n, n)[1] == 1.0
