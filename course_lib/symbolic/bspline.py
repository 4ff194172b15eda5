"""Derivations about B-splines and NURBS: the basis of Bensid exemple 4.1, derivatives, partition
of unity, Boehm knot insertion, de Boor against Cox–de Boor and the NURBS circle (Bensid
chapitres 4–6).
"""

from __future__ import annotations

import sympy
from sympy import Rational

from .. import bspline as bsp
from .. import nurbs as nb
from .._validate import Q
from .common import ONE, ZERO, as_degrees, as_expr, as_function, point_symbols, t, zero_vector
from .core import Derivation, Table, conjunction, eq

#: Knot vector of Bensid exemple 4.1 (and exemples 5.1, 5.3).
EXAMPLE_4_1_KNOTS = (1, 2, 4, 5, 7, 9, 11)


def example_4_1_as_printed():
    """The basis functions of Bensid exemple 4.1 as printed: {(i, d): [((a, b), expr), ...]}."""
    U = EXAMPLE_4_1_KNOTS
    T = {(k, 0): [((U[k], U[k + 1]), ONE)] for k in range(6)}
    half = Rational(1, 2)
    T[(0, 1)] = [((1, 2), t - 1), ((2, 4), (4 - t) * half)]
    T[(1, 1)] = [((2, 4), (t - 2) * half), ((4, 5), 5 - t)]
    T[(2, 1)] = [((4, 5), t - 4), ((5, 7), (7 - t) * half)]
    T[(3, 1)] = [((5, 7), (t - 5) * half), ((7, 9), (9 - t) * half)]
    T[(4, 1)] = [((7, 9), (t - 7) * half), ((9, 11), (11 - t) * half)]
    T[(0, 2)] = [
        ((1, 2), (t - 1) ** 2 / 3),
        ((2, 4), (4 - t) * (t - 1) / 6 + (t - 2) * (5 - t) / 6),
        ((4, 5), (5 - t) ** 2 / 3),
    ]
    T[(1, 2)] = [
        ((2, 4), (t - 2) ** 2 / 6),
        ((4, 5), (5 - t) * (t - 2) / 3 + (t - 4) * (7 - t) / 3),
        ((5, 7), (7 - t) ** 2 / 6),
    ]
    T[(2, 2)] = [
        ((4, 5), (t - 4) ** 2 / 3),
        ((5, 7), (7 - t) * (t - 4) / 6 + (t - 5) * (9 - t) / 8),
        ((7, 9), (9 - t) ** 2 / 8),
    ]
    T[(3, 2)] = [
        ((5, 7), (t - 5) ** 2 / 8),
        ((7, 9), (9 - t) * (t - 5) / 8 + (t - 7) * (11 - t) / 8),
        ((9, 11), (11 - t) ** 2 / 8),
    ]
    return T


def _pieces(i, d, knots):
    """{(a, b): expr} of N_{i,d} from course_lib.bspline.basis_piecewise (symbol t)."""
    return {tuple(span): expr for span, expr in bsp.basis_piecewise(i, d, list(knots), t)}


def _span_basis(U, d, j, x=None):
    """All :math:`N_{k,p}` (p <= d) on the span :math:`[U_j, U_{j+1})` by the Cox–de Boor
    recursion,
    for numeric or symbolic knots (a term whose denominator is structurally zero is dropped)."""
    x = t if x is None else x
    m = len(U) - 1
    N = {(k, 0): (ONE if k == j else ZERO) for k in range(m)}
    for p in range(1, d + 1):
        for k in range(m - p):
            value = ZERO
            left, right = U[k + p] - U[k], U[k + p + 1] - U[k + 1]
            if N[(k, p - 1)] != 0 and left != 0:
                value += (x - U[k]) / left * N[(k, p - 1)]
            if N[(k + 1, p - 1)] != 0 and right != 0:
                value += (U[k + p + 1] - x) / right * N[(k + 1, p - 1)]
            N[(k, p)] = value
    return N


