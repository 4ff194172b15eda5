"""NURBS curves (course_lib.nurbs) against Bensid chapter 6, exact identities, scipy and the
validation rules."""

from fractions import Fraction
from math import comb

import numpy as np
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from property_support import examples
from scipy.interpolate import BSpline

from course_lib import Q, nurbs
from course_lib import bspline as bs

T = sympy.Symbol("t")
R = sympy.Rational
SETTINGS = settings(
    max_examples=examples(20), deadline=None, suppress_health_check=[HealthCheck.too_slow]
)

# Bensid exemple 6.2
U62 = Q(["1.2", "1.4", "1.5", "2.0", "2.4", "3.1", "5.0", "6.4", "7.3"])
P62 = [[2, 1], [4, 8], [5, -1], [3, -2], [2, -4]]
W62 = Q(["1.0", "1.5", "2.0", "1.5", "1.0"])
T62 = Q("2.7")


# ----------------------------------------------------------------------------------------------
# helpers and strategies
# ----------------------------------------------------------------------------------------------


def rational_sum(points, weights, knots, degree, t):
    """B(t) = sum w_i b_i N_i / sum w_i N_i from the Cox-de Boor basis (independent of de Boor)."""
    N = bs.basis_all(degree, knots, t)
    P = np.asarray(points, dtype=object)
    f = sum((weights[i] * N[i] * P[i] for i in range(len(P))), P[0] * 0)
    g = sum(weights[i] * N[i] for i in range(len(P)))
    return f / g


def span_rational_functions(points, weights, knots, degree):
    """Per non-empty span of the domain: (interval, [X, Y, ...], W) exact polynomials with B = (X,
    Y)/W."""
    m = len(knots) - 1
    pieces = [dict(bs.basis_piecewise(i, degree, knots)) for i in range(len(points))]
    out = []
    for r in range(degree, m - degree):
        a, b = knots[r], knots[r + 1]
        if not a < b:
            continue
        N = [pc.get((a, b), 0) for pc in pieces]
        W = sympy.expand(sum(weights[i] * N[i] for i in range(len(points))))
        coords = [
            sympy.expand(sum(weights[i] * points[i][c] * N[i] for i in range(len(points))))
            for c in range(len(points[0]))
        ]
        out.append(((a, b), coords, W))
    return out


@st.composite
def nurbs_curves(draw, exact=True, max_degree=3):
    d = draw(st.integers(0, max_degree))
    n_points = draw(st.integers(d + 1, d + 4))
    count = n_points + d + 1
    clamped = draw(st.booleans())
    gaps = draw(st.lists(st.integers(0, 2), min_size=count - 1, max_size=count - 1))
    if clamped:
        for k in list(range(d)) + list(range(count - 1 - d, count - 1)):
            gaps[k] = 0
    run = 0
    for k, g in enumerate(gaps):
        run = run + 1 if g == 0 else 0
        if run > d:
            gaps[k], run = 1, 0
    if sum(gaps[d : count - 1 - d]) == 0:
        gaps[d] = 1
    values = [0]
    for g in gaps:
        values.append(values[-1] + g)
    if exact:
        knots = [Fraction(v, 2) for v in values]
        coord = st.integers(-5, 5)
        weight = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=4)
    else:
        knots = [v * 0.5 for v in values]
        coord = st.floats(-5, 5)
        weight = st.floats(0.25, 4)
    pts = draw(
        st.lists(st.lists(coord, min_size=2, max_size=2), min_size=n_points, max_size=n_points)
    )
    ws = draw(st.lists(weight, min_size=n_points, max_size=n_points))
    return pts, ws, knots, d


def domain_grid(knots, degree, k=8):
    m = len(knots) - 1
    a, b = Fraction(knots[degree]), Fraction(knots[m - degree])
    return [a + (b - a) * Fraction(j, k) for j in range(k + 1)]


# ----------------------------------------------------------------------------------------------
# (a) Bensid exemple 6.2
# ----------------------------------------------------------------------------------------------


