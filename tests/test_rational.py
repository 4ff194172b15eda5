"""Tests of course_lib.rational: the worked examples of Bensid chapter 3 and Notes §2.8–2.11,
properties checked on random exact and float curves, and one test per input-validation rule."""

from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from property_support import examples

from course_lib import Q
from course_lib import rational as R

SETTINGS = settings(max_examples=examples(20), deadline=None)
FEW = settings(max_examples=examples(12), deadline=None)

QUARTER = ([[1, 0], [1, 1], [0, 1]], [1, 1, 2])  # Bensid exemple 3.2
T = sympy.Symbol("t", real=True)


# -------------------------------------------------------------------------------------------------
# independent references (written from the definitions, not from the module)
# -------------------------------------------------------------------------------------------------


def ref_point(points, weights, t):
    """B(t) straight from the definition sum w_i b_i B_i^n / sum w_i B_i^n (sympy)."""
    P = [[sympy.sympify(x) for x in row] for row in points]
    w = [sympy.sympify(v) for v in weights]
    t = sympy.sympify(t)
    n = len(P) - 1
    basis = [sympy.binomial(n, i) * t**i * (1 - t) ** (n - i) for i in range(n + 1)]
    den = sum(w[i] * basis[i] for i in range(n + 1))
    out = [sum(w[i] * P[i][k] * basis[i] for i in range(n + 1)) / den for k in range(len(P[0]))]
    return [sympy.cancel(v) if v.free_symbols else v for v in out]


def poly_point(points, t):
    """Polynomial Bézier point by the Bernstein sum (sympy)."""
    return ref_point(points, [1] * len(points), t)


def ref_derivatives(points, weights, t0, r):
    """[B(t0), ..., B^(r)(t0)] by power-series division: B(t0 + h) = p(t0 + h) / w(t0 + h)."""
    h = sympy.Symbol("h")
    n = len(points) - 1
    basis = [sympy.binomial(n, i) * (t0 + h) ** i * (1 - t0 - h) ** (n - i) for i in range(n + 1)]
    den = sympy.Poly(sum(weights[i] * basis[i] for i in range(n + 1)), h).all_coeffs()[::-1]
    den += [0] * (r + 1)
    out = []
    for k in range(len(points[0])):
        num = sympy.Poly(
            sum(weights[i] * points[i][k] * basis[i] for i in range(n + 1)), h
        ).all_coeffs()[::-1]
        num += [0] * (r + 1)
        q = []  # Taylor coefficients of num/den
        for j in range(r + 1):
            q.append((num[j] - sum(q[m] * den[j - m] for m in range(j))) / den[0])
        out.append([q[j] * sympy.factorial(j) for j in range(r + 1)])
    return [[out[k][j] for k in range(len(points[0]))] for j in range(r + 1)]


def _eq(x, y):
    d = sympy.sympify(x) - sympy.sympify(y)
    if d == 0:
        return True
    d = sympy.simplify(d)
    return d == 0 or d.equals(0) is True


def same(a, b):
    """Exact equality of two sequences (or numbers) of sympy values."""
    a, b = list(np.ravel(np.asarray(a, dtype=object))), list(np.ravel(np.asarray(b, dtype=object)))
    assert len(a) == len(b)
    return all(_eq(x, y) for x, y in zip(a, b))


def fit_conic(pts):
    """Coefficients (A, B, C, D, E, F) of the conic A x^2 + B xy + C y^2 + D x + E y + F = 0
    through 5 points."""
    M = sympy.Matrix([[x * x, x * y, y * y, x, y, 1] for x, y in pts])
    null = M.nullspace()
    assert len(null) == 1, "five points of a proper conic determine it"
    return list(null[0])


# -------------------------------------------------------------------------------------------------
# strategies
# -------------------------------------------------------------------------------------------------

coord = st.fractions(min_value=-6, max_value=6, max_denominator=5)
pos_weight = st.fractions(min_value=F(1, 4), max_value=4, max_denominator=4)
nonzero_weight = st.fractions(min_value=-4, max_value=4, max_denominator=4).filter(
    lambda v: v != 0
)
unit = st.fractions(min_value=0, max_value=1, max_denominator=8)


def curves(weights=pos_weight, dim=2, min_degree=1, max_degree=4):
    return st.integers(min_degree, max_degree).flatmap(
        lambda n: st.tuples(
            st.lists(st.lists(coord, min_size=dim, max_size=dim), min_size=n + 1, max_size=n + 1),
            st.lists(weights, min_size=n + 1, max_size=n + 1),
        )
    )


fcoord = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)
fweight = st.floats(min_value=0.1, max_value=10, allow_nan=False, allow_infinity=False)


def float_curves(min_degree=1, max_degree=6):
    return st.integers(min_degree, max_degree).flatmap(
        lambda n: st.tuples(
            st.lists(st.lists(fcoord, min_size=2, max_size=2), min_size=n + 1, max_size=n + 1),
            st.lists(fweight, min_size=n + 1, max_size=n + 1),
        )
    )


# -------------------------------------------------------------------------------------------------
# (a) worked examples of the texts
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("t", [0, F(1, 4), F(1, 3), F(1, 2), F(2, 3), F(9, 10), 1, 3, -2])
@pytest.mark.parametrize("method", ["homogeneous", "normalized"])
def test_bensid_example_3_2_quarter_circle(t, method):
    # B(t) = ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)), a quarter of the unit circle
    x, y = R.rational_de_casteljau(*QUARTER, t, method=method)
    q = sympy.Rational(t)
    assert x == (1 - q**2) / (1 + q**2)
    assert y == 2 * q / (1 + q**2)
    assert x**2 + y**2 == 1
    assert isinstance(x, sympy.Rational) and isinstance(y, sympy.Rational)


def test_bensid_example_3_2_symbolic():
    x, y = R.rational_de_casteljau(*QUARTER, T)
    assert sympy.simplify(x - (1 - T**2) / (1 + T**2)) == 0
    assert sympy.simplify(y - 2 * T / (1 + T**2)) == 0
    assert sympy.simplify(x**2 + y**2 - 1) == 0
    # numerator and denominator as the text writes them
    H = R.homogeneous(*QUARTER)
    assert H.tolist() == [[1, 0, 1], [1, 1, 1], [0, 2, 2]]
    num = sum(H[i] * sympy.binomial(2, i) * T**i * (1 - T) ** (2 - i) for i in range(3))
    assert [sympy.expand(v) for v in num] == [1 - T**2, 2 * T, 1 + T**2]