def bspline_basis_example(text=None):
    r"""Derivation of every basis function of Bensid exemple 4.1, :math:`U = (1, 2, 4, 5, 7, 9,
    11)`,
    degrees 0, 1, 2, as exact piecewise polynomials, compared with the text's formulas.

    The pieces come from :func:`course_lib.bspline.basis_piecewise` (the Cox–de Boor recursion of
    Bensid définition 4.1 run with a symbolic t on each span); a table lists each function and span
    with the derived polynomial, the printed one and their difference.

    Bensid définition 4.1, exemple 4.1 (and exemple 5.1).

    Parameters
    ----------
    text : dict, optional
        ``{(i, d): [((a, b), expr), ...]}``, the formulas to compare (by default the text's).

    Returns
    -------
    Derivation
        Scope ``"d = 0..2"`` (one knot vector).

    Raises
    ------
    TypeError
        If ``text`` is not a dict of piece lists.

    Examples
    --------
    >>> bspline_basis_example().verify()
    True
    >>> wrong = example_4_1_as_printed()
    >>> wrong[(2, 2)] = [((4, 5), (t - 4)**2 / 3), ((5, 7), (7 - t)*(t - 4)/6 + (t - 5)*(9 - t)/6),
    ...                  ((7, 9), (9 - t)**2 / 8)]
    >>> bspline_basis_example(wrong).verify()
    False
    """
    printed = example_4_1_as_printed() if text is None else text
    if not isinstance(printed, dict):
        raise TypeError(
            f"text must be a dict {{(i, d): [((a, b), expr), ...]}}; got {type(printed).__name__}."
        )
    U = EXAMPLE_4_1_KNOTS
    rows = []
    residuals = []
    for d in range(3):
        for k in range(len(U) - 1 - d):
            derived = _pieces(k, d, U)
            given = {tuple(span): sympy.sympify(e) for span, e in printed.get((k, d), [])}
            for span in sorted(set(derived) | set(given)):
                a = derived.get(span, ZERO)
                b = given.get(span, ZERO)
                diff = sympy.expand(a - b)
                residuals.append(diff)
                rows.append(
                    (
                        sympy.Symbol(f"N_{{{k},{d}}}"),
                        sympy.Interval.Ropen(*span),
                        sympy.factor(a),
                        b,
                        diff,
                    )
                )
    table = Table(("function", "span", "derived", "text", "difference"), *rows)
    n02 = _pieces(0, 2, U)[(4, 5)]
    printed_51 = (5 - t**2) / 3
    steps = [
        (
            "Cox–de Boor recursion (définition 4.1)",
            eq(
                sympy.Symbol("N_{i,d}"),
                (t - sympy.Symbol("t_i"))
                / (sympy.Symbol("t_{i+d}") - sympy.Symbol("t_i"))
                * sympy.Symbol("N_{i,d-1}")
                + (sympy.Symbol("t_{i+d+1}") - t)
                / (sympy.Symbol("t_{i+d+1}") - sympy.Symbol("t_{i+1}"))
                * sympy.Symbol("N_{i+1,d-1}"),
            ),
        ),
        ("Every function and span: derived, printed, difference", table),
        (
            "Bensid exemple 5.1 writes $N_{0,2} = (5 - t^2)/3$ on [4, 5); derived",
            sympy.factor(n02),
        ),
    ]
    check = conjunction(zero_vector(residuals), sympy.Ne(sympy.expand(n02 - printed_51), 0))
    notes = (
        "All basis functions printed in Bensid exemple 4.1 agree with the recursion.",
        (
            "Bensid définition 4.1 says the recursion holds "
            "'pour d > 1'; it is needed (and used in exemple 4.1) for d >= 1."
        ),
        "Bensid exemple 5.1 copies N_{0,2} on [4, 5) as (5 - t^2)/3; the function is (5 - t)^2/3.",
        (
            "Bensid §4.3.2 states N_{i,k}(t) > 0 for every "
            "real t; the functions vanish outside [t_i, "
            "t_{i+k+1}), so the property is N_{i,k}(t) >= 0."
        ),
    )
    return Derivation(
        "B-spline basis functions of Bensid exemple 4.1",
        "Bensid exemple 4.1",
        steps,
        check,
        "d = 0..2",
        notes,
    )