def test_exemple_6_2_every_intermediate_value():
    tab = nurbs.de_boor_levels(P62, W62, U62, 3, T62)
    assert tab.span == 4  # 2.7 in [t_4, t_5)
    t, u, w = T62, U62, W62
    b = [np.array(p, dtype=object) for p in P62]
    # the text's formulas, evaluated exactly
    a21, a31, a41 = (
        (t - u[2]) / (u[5] - u[2]),
        (t - u[3]) / (u[6] - u[3]),
        (t - u[4]) / (u[7] - u[4]),
    )
    w21, w31, w41 = (
        (1 - a21) * w[1] + a21 * w[2],
        (1 - a31) * w[2] + a31 * w[3],
        (1 - a41) * w[3] + a41 * w[4],
    )
    b21 = ((1 - a21) * w[1] * b[1] + a21 * w[2] * b[2]) / w21
    b31 = ((1 - a31) * w[2] * b[2] + a31 * w[3] * b[3]) / w31
    b41 = ((1 - a41) * w[3] * b[3] + a41 * w[4] * b[4]) / w41
    a32, a42 = (t - u[3]) / (u[5] - u[3]), (t - u[4]) / (u[6] - u[4])
    w32, w42 = (1 - a32) * w21 + a32 * w31, (1 - a42) * w31 + a42 * w41
    b32 = ((1 - a32) * w21 * b21 + a32 * w31 * b31) / w32
    b42 = ((1 - a42) * w31 * b31 + a42 * w41 * b41) / w42
    a43 = (t - u[4]) / (u[5] - u[4])
    w43 = (1 - a43) * w32 + a43 * w42
    b43 = ((1 - a43) * w32 * b32 + a43 * w42 * b42) / w43
    assert tab.alphas == [{}, {2: a21, 3: a31, 4: a41}, {3: a32, 4: a42}, {4: a43}]
    assert tab.weights[1] == {2: w21, 3: w31, 4: w41}
    assert tab.weights[2] == {3: w32, 4: w42}
    assert tab.weights[3] == {4: w43}
    assert {i: p.tolist() for i, p in tab.points[1].items()} == {
        2: b21.tolist(),
        3: b31.tolist(),
        4: b41.tolist(),
    }
    assert {i: p.tolist() for i, p in tab.points[2].items()} == {3: b32.tolist(), 4: b42.tolist()}
    assert tab.point.tolist() == b43.tolist()
    # the exact values
    assert (a21, a31, a41, a32, a42, a43) == (
        R(3, 4),
        R(7, 30),
        R(3, 40),
        R(7, 11),
        R(3, 26),
        R(3, 7),
    )
    assert (w21, w31, w41, w32, w42, w43) == (
        R(15, 8),
        R(113, 60),
        R(117, 80),
        R(1241, 660),
        R(11449, 6240),
        R(894073, 480480),
    )
    assert b43.tolist() == [R(4111829, 894073), R(-720334, 894073)]
    assert all(isinstance(v, sympy.Rational) for _, _, a, wt, p in tab.rows() for v in [wt, *p])


def test_exemple_6_2_independent_checks():
    tab = nurbs.de_boor_levels(P62, W62, U62, 3, T62)
    # the point and its weight are f/g and g of the Cox-de Boor sums
    assert tab.point.tolist() == rational_sum(P62, W62, U62, 3, T62).tolist()
    N = bs.basis_all(3, U62, T62)
    assert tab.weight == sum(W62[i] * N[i] for i in range(5))
    # homogeneous view (remarque 16): the ordinary de Boor table of (w_i b_i, w_i) holds (w_i^j
    # b_i^j, w_i^j)
    H = [[W62[i] * P62[i][0], W62[i] * P62[i][1], W62[i]] for i in range(5)]
    htab = bs.de_boor_levels(H, U62, 3, T62)
    for j in range(4):
        for i, p in tab.points[j].items():
            wj = tab.weights[j][i]
            assert htab.points[j][i].tolist() == [wj * p[0], wj * p[1], wj]
        assert htab.alphas[j] == tab.alphas[j]
    assert np.allclose(
        nurbs.evaluate(P62, W62, U62, 3, [2.7])[0], tab.point.astype(float), atol=1e-14
    )


