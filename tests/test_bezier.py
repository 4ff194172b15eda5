"""Tests of course_lib.bezier: the worked examples of Bensid chapitre 2, Notes §2.1–§2.13 and
Benítez §3–§5, invariants checked on random exact and float curves, and one test per
input-validation rule."""

from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from property_support import examples

from course_lib import bezier as bz

SETTINGS = settings(max_examples=examples(25), deadline=None)
FEW = settings(max_examples=examples(10), deadline=None)
R = sympy.Rational
T = sympy.Symbol("t")

EX22 = [[1, -2], [2, 1], [3, 1], [4, -1]]  # Bensid exemple 2.2
EX23 = [[1, 1], [3, 5], [7, 9], [11, 1]]  # Bensid exemple 2.3
EX24 = (  # Bensid exemple 2.4
    [
        [[0, 0], [2, -1], [3, 1], [4, 0]],
        [[4, 0], [5, -2], [6, 0], [7, 2]],
        [[7, 2], [8, 5], [9, 3], [10, -5]],
    ],
    [-5, -1, 2, 5],
)
HEART = [[0, 0], [F(3, 2), F(3, 2)], [0, F(7, 4)], [0, 1]]  # Benítez §5.1


# -------------------------------------------------------------------------------------------------
# independent references (from the definitions, not from the module)
# -------------------------------------------------------------------------------------------------


def ref_point(points, t):
    """Bernstein sum with sympy, one list per point (a number for flat points)."""
    flat = not isinstance(points[0], (list, tuple, np.ndarray))
    P = (
        [[sympy.sympify(x)] for x in points]
        if flat
        else [[sympy.sympify(x) for x in row] for row in points]
    )
    t = sympy.sympify(t)
    n = len(P) - 1
    value = [
        sympy.expand(
            sum(sympy.binomial(n, i) * t**i * (1 - t) ** (n - i) * P[i][k] for i in range(n + 1))
        )
        for k in range(len(P[0]))
    ]
    return value[0] if flat else value


def ref_derivative(points, t, r):
    """r-th derivative by symbolic differentiation of the Bernstein sum."""
    return [sympy.diff(c, T, r).subs(T, t) for c in ref_point(points, T)]


def as_list(x):
    return np.asarray(x, dtype=object).tolist()


coord = st.fractions(min_value=-20, max_value=20, max_denominator=12)
fcoord = st.floats(min_value=-100, max_value=100, allow_nan=False)
exact_t = st.fractions(min_value=-2, max_value=3, max_denominator=40)
unit_t = st.fractions(min_value=0, max_value=1, max_denominator=40)
float_unit = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)
float_t = st.floats(min_value=-1.5, max_value=2.5, allow_nan=False)


def _point_sets(c, min_size, max_size, dim):
    """Control points of dimension 1..3, or a flat list of numbers (dimension 0 below) when dim is
    None."""
    dims = st.just(dim) if dim else st.integers(0, 3)

    def build(d):
        if d == 0:
            return st.lists(c, min_size=min_size, max_size=max_size)
        return st.lists(st.lists(c, min_size=d, max_size=d), min_size=min_size, max_size=max_size)

    return dims.flatmap(build)


def exact_points(min_size=1, max_size=6, dim=None):
    return _point_sets(coord, min_size, max_size, dim)


def float_points(min_size=1, max_size=6, dim=None):
    return _point_sets(fcoord, min_size, max_size, dim)


def scale_of(P):
    return 1.0 + float(np.max(np.abs(np.array(P, dtype=float))))


# -------------------------------------------------------------------------------------------------
# (a) worked examples and hand-computed values
# -------------------------------------------------------------------------------------------------


def test_exemple_2_2_every_level():
    levels = bz.de_casteljau_levels(EX22, F(1, 2))
    assert [as_list(level) for level in levels] == [
        [[1, -2], [2, 1], [3, 1], [4, -1]],
        [[R(3, 2), R(-1, 2)], [R(5, 2), 1], [R(7, 2), 0]],
        [[2, R(1, 4)], [3, R(1, 2)]],
        [[R(5, 2), R(3, 8)]],
    ]
    assert as_list(bz.de_casteljau(EX22, F(1, 2))) == [R(5, 2), R(3, 8)]
    assert as_list(bz.bernstein_sum(EX22, F(1, 2))) == [R(5, 2), R(3, 8)]


def test_exemple_2_3_second_derivative_both_methods():
    t = F(1, 2)
    # first method: differences, then de Casteljau on them
    assert as_list(bz.forward_differences(EX23, 1)) == [[2, 4], [4, 4], [4, -8]]
    assert as_list(bz.forward_differences(EX23, 2)) == [[2, 0], [0, -12]]
    assert as_list(bz.de_casteljau(bz.forward_differences(EX23, 2), t)) == [1, -6]
    # second method: one de Casteljau level, then differences
    level1 = bz.de_casteljau_levels(EX23, t)[1]
    assert as_list(level1) == [[2, 3], [5, 7], [9, 5]]
    assert as_list(bz.forward_differences(level1, 1)) == [[3, 4], [4, -2]]
    assert as_list(bz.forward_differences(level1, 2)) == [[1, -6]]
    # the factor is n!/(n-r)! = 3!/1! = 6 (the text multiplies by 3!, the same number here)
    for method in ("differences-first", "casteljau-first", "hodograph"):
        assert as_list(bz.derivative(EX23, t, 2, method=method)) == [6, -36]
    assert ref_derivative(EX23, R(1, 2), 2) == [6, -36]