def bspline_derivative_recurrence(factor=None, degrees=range(1, 4)):
    r"""Derivation of Bensid lemme 4.1,
    :math:`N'_{i,d}(t) = \frac{d}{t_{i+d} - t_i}N_{i,d-1}(t) - \frac{d}{t_{i+d+1} -
    t_{i+1}}N_{i+1,d-1}(t)`.

    Every basis function of the knot vector of exemple 4.1 (from
    :func:`course_lib.bspline.basis_piecewise`) is differentiated on every span and compared with
    the right-hand side; then the same is done with five symbolic knots
    :math:`\tau_0 < \dots < \tau_4` (the Cox–de Boor recursion on each span, rational functions of
    the knots, cancelled to 0).

    Bensid lemme 4.1.

    Parameters
    ----------
    factor : callable, optional
        ``factor(d)``, the numerator of both coefficients; d by default.
    degrees : iterable of int, default 1..3

    Returns
    -------
    Derivation
        Scope ``"d = 1..3"``.

    Raises
    ------
    TypeError, ValueError
        For a bad ``factor`` or range of degrees.

    Examples
    --------
    >>> bspline_derivative_recurrence(degrees=[1, 2]).verify()
    True
    >>> bspline_derivative_recurrence(lambda d: d + 1, degrees=[2]).verify()
    False
    """
    degrees = as_degrees(degrees)
    if max(degrees) > 3:
        raise ValueError(
            f"degrees must be at most 3 (the symbolic case has 5 knots); got {max(degrees)}."
        )
    factor = as_function(factor, "factor") or (lambda d: d)
    U = EXAMPLE_4_1_KNOTS
    m = len(U) - 1
    residuals = []
    for d in degrees:
        c = sympy.sympify(factor(d))
        for k in range(m - d):
            own, lower, upper = _pieces(k, d, U), _pieces(k, d - 1, U), _pieces(k + 1, d - 1, U)
            for span in sorted(set(own) | set(lower) | set(upper)):
                rhs = c / (U[k + d] - U[k]) * lower.get(span, ZERO) - c / (
                    U[k + d + 1] - U[k + 1]
                ) * upper.get(span, ZERO)
                residuals.append(sympy.expand(sympy.diff(own.get(span, ZERO), t) - rhs))
    tau = sympy.symbols("tau0:5", real=True)
    symbolic = []
    for d in degrees:
        c = sympy.sympify(factor(d))
        for j in range(4):
            N = _span_basis(tau, d, j)
            for k in range(4 - d):
                rhs = (
                    c / (tau[k + d] - tau[k]) * N[(k, d - 1)]
                    - c / (tau[k + d + 1] - tau[k + 1]) * N[(k + 1, d - 1)]
                )
                symbolic.append(sympy.cancel(sympy.diff(N[(k, d)], t) - rhs))
    example = _span_basis(tau, 2, 1)
    steps = [
        (
            "Example knots (1, 2, 4, 5, 7, 9, 11): $N_{0,2}'$ on [2, 4)",
            sympy.factor(sympy.diff(_pieces(0, 2, U)[(2, 4)], t)),
        ),
        (
            "Right-hand side on [2, 4)",
            sympy.factor(2 * _pieces(0, 1, U)[(2, 4)] / 3 - 2 * _pieces(1, 1, U)[(2, 4)] / 3),
        ),
        ("Symbolic knots: $N_{0,2}$ on $[\\tau_1, \\tau_2)$", sympy.factor(example[(0, 2)])),
        (
            "Its derivative minus the right-hand side, cancelled",
            sympy.cancel(
                sympy.diff(example[(0, 2)], t)
                - 2 / (tau[2] - tau[0]) * example[(0, 1)]
                + 2 / (tau[3] - tau[1]) * example[(1, 1)]
            ),
        ),
    ]
    notes = (
        (
            "In the proof of Bensid lemme 4.1 some denominators "
            "lose a term (t_{i+d+1} for t_{i+d+1} - t_{i+1}) and the induction "
            "hypothesis is said to be applied to N'_{i,d+1} "
            "instead of N'_{i+1,d}; the statement itself is right."
        ),
    )
    scope = f"d = {degrees[0]}..{degrees[-1]}" if len(degrees) > 1 else f"d = {degrees[0]}"
    return Derivation(
        "Derivative of the B-spline basis functions",
        "Bensid lemme 4.1",
        steps,
        conjunction(zero_vector(residuals), zero_vector(symbolic)),
        scope,
        notes,
    )


