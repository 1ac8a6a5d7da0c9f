"""Paired comparison by seed, the rule the project uses wherever a change must not move an ensemble
(tests/sim/test_sleeping_equivalence.cpp states it for C++):

  equivalent: the 90 % CI of the mean paired difference lies inside ± margin, the margin a quarter
              of the reference's between-seed standard deviation (two one-sided t-tests at 5 %);
  different:  the 95 % CI of the mean paired difference excludes zero.

Imported by experiments/bench/consolidation_length.py and experiments/paired_sweep.py.
"""
import csv
import math
import statistics

MARGIN_OF_SPREAD = 0.25
# Student t quantiles by degrees of freedom: one-sided 95 % (two-sided 90 %) and two-sided 95 %.
_T90 = [6.314, 2.920, 2.353, 2.132, 2.015, 1.943, 1.895, 1.860, 1.833, 1.812, 1.796, 1.782, 1.771, 1.761, 1.753]
_T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131]


def _t(table, df):
    return table[min(df, len(table)) - 1]


def mean_ci(values):
    """Mean of a sample with its two-sided 95 % t-interval: (mean, low, high); NaN bounds below 2 values."""
    n = len(values)
    m = statistics.fmean(values)
    if n < 2:
        return m, float("nan"), float("nan")
    half = _t(_T95, n - 1) * statistics.stdev(values) / math.sqrt(n)
    return m, m - half, m + half


def compare(reference, candidate):
    """Paired comparison of two equally long lists (one value per seed, same order); None below 2 pairs."""
    n = len(reference)
    if n < 2 or len(candidate) != n:
        return None
    diff = [c - r for r, c in zip(reference, candidate)]
    sd = statistics.stdev(reference)
    mean = statistics.mean(diff)
    spread = statistics.stdev(diff) / math.sqrt(n)
    half90, half95 = _t(_T90, n - 1) * spread, _t(_T95, n - 1) * spread
    margin = MARGIN_OF_SPREAD * sd
    corr = (statistics.correlation(reference, candidate)
            if sd > 0 and statistics.stdev(candidate) > 0 else float("nan"))
    return {"pairs": n, "reference_mean": statistics.mean(reference), "between_seed_sd": sd,
            "mean_difference": mean, "ci90_low": mean - half90, "ci90_high": mean + half90, "margin": margin,
            "equivalent": sd > 0 and abs(mean) + half90 <= margin, "ci95_low": mean - half95,
            "ci95_high": mean + half95, "different": abs(mean) > half95, "pair_correlation": corr}


def write_csv(path, rows):
    """One row per comparison (dicts with the same keys)."""
    if not rows:
        return
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