def test_derivative_points_of_exemple_2_3():
    assert as_list(bz.derivative_points(EX23, 2)) == [[12, 0], [0, -72]]
    assert as_list(bz.hodograph(EX23)) == [[6, 12], [12, 12], [12, -24]]
    assert as_list(bz.derivative_points(EX23, 0)) == EX23
    assert as_list(bz.derivative_points(EX23, 4)) == [[0, 0]]
    assert as_list(bz.derivative(EX23, F(1, 3), 4)) == [0, 0]
    assert bz.derivative([1, 2, 5], F(1, 3), 3) == 0
    assert bz.derivative_points([1, 2, 5], 3).tolist() == [0]
    assert bz.hodograph([7]).tolist() == [0] and bz.hodograph([7.0]).dtype == float
    assert bz.hodograph([[7, 1]]).tolist() == [[0, 0]]


def test_forward_differences_closed_form():
    # Delta^r b_i = sum_j C(r, j) (-1)^(r-j) b_{i+j}
    b = [R(k * k * k, 3) - 2 * k for k in range(7)]
    for r in range(7):
        got = bz.forward_differences(b, r)
        for i in range(7 - r):
            assert got[i] == sum(
                math.comb(r, j) * (-1) ** (r - j) * b[i + j] for j in range(r + 1)
            )


def test_endpoint_interpolation_and_tangents_of_bensid_2_7():
    P = EX23
    assert as_list(bz.de_casteljau(P, 0)) == P[0] and as_list(bz.de_casteljau(P, 1)) == P[3]
    assert as_list(bz.derivative(P, 0)) == [3 * (P[1][k] - P[0][k]) for k in range(2)]
    assert as_list(bz.derivative(P, 1)) == [3 * (P[3][k] - P[2][k]) for k in range(2)]


def test_evaluation_outside_the_unit_interval():
    # Notes §2.2 (figure 2.9): de Casteljau extrapolates; x = 2t, y = 4t(1-t) for this quadratic
    P = [[0, 0], [1, 2], [2, 0]]
    for t in (R(-1), R(2), R(5, 2)):
        assert as_list(bz.de_casteljau(P, t)) == [2 * t, 4 * t * (1 - t)]
    assert np.allclose(bz.evaluate(P, [-1.0, 2.0]), [[-2, -8], [4, -8]])


def test_subdivision_at_tau_2():
    # Notes figure 2.9: "subdivided" at tau = 2
    P = [[0, 0], [1, 2], [2, 0]]
    left, right = bz.subdivide(P, 2)
    assert as_list(left) == [[0, 0], [2, 4], [4, -8]]
    assert as_list(right) == [[4, -8], [3, -2], [2, 0]]
    for s in (R(0), R(1, 3), R(1), R(3, 2)):
        assert as_list(bz.de_casteljau(left, s)) == ref_point(P, 2 * s)
        assert as_list(bz.de_casteljau(right, s)) == ref_point(P, 2 - s)


def test_subdivision_of_notes_eq_2_3_uses_the_first_point_of_every_level():
    # Notes §2.2 lists the left polygon as P_0^0, P_1^1, P_2^2, ..., P_0^n; Bensid théorème 2.3
    # (2.6)
    # has b_0^0, b_0^1, ..., b_0^n. Only the latter reproduces the curve on [0, tau].
    P = EX22
    tau = R(1, 3)
    levels = bz.de_casteljau_levels(P, tau)
    left, _ = bz.subdivide(P, tau)
    assert as_list(left) == [as_list(levels[r][0]) for r in range(4)]
    assert (
        len(levels[2]) == 2
    )  # the printed P_2^2 does not exist for a cubic (level 2 has P_0^2, P_1^2)
    printed = np.array(left, dtype=object)
    printed[1] = levels[1][1]  # the printed P_1^1 in place of P_0^1
    s = R(1, 2)
    assert as_list(bz.de_casteljau(left, s)) == ref_point(P, tau * s)
    assert as_list(bz.de_casteljau(printed, s)) != ref_point(P, tau * s)


def test_subdivide_repeatedly_converges_and_keeps_order():
    P = [[0, 0], [1, 2], [3, 2], [4, 0]]
    polys = bz.subdivide_repeatedly(P, 3)
    assert len(polys) == 8
    for k, poly in enumerate(polys):
        assert as_list(poly[0]) == ref_point(P, R(k, 8))
        assert as_list(poly[-1]) == ref_point(P, R(k + 1, 8))
    assert bz.subdivide_repeatedly(P, 0)[0].tolist() == P


def test_degree_elevation_of_notes_2_3():
    P = [[0, 0], [4, 4], [8, 0], [12, 4]]
    E = bz.elevate(P)
    p = [np.array([R(c) for c in v], dtype=object) for v in P]
    expected = [
        p[0],
        p[0] * R(1, 4) + p[1] * R(3, 4),
        p[1] * R(2, 4) + p[2] * R(2, 4),
        p[2] * R(3, 4) + p[3] * R(1, 4),
        p[3],
    ]
    assert as_list(E) == [as_list(v) for v in expected]
    assert len(bz.elevate(P, 3)) == 7
    assert as_list(bz.elevate(P, 0)) == P


def test_elevating_a_quadratic_gives_a_cubic_of_the_same_curve():
    P = [[0, 0], [1, 2], [2, 0]]
    E = bz.elevate(P)
    assert as_list(E) == [[0, 0], [R(2, 3), R(4, 3)], [R(4, 3), R(4, 3)], [2, 0]]


def test_difference_curve_and_bound_of_notes_2_4():
    P = [[0, 0], [1, 3], [3, 3], [4, 0]]
    Q = bz.elevate([[0, 0], [2, 4], [4, 0]])
    D = bz.difference_curve(P, Q)
    assert as_list(D) == [as_list(np.array(P[i], dtype=object) - Q[i]) for i in range(4)]
    bound = bz.difference_bound(P, Q)
    assert bound == max(sympy.sqrt(sum(c * c for c in d)) for d in D)
    sampled = max(
        math.dist(bz.evaluate(P, [t])[0], bz.evaluate(Q, [t])[0]) for t in np.linspace(0, 1, 201)
    )
    assert sampled <= float(bound) + 1e-12
    assert bz.difference_bound([[0, 0], [1, 1]], [[1, 1], [0, 3]]) == sympy.sqrt(5)
    assert bz.difference_bound([0.0, 1.0], [1.0, 3.5]) == 2.5