def bspline_partition_of_unity(valid=None, degrees=range(4)):
    r"""Derivation of the partition of unity :math:`\sum_{j=r-d}^{r} N_{j,d}(t) = 1` on the spans
    :math:`[t_r, t_{r+1})` with :math:`d \le r \le m-d-1`, i.e. on the domain :math:`[t_d,
    t_{m-d}]`,
    and of its failure on the other spans.

    On every span of the knot vector of exemple 4.1 the sum of the functions that can be non-zero
    there (:func:`course_lib.bspline.basis_piecewise`) is computed exactly; it is 1 on the domain
    (compared with :func:`course_lib.bspline.partition_of_unity_range`) and not 1 elsewhere, which
    contradicts the claim of Bensid §4.3.4 for every :math:`0 \le r \le m`. Counterexample:
    d = 2, r = 0 gives :math:`N_{0,2} = (t-1)^2/3` on [1, 2).

    Bensid §4.3.4.

    Parameters
    ----------
    valid : callable, optional
        ``valid(d, m)`` returns the span indices r on which the sum is claimed to be 1; by default
        ``range(d, m - d)``.
    degrees : iterable of int, default 0..3

    Returns
    -------
    Derivation
        Scope ``"d = 0..3"``.

    Raises
    ------
    TypeError, ValueError
        For a bad ``valid`` or range of degrees.

    Examples
    --------
    >>> bspline_partition_of_unity().verify()
    True
    >>> bspline_partition_of_unity(lambda d, m: range(0, m)).verify()
    False
    """
    degrees = as_degrees(degrees, minimum=0)
    valid = as_function(valid, "valid") or (lambda d, m: range(d, m - d))
    U = EXAMPLE_4_1_KNOTS
    m = len(U) - 1
    conditions = []
    rows = []
    for d in degrees:
        claimed = set(valid(d, m))
        funcs = [_pieces(k, d, U) for k in range(m - d)]
        for r in range(m):
            span = (U[r], U[r + 1])
            total = sympy.expand(
                sum(
                    (
                        funcs[k].get(span, ZERO)
                        for k in range(max(0, r - d), min(r, m - d - 1) + 1)
                    ),
                    ZERO,
                )
            )
            rows.append((d, sympy.Interval.Ropen(*span), sympy.factor(total)))
            conditions.append(eq(total - 1) if r in claimed else sympy.Ne(total, 1))
        lo, hi = bsp.partition_of_unity_range(list(U), d) if d <= 2 else (U[d], U[m - d])
        conditions.append(eq(sympy.Matrix([lo - U[d], hi - U[m - d]]), sympy.zeros(2, 1)))
    steps = [
        ("Sum of the basis functions on every span", Table(("d", "span", "sum"), *rows)),
        (
            "Counterexample to Bensid §4.3.4: d = 2, r = 0, on [1, 2)",
            sympy.factor(_pieces(0, 2, U)[(1, 2)]),
        ),
    ]
    notes = (
        (
            "Bensid §4.3.4 claims the sum is 1 on [t_r, "
            "t_{r+1}] for every 0 <= r <= m; it holds only for d <= r <= m - d - 1, "
            "i.e. on [t_d, t_{m-d}] (with the sum over the functions that exist)."
        ),
    )
    scope = f"d = {degrees[0]}..{degrees[-1]}" if len(degrees) > 1 else f"d = {degrees[0]}"
    return Derivation(
        "Partition of unity of the B-spline basis",
        "Bensid §4.3.4",
        steps,
        conjunction(conditions),
        scope,
        notes,
    )


def _piece_at(pieces, span):
    """The polynomial of a piecewise function on ``span`` (a sub-interval of one of its spans), or
    0."""
    for (a, b), expr in pieces.items():
        if a <= span[0] and span[1] <= b:
            return expr
    return ZERO


def _curve_on_span(points, knots, d, span):
    """:math:`\\sum_i b_i N_{i,d}(t)` on ``span`` (expanded), from basis_piecewise."""
    return sympy.expand(
        sum(
            (points[k] * _piece_at(_pieces(k, d, knots), span) for k in range(len(knots) - d - 1)),
            ZERO,
        )
    )


#: The knots :func:`boehm_knot_insertion` inserts by default: 2, 1 and 1/2, one after another.
DEFAULT_INSERTIONS = (2, 1, Rational(1, 2))


def _inserted(b, U, d, th, alpha):
    """Control points and knots after inserting ``th`` once: by the course's
    :func:`course_lib.bspline.insert_knot` when ``alpha`` is None, else by Boehm's formula with
    ``alpha(th, U, k, d)``."""
    if alpha is None:
        newP, newU = bsp.insert_knot(b, list(U), d, th)
        return list(newP), tuple(newU)
    s = (
        max(k for k in range(len(U) - 1) if U[k] <= th and U[k] < U[k + 1])
        if th < U[-1]
        else len(U) - d - 2
    )
    newU = tuple(U[: s + 1]) + (th,) + tuple(U[s + 1 :])
    a = {k: alpha(th, U, k, d) for k in range(s - d + 1, s + 1)}
    newP = (
        [b[k] for k in range(s - d + 1)]
        + [(1 - a[k]) * b[k - 1] + a[k] * b[k] for k in range(s - d + 1, s + 1)]
        + [b[k - 1] for k in range(s + 1, len(b) + 1)]
    )
    return newP, newU


