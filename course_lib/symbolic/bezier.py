"""Derivations about Bézier curves: the de Casteljau lemma, subdivision, degree elevation,
derivatives, integrals, explicit curves, end curvature, joints and the cubic quarter circle
(Notes §2.2–§2.6, §2.12; Bensid chapitre 2; Benítez §5.3).
"""

from __future__ import annotations

import math

import sympy
from sympy import Rational, binomial

from .. import bezier as bez
from .common import (
    DEFAULT_DEGREES,
    ONE,
    ZERO,
    as_degrees,
    as_expr,
    as_function,
    bernstein_expr,
    bernstein_poly,
    bernstein_sum,
    degree_scope,
    i,
    linear_coefficients,
    linear_residuals,
    n,
    pexpand,
    point_symbols,
    solve_linear,
    sym_z,
    t,
    vanishing_tail,
    zero_vector,
)
from .core import Derivation, conjunction, eq, stage_bases


def de_casteljau_lemma(levels=None, degrees=DEFAULT_DEGREES):
    r"""Derivation of Bensid lemme 2.1, :math:`b_i^r(t) = \sum_{j=i}^{i+r} b_j B_{j-i}^r(t)`, and
    hence
    of de Casteljau = Bernstein form, :math:`b_0^n(t) = \sum_j b_j B_j^n(t)`.

    The de Casteljau triangle is computed by :func:`course_lib.bezier.de_casteljau_levels` on
    symbolic control points :math:`b_0, \dots, b_n` and a symbolic t; every point of every level,
    a linear form in the :math:`b_j`, is compared coefficient by coefficient with the Bernstein sum
    of the lemma. (Symbolic scalars stand for each coordinate: the recurrence acts coordinate by
    coordinate.)

    Bensid lemme 2.1 and §2.4.2; Benítez §3.2, §4 (ecuación 6); Notes §2.2.

    Parameters
    ----------
    levels : callable, optional
        ``levels(points, t)`` returns the list of levels (default the course's function).
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad ``levels`` or range of degrees.

    Examples
    --------
    >>> de_casteljau_lemma(degrees=[1, 2, 3]).verify()
    True
    >>> from course_lib.bezier import de_casteljau_levels
    >>> swapped = lambda P, x: de_casteljau_levels(P, 1 - x)
    >>> de_casteljau_lemma(swapped, degrees=[2]).verify()
    False
    """
    degrees = as_degrees(degrees)
    levels = as_function(levels, "levels") or bez.de_casteljau_levels
    conditions = []
    shown = None
    for d in degrees:
        b = point_symbols("b", d + 1)
        lv = levels(b, t)
        res = []
        for r in range(d + 1):
            for k in range(d + 1 - r):
                res += linear_residuals(
                    [(lv[r][k], sympy.Poly(1, t))],
                    b,
                    lambda j, k=k, r=r: bernstein_poly(j - k, r),
                    (t,),
                )
        conditions.append(zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, b, lv)
    d, b, lv = shown
    steps = [
        (
            f"Level r = {r} of the triangle for n = {d}",
            sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in lv[r]]),
        )
        for r in range(d + 1)
    ]
    steps.append(
        (
            f"Lemma 2.1 for r = n = {d}, i = 0 (the Bernstein form)",
            sympy.Add(*[b[j] * bernstein_expr(j, d) for j in range(d + 1)]),
        )
    )
    return Derivation(
        "De Casteljau lemma and the Bernstein form",
        "Bensid lemme 2.1, §2.4.2",
        steps,
        conjunction(conditions),
        degree_scope(degrees),
    )


