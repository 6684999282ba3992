"""An inline SVG plot of the search's best value over time, for the HTML report.

The search records ``(seconds, value)`` each time its best open candidate improves
(:attr:`smtbt.search.mcts.Outcome.history`); the plot is the step function through those
points, one circle per improvement (with its numbers as a tooltip). Pure: text in, text out.
"""

from __future__ import annotations

import math
from typing import Sequence

__all__ = ["best_value_plot", "nice_ticks"]

W, H = 560, 260
LEFT, RIGHT, TOP, BOTTOM = 56, 16, 14, 40


def nice_ticks(lo: float, hi: float, n: int = 5) -> list[float]:
    """About ``n`` round tick values covering [lo, hi]."""
    if hi <= lo:
        hi = lo + 1.0
    raw = (hi - lo) / n
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.floor(lo / step + 1e-9)
    last = math.ceil(hi / step - 1e-9)
    return [round(k * step, 12) for k in range(first, max(last, first + 1) + 1)]


def _fmt(v: float) -> str:
    return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"


def best_value_plot(history: Sequence[tuple[float, float]], until: float = 0.0) -> str:
    """SVG text: the best value (y) against seconds of search (x), drawn up to ``until``."""
    points = [(t, v) for t, v in history if math.isfinite(t) and math.isfinite(v)]
    if not points:
        return ('<p class="no-plot">the search recorded no improving candidate '
                '(no best value to plot)</p>')
    t_end = max(until, points[-1][0]) or 1e-3
    vs = [v for _, v in points]
    y_ticks = nice_ticks(min(vs), max(vs))
    x_ticks = nice_ticks(0.0, t_end)
    x0, x1 = 0.0, x_ticks[-1]
    y0, y1 = y_ticks[0], y_ticks[-1]

    def X(t: float) -> float:
        return LEFT + (t - x0) / (x1 - x0) * (W - LEFT - RIGHT)

    def Y(v: float) -> float:
        return H - BOTTOM - (v - y0) / (y1 - y0 or 1.0) * (H - TOP - BOTTOM)

    out = [f'<svg id="best-plot" class="plot" width="{W}" height="{H}" '
           f'viewBox="0 0 {W} {H}" role="img" aria-label="best value over time">',
           f'<rect x="{LEFT}" y="{TOP}" width="{W - LEFT - RIGHT}" '
           f'height="{H - TOP - BOTTOM}" fill="#fafafa" stroke="#999"/>']
    for t in x_ticks:
        out.append(f'<line x1="{X(t):.1f}" y1="{H - BOTTOM}" x2="{X(t):.1f}" '
                   f'y2="{H - BOTTOM + 4}" stroke="#666"/>'
                   f'<text x="{X(t):.1f}" y="{H - BOTTOM + 16}" text-anchor="middle" '
                   f'font-size="11">{_fmt(t)}</text>')
    for v in y_ticks:
        out.append(f'<line x1="{LEFT - 4}" y1="{Y(v):.1f}" x2="{W - RIGHT}" y2="{Y(v):.1f}" '
                   f'stroke="#e4e4e4"/><text x="{LEFT - 7}" y="{Y(v) + 4:.1f}" '
                   f'text-anchor="end" font-size="11">{_fmt(v)}</text>')
    out.append(f'<text x="{(LEFT + W - RIGHT) / 2:.0f}" y="{H - 6}" text-anchor="middle" '
               f'font-size="12">seconds of search</text>')
    out.append(f'<text x="14" y="{(TOP + H - BOTTOM) / 2:.0f}" text-anchor="middle" '
               f'font-size="12" transform="rotate(-90 14 {(TOP + H - BOTTOM) / 2:.0f})">'
               f'best value</text>')
    d = [f"M{X(points[0][0]):.1f},{Y(points[0][1]):.1f}"]
    for (_, v_prev), (t, v) in zip(points, points[1:]):
        d.append(f"H{X(t):.1f}V{Y(v):.1f}")
    d.append(f"H{X(t_end):.1f}")
    out.append(f'<path class="best-line" d="{"".join(d)}" fill="none" stroke="#3465a4" '
               f'stroke-width="2"/>')
    for t, v in points:
        out.append(f'<circle class="pt" cx="{X(t):.1f}" cy="{Y(v):.1f}" r="3.5" '
                   f'fill="#3465a4"><title>{t:.4f} s: {v:.4g}</title></circle>')
    out.append("</svg>")
    note = "One point each time the best candidate's value improved."
    if any(b < a for (_, a), (_, b) in zip(points, points[1:])):
        note += (" Where the line drops, a new search began (the next leaf bound of "
                 "iterative deepening), with a tree of its own.")
    return "\n".join(out) + f'\n<p class="plot-note">{note}</p>'
