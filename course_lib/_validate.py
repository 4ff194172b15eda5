"""Input checking and number handling shared by every module of ``course_lib``.

Two kinds of numbers travel through the library:

* **exact**: Python ``int``, :class:`fractions.Fraction`, integer numpy values and sympy numbers or
  expressions. They are converted to sympy objects and computed with exactly; arrays of them have
  ``dtype=object``.
* **float**: Python and numpy floats. Arrays of them are ``float64``.

Mixed input is computed in float64. Every checker raises ``TypeError`` for the wrong kind of object
and ``ValueError`` for a bad value, with a message that states the rule and then the bad value.
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction

import numpy as np
import sympy

__all__ = [
    "Q",
    "is_exact_array",
    "as_points",
    "as_scalar",
    "as_params",
    "as_weights",
    "as_degree",
    "as_count",
    "unify",
    "to_float",
]


def _describe(value) -> str:
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{text} ({type(value).__name__})"


def _is_float(x) -> bool:
    return isinstance(x, (float, np.floating)) or (isinstance(x, sympy.Float))


def _is_exact_number(x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return False
    if isinstance(x, (int, np.integer, Fraction)):
        return True
    if isinstance(x, sympy.Basic):
        if isinstance(x, sympy.Float):
            return False
        return bool(getattr(x, "is_extended_real", None) is not False) and not x.has(sympy.Float)
    return False


def _to_exact(x):
    """One exact number (or symbolic expression) as a sympy object."""
    if isinstance(x, (int, np.integer)):
        return sympy.Integer(int(x))
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    return sympy.sympify(x)


def _check_scalar(x, name: str, where: str = ""):
    """Return ``("exact"|"float", value)`` for one real number, or raise."""
    loc = f" at index {where}" if where else ""
    if isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{name} must contain real numbers, not booleans; got {x!r}{loc}.")
    if _is_exact_number(x):
        value = _to_exact(x)
        if value.is_number and value.is_extended_real is False:
            raise TypeError(f"{name} must be real numbers; got {value}{loc}.")
        if value.is_number and value.is_finite is False:
            raise ValueError(f"{name} must be finite; got {value}{loc}.")
        return "exact", value
    if _is_float(x):
        value = float(x)
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite numbers; got {value}{loc}.")
        return "float", value
    if isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real):
        raise TypeError(f"{name} must be real numbers; got complex {x!r}{loc}.")
    raise TypeError(f"{name} must contain numbers; got {_describe(x)}{loc}.")


def Q(x):
    """Exact version of a number, a decimal string or a nested list of them.

    Floats are read by their shortest decimal representation, so ``Q(2.7)`` is ``27/10``.

    >>> Q("2.7"), Q(0.25), Q(3)
    (27/10, 1/4, 3)
    >>> Q([[1.5, 2], ["1/3", 0]])
    array([[3/2, 2],
           [1/3, 0]], dtype=object)
    """
    if isinstance(x, str):
        try:
            return sympy.Rational(x.strip())
        except (TypeError, ValueError, sympy.SympifyError):
            raise ValueError(f"Q needs a number written as an integer, a fraction or a decimal; got {x!r}.") from None
    if isinstance(x, (list, tuple, np.ndarray)):
        arr = np.asarray(x, dtype=object)
        flat = [Q(v) for v in arr.ravel()]
        out = np.empty(arr.shape, dtype=object)
        out.ravel()[:] = flat
        return out
    if isinstance(x, (bool, np.bool_)):
        raise TypeError(f"Q needs a number, not a boolean; got {x!r}.")
    if _is_float(x):
        if not math.isfinite(float(x)):
            raise ValueError(f"Q needs a finite number; got {float(x)}.")
        return sympy.Rational(repr(float(x)))
    if _is_exact_number(x):
        return _to_exact(x)
    raise TypeError(f"Q needs a number, a decimal string or a list of them; got {_describe(x)}.")


def is_exact_array(a) -> bool:
    """True when ``a`` is an array on the exact (object) path."""
    return isinstance(a, np.ndarray) and a.dtype == object


def to_float(a):
    """Float64 version of an exact array or number (symbols are rejected)."""
    if isinstance(a, np.ndarray):
        if a.dtype == object:
            try:
                return np.array([float(v) for v in a.ravel()], dtype=float).reshape(a.shape)
            except TypeError:
                raise TypeError("Cannot convert symbolic values to floats; substitute numbers first.") from None
        return a.astype(float)
    return float(a)


def as_points(points, name: str = "points", *, min_points: int = 1, max_ndim: int = 2):
    """Validate a set of control points and return it as an array.

    Parameters
    ----------
    points : sequence of points, or flat sequence of numbers (1-D points)
    name : str
        Name used in error messages.
    min_points : int
        The least number of points allowed.

    Returns
    -------
    numpy.ndarray
        Shape ``(n + 1,)`` or ``(n + 1, dim)``; ``dtype=object`` of sympy numbers when every entry is
        exact, ``float64`` otherwise.
    """
    if (isinstance(points, (str, bytes)) or points is None or np.isscalar(points) or isinstance(points, sympy.Basic)
            or (isinstance(points, np.ndarray) and points.ndim == 0)):
        raise TypeError(f"{name} must be a sequence of points (one row per point); got {_describe(points)}.")
    if (isinstance(points, np.ndarray) and points.dtype.kind == "f"
            and (points.ndim == 1 or (points.ndim == 2 and max_ndim >= 2 and points.shape[1] > 0))
            and max(min_points, 1) <= len(points) and np.isfinite(points).all()):
        return points.astype(float)  # a valid float array, checked at once (the loop below finds the errors)
    if isinstance(points, np.ndarray):
        rows = list(points)
    else:
        try:
            rows = list(points)
        except TypeError:
            raise TypeError(f"{name} must be a sequence of points (one row per point); got {_describe(points)}.") from None
    if len(rows) < min_points:
        if len(rows) == 0:
            raise ValueError(f"{name} must contain at least {min_points} point(s); got an empty sequence.")
        raise ValueError(f"{name} must contain at least {min_points} points; got {len(rows)}.")

    def is_row(r):
        return isinstance(r, (list, tuple, np.ndarray)) and not isinstance(r, str)

    kinds = set()
    if all(not is_row(r) for r in rows):
        values = []
        for i, r in enumerate(rows):
            kind, v = _check_scalar(r, name, str(i))
            kinds.add(kind)
            values.append(v)
        shape = (len(values),)
    else:
        if max_ndim < 2:
            raise ValueError(f"{name} must be a flat sequence of numbers; got rows.")
        dims = []
        values = []
        for i, r in enumerate(rows):
            if not is_row(r):
                raise ValueError(
                    f"{name} must all be points of the same dimension; point 0 has dimension "
                    f"{len(rows[0]) if is_row(rows[0]) else 'scalar'} but point {i} is the number {r!r}."
                )
            r = list(r)
            if any(is_row(v) for v in r):
                raise ValueError(f"{name} must be a sequence of points with numeric coordinates; point {i} is nested deeper: {r!r}.")
            dims.append(len(r))
            if len(r) == 0:
                raise ValueError(f"{name} must have at least one coordinate each; point {i} is empty.")
            if len(r) != dims[0]:
                raise ValueError(
                    f"{name} must all have the same dimension; point 0 has dimension {dims[0]} "
                    f"but point {i} has dimension {len(r)}."
                )
            for j, v in enumerate(r):
                kind, val = _check_scalar(v, name, f"({i}, {j})")
                kinds.add(kind)
                values.append(val)
        shape = (len(rows), dims[0])
    if "float" in kinds:
        return np.array([float(v) for v in values], dtype=float).reshape(shape)
    out = np.empty(len(values), dtype=object)
    out[:] = values
    return out.reshape(shape)


def as_scalar(t, name: str = "t"):
    """Validate one real parameter; exact input becomes a sympy number, float input a float."""
    if isinstance(t, np.ndarray) and t.ndim == 0:
        t = t.item()
    if isinstance(t, (list, tuple, np.ndarray, str, bytes)) or t is None:
        raise TypeError(f"{name} must be a real number; got {_describe(t)}.")
    try:
        _, value = _check_scalar(t, name)
    except TypeError:
        raise TypeError(f"{name} must be a real number; got {_describe(t)}.") from None
    return value


def as_params(ts, name: str = "ts"):
    """Validate parameters for a vectorized evaluation; returns a 1-D float64 array."""
    if isinstance(ts, (str, bytes)) or ts is None:
        raise TypeError(f"{name} must be a number or an array of numbers; got {_describe(ts)}.")
    try:
        arr = np.asarray(ts)
    except Exception:  # pragma: no cover - numpy raises many kinds
        raise TypeError(f"{name} must be a number or an array of numbers; got {_describe(ts)}.") from None
    if arr.dtype == bool:
        raise TypeError(f"{name} must be real numbers, not booleans.")
    if arr.dtype == object:
        arr = np.array([as_scalar(v, name) for v in arr.ravel()], dtype=object).reshape(arr.shape)
        arr = to_float(arr)
    elif not np.issubdtype(arr.dtype, np.number) or np.issubdtype(arr.dtype, np.complexfloating):
        raise TypeError(f"{name} must be real numbers; got an array of dtype {arr.dtype}.")
    arr = np.atleast_1d(arr.astype(float, copy=False))
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array of parameters; got shape {arr.shape}.")
    bad = ~np.isfinite(arr)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"{name} must be finite; got {arr[i]} at index {i}.")
    return arr


def as_weights(weights, n_points: int, name: str = "weights", *, rule: str = "positive"):
    """Validate rational weights.

    ``rule`` is ``"positive"`` (every weight > 0), ``"nonzero"`` or ``"any"``.
    """
    w = as_points(weights, name, max_ndim=1)
    if w.ndim != 1:
        raise ValueError(f"{name} must be a flat sequence of numbers, one per control point; got shape {w.shape}.")
    if len(w) != n_points:
        raise ValueError(f"{name} must have one weight per control point: expected {n_points}, got {len(w)}.")
    for i, v in enumerate(w):
        if isinstance(v, sympy.Basic) and not v.is_number:
            continue
        if rule == "positive" and not v > 0:
            raise ValueError(f"{name} must all be positive for this algorithm; weight {i} is {v}.")
        if rule == "nonzero" and v == 0:
            raise ValueError(f"{name} must be non-zero for this algorithm; weight {i} is 0.")
    return w


def as_count(k, name: str, *, minimum: int = 0):
    """Validate a non-negative integer such as a degree, an order or a number of repetitions."""
    if isinstance(k, (bool, np.bool_)) or not isinstance(k, (int, np.integer, sympy.Integer)):
        if isinstance(k, (float, np.floating)) and float(k).is_integer():
            raise TypeError(f"{name} must be an integer; got the float {k!r} (write {int(k)}).")
        raise TypeError(f"{name} must be an integer; got {_describe(k)}.")
    k = int(k)
    if k < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}; got {k}.")
    return k


def as_degree(d, name: str = "degree"):
    """Validate a polynomial degree (integer >= 0)."""
    return as_count(d, name, minimum=0)


def unify(*items):
    """Bring arrays and scalars to one arithmetic: exact if all exact, float64 otherwise."""
    exact = all(
        (isinstance(x, np.ndarray) and x.dtype == object) or (not isinstance(x, np.ndarray) and not isinstance(x, float))
        for x in items
    )
    if exact:
        return items if len(items) > 1 else items[0]
    out = tuple(to_float(x) for x in items)
    return out if len(out) > 1 else out[0]