def bezier_subdivision(split=None, degrees=DEFAULT_DEGREES):
    r"""Derivation of the subdivision theorem: the de Casteljau points at :math:`t = \alpha` are
    the
    control points of the two halves, :math:`b_g(s) = b(\alpha s)` and :math:`b_d(s) = b(\alpha +
    (1-\alpha)s)`.

    :func:`course_lib.bezier.subdivide` is run with symbolic points and a symbolic :math:`\alpha`;
    both halves, in the variable s, are compared with the original curve reparametrized, as
    polynomials in :math:`\alpha`, s and the points.

    Bensid théorème 2.3 (2.6), (2.7); Notes §2.2 eq. (2.3).

    Parameters
    ----------
    split : callable, optional
        ``split(points, alpha)`` returns ``(left, right)`` (default the course's function).
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad ``split`` or range of degrees.

    Examples
    --------
    >>> bezier_subdivision(degrees=[1, 2]).verify()
    True
    >>> bezier_subdivision(lambda P, a: (P, P), degrees=[2]).verify()
    False
    """
    degrees = as_degrees(degrees)
    split = as_function(split, "split") or bez.subdivide
    alpha = sympy.Symbol("alpha")
    s = sympy.Symbol("s")
    gens = (alpha, s)
    conditions = []
    shown = None
    for d in degrees:
        b = point_symbols("b", d + 1)
        left, right = split(b, alpha)
        basis = [bernstein_poly(k, d, gens, s) for k in range(d + 1)]
        res = linear_residuals(
            list(zip(left, basis)), b, lambda j, d=d: bernstein_poly(j, d, gens, alpha * s), gens
        )
        res += linear_residuals(
            list(zip(right, basis)),
            b,
            lambda j, d=d: bernstein_poly(j, d, gens, alpha + (1 - alpha) * s),
            gens,
        )
        conditions.append(zero_vector(res))
        if d == min(max(degrees), 2) or shown is None:
            shown = (d, b, left, right)
    d, b, left, right = shown
    steps = [
        (
            f"Left control points $b_0^0, b_0^1, \\dots, b_0^n$ at $t = \\alpha$, n = {d}",
            sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in left]),
        ),
        (
            f"Right control points $b_0^n, b_1^{{n-1}}, \\dots, b_n^0$, n = {d}",
            sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in right]),
        ),
        (
            "Left half in s",
            sympy.collect(
                sympy.expand(sum(left[k] * bernstein_expr(k, d, s) for k in range(d + 1))), b
            ),
        ),
        (
            "$b(\\alpha s)$",
            sympy.collect(
                sympy.expand(sum(b[k] * bernstein_expr(k, d, alpha * s) for k in range(d + 1))), b
            ),
        ),
        (
            "Right half in s",
            sympy.collect(
                sympy.expand(sum(right[k] * bernstein_expr(k, d, s) for k in range(d + 1))), b
            ),
        ),
        (
            "$b(\\alpha + (1-\\alpha)s)$",
            sympy.collect(
                sympy.expand(
                    sum(b[k] * bernstein_expr(k, d, alpha + (1 - alpha) * s) for k in range(d + 1))
                ),
                b,
            ),
        ),
    ]
    notes = (
        (
            "The proof in Bensid §2.8 ends with sum_i B_{i,n}(alpha "
            "t) b_i = sum_i B_{i,n}(t) b_i 'pour t in [0, alpha]'; "
            "what it shows is b_g(s) = b(alpha s) for s in [0, 1]."
        ),
    )
    return Derivation(
        "Subdivision of a Bézier curve",
        "Bensid théorème 2.3",
        steps,
        conjunction(conditions),
        degree_scope(degrees),
        notes,
    )


def bezier_degree_elevation(elevate=None, degrees=DEFAULT_DEGREES):
    r"""Derivation of degree elevation by multiplying by :math:`t + (1-t) \equiv 1`:
    :math:`P_i^* = \frac{i}{n+1}P_{i-1} + (1 - \frac{i}{n+1})P_i`.

    For symbolic n and i: :math:`tB_i^n = \frac{i+1}{n+1}B_{i+1}^{n+1}` and
    :math:`(1-t)B_i^n = \frac{n+1-i}{n+1}B_i^{n+1}`; collecting the coefficient of
    :math:`B_i^{n+1}` gives the rule. For each degree in ``degrees`` the curve of
    :func:`course_lib.bezier.elevate` (symbolic points) is compared with the original.

    Notes §2.3 (degree elevation).

    Parameters
    ----------
    elevate : callable, optional
        ``elevate(points)`` returns the n + 2 elevated points (default the course's function).
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` (the two basis identities: general n).

    Raises
    ------
    TypeError, ValueError
        For a bad ``elevate`` or range of degrees.

    Examples
    --------
    >>> bezier_degree_elevation(degrees=[1, 2]).verify()
    True
    >>> bezier_degree_elevation(lambda P: list(P) + [P[-1]], degrees=[2]).verify()
    False
    """
    degrees = as_degrees(degrees)
    elevate = as_function(elevate, "elevate") or bez.elevate
    up = t * bernstein_expr(i, n) - (i + 1) / (n + 1) * bernstein_expr(i + 1, n + 1)
    down = (1 - t) * bernstein_expr(i, n) - (n + 1 - i) / (n + 1) * bernstein_expr(i, n + 1)
    conditions = [
        eq(up / (t ** (i + 1) * (1 - t) ** (n - i))),
        eq(down / (t**i * (1 - t) ** (n - i + 1))),
    ]
    shown = None
    for d in degrees:
        P = point_symbols("P", d + 1)
        E = list(elevate(P))
        if len(E) != d + 2:
            raise ValueError(
                f"elevate must return n + 2 = {d + 2} points for degree {d}; got {len(E)}."
            )
        res = linear_residuals(
            [(E[k], bernstein_poly(k, d + 1)) for k in range(d + 2)],
            P,
            lambda j, d=d: bernstein_poly(j, d),
            (t,),
        )
        conditions.append(zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, P, E)
    d, P, E = shown
    steps = [
        (
            (
                "$tB_i^n - \\frac{i+1}{n+1}B_{i+1}^{n+1}$, "
                "divided by $t^{i+1}(1-t)^{n-i}$ (general n)"
            ),
            sympy.factor(pexpand(up / (t ** (i + 1) * (1 - t) ** (n - i)))),
        ),
        (
            (
                "$(1-t)B_i^n - \\frac{n+1-i}{n+1}B_i^{n+1}$, "
                "divided by $t^i(1-t)^{n-i+1}$ (general n)"
            ),
            sympy.factor(pexpand(down / (t**i * (1 - t) ** (n - i + 1)))),
        ),
        (f"Elevated points for n = {d}", sympy.Tuple(*E)),
        (
            f"Both curves for n = {d}",
            sympy.Tuple(
                sympy.collect(bernstein_sum(E, d + 1), P), sympy.collect(bernstein_sum(P, d), P)
            ),
        ),
    ]
    return Derivation(
        "Degree elevation",
        "Notes §2.3",
        steps,
        conjunction(conditions),
        degree_scope(degrees),
        ("The two basis identities are proved for general n.",),
    )