def test_casteljau_tangent_of_benitez_5_3():
    t = F(1, 3)
    p, q, d = bz.casteljau_tangent(EX22, t)
    level = bz.de_casteljau_levels(EX22, t)[2]
    assert as_list(p) == as_list(level[0]) and as_list(q) == as_list(level[1])
    assert as_list(d) == ref_derivative(EX22, R(1, 3), 1)
    # the curve point lies on the segment pq
    point = bz.de_casteljau(EX22, t)
    assert as_list(point) == as_list(p * (1 - R(1, 3)) + q * R(1, 3))


def test_endpoint_curvature_of_notes_figure_2_15():
    P = [[0, 0], [2, 0], [3, 1], [5, 5]]
    # a = 2, h = 1, n = 3: kappa = (2/3) * 1 / 4
    assert bz.endpoint_curvature(P) == R(1, 6)
    assert bz.endpoint_curvature(P) == bz.curvature(P, 0)
    assert bz.endpoint_curvature(P, end=1) == bz.curvature(P, 1)
    assert bz.endpoint_curvature(P, end=1) == bz.endpoint_curvature(P[::-1])
    # irrational case stays exact
    Q = [[0, 0], [1, 1], [3, 1]]
    assert bz.endpoint_curvature(Q) == bz.curvature(Q, 0) == sympy.sqrt(2) / 4


def test_endpoint_curvature_in_space():
    P = [[0, 0, 0], [1, 0, 0], [1, 1, 1], [2, 3, 1]]
    # a = 1, h = |(1,0,0) x (1,1,1)| = sqrt(2)
    assert bz.endpoint_curvature(P) == R(2, 3) * sympy.sqrt(2)
    assert bz.endpoint_curvature(P) == bz.curvature(P, 0)
    Pf = np.array(P, dtype=float)
    assert math.isclose(bz.endpoint_curvature(Pf), 2 / 3 * math.sqrt(2), rel_tol=1e-14)


def test_curvature_and_signed_curvature():
    P = [
        [-1, 0],
        [0, 1],
        [1, 0],
    ]  # x = 2t - 1, y = 2t(1-t): y = (1 - x^2)/2, curvature 1 at the vertex
    assert bz.curvature(P, F(1, 2)) == 1
    assert bz.signed_curvature(P, F(1, 2)) == -1  # turning clockwise
    assert bz.signed_curvature(P[::-1], F(1, 2)) == 1
    assert as_list(bz.curvature_vector(P, F(1, 2))) == [0, -1]
    # against the formula with symbolic differentiation
    x, y = ref_point(P, T)
    t = R(1, 5)
    xd, yd, xdd, ydd = (
        sympy.diff(e, T, k).subs(T, t) for e, k in ((x, 1), (y, 1), (x, 2), (y, 2))
    )
    assert bz.signed_curvature(P, t) == sympy.nsimplify(
        (xd * ydd - yd * xdd) / (xd**2 + yd**2) ** R(3, 2)
    )
    assert math.isclose(
        bz.curvature(np.array(P, float), 0.2), float(abs(bz.signed_curvature(P, t))), rel_tol=1e-13
    )


def test_continuity_of_exemple_2_4():
    (a, b, c), breaks = EX24
    joint1 = bz.continuity(a, b, (-5, -1), (-1, 2))
    assert (joint1.C, joint1.G) == (0, 0)
    assert as_list(joint1.derivatives_left[1]) == [R(3, 4), R(-3, 4)]  # 3 (a3 - a2) / 4
    assert as_list(joint1.derivatives_right[1]) == [1, -2]  # 3 (b1 - b0) / 3
    joint2 = bz.continuity(b, c, (-1, 2), (2, 5))
    assert (joint2.C, joint2.G) == (0, 0)
    assert as_list(joint2.derivatives_left[1]) == [1, 2] and as_list(
        joint2.derivatives_right[1]
    ) == [1, 3]
    assert "Not G^1" in joint2.notes


def test_continuity_of_a_subdivided_curve():
    P = [[0, 0], [1, 3], [4, 4], [5, 1]]
    left, right = bz.subdivide(P, F(1, 3))
    # on the intervals [0, 1/3], [1/3, 1] the two pieces are one cubic: C^3 (= C^infinity)
    c = bz.continuity(left, right, (0, F(1, 3)), (F(1, 3), 1))
    assert (c.C, c.G) == (3, 2)
    assert "one polynomial curve" in c.notes
    for r in range(4):
        expected = ref_derivative(P, R(1, 3), r)  # with respect to the global parameter
        assert (
            as_list(c.derivatives_left[r]) == expected
            and as_list(c.derivatives_right[r]) == expected
        )
    # both on [0, 1]: speeds differ (1/3 and 2/3), the geometry does not: G^2 but only C^0
    c = bz.continuity(left, right)
    assert (c.C, c.G) == (0, 2)


def test_continuity_geometric_but_not_parametric():
    left = [[0, 0], [1, 1], [2, 0]]
    right = [
        [2, 0],
        [4, -2],
        [6, 0],
    ]  # tangent (2, -2) then (4, -4): same direction, double length
    c = bz.continuity(left, right)
    assert (c.C, c.G) == (0, 1)
    # on an interval twice as long the derivative halves: C^1
    c = bz.continuity(left, right, (0, 1), (1, 3))
    assert c.C >= 1