def _lemma_5_2_checks(U, newU, d, th):
    """Bensid lemme 5.2 on every span of the new knots (s: the span of the inserted knot): each
    old basis function is the combination of the new ones; one check per function and span."""
    s = max(k for k in range(len(U) - 1) if U[k] <= th and U[k] < U[k + 1])
    old = [_pieces(k, d, U) for k in range(len(U) - d - 1)]
    new = [_pieces(k, d, newU) for k in range(len(newU) - d - 1)]
    all_spans = [(newU[k], newU[k + 1]) for k in range(len(newU) - 1) if newU[k] < newU[k + 1]]
    checks = []
    for k in range(len(old)):
        for span in all_spans:
            if k <= s - d - 1:
                comb = new[k].get(span, ZERO)
            elif k <= s:
                comb = ZERO
                if newU[k + d + 1] != newU[k]:
                    comb += (th - newU[k]) / (newU[k + d + 1] - newU[k]) * new[k].get(span, ZERO)
                if newU[k + d + 2] != newU[k + 1]:
                    comb += (
                        (newU[k + d + 2] - th)
                        / (newU[k + d + 2] - newU[k + 1])
                        * new[k + 1].get(span, ZERO)
                    )
            else:
                comb = new[k + 1].get(span, ZERO)
            checks.append(eq(sympy.expand(_piece_at(old[k], span) - comb)))
    return checks


def boehm_knot_insertion(alpha=None, inserted=DEFAULT_INSERTIONS):
    r"""Derivation that Boehm's knot insertion leaves a B-spline curve unchanged (Bensid théorème
    5.1).

    For the knot vector of exemple 5.4, (0, 0, 0, 1, 3, 3, 3), degree 2 and symbolic control points
    :math:`b_0, \dots, b_3`, each knot of ``inserted`` is inserted with
    :func:`course_lib.bspline.insert_knot`; the old and the new curve are compared on every span of
    the new knot vector. Bensid lemme 5.2 (each old basis function as a combination of the new
    ones) is checked on every span too.

    Bensid lemme 5.2, théorème 5.1, exemple 5.4.

    Parameters
    ----------
    alpha : callable, optional
        ``alpha(that, knots, i, d)`` gives :math:`\alpha_i`; when given, the new points are
        computed
        with it by the formula of théorème 5.1 instead of by the course's function.
    inserted : sequence of exact numbers, default (2, 1, 1/2)

    Returns
    -------
    Derivation
        Scope ``"d = 2"`` (one knot vector, three insertions).

    Raises
    ------
    TypeError, ValueError
        For a bad ``alpha`` or knot to insert.

    Examples
    --------
    >>> boehm_knot_insertion(inserted=[2]).verify()
    True
    >>> misprint = lambda th, U, k, d: (th - U[k]) / (U[k + d - 1] - U[k])
    >>> boehm_knot_insertion(misprint, inserted=[2]).verify()
    False
    """
    alpha = as_function(alpha, "alpha")
    U = (0, 0, 0, 1, 3, 3, 3)
    d = 2
    b = point_symbols("b", 4)
    conditions = []
    shown = []
    if isinstance(inserted, (str, bytes)) or not hasattr(inserted, "__iter__"):
        raise TypeError(f"inserted must be a sequence of exact numbers; got {inserted!r}.")
    for th in inserted:
        th = as_expr(th, "inserted knot")
        if not th.is_Rational:
            raise TypeError(f"Inserted knots must be exact rational numbers; got {th}.")
        if not U[d] <= th <= U[len(U) - 1 - d]:
            raise ValueError(
                "An inserted knot must lie in the domain "
                f"[t_{d}, t_{len(U) - 1 - d}] = [{U[d]}, {U[len(U) - 1 - d]}]; got {th}."
            )
        newP, newU = _inserted(b, U, d, th, alpha)
        spans = [
            (newU[k], newU[k + 1]) for k in range(d, len(newU) - d - 1) if newU[k] < newU[k + 1]
        ]
        for span in spans:
            conditions.append(
                eq(_curve_on_span(newP, newU, d, span) - _curve_on_span(b, U, d, span))
            )
        conditions.extend(_lemma_5_2_checks(U, newU, d, th))
        shown.append((th, newU, newP))
    th, newU, newP = shown[0]
    numeric = bsp.insert_knot([[0, 0], [6, 12], [12, 12], [16, 4]], list(U), d, 2)[0]
    steps = [
        (f"Insert $\\hat t = {sympy.latex(th)}$: new knots", sympy.Tuple(*newU)),
        ("New control points", sympy.Tuple(*[sympy.expand(v) for v in newP])),
        ("Old curve on the first span of the domain", _curve_on_span(b, U, d, (0, 1))),
        (
            "Bensid exemple 5.4 with its numbers: new points",
            sympy.Tuple(*[sympy.Tuple(*row) for row in numeric.tolist()]),
        ),
    ]
    notes = (
        (
            "Bensid théorème 5.1: the restatement at the "
            "end of the proof writes alpha_i = (t^ - t_i)/(t_{i+d-1} - t_i); "
            "the statement's t_{i+d} is right (it is what exemple 5.4 uses)."
        ),
        (
            "Bensid lemme 5.2 gives the third case for "
            "i > s + 1; it holds for i >= s + 1 (i = s + 1 is in no other case)."
        ),
    )
    return Derivation(
        "Boehm knot insertion",
        "Bensid théorème 5.1, lemme 5.2",
        steps,
        conjunction(conditions),
        "d = 2",
        notes,
    )