def bezier_derivatives(factor=None, degrees=DEFAULT_DEGREES):
    r"""Derivation of the derivative formulas of a Bézier curve for every order r <= n:

    .. math:: \frac{d^r}{dt^r}\sum_{i=0}^n b_i B_i^n(t) = \frac{n!}{(n-r)!}\sum_{i=0}^{n-r}\Delta^r
    b_i\,B_i^{n-r}(t)
              = \frac{n!}{(n-r)!}\Delta^r b_0^{n-r}(t),

    with :math:`\Delta^r b_i = \sum_j \binom{r}{j}(-1)^{r-j}b_{i+j}`, and the end tangents
    :math:`n(b_1 - b_0)`, :math:`n(b_n - b_{n-1})`. The differences come from
    :func:`course_lib.bezier.forward_differences` on symbolic points, and both sides are compared
    coefficient by coefficient in the points. The intermediate points :math:`b_i^{n-r}(t)` are
    linear in the control points, so (2.3) is checked on each unit vector :math:`b = e_j` with
    :func:`course_lib.bezier.de_casteljau_levels` (the coefficient of :math:`b_j`).

    Bensid théorème 2.1, corollaires 2.1 (2.2) and 2.2 (2.3), définition 2.1, §2.7.2; Notes §2.5.

    Parameters
    ----------
    factor : callable, optional
        ``factor(n, r)``, the constant in front of the sum; :math:`n!/(n-r)!` by default.
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` (all r <= n) for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad ``factor`` or range of degrees.

    Examples
    --------
    >>> bezier_derivatives(degrees=[1, 2, 3]).verify()
    True
    >>> bezier_derivatives(lambda n, r: n**r, degrees=[3]).verify()
    False
    """
    degrees = as_degrees(degrees)
    factor = as_function(factor, "factor") or (
        lambda d, r: sympy.factorial(d) / sympy.factorial(d - r)
    )
    conditions = []
    shown = None
    for d in degrees:
        b = point_symbols("b", d + 1)
        unit_levels = [
            bez.de_casteljau_levels([1 if m == j else 0 for m in range(d + 1)], t)
            for j in range(d + 1)
        ]
        res = []
        for r in range(d + 1):
            c = sympy.sympify(factor(d, r))
            delta = list(bez.forward_differences(b, r))
            for k in range(d - r + 1):
                coeffs = linear_coefficients(delta[k], b)
                expected = {b[k + m]: math.comb(r, m) * (-1) ** (r - m) for m in range(r + 1)}
                res += [
                    sympy.expand(coeffs.get(key, 0) - expected.get(key, 0))
                    for key in set(coeffs) | set(expected)
                ]
            targets = [
                bernstein_poly(j, d).diff(*([t] * r)) if r else bernstein_poly(j, d)
                for j in range(d + 1)
            ]
            target = targets.__getitem__
            res += linear_residuals(
                [(c * delta[k], bernstein_poly(k, d - r)) for k in range(d - r + 1)],
                b,
                target,
                (t,),
            )
            for j in range(d + 1):
                level = unit_levels[j][d - r]
                via = c * sum(
                    (math.comb(r, m) * (-1) ** (r - m) * level[m] for m in range(r + 1)), ZERO
                )
                res.append((sympy.Poly(via, t) - target(j)).as_expr())
        d1 = sum((b[j] * bernstein_poly(j, d).diff(t).as_expr() for j in range(d + 1)), ZERO)
        res += [
            sympy.expand(d1.subs(t, 0) - d * (b[1] - b[0])),
            sympy.expand(d1.subs(t, 1) - d * (b[d] - b[d - 1])),
        ]
        conditions.append(zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, b)
    d, b = shown
    r = min(2, d)
    delta2 = list(bez.forward_differences(b, r))
    curve = bernstein_sum(b, d)
    steps = [
        (f"Curve for n = {d}", curve),
        (f"$\\Delta^{r} b_i$ (forward differences)", sympy.Tuple(*delta2)),
        (f"Derivative of order {r}, directly", sympy.collect(sympy.diff(curve, t, r), b)),
        (
            f"$\\frac{{n!}}{{(n-r)!}}\\sum_i \\Delta^{r} b_i B_i^{{n-{r}}}(t)$",
            sympy.collect(sympy.expand(factor(d, r) * bernstein_sum(delta2, d - r)), b),
        ),
        (
            "End tangents $b'(0)$, $b'(1)$",
            sympy.Tuple(
                sympy.factor(sympy.diff(curve, t).subs(t, 0)),
                sympy.factor(sympy.diff(curve, t).subs(t, 1)),
            ),
        ),
    ]
    notes = (
        (
            "Bensid définition 2.1 prints the recurrence "
            "as Delta^r b_j = Delta^r b_{j+1} - Delta^{r-1} b_j 'pour r = 1'; "
            "it must read Delta^r b_j = Delta^{r-1} b_{j+1} "
            "- Delta^{r-1} b_j for r >= 1 (and Delta b_i is defined for i = 0..n-1)."
        ),
    )
    return Derivation(
        "Derivatives of a Bézier curve",
        "Bensid théorème 2.1, corollaires 2.1, 2.2",
        steps,
        conjunction(conditions),
        degree_scope(degrees),
        notes,
    )