def test_continuity_g2_in_space_and_failure_by_curvature():
    P = [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
    left, right = bz.subdivide(P, F(1, 4))
    assert bz.continuity(left, right).G == 2
    bent = np.array(right, dtype=object)
    bent[2] = bent[2] + np.array([0, 0, 1], dtype=object)
    c = bz.continuity(left, bent)
    assert c.G == 1 and "Not G^2" in c.notes


def test_continuity_opposite_tangent_and_cusp():
    c = bz.continuity([[0, 0], [1, 0], [2, 0]], [[2, 0], [1, 0], [0, 1]])
    assert c.G == 0 and "not positive multiples" in c.notes
    c = bz.continuity([[0, 0], [1, 1], [1, 1]], [[1, 1], [1, 1], [2, 0]])
    assert c.C >= 1 and c.G == 0 and "vanishes" in c.notes


def test_continuity_pieces_that_do_not_meet():
    c = bz.continuity([[0, 0], [1, 1]], [[2, 2], [3, 3]])
    assert (c.C, c.G) == (-1, -1) and "do not meet" in c.notes


def test_continuity_float_uses_tolerance():
    P = np.array([[0, 0], [1, 3], [4, 4], [5, 1]], dtype=float)
    left, right = bz.subdivide(P, 0.3)
    c = bz.continuity(left, right, (0, 0.3), (0.3, 1.0))
    assert (c.C, c.G) == (3, 2)
    c = bz.continuity(left, right + np.array([0, 1e-6]), (0, 0.3), (0.3, 1.0))
    assert c.C == -1


def test_continuity_max_order():
    left, right = bz.subdivide([[0, 0], [1, 3], [4, 4], [5, 1]], F(1, 2))
    c = bz.continuity(left, right, max_order=1)
    assert (c.C, c.G) == (1, 1) and len(c.derivatives_left) == 2


def test_piecewise_curve_of_exemple_2_4():
    pieces, breaks = EX24
    curve = bz.PiecewiseBezier(pieces, breaks)
    assert curve.degree == 3
    assert [curve.piece_index(t) for t in (-5, -3, -1, 0, 2, 5)] == [0, 0, 1, 1, 2, 2]
    assert as_list(curve.point(-5)) == [0, 0] and as_list(curve.point(5)) == [10, -5]
    assert as_list(curve.point(-1)) == [4, 0] and as_list(curve.point(2)) == [7, 2]
    # B_0 at t = -3 is the middle of its interval
    assert as_list(curve.point(-3)) == ref_point(pieces[0], R(1, 2))
    assert as_list(curve.point(F(1, 2))) == ref_point(pieces[1], R(1, 2))
    ts = np.linspace(-5, 5, 41)
    exact = np.array([[float(v) for v in curve.point(sympy.Rational(repr(float(t))))] for t in ts])
    assert np.allclose(curve.evaluate(ts), exact, atol=1e-12)
    joints = curve.joints()
    assert [(j.C, j.G) for j in joints] == [(0, 0), (0, 0)]


def test_piecewise_float_and_one_dimensional():
    curve = bz.PiecewiseBezier([[0.0, 1.0], [1.0, 3.0]], [0, 1, 2])
    assert curve.point(1.5) == 2.0
    assert np.allclose(curve.evaluate([0, 0.5, 1, 1.5, 2]), [0, 0.5, 1, 2, 3])
    assert curve.joints()[0].C == 0


def test_evaluate_on_interval_of_notes_eq_2_2():
    P = EX22
    for t0, t1 in ((R(-1), R(3)), (R(2), R(7, 2))):
        assert as_list(bz.evaluate_on_interval(P, t0, t0, t1)) == P[0]
        assert as_list(bz.evaluate_on_interval(P, t1, t0, t1)) == P[-1]
        t = t0 + (t1 - t0) / 3
        # equation 2.2 written out
        n = 3
        direct = [
            sum(math.comb(n, i) * (t1 - t) ** (n - i) * (t - t0) ** i * P[i][k] for i in range(4))
            / (t1 - t0) ** n
            for k in range(2)
        ]
        assert as_list(bz.evaluate_on_interval(P, t, t0, t1)) == direct
    vec = bz.evaluate_on_interval(P, [2.0, 2.5, 3.5], 2, F(7, 2))
    assert vec.shape == (3, 2) and np.allclose(vec[0], P[0]) and np.allclose(vec[-1], P[-1])


def test_integration_of_notes_2_13():
    p = [3, 0, 6]
    q = bz.integrate(p)
    assert as_list(q) == [0, 1, 1, 3]  # q_i = sum_{j<i} p_j / 3
    assert as_list(bz.hodograph(q)) == p  # p_i = (n + 1)(q_{i+1} - q_i)
    area = sympy.integrate(ref_point(p, T), (T, 0, 1))
    assert bz.explicit_area(p) == area == 3
    assert as_list(bz.integrate([[1, 2], [3, 4]])) == [[0, 0], [R(1, 2), 1], [2, 3]]


def test_explicit_curve_of_notes_2_12():
    ys = [0, 2, -1, 3, 1, 2]
    P = bz.explicit_points(ys)
    assert as_list(P[:, 0]) == [R(i, 5) for i in range(6)]
    for t in (R(1, 7), R(1, 2), R(9, 10)):
        x, y = bz.de_casteljau(P, t)
        assert x == t and y == bz.de_casteljau(ys, t)
    # area under the explicit curve = average of the coefficients
    assert bz.explicit_area(ys) == R(7, 6)
    assert sympy.integrate(ref_point(ys, T), (T, 0, 1)) == R(7, 6)
    assert np.allclose(bz.explicit_points([0.0, 1.0])[:, 0], [0, 1])


def test_convex_hull_and_containment():
    pts = [[0, 0], [4, 0], [4, 4], [0, 4], [2, 2], [2, 0], [1, 3]]
    assert as_list(bz.convex_hull(pts)) == [[0, 0], [4, 0], [4, 4], [0, 4]]
    assert bz.in_convex_hull([2, 2], pts) and bz.in_convex_hull([4, 2], pts)
    assert not bz.in_convex_hull([F(41, 10), 2], pts)
    assert as_list(bz.convex_hull([[1, 1], [1, 1]])) == [[1, 1]]
    assert as_list(bz.convex_hull([[0, 0], [2, 2], [1, 1]])) == [[0, 0], [2, 2]]
    assert bz.in_convex_hull([1, 1], [[0, 0], [2, 2]]) and not bz.in_convex_hull(
        [3, 3], [[0, 0], [2, 2]]
    )
    assert not bz.in_convex_hull([1, 0], [[0, 0], [2, 2]])
    hull = bz.convex_hull([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.2, 0.2]])
    assert hull.dtype == float and hull.shape == (3, 2)


