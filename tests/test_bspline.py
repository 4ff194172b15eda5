"""B-spline basis functions and curves (course_lib.bspline) against Bensid chapters 4 and 5,
exact identities, scipy.interpolate.BSpline, and the validation rules."""

from fractions import Fraction
from math import comb

import numpy as np
import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from property_support import examples
from scipy.interpolate import BSpline

from course_lib import Q
from course_lib import bspline as bs

T = sympy.Symbol("t")
R = sympy.Rational
U41 = [1, 2, 4, 5, 7, 9, 11]  # Bensid exemple 4.1 and 5.1
P51 = [[-4, -1], [-2, 1], [1, 3], [3, 1]]  # Bensid exemple 5.1
SETTINGS = settings(
    max_examples=examples(25), deadline=None, suppress_health_check=[HealthCheck.too_slow]
)


# ----------------------------------------------------------------------------------------------
# helpers and strategies
# ----------------------------------------------------------------------------------------------


def bernstein_sum(points, u):
    """Own Bézier evaluation: sum of b_i C(n, i) u^i (1 - u)^(n - i)."""
    n = len(points) - 1
    return sum(
        (
            comb(n, i) * u**i * (1 - u) ** (n - i) * np.asarray(points[i], dtype=object)
            for i in range(n + 1)
        ),
        np.zeros(np.shape(points[0]), dtype=object) * 0,
    )


def direct_sum(points, knots, degree, t):
    """B(t) as the plain Cox-de Boor sum of b_i N_{i,d}(t)."""
    N = bs.basis_all(degree, knots, t)
    P = np.asarray(points, dtype=object)
    return sum((N[i] * P[i] for i in range(len(P))), P[0] * 0)


@st.composite
def knot_vectors(draw, exact=True, min_degree=0, max_degree=3, clamped=None, max_extra=4):
    """(knots, degree, n_points): non-decreasing, multiplicities <= d + 1, non-empty domain."""
    d = draw(st.integers(min_degree, max_degree))
    n_points = draw(st.integers(d + 1, d + 1 + max_extra))
    count = n_points + d + 1
    if clamped is None:
        clamped = draw(st.booleans())
    gaps = draw(st.lists(st.integers(0, 3), min_size=count - 1, max_size=count - 1))
    if clamped:
        for k in list(range(d)) + list(range(count - 1 - d, count - 1)):
            gaps[k] = 0
    run = 0
    for k, g in enumerate(gaps):
        if g == 0:
            if run == d:
                gaps[k] = 1
                run = 0
            else:
                run += 1
        else:
            run = 0
    if sum(gaps[d : count - 1 - d]) == 0:
        gaps[d] = 1
    start = draw(st.integers(-3, 3))
    values = [start]
    for g in gaps:
        values.append(values[-1] + g)
    if exact:
        q = draw(st.sampled_from([1, 2, 3]))
        knots = [Fraction(v, q) for v in values]
    else:
        scale = draw(st.sampled_from([0.5, 1.0, 0.3, 1.7]))
        knots = [v * scale for v in values]
    return knots, d, n_points


@st.composite
def curves(draw, exact=True, dim=None, **kw):
    knots, d, n_points = draw(knot_vectors(exact=exact, **kw))
    if dim is None:
        dim = draw(st.integers(1, 3))
    if exact:
        coord = st.integers(-6, 6)
    else:
        coord = st.floats(-6, 6, allow_nan=False, allow_infinity=False)
    pts = draw(
        st.lists(st.lists(coord, min_size=dim, max_size=dim), min_size=n_points, max_size=n_points)
    )
    return pts, knots, d


def grid(knots, degree, k=12, exact=True):
    """Parameters of the domain: k + 1 equally spaced values (exact) and every knot of the
    domain."""
    m = len(knots) - 1
    a, b = knots[degree], knots[m - degree]
    if exact:
        ts = {Fraction(a) + (Fraction(b) - Fraction(a)) * Fraction(j, k) for j in range(k + 1)}
        ts |= {Fraction(v) for v in knots[degree : m - degree + 1]}
        return sorted(ts)
    return sorted(set(np.linspace(a, b, k + 1).tolist()) | set(knots[degree : m - degree + 1]))


# ----------------------------------------------------------------------------------------------
# (a) Bensid exemple 4.1: every basis function of degrees 0, 1 and 2
# ----------------------------------------------------------------------------------------------

TEXT_41 = {
    0: {i: [((U41[i], U41[i + 1]), sympy.Integer(1))] for i in range(6)},
    1: {
        0: [((1, 2), T - 1), ((2, 4), (4 - T) / 2)],
        1: [((2, 4), (T - 2) / 2), ((4, 5), 5 - T)],
        2: [((4, 5), T - 4), ((5, 7), (7 - T) / 2)],
        3: [((5, 7), (T - 5) / 2), ((7, 9), (9 - T) / 2)],
        4: [((7, 9), (T - 7) / 2), ((9, 11), (11 - T) / 2)],
    },
    2: {
        0: [
            ((1, 2), (T - 1) ** 2 / 3),
            ((2, 4), (4 - T) * (T - 1) / 6 + (T - 2) * (5 - T) / 6),
            ((4, 5), (5 - T) ** 2 / 3),
        ],
        1: [
            ((2, 4), (T - 2) ** 2 / 6),
            ((4, 5), (5 - T) * (T - 2) / 3 + (T - 4) * (7 - T) / 3),
            ((5, 7), (7 - T) ** 2 / 6),
        ],
        2: [
            ((4, 5), (T - 4) ** 2 / 3),
            ((5, 7), (7 - T) * (T - 4) / 6 + (T - 5) * (9 - T) / 8),
            ((7, 9), (9 - T) ** 2 / 8),
        ],
        3: [
            ((5, 7), (T - 5) ** 2 / 8),
            ((7, 9), (9 - T) * (T - 5) / 8 + (T - 7) * (11 - T) / 8),
            ((9, 11), (11 - T) ** 2 / 8),
        ],
    },
}