def integral_coefficients(integrate=None, degrees=DEFAULT_DEGREES):
    r"""Derivation of the integral of a polynomial in Bernstein form (Notes (2.6)–(2.8)):
    :math:`q_0 = 0`, :math:`q_i = \frac{1}{n+1}\sum_{j<i} p_j`, and the area
    :math:`\int_0^1 p = q(1) = \frac{1}{n+1}\sum_j p_j` (the average of the coefficients).

    For symbolic coefficients :math:`p_0..p_n` the coefficients of
    :func:`course_lib.bezier.integrate` are checked: :math:`q' = p`, :math:`q(0) = 0`, and
    :math:`\int_0^1 p\,dt` equals :math:`q_{n+1}` and :func:`course_lib.bezier.explicit_area`.

    Notes §2.13.

    Parameters
    ----------
    integrate : callable, optional
        ``integrate(p)`` returns :math:`q_0..q_{n+1}` (default the course's function).
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad ``integrate`` or range of degrees.

    Examples
    --------
    >>> integral_coefficients(degrees=[1, 2]).verify()
    True
    >>> integral_coefficients(lambda p: [0] + list(p), degrees=[2]).verify()
    False
    """
    degrees = as_degrees(degrees)
    integrate = as_function(integrate, "integrate") or bez.integrate
    conditions = []
    shown = None
    for d in degrees:
        p = point_symbols("p", d + 1)
        q = list(integrate(p))
        if len(q) != d + 2:
            raise ValueError(
                f"integrate must return n + 2 = {d + 2} coefficients for degree {d}; got {len(q)}."
            )
        res = linear_residuals(
            [(q[k], bernstein_poly(k, d + 1).diff(t)) for k in range(d + 2)],
            p,
            lambda j, d=d: bernstein_poly(j, d),
            (t,),
        )
        res.append(sympy.expand(q[0]))
        areas = [
            bernstein_poly(j, d).integrate().eval(1) - bernstein_poly(j, d).integrate().eval(0)
            for j in range(d + 1)
        ]
        area = sum((areas[j] * p[j] for j in range(d + 1)), ZERO)
        res += [
            sympy.expand(area - q[-1]),
            sympy.expand(area - bez.explicit_area(p)),
            sympy.expand(area - sum(p, ZERO) / (d + 1)),
        ]
        conditions.append(zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, p, q, area)
    d, p, q, area = shown
    steps = [
        (f"Coefficients $q_0..q_{{n+1}}$ for n = {d}", sympy.Tuple(*q)),
        (
            "$(n+1)(q_{i+1} - q_i)$ gives back $p_i$",
            sympy.Tuple(*[sympy.expand((d + 1) * (q[k + 1] - q[k])) for k in range(d + 1)]),
        ),
        ("$\\int_0^1 p(t)\\,dt$ (each $\\int_0^1 B_j^n = 1/(n+1)$)", area),
    ]
    notes = ("Notes (2.7) writes the range as 'i = 1, n + 1'; it means i = 1, ..., n + 1.",)
    return Derivation(
        "Integral coefficients and the area under an explicit curve",
        "Notes §2.13",
        steps,
        conjunction(conditions),
        degree_scope(degrees),
        notes,
    )