def de_boor_cox_de_boor(alpha=None):
    r"""Derivation that the de Boor triangle equals the Cox–de Boor sum :math:`\sum_i b_i
    N_{i,d}(t)`
    on a span (Bensid lemme 5.1, §5.5.2).

    With the knots of exemple 5.1, degree 2, symbolic control points and a symbolic t, the de Boor
    recursion :math:`b_i^j = (1-\alpha_i^j)b_{i-1}^{j-1} + \alpha_i^j b_i^{j-1}`,
    :math:`\alpha_i^j = \frac{t - t_i}{t_{i+d-j+1} - t_i}`, is run on the spans [4, 5) and [5, 7);
    every level j satisfies lemme 5.1, :math:`B(t) = \sum_{i=r-d+j}^{r} b_i^j N_{i,d-j}(t)`, and
    the last one is the curve. :func:`course_lib.bspline.de_boor` (symbolic points, exact t) agrees
    at t = 17/4 and t = 6; the exact values of exemple 5.3 are compared with the printed ones.

    Bensid §5.5, lemme 5.1, exemple 5.3.

    Parameters
    ----------
    alpha : callable, optional
        ``alpha(t, knots, i, j, d)`` gives :math:`\alpha_i^j`; the recursion's by default.

    Returns
    -------
    Derivation
        Scope ``"d = 2"`` (two spans).

    Raises
    ------
    TypeError
        If ``alpha`` is not callable.

    Examples
    --------
    >>> de_boor_cox_de_boor().verify()
    True
    >>> wrong = lambda x, U, i, j, d: (x - U[i]) / (U[i + d + 1] - U[i])
    >>> de_boor_cox_de_boor(wrong).verify()
    False
    """
    alpha = as_function(alpha, "alpha") or (
        lambda x, U, k, j, d: (x - U[k]) / (U[k + d - j + 1] - U[k])
    )
    U = EXAMPLE_4_1_KNOTS
    d = 2
    b = point_symbols("b", 4)
    conditions = []
    tables = {}
    for r, probe in ((2, Rational(17, 4)), (3, 6)):
        span = (U[r], U[r + 1])
        level = {k: b[k] for k in range(r - d, r + 1)}
        levels = [level]
        for j in range(1, d + 1):
            level = {
                k: sympy.expand(
                    (1 - alpha(t, U, k, j, d)) * levels[-1][k - 1]
                    + alpha(t, U, k, j, d) * levels[-1][k]
                )
                for k in range(r - d + j, r + 1)
            }
            levels.append(level)
        curve = _curve_on_span(b, U, d, span)
        for j, lev in enumerate(levels):
            lemma = sum((lev[k] * _pieces(k, d - j, U).get(span, ZERO) for k in lev), ZERO)
            conditions.append(eq(sympy.expand(lemma - curve)))
        lib_point = bsp.de_boor(b, list(U), d, probe)
        conditions.append(eq(sympy.expand(lib_point - levels[-1][r].subs(t, probe))))
        tables[r] = levels
    example = bsp.de_boor_levels([[-4, -1], [-2, 1], [1, 3], [3, 1]], list(U), d, Rational(17, 4))
    b21, b22 = example.points[1][2], example.points[2][2]
    printed_b21, printed_b22 = Q(["-1.751", "0.667"]), Q(["-2.313", "0.542"])
    steps = [
        (
            "de Boor levels on [4, 5) (r = 2)",
            sympy.Tuple(
                *[sympy.Tuple(*[sympy.collect(v, b) for v in lev.values()]) for lev in tables[2]]
            ),
        ),
        ("Cox–de Boor sum on [4, 5)", sympy.collect(_curve_on_span(b, U, d, (4, 5)), b)),
        (
            "Bensid exemple 5.3 exactly: $b_2^1$ and $B(17/4) = b_2^2$",
            sympy.Tuple(sympy.Tuple(*b21), sympy.Tuple(*b22)),
        ),
        ("As printed", sympy.Tuple(sympy.Tuple(*printed_b21), sympy.Tuple(*printed_b22))),
    ]
    check = conjunction(
        conditions, sympy.Ne(b21[1], printed_b21[1]), sympy.Ne(b22[1], printed_b22[1])
    )
    notes = (
        (
            "Bensid exemple 5.3 prints b_2^1 = (-1.751, "
            "0.667); exactly b_2^1 = (11/12)(-2, 1) + (1/12)(1, 3) = (-7/4, 7/6), "
            "and the slip propagates: B(4.25) = (-37/16, "
            "2/3) = (-2.3125, 0.6667), not (-2.313, 0.542)."
        ),
    )
    return Derivation(
        "De Boor triangle = Cox–de Boor sum",
        "Bensid §5.5, lemme 5.1",
        steps,
        check,
        "d = 2",
        notes,
    )