@pytest.mark.parametrize("d", [0, 1, 2])
def test_exemple_4_1_every_function_and_piece(d):
    assert len(TEXT_41[d]) == len(U41) - 1 - d  # m - d functions
    for i, text_pieces in TEXT_41[d].items():
        pieces = bs.basis_piecewise(i, d, U41)
        assert [iv for iv, _ in pieces] == [iv for iv, _ in text_pieces], (i, d)
        for (_, expr), (_, text) in zip(pieces, text_pieces):
            assert sympy.expand(expr - text) == 0, (i, d, expr, text)


@pytest.mark.parametrize("d", [0, 1, 2])
def test_exemple_4_1_pointwise_values_match_the_pieces_and_vanish_elsewhere(d):
    right_end = U41[len(U41) - 1 - d]
    for i, text_pieces in TEXT_41[d].items():
        for k in range(0, 49):  # t = 0 .. 12, beyond both ends of the knots
            t = R(k, 4)
            expected = 0
            for (a, b), text in text_pieces:
                if a <= t < b or (t == right_end and a < t == b):
                    # the text's pieces are half-open; at the right end of the domain the last
                    # span's
                    # value is taken (for d >= 1 the functions are continuous there, so nothing
                    # changes;
                    # for d = 0 it makes N_{5,0}(11) = 1 where the text's [9, 11) gives 0)
                    expected = text.subs(T, t)
            assert bs.basis(i, d, U41, t) == expected, (i, d, t)


def test_piecewise_function_agrees_with_basis_everywhere():
    for d in range(3):
        for i in range(len(U41) - 1 - d):
            f = bs.basis_piecewise_function(i, d, U41)
            for k in range(0, 49):
                t = R(k, 4)
                assert f.subs(T, t) == bs.basis(i, d, U41, t), (i, d, t)
    f = bs.basis_piecewise_function(2, 2, [0, 0, 0, 1, 1, 1])
    assert f.subs(T, 1) == 1 == bs.basis(2, 2, [0, 0, 0, 1, 1, 1], 1)


def test_basis_all_lists_the_m_minus_d_values():
    values = bs.basis_all(2, U41, R(11, 2))
    assert values.shape == (4,)
    assert values.tolist() == [bs.basis(i, 2, U41, R(11, 2)) for i in range(4)]
    assert sum(values) == 1


def test_partition_of_unity_holds_only_on_the_domain():
    # Bensid §4.3.4 claims it for every span 0 <= r <= m; on [1, 2) only N_{0,2} = (t-1)^2/3 is
    # non-zero.
    assert bs.partition_of_unity_range(U41, 2) == (4, 7)
    pieces = bs.basis_piecewise(0, 2, U41)
    assert pieces[0] == ((1, 2), sympy.expand((T - 1) ** 2 / 3))
    t = R(3, 2)
    assert [v for v in bs.basis_all(2, U41, t)] == [R(1, 12), 0, 0, 0]
    assert sum(bs.basis_all(2, U41, t)) != 1
    assert sum(bs.basis_all(2, U41, 10)) == R(1, 8)  # on [9, 11) only N_{3,2} = (11-t)^2/8
    for k in range(0, 13):
        t = 4 + R(k, 4)
        assert sum(bs.basis_all(2, U41, t)) == 1
    # symbolically on each span of the domain
    for j in (2, 3):
        total = sum(
            dict(bs.basis_piecewise(i, 2, U41)).get((U41[j], U41[j + 1]), 0) for i in range(4)
        )
        assert sympy.expand(total - 1) == 0


def test_recursion_holds_for_degree_one():
    # Bensid définition 4.1 says "pour d > 1"; the degree-1 functions of exemple 4.1 need d = 1.
    for i in range(5):
        for k in range(4, 45):
            t = R(k, 4)
            n0, n1 = bs.basis(i, 0, U41, t), bs.basis(i + 1, 0, U41, t)
            a, b, c = U41[i], U41[i + 1], U41[i + 2]
            assert bs.basis(i, 1, U41, t) == (t - a) / (b - a) * n0 + (c - t) / (c - b) * n1


# ----------------------------------------------------------------------------------------------
# derivatives of basis functions (lemme 4.1) and continuity (§4.3.5)
# ----------------------------------------------------------------------------------------------


def test_basis_derivative_is_the_derivative_of_the_pieces():
    knots = [0, 0, 0, 1, 2, 2, 3, 5, 5, 5]
    for d in range(0, 4):
        for i in range(len(knots) - 1 - d):
            for (a, b), expr in bs.basis_piecewise(i, d, knots):
                for order in range(0, d + 2):
                    for u in (R(1, 3), R(1, 2), R(4, 5)):
                        t = a + (b - a) * u
                        expected = sympy.diff(expr, T, order).subs(T, t)
                        assert bs.basis_derivative(i, d, knots, t, order) == expected, (
                            i,
                            d,
                            order,
                            t,
                        )