def explicit_curve(degrees=DEFAULT_DEGREES):
    r"""Derivation of :math:`\sum_{i=0}^n \frac{i}{n}B_i^n(t) = t` for symbolic n (explicit curves
    x = t).

    With :math:`z = t/(1-t)`, ``sympy.summation`` gives :math:`\sum_i i\binom{n}{i}z^i =
    nz(1+z)^{n-1}`, so the sum is
    :math:`\frac{(1-t)^n}{n}\,n\frac{t}{1-t}\big(\frac{1}{1-t}\big)^{n-1} = t`. For each degree the
    x-coordinates of :func:`course_lib.bezier.explicit_points` are also summed with
    :func:`course_lib.bezier.bernstein_sum`.

    Notes §2.12.

    Parameters
    ----------
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError, ValueError
        For a bad range of degrees.

    Examples
    --------
    >>> explicit_curve(degrees=[1, 2]).verify()
    True
    """
    degrees = as_degrees(degrees)
    npos = sympy.Symbol("n", integer=True, positive=True)
    summed = sympy.summation(i * binomial(npos, i) * sym_z**i, (i, 0, npos))
    branch = summed.args[0].expr if isinstance(summed, sympy.Piecewise) else summed
    general = (1 - t) ** npos / npos * sympy.combsimp(branch).subs(sym_z, t / (1 - t))
    conditions = [eq(general - t)]
    for d in degrees:
        ys = point_symbols("y", d + 1)
        xs = bez.explicit_points(ys)[:, 0]
        conditions.append(eq(sympy.expand(bez.bernstein_sum(xs, t)) - t))
    steps = [
        (
            "The sum, with $z = t/(1-t)$",
            eq(
                sympy.Sum(i / npos * bernstein_expr(i, npos), (i, 0, npos)),
                (1 - t) ** npos / npos * sympy.Sum(i * binomial(npos, i) * sym_z**i, (i, 0, npos)),
            ),
        ),
        ("sympy.summation", summed),
        ("Substituted", general),
        ("Powers combined and bases cancelled", stage_bases(general)),
    ]
    notes = (
        (
            "As in the partition of unity, the side condition "
            "|z| <= 1 of sympy.summation covers 0 <= t "
            "<= 1/2, which suffices for a polynomial identity."
        ),
    )
    return Derivation(
        "Explicit Bézier curves: $\\sum_i \\frac{i}{n}B_i^n(t) = t$",
        "Notes §2.12",
        steps,
        conjunction(conditions),
        "general n",
        notes,
    )


def _truncated(coeffs, deg, x=None):
    """:math:`\\sum_{k<len} c_k B_k^{deg}(x)` for a symbolic degree (the terms that matter near x =
    0)."""
    x = t if x is None else x
    return sum((c * bernstein_expr(k, deg, x) for k, c in enumerate(coeffs)), ZERO)