@pytest.mark.parametrize("method", ["homogeneous", "normalized"])
def test_bensid_example_3_3_levels(method):
    pts, wts = R.rational_de_casteljau_levels(*QUARTER, F(1, 2), method=method)
    assert [list(v) for v in wts] == [[1, 1, 2], [1, Q("1.5")], [Q("1.25")]]
    assert [v.tolist() for v in pts] == [
        [[1, 0], [1, 1], [0, 1]],
        [[1, Q("0.5")], [sympy.Rational(1, 3), 1]],
        [[Q("0.6"), Q("0.8")]],
    ]
    # the text prints 1/3 as 0.333: a rounding, not an exact value
    assert pts[1][1][0] != Q("0.333") and abs(pts[1][1][0] - Q("0.333")) < Q("0.001")
    assert list(R.rational_de_casteljau(*QUARTER, F(1, 2), method=method)) == [Q("0.6"), Q("0.8")]


def test_bensid_example_3_1_same_point():
    out = R.project([[1, 2, 1], [2, 4, 2], [-3, -6, -3]])
    assert out.tolist() == [[1, 2]] * 3


def test_project_inverts_homogeneous():
    P = [[F(1, 3), -2, 5], [0, 1, F(7, 2)]]
    w = [F(2, 5), -3]
    assert R.project(R.homogeneous(P, w)).tolist() == Q(P).tolist()


def test_homogeneous_zero_weight_is_point_at_infinity():
    # Bensid §3.2: for w_i = 0, w_i b_i is replaced by b_i
    H = R.homogeneous([[1, 0], [0, 1], [-1, 0]], [1, 0, 1])
    assert H.tolist() == [[1, 0, 1], [0, 1, 0], [-1, 0, 1]]
    # this is the upper unit semicircle (the direction (0, 1) has the length of the radius)
    x, y = R.rational_de_casteljau([[1, 0], [0, 1], [-1, 0]], [1, 0, 1], T)
    assert sympy.simplify(x**2 + y**2 - 1) == 0
    assert R.rational_de_casteljau([[1, 0], [0, 1], [-1, 0]], [1, 0, 1], F(1, 2)).tolist() == [
        0,
        1,
    ]


def test_notes_2_9_endpoint_formulas_on_quarter_circle():
    assert R.endpoint_tangent(*QUARTER).tolist() == [0, 2]  # (w1/w0) n (P1 - P0) = 2 (0, 1)
    assert R.endpoint_tangent(*QUARTER, end=1).tolist() == [-1, 0]  # (w1/w2) n (P2 - P1) = (-1, 0)
    assert R.endpoint_curvature(*QUARTER) == 1 and R.endpoint_curvature(*QUARTER, end=1) == 1


def test_bensid_3_5_3_misprint_w1_over_w2():
    # the text's B'(0) = n (w1/w2)(b1 - b0) differs from the true derivative when w0 != w2
    P, w = [[0, 0], [1, 2], [3, 3]], [2, 3, 1]
    true = R.rational_derivative(P, w, 0)
    n = 2
    printed = [n * F(w[1], w[2]) * (P[1][k] - P[0][k]) for k in range(2)]
    assert true.tolist() == R.endpoint_tangent(P, w).tolist() == [3, 6]
    assert true.tolist() != printed == [6, 12]


def test_subdivision_right_half_index():
    # Bensid remarque 10 prints B_d^i = b_{n-1}^i; the right half is b_i^{n-i} (théorème 2.3)
    P, w = [[0, 0], [1, 3], [4, 3], [5, 0]], [1, 2, 3, 1]
    t = F(1, 3)
    pts, wts = R.rational_de_casteljau_levels(P, w, t)
    (_, _), (rp, rw) = R.rational_subdivide(P, w, t)
    n = 3
    assert rp.tolist() == [pts[n - i][i].tolist() for i in range(n + 1)]
    assert list(rw) == [wts[n - i][i] for i in range(n + 1)]
    # the printed index n - 1 does not exist on levels i >= 2 (level i has n + 1 - i points) ...
    assert all(len(pts[i]) <= n - 1 for i in range(2, n + 1))
    # ... while index n - i on level i is the right half read backwards, from b_n to B(tau)
    assert [pts[i][n - i].tolist() for i in range(n + 1)] == rp.tolist()[::-1]
    assert rp[0].tolist() == R.rational_de_casteljau(P, w, t).tolist()


# -------------------------------------------------------------------------------------------------
# (b) properties on random curves
# -------------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), unit)
def test_both_methods_and_definition_agree(curve, t):
    P, w = curve
    a = R.rational_de_casteljau(P, w, t)
    b = R.rational_de_casteljau(P, w, t, method="normalized")
    assert a.tolist() == b.tolist()
    assert same(a, ref_point(P, w, t))


@SETTINGS
@given(curves(), unit)
def test_levels_agree_between_methods(curve, t):
    P, w = curve
    a = R.rational_de_casteljau_levels(P, w, t)
    b = R.rational_de_casteljau_levels(P, w, t, method="normalized")
    assert [x.tolist() for x in a[0]] == [x.tolist() for x in b[0]]
    assert [list(x) for x in a[1]] == [list(x) for x in b[1]]
    assert a[0][-1][0].tolist() == R.rational_de_casteljau(P, w, t).tolist()


@SETTINGS
@given(curves(weights=nonzero_weight), st.fractions(min_value=-2, max_value=3, max_denominator=8))
def test_homogeneous_method_takes_negative_weights(curve, t):
    P, w = curve
    H = R.homogeneous(P, w)
    den = sum(
        H[i, -1]
        * sympy.binomial(len(P) - 1, i)
        * sympy.Rational(t) ** i
        * (1 - sympy.Rational(t)) ** (len(P) - 1 - i)
        for i in range(len(P))
    )
    assume(den != 0)
    assert same(R.rational_de_casteljau(P, w, t), ref_point(P, w, t))


@SETTINGS
@given(curves(), pos_weight, unit)
def test_equal_weights_give_the_polynomial_curve(curve, c, t):
    P, _ = curve
    w = [c] * len(P)
    got = R.rational_de_casteljau(P, w, t)
    assert same(got, poly_point(P, t))
    try:
        from course_lib import bezier
    except ImportError:  # the polynomial module is optional for this test
        return
    assert got.tolist() == bezier.de_casteljau(P, t).tolist()


@FEW
@given(float_curves(max_degree=5), st.floats(min_value=0.1, max_value=5))
def test_equal_weights_match_the_bezier_package(curve, c):
    import bezier as bezier_package  # independent float implementation of polynomial Bézier curves

    P, _ = curve
    ts = np.linspace(0, 1, 9)
    ref = (
        bezier_package.Curve(np.asfortranarray(np.array(P).T), degree=len(P) - 1)
        .evaluate_multi(ts)
        .T
    )
    got = R.rational_evaluate(P, [c] * len(P), ts)
    assert np.allclose(got, ref, rtol=1e-10, atol=1e-10)


