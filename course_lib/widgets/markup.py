"""HTML helpers of the explorers' readouts: values as exact or decimal text, escaping, tables and
the legend line.
"""

from __future__ import annotations

import html

import numpy as np
import sympy

from .._validate import is_exact_array
from ..display import fmt


def is_exact_value(x) -> bool:
    if isinstance(x, np.ndarray):
        return is_exact_array(x)
    if isinstance(x, (list, tuple)):
        return all(is_exact_value(v) for v in x)
    return isinstance(x, (int, sympy.Basic)) and not isinstance(x, (bool, sympy.Float))


def value_text(x, exact=None) -> str:
    """Exact text for exact values, 4 significant digits otherwise."""
    if exact is None:
        exact = is_exact_value(x)
    return fmt(x) if exact else fmt(x, digits=4)


def approx_text(x, exact) -> str:
    """ " ≈ decimals" after a long exact value (empty otherwise)."""
    if not exact:
        return ""
    text = fmt(x)
    if len(text) <= 20:
        return ""
    try:
        return " ≈ " + fmt(x, digits=4)
    except TypeError:  # pragma: no cover - symbolic values
        return ""


def esc(x) -> str:
    return html.escape(str(x))


def html_table(rows, header=None, caption=None):
    """Small HTML table (cells are already-escaped HTML)."""
    out = [
        (
            '<table class="explorer-table" '
            'style="border-collapse:collapse;font-size:12px;font-family:monospace">'
        )
    ]
    if caption:
        out.append(f'<caption style="text-align:left;font-family:sans-serif">{caption}</caption>')
    if header:
        cells = "".join(
            f'<th style="padding:2px 6px;border-bottom:1px solid #999">{h}</th>' for h in header
        )
        out.append(f"<tr>{cells}</tr>")
    for row in rows:
        out.append(
            "<tr>"
            + "".join(f'<td style="padding:2px 6px;vertical-align:top">{c}</td>' for c in row)
            + "</tr>"
        )
    out.append("</table>")
    return "".join(out)


def html_legend(items):
    spans = []
    for label, color, dash in items:
        line = "┅┅" if dash else "━━"
        spans.append(
            f'<span style="color:{color};font-weight:bold">{line}</span>&nbsp;{esc(label)}'
        )
    return (
        '<div style="font-size:12px;font-family:sans-serif">' + " &nbsp; ".join(spans) + "</div>"
    )