def bezier_endpoint_curvature(claimed=None):
    r"""Derivation of the end curvature :math:`\kappa(0) = \frac{n-1}{n}\frac{h}{a^2}` for symbolic
    n.

    A rigid motion (which does not change the curvature) puts :math:`P_0 = (0,0)`,
    :math:`P_1 = (a, 0)`, :math:`P_2 = (p, h)` with a, h > 0. Only :math:`B_0, B_1, B_2` have
    non-zero first or second derivatives at t = 0 (the others contain :math:`t^3`), so
    :math:`x'(0), y'(0), x''(0), y''(0)` come from three terms with a symbolic degree, and
    :math:`\kappa = |x'y'' - y'x''|/(x'^2 + y'^2)^{3/2}`.

    Notes §2.6 (figure 2.15).

    Parameters
    ----------
    claimed : sympy expression, optional
        The claimed curvature in the symbols ``n`` (positive integer), ``a``, ``h`` (positive);
        :math:`\frac{n-1}{n}\frac{h}{a^2}` by default.

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError
        If ``claimed`` is not a sympy expression.

    Examples
    --------
    >>> bezier_endpoint_curvature().verify()
    True
    """
    N = sympy.Symbol("n", integer=True, positive=True)
    a, h = sympy.symbols("a h", positive=True)
    p = sympy.Symbol("p", real=True)
    value = (N - 1) / N * h / a**2 if claimed is None else as_expr(claimed, "claimed")
    x = _truncated([0, a, p], N)
    y = _truncated([0, 0, h], N)
    d = {}
    for name, f in (("x", x), ("y", y)):
        d[name + "1"] = sympy.factor(sympy.diff(f, t).subs(t, 0))
        d[name + "2"] = sympy.factor(sympy.expand(sympy.diff(f, t, 2).subs(t, 0)))
    kappa = sympy.Abs(d["x1"] * d["y2"] - d["y1"] * d["x2"]) / (
        d["x1"] ** 2 + d["y1"] ** 2
    ) ** Rational(3, 2)
    steps = [
        ("The terms $B_0, B_1, B_2$ (symbolic n)", sympy.Tuple(x, y)),
        (
            "Terms $t^{j+3}g(t)$ ($B_i^n$, i >= 3): first and second derivatives at 0",
            vanishing_tail(),
        ),
        ("$x'(0), y'(0), x''(0), y''(0)$", sympy.Tuple(d["x1"], d["y1"], d["x2"], d["y2"])),
        ("$\\kappa(0) = |x'y'' - y'x''|/(x'^2+y'^2)^{3/2}$", sympy.factor(kappa)),
    ]
    check = conjunction(eq(kappa - value), [eq(v) for v in vanishing_tail()])
    return Derivation(
        "End curvature of a Bézier curve",
        "Notes §2.6",
        steps,
        check,
        "general n",
        (
            (
                "Curvature is invariant under rigid motions, "
                "so the normalised position is no restriction."
            ),
        ),
    )


def bezier_joint_continuity(claimed=None):
    r"""Derivation of the C¹ and C² joint conditions of two Bézier pieces of degree n on intervals
    of
    lengths :math:`h_L` and :math:`h_R`:

    .. math:: \frac{p_n - p_{n-1}}{h_L} = \frac{q_1 - q_0}{h_R}, \qquad
              \frac{p_n - 2p_{n-1} + p_{n-2}}{h_L^2} = \frac{q_2 - 2q_1 + q_0}{h_R^2}.

    The left piece is :math:`\sum p_i B_i^n((t - t_0)/h_L)`, the right one
    :math:`\sum q_i B_i^n((t - t_1)/h_R)`; at the joint only the last three terms of the left piece
    and the first three of the right one have non-zero derivatives of order <= 2 (symbolic n). The
    derivatives are matched and solved for :math:`q_1, q_2`.

    Notes §2.6 (figure 2.14); Bensid §2.9.1, théorème 2.4.

    Parameters
    ----------
    claimed : pair of sympy expressions, optional
        The claimed :math:`(q_1, q_2)` in the symbols ``p_n``, ``p_n1`` (:math:`p_{n-1}`), ``p_n2``
        (:math:`p_{n-2}`), ``h_L``, ``h_R`` (positive), with :math:`q_0 = p_n`; the solution of the
        derivative equations by default.

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError
        If ``claimed`` is not a pair of sympy expressions.

    Examples
    --------
    >>> bezier_joint_continuity().verify()
    True
    >>> pn, pn1 = sympy.symbols("p_n p_n1", real=True)
    >>> bezier_joint_continuity((2*pn - pn1, sympy.Symbol("p_n2", real=True))).verify()
    False
    """
    N = sympy.Symbol("n", integer=True, positive=True)
    hL, hR = sympy.symbols("h_L h_R", positive=True)
    pn, pn1, pn2, q0, q1, q2 = sympy.symbols("p_n p_n1 p_n2 q_0 q_1 q_2", real=True)
    u = sympy.Symbol("u")
    left = (
        pn * bernstein_expr(N, N, u)
        + pn1 * bernstein_expr(N - 1, N, u)
        + pn2 * bernstein_expr(N - 2, N, u)
    )
    right = _truncated([q0, q1, q2], N, u)
    L1 = sympy.factor(sympy.diff(left, u).subs(u, 1) / hL)
    L2 = sympy.factor(sympy.expand(sympy.diff(left, u, 2).subs(u, 1)) / hL**2)
    R1 = sympy.factor(sympy.diff(right, u).subs(u, 0) / hR)
    R2 = sympy.factor(sympy.expand(sympy.diff(right, u, 2).subs(u, 0)) / hR**2)
    c0 = {q0: pn}
    sol1 = solve_linear(L1 - R1.subs(c0), q1)
    sol2 = solve_linear(L2 - R2.subs(c0).subs(q1, sol1), q2)
    if claimed is None:
        c1, c2 = sol1, sol2
    else:
        if not isinstance(claimed, (tuple, list)) or len(claimed) != 2:
            raise TypeError(
                f"claimed must be a pair (q_1, q_2) of sympy expressions; got {claimed!r}."
            )
        c1, c2 = as_expr(claimed[0], "claimed q_1"), as_expr(claimed[1], "claimed q_2")
    tail = vanishing_tail(u, 1)
    steps = [
        (
            (
                "Last three terms of the left piece (u = "
                "(t - t_0)/h_L) and first three of the right one"
            ),
            sympy.Tuple(left, right),
        ),
        (
            "Terms $(1-u)^{j+3}g(u)$ ($B_{n-k}^n$, k >= 3): derivatives of order 1, 2 at u = 1",
            tail,
        ),
        ("Left derivatives at the joint, $d/dt = (1/h_L)\\,d/du$", sympy.Tuple(L1, L2)),
        ("Right derivatives at the joint", sympy.Tuple(R1, R2)),
        ("C¹ solved for $q_1$ (with $q_0 = p_n$)", eq(q1, sol1)),
        ("C² solved for $q_2$", eq(q2, sympy.factor(sol2))),
        (
            "Equal lengths $h_L = h_R$: $q_1 - q_0 = p_n - p_{n-1}$",
            sympy.expand(sol1.subs(hR, hL) - pn),
        ),
    ]
    check = conjunction(
        eq(L1 - N * (pn - pn1) / hL),
        eq(R1 - N * (q1 - q0) / hR),
        eq(L2 - N * (N - 1) * (pn - 2 * pn1 + pn2) / hL**2),
        eq(R2 - N * (N - 1) * (q2 - 2 * q1 + q0) / hR**2),
        eq((L1 - R1).subs(c0).subs(q1, c1)),
        eq((L2 - R2).subs(c0).subs({q1: c1, q2: c2})),
        eq(tail[0]),
        eq(tail[1]),
    )
    return Derivation(
        "C¹ and C² joints of two Bézier pieces",
        "Notes §2.6; Bensid théorème 2.4",
        steps,
        check,
        "general n",
    )