def test_continuity_at_a_knot_is_degree_minus_multiplicity():
    knots = [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4]
    d = 3
    for knot in (1, 2, 3):
        p = bs.multiplicity(knots, knot)
        c = bs.continuity_at(knots, d, knot)
        assert c == d - p
        jumps = []
        for i in range(len(knots) - 1 - d):
            pieces = dict(bs.basis_piecewise(i, d, knots))
            left = next((e for (a, b), e in pieces.items() if b == knot), sympy.Integer(0))
            right = next((e for (a, b), e in pieces.items() if a == knot), sympy.Integer(0))
            for k in range(0, c + 1):
                assert sympy.diff(left - right, T, k).subs(T, knot) == 0, (i, knot, k)
            jumps.append(sympy.diff(left - right, T, c + 1).subs(T, knot))
        assert any(j != 0 for j in jumps), knot  # C^(d-p) exactly, not more
    assert bs.continuity_at(knots, d, R(1, 2)) == float("inf")


# ----------------------------------------------------------------------------------------------
# Bensid exemple 5.1, 5.2, 5.3, 5.4
# ----------------------------------------------------------------------------------------------


def exemple_5_1_formula(t):
    b0, b1, b2, b3 = (np.array(p, dtype=object) for p in P51)
    if t < 5:
        return (
            b0 * (5 - t) ** 2 / 3
            + b1 * ((5 - t) * (t - 2) / 3 + (t - 4) * (7 - t) / 3)
            + b2 * (t - 4) ** 2 / 3
        )
    return (
        b1 * (7 - t) ** 2 / 6
        + b2 * ((7 - t) * (t - 4) / 6 + (t - 5) * (9 - t) / 8)
        + b3 * (t - 5) ** 2 / 8
    )


def test_exemple_5_1_de_boor_equals_the_piecewise_formula():
    for k in range(0, 13):
        t = 4 + R(k, 4)
        assert bs.de_boor(P51, U41, 2, t).tolist() == exemple_5_1_formula(t).tolist(), t
    assert bs.domain(U41, 2) == (4, 7)


def test_exemple_5_1_printed_first_piece_is_a_misprint():
    # The text prints (5 - t^2)/3 for the weight of b_0 on [4, 5); (5 - t)^2/3 is meant.
    t = R(9, 2)
    b0, b1, b2 = (np.array(p, dtype=object) for p in P51[:3])
    printed = (
        b0 * (5 - t**2) / 3
        + b1 * ((5 - t) * (t - 2) / 3 + (t - 4) * (7 - t) / 3)
        + b2 * (t - 4) ** 2 / 3
    )
    assert printed.tolist() != bs.de_boor(P51, U41, 2, t).tolist()
    assert bs.basis(0, 2, U41, t) == (5 - t) ** 2 / 3 != (5 - t**2) / 3


def test_exemple_5_2_bernstein_quadratics():
    knots = [0, 0, 0, 1, 1, 1]
    expected = [(1 - T) ** 2, 2 * T * (1 - T), T**2]
    for i, e in enumerate(expected):
        ((iv, expr),) = bs.basis_piecewise(i, 2, knots)
        assert iv == (0, 1) and sympy.expand(expr - e) == 0
    # degree 0: N_{0,0} = N_{1,0} = N_{3,0} = N_{4,0} = 0, N_{2,0} = 1 on [0, 1)
    assert [bs.basis_piecewise(i, 0, knots) for i in (0, 1, 3, 4)] == [[], [], [], []]
    assert bs.basis_piecewise(2, 0, knots) == [((0, 1), 1)]
    # the text writes t in [0, 1] (closed): the right end takes the last span's value
    assert bs.basis_all(2, knots, 1).tolist() == [0, 0, 1]
    assert bs.is_clamped(knots, 2)


def test_exemple_5_3_de_boor_table_exact_values():
    tab = bs.de_boor_levels(P51, U41, 2, Q("4.25"))
    assert tab.span == 2
    assert tab.alphas[0] == {}
    assert tab.alphas[1] == {1: R(3, 4), 2: R(1, 12)}
    assert tab.alphas[2] == {2: R(1, 4)}
    assert {i: p.tolist() for i, p in tab.points[0].items()} == {
        0: [-4, -1],
        1: [-2, 1],
        2: [1, 3],
    }
    assert tab.points[1][1].tolist() == [R(-5, 2), R(1, 2)]
    assert tab.points[1][2].tolist() == [R(-7, 4), R(7, 6)]
    assert tab.points[2][2].tolist() == [R(-37, 16), R(2, 3)]
    assert tab.point.tolist() == [R(-37, 16), R(2, 3)]
    rows = [(j, i, a) for j, i, a, _ in tab.rows()]
    assert rows == [
        (0, 0, None),
        (0, 1, None),
        (0, 2, None),
        (1, 1, R(3, 4)),
        (1, 2, R(1, 12)),
        (2, 2, R(1, 4)),
    ]


def test_exemple_5_3_independent_check_and_the_texts_slip():
    t = Q("4.25")
    point = bs.de_boor(P51, U41, 2, t)
    assert point.tolist() == direct_sum(P51, U41, 2, t).tolist()
    assert point.tolist() == exemple_5_1_formula(t).tolist()
    b21 = bs.de_boor_levels(P51, U41, 2, t).points[1][2]
    # printed b_2^1 = (-1.751, 0.667): the x-coordinate is -7/4 computed with alpha = 0.083, but
    # 0.667 is not 7/6 = 1.1667 ...
    assert round(float(b21[0]), 2) == -1.75
    assert abs(float(b21[1]) - 0.667) > 0.4
    # ... and it propagates: 0.75 * 0.5 + 0.25 * 0.667 = 0.542, the printed y of b_2^2, instead of
    # 2/3.
    propagated = (1 - R(1, 4)) * R(1, 2) + R(1, 4) * Q("0.667")
    assert round(float(propagated), 3) == 0.542
    assert round(float(point[1]), 3) == 0.667 and round(float(point[0]), 3) == -2.312