# every value the text prints, in its order, with the digits it prints
PRINTED_6_2 = [
    ("alpha_2^1", (1, 2), ["0.75"]),
    ("alpha_3^1", (1, 3), ["0.23333"]),
    ("alpha_4^1", (1, 4), ["0.075"]),
    ("w_2^1", (1, 2), ["1.875"]),
    ("w_3^1", (1, 3), ["1.8833"]),
    ("w_4^1", (1, 4), ["1.4625"]),
    ("b_2^1", (1, 2), ["4.8", "0.8"]),
    ("b_3^1", (1, 3), ["4.6284", "-1.1858"]),
    ("b_4^1", (1, 4), ["2.9487", "-2.1026"]),
    ("alpha_3^2", (2, 3), ["0.63636"]),
    ("alpha_4^2", (2, 4), ["0.11538"]),
    ("w_3^2", (2, 3), ["1.8803"]),
    ("w_4^2", (2, 4), ["1.8347"]),
    ("b_3^2", (2, 3), ["4.6906", "-0.46571"]),
    ("b_4^2", (2, 4), ["4.474", "-1.2701"]),
    ("alpha_4^3", (3, 4), ["0.42857"]),
    ("w_4^3", (3, 4), ["1.8608"]),
    ("b_4^3", (3, 4), ["4.599", "-0.80562"]),
]


def _rounded(x, digits):
    """x rounded half away from zero to ``digits`` decimals, as an exact Rational."""
    scaled = abs(x) * 10**digits
    n = sympy.floor(scaled + R(1, 2))
    return sympy.sign(x) * n / 10**digits


def test_exemple_6_2_printed_decimals():
    tab = nurbs.de_boor_levels(P62, W62, U62, 3, T62)
    wrong = []
    for name, (j, i), printed in PRINTED_6_2:
        if name.startswith("alpha"):
            values = [tab.alphas[j][i]]
        elif name.startswith("w"):
            values = [tab.weights[j][i]]
        else:
            values = list(tab.points[j][i])
        for c, (v, text) in enumerate(zip(values, printed)):
            digits = len(text.split(".")[1])
            if _rounded(v, digits) != Q(text):
                wrong.append((name, c, text, str(_rounded(v, digits))))
    # five printed values are not the correct value rounded to the printed digits
    assert [(n, c, text) for n, c, text, _ in wrong] == [
        ("b_3^1", 0, "4.6284"),
        ("w_4^2", 0, "1.8347"),
        ("b_3^2", 1, "-0.46571"),
        ("b_4^2", 1, "-1.2701"),
        ("b_4^3", 1, "-0.80562"),
    ]
    assert [float(Q(v)) for *_, v in wrong] == [4.6283, 1.8348, -0.46575, -1.2702, -0.80568]


def test_exemple_6_2_the_printed_decimals_come_from_rounded_intermediates():
    # b_3^2 recomputed in floats from the text's own rounded inputs reproduces its -0.46571
    a32, w21, w31 = 0.63636, 1.875, 1.8833
    y = ((1 - a32) * w21 * 0.8 + a32 * w31 * -1.1858) / 1.8803
    assert round(y, 5) == -0.46571
    # so do b_3^1 = 4.6284 and w_4^2 = 1.8347 from the rounded alphas and weights
    a31, a42 = 0.23333, 0.11538
    assert round(((1 - a31) * 2.0 * 5 + a31 * 1.5 * 3) / w31, 4) == 4.6284
    assert round((1 - a42) * w31 + a42 * 1.4625, 4) == 1.8347
    # (b_4^2 = -1.2701 is within 1e-4 of the value -1.27015 of its rounded inputs)
    assert abs(((1 - a42) * w31 * -1.1858 + a42 * 1.4625 * -2.1026) / 1.8347 + 1.2701) < 1e-4
    # but not b_4^3 = (4.599, -0.80562): its own printed inputs give -0.80560 (the exact value is
    # -0.80568)
    a43 = 0.42857
    y = ((1 - a43) * 1.8803 * -0.46571 + a43 * 1.8347 * -1.2701) / 1.8608
    assert round(y, 5) == -0.8056
    # in the line computing b_3^2 the text also writes b_3^1 = (4.6284, -1.1558) for (4.6284,
    # -1.1858)
    tab = nurbs.de_boor_levels(P62, W62, U62, 3, T62)
    assert _rounded(tab.points[1][3][1], 4) == Q("-1.1858") != Q("-1.1558")