def test_heart_mirror_of_benitez_5_1():
    mirror = bz.affine_map(HEART, [[-1, 0], [0, 1]])
    assert as_list(mirror) == [[0, 0], [R(-3, 2), R(3, 2)], [0, R(7, 4)], [0, 1]]
    # Problema 3: hearts translated so that their lowest point is (1.25, 0.5) and (2.5, 1)
    for offset in ([F(5, 4), F(1, 2)], [F(5, 2), 1]):
        moved = bz.affine_map(HEART, [[1, 0], [0, 1]], offset)
        assert as_list(moved[0]) == [R(offset[0]), R(offset[1])]


def test_affine_invariance_of_bensid_2_7_5():
    A = [[2, -1], [F(1, 2), 3]]
    v = [5, -7]
    for t in (F(0), F(1, 3), F(5, 4)):
        image_of_point = bz.affine_map([list(bz.de_casteljau(EX22, t))], A, v)[0]
        point_of_image = bz.de_casteljau(bz.affine_map(EX22, A, v), t)
        assert as_list(image_of_point) == as_list(point_of_image)


def test_cubic_circle_of_benitez_5_3():
    lam = bz.cubic_circle_lambda()
    assert sympy.simplify(lam - R(4, 3) * (sympy.sqrt(2) - 1)) == 0
    assert round(float(lam), 5) == 0.55228
    P = bz.quarter_circle_cubic()
    assert as_list(P) == [[1, 0], [1, lam], [lam, 1], [0, 1]]
    mid = bz.de_casteljau(P, F(1, 2))
    assert all(
        sympy.simplify(c - sympy.sqrt(2) / 2) == 0 for c in mid
    )  # r(1/2) = (sqrt2/2, sqrt2/2)
    assert all(sympy.simplify(c - (4 + 3 * lam) / 8) == 0 for c in mid)
    # quadrants 2, 3, 4 are the images under S1, S2, S3
    for quadrant, S in ((2, [[-1, 0], [0, 1]]), (3, [[-1, 0], [0, -1]]), (4, [[1, 0], [0, -1]])):
        Q = bz.quarter_circle_cubic(quadrant=quadrant)
        assert as_list(Q) == as_list(bz.affine_map(P, S))
    # radius and centre (homothety then translation)
    Q = bz.quarter_circle_cubic(radius=3, center=(1, -2))
    assert as_list(Q) == [[4, -2], [4, 3 * lam - 2], [3 * lam + 1, 1], [1, 1]]
    Qf = bz.quarter_circle_cubic(radius=2.0)
    assert Qf.dtype == float and np.allclose(Qf, 2 * P.astype(float))


def test_ellipse_by_an_affine_map_of_benitez_5_3():
    a, b = 3, 2
    E = bz.affine_map(bz.quarter_circle_cubic(), [[a, 0], [0, b]])
    ts = np.linspace(0, 1, 101)
    X = bz.evaluate(E, ts)
    err = np.abs((X[:, 0] / a) ** 2 + (X[:, 1] / b) ** 2 - 1)
    assert err.max() < 6e-4 and err.max() > 5e-4  # the circle's error, mapped


def test_evaluate_accuracy_up_to_degree_20():
    rng = np.random.default_rng(7)
    for n in (0, 1, 7, 20):
        P = [[F(int(v), 9) for v in row] for row in rng.integers(-90, 90, size=(n + 1, 2))]
        ts = [F(k, 32) for k in range(0, 33)]
        exact = np.array([[float(v) for v in bz.de_casteljau(P, t)] for t in ts])
        got = bz.evaluate(P, [float(t) for t in ts])
        assert np.max(np.abs(got - exact)) <= 1e-12 * scale_of(P)


def test_evaluate_chunks_and_shapes():
    P = [[0.0, 1.0, 2.0], [1.0, 0.0, 1.0], [3.0, 2.0, 0.0]]
    ts = np.linspace(-0.5, 1.5, 40001)  # more than one chunk
    got = bz.evaluate(P, ts)
    assert got.shape == (40001, 3)
    s = 1 - ts
    ref = np.outer(s**2, P[0]) + np.outer(2 * s * ts, P[1]) + np.outer(ts**2, P[2])
    assert np.allclose(got, ref, rtol=1e-13, atol=1e-13)
    assert bz.evaluate([1, 2, 4], [0.5]).shape == (1,)
    assert bz.evaluate([[1, 2]], [0.1, 0.9]).tolist() == [[1.0, 2.0], [1.0, 2.0]]


def test_evaluate_high_degree_fallback():
    n = 600
    P = np.linspace(0.0, 1.0, n + 1)  # the explicit points i/n: the curve is x = t
    ts = np.array([0.0, 0.25, 0.5, 1.0])
    assert np.allclose(bz.evaluate(P, ts), ts, atol=1e-12)


def test_symbolic_points_give_the_symbolic_curve():
    a = sympy.Symbol("a")
    got = bz.de_casteljau([[0, 0], [a, 1], [1, 0]], T)
    assert sympy.expand(got[0] - (2 * a * T * (1 - T) + T**2)) == 0
    assert sympy.expand(got[1] - 2 * T * (1 - T)) == 0