def cubic_circle_error(lam=None):
    r"""Derivation of the cubic quarter circle :math:`\lambda = 4(\sqrt2 - 1)/3` and of the exact
    maximum
    of :math:`|x^2 + y^2 - 1|` on [0, 1].

    :func:`course_lib.bezier.de_casteljau` at t = 1/2 on :math:`(1,0), (1,\lambda), (\lambda,1),
    (0,1)` with a symbolic :math:`\lambda` gives :math:`((4+3\lambda)/8, (4+3\lambda)/8)`; solving
    :math:`(4+3\lambda)/8 = \sqrt2/2` gives :math:`\lambda`. Then
    :math:`f(t) = x^2 + y^2 - 1 = 8(3 - 2\sqrt2)^2\,t^2(1-t)^2(t-\tfrac12)^2 \ge 0`; the roots of
    :math:`f'` are found exactly (sympy.roots), the maximum is
    :math:`f(\tfrac12 \pm \tfrac{\sqrt3}{6}) = \tfrac{17}{54} - \tfrac{2\sqrt2}{9} \approx
    0.000545134`,
    slightly above the maximum 0.00054259 of Benítez's grid t = 0, 0.05, ..., 1.

    Benítez §5.3 (Ejemplo, figura 9), Problema 5.

    Parameters
    ----------
    lam : number or sympy expression, optional
        The value of :math:`\lambda` to test; by default
        :func:`course_lib.bezier.cubic_circle_lambda`.

    Returns
    -------
    Derivation
        Scope ``"n = 3"``.

    Raises
    ------
    TypeError
        If ``lam`` is not a number or expression.

    Examples
    --------
    >>> cubic_circle_error().verify()
    True
    >>> cubic_circle_error(Rational(55, 100)).verify()
    False
    """
    L = sympy.Symbol("lambda", real=True)
    mid = bez.de_casteljau([[1, 0], [1, L], [L, 1], [0, 1]], Rational(1, 2))
    solved = sympy.solve(sympy.Eq(mid[0], sympy.sqrt(2) / 2), L)
    value = bez.cubic_circle_lambda() if lam is None else as_expr(lam, "lam")
    if not value.is_number or value.is_real is False:
        raise TypeError(
            f"lam must be a real number (exact or a sympy constant expression); got {value}."
        )
    x, y = bez.de_casteljau([[1, 0], [1, value], [value, 1], [0, 1]], t)
    f = sympy.expand(x**2 + y**2 - 1)
    closed = 8 * (3 - 2 * sympy.sqrt(2)) ** 2 * t**2 * (1 - t) ** 2 * (t - Rational(1, 2)) ** 2
    df = sympy.expand(sympy.diff(f, t))
    lead = sympy.Poly(df, t).LC()
    crit = sympy.roots(sympy.Poly(sympy.expand(sympy.cancel(df / lead)), t)) if lead != 0 else {}
    crit = [r for r in crit if r.is_real and 0 <= r <= 1]
    candidates = sorted(set(crit) | {ZERO, ONE}, key=lambda r: sympy.N(r, 30))
    values = [sympy.radsimp(sympy.expand(f.subs(t, r))) for r in candidates]
    best = max(range(len(values)), key=lambda k: abs(sympy.N(values[k], 40)))
    t_star, f_max = candidates[best], values[best]
    grid = [Rational(k, 20) for k in range(21)]
    grid_values = [sympy.expand(f.subs(t, q)) for q in grid]
    g_best = max(range(21), key=lambda k: abs(sympy.N(grid_values[k], 40)))
    printed_q4 = ((-1, 0), (-1, value), (-value, 1), (0, 1))
    q4 = tuple(
        tuple(sympy.sympify(v) for v in row) for row in bez.quarter_circle_cubic(quadrant=4)
    )
    s3 = tuple(
        (sympy.sympify(p[0]), -sympy.sympify(p[1]))
        for p in ((1, 0), (1, value), (value, 1), (0, 1))
    )
    steps = [
        ("$r(1/2)$ by de Casteljau with symbolic $\\lambda$", sympy.Tuple(*mid)),
        ("$(4 + 3\\lambda)/8 = \\sqrt2/2$ solved", sympy.Tuple(*solved)),
        ("$f(t) = x^2 + y^2 - 1$", sympy.collect(f, t)),
        ("Factored", closed),
        ("Critical points of f in [0, 1] (sympy.roots of f')", sympy.Tuple(*candidates)),
        ("f at the critical points", sympy.Tuple(*values)),
        ("Exact maximum of |f| on [0, 1] and where", sympy.Tuple(f_max, t_star)),
        ("Its decimal value", sympy.N(f_max, 12)),
        (
            f"Grid maximum (Benítez Problema 5), at t = {grid[g_best]}",
            sympy.Tuple(grid_values[g_best], sympy.N(grid_values[g_best], 12)),
        ),
        (
            "Fourth quadrant: image of the first under $S_3(x, y) = (x, -y)$",
            sympy.Tuple(*[sympy.Tuple(*p) for p in s3]),
        ),
    ]
    check = conjunction(
        eq(sympy.Matrix(list(mid)), sympy.Matrix([(4 + 3 * L) / 8, (4 + 3 * L) / 8])),
        eq(mid[0].subs(L, value), sympy.sqrt(2) / 2),
        eq(value, 4 * (sympy.sqrt(2) - 1) / 3),
        eq(f - sympy.expand(closed)),
        eq(df.subs(t, t_star)),
        sympy.Lt(sympy.diff(f, t, 2).subs(t, t_star), 0),
        eq(f_max - (Rational(17, 54) - 2 * sympy.sqrt(2) / 9)),
        sympy.Gt(f_max - grid_values[g_best], 0),
        eq(sympy.Matrix(q4) - sympy.Matrix(s3), sympy.zeros(4, 2)),
        sympy.Ne((sympy.Matrix(printed_q4) - sympy.Matrix(s3))[0, 0], 0),
    )
    notes = (
        (
            "The grid value 0.00054259 of Benítez Problema "
            "5 is the maximum over t = 0, 0.05, ..., 1 (reached at t = 0.2 and 0.8); "
            "the exact maximum over [0, 1] is 17/54 - 2*sqrt(2)/9 "
            f"= {sympy.N(Rational(17, 54) - 2 * sympy.sqrt(2) / 9, 9)} at t = 1/2 -+ sqrt(3)/6."
        ),
        (
            "Benítez §5.3 lists the fourth-quadrant cubic "
            "as B[(-1,0),(-1,lambda),(-lambda,1),(0,1)], which repeats the second quadrant; "
            "the image of the first quadrant under S_3(x, "
            "y) = (x, -y) is B[(1,0),(1,-lambda),(lambda,-1),(0,-1)]."
        ),
    )
    return Derivation(
        "Cubic approximation of a quarter circle and its error",
        "Benítez §5.3, Problema 5",
        steps,
        check,
        "n = 3",
        notes,
    )


#: The derivations of this topic, in the order of the course.
DERIVATIONS = (
    de_casteljau_lemma,
    bezier_subdivision,
    bezier_degree_elevation,
    bezier_derivatives,
    integral_coefficients,
    explicit_curve,
    bezier_endpoint_curvature,
    bezier_joint_continuity,
    cubic_circle_error,
)