def test_exemple_5_4_boehm():
    pts = [[0, 0], [6, 12], [12, 12], [16, 4]]
    knots = [0, 0, 0, 1, 3, 3, 3]
    tab = bs.knot_insertion_table(pts, knots, 2, 2)
    assert tab.s == 3 and tab.t == 2
    assert tab.alphas == {2: R(2, 3), 3: R(1, 2)}
    assert tab.new_points.tolist() == [[0, 0], [6, 12], [10, 12], [14, 8], [16, 4]]
    assert tab.new_knots.tolist() == [0, 0, 0, 1, 2, 3, 3, 3]
    newP, newU = bs.insert_knot(pts, knots, 2, 2)
    assert newP.tolist() == tab.new_points.tolist() and newU.tolist() == tab.new_knots.tolist()
    for k in range(0, 13):
        t = R(k, 4)
        assert bs.de_boor(newP, newU, 2, t).tolist() == bs.de_boor(pts, knots, 2, t).tolist()


def test_boehm_denominator_t_i_plus_d_minus_1_of_the_proof_is_wrong():
    # The proof's restatement writes alpha_i = (t - t_i)/(t_{i+d-1} - t_i); with it exemple 5.4
    # changes.
    pts = np.array([[0, 0], [6, 12], [12, 12], [16, 4]], dtype=object)
    knots = [0, 0, 0, 1, 3, 3, 3]
    d, th = 2, 2  # t = 2 lies in the span s = 3
    wrong = [pts[0], pts[1]]
    for i in (2, 3):
        a = R(th - knots[i], knots[i + d - 1] - knots[i])
        wrong.append((1 - a) * pts[i - 1] + a * pts[i])
    wrong.append(pts[3])
    newU = [0, 0, 0, 1, 2, 3, 3, 3]
    t = R(5, 2)
    assert bs.de_boor(wrong, newU, 2, t).tolist() != bs.de_boor(pts, knots, 2, t).tolist()
    # the text's alpha_3 = (2 - t_3)/(t_4 - t_3) uses t_4 where the formula has t_5; here t_4 = t_5
    # = 3.
    assert knots[4] == knots[5]


# ----------------------------------------------------------------------------------------------
# spans, domain, helpers
# ----------------------------------------------------------------------------------------------


def test_find_span_inside_and_at_the_ends():
    assert [bs.find_span(U41, 2, t) for t in (4, R(9, 2), 5, 6, 7)] == [2, 2, 3, 3, 3]
    clamped = [0, 0, 0, 1, 2, 2, 3, 3, 3]
    assert [bs.find_span(clamped, 2, t) for t in (0, 1, 2, R(5, 2), 3)] == [2, 3, 5, 5, 5]
    # last non-empty span when the domain ends inside a run of repeated knots
    assert bs.find_span([0, 0, 1, 1, 2], 1, 1) == 1
    assert bs.find_span([0.0, 1.0, 2.0, 3.0, 4.0, 5.0], 2, 3.0) == 2


def test_knot_vector_helpers():
    assert bs.clamped_knots(5, 2).tolist() == [0, 0, 0, R(1, 3), R(2, 3), 1, 1, 1]
    assert bs.clamped_knots(5, 2, interior=[1, 5], start=0, end=6).tolist() == [
        0,
        0,
        0,
        1,
        5,
        6,
        6,
        6,
    ]
    assert bs.clamped_knots(4, 3).tolist() == [0] * 4 + [1] * 4
    f = bs.clamped_knots(4, 1, start=0.0, end=3.0)
    assert f.dtype == float and f.tolist() == [0.0, 0.0, 1.0, 2.0, 3.0, 3.0]
    assert bs.uniform_knots(3, 1, start=R(1, 2), step=R(1, 2)).tolist() == [
        R(1, 2),
        1,
        R(3, 2),
        2,
        R(5, 2),
    ]
    assert bs.multiplicity([0, 0, 0, 1, 3, 3, 3], 0) == 3
    assert bs.is_clamped(bs.clamped_knots(6, 3), 3) and not bs.is_clamped(
        bs.uniform_knots(6, 3), 3
    )
    assert bs.domain(bs.uniform_knots(4, 2), 2) == (2, 4)
    assert bs.validate_knots([0, 1.5, 2]).dtype == float


def test_right_end_convention_gives_the_last_control_point():
    pts = [[0, 0], [1, 2], [3, 3], [4, 0]]
    knots = bs.clamped_knots(4, 2)
    assert bs.de_boor(pts, knots, 2, 1).tolist() == [4, 0]
    assert bs.de_boor(pts, knots, 2, 0).tolist() == [0, 0]
    assert np.allclose(bs.evaluate(pts, knots, 2, [0.0, 1.0]), [[0, 0], [4, 0]])


def test_right_end_value_is_the_limit_from_inside():
    # domain [0, 1/2]; t_{m-d} = 1/2 has multiplicity d = 3 but the vector is not clamped
    knots = [0, 0, 0, 0, R(1, 2), R(1, 2), R(1, 2), 1, 1]
    pts = [0, 0, 0, 1, 0]
    assert bs.de_boor(pts, knots, 3, R(1, 2)) == 1
    left = sum(
        pts[i] * dict(bs.basis_piecewise(i, 3, knots)).get((0, R(1, 2)), 0) for i in range(5)
    )
    assert left.subs(T, R(1, 2)) == 1
    assert np.isclose(bs.evaluate(pts, knots, 3, [0.5])[0], 1.0)
    # a jump at the right end: knots (0, 0, 1/2, 1/2, 1), d = 1, domain [0, 1/2]
    assert bs.de_boor([0, 1, 0], [0, 0, R(1, 2), R(1, 2), 1], 1, R(1, 2)) == 1