# ----------------------------------------------------------------------------------------------
# the circle (Bensid exemple 6.1, corrected)
# ----------------------------------------------------------------------------------------------


TEXT_6_1_KNOTS = [0, 0, 0, R(1, 4), R(1, 4), R(1, 2), R(1, 2), R(3, 4), 1, 1, 1]
TEXT_6_1_POINTS = [[1, 1], [-1, 1], [-1, 0], [-1, -1], [1, -1], [1, 0], [1, 1]]
TEXT_6_1_WEIGHTS = [1, R(1, 2), R(1, 2), 1, R(1, 2), R(1, 2), 1]


def test_exemple_6_1_as_printed_is_not_a_valid_nurbs():
    with pytest.raises(
        ValueError,
        match=r"Expected 10 knots for 7 control points of degree 2 \(m = n \+ d \+ 1\), got 11\.",
    ):
        nurbs.de_boor(TEXT_6_1_POINTS, TEXT_6_1_WEIGHTS, TEXT_6_1_KNOTS, 2, 0)
    # whichever knot is dropped, a clamped curve starts at b_0 = (1, 1), which is not on the unit
    # circle
    for drop in range(3, 8):
        knots = TEXT_6_1_KNOTS[:drop] + TEXT_6_1_KNOTS[drop + 1 :]
        start = nurbs.de_boor(TEXT_6_1_POINTS, TEXT_6_1_WEIGHTS, knots, 2, 0)
        assert start.tolist() == [1, 1] and start[0] ** 2 + start[1] ** 2 == 2


@pytest.mark.parametrize("kind", ["seven", "nine"])
def test_circle_lies_exactly_on_the_unit_circle_on_every_span(kind):
    P, w, U, d = nurbs.circle(kind=kind)
    assert d == 2 and len(U) == len(P) + d + 1 and bs.is_clamped(U, d)
    spans = span_rational_functions(P.tolist(), w.tolist(), U.tolist(), d)
    assert [iv for iv, _, _ in spans] == [
        (0, R(1, 4)),
        (R(1, 4), R(1, 2)),
        (R(1, 2), R(3, 4)),
        (R(3, 4), 1),
    ]
    for _, (X, Y), W in spans:
        assert sympy.expand(X**2 + Y**2 - W**2) == 0
        assert all(W.subs(T, R(k, 8)) != 0 for k in range(9))
    # it goes round once: quarter points, closed, angle increasing
    assert [nurbs.de_boor(P, w, U, d, R(k, 4)).tolist() for k in range(5)] == [
        [1, 0],
        [0, 1],
        [-1, 0],
        [0, -1],
        [1, 0],
    ]
    ts = np.linspace(0, 1, 2001)
    xy = nurbs.evaluate(P, w, U, d, ts)
    assert np.allclose(np.hypot(xy[:, 0], xy[:, 1]), 1, atol=1e-14)
    angle = np.unwrap(np.arctan2(xy[:, 1], xy[:, 0]))
    assert np.all(np.diff(angle) > 0) and np.isclose(angle[-1] - angle[0], 2 * np.pi)


@pytest.mark.parametrize("kind", ["seven", "nine"])
def test_scaled_and_translated_circle(kind):
    c, rad = (R(1, 2), -3), R(5, 2)
    P, w, U, d = nurbs.circle(radius=rad, center=c, kind=kind)
    for _, (X, Y), W in span_rational_functions(P.tolist(), w.tolist(), U.tolist(), d):
        assert sympy.expand((X - c[0] * W) ** 2 + (Y - c[1] * W) ** 2 - rad**2 * W**2) == 0
    for k in range(0, 9):
        x, y = nurbs.de_boor(P, w, U, d, R(k, 8))
        assert sympy.expand(sympy.radsimp((x - c[0]) ** 2 + (y - c[1]) ** 2 - rad**2)) == 0
    Pf, wf, Uf, _ = nurbs.circle(radius=2.5, center=(0.5, -3.0), kind=kind)
    assert Pf.dtype == float and wf.dtype == float
    xy = nurbs.evaluate(Pf, wf, Uf, 2, np.linspace(0, 1, 101))
    assert np.allclose(np.hypot(xy[:, 0] - 0.5, xy[:, 1] + 3), 2.5, atol=1e-13)