# -------------------------------------------------------------------------------------------------
# (b) invariants on random curves
# -------------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_points(), exact_t)
def test_de_casteljau_equals_bernstein_sum_exact(P, t):
    expected = ref_point(P, t)
    assert as_list(bz.de_casteljau(P, t)) == expected
    assert as_list(bz.bernstein_sum(P, t)) == expected


@SETTINGS
@given(exact_points(), float_t)
def test_exact_and_float_paths_agree(P, t):
    exact = bz.de_casteljau(P, sympy.Rational(repr(t)))
    approx = bz.de_casteljau(np.array(P, dtype=float), t)
    assert approx.dtype == float
    bound = 1e-12 * scale_of(P) * (1 + 2 * abs(t)) ** len(P)
    assert np.allclose(np.array(exact, dtype=float), approx, rtol=0, atol=bound)


@SETTINGS
@given(float_points(), st.lists(float_t, min_size=1, max_size=12))
def test_evaluate_agrees_with_de_casteljau(P, ts):
    got = bz.evaluate(P, ts)
    ref = np.array([bz.de_casteljau(P, t) for t in ts])
    bound = 1e-12 * scale_of(P) * (1 + 2 * max(abs(t) for t in ts)) ** len(P)
    assert got.shape == ref.shape
    assert np.allclose(got, ref, rtol=0, atol=bound)


@SETTINGS
@given(exact_points(min_size=2), unit_t)
def test_endpoint_interpolation_and_reversal(P, t):
    assert as_list(bz.de_casteljau(P, 0)) == as_list(bz.de_casteljau_levels(P, 0)[0][0])
    assert as_list(bz.de_casteljau(P, 1)) == as_list(bz.de_casteljau_levels(P, 0)[0][-1])
    assert as_list(bz.de_casteljau(P, t)) == as_list(
        bz.de_casteljau(P[::-1], 1 - t)
    )  # Bensid §2.7.3


@SETTINGS
@given(float_points(min_size=2), float_unit)
def test_endpoint_interpolation_and_reversal_float(P, t):
    A = np.array(P, dtype=float)
    assert np.array_equal(bz.de_casteljau(P, 0.0), A[0]) and np.array_equal(
        bz.de_casteljau(P, 1.0), A[-1]
    )
    assert np.array_equal(bz.evaluate(P, [0.0, 1.0]), np.stack([A[0], A[-1]]))
    assert np.allclose(
        bz.de_casteljau(P, t), bz.de_casteljau(P[::-1], 1 - t), atol=1e-12 * scale_of(P)
    )


@SETTINGS
@given(float_points(), st.lists(float_unit, min_size=1, max_size=8))
def test_vectorized_bernstein_sum_agrees_with_evaluate(P, ts):
    assert np.allclose(
        bz.bernstein_sum(P, np.array(ts)), bz.evaluate(P, ts), atol=1e-12 * scale_of(P)
    )


@SETTINGS
@given(exact_points(dim=2), unit_t)
def test_curve_point_in_convex_hull_exact(P, t):
    assert bz.in_convex_hull(list(bz.de_casteljau(P, t)), P)


@SETTINGS
@given(float_points(dim=2), float_unit)
def test_curve_point_in_convex_hull_float(P, t):
    assert bz.in_convex_hull(list(bz.de_casteljau(P, t)), P)


@SETTINGS
@given(exact_points(min_size=2), exact_t, unit_t)
def test_subdivision_halves_reproduce_the_curve(P, tau, s):
    left, right = bz.subdivide(P, tau)
    assert as_list(bz.de_casteljau(left, s)) == ref_point(P, tau * s)
    assert as_list(bz.de_casteljau(right, s)) == ref_point(P, tau + (1 - tau) * s)


@SETTINGS
@given(float_points(min_size=2), st.floats(0.05, 0.95), float_unit)
def test_subdivision_halves_reproduce_the_curve_float(P, tau, s):
    left, right = bz.subdivide(P, tau)
    tol = 1e-11 * scale_of(P)
    assert np.allclose(bz.de_casteljau(left, s), bz.de_casteljau(P, tau * s), atol=tol)
    assert np.allclose(
        bz.de_casteljau(right, s), bz.de_casteljau(P, tau + (1 - tau) * s), atol=tol
    )


@SETTINGS
@given(exact_points(), exact_t, st.integers(0, 3))
def test_elevation_leaves_the_curve_unchanged(P, t, times):
    E = bz.elevate(P, times)
    assert len(E) == len(P) + times
    assert as_list(bz.de_casteljau(E, t)) == ref_point(P, t)


@SETTINGS
@given(float_points(), float_unit, st.integers(1, 3))
def test_elevation_leaves_the_curve_unchanged_float(P, t, times):
    E = bz.elevate(P, times)
    assert np.allclose(bz.de_casteljau(E, t), bz.de_casteljau(P, t), atol=1e-11 * scale_of(P))


@SETTINGS
@given(exact_points(), exact_t, st.integers(0, 6))
def test_derivative_methods_agree_exact(P, t, r):
    values = [
        as_list(bz.derivative(P, t, r, method=m))
        for m in ("differences-first", "casteljau-first", "hodograph")
    ]
    assert values[0] == values[1] == values[2]
    symbolic = ref_point(P, T)
    if isinstance(symbolic, list):
        assert values[0] == [sympy.diff(c, T, r).subs(T, t) for c in symbolic]
    else:
        assert values[0] == sympy.diff(symbolic, T, r).subs(T, t)


@SETTINGS
@given(float_points(), float_unit, st.integers(0, 4))
def test_derivative_methods_agree_float(P, t, r):
    a, b, c = (
        bz.derivative(P, t, r, method=m)
        for m in ("differences-first", "casteljau-first", "hodograph")
    )
    tol = 1e-10 * scale_of(P) * 8**r
    assert np.allclose(a, b, atol=tol) and np.allclose(a, c, atol=tol)