def test_derivative_points_of_exemple_5_1_and_order_above_degree():
    Q1, U1, d1 = bs.derivative_points(P51, U41, 2)
    assert d1 == 1 and U1.tolist() == [2, 4, 5, 7, 9]
    # b_i^(1) = d (b_{i+1} - b_i)/(t_{i+d+1} - t_{i+1})
    expected = [
        [
            2 * (P51[i + 1][c] - P51[i][c]) / sympy.Integer(U41[i + 3] - U41[i + 1])
            for c in range(2)
        ]
        for i in range(3)
    ]
    assert Q1.tolist() == expected
    for k in range(0, 13):
        t = 4 + R(k, 4)
        piece = exemple_5_1_formula_symbolic(4 if t < 5 else 5)
        for r in (1, 2):
            assert bs.derivative(P51, U41, 2, t, r).tolist() == [
                sympy.diff(e, T, r).subs(T, t) for e in piece
            ], (t, r)
    Z, UZ, dz = bs.derivative_points(P51, U41, 2, r=3)
    assert dz == 0 and UZ.tolist() == [4, 5, 7] and Z.tolist() == [[0, 0], [0, 0]]
    assert bs.derivative(P51, U41, 2, 6, r=3).tolist() == [0, 0]
    assert bs.domain(UZ, 0) == bs.domain(U41, 2)


def exemple_5_1_formula_symbolic(left):
    b0, b1, b2, b3 = (sympy.Matrix(p) for p in P51)
    if left == 4:
        e = (
            b0 * (5 - T) ** 2 / 3
            + b1 * ((5 - T) * (T - 2) / 3 + (T - 4) * (7 - T) / 3)
            + b2 * (T - 4) ** 2 / 3
        )
    else:
        e = (
            b1 * (7 - T) ** 2 / 6
            + b2 * ((7 - T) * (T - 4) / 6 + (T - 5) * (9 - T) / 8)
            + b3 * (T - 5) ** 2 / 8
        )
    return list(e)


def test_derivative_with_repeated_knots_handles_zero_denominators():
    # interior knot of multiplicity d + 1: some b_i^(1) have 0/0 coefficients
    pts = [[0, 0], [1, 2], [2, 2], [3, 0], [5, 1], [6, 3]]
    knots = [0, 0, 0, 1, 1, 1, 2, 2, 2]
    Q1, U1, d1 = bs.derivative_points(pts, knots, 2)
    assert all(all(sympy.sympify(v).is_finite for v in row) for row in Q1.tolist())
    for (a, b), cp in bs.bezier_pieces(pts, knots, 2):
        for u in (0, R(1, 3), R(1, 2)):
            t = a + (b - a) * u
            d_bez = [
                sympy.diff(e, T).subs(T, u) / (b - a)
                for e in bernstein_sum(cp.tolist(), T).tolist()
            ]
            assert bs.derivative(pts, knots, 2, t).tolist() == [
                sympy.nsimplify(v) for v in d_bez
            ], t


# ----------------------------------------------------------------------------------------------
# (b) properties, exact and float
# ----------------------------------------------------------------------------------------------


@SETTINGS
@given(knot_vectors(exact=True, max_degree=4))
def test_partition_of_unity_and_non_negativity_exact(data):
    knots, d, _ = data
    for t in grid(knots, d):
        N = bs.basis_all(d, knots, t)
        assert all(v >= 0 for v in N)
        assert sum(N) == 1


@SETTINGS
@given(knot_vectors(exact=False, max_degree=4))
def test_partition_of_unity_and_non_negativity_float(data):
    knots, d, _ = data
    for t in grid(knots, d, exact=False):
        N = bs.basis_all(d, knots, t)
        assert N.dtype == float and np.all(N >= 0)
        assert abs(N.sum() - 1) < 1e-12


@SETTINGS
@given(knot_vectors(exact=True, max_degree=3))
def test_local_support(data):
    knots, d, _ = data
    m = len(knots) - 1
    ts = [Fraction(v) for v in knots] + [Fraction(knots[0]) - 1, Fraction(knots[-1]) + 1]
    ts += [(Fraction(a) + Fraction(b)) / 2 for a, b in zip(knots, knots[1:])]
    for i in range(m - d):
        for t in ts:
            value = bs.basis(i, d, knots, t)
            inside = knots[i] <= t < knots[i + d + 1]
            if t == knots[m - d]:
                inside = knots[i] <= t <= knots[i + d + 1]  # closed at the right end of the domain
            if not inside:
                assert value == 0, (i, t)


@SETTINGS
@given(curves(exact=True))
def test_de_boor_equals_the_basis_sum_exact(data):
    pts, knots, d = data
    for t in grid(knots, d, k=6):
        assert bs.de_boor(pts, knots, d, t).tolist() == direct_sum(pts, knots, d, t).tolist()


@SETTINGS
@given(curves(exact=False))
def test_de_boor_equals_the_basis_sum_float_and_vectorized(data):
    pts, knots, d = data
    ts = grid(knots, d, k=6, exact=False)
    values = bs.evaluate(pts, knots, d, ts)
    for k, t in enumerate(ts):
        p = bs.de_boor(pts, knots, d, t)
        assert p.dtype == float
        assert np.allclose(p, direct_sum(pts, knots, d, t).astype(float), atol=1e-9)
        assert np.allclose(p, values[k], atol=1e-9)


