# The statistics the study scripts share (scripts/*-study.py, scripts/terrains-held-out.py):
# Vargha-Delaney A, Holm's adjustment and a median with its interquartile range.
import statistics as st


def vargha_delaney_a(x, y):
    """The chance that a value of x exceeds one of y, ties counting half."""
    gt = sum(1 for a in x for b in y if a > b); eq = sum(1 for a in x for b in y if a == b)
    return (gt + 0.5 * eq) / (len(x) * len(y))


def holm(pvalues):
    """Holm-adjusted p-values of {name: p}, as {name: adjusted p}."""
    order = sorted(pvalues.items(), key=lambda item: item[1]); adjusted = {}; running = 0
    for i, (name, p) in enumerate(order):
        running = max(running, min(1, (len(order) - i) * p)); adjusted[name] = running
    return adjusted


def quartiles(xs):
    """The median and the 25th and 75th percentiles (lower index)."""
    xs = sorted(xs); n = len(xs)
    return st.median(xs), xs[int(0.25 * (n - 1))], xs[int(0.75 * (n - 1))]


def iqr(xs):
    """'median (p25..p75)' to one decimal."""
    m, lo, hi = quartiles(xs)
    return f"{m:.1f} ({lo:.1f}..{hi:.1f})"