@SETTINGS
@given(curves(), st.fractions(min_value=F(1, 5), max_value=5, max_denominator=5), unit)
def test_reparametrization_leaves_the_curve_unchanged(curve, b, u):
    P, w = curve
    w2 = R.reparametrize(w, b)
    assert list(w2) == [sympy.Rational(v) * sympy.Rational(b) ** i for i, v in enumerate(w)]
    t = R.reparametrized_parameter(u, b)
    assert 0 <= t <= 1
    assert R.rational_de_casteljau(P, w2, u).tolist() == R.rational_de_casteljau(P, w, t).tolist()


def test_reparametrized_parameter_is_monotone_and_fixes_ends():
    b = F(7, 2)
    us = [F(k, 10) for k in range(11)]
    ts = [R.reparametrized_parameter(u, b) for u in us]
    assert ts[0] == 0 and ts[-1] == 1
    assert all(a < c for a, c in zip(ts, ts[1:]))
    assert R.reparametrized_parameter(F(1, 2), 1) == F(1, 2)


@SETTINGS
@given(curves(), unit, unit)
def test_subdivision_halves_reproduce_the_curve(curve, tau, u):
    P, w = curve
    (lp, lw), (rp, rw) = R.rational_subdivide(P, w, tau)
    tau, u = sympy.Rational(tau), sympy.Rational(u)
    assert (
        R.rational_de_casteljau(lp, lw, u).tolist()
        == R.rational_de_casteljau(P, w, tau * u).tolist()
    )
    assert (
        R.rational_de_casteljau(rp, rw, u).tolist()
        == R.rational_de_casteljau(P, w, tau + (1 - tau) * u).tolist()
    )
    assert lp[0].tolist() == Q(P[0]).tolist() and rp[-1].tolist() == Q(P[-1]).tolist()
    assert lp[-1].tolist() == rp[0].tolist()


@SETTINGS
@given(curves(), unit)
def test_degree_elevation_keeps_the_curve(curve, t):
    P, w = curve
    P2, w2 = R.rational_elevate(P, w)
    assert len(P2) == len(P) + 1
    assert R.rational_de_casteljau(P2, w2, t).tolist() == R.rational_de_casteljau(P, w, t).tolist()


@SETTINGS
@given(curves(weights=nonzero_weight))
def test_endpoint_interpolation(curve):
    P, w = curve
    assert R.rational_de_casteljau(P, w, 0).tolist() == Q(P[0]).tolist()
    assert R.rational_de_casteljau(P, w, 1).tolist() == Q(P[-1]).tolist()