@SETTINGS
@given(exact_points(min_size=2), exact_t)
def test_casteljau_tangent_is_the_derivative(P, t):
    p, q, d = bz.casteljau_tangent(P, t)
    assert as_list(d) == as_list(bz.derivative(P, t))


@FEW
@given(exact_points(min_size=3, max_size=5, dim=2))
def test_endpoint_curvature_equals_curvature(P):
    assume(P[1] != P[0] and P[-1] != P[-2])
    assert bz.endpoint_curvature(P) == bz.curvature(P, 0)
    assert bz.endpoint_curvature(P, end=1) == bz.curvature(P, 1)


@FEW
@given(
    exact_points(min_size=2, max_size=5, dim=2),
    st.fractions(F(1, 10), F(9, 10), max_denominator=10),
)
def test_subdivided_pieces_join_with_full_continuity(P, tau):
    left, right = bz.subdivide(P, tau)
    c = bz.continuity(left, right, (0, tau), (tau, 1))
    assert c.C == len(P) - 1


@FEW
@given(exact_points())
def test_integral_then_hodograph_is_identity(P):
    assert as_list(bz.hodograph(bz.integrate(P))) == P


# -------------------------------------------------------------------------------------------------
# (c) bad input: one test per rule
# -------------------------------------------------------------------------------------------------


def test_empty_points():
    with pytest.raises(
        ValueError, match=r"points must contain at least 1 point\(s\); got an empty sequence"
    ):
        bz.de_casteljau([], F(1, 2))


def test_ragged_points():
    with pytest.raises(
        ValueError,
        match=r"points must all have the same dimension; point 0 has dimension 2 but point 1 "
        r"has dimension 3",
    ):
        bz.evaluate([[0, 0], [1, 2, 3]], [0.5])


def test_mixed_dimension_number_and_point():
    with pytest.raises(ValueError, match=r"point 1 is the number 3"):
        bz.subdivide([[0, 0], 3], F(1, 2))


def test_non_numeric_entries():
    with pytest.raises(
        TypeError, match=r"points must contain numbers; got 'x' \(str\) at index \(1, 0\)"
    ):
        bz.de_casteljau([[0, 0], ["x", 1]], F(1, 2))
    with pytest.raises(TypeError, match=r"points must contain real numbers, not booleans"):
        bz.elevate([True, False])


def test_nan_and_infinity():
    with pytest.raises(ValueError, match=r"points must be finite numbers; got nan"):
        bz.de_casteljau([[0, 0], [float("nan"), 1]], 0.5)
    with pytest.raises(ValueError, match=r"ts must be finite; got inf at index 1"):
        bz.evaluate([[0, 0], [1, 1]], [0.0, np.inf])
    with pytest.raises(ValueError, match=r"t must be finite numbers; got inf"):
        bz.derivative([[0, 0], [1, 1]], float("inf"))


def test_parameter_not_a_number():
    with pytest.raises(TypeError, match=r"t must be a real number; got '1/2' \(str\)"):
        bz.de_casteljau(EX22, "1/2")
    with pytest.raises(TypeError, match=r"ts must be real numbers; got an array of dtype <U"):
        bz.evaluate(EX22, ["a", "b"])


def test_tau_not_a_number():
    with pytest.raises(TypeError, match=r"tau must be a real number; got 'half' \(str\)"):
        bz.subdivide(EX22, "half")
    with pytest.raises(TypeError, match=r"tau must be a real number; got \[0.5\]"):
        bz.subdivide_repeatedly(EX22, 2, [0.5])


def test_negative_or_non_integer_counts():
    with pytest.raises(ValueError, match=r"times must be an integer >= 0; got -1"):
        bz.elevate(EX22, -1)
    with pytest.raises(
        TypeError, match=r"times must be an integer; got the float 2.0 \(write 2\)"
    ):
        bz.elevate(EX22, 2.0)
    with pytest.raises(ValueError, match=r"depth must be an integer >= 0; got -2"):
        bz.subdivide_repeatedly(EX22, -2)
    with pytest.raises(TypeError, match=r"r must be an integer; got 1.5"):
        bz.derivative(EX22, F(1, 2), 1.5)
    with pytest.raises(ValueError, match=r"r must be an integer >= 0; got -1"):
        bz.derivative_points(EX22, -1)
    with pytest.raises(ValueError, match=r"max_order must be an integer >= 0; got -1"):
        bz.continuity(EX22, EX22, max_order=-1)


def test_forward_differences_order_above_degree():
    with pytest.raises(ValueError, match=r"r must be at most the degree n = 3 .* got r=4"):
        bz.forward_differences(EX22, 4)


def test_unknown_derivative_method():
    with pytest.raises(
        ValueError,
        match=r"method must be one of differences-first, casteljau-first, hodograph; got "
        r"'blossom'",
    ):
        bz.derivative(EX22, F(1, 2), method="blossom")
    with pytest.raises(TypeError, match=r"method must be a string"):
        bz.derivative(EX22, F(1, 2), method=2)


def test_interval_t0_not_below_t1():
    with pytest.raises(
        ValueError, match=r"t0 must be smaller than t1 \(a non-empty interval\); got t0=2, t1=1"
    ):
        bz.evaluate_on_interval(EX22, F(3, 2), 2, 1)
    with pytest.raises(ValueError, match=r"t0 must be smaller than t1 .* got t0=1, t1=1"):
        bz.evaluate_on_interval(EX22, 1, 1, 1)
    with pytest.raises(
        ValueError, match=r"left_interval\[0\] must be smaller than left_interval\[1\]"
    ):
        bz.continuity(EX22, EX22, left_interval=(1, 0))
    with pytest.raises(
        TypeError, match=r"right_interval must be a pair \(a, b\) of numbers; got 3"
    ):
        bz.continuity(EX22, EX22, right_interval=3)


