"""Numbers of the bench CSVs, shared by plot_bench.py and bench_summary.py."""

import math


def num(s):
    """The finite float in cell `s`, else None (empty, 'nan', 'inf', text)."""
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def quantile(v, q):
    """The q-quantile of the numbers v, linear between order statistics; None when empty."""
    s = sorted(v)
    if not s:
        return None
    pos = q * (len(s) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)
