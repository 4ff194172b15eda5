"""The symbolic derivations of course_lib.symbolic.

For every derivation: its check is proved (verify() is True) and the identity it derives holds at
random exact values computed here independently (plain Fractions, math.comb and small helpers of
this file), so that a vacuous check could not pass. Key derivations are also rebuilt with a wrong
formula (often a text's misprint) and must then fail to verify.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

import numpy as np
import pytest
import sympy

from course_lib import symbolic as S
from course_lib import bezier as bezier_module
from course_lib import bspline, nurbs, rational

RNG = random.Random(20110524)
NAMES = list(S.all_derivations())
_BUILT = {}


def built(name):
    """Each derivation is built (and verified) once per test session."""
    if name not in _BUILT:
        _BUILT[name] = S.all_derivations()[name]()
    return _BUILT[name]


# ----------------------------------------------------------------------------------------------
# independent exact helpers (no sympy, no course_lib)
# ----------------------------------------------------------------------------------------------


def rand_frac(lo=-3, hi=3, den=7):
    return F(RNG.randint(lo * den, hi * den), RNG.randint(1, den))


def rand_unit():
    """A random Fraction in (0, 1)."""
    d = RNG.randint(2, 13)
    return F(RNG.randint(1, d - 1), d)


def B(i, n, x):
    if i < 0 or i > n:
        return F(0)
    return math.comb(n, i) * F(x) ** i * (1 - F(x)) ** (n - i)


def bezier(points, x):
    return sum(p * B(k, len(points) - 1, x) for k, p in enumerate(points))


def casteljau_levels(points, x):
    levels = [list(points)]
    while len(levels[-1]) > 1:
        prev = levels[-1]
        levels.append([(1 - x) * prev[k] + x * prev[k + 1] for k in range(len(prev) - 1)])
    return levels


def poly_mul(a, b):
    out = [F(0)] * (len(a) + len(b) - 1)
    for i, u in enumerate(a):
        for j, v in enumerate(b):
            out[i + j] += u * v
    return out


def bernstein_coeffs(i, n):
    """Power coefficients of B_i^n."""
    c = [F(math.comb(n, i))]
    for _ in range(i):
        c = poly_mul(c, [F(0), F(1)])
    for _ in range(n - i):
        c = poly_mul(c, [F(1), F(-1)])
    return c


def poly_eval(c, x):
    return sum(v * F(x) ** k for k, v in enumerate(c))


def poly_diff(c, r=1):
    for _ in range(r):
        c = [k * c[k] for k in range(1, len(c))] or [F(0)]
    return c


def bezier_coeffs(points):
    n = len(points) - 1
    out = [F(0)] * (n + 1)
    for k, p in enumerate(points):
        for j, v in enumerate(bernstein_coeffs(k, n)):
            out[j] += p * v
    return out


def cox_de_boor(i, d, U, x):
    """N_{i,d}(x) with half-open spans [t_k, t_{k+1}) and 0/0 = 0."""
    if d == 0:
        return F(1) if U[i] <= x < U[i + 1] else F(0)
    out = F(0)
    if U[i + d] != U[i]:
        out += (x - U[i]) / F(U[i + d] - U[i]) * cox_de_boor(i, d - 1, U, x)
    if U[i + d + 1] != U[i + 1]:
        out += (U[i + d + 1] - x) / F(U[i + d + 1] - U[i + 1]) * cox_de_boor(i + 1, d - 1, U, x)
    return out


def bspline_point(points, U, d, x):
    return sum(p * cox_de_boor(k, d, U, x) for k, p in enumerate(points))


def in_span(a, b):
    return F(a) + (F(b) - F(a)) * rand_unit()


# ----------------------------------------------------------------------------------------------
# every derivation verifies, prints, and is listed
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_derivation_verifies(name):
    d = built(name)
    assert isinstance(d, S.Derivation)
    assert d.verify() is True, f"{name}: check not proved"
    assert d.steps and all(isinstance(label, str) and label for label, _ in d.steps)
    assert d.scope.startswith(("general n", "n = ", "d = "))


@pytest.mark.parametrize("name", NAMES)
def test_latex_and_markdown(name):
    d = built(name)
    latex = d._repr_latex_()
    assert latex.startswith("$$") and latex.endswith("$$") and len(latex) > 100
    title_text = d.title.split("$")[0].strip()
    assert title_text in latex
    assert r"\checkmark" in latex and d.source in latex
    assert latex.count("{") == latex.count("}"), "unbalanced braces in the LaTeX"
    md = d.as_markdown()
    assert md.startswith(f"### {d.title}") and "✓ verified" in md


def test_scopes_of_the_general_derivations():
    general = [
        "bernstein_recurrence", "bernstein_partition_of_unity", "bernstein_nonnegativity", "bernstein_symmetry",
        "bernstein_derivative_ratio", "bernstein_second_derivative", "bernstein_derivative_difference",
        "bernstein_maximum", "bernstein_integral", "explicit_curve", "bezier_endpoint_curvature",
        "bezier_joint_continuity", "rational_endpoint_tangent", "rational_endpoint_curvature", "rational_reparametrization",
    ]
    for name in general:
        assert built(name).scope == "general n", name
    for name in ["casteljau_matrix_power", "power_basis_matrix", "de_casteljau_lemma", "bezier_subdivision",
                 "bezier_degree_elevation", "bezier_derivatives", "integral_coefficients"]:
        assert built(name).scope == "n = 1..8", name
    assert built("rational_derivatives_leibniz").scope == "n = 1..4, r = 1..3"


def test_all_derivations_grouped_by_topic():
    every = S.all_derivations()
    assert len(every) == 33 and list(every) == NAMES
    assert set(S.TOPICS) == {"bernstein", "bezier", "rational", "bspline"}
    assert sum(len(S.all_derivations(k)) for k in S.TOPICS) == len(every)
    assert all(f.__name__ == name and name in S.__all__ for name, f in every.items())
    with pytest.raises(ValueError, match="topic must be one of"):
        S.all_derivations("nurbs-and-more")


def test_erratum_notes_are_recorded():
    assert any("w_1/w_2" in note for note in built("rational_endpoint_tangent").notes)
    assert any("m_03 = 1" in note for note in built("power_basis_matrix").notes)
    assert any("11 knots" in note for note in built("nurbs_circle").notes)
    assert any("0 <= r <= m" in note for note in built("bspline_partition_of_unity").notes)
    assert any("0.667" in note for note in built("de_boor_cox_de_boor").notes)
    assert any("t_{i+d-1}" in note for note in built("boehm_knot_insertion").notes)
    assert any("0.00054259" in note for note in built("cubic_circle_error").notes)


# ----------------------------------------------------------------------------------------------
# the Derivation class
# ----------------------------------------------------------------------------------------------


def test_derivation_class_checks_of_every_kind():
    x = sympy.Symbol("x")
    cases = [
        ((x + 1) ** 2 - x**2 - 2 * x - 1, True),
        (x, False),
        (sympy.Eq((x + 1) ** 2, x**2 + 2 * x + 1, evaluate=False), True),
        (sympy.And._from_args((sympy.Eq(x - x, 0, evaluate=False), sympy.Ne(x, 0))), True),
        (sympy.Ne(x - x, 0, evaluate=False), False),
        (sympy.Lt(-sympy.Symbol("p", positive=True), 0), True),
        (sympy.Matrix([0, x - x]), True),
        (sympy.Matrix([0, x]), False),
        (True, True),
        (sympy.sqrt(2) ** 2 - 2, True),
        (sympy.binomial(S.n, 2) - S.n * (S.n - 1) / 2, True),
    ]
    for check, expected in cases:
        d = S.Derivation("t", "Notes §2.3", [("step", x)], check, "general n")
        assert d.verify() is expected, check


def test_derivation_validation_and_immutability():
    x = sympy.Symbol("x")
    with pytest.raises(TypeError, match="title must be a non-empty string"):
        S.Derivation("", "Notes §2.3", [], 0, "general n")
    with pytest.raises(TypeError, match=r"steps must be \(label, expression\) pairs; step 0"):
        S.Derivation("a", "Notes §2.3", [x], 0, "general n")
    with pytest.raises(TypeError, match="notes must be strings"):
        S.Derivation("a", "Notes §2.3", [], 0, "general n", [1])
    d = S.Derivation("a", "Notes §2.3", [["s", x]], 0, "general n", "one note")
    assert d.steps == (("s", x),) and d.notes == ("one note",)
    with pytest.raises(AttributeError):
        d.title = "b"
    with pytest.raises(TypeError, match="A check must be"):
        S.Derivation("a", "Notes §2.3", [], object(), "general n").verify()


def test_text_is_escaped_for_mathjax():
    d = S.Derivation("Sets {a}", "Notes §2.3", [("100% of $x_1$", 1)], 0, "general n")
    latex = d._repr_latex_()
    assert r"\{a\}" in latex and "100 percent of $x_1$" in latex


def test_display_falls_back_to_printing(capsys, monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_ipython(name, *args, **kwargs):
        if name.startswith("IPython"):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ipython)
    S.Derivation("Shown", "Notes §2.3", [("s", 1)], 0, "general n").display()
    assert "### Shown" in capsys.readouterr().out


def test_table_rows_must_match_the_header():
    with pytest.raises(ValueError, match="must have 2 entries"):
        S.Table(("a", "b"), (1, 2, 3))
    tab = S.Table(("a", "b"), (1, 2))
    assert tab.header == ("a", "b") and tab.rows == ((1, 2),)


def test_input_validation():
    with pytest.raises(TypeError, match="degrees must be an iterable of integers"):
        S.bezier_subdivision(degrees=3)
    with pytest.raises(ValueError, match="degrees must be an integer >= 1; got 0"):
        S.bezier_subdivision(degrees=[0, 1])
    with pytest.raises(ValueError, match="at least one degree"):
        S.de_casteljau_lemma(degrees=[])
    with pytest.raises(TypeError, match="levels must be a function"):
        S.de_casteljau_lemma(levels=5, degrees=[1])
    with pytest.raises(TypeError, match="claimed must be a sympy expression"):
        S.bernstein_recurrence(claimed=object())
    with pytest.raises(TypeError, match="i must be an integer or a sympy expression"):
        S.bernstein_expr(1.5, 3)
    with pytest.raises(TypeError, match="claimed must be a 2 x 1 matrix"):
        S.rational_endpoint_tangent(sympy.Matrix([1, 2, 3]))
    with pytest.raises(ValueError, match="degrees must be at most 4"):
        S.rational_derivatives_leibniz(degrees=[5])
    with pytest.raises(ValueError, match="Expected 10 knots for 7 control points"):
        P, w, U, _ = nurbs.circle()
        S.nurbs_circle((P, w, list(U) + [1]))


def test_bernstein_expr():
    assert S.bernstein_expr(1, 3) == 3 * S.t * (1 - S.t) ** 2
    assert S.bernstein_expr(-1, 3) == 0 and S.bernstein_expr(4, 3) == 0
    assert S.bernstein_expr(np.int64(2), 2) == S.t**2


# ----------------------------------------------------------------------------------------------
# independent spot checks, one per derivation
# ----------------------------------------------------------------------------------------------


def random_n_i(lo=2, hi=14):
    n = RNG.randint(lo, hi)
    return n, RNG.randint(1, n - 1)


def test_spot_bernstein_recurrence():
    for _ in range(20):
        n, i = random_n_i()
        x = rand_frac()
        assert B(i, n, x) == (1 - x) * B(i, n - 1, x) + x * B(i - 1, n - 1, x)


def test_spot_partition_of_unity():
    for _ in range(20):
        n, x = RNG.randint(1, 20), rand_frac()
        assert sum(B(i, n, x) for i in range(n + 1)) == 1


def test_spot_nonnegativity():
    for _ in range(50):
        n, i = random_n_i(2, 15) if RNG.random() < 0.9 else (1, 0)
        assert B(i, n, rand_unit()) >= 0
    assert B(1, 2, F(2)) < 0  # outside [0, 1] the sign is not guaranteed


def test_spot_symmetry():
    for _ in range(20):
        n, i = random_n_i()
        x = rand_frac()
        assert B(i, n, 1 - x) == B(n - i, n, x)


def test_spot_derivative_forms():
    for _ in range(10):
        n, i = random_n_i()
        x = rand_unit()
        c = bernstein_coeffs(i, n)
        d1, d2 = poly_eval(poly_diff(c), x), poly_eval(poly_diff(c, 2), x)
        assert d1 == (i - n * x) / (x * (1 - x)) * B(i, n, x)
        assert d2 == (i * (i - 1) - 2 * i * (n - 1) * x + n * (n - 1) * x**2) / (x**2 * (1 - x) ** 2) * B(i, n, x)
        assert d1 == n * (B(i - 1, n - 1, x) - B(i, n - 1, x))


def test_spot_maximum():
    for _ in range(10):
        n, k = random_n_i()
        top = B(k, n, F(k, n))
        assert poly_eval(poly_diff(bernstein_coeffs(k, n)), F(k, n)) == 0
        assert all(B(k, n, F(j, 97)) <= top for j in range(98))


def test_spot_integral():
    for _ in range(10):
        n, i = random_n_i()
        c = bernstein_coeffs(i, n)
        assert sum(v / (j + 1) for j, v in enumerate(c)) == F(1, n + 1)


def test_spot_casteljau_matrix_power():
    for _ in range(3):
        n = RNG.randint(1, 6)
        x = rand_frac()
        C = [[(1 - x) if r == c else (x if r == c + 1 else F(0)) for c in range(n + 1)] for r in range(n + 1)]
        M = [[F(int(r == c)) for c in range(n + 1)] for r in range(n + 1)]
        for _ in range(n):
            M = [[sum(M[r][k] * C[k][c] for k in range(n + 1)) for c in range(n + 1)] for r in range(n + 1)]
        for r in range(n + 1):
            for c in range(n + 1):
                assert M[r][c] == B(r - c, n, x)
        pts = [rand_frac() for _ in range(n + 1)]
        assert sum(pts[k] * M[k][0] for k in range(n + 1)) == bezier(pts, x)


def test_spot_power_basis_matrix():
    for n in range(1, 9):
        x = rand_frac()
        for i in range(n + 1):
            row = [(-1) ** (j - i) * math.comb(n, j) * math.comb(j, i) if j >= i else 0 for j in range(n + 1)]
            assert sum(row[j] * x**j for j in range(n + 1)) == B(i, n, x)
    assert [1, -3, 3, 1] != [(-1) ** j * math.comb(3, j) for j in range(4)]  # the printed first row


def test_spot_de_casteljau_lemma():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        levels = casteljau_levels(pts, x)
        for r, level in enumerate(levels):
            for i, v in enumerate(level):
                assert v == sum(pts[j] * B(j - i, r, x) for j in range(i, i + r + 1))
        assert levels[-1][0] == bezier(pts, x)


def test_spot_subdivision():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, a, s = [rand_frac() for _ in range(n + 1)], rand_frac(), rand_frac()
        levels = casteljau_levels(pts, a)
        left = [levels[r][0] for r in range(n + 1)]
        right = [levels[n - j][j] for j in range(n + 1)]
        assert bezier(left, s) == bezier(pts, a * s)
        assert bezier(right, s) == bezier(pts, a + (1 - a) * s)


def test_spot_degree_elevation():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        up = [pts[0]] + [F(i, n + 1) * pts[i - 1] + (1 - F(i, n + 1)) * pts[i] for i in range(1, n + 1)] + [pts[n]]
        assert bezier(up, x) == bezier(pts, x)


def test_spot_bezier_derivatives():
    for _ in range(10):
        n = RNG.randint(1, 8)
        r = RNG.randint(0, n)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        delta = [sum(math.comb(r, j) * (-1) ** (r - j) * pts[i + j] for j in range(r + 1)) for i in range(n - r + 1)]
        direct = poly_eval(poly_diff(bezier_coeffs(pts), r), x)
        assert direct == math.perm(n, r) * bezier(delta, x)
        level = casteljau_levels(pts, x)[n - r]
        assert direct == math.perm(n, r) * sum(math.comb(r, j) * (-1) ** (r - j) * level[j] for j in range(r + 1))
    pts = [rand_frac() for _ in range(5)]
    d1 = poly_diff(bezier_coeffs(pts))
    assert poly_eval(d1, 0) == 4 * (pts[1] - pts[0]) and poly_eval(d1, 1) == 4 * (pts[4] - pts[3])


def test_spot_integral_coefficients():
    for _ in range(10):
        n = RNG.randint(1, 8)
        p, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        q = [F(0)] + [sum(p[:i]) / (n + 1) for i in range(1, n + 2)]
        c = bezier_coeffs(p)
        integral = sum(v * x ** (j + 1) / (j + 1) for j, v in enumerate(c))
        assert bezier(q, x) == integral
        assert q[-1] == sum(v / (j + 1) for j, v in enumerate(c)) == sum(p) / (n + 1)


def test_spot_explicit_curve():
    for _ in range(20):
        n, x = RNG.randint(1, 20), rand_frac()
        assert sum(F(i, n) * B(i, n, x) for i in range(n + 1)) == x


def curvature_at_zero(xs, ys):
    """Curvature at t = 0 of the polynomial curve with power coefficients xs, ys (exact, squared)."""
    x1, y1 = xs[1], ys[1]
    x2, y2 = 2 * xs[2], 2 * ys[2]
    return (x1 * y2 - y1 * x2) ** 2 / (x1**2 + y1**2) ** 3  # kappa^2


def test_spot_bezier_endpoint_curvature():
    for _ in range(10):
        n = RNG.randint(2, 9)
        a, h, p = F(RNG.randint(1, 9), RNG.randint(1, 5)), F(RNG.randint(1, 9), RNG.randint(1, 5)), rand_frac()
        X = [F(0), a, p] + [rand_frac() for _ in range(n - 2)]
        Y = [F(0), F(0), h] + [rand_frac() for _ in range(n - 2)]
        k2 = curvature_at_zero(bezier_coeffs(X), bezier_coeffs(Y))
        assert k2 == (F(n - 1, n) * h / a**2) ** 2


def test_spot_joint_continuity():
    for _ in range(10):
        n = RNG.randint(2, 7)
        hL, hR = F(RNG.randint(1, 9), RNG.randint(1, 4)), F(RNG.randint(1, 9), RNG.randint(1, 4))
        p = [rand_frac() for _ in range(n + 1)]
        q0 = p[n]
        q1 = q0 + hR / hL * (p[n] - p[n - 1])
        q2 = 2 * q1 - q0 + (hR / hL) ** 2 * (p[n] - 2 * p[n - 1] + p[n - 2])
        q = [q0, q1, q2] + [rand_frac() for _ in range(n - 2)]
        cp, cq = bezier_coeffs(p), bezier_coeffs(q)
        for r in (1, 2):
            left = poly_eval(poly_diff(cp, r), 1) / hL**r
            right = poly_eval(poly_diff(cq, r), 0) / hR**r
            assert left == right


def test_spot_cubic_circle_error():
    lam = 4 * (math.sqrt(2) - 1) / 3
    pts = [(1, 0), (1, lam), (lam, 1), (0, 1)]

    def f(x):
        b = [(1 - x) ** 3, 3 * x * (1 - x) ** 2, 3 * x * x * (1 - x), x**3]
        px = sum(pts[k][0] * b[k] for k in range(4))
        py = sum(pts[k][1] * b[k] for k in range(4))
        return px**2 + py**2 - 1

    grid = max(abs(f(k / 20)) for k in range(21))
    assert round(grid, 8) == 0.00054259  # Benítez Problema 5
    exact = 17 / 54 - 2 * math.sqrt(2) / 9
    fine = max(abs(f(k / 4000)) for k in range(4001))
    assert grid < fine <= exact + 1e-15 and exact - fine < 1e-9
    assert abs(f(0.5 - math.sqrt(3) / 6) - exact) < 1e-12


def rational_coeffs(points, weights):
    num = bezier_coeffs([w * p for w, p in zip(weights, points)])
    den = bezier_coeffs(list(weights))
    return num, den


def quotient_derivs(num, den, x):
    """Value, first and second derivative of num/den at x (exact)."""
    N = [poly_eval(poly_diff(num, r), x) for r in range(3)]
    D = [poly_eval(poly_diff(den, r), x) for r in range(3)]
    d1 = (D[0] * N[1] - D[1] * N[0]) / D[0] ** 2
    d2 = (N[2] - 2 * D[1] * d1 - D[2] * N[0] / D[0]) / D[0]
    return N[0] / D[0], d1, d2


def test_spot_rational_endpoint_tangent():
    for _ in range(10):
        n = RNG.randint(1, 8)
        w = [F(RNG.randint(1, 9), RNG.randint(1, 5)) for _ in range(n + 1)]
        for coord in range(2):
            P = [rand_frac() for _ in range(n + 1)]
            num, den = rational_coeffs(P, w)
            _, d1, _ = quotient_derivs(num, den, 0)
            assert d1 == w[1] / w[0] * n * (P[1] - P[0])
            _, d1, _ = quotient_derivs(num, den, 1)
            assert d1 == w[n - 1] / w[n] * n * (P[n] - P[n - 1])


def test_spot_rational_endpoint_curvature():
    for _ in range(10):
        n = RNG.randint(2, 7)
        w = [F(RNG.randint(1, 9), RNG.randint(1, 5)) for _ in range(n + 1)]
        a, h, p = F(RNG.randint(1, 9), RNG.randint(1, 5)), F(RNG.randint(1, 9), RNG.randint(1, 5)), rand_frac()
        X = [F(0), a, p] + [rand_frac() for _ in range(n - 2)]
        Y = [F(0), F(0), h] + [rand_frac() for _ in range(n - 2)]
        _, x1, x2 = quotient_derivs(*rational_coeffs(X, w), 0)
        _, y1, y2 = quotient_derivs(*rational_coeffs(Y, w), 0)
        k2 = (x1 * y2 - y1 * x2) ** 2 / (x1**2 + y1**2) ** 3
        assert k2 == (w[0] * w[2] / w[1] ** 2 * F(n - 1, n) * h / a**2) ** 2


def rational_point(P, w, x):
    n = len(P) - 1
    return sum(w[k] * P[k] * B(k, n, x) for k in range(n + 1)) / sum(w[k] * B(k, n, x) for k in range(n + 1))


def test_spot_rational_reparametrization():
    for _ in range(10):
        n = RNG.randint(1, 8)
        w = [F(RNG.randint(1, 9), RNG.randint(1, 5)) for _ in range(n + 1)]
        P = [rand_frac() for _ in range(n + 1)]
        b, u = F(RNG.randint(1, 9), RNG.randint(1, 5)), rand_unit()
        assert rational_point(P, [b**k * w[k] for k in range(n + 1)], u) == rational_point(P, w, b * u / ((1 - u) + b * u))


def test_spot_rational_derivatives_leibniz():
    for _ in range(5):
        n = RNG.randint(1, 4)
        w = [F(RNG.randint(1, 9), RNG.randint(1, 5)) for _ in range(n + 1)]
        P = [rand_frac() for _ in range(n + 1)]
        x = rand_unit()
        num, den = rational_coeffs(P, w)
        val, d1, d2 = quotient_derivs(num, den, x)
        pd = [poly_eval(poly_diff(num, r), x) for r in range(3)]
        wd = [poly_eval(poly_diff(den, r), x) for r in range(3)]
        assert d1 == (pd[1] - wd[1] * val) / wd[0]
        assert d2 == (pd[2] - 2 * wd[1] * d1 - wd[2] * val) / wd[0]
        lib = rational.rational_derivatives(P, w, x, 2)
        assert lib[1] == d1 and lib[2] == d2


def test_spot_rational_quarter_circle():
    for _ in range(20):
        x = rand_frac()
        px = rational_point([F(1), F(1), F(0)], [1, 1, 2], x)
        py = rational_point([F(0), F(1), F(1)], [1, 1, 2], x)
        assert px**2 + py**2 == 1 and (px, py) == ((1 - x * x) / (1 + x * x), 2 * x / (1 + x * x))


def test_spot_circular_arc_length():
    for _ in range(20):
        m = F(RNG.randint(1, 170), 100)  # tan(theta/4) in (0, 1.7): then 1 + 2 cos(theta/2) > 0
        c, s = (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)  # exact cos and sin of theta/2
        P0, H1 = (c, -s), (F(1), F(0))  # H1 = cos(theta/2) * P1, the homogeneous middle point
        Q1 = tuple((P0[k] + 2 * H1[k]) / (1 + 2 * c) for k in range(2))  # elevated and projected
        e2 = (Q1[0] - P0[0]) ** 2 + (Q1[1] - P0[1]) ** 2
        assert e2 == (2 * s / (1 + 2 * c)) ** 2 and 1 + 2 * c > 0
        assert (Q1[0] - P0[0]) * P0[0] + (Q1[1] - P0[1]) * P0[1] == 0  # tangent to the circle
    near = 2 * math.sin(2 * math.pi / 3 - 1e-6) / (1 + 2 * math.cos(2 * math.pi / 3 - 1e-6))
    assert near > 1e5  # e grows without bound as theta -> 240 degrees


def test_spot_full_circle_degree5():
    P, w = rational.full_circle_degree5()
    xs, ys, ws = [F(int(p[0])) for p in P], [F(int(p[1])) for p in P], [F(str(v)) for v in w]
    quadrants = set()
    for k in range(200):
        x = F(k, 199)
        px, py = rational_point(xs, ws, x), rational_point(ys, ws, x)
        assert px**2 + py**2 == 1
        quadrants.add((px > 0, py > 0))
    assert len(quadrants) == 4


def test_spot_bspline_basis_example():
    U = [1, 2, 4, 5, 7, 9, 11]
    printed = S._text_example_4_1()
    for (i, d), pieces in printed.items():
        for (a, b), expr in pieces:
            x = in_span(a, b)
            assert cox_de_boor(i, d, U, x) == F(str(expr.subs(S.t, sympy.Rational(x.numerator, x.denominator))))


def test_spot_bspline_derivative_recurrence():
    U = [1, 2, 4, 5, 7, 9, 11]
    for d in (1, 2, 3):
        for i in range(len(U) - d - 1):
            for _ in range(3):
                x = in_span(U[i], U[i + d + 1])
                if x in U:
                    continue
                rhs = F(d, U[i + d] - U[i]) * cox_de_boor(i, d - 1, U, x) - F(d, U[i + d + 1] - U[i + 1]) * cox_de_boor(i + 1, d - 1, U, x)
                assert bspline.basis_derivative(i, d, U, sympy.Rational(x.numerator, x.denominator)) == rhs


def test_spot_bspline_partition_of_unity():
    U = [1, 2, 4, 5, 7, 9, 11]
    for d in range(3):
        m = len(U) - 1
        x = in_span(U[d], U[m - d])
        assert sum(cox_de_boor(k, d, U, x) for k in range(m - d)) == 1
    assert sum(cox_de_boor(k, 2, U, F(3, 2)) for k in range(4)) == F(1, 12) != 1


def test_spot_boehm_knot_insertion():
    U, d = [0, 0, 0, 1, 3, 3, 3], 2
    for th in (F(2), F(1), F(1, 2), F(5, 2)):
        s = max(k for k in range(len(U) - 1) if U[k] <= th < U[k + 1])
        pts = [rand_frac() for _ in range(4)]
        alpha = {i: (th - U[i]) / F(U[i + d] - U[i]) for i in range(s - d + 1, s + 1)}
        new = pts[: s - d + 1] + [(1 - alpha[i]) * pts[i - 1] + alpha[i] * pts[i] for i in range(s - d + 1, s + 1)] + pts[s:]
        newU = U[: s + 1] + [th] + U[s + 1 :]
        for _ in range(5):
            x = in_span(0, 3)
            assert bspline_point(new, newU, d, x) == bspline_point(pts, U, d, x)


def test_spot_de_boor_cox_de_boor():
    U, d = [1, 2, 4, 5, 7, 9, 11], 2
    for _ in range(10):
        pts = [rand_frac() for _ in range(4)]
        x = in_span(4, 7)
        r = 2 if x < 5 else 3
        level = {i: pts[i] for i in range(r - d, r + 1)}
        for j in range(1, d + 1):
            level = {i: (1 - (x - U[i]) / F(U[i + d - j + 1] - U[i])) * level[i - 1] + (x - U[i]) / F(U[i + d - j + 1] - U[i]) * level[i] for i in range(r - d + j, r + 1)}
        assert level[r] == bspline_point(pts, U, d, x)
    ex = [F(-4), F(-2), F(1), F(3)], [F(-1), F(1), F(3), F(1)]
    assert (bspline_point(ex[0], U, d, F(17, 4)), bspline_point(ex[1], U, d, F(17, 4))) == (F(-37, 16), F(2, 3))


def test_spot_nurbs_circle():
    U = [0, 0, 0, F(1, 4), F(1, 2), F(1, 2), F(3, 4), 1, 1, 1]
    P = [(1, 0), (1, 1), (-1, 1), (-1, 0), (-1, -1), (1, -1), (1, 0)]
    w = [1, F(1, 2), F(1, 2), 1, F(1, 2), F(1, 2), 1]
    for _ in range(30):
        x = rand_unit()
        W = sum(w[k] * cox_de_boor(k, 2, U, x) for k in range(7))
        px = sum(w[k] * P[k][0] * cox_de_boor(k, 2, U, x) for k in range(7)) / W
        py = sum(w[k] * P[k][1] * cox_de_boor(k, 2, U, x) for k in range(7)) / W
        assert px**2 + py**2 == 1


def test_every_derivation_has_a_spot_check():
    spot = {name[len("test_spot_"):] for name in globals() if name.startswith("test_spot_")}
    aliases = {"derivative_forms": ["bernstein_derivative_ratio", "bernstein_second_derivative", "bernstein_derivative_difference"]}
    covered = set()
    for key in spot:
        covered.update(aliases.get(key, []))
        covered.update(name for name in NAMES if name == key or name == f"bernstein_{key}" or name.endswith(key))
    assert set(NAMES) <= covered, set(NAMES) - covered


# ----------------------------------------------------------------------------------------------
# the checks can fail: wrong formulas (often the texts' misprints) do not verify
# ----------------------------------------------------------------------------------------------

n_, i_, t_ = S.n, S.i, S.t
N_pos = sympy.Symbol("n", integer=True, positive=True)
w0, w1, w2 = sympy.symbols("w0 w1 w2", positive=True)
x0, y0, x1, y1 = sympy.symbols("x0 y0 x1 y1", real=True)
a_, h_ = sympy.symbols("a h", positive=True)

WRONG = {
    "recurrence with B_{i+1}": lambda: S.bernstein_recurrence((1 - t_) * S.bernstein_expr(i_, n_ - 1) + t_ * S.bernstein_expr(i_ + 1, n_ - 1)),
    "sum equal to t": lambda: S.bernstein_partition_of_unity(t_, degrees=[1, 2]),
    "(t - 1) factor": lambda: S.bernstein_nonnegativity(sympy.binomial(n_, i_) * t_**i_ * (t_ - 1) ** (n_ - i_)),
    "no symmetry": lambda: S.bernstein_symmetry(S.bernstein_expr(i_, n_)),
    "(1.2) with i + nt": lambda: S.bernstein_derivative_ratio((i_ + n_ * t_) / (t_ * (1 - t_)) * S.bernstein_expr(i_, n_)),
    "(1.3) with 2i(n+1)t": lambda: S.bernstein_second_derivative((i_ * (i_ - 1) - 2 * i_ * (n_ + 1) * t_ + n_ * (n_ - 1) * t_**2) / (t_**2 * (1 - t_) ** 2) * S.bernstein_expr(i_, n_)),
    "(1.4) with a sum": lambda: S.bernstein_derivative_difference(n_ * (S.bernstein_expr(i_ - 1, n_ - 1) + S.bernstein_expr(i_, n_ - 1))),
    "maximum at (k+1)/(n+1)": lambda: S.bernstein_maximum((sympy.Symbol("k", integer=True, positive=True) + 1) / (sympy.Symbol("k", integer=True, positive=True) + sympy.Symbol("m", integer=True, positive=True) + 1)),
    "integral 1/n": lambda: S.bernstein_integral(1 / n_),
    "Bensid's printed cubic M": lambda: S.power_basis_matrix(lambda n: S._BENSID_CUBIC_M, degrees=[3]),
    "de Casteljau with 1 - t and t swapped": lambda: S.de_casteljau_lemma(lambda P, x: bezier_module.de_casteljau_levels(P, 1 - x), degrees=[2]),
    "subdivision returning the points": lambda: S.bezier_subdivision(lambda P, a: (P, P), degrees=[2]),
    "elevation repeating the last point": lambda: S.bezier_degree_elevation(lambda P: list(P) + [P[-1]], degrees=[2]),
    "derivative factor n^r": lambda: S.bezier_derivatives(lambda n, r: n**r, degrees=[3]),
    "integral without 1/(n+1)": lambda: S.integral_coefficients(lambda p: [0] + [sum(p[:k]) for k in range(1, len(p) + 1)], degrees=[2]),
    "end curvature without (n-1)/n": lambda: S.bezier_endpoint_curvature(h_ / a_**2),
    "C¹ joint ignoring the lengths": lambda: S.bezier_joint_continuity((2 * sympy.Symbol("p_n", real=True) - sympy.Symbol("p_n1", real=True), sympy.Symbol("p_n2", real=True))),
    "lambda = 0.55": lambda: S.cubic_circle_error(sympy.Rational(55, 100)),
    "Bensid's tangent w1/w2": lambda: S.rational_endpoint_tangent(w1 / w2 * N_pos * sympy.Matrix([x1 - x0, y1 - y0])),
    "rational curvature without the weights": lambda: S.rational_endpoint_curvature((N_pos - 1) / N_pos * h_ / a_**2),
    "weights times b^(2i)": lambda: S.rational_reparametrization(lambda w, b: [wi * b ** (2 * k) for k, wi in enumerate(w)], degrees=[2]),
    "Leibniz without binomials": lambda: S.rational_derivatives_leibniz(lambda r, j: 1, degrees=[2], orders=2),
    "quarter circle with weights 1, 1, 1": lambda: S.rational_quarter_circle([1, 1, 1]),
    "arc with middle weight 1": lambda: S.circular_arc_length(sympy.Integer(1)),
    "degree-5 circle with unit weights": lambda: S.full_circle_degree5(weights=[1] * 6),
    "basis formula with /6 for /8": lambda: S.bspline_basis_example({**S._text_example_4_1(), (2, 2): [((4, 5), (t_ - 4) ** 2 / 3), ((5, 7), (7 - t_) * (t_ - 4) / 6 + (t_ - 5) * (9 - t_) / 6), ((7, 9), (9 - t_) ** 2 / 8)]}),
    "derivative factor d + 1": lambda: S.bspline_derivative_recurrence(lambda d: d + 1, degrees=[2]),
    "partition of unity on every span (Bensid §4.3.4)": lambda: S.bspline_partition_of_unity(lambda d, m: range(0, m)),
    "Boehm with t_{i+d-1} (the proof's misprint)": lambda: S.boehm_knot_insertion(lambda th, U, k, d: (th - U[k]) / (U[k + d - 1] - U[k]), inserted=[2]),
    "de Boor with t_{i+d+1}": lambda: S.de_boor_cox_de_boor(lambda x, U, i, j, d: (x - U[i]) / (U[i + d + 1] - U[i])),
    "NURBS circle with unit weights": lambda: S.nurbs_circle((nurbs.circle()[0], [1] * 7, nurbs.circle()[2])),
}


@pytest.mark.parametrize("label", list(WRONG))
def test_wrong_formula_does_not_verify(label):
    assert WRONG[label]().verify() is False


def test_printed_nurbs_points_with_corrected_knots_do_not_verify():
    P = [(1, 1), (-1, 1), (-1, 0), (-1, -1), (1, -1), (1, 0), (1, 1)]
    w = [1, F(1, 2), F(1, 2), 1, F(1, 2), F(1, 2), 1]
    U = [0, 0, 0, F(1, 4), F(1, 2), F(1, 2), F(3, 4), 1, 1, 1]
    assert S.nurbs_circle((P, w, U)).verify() is False