def test_nine_point_circle_weights_are_exact():
    P, w, U, d = nurbs.circle(kind="nine")
    assert w[1] == sympy.sqrt(2) / 2 and U.tolist() == [
        0,
        0,
        0,
        R(1, 4),
        R(1, 4),
        R(1, 2),
        R(1, 2),
        R(3, 4),
        R(3, 4),
        1,
        1,
        1,
    ]
    x, y = nurbs.de_boor(P, w, U, d, R(1, 8))
    assert sympy.expand(x**2 + y**2 - 1) == 0
    assert sympy.expand(x - y) == 0  # the 45 degree point at the middle of the first quarter


# ----------------------------------------------------------------------------------------------
# derivatives (théorème 6.1)
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "curve",
    [
        (P62, W62, U62, 3),
        nurbs.circle(kind="seven"),
        nurbs.circle(kind="nine"),
    ],
    ids=["exemple-6.2", "circle-seven", "circle-nine"],
)
def test_derivatives_equal_the_derivatives_of_the_rational_pieces(curve):
    # independent check: the quotient rule on the exact polynomials X/W of each span,
    # (n/d)' = (n'd - nd')/d^2, with sqrt(2) kept as a symbol s while differentiating
    P, w, U, d = curve
    P, w, U = np.asarray(P, dtype=object).tolist(), list(w), list(U)
    S = sympy.Symbol("s", positive=True)
    ws = [v.subs(sympy.sqrt(2), S) for v in w]
    for (a, b), coords, W in span_rational_functions(P, ws, U, d):
        chains = []
        for X in coords:
            num, den = sympy.Poly(X, T), sympy.Poly(W, T)
            chain = [(num, den)]
            for _ in range(3):
                num, den = num.diff(T) * den - num * den.diff(T), den * den
                chain.append((num, den))
            chains.append(chain)
        for u in (R(1, 3), R(3, 4)):
            t = a + (b - a) * u
            got = nurbs.derivatives(P, w, U, d, t, r=3)
            for r in range(4):
                for c, g in enumerate(got[r]):
                    num, den = chains[c][r]
                    n_t = num.eval(t).subs(S, sympy.sqrt(2))
                    d_t = den.eval(t).subs(S, sympy.sqrt(2))
                    assert sympy.expand(g * d_t - n_t) == 0, (t, r, c)
            assert nurbs.derivative(P, w, U, d, t, r=2).tolist() == got[2].tolist()


def test_derivative_above_the_degree_is_not_zero_for_a_rational_curve():
    P, w, U, d = nurbs.circle(kind="seven")
    third = nurbs.derivative(P, w, U, d, R(1, 8), r=3)
    assert any(v != 0 for v in third)
    # while the B-spline with the same points has zero third derivative
    assert bs.derivative(P, U, d, R(1, 8), r=3).tolist() == [0, 0]


def test_leibniz_identity_f_equals_B_g():
    # f^(r) = sum_j C(r, j) B^(j) g^(r-j): check it with the homogeneous B-spline derivatives
    t = T62
    Bs = nurbs.derivatives(P62, W62, U62, 3, t, r=3)
    H = [[W62[i] * P62[i][0], W62[i] * P62[i][1], W62[i]] for i in range(5)]
    for r in range(4):
        fr = bs.derivative(H, U62, 3, t, r)
        gs = [bs.derivative(H, U62, 3, t, k)[2] for k in range(r + 1)]
        rhs = sum(
            (comb(r, j) * Bs[j] * gs[r - j] for j in range(r + 1)), np.array([0, 0], dtype=object)
        )
        assert [sympy.expand(v) for v in (fr[:2] - rhs)] == [0, 0]


# ----------------------------------------------------------------------------------------------
# (b) properties
# ----------------------------------------------------------------------------------------------