def test_difference_bound_with_different_degrees():
    with pytest.raises(
        ValueError,
        match=r"P has degree 3 and Q has degree 2 \(raise the degree of Q with elevate\(Q, 1\) "
        r"first\)",
    ):
        bz.difference_bound(EX22, [[0, 0], [1, 1], [2, 0]])
    with pytest.raises(ValueError, match=r"P and Q must have points of the same dimension"):
        bz.difference_curve([[0, 0], [1, 1]], [[0, 0, 0], [1, 1, 1]])


def test_endpoint_curvature_degenerate_leg():
    with pytest.raises(ValueError, match=r"needs a = \|P1 - P0\| > 0 .* got P0 = P1 = \(1, 2\)"):
        bz.endpoint_curvature([[1, 2], [1, 2], [3, 4]])
    with pytest.raises(ValueError, match=r"got P0 = P1 = \(3, 4\)"):
        bz.endpoint_curvature([[1, 2], [3, 4], [3, 4]], end=1)


def test_endpoint_curvature_degree_below_two():
    with pytest.raises(
        ValueError,
        match=r"endpoint_curvature needs degree n >= 2 \(at least 3 control points\); got 2 "
        r"point\(s\)",
    ):
        bz.endpoint_curvature([[0, 0], [1, 1]])


def test_endpoint_curvature_bad_end_and_dimension():
    with pytest.raises(
        ValueError, match=r"end must be 0 \(start, t = 0\) or 1 \(end, t = 1\); got 2"
    ):
        bz.endpoint_curvature(EX22, end=2)
    with pytest.raises(
        ValueError,
        match=r"endpoint_curvature needs 2-D or 3-D control points; got points of dimension 1",
    ):
        bz.endpoint_curvature([0, 1, 3])


def test_curvature_where_the_derivative_vanishes():
    with pytest.raises(
        ValueError,
        match=r"curvature is undefined where the first derivative vanishes; P'\(t\) = 0 at t=0",
    ):
        bz.curvature([[0, 0], [0, 0], [1, 1]], 0)
    with pytest.raises(
        ValueError, match=r"signed_curvature needs 2-D control points; got points of dimension 3"
    ):
        bz.signed_curvature([[0, 0, 0], [1, 0, 0], [1, 1, 0]], F(1, 2))


def test_casteljau_tangent_of_a_single_point():
    with pytest.raises(
        ValueError,
        match=r"casteljau_tangent needs at least 2 control points \(degree n >= 1\); got 1",
    ):
        bz.casteljau_tangent([[1, 1]], F(1, 2))


def test_piecewise_bad_breakpoints():
    pieces, _ = EX24
    with pytest.raises(
        ValueError,
        match=r"breakpoints must have one more entry than pieces: expected 4 for 3 pieces, got 3",
    ):
        bz.PiecewiseBezier(pieces, [-5, -1, 5])
    with pytest.raises(
        ValueError,
        match=r"breakpoints must be strictly increasing; breakpoint 2 \(=-1\) is not larger "
        r"than breakpoint 1 \(=-1\)",
    ):
        bz.PiecewiseBezier(pieces, [-5, -1, -1, 5])
    with pytest.raises(TypeError, match=r"breakpoints\[1\] must be a real number; got 'a'"):
        bz.PiecewiseBezier(pieces, [-5, "a", 2, 5])
    with pytest.raises(ValueError, match=r"pieces must contain at least one piece"):
        bz.PiecewiseBezier([], [0])
    with pytest.raises(ValueError, match=r"pieces must all have points of the same dimension"):
        bz.PiecewiseBezier([[[0, 0], [1, 1]], [[1, 1, 1], [2, 2, 2]]], [0, 1, 2])


def test_piecewise_parameter_outside_domain():
    curve = bz.PiecewiseBezier(*EX24)
    with pytest.raises(
        ValueError, match=r"t=6 is outside the curve's domain \[t_0, t_r\] = \[-5, 5\]"
    ):
        curve.point(6)
    with pytest.raises(ValueError, match=r"ts\[1\]=-6.0 is outside the curve's domain"):
        curve.evaluate([0.0, -6.0])


def test_convex_hull_needs_planar_points():
    with pytest.raises(
        ValueError, match=r"points must be 2-D points for a planar convex hull; got dimension 3"
    ):
        bz.convex_hull([[0, 0, 0], [1, 1, 1]])
    with pytest.raises(TypeError, match=r"convex hull; got the symbolic value a"):
        bz.convex_hull([[sympy.Symbol("a"), 0], [1, 1]])


def test_affine_map_shapes():
    with pytest.raises(
        ValueError, match=r"matrix must be 2 x 2 for points of dimension 2; got shape \(3, 3\)"
    ):
        bz.affine_map(EX22, [[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(
        ValueError, match=r"offset must have 2 coordinates for points of dimension 2; got 3"
    ):
        bz.affine_map(EX22, [[1, 0], [0, 1]], [1, 2, 3])


def test_quarter_circle_bad_input():
    with pytest.raises(ValueError, match=r"radius must be positive; got -1"):
        bz.quarter_circle_cubic(radius=-1)
    with pytest.raises(ValueError, match=r"quadrant must be 1, 2, 3 or 4; got 5"):
        bz.quarter_circle_cubic(quadrant=5)
    with pytest.raises(ValueError, match=r"center must have 2 coordinates; got 3"):
        bz.quarter_circle_cubic(center=(0, 0, 0))


def test_explicit_points_needs_two_values():
    with pytest.raises(ValueError, match=r"ys must contain at least 2 points; got 1"):
        bz.explicit_points([3])
    with pytest.raises(
        ValueError, match=r"coefficients must be a flat sequence of numbers; got rows"
    ):
        bz.explicit_area([[0, 1], [1, 2]])
