"""Conversions and checks of the explorers' state values (no mathematics): parameters read as the
decimals they show, slider values, snapping grids, and :func:`parse_knots`.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from .. import bspline
from .._validate import Q, as_points, as_scalar, as_weights, is_exact_array


def slider_digits(step: float) -> int:
    return max(0, -math.floor(math.log10(step) + 1e-9)) + 1


def slider_decimal(value, step):
    """A slider's float value as the exact decimal it stands for (0.37 -> 37/100)."""
    return Q(round(float(value), slider_digits(step)))


def within_half_step(current, value, step, log=False):
    """True when a slider's new value is the state's value rounded to the slider grid."""
    if current is None or isinstance(current, np.ndarray):
        return False
    try:
        c, v = float(current), float(value)
    except TypeError:  # pragma: no cover - symbolic state
        return False
    if log:
        if c <= 0 or v <= 0:
            return False
        c, v = math.log10(c), math.log10(v)
    return abs(c - v) <= step / 2 + 1e-12


def as_param(value, name):
    """A parameter of an explorer: a float is read as the decimal it shows (0.3 -> 3/10), like a
    slider."""
    v = as_scalar(value, name)
    if isinstance(v, sympy.Basic) and not v.is_number:
        raise TypeError(f"{name} must be a number to be explored; got the symbolic value {v}.")
    return Q(v) if isinstance(v, float) else v


def as_numbers(values, name):
    """``values`` (validated points or weights) when none is symbolic: an explorer draws them."""
    if is_exact_array(values):
        for index, v in np.ndenumerate(values):
            if not v.is_number:
                where = index[0] if len(index) == 1 else index
                raise TypeError(
                    f"{name} must be numbers to be explored; "
                    f"entry {where} is the symbolic value {v}."
                )
    return values


def explorer_weights(weights, count):
    """Weights of an explorer: one positive number per control point (``count`` of them)."""
    return as_numbers(as_weights(weights, count, rule="positive"), "weights")


def copy_state(state):
    return {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in state.items()}


def same_value(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (
            isinstance(a, np.ndarray)
            and isinstance(b, np.ndarray)
            and a.shape == b.shape
            and bool(np.all(a == b))
        )
    return a == b


def as_bool(value, name):
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False; got {value!r}.")
    return bool(value)


def as_planar(points, name="points", min_points=1):
    P = as_points(points, name, min_points=min_points)
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(
            f"{name} must be points of the plane (2 coordinates "
            f"each) to be explored; got shape {P.shape}."
        )
    return as_numbers(P, name)


def snap_step(span: float):
    """Dyadic grid step of about 1/32 of the data's extent (exact)."""
    k = round(math.log2(max(span, 1e-9) / 32))
    return sympy.Integer(2) ** k


def parse_knots(text):
    r"""Read a knot vector typed as text: numbers separated by commas or spaces, brackets optional.

    Each entry is read exactly by :func:`course_lib.Q` (``2.7`` is 27/10, ``1/3`` a fraction); the
    order and the count are checked by :func:`course_lib.bspline.validate_knots` (Bensid §4.1).

    Parameters
    ----------
    text : str

    Returns
    -------
    numpy.ndarray
        The exact knots, ``dtype=object``.

    Raises
    ------
    TypeError
        ``text`` is not a string.
    ValueError
        An entry that is not a number, fewer than two knots, or decreasing knots.

    Examples
    --------
    >>> parse_knots("0, 0, 1/2, 1.5 2")
    array([0, 0, 1/2, 3/2, 2], dtype=object)
    >>> parse_knots("0, 2, 1")
    Traceback (most recent call last):
    ...
    ValueError: Knots must be non-decreasing; knot 2 (=1) is smaller than knot 1 (=2).
    """
    if not isinstance(text, str):
        raise TypeError(f"knot text must be a string; got {type(text).__name__}.")
    cleaned = (
        text.replace("[", " ")
        .replace("]", " ")
        .replace("(", " ")
        .replace(")", " ")
        .replace(";", ",")
    )
    entries = [e for chunk in cleaned.split(",") for e in chunk.split()]
    if not entries:
        raise ValueError(
            "A knot vector needs at least two numbers "
            "separated by commas or spaces; got an empty text."
        )
    values = []
    for i, e in enumerate(entries):
        try:
            values.append(Q(e))
        except ValueError:
            raise ValueError(
                f"Knot {i} must be a number such as 2, 1/3 or 2.5; got {e!r}."
            ) from None
    return bspline.validate_knots(values)


def play_position(start, elapsed, interval, lo, hi, repeat=True):
    """Where Play is after ``elapsed`` seconds: ``(position, finished)``.

    Play started at the step ``start`` of its range ``lo..hi`` (integers) and advances one step
    per ``interval`` milliseconds, so that a sweep lasts as long whatever the frame rate; the
    position is fractional (a frame can fall between two steps). With ``repeat`` the step after
    ``hi`` is ``lo`` again (the position wraps over ``hi - lo + 1`` steps); without it Play stops
    at ``hi`` (``finished`` is then True).
    """
    for name, v in (("start", start), ("elapsed", elapsed), ("interval", interval)):
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
            raise TypeError(f"{name} must be a finite number; got {v!r}.")
    if not (isinstance(lo, int) and isinstance(hi, int)) or hi <= lo:
        raise ValueError(f"lo and hi must be integers with lo < hi; got {lo!r} and {hi!r}.")
    if elapsed < 0 or interval <= 0:
        raise ValueError(
            f"elapsed must be >= 0 and interval > 0; got elapsed={elapsed!r}, "
            f"interval={interval!r}."
        )
    pos = float(start) + 1000.0 * elapsed / interval
    if pos <= hi:
        return max(pos, float(lo)), False
    if not repeat:
        return float(hi), True
    return lo + (pos - lo) % (hi - lo + 1), False


def play_grid(step, span, steps):
    """The grid of the values Play shows: the slider's ``step``, halved until a frame at the
    display rate (twice Play's own rate) moves by at least one grid step; ``span`` is the range
    Play sweeps in ``steps`` steps."""
    for name, v in (("step", step), ("span", span)):
        if not isinstance(v, (int, float)) or not v > 0 or not math.isfinite(v):
            raise ValueError(f"{name} must be a positive number; got {v!r}.")
    if not isinstance(steps, int) or steps < 1:
        raise ValueError(f"steps must be a positive integer; got {steps!r}.")
    grid = float(step)
    while grid > span / (2 * steps) + 1e-12 and grid > step / 64:
        grid /= 2
    return grid