@SETTINGS
@given(nurbs_curves(exact=True))
def test_de_boor_equals_the_rational_basis_sum(curve):
    P, w, U, d = curve
    for t in domain_grid(U, d, k=4):
        point = nurbs.de_boor(P, w, U, d, t)
        assert point.tolist() == rational_sum(P, w, U, d, t).tolist()
        R_all = nurbs.rational_basis_all(d, U, w, t)
        assert sum(R_all) == 1 and all(v >= 0 for v in R_all)
        assert [nurbs.rational_basis(i, d, U, w, t) for i in range(len(P))] == R_all.tolist()
        Pa = np.array(P, dtype=object)
        assert sum((R_all[i] * Pa[i] for i in range(len(P))), Pa[0] * 0).tolist() == point.tolist()


@SETTINGS
@given(
    nurbs_curves(exact=True),
    st.fractions(min_value=Fraction(1, 3), max_value=5, max_denominator=3),
)
def test_equal_weights_give_the_bspline(curve, c):
    P, _, U, d = curve
    w = [c] * len(P)
    for t in domain_grid(U, d, k=5):
        assert nurbs.de_boor(P, w, U, d, t).tolist() == bs.de_boor(P, U, d, t).tolist()
        assert nurbs.rational_basis_all(d, U, w, t).tolist() == bs.basis_all(d, U, t).tolist()
    ts = [float(t) for t in domain_grid(U, d, k=7)]
    assert np.allclose(
        nurbs.evaluate(P, [float(c)] * len(P), U, d, ts), bs.evaluate(P, U, d, ts), atol=1e-12
    )


@SETTINGS
@given(nurbs_curves(exact=True))
def test_exact_and_float_paths_agree(curve):
    P, w, U, d = curve
    ts = domain_grid(U, d, k=6)
    exact = np.array([nurbs.de_boor(P, w, U, d, t).tolist() for t in ts], dtype=object).astype(
        float
    )
    fl = nurbs.evaluate(P, [float(v) for v in w], [float(v) for v in U], d, [float(t) for t in ts])
    assert np.allclose(exact, fl, atol=1e-9)
    for t in ts[:3]:
        e = nurbs.derivatives(P, w, U, d, t, r=2)
        f = nurbs.derivatives(P, [float(v) for v in w], U, d, float(t), r=2)
        for a, b in zip(e, f):
            assert b.dtype == float
            assert np.allclose(a.astype(float), b, rtol=1e-9, atol=1e-9)


@SETTINGS
@given(nurbs_curves(exact=False, max_degree=4))
def test_float_de_boor_matches_evaluate(curve):
    P, w, U, d = curve
    ts = np.linspace(U[d], U[len(U) - 1 - d], 9)
    values = nurbs.evaluate(P, w, U, d, ts)
    for k, t in enumerate(ts):
        assert np.allclose(nurbs.de_boor(P, w, U, d, t), values[k], atol=1e-9)


# ----------------------------------------------------------------------------------------------
# (c) oracle: scipy
# ----------------------------------------------------------------------------------------------


@SETTINGS
@given(nurbs_curves(exact=False, max_degree=5))
def test_evaluate_matches_scipy(curve):
    P, w, U, d = curve
    m = len(U) - 1
    rng = np.random.default_rng(m)
    ts = np.concatenate([[U[d]], rng.uniform(U[d], U[m - d], 40)])
    Uf, Pf, wf = np.array(U), np.array(P), np.array(w)
    ones = nurbs.evaluate(P, [1.0] * len(P), U, d, ts)
    assert np.allclose(ones, BSpline(Uf, Pf, d)(ts), atol=1e-9)
    ratio = BSpline(Uf, Pf * wf[:, None], d)(ts) / BSpline(Uf, wf, d)(ts)[:, None]
    assert np.allclose(nurbs.evaluate(P, w, U, d, ts), ratio, atol=1e-9)


# ----------------------------------------------------------------------------------------------
# (d) bad input
# ----------------------------------------------------------------------------------------------


def test_rule_weight_count():
    with pytest.raises(
        ValueError, match=r"weights must have one weight per control point: expected 5, got 4\."
    ):
        nurbs.de_boor(P62, W62[:4], U62, 3, T62)
    with pytest.raises(ValueError, match=r"expected 5, got 6\."):
        nurbs.evaluate(P62, list(W62) + [1], U62, 3, [2.7])