def _circle_cases(data):
    """(kind, points, weights, knots) of the circles to check: both of course_lib.nurbs.circle,
    or the given data."""
    if data is None:
        cases = []
        for kind in ("seven", "nine"):
            P, w, U, _ = nb.circle(kind=kind)
            cases.append((kind, [list(p) for p in P], list(w), tuple(U)))
        return cases
    if not isinstance(data, (tuple, list)) or len(data) != 3:
        raise TypeError(f"data must be a tuple (points, weights, knots); got {data!r}.")
    P, w, U = data
    return [
        (
            "given",
            [list(map(sympy.sympify, p)) for p in P],
            [sympy.sympify(v) for v in w],
            tuple(sympy.sympify(v) for v in U),
        )
    ]


def _circle_checks(kind, P, w, U, d, rows):
    """The checks of one circle: :math:`X^2 + Y^2 - W^2 = 0` on every span (a row of ``rows``
    each) and, for the seven-point circle, course_lib.nurbs.de_boor at t = 1/8."""
    checks = []
    funcs = [_pieces(k, d, U) for k in range(len(P))]
    spans = [(U[k], U[k + 1]) for k in range(d, len(U) - d - 1) if U[k] < U[k + 1]]
    for span in spans:
        X = sum((w[k] * P[k][0] * funcs[k].get(span, ZERO) for k in range(len(P))), ZERO)
        Y = sum((w[k] * P[k][1] * funcs[k].get(span, ZERO) for k in range(len(P))), ZERO)
        W = sum((w[k] * funcs[k].get(span, ZERO) for k in range(len(P))), ZERO)
        identity = sympy.expand(X**2 + Y**2 - W**2)
        checks.append(eq(identity))
        rows.append(
            (
                sympy.Symbol(kind),
                sympy.Interval.Ropen(*span),
                sympy.factor(sympy.cancel(X / W)),
                sympy.factor(sympy.cancel(Y / W)),
                identity,
            )
        )
    if kind == "seven":
        probe, first = Rational(1, 8), (0, Rational(1, 4))
        X = sum((w[k] * P[k][0] * funcs[k].get(first, ZERO) for k in range(len(P))), ZERO)
        Y = sum((w[k] * P[k][1] * funcs[k].get(first, ZERO) for k in range(len(P))), ZERO)
        W = sum((w[k] * funcs[k].get(first, ZERO) for k in range(len(P))), ZERO)
        lib = nb.de_boor(P, w, list(U), d, probe)
        checks.append(
            eq(
                sympy.Matrix(list(lib))
                - sympy.Matrix([(X / W).subs(t, probe), (Y / W).subs(t, probe)]),
                sympy.zeros(2, 1),
            )
        )
    return checks