@SETTINGS
@given(curves(exact=True))
def test_exact_and_float_paths_agree(data):
    pts, knots, d = data
    ts = grid(knots, d, k=6)
    exact = np.array([bs.de_boor(pts, knots, d, t).tolist() for t in ts], dtype=object).astype(
        float
    )
    fl = bs.evaluate(pts, [float(v) for v in knots], d, [float(t) for t in ts])
    assert np.allclose(exact, fl, atol=1e-9)
    assert np.allclose(bs.evaluate(pts, knots, d, [float(t) for t in ts]), fl, atol=1e-12)


@SETTINGS
@given(curves(exact=True), st.integers(0, 16), st.integers(1, 3))
def test_knot_insertion_leaves_the_curve_unchanged(data, k, times):
    pts, knots, d = data
    m = len(knots) - 1
    a, b = Fraction(knots[d]), Fraction(knots[m - d])
    th = a + (b - a) * Fraction(k, 16)
    p = bs.multiplicity(knots, th)
    times = min(times, d + 1 - p)
    assume(times >= 1)
    newP, newU = bs.insert_knot(pts, knots, d, th, times)
    assert len(newP) == len(pts) + times and len(newU) == len(knots) + times
    assert bs.multiplicity(newU, th) == p + times
    for t in grid(knots, d, k=10):
        assert bs.de_boor(newP, newU, d, t).tolist() == bs.de_boor(pts, knots, d, t).tolist()


@SETTINGS
@given(curves(exact=True, min_degree=1), st.integers(1, 15))
def test_inserting_d_times_puts_a_control_point_on_the_curve(data, k):
    pts, knots, d = data
    m = len(knots) - 1
    a, b = Fraction(knots[d]), Fraction(knots[m - d])
    th = a + (b - a) * Fraction(k, 16)
    p = bs.multiplicity(knots, th)
    assume(p <= d)
    s = bs.find_span(knots, d, th)
    newP, newU = bs.insert_knot(pts, knots, d, th, d - p)
    assert newP[s - p].tolist() == bs.de_boor(pts, knots, d, th).tolist()


@SETTINGS
@given(curves(exact=True))
def test_bezier_pieces_reproduce_the_curve(data):
    pts, knots, d = data
    pieces = bs.bezier_pieces(pts, knots, d)
    m = len(knots) - 1
    spans = [(knots[r], knots[r + 1]) for r in range(d, m - d) if knots[r] < knots[r + 1]]
    assert [iv for iv, _ in pieces] == spans
    for (a, b), cp in pieces:
        assert cp.shape[0] == d + 1
        for u in (Fraction(0), Fraction(1, 3), Fraction(1, 2), Fraction(1)):
            t = Fraction(a) + (Fraction(b) - Fraction(a)) * u
            if u == 1 and t != knots[m - d]:
                # at an interior right end the curve takes the next piece's value; compare limits
                left = bernstein_sum(cp.tolist(), sympy.Integer(1))
                right = bs.de_boor(pts, knots, d, t)
                if bs.multiplicity(knots, t) <= d:
                    assert left.tolist() == right.tolist()
                continue
            assert (
                bernstein_sum(cp.tolist(), sympy.Rational(u.numerator, u.denominator)).tolist()
                == bs.de_boor(pts, knots, d, t).tolist()
            )


def test_symbolic_control_points_give_the_symbolic_combination():
    a, b, c, e = sympy.symbols("a b c e")
    t = R(9, 2)
    expected = sum(v * bs.basis(i, 2, U41, t) for i, v in enumerate([a, b, c, e]))
    assert sympy.expand(bs.de_boor([a, b, c, e], U41, 2, t) - expected) == 0
    assert bs.de_boor([a, b, c, e], U41, 2, t).free_symbols == {a, b, c}


def test_bezier_pieces_match_de_casteljau():
    bezier = pytest.importorskip("course_lib.bezier")
    knots = [0, 1, 2, 3, 4, 5, 6, 7]
    pts = [[0, 0], [1, 3], [4, 4], [5, 1]]
    for (a, b), cp in bs.bezier_pieces(pts, knots, 3):
        for u in (R(0), R(1, 4), R(2, 3)):
            t = a + (b - a) * u
            assert bezier.de_casteljau(cp, u).tolist() == bs.de_boor(pts, knots, 3, t).tolist()


@SETTINGS
@given(st.integers(0, 5), st.integers(1, 3), st.data())
def test_clamped_bspline_without_interior_knots_is_the_bezier_curve(n, dim, data):
    pts = data.draw(
        st.lists(
            st.lists(st.integers(-5, 5), min_size=dim, max_size=dim),
            min_size=n + 1,
            max_size=n + 1,
        )
    )
    knots = [0] * (n + 1) + [1] * (n + 1)
    assert bs.clamped_knots(n + 1, n).tolist() == knots
    for k in range(0, 9):
        u = R(k, 8)
        assert bs.de_boor(pts, knots, n, u).tolist() == bernstein_sum(pts, u).tolist()
    ts = np.linspace(0, 1, 9)
    expected = np.array(
        [bernstein_sum(pts, R(k, 8)).tolist() for k in range(9)], dtype=object
    ).astype(float)
    assert np.allclose(bs.evaluate(pts, knots, n, ts), expected, atol=1e-12)