DIRECTIONS = [(1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (-1, 3), (3, -2), (1, 5)]


@SETTINGS
@given(curves(), unit)
def test_convex_hull_for_positive_weights(curve, t):
    # a point is in the convex hull iff no linear functional separates it; check many directions
    P, w = curve
    B = R.rational_de_casteljau(P, w, t)
    for v in DIRECTIONS + [(-a, -b) for a, b in DIRECTIONS]:
        assert v[0] * B[0] + v[1] * B[1] <= max(v[0] * p[0] + v[1] * p[1] for p in P)


def test_negative_weight_can_leave_the_convex_hull():
    P, w = [[0, 0], [1, 1], [2, 0]], [1, -F(1, 2), 1]
    B = R.rational_de_casteljau(P, w, F(1, 2))
    assert B[1] < 0  # below every control point: the property needs positive weights


@SETTINGS
@given(curves(weights=nonzero_weight, max_degree=3))
def test_derivatives_match_symbolic_differentiation(curve):
    P, w = curve
    t0 = sympy.Rational(1, 3)
    den = sum(
        w[i] * sympy.binomial(len(P) - 1, i) * t0**i * (1 - t0) ** (len(P) - 1 - i)
        for i in range(len(P))
    )
    assume(den != 0)
    r = len(P) + 1  # beyond the degree: rational curves keep non-zero derivatives
    got = R.rational_derivatives(P, w, t0, r)
    assert len(got) == r + 1
    expect = ref_derivatives(Q(P).tolist(), Q(w).tolist(), t0, r)
    assert [g.tolist() for g in got] == expect
    assert R.rational_derivative(P, w, t0, r).tolist() == got[-1].tolist()


@SETTINGS
@given(curves(weights=nonzero_weight, max_degree=4))
def test_vectorized_derivatives_match_the_exact_ones(curve):
    P, w = curve
    ts = [sympy.Rational(k, 7) for k in range(8)]
    dens = [
        sum(
            w[i] * sympy.binomial(len(P) - 1, i) * t**i * (1 - t) ** (len(P) - 1 - i)
            for i in range(len(P))
        )
        for t in ts
    ]
    assume(all(abs(float(d)) > 1e-3 for d in dens))
    r = len(P) + 1
    got = R.rational_derivatives_at(P, w, [float(t) for t in ts], r)
    assert got.dtype == float and got.shape == (r + 1, len(ts), 2)
    for m, t in enumerate(ts):
        exact = np.array([[float(v) for v in row] for row in R.rational_derivatives(P, w, t, r)])
        assert np.allclose(got[:, m], exact, rtol=1e-7, atol=1e-7 * (1 + np.abs(exact).max()))


def test_vectorized_derivatives_flat_points_and_bad_input():
    D = R.rational_derivatives_at([0, 1, 3], [1, 2, 1], [0.5], 1)
    assert D.shape == (2, 1)
    assert D[:, 0].tolist() == [
        float(v) for v in R.rational_derivatives([0, 1, 3], [1, 2, 1], F(1, 2), 1)
    ]
    with pytest.raises(
        ValueError, match=r"non-zero to differentiate the curve; it is 0 at ts\[1\] = 0.5"
    ):
        R.rational_derivatives_at([[0, 0], [1, 1]], [1, -1], [0.25, 0.5], 1)
    with pytest.raises(ValueError, match=r"r must be an integer >= 0; got -1"):
        R.rational_derivatives_at(*QUARTER, [0.5], -1)
    with pytest.raises(ValueError, match=r"ts must be finite; got nan at index 0"):
        R.rational_derivatives_at(*QUARTER, [float("nan")], 1)
    with pytest.raises(ValueError, match=r"one weight per control point"):
        R.rational_derivatives_at(*QUARTER[:1], [1, 2], [0.5], 1)


def test_derivative_reference_matches_sympy_diff():
    # the series-division reference itself, against sympy.diff on the closed form of Bensid exemple
    # 3.2
    x, y = (1 - T**2) / (1 + T**2), 2 * T / (1 + T**2)
    t0 = sympy.Rational(2, 5)
    ref = ref_derivatives([[1, 0], [1, 1], [0, 1]], [1, 1, 2], t0, 4)
    assert ref == [
        [sympy.diff(x, T, k).subs(T, t0), sympy.diff(y, T, k).subs(T, t0)] for k in range(5)
    ]
    assert [v.tolist() for v in R.rational_derivatives(*QUARTER, t0, 4)] == ref


def test_high_derivative_of_rational_curve_is_not_zero():
    d5 = R.rational_derivative(*QUARTER, F(1, 2), 5)
    assert any(v != 0 for v in d5)
    # but equal weights give the polynomial case, whose derivatives above the degree vanish
    assert R.rational_derivative([[0, 0], [1, 2], [3, 1]], [2, 2, 2], F(1, 2), 3).tolist() == [
        0,
        0,
    ]


@SETTINGS
@given(curves(weights=nonzero_weight))
def test_endpoint_tangent_equals_derivative(curve):
    P, w = curve
    assert R.endpoint_tangent(P, w, 0).tolist() == R.rational_derivative(P, w, 0).tolist()
    assert R.endpoint_tangent(P, w, 1).tolist() == R.rational_derivative(P, w, 1).tolist()


@SETTINGS
@given(curves(weights=nonzero_weight, min_degree=2, max_degree=4))
def test_endpoint_curvature_equals_derivative_based_curvature(curve):
    P, w = curve
    assume(P[1] != P[0] and P[-2] != P[-1])
    k0 = R.endpoint_curvature(P, w, 0)
    assert same(k0, R.rational_curvature(P, w, 0))
    assert same(R.endpoint_curvature(P, w, 1), R.rational_curvature(P, w, 1))
    # the Notes' form with a and h measured on the control polygon
    a = sympy.sqrt((P[1][0] - P[0][0]) ** 2 + (P[1][1] - P[0][1]) ** 2)
    h = (
        sympy.Abs(
            sympy.Matrix(
                [[P[1][0] - P[0][0], P[1][1] - P[0][1]], [P[2][0] - P[0][0], P[2][1] - P[0][1]]]
            ).det()
        )
        / a
    )
    n = len(P) - 1
    assert same(
        k0,
        sympy.Abs(sympy.Rational(w[0]) * w[2])
        / sympy.Rational(w[1]) ** 2
        * sympy.Rational(n - 1, n)
        * h
        / a**2,
    )


def test_endpoint_curvature_polynomial_case_notes_2_6():
    # w_i = 1: kappa = (n - 1)/n h/a^2; here a = 2, h = 1, n = 3
    assert R.endpoint_curvature([[0, 0], [2, 0], [2, 1], [0, 3]], [1, 1, 1, 1]) == sympy.Rational(
        1, 6
    )
    assert R.rational_curvature(
        [[0, 0], [2, 0], [2, 1], [0, 3]], [1, 1, 1, 1], 0
    ) == sympy.Rational(1, 6)


def test_curvature_in_3d_and_of_a_segment():
    P = [[0, 0, 0], [1, 0, 0], [1, 1, 1]]
    w = [1, 2, 1]
    assert same(R.endpoint_curvature(P, w), R.rational_curvature(P, w, 0))
    assert R.endpoint_curvature([[0, 0], [3, 4]], [1, 2]) == 0
    assert R.rational_curvature([[0, 0], [1, 1], [3, 3]], [1, 5, 2], F(1, 3)) == 0


@FEW
@given(float_curves(), st.lists(st.floats(min_value=0, max_value=1), min_size=1, max_size=20))
def test_rational_evaluate_agrees_with_exact_path(curve, ts):
    P, w = curve
    got = R.rational_evaluate(P, w, ts)
    assert got.shape == (len(ts), 2) and got.dtype == float
    exact = np.array([[float(v) for v in R.rational_de_casteljau(Q(P), Q(w), Q(t))] for t in ts])
    assert np.allclose(got, exact, rtol=1e-9, atol=1e-9 * (1 + np.abs(exact).max()))
    floats = np.array([R.rational_de_casteljau(P, w, t) for t in ts])
    assert np.allclose(got, floats, rtol=1e-9, atol=1e-9 * (1 + np.abs(exact).max()))


def test_rational_evaluate_chunks_and_flat_points():
    P, w = [0, 1, F(1, 2), 3], [1, 2, 1, 3]
    ts = np.linspace(0, 1, 50001)  # more than one chunk
    got = R.rational_evaluate(P, w, ts)
    assert got.shape == (50001,)
    for k in (0, 12345, 25000, 50000):
        assert math.isclose(
            got[k], float(R.rational_de_casteljau(P, w, Q(float(ts[k])))), rel_tol=1e-12
        )


@SETTINGS
@given(
    curves(max_degree=3),
    st.lists(st.lists(st.integers(-3, 3), min_size=3, max_size=3), min_size=3, max_size=3),
    unit,
)
def test_projective_invariance(curve, M, t):
    P, w = curve
    Mm = sympy.Matrix(M)
    assume(Mm.det() != 0)
    H = R.homogeneous(P, w)
    # (a new weight 0 is allowed: that control point is then at infinity, Bensid §3.2)
    P2, w2 = R.projective_map(P, w, M)
    # curve point first, then map
    n = len(P) - 1
    q = sympy.Rational(t)
    hp = sum(
        (H[i] * sympy.binomial(n, i) * q**i * (1 - q) ** (n - i) for i in range(n + 1)),
        np.zeros(3, dtype=object),
    )
    image = [sum((hp[j] * M[j][k] for j in range(3)), sympy.Integer(0)) for k in range(3)]
    assume(image[2] != 0)
    assert R.rational_de_casteljau(P2, w2, t).tolist() == [
        image[0] / image[2],
        image[1] / image[2],
    ]


@SETTINGS
@given(
    curves(),
    st.lists(
        st.lists(
            st.fractions(min_value=-3, max_value=3, max_denominator=3), min_size=2, max_size=2
        ),
        min_size=2,
        max_size=2,
    ),
    st.lists(st.fractions(min_value=-3, max_value=3, max_denominator=3), min_size=2, max_size=2),
    unit,
)
def test_affine_invariance(curve, A, o, t):
    P, w = curve
    mapped = R.affine_map(P, A, o)
    B = R.rational_de_casteljau(P, w, t)
    expect = [B[0] * A[0][k] + B[1] * A[1][k] + o[k] for k in range(2)]
    assert R.rational_de_casteljau(mapped, w, t).tolist() == expect
    # the same map as a projective map with the block matrix [[A, 0], [o, 1]] keeps the weights
    block = [[A[0][0], A[0][1], 0], [A[1][0], A[1][1], 0], [o[0], o[1], 1]]
    P2, w2 = R.projective_map(P, w, block)
    assert P2.tolist() == mapped.tolist() and list(w2) == list(Q(w))


# -------------------------------------------------------------------------------------------------
# circles and conics
# -------------------------------------------------------------------------------------------------

ANGLES2 = [sympy.pi / 3, sympy.pi / 2, 5 * sympy.pi / 6]
ANGLES3 = ANGLES2 + [sympy.pi, 7 * sympy.pi / 6]


@pytest.mark.parametrize("degree,theta", [(2, a) for a in ANGLES2] + [(3, a) for a in ANGLES3])
def test_circular_arc_lies_on_the_circle(degree, theta):
    r, c = 2, (1, -1)
    P, w = R.circular_arc(theta, radius=r, degree=degree, center=c)
    assert len(P) == degree + 1
    x, y = R.rational_de_casteljau(P, w, T)
    assert sympy.simplify((x - c[0]) ** 2 + (y - c[1]) ** 2 - r**2) == 0
    # end points at angles 0 and theta, midpoint at theta/2: the right arc, counter-clockwise
    assert same(P[0], [c[0] + r, c[1]])
    assert same(P[-1], [c[0] + r * sympy.cos(theta), c[1] + r * sympy.sin(theta)])
    mid = R.rational_de_casteljau(P, w, F(1, 2))
    assert same(mid, [c[0] + r * sympy.cos(theta / 2), c[1] + r * sympy.sin(theta / 2)])
    assert all(sympy.simplify(v) > 0 for v in w)


@pytest.mark.parametrize("theta", ANGLES3)
def test_cubic_arc_inner_points_at_distance_e(theta):
    r = 3
    P, w = R.circular_arc(theta, radius=r, degree=3)
    e = R.arc_e_length(theta, r)
    assert same(e, 2 * sympy.sin(theta / 2) / (1 + 2 * sympy.cos(theta / 2)) * r)
    for end, inner, centre_dir in ((P[0], P[1], P[0]), (P[3], P[2], P[3])):
        d = inner - end
        assert sympy.simplify(sum(v * v for v in d) - e**2) == 0  # distance e
        assert sympy.simplify(sum(a * b for a, b in zip(d, centre_dir))) == 0  # along the tangent
    assert same(w, [1, (1 + 2 * sympy.cos(theta / 2)) / 3, (1 + 2 * sympy.cos(theta / 2)) / 3, 1])


@pytest.mark.parametrize("theta", ANGLES2)
def test_cubic_arc_is_degree_elevation_of_quadratic(theta):
    P2, w2 = R.circular_arc(theta)
    P3, w3 = R.circular_arc(theta, degree=3)
    E, v = R.rational_elevate(P2, w2)
    assert same(E, P3) and same(v, w3)


def test_circular_arc_quadratic_is_notes_construction():
    P, w = R.circular_arc(sympy.pi / 2)
    assert P.tolist() == [
        [1, 0],
        [1, 1],
        [0, 1],
    ]  # P1: intersection of the end tangents x = 1, y = 1
    assert list(w) == [1, sympy.sqrt(2) / 2, 1]
    # Bensid exemple 3.2 is the same curve with the weights reparametrized (w -> b^i w, b = sqrt 2)
    assert same(R.reparametrize(w, sympy.sqrt(2)), [1, 1, 2])


def test_circular_arc_floats_and_start_angle():
    P, w = R.circular_arc(1.2, radius=2.0, degree=3, center=(0.5, 0.25), start=0.3)
    assert P.dtype == float and w.dtype == float
    Pe, we = R.circular_arc(
        sympy.Rational(6, 5),
        radius=2,
        degree=3,
        center=(F(1, 2), F(1, 4)),
        start=sympy.Rational(3, 10),
    )
    assert np.allclose(P, np.array(Pe, dtype=float)) and np.allclose(w, np.array(we, dtype=float))
    pts = R.rational_evaluate(P, w, np.linspace(0, 1, 41))
    assert np.allclose(np.hypot(pts[:, 0] - 0.5, pts[:, 1] - 0.25), 2.0)
    ang = np.unwrap(np.arctan2(pts[:, 1] - 0.25, pts[:, 0] - 0.5))
    assert np.all(np.diff(ang) > 0) and math.isclose(ang[-1] - ang[0], 1.2)


def test_circular_arc_symbolic_theta():
    th = sympy.Symbol("theta", positive=True)
    P, w = R.circular_arc(th)
    x, y = R.rational_de_casteljau(P, w, F(1, 3))
    assert sympy.simplify(x**2 + y**2 - 1) == 0


def test_degree5_circle_derivation():
    sol = R._degree5_circle_solution()
    assert len(sol["solutions"]) == 3  # constant curve and two mirror images
    for s in sol["solutions"]:
        assert all(sympy.expand(e.subs(s)) == 0 for e in sol["equations"])
    pts = sol["points"]
    assert pts.tolist() == [[1, 0], [1, 4], [-3, 2], [-3, -2], [1, -4], [1, 0]]
    # full_circle_degree5 uses the stored constant: it must be the solved one
    assert pts.tolist() == [list(p) for p in R._DEGREE5_UNIT_CIRCLE]
    assert R.full_circle_degree5()[0].tolist() == pts.tolist()
    # symmetric about the x-axis: P_{5-i} is the mirror image of P_i
    assert all(pts[5 - i].tolist() == [pts[i][0], -pts[i][1]] for i in range(6))


@pytest.mark.parametrize("radius,center", [(1, (0, 0)), (F(5, 2), (1, -3))])
def test_full_circle_degree5(radius, center):
    P, w = R.full_circle_degree5(radius, center)
    assert list(w) == [1, F(1, 5), F(1, 5), F(1, 5), F(1, 5), 1]
    x, y = R.rational_de_casteljau(P, w, T)
    X, Y = x - center[0], y - center[1]
    assert sympy.simplify(X**2 + Y**2 - sympy.Rational(radius) ** 2) == 0
    # the angle is strictly increasing: X Y' - Y X' > 0 on [0, 1] ...
    cross = sympy.together(X * sympy.diff(Y, T) - Y * sympy.diff(X, T))
    num, den = sympy.fraction(cross)
    num, den = sympy.Poly(num, T), sympy.Poly(den, T)
    assert num.count_roots(0, 1) == 0 and den.count_roots(0, 1) == 0
    assert (num.eval(F(1, 2)) * den.eval(F(1, 2))) > 0
    # ... and it goes round exactly once
    pts = R.rational_evaluate(P, w, np.linspace(0, 1, 2001))
    ang = np.unwrap(np.arctan2(pts[:, 1] - float(center[1]), pts[:, 0] - float(center[0])))
    assert np.all(np.diff(ang) > 0)
    assert math.isclose(ang[-1] - ang[0], 2 * math.pi, rel_tol=1e-12)


def test_full_circle_float():
    P, w = R.full_circle_degree5(1.5, (0.0, 1.0))
    assert P.dtype == float and w.dtype == float
    pts = R.rational_evaluate(P, w, np.linspace(0, 1, 101))
    assert np.allclose(np.hypot(pts[:, 0], pts[:, 1] - 1.0), 1.5)


def test_conic_type_convention():
    # normalised w0 = w2 = 1: w1 < 1 ellipse, w1 = 1 parabola, w1 > 1 hyperbola
    assert R.conic_type([1, F(1, 2), 1]) == "ellipse"
    assert R.conic_type([1, 1, 1]) == "parabola"
    assert R.conic_type([1, 3, 1]) == "hyperbola"
    assert R.conic_type([1, 0, 1]) == "ellipse"  # k = infinity
    assert R.conic_type([1, 1, -1]) == "hyperbola"  # w0 w2 < 0: the curve passes through infinity
    assert R.conic_type([1.0, 1.0, 1.0]) == "parabola"
    assert R.shape_factor([1, 1, 2]) == 2


CONIC_T = [0, F(1, 4), F(1, 2), F(3, 4), 1]


@SETTINGS
@given(
    st.lists(st.lists(coord, min_size=2, max_size=2), min_size=3, max_size=3),
    st.lists(pos_weight, min_size=3, max_size=3),
)
def test_conic_type_matches_implicit_equation(P, w):
    # fit A x^2 + B xy + C y^2 + D x + E y + F = 0 through five curve points; B^2 - 4AC decides the
    # type
    u = (P[1][0] - P[0][0], P[1][1] - P[0][1])
    v = (P[2][0] - P[0][0], P[2][1] - P[0][1])
    assume(u[0] * v[1] - u[1] * v[0] != 0)
    pts = [tuple(R.rational_de_casteljau(P, w, t)) for t in CONIC_T]
    A, B, C, *_ = fit_conic(pts)
    disc = B**2 - 4 * A * C
    expect = "ellipse" if disc < 0 else "parabola" if disc == 0 else "hyperbola"
    assert R.conic_type(w) == expect
    # the type is a property of the curve: reparametrization and scaling do not change it
    assert R.conic_type(R.reparametrize(w, F(3, 2))) == expect
    assert R.conic_type([3 * v for v in w]) == expect


def rational_arc(m):
    """Quarter-circle-like arc with rational data: P2 = ((1-m^2)/(1+m^2), 2m/(1+m^2)), weights 1,
    1, 1 + m^2."""
    m = sympy.Rational(m)
    return [[1, 0], [1, m], [(1 - m**2) / (1 + m**2), 2 * m / (1 + m**2)]], [1, 1, 1 + m**2]


@SETTINGS
@given(
    st.fractions(min_value=F(1, 7), max_value=8, max_denominator=7),
    st.sampled_from(
        [(F(3, 5), F(4, 5)), (F(5, 13), F(12, 13)), (1, 0), (0, 1), (F(-8, 17), F(15, 17))]
    ),
    st.fractions(min_value=F(1, 3), max_value=3, max_denominator=3),
    st.lists(coord, min_size=2, max_size=2),
    st.fractions(min_value=F(1, 3), max_value=3, max_denominator=3),
)
def test_is_circular_arc_on_circles_and_near_misses(m, rot, scale, shift, b):
    P, w = rational_arc(m)
    # a similarity with rational entries (Pythagorean rotation) keeps it a circle
    c, s = rot
    A = [[scale * c, scale * s], [-scale * s, scale * c]]
    P = R.affine_map(P, A, shift)
    pts = [tuple(R.rational_de_casteljau(P, w, t)) for t in CONIC_T]
    Ac, Bc, Cc, *_ = fit_conic(pts)
    assert Bc == 0 and Ac == Cc  # really a circle
    assert R.is_circular_arc(P, w)
    assert R.is_circular_arc(P, R.reparametrize(w, b))
    # a different middle weight gives another conic of the pencil, not a circle
    w_bad = [w[0], w[1] * F(5, 4), w[2]]
    Ac, Bc, Cc, *_ = fit_conic([tuple(R.rational_de_casteljau(P, w_bad, t)) for t in CONIC_T])
    assert not (Bc == 0 and Ac == Cc)
    assert not R.is_circular_arc(P, w_bad)


def test_is_circular_arc_negative_middle_weight_is_complementary_arc():
    P, w = QUARTER
    w_neg = [1, -1, 2]
    assert R.is_circular_arc(P, w_neg)
    x, y = R.rational_de_casteljau(P, w_neg, T)
    assert sympy.simplify(x**2 + y**2 - 1) == 0
    for t in (F(1, 4), F(1, 2), F(3, 4)):  # the other three quarters of the circle
        x, y = R.rational_de_casteljau(P, w_neg, t)
        assert x < 0 or y < 0
    assert R.rational_de_casteljau(P, w_neg, F(1, 2)).tolist() == [-1, 0]


@pytest.mark.parametrize("theta", ANGLES2)
def test_is_circular_arc_on_circular_arc_output(theta):
    P, w = R.circular_arc(theta, radius=F(3, 2), center=(2, 5))
    assert R.is_circular_arc(P, w)
    Pf, wf = R.circular_arc(float(theta), radius=1.5, center=(2.0, 5.0))
    assert R.is_circular_arc(Pf, wf)
    assert not R.is_circular_arc(Pf, wf * np.array([1, 1.01, 1]))
    assert not R.is_circular_arc(
        [[0, 0], [1, 1], [3, 0]], [1, F(1, 2), 1]
    )  # legs of unequal length
    assert not R.is_circular_arc([[0, 0], [1, 1], [2, 2]], [1, F(1, 2), 1])  # collinear


# -------------------------------------------------------------------------------------------------
# number kinds
# -------------------------------------------------------------------------------------------------


def test_exact_in_exact_out_float_in_float_out():
    P, w = QUARTER
    assert R.rational_de_casteljau(P, w, F(1, 3)).dtype == object
    assert R.rational_de_casteljau(P, w, 0.25).dtype == float
    assert R.rational_de_casteljau(np.array(P, float), w, F(1, 3)).dtype == float
    assert R.homogeneous(P, [1.0, 1, 2]).dtype == float
    (lp, lw), _ = R.rational_subdivide(P, w, 0.5)
    assert lp.dtype == float and lw.dtype == float
    assert isinstance(R.rational_curvature(P, w, 0.5), float)
    assert R.rational_curvature(P, w, 0.5) == pytest.approx(1.0)
    assert isinstance(R.endpoint_curvature(P, [1.0, 1.0, 2.0]), float)
    assert R.endpoint_curvature(P, [1.0, 1.0, 2.0]) == pytest.approx(1.0)
    assert isinstance(
        R.rational_de_casteljau([0, 1, 3], [1, 2, 1], F(1, 2)), sympy.Rational
    )  # flat: scalar


def test_flat_points_give_scalars():
    P, w = [0, 2, 1], [1, 3, 1]
    assert R.rational_de_casteljau(P, w, F(1, 2)) == F(13, 8)
    assert R.rational_derivative(P, w, 0) == 12
    assert R.homogeneous(P, w).shape == (3, 2)
    assert R.rational_de_casteljau_levels(P, w, F(1, 2))[0][1].shape == (2,)


# -------------------------------------------------------------------------------------------------
# (c) invalid input: one test per rule
# -------------------------------------------------------------------------------------------------


def test_bad_weight_count():
    with pytest.raises(ValueError, match=r"one weight per control point: expected 3, got 2"):
        R.rational_de_casteljau([[0, 0], [1, 1], [2, 0]], [1, 1], F(1, 2))


def test_bad_all_weights_zero():
    with pytest.raises(ValueError, match=r"weights must not all be zero"):
        R.homogeneous([[0, 0], [1, 1]], [0, 0])


def test_bad_zero_denominator_homogeneous():
    with pytest.raises(ValueError, match=r"denominator .* is 0 at t=1/2"):
        R.rational_de_casteljau([[0, 0], [1, 1]], [1, -1], F(1, 2))


def test_bad_zero_weight_normalized():
    with pytest.raises(
        ValueError, match=r"normalized method divides by the weights.*weight 1 is 0"
    ):
        R.rational_de_casteljau([[0, 0], [1, 1], [2, 0]], [1, 0, 1], F(1, 2), method="normalized")


def test_bad_zero_intermediate_weight_normalized():
    with pytest.raises(ValueError, match=r"w_0\^1\(1/2\) = 0"):
        R.rational_de_casteljau([[0, 0], [1, 1], [2, 0]], [1, -1, 3], F(1, 2), method="normalized")


def test_bad_zero_intermediate_weight_levels():
    with pytest.raises(ValueError, match=r"w_0\^1\(1/2\) = 0, so b_0\^1 is a point at infinity"):
        R.rational_de_casteljau_levels([[0, 0], [1, 1], [2, 0]], [1, -1, 3], F(1, 2))


def test_bad_method():
    with pytest.raises(
        ValueError, match=r"method must be 'homogeneous' or 'normalized'; got 'fast'"
    ):
        R.rational_de_casteljau(*QUARTER, 0, method="fast")
    with pytest.raises(TypeError, match=r"method must be the string"):
        R.rational_de_casteljau(*QUARTER, 0, method=2)


def test_bad_non_numeric_point():
    with pytest.raises(TypeError, match=r"points must contain numbers; got 'a'"):
        R.rational_de_casteljau([[0, "a"], [1, 1]], [1, 1], 0)


def test_bad_non_numeric_weight():
    with pytest.raises(TypeError, match=r"weights must contain numbers"):
        R.rational_de_casteljau([[0, 0], [1, 1]], [1, None], 0)


def test_bad_nan_point():
    with pytest.raises(ValueError, match=r"points must be finite numbers; got nan"):
        R.rational_evaluate([[0, float("nan")], [1, 1]], [1, 1], [0.5])


def test_bad_inf_weight():
    with pytest.raises(ValueError, match=r"weights must be finite numbers; got inf"):
        R.rational_de_casteljau([[0, 0], [1, 1]], [1, float("inf")], 0.5)


def test_bad_t_not_a_number():
    with pytest.raises(TypeError, match=r"t must be a real number; got '1/2'"):
        R.rational_de_casteljau(*QUARTER, "1/2")


def test_bad_t_nan():
    with pytest.raises(ValueError, match=r"t must be finite"):
        R.rational_derivatives(*QUARTER, float("nan"), 1)


def test_bad_ts_array():
    with pytest.raises(ValueError, match=r"ts must be finite; got inf at index 1"):
        R.rational_evaluate(*QUARTER, [0.5, float("inf")])


def test_bad_zero_denominator_vectorized():
    with pytest.raises(ValueError, match=r"it is 0 at ts\[1\] = 0.5"):
        R.rational_evaluate([[0, 0], [1, 1]], [1, -1], [0.25, 0.5])


def test_bad_project_point_at_infinity():
    with pytest.raises(
        ValueError,
        match=r"row 1 = \(1, 2, 0\) has W = 0, a point at infinity in the direction \(1, 2\)",
    ):
        R.project([[1, 1, 1], [1, 2, 0]])


def test_bad_project_too_few_coordinates():
    with pytest.raises(ValueError, match=r"at least two coordinates"):
        R.project([1, 2, 3])


def test_bad_empty_points():
    with pytest.raises(ValueError, match=r"points must contain at least 1 point"):
        R.rational_de_casteljau([], [], 0)


def test_bad_derivative_order():
    with pytest.raises(ValueError, match=r"r must be an integer >= 0; got -1"):
        R.rational_derivative(*QUARTER, 0, -1)
    with pytest.raises(TypeError, match=r"r must be an integer; got the float 2.0"):
        R.rational_derivatives(*QUARTER, 0, 2.0)


def test_bad_derivative_zero_denominator():
    with pytest.raises(ValueError, match=r"non-zero to differentiate the curve; it is 0 at t=1/2"):
        R.rational_derivative([[0, 0], [1, 1]], [1, -1], F(1, 2))


def test_bad_endpoint_tangent_zero_weight():
    with pytest.raises(ValueError, match=r"needs w_0 != 0 and w_1 != 0\); weight 1 is 0"):
        R.endpoint_tangent([[0, 0], [1, 1], [2, 0]], [1, 0, 1])


def test_bad_endpoint_end():
    with pytest.raises(ValueError, match=r"end must be 0 \(the start, t = 0\) or 1"):
        R.endpoint_tangent(*QUARTER, end=2)
    with pytest.raises(TypeError, match=r"end must be an integer"):
        R.endpoint_curvature(*QUARTER, end="start")


def test_bad_endpoint_single_point():
    with pytest.raises(ValueError, match=r"at least 2 points; got 1"):
        R.endpoint_tangent([[0, 0]], [1])


def test_bad_endpoint_curvature_zero_leg():
    with pytest.raises(ValueError, match=r"P_1 must differ from P_0"):
        R.endpoint_curvature([[0, 0], [0, 0], [1, 1]], [1, 1, 1])


def test_bad_endpoint_curvature_zero_weight():
    with pytest.raises(
        ValueError, match=r"curvature formula uses w_n, w_\{n-1\}, w_\{n-2\}.*weight 1 is 0"
    ):
        R.endpoint_curvature([[0, 0], [1, 1], [2, 0]], [1, 0, 1], end=1)


def test_bad_curvature_singular_point():
    # B'(t) = 0 where the hodograph passes through the origin (a cusp)
    with pytest.raises(ValueError, match=r"B'\(t\) = 0 at t=1/2 \(a singular point\)"):
        R.rational_curvature([[0, 0], [1, 1], [0, 1], [1, 0]], [1, 1, 1, 1], F(1, 2))


def test_bad_reparametrize_b():
    with pytest.raises(ValueError, match=r"b must be positive .*; got b=-1"):
        R.reparametrize([1, 1, 1], -1)
    with pytest.raises(ValueError, match=r"b must be positive .*; got b=0"):
        R.reparametrized_parameter(F(1, 2), 0)


def test_bad_reparametrized_parameter_pole():
    with pytest.raises(
        ValueError, match=r"\(1 - u\) \+ b u must be non-zero; it is 0 for u=2, b=1/2"
    ):
        R.reparametrized_parameter(2, F(1, 2))


def test_bad_arc_degree2_angle():
    with pytest.raises(
        ValueError,
        match=r"0 < theta < pi \(at theta = pi \(180 degrees\) the middle control point "
        r"P1.*goes to infinity\); got theta=pi",
    ):
        R.circular_arc(sympy.pi)
    with pytest.raises(ValueError, match=r"got theta=-0.5"):
        R.circular_arc(-0.5)


def test_bad_arc_degree3_angle():
    with pytest.raises(
        ValueError,
        match=r"0 < theta < 4\*pi/3 \(at theta = 4\*pi/3 \(240 degrees\) the length e .* goes "
        r"to infinity\); got theta=4\*pi/3",
    ):
        R.circular_arc(4 * sympy.pi / 3, degree=3)
    with pytest.raises(ValueError, match=r"4\*pi/3"):
        R.arc_e_length(4.2)


def test_bad_arc_degree():
    with pytest.raises(ValueError, match=r"degree must be 2 or 3 for a circular arc; got 4"):
        R.circular_arc(1.0, degree=4)


def test_bad_arc_radius_and_center():
    with pytest.raises(ValueError, match=r"radius must be positive .*; got radius=0"):
        R.circular_arc(1.0, radius=0)
    with pytest.raises(ValueError, match=r"center must be a 2-D point"):
        R.circular_arc(1.0, center=(0, 0, 0))
    with pytest.raises(ValueError, match=r"radius must be positive"):
        R.full_circle_degree5(-2)


def test_bad_conic_weights():
    with pytest.raises(ValueError, match=r"has 3 weights \(w_0, w_1, w_2\); got 4"):
        R.conic_type([1, 1, 1, 1])
    with pytest.raises(TypeError, match=r"must be numeric to decide its sign"):
        R.conic_type([1, sympy.Symbol("a"), 1])


def test_bad_shape_factor_zero_middle_weight():
    with pytest.raises(ValueError, match=r"needs w_1 != 0; weight 1 is 0"):
        R.shape_factor([1, 0, 1])


def test_bad_is_circular_arc_input():
    with pytest.raises(
        ValueError, match=r"needs the 3 control points of a quadratic curve; got 4"
    ):
        R.is_circular_arc([[0, 0], [1, 0], [1, 1], [0, 1]], [1, 1, 1, 1])
    with pytest.raises(ValueError, match=r"weight 1 is 0"):
        R.is_circular_arc([[1, 0], [1, 1], [0, 1]], [1, 0, 1])


def test_bad_projective_matrix():
    with pytest.raises(ValueError, match=r"matrix must have shape \(3, 3\).*got shape \(2, 2\)"):
        R.projective_map(*QUARTER, [[1, 0], [0, 1]])
    with pytest.raises(ValueError, match=r"image control point 0 is the zero vector"):
        R.projective_map(
            *QUARTER, [[1, 0, 0], [0, 1, 0], [-1, 0, 0]]
        )  # (X, Y, W) -> (X - W, Y, 0)


def test_bad_affine_matrix_and_offset():
    with pytest.raises(ValueError, match=r"matrix must have 2 rows .*got shape \(3, 2\)"):
        R.affine_map([[0, 0], [1, 1]], [[1, 0], [0, 1], [0, 0]])
    with pytest.raises(ValueError, match=r"offset must have 2 coordinates .*got 3"):
        R.affine_map([[0, 0], [1, 1]], [[1, 0], [0, 1]], [0, 0, 1])


@pytest.mark.parametrize("degree", [2, 3])
def test_circular_arc_nested_radicals_match_floats(degree):
    # cos(pi/10) is a nested radical: the exact result is kept as computed and must still be right
    P, w = R.circular_arc(sympy.pi / 5, degree=degree)
    Pf, wf = R.circular_arc(math.pi / 5, degree=degree)
    assert np.allclose(np.array(P, dtype=float), Pf, rtol=1e-14) and np.allclose(
        np.array(w, dtype=float), wf, rtol=1e-14
    )
    pts = R.rational_evaluate(P, w, np.linspace(0, 1, 11))
    assert np.allclose(np.hypot(pts[:, 0], pts[:, 1]), 1.0, rtol=1e-14)


def test_bensid_definition_3_1_affine_condition_is_the_last_column():
    P, w = [[0, 0], [2, 1], [3, 3]], [1, 2, 1]
    # m13 = m23 = 0 (last column (0, 0, m33)): every weight is multiplied by m33, the map is affine
    M = [[2, 1, 0], [-1, 3, 0], [5, 7, 3]]
    P2, w2 = R.projective_map(P, w, M)
    assert list(w2) == [3 * v for v in w]
    assert (
        P2.tolist()
        == R.affine_map(P, [[F(2, 3), F(1, 3)], [F(-1, 3), 1]], [F(5, 3), F(7, 3)]).tolist()
    )
    # the printed condition m12 = m22 = 0 leaves the weights depending on the point: not affine
    M = [[2, 0, 1], [-1, 0, 3], [5, 7, 3]]
    _, w3 = R.projective_map(P, w, M)
    assert len({w3[i] / sympy.Integer(w[i]) for i in range(3)}) > 1
