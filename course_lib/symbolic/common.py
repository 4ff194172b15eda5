"""Symbols and small helpers shared by the topic modules of :mod:`course_lib.symbolic`.

The curve parameter :data:`t`, the general degree :data:`n` and index :data:`i`, the symbolic
Bernstein polynomial :func:`bernstein_expr`, argument checks and the linear-combination helpers of
the Bézier and rational derivations.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import sympy
from sympy import binomial

from .._validate import as_count
from .core import eq

t = sympy.Symbol("t")
#: The degree of the general-n derivations (a non-negative integer).
n = sympy.Symbol("n", integer=True, nonnegative=True)
#: The index of the general-n derivations (a non-negative integer).
i = sympy.Symbol("i", integer=True, nonnegative=True)

sym_k = sympy.Symbol("k", integer=True, nonnegative=True)
sym_j = sympy.Symbol("j", integer=True, nonnegative=True)
sym_z = sympy.Symbol("z")
ZERO = sympy.Integer(0)
ONE = sympy.Integer(1)
DEFAULT_DEGREES = range(1, 9)


def bernstein_expr(i, n, x=None):
    r"""The Bernstein polynomial :math:`B_i^n(x) = \binom{n}{i} x^i (1-x)^{n-i}` as a sympy
    expression.

    Symbolic ``i`` and ``n`` are allowed (the general-n derivations use them); for integers the
    polynomial is 0 when ``i`` is outside ``0..n`` (Bensid (1.1)).

    Parameters
    ----------
    i, n : int or sympy expression
        Index and degree.
    x : sympy expression, optional
        The variable; :data:`t` by default.

    Returns
    -------
    sympy.Expr

    Raises
    ------
    TypeError
        If ``i`` or ``n`` is neither an integer nor a sympy expression.

    Examples
    --------
    >>> bernstein_expr(1, 3)
    3*t*(1 - t)**2
    >>> bernstein_expr(4, 3)
    0
    >>> bernstein_expr(i, n)
    t**i*(1 - t)**(-i + n)*binomial(n, i)
    """
    x = t if x is None else sympy.sympify(x)
    for name, v in (("i", i), ("n", n)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer, sympy.Expr)):
            raise TypeError(
                f"{name} must be an integer or a sympy expression; got {v!r} ({type(v).__name__})."
            )
    i, n = (
        sympy.sympify(int(i) if isinstance(i, np.integer) else i),
        sympy.sympify(int(n) if isinstance(n, np.integer) else n),
    )
    if i.is_Integer and n.is_Integer and not 0 <= i <= n:
        return ZERO
    return binomial(n, i) * x**i * (1 - x) ** (n - i)


def bernstein_symbol(i, n, x=None):
    """The symbol :math:`B_i^n(x)` for display."""
    x = t if x is None else x
    return sympy.Function(f"B_{{{sympy.latex(i)}}}^{{{sympy.latex(n)}}}")(x)


def as_degrees(degrees, name="degrees", minimum=1):
    """Validate a range of degrees (integers >= minimum, via course_lib._validate.as_count);
    returns a
    sorted tuple of ints."""
    if isinstance(degrees, (str, bytes)) or not hasattr(degrees, "__iter__"):
        raise TypeError(
            f"{name} must be an iterable of integers; got {degrees!r} ({type(degrees).__name__})."
        )
    out = sorted({as_count(v, name, minimum=minimum) for v in degrees})
    if not out:
        raise ValueError(f"{name} must contain at least one degree; got an empty sequence.")
    return tuple(out)


def degree_scope(degrees) -> str:
    lo, hi = degrees[0], degrees[-1]
    if list(degrees) == list(range(lo, hi + 1)):
        return f"n = {lo}..{hi}" if hi > lo else f"n = {lo}"
    return "n = " + ", ".join(str(d) for d in degrees)


def point_symbols(name: str, count: int, start: int = 0):
    """Symbols name0, name1, ... (real)."""
    return [sympy.Symbol(f"{name}{k}", real=True) for k in range(start, start + count)]


def as_function(f, name):
    if f is not None and not callable(f):
        raise TypeError(
            f"{name} must be a function (or None for the default); got {f!r} ({type(f).__name__})."
        )
    return f


def as_expr(value, name):
    try:
        return sympy.sympify(value)
    except (sympy.SympifyError, TypeError):
        raise TypeError(
            f"{name} must be a sympy expression; got {value!r} ({type(value).__name__})."
        ) from None


def bernstein_sum(coeffs, deg, x=None):
    """:math:`\\sum_i c_i B_i^{deg}(x)` with explicit integers (expanded)."""
    x = t if x is None else x
    return sympy.expand(sum((c * bernstein_expr(k, deg, x) for k, c in enumerate(coeffs)), ZERO))


def solve_linear(expr, x):
    """The root of an expression linear in ``x`` (a = d expr/dx must not vanish)."""
    expr = sympy.expand(expr)
    a = sympy.diff(expr, x)
    return sympy.factor(sympy.cancel(-expr.subs(x, 0) / a))


def pexpand(e):
    return sympy.expand(sympy.powsimp(sympy.expand(e), combine="exp"))


@cache
def bernstein_poly(k: int, d: int, gens: tuple = (t,), arg=None):
    """:math:`B_k^d(arg)` as a Poly in ``gens`` (zero outside 0..d); ``arg`` defaults to
    ``gens[0]``.

    Built with Poly arithmetic (binomial times powers of ``arg`` and ``1 - arg``)."""
    X = sympy.Poly(gens[0] if arg is None else arg, *gens)
    if not 0 <= k <= d:
        return sympy.Poly(0, *gens)
    return X**k * (sympy.Poly(1, *gens) - X) ** (d - k) * math.comb(d, k)


def linear_coefficients(expr, syms):
    """Coefficients of an expression that is linear in ``syms``: ``{symbol: coefficient}``.

    The key ``1`` holds the part free of the symbols (it must be 0 for a linear form).

    Raises
    ------
    ValueError
        If a term contains a product of two of the symbols.
    """
    members = set(syms)
    parts = {}
    for term in sympy.Add.make_args(sympy.expand(expr)):
        factors = sympy.Mul.make_args(term)
        hit = [f for f in factors if f in members]
        if len(hit) > 1:
            raise ValueError(
                f"Expected an expression linear in {list(syms)}; the term {term} is not."
            )
        key = hit[0] if hit else ONE
        rest = sympy.Mul(*[f for f in factors if f is not key]) if hit else term
        parts.setdefault(key, []).append(rest)
    return {key: sympy.Add(*v) for key, v in parts.items()}


def linear_residuals(values, syms, expected, gens):
    """Residual Polys ``sum_k coeff(values[k], s_j) * expected_basis`` style checks.

    ``expected(j)`` returns the Poly that the combination for symbol j must equal; ``values`` is a
    list of pairs ``(expr, basis_poly)``. Returns the list of residual expressions (one per symbol,
    plus the symbol-free part)."""
    table = [(linear_coefficients(v, syms), basis) for v, basis in values]
    zero = sympy.Poly(0, *gens)
    out = []
    for j, s in enumerate(syms):
        acc = zero
        for c, basis in table:
            cj = c.get(s, 0)
            if cj != 0:
                acc = acc + (basis * cj if cj.is_number else sympy.Poly(cj, *gens) * basis)
        out.append((acc - expected(j)).as_expr())
    rest = zero
    for c, basis in table:
        r = c.get(ONE, 0)
        if r != 0:
            rest = rest + sympy.Poly(r, *gens) * basis
    out.append(rest.as_expr())
    return out


def zero_vector(residuals):
    """One check: the column of residuals is the zero vector."""
    return eq(sympy.ImmutableMatrix(residuals), sympy.zeros(len(residuals), 1))


def vanishing_tail(x=None, at=0):
    """First and second derivatives at ``at`` (0 or 1) of :math:`(x - at)^{j+3} g(x)` for any
    smooth g (j >= 0): both 0. This is why only three Bernstein terms matter for derivatives of
    order <= 2 at an
    end point. At ``at = 1`` the variable :math:`y = 1 - x` is used (:math:`d/dx = -d/dy`)."""
    x = t if x is None else x
    g = sympy.Function("g")
    if at == 0:
        y, f, sign = x, x ** (sym_j + 3) * g(x), 1
    else:
        y = sympy.Symbol("y")
        f, sign = y ** (sym_j + 3) * g(1 - y), -1
    return sympy.Tuple(
        *[
            sign**r * sympy.powsimp(sympy.expand(sympy.diff(f, y, r)), combine="exp").subs(y, 0)
            for r in (1, 2)
        ]
    )