@SETTINGS
@given(curves(exact=True, max_degree=3), st.integers(1, 3))
def test_derivative_points_agree_with_basis_derivatives(data, r):
    pts, knots, d = data
    P = np.array(pts, dtype=object)
    for t in grid(knots, d, k=5):
        direct = sum(
            (bs.basis_derivative(i, d, knots, t, r) * P[i] for i in range(len(P))), P[0] * 0
        )
        assert bs.derivative(pts, knots, d, t, r).tolist() == direct.tolist()


# ----------------------------------------------------------------------------------------------
# (c) oracle: scipy.interpolate.BSpline
# ----------------------------------------------------------------------------------------------


def _scipy_points(knots, d, k=50):
    m = len(knots) - 1
    a, b = knots[d], knots[m - d]
    rng = np.random.default_rng(len(knots) * 7 + d)
    ts = np.concatenate([[a, b], rng.uniform(a, b, k)])
    return ts


@settings(max_examples=examples(40), deadline=None)
@given(curves(exact=False, max_degree=5, max_extra=8))
def test_evaluate_matches_scipy(data):
    pts, knots, d = data
    ts = _scipy_points(knots, d)
    m = len(knots) - 1
    b = knots[m - d]
    if knots[m - d - 1] == b < knots[m]:
        # t_{m-d} repeated but not clamped: at x = t_{m-d} scipy evaluates on the empty span
        # [t_{m-d-1}, t_{m-d}] (and takes a right-hand value where the curve jumps); this library
        # takes the limit from inside the domain (see
        # test_right_end_value_is_the_limit_from_inside)
        ts = ts[ts != b]
    spline = BSpline(np.array(knots), np.array(pts), d, extrapolate=False)
    assert np.allclose(bs.evaluate(pts, knots, d, ts), spline(ts), atol=1e-9)


@settings(max_examples=examples(40), deadline=None)
@given(curves(exact=False, min_degree=1, max_degree=5, max_extra=8), st.sampled_from([1, 2]))
def test_derivatives_match_scipy(data, r):
    pts, knots, d = data
    assume(r <= d)
    m = len(knots) - 1
    a, b = knots[d], knots[m - d]
    # random parameters and every knot of [t_d, t_{m-d}): both libraries take right-hand values at
    # knots
    # (at t_{m-d} this library takes the left-hand value, so it is left out)
    ts = _scipy_points(knots, d)[2:]
    ts = np.concatenate([ts, [v for v in knots if a <= v < b]])
    try:
        ref = BSpline(np.array(knots), np.array(pts), d, extrapolate=False).derivative(r)(ts)
    except ValueError:  # scipy refuses interior knots of multiplicity d + 1
        assume(False)
    scale = 1 + np.abs(ref).max()
    assert np.allclose(bs.evaluate_derivative(pts, knots, d, ts, r), ref, atol=1e-8 * scale)
    for t, v in zip(ts[-5:], ref[-5:]):
        assert np.allclose(bs.derivative(pts, knots, d, t, r), v, atol=1e-8 * scale)


def test_evaluate_many_parameters_across_chunks_matches_scipy():
    rng = np.random.default_rng(1)
    knots = np.sort(np.concatenate([[0, 0, 0, 0], rng.uniform(0, 1, 30), [1, 1, 1, 1]]))
    pts = rng.normal(size=(len(knots) - 4, 3))
    ts = rng.uniform(0, 1, 70_000)
    assert np.allclose(bs.evaluate(pts, knots, 3, ts), BSpline(knots, pts, 3)(ts), atol=1e-12)
    flat = bs.evaluate(pts[:, 0], knots, 3, ts[:10])
    assert flat.shape == (10,)


def test_derivative_through_scipy_with_unclamped_knots():
    knots = [0.0, 0.5, 1.0, 2.5, 3.0, 4.0, 4.5, 6.0, 7.0]
    pts = [[0, 1], [2, 3], [1, -1], [4, 0], [5, 2]]
    ts = np.linspace(2.5, 4.0, 11)
    for r in (1, 2):
        ref = BSpline(np.array(knots), np.array(pts, dtype=float), 3).derivative(r)(ts)
        assert np.allclose(bs.evaluate_derivative(pts, knots, 3, ts, r), ref, atol=1e-10)


# ----------------------------------------------------------------------------------------------
# (d) bad input: one test per rule
# ----------------------------------------------------------------------------------------------


def test_rule_knots_non_decreasing():
    with pytest.raises(
        ValueError,
        match=r"Knots must be non-decreasing; knot 3 \(=2\) is smaller than knot 2 \(=4\)\.",
    ):
        bs.validate_knots([0, 1, 4, 2])


def test_rule_knots_finite():
    with pytest.raises(ValueError, match=r"knots must be finite numbers; got nan at index 2"):
        bs.validate_knots([0.0, 1.0, float("nan"), 2.0])
    with pytest.raises(ValueError, match=r"knots must be finite numbers; got inf"):
        bs.validate_knots([0.0, 1.0, float("inf")])


def test_rule_knots_numeric():
    with pytest.raises(TypeError, match=r"knots must contain numbers; got 'a'"):
        bs.validate_knots([0, 1, "a"])
    with pytest.raises(
        TypeError,
        match=r"Knots must be numbers \(their order is needed\); knot 1 is the symbolic value x",
    ):
        bs.validate_knots([0, sympy.Symbol("x"), 2])
    with pytest.raises(TypeError, match=r"Knots must be a sequence of numbers"):
        bs.validate_knots(3)


def test_rule_at_least_two_knots():
    with pytest.raises(ValueError, match=r"Knots must contain at least 2 values; got 1\."):
        bs.validate_knots([0])