def test_rule_positive_weights_for_de_boor():
    with pytest.raises(
        ValueError, match=r"weights must all be positive for this algorithm; weight 2 is -1\."
    ):
        nurbs.de_boor(P62, [1, 1, -1, 1, 1], U62, 3, T62)
    with pytest.raises(ValueError, match=r"weight 0 is 0\."):
        nurbs.de_boor_levels(P62, [0, 1, 1, 1, 1], U62, 3, T62)


def test_rule_nonzero_weights_and_denominator():
    with pytest.raises(
        ValueError, match=r"weights must be non-zero for this algorithm; weight 1 is 0\."
    ):
        nurbs.evaluate(P62, [1, 0, 1, 1, 1], U62, 3, [2.7])
    with pytest.raises(ValueError, match=r"weights must be non-zero"):
        nurbs.rational_basis(0, 3, U62, [1, 0, 1, 1, 1], T62)
    # negative weights are allowed outside de Boor, but the denominator must not vanish
    pts, knots = [[0, 0], [1, 1]], [0, 0, 1, 1]
    assert nurbs.evaluate(pts, [1, -1], knots, 1, [0.25]).tolist() == [[-0.5, -0.5]]
    with pytest.raises(
        ValueError,
        match=r"The NURBS denominator g\(t\) = sum of w_i N_i,d\(t\) must be non-zero; it is 0 "
        r"at t=1/2\.",
    ):
        nurbs.derivative(pts, [1, -1], knots, 1, R(1, 2))
    with pytest.raises(ValueError, match=r"denominator g\(t\)"):
        nurbs.evaluate(pts, [1, -1], knots, 1, [0.5])
    with pytest.raises(ValueError, match=r"denominator g\(t\)"):
        nurbs.rational_basis_all(1, knots, [1, -1], R(1, 2))


def test_rule_knots_and_domain():
    with pytest.raises(
        ValueError,
        match=r"Knots must be non-decreasing; knot 2 \(=1\) is smaller than knot 1 \(=2\)\.",
    ):
        nurbs.de_boor([[0, 0], [1, 1], [2, 0]], [1, 1, 1], [0, 2, 1, 3, 4, 5], 2, 2)
    with pytest.raises(
        ValueError, match=r"t=8 is outside the B-spline's domain \[t_3, t_5\] = \[2, 31/10\]\."
    ):
        nurbs.de_boor(P62, W62, U62, 3, 8)
    with pytest.raises(
        ValueError,
        match=r"ts must lie in the B-spline's domain \[t_3, t_5\] = \[2, 31/10\]; ts\[0\] = "
        r"1\.0 does not\.",
    ):
        nurbs.evaluate(P62, W62, U62, 3, [1.0, 2.5])
    with pytest.raises(ValueError, match=r"t=1 is outside the B-spline's domain"):
        nurbs.rational_basis(0, 3, U62, W62, 1)


def test_rule_degree_and_order():
    with pytest.raises(TypeError, match=r"degree must be an integer; got the float 3\.0"):
        nurbs.de_boor(P62, W62, U62, 3.0, T62)
    with pytest.raises(ValueError, match=r"degree must be an integer >= 0; got -3\."):
        nurbs.evaluate(P62, W62, U62, -3, [2.7])
    with pytest.raises(ValueError, match=r"r must be an integer >= 0; got -1\."):
        nurbs.derivatives(P62, W62, U62, 3, T62, r=-1)
    with pytest.raises(
        TypeError, match=r"r must be an integer; got the float 1\.5|r must be an integer; got 1\.5"
    ):
        nurbs.derivative(P62, W62, U62, 3, T62, r=1.5)
    with pytest.raises(
        ValueError, match=r"i must be the index of a control point, 0 <= i <= n = 4; got 5\."
    ):
        nurbs.rational_basis(5, 3, U62, W62, T62)


def test_rule_circle_arguments():
    with pytest.raises(ValueError, match=r"kind must be 'seven' or 'nine'; got 'eight'\."):
        nurbs.circle(kind="eight")
    with pytest.raises(ValueError, match=r"radius must be positive; got -1\."):
        nurbs.circle(radius=-1)
    with pytest.raises(ValueError, match=r"center must be a point of the plane"):
        nurbs.circle(center=(0, 0, 0))