def nurbs_circle(data=None):
    r"""Derivation that the corrected 7-point NURBS circle (and the 9-point one) satisfies
    :math:`x^2 + y^2 = 1` exactly on every span.

    The data come from :func:`course_lib.nurbs.circle`: points (1,0), (1,1), (-1,1), (-1,0),
    (-1,-1), (1,-1), (1,0), weights 1, 1/2, 1/2, 1, 1/2, 1/2, 1, knots
    (0,0,0,1/4,1/2,1/2,3/4,1,1,1), degree 2. On each span the numerators :math:`\sum w_i x_i
    N_{i,2}`, :math:`\sum w_i y_i N_{i,2}` and the denominator :math:`\sum w_i N_{i,2}`
    (:func:`course_lib.bspline.basis_piecewise`) satisfy
    :math:`X^2 + Y^2 - W^2 \equiv 0`; :func:`course_lib.nurbs.de_boor` agrees at t = 1/8. Bensid's
    printed data are checked against the knot count and the start point.

    Bensid exemple 6.1 (figure 6.1).

    Parameters
    ----------
    data : tuple, optional
        ``(points, weights, knots)`` of degree 2 to verify; by default the corrected circle.

    Returns
    -------
    Derivation
        Scope ``"d = 2"``.

    Raises
    ------
    TypeError, ValueError
        For data of the wrong shape.

    Examples
    --------
    >>> nurbs_circle().verify()
    True
    >>> from course_lib import nurbs
    >>> P, w, U, d = nurbs.circle()
    >>> nurbs_circle((P, [1] * 7, U)).verify()
    False
    """
    d = 2
    conditions = []
    rows = []
    for kind, P, w, U in _circle_cases(data):
        if len(U) != len(P) + d + 1:
            raise ValueError(
                f"Expected {len(P) + d + 1} knots for {len(P)} "
                f"control points of degree 2; got {len(U)}."
            )
        conditions.extend(_circle_checks(kind, P, w, U, d, rows))
    q, h, tq = Rational(1, 4), Rational(1, 2), Rational(3, 4)
    printed_knots = (0, 0, 0, q, q, h, h, tq, 1, 1, 1)
    printed_first = (1, 1)
    conditions.append(sympy.Ne(len(printed_knots), 7 + d + 1))
    conditions.append(sympy.Ne(printed_first[0] ** 2 + printed_first[1] ** 2, 1))
    steps = [
        (
            "Curve and $X^2 + Y^2 - W^2$ on every span",
            Table(("circle", "span", "x(t)", "y(t)", "X^2+Y^2-W^2"), *rows),
        ),
        (
            "Bensid exemple 6.1 as printed: number of knots, and knots needed (m = n + d + 1)",
            sympy.Tuple(len(printed_knots), 7 + d + 1),
        ),
        (
            "Its first control point (interpolated by a clamped curve): $x^2 + y^2$",
            sympy.Integer(printed_first[0] ** 2 + printed_first[1] ** 2),
        ),
    ]
    notes = (
        (
            "Bensid exemple 6.1 gives 11 knots (0,0,0,1/4,1/4,1/2,1/2,3/4,1,1,1) "
            "for 7 control points of degree 2 (10 are needed) and "
            "starts the points at (1, 1), which the curve "
            "would interpolate although it is not on the unit circle; the corrected data are "
            "points (1,0), (1,1), (-1,1), (-1,0), (-1,-1), "
            "(1,-1), (1,0), weights 1, 1/2, 1/2, 1, 1/2, "
            "1/2, 1, knots (0,0,0,1/4,1/2,1/2,3/4,1,1,1)."
        ),
    )
    return Derivation(
        "NURBS circle", "Bensid exemple 6.1", steps, conjunction(conditions), "d = 2", notes
    )


#: The derivations of this topic, in the order of the course.
DERIVATIONS = (
    bspline_basis_example,
    bspline_derivative_recurrence,
    bspline_partition_of_unity,
    boehm_knot_insertion,
    de_boor_cox_de_boor,
    nurbs_circle,
)