def test_rule_degree_integer_and_non_negative():
    with pytest.raises(TypeError, match=r"degree must be an integer; got the float 2\.0"):
        bs.validate_knots([0, 0, 0, 1, 1, 1], 2.0)
    with pytest.raises(ValueError, match=r"degree must be an integer >= 0; got -1\."):
        bs.validate_knots([0, 0, 0, 1, 1, 1], -1)


def test_rule_knot_count():
    with pytest.raises(
        ValueError,
        match=r"Expected 7 knots for 4 control points of degree 2 \(m = n \+ d \+ 1\), got 6\.",
    ):
        bs.validate_knots([1, 2, 4, 5, 7, 9], 2, 4)
    with pytest.raises(ValueError, match=r"Expected 7 knots for 4 control points"):
        bs.de_boor(P51, U41[:-1], 2, 5)


def test_rule_non_empty_domain():
    with pytest.raises(
        ValueError, match=r"non-empty domain t_d < t_\(m-d\); here t_2 = t_3 = 1\."
    ):
        bs.validate_knots([0, 1, 1, 1, 1, 2], 2)
    with pytest.raises(ValueError, match=r"needs at least 2\*degree \+ 2 = 6 knots"):
        bs.validate_knots([0, 1, 2, 3, 4], 2)


def test_rule_parameter_in_domain():
    with pytest.raises(
        ValueError, match=r"t=12 is outside the B-spline's domain \[t_2, t_4\] = \[4, 7\]\."
    ):
        bs.find_span(U41, 2, 12)
    with pytest.raises(ValueError, match=r"t=3 is outside the B-spline's domain"):
        bs.de_boor(P51, U41, 2, 3)
    with pytest.raises(
        ValueError,
        match=r"ts must lie in the B-spline's domain \[t_2, t_4\] = \[4, 7\]; ts\[1\] = 7\.5 "
        r"does not\.",
    ):
        bs.evaluate(P51, U41, 2, [4.5, 7.5, 8.0])
    with pytest.raises(TypeError, match=r"t must be a number to locate its knot span"):
        bs.de_boor(P51, U41, 2, sympy.Symbol("u"))


def test_rule_basis_index_and_order():
    with pytest.raises(ValueError, match=r"0 <= i <= m - d - 1 = 3; got 4\."):
        bs.basis(4, 2, U41, 5)
    with pytest.raises(ValueError, match=r"order must be an integer >= 0; got -1\."):
        bs.basis_derivative(0, 2, U41, 5, order=-1)
    with pytest.raises(TypeError, match=r"order must be an integer; got the float 1\.0"):
        bs.basis_derivative(0, 2, U41, 5, order=1.0)
    with pytest.raises(ValueError, match=r"r must be an integer >= 0; got -2\."):
        bs.derivative_points(P51, U41, 2, r=-2)
    with pytest.raises(
        ValueError,
        match=r"A basis function of degree 6 needs at least degree \+ 2 = 8 knots; got 7\.",
    ):
        bs.basis(0, 6, U41, 5)


def test_rule_piecewise_needs_exact_knots():
    with pytest.raises(TypeError, match=r"basis_piecewise needs exact knots"):
        bs.basis_piecewise(0, 1, [0.0, 1.0, 2.0])
    with pytest.raises(TypeError, match=r"symbol must be a sympy Symbol"):
        bs.basis_piecewise(0, 1, [0, 1, 2], symbol="t")


def test_rule_insertion_multiplicity_and_domain():
    pts = [[0, 0], [6, 12], [12, 12], [16, 4]]
    knots = [0, 0, 0, 1, 3, 3, 3]
    with pytest.raises(
        ValueError,
        match=r"at most degree \+ 1 = 3 times; inserting t=1 \(multiplicity 1\) 3 time\(s\) "
        r"would give multiplicity 4\.",
    ):
        bs.insert_knot(pts, knots, 2, 1, times=3)
    with pytest.raises(
        ValueError, match=r"at most degree \+ 1 = 3 times; inserting t=3 \(multiplicity 3\)"
    ):
        bs.insert_knot(pts, knots, 2, 3)
    with pytest.raises(
        ValueError,
        match=r"The inserted knot t=4 is outside the B-spline's domain \[t_2, t_4\] = \[0, 3\]\.",
    ):
        bs.knot_insertion_table(pts, knots, 2, 4)
    with pytest.raises(ValueError, match=r"times must be an integer >= 0; got -1\."):
        bs.insert_knot(pts, knots, 2, 2, times=-1)


def test_rule_points():
    with pytest.raises(ValueError, match=r"points must all have the same dimension"):
        bs.de_boor([[0, 0], [1, 2, 3], [1, 1], [2, 2]], U41, 2, 5)


def test_rule_knot_helpers():
    with pytest.raises(
        ValueError, match=r"needs at least degree \+ 1 = 3 control points; got n_points=2\."
    ):
        bs.clamped_knots(2, 2)
    with pytest.raises(
        ValueError,
        match=r"needs n_points - degree - 1 = 2 interior knots for 5 points of degree 2; got 1\.",
    ):
        bs.clamped_knots(5, 2, interior=[R(1, 2)])
    with pytest.raises(ValueError, match=r"start must be smaller than end; got start=1, end=0\."):
        bs.clamped_knots(3, 2, start=1, end=0)
    with pytest.raises(
        ValueError,
        match=r"Interior knots must lie in \[start, end\] = \[0, 1\]; interior knot 0 is 2\.",
    ):
        bs.clamped_knots(4, 2, interior=[2])
    with pytest.raises(ValueError, match=r"step must be positive; got 0\."):
        bs.uniform_knots(4, 2, step=0)
