"""The symbolic derivations of course_lib.symbolic as a package: every derivation verifies, prints,
is listed under its topic and has a spot check (in tests/test_symbolic_<topic>.py: the identity at
random exact values computed independently, so that a vacuous check could not pass); key
derivations rebuilt with a wrong formula (often a text's misprint) fail to verify. The Derivation
class is tested in tests/test_symbolic_core.py.
"""

from __future__ import annotations

import pathlib
import re
from fractions import Fraction as F

import pytest
import sympy
from symbolic_support import NAMES, built

from course_lib import bezier as bezier_module
from course_lib import nurbs
from course_lib import symbolic as S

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
        "bernstein_recurrence",
        "bernstein_partition_of_unity",
        "bernstein_nonnegativity",
        "bernstein_symmetry",
        "bernstein_derivative_ratio",
        "bernstein_second_derivative",
        "bernstein_derivative_difference",
        "bernstein_maximum",
        "bernstein_integral",
        "explicit_curve",
        "bezier_endpoint_curvature",
        "bezier_joint_continuity",
        "rational_endpoint_tangent",
        "rational_endpoint_curvature",
        "rational_reparametrization",
    ]
    for name in general:
        assert built(name).scope == "general n", name
    for name in [
        "casteljau_matrix_power",
        "power_basis_matrix",
        "de_casteljau_lemma",
        "bezier_subdivision",
        "bezier_degree_elevation",
        "bezier_derivatives",
        "integral_coefficients",
    ]:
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
# every derivation has a spot check
# ----------------------------------------------------------------------------------------------


def test_every_derivation_has_a_spot_check():
    spot = set()
    for path in pathlib.Path(__file__).parent.glob("test_symbolic_*.py"):
        spot |= {
            name[len("test_spot_") :]
            for name in re.findall(r"^def (test_spot_\w+)", path.read_text(), re.MULTILINE)
        }
    aliases = {
        "derivative_forms": [
            "bernstein_derivative_ratio",
            "bernstein_second_derivative",
            "bernstein_derivative_difference",
        ]
    }
    covered = set()
    for key in spot:
        covered.update(aliases.get(key, []))
        covered.update(
            name
            for name in NAMES
            if name == key or name == f"bernstein_{key}" or name.endswith(key)
        )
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
    "recurrence with B_{i+1}": lambda: S.bernstein_recurrence(
        (1 - t_) * S.bernstein_expr(i_, n_ - 1) + t_ * S.bernstein_expr(i_ + 1, n_ - 1)
    ),
    "sum equal to t": lambda: S.bernstein_partition_of_unity(t_, degrees=[1, 2]),
    "(t - 1) factor": lambda: S.bernstein_nonnegativity(
        sympy.binomial(n_, i_) * t_**i_ * (t_ - 1) ** (n_ - i_)
    ),
    "no symmetry": lambda: S.bernstein_symmetry(S.bernstein_expr(i_, n_)),
    "(1.2) with i + nt": lambda: S.bernstein_derivative_ratio(
        (i_ + n_ * t_) / (t_ * (1 - t_)) * S.bernstein_expr(i_, n_)
    ),
    "(1.3) with 2i(n+1)t": lambda: S.bernstein_second_derivative(
        (i_ * (i_ - 1) - 2 * i_ * (n_ + 1) * t_ + n_ * (n_ - 1) * t_**2)
        / (t_**2 * (1 - t_) ** 2)
        * S.bernstein_expr(i_, n_)
    ),
    "(1.4) with a sum": lambda: S.bernstein_derivative_difference(
        n_ * (S.bernstein_expr(i_ - 1, n_ - 1) + S.bernstein_expr(i_, n_ - 1))
    ),
    "maximum at (k+1)/(n+1)": lambda: S.bernstein_maximum(
        (sympy.Symbol("k", integer=True, positive=True) + 1)
        / (
            sympy.Symbol("k", integer=True, positive=True)
            + sympy.Symbol("m", integer=True, positive=True)
            + 1
        )
    ),
    "integral 1/n": lambda: S.bernstein_integral(1 / n_),
    "Bensid's printed cubic M": lambda: S.power_basis_matrix(
        lambda n: S.bernstein.BENSID_CUBIC_M, degrees=[3]
    ),
    "de Casteljau with 1 - t and t swapped": lambda: S.de_casteljau_lemma(
        lambda P, x: bezier_module.de_casteljau_levels(P, 1 - x), degrees=[2]
    ),
    "subdivision returning the points": lambda: S.bezier_subdivision(
        lambda P, a: (P, P), degrees=[2]
    ),
    "elevation repeating the last point": lambda: S.bezier_degree_elevation(
        lambda P: list(P) + [P[-1]], degrees=[2]
    ),
    "derivative factor n^r": lambda: S.bezier_derivatives(lambda n, r: n**r, degrees=[3]),
    "integral without 1/(n+1)": lambda: S.integral_coefficients(
        lambda p: [0] + [sum(p[:k]) for k in range(1, len(p) + 1)], degrees=[2]
    ),
    "end curvature without (n-1)/n": lambda: S.bezier_endpoint_curvature(h_ / a_**2),
    "C¹ joint ignoring the lengths": lambda: S.bezier_joint_continuity(
        (
            2 * sympy.Symbol("p_n", real=True) - sympy.Symbol("p_n1", real=True),
            sympy.Symbol("p_n2", real=True),
        )
    ),
    "lambda = 0.55": lambda: S.cubic_circle_error(sympy.Rational(55, 100)),
    "Bensid's tangent w1/w2": lambda: S.rational_endpoint_tangent(
        w1 / w2 * N_pos * sympy.Matrix([x1 - x0, y1 - y0])
    ),
    "rational curvature without the weights": lambda: S.rational_endpoint_curvature(
        (N_pos - 1) / N_pos * h_ / a_**2
    ),
    "weights times b^(2i)": lambda: S.rational_reparametrization(
        lambda w, b: [wi * b ** (2 * k) for k, wi in enumerate(w)], degrees=[2]
    ),
    "Leibniz without binomials": lambda: S.rational_derivatives_leibniz(
        lambda r, j: 1, degrees=[2], orders=2
    ),
    "quarter circle with weights 1, 1, 1": lambda: S.rational_quarter_circle([1, 1, 1]),
    "arc with middle weight 1": lambda: S.circular_arc_length(sympy.Integer(1)),
    "degree-5 circle with unit weights": lambda: S.full_circle_degree5(weights=[1] * 6),
    "basis formula with /6 for /8": lambda: S.bspline_basis_example(
        {
            **S.bspline.example_4_1_as_printed(),
            (2, 2): [
                ((4, 5), (t_ - 4) ** 2 / 3),
                ((5, 7), (7 - t_) * (t_ - 4) / 6 + (t_ - 5) * (9 - t_) / 6),
                ((7, 9), (9 - t_) ** 2 / 8),
            ],
        }
    ),
    "derivative factor d + 1": lambda: S.bspline_derivative_recurrence(
        lambda d: d + 1, degrees=[2]
    ),
    "partition of unity on every span (Bensid §4.3.4)": lambda: S.bspline_partition_of_unity(
        lambda d, m: range(m)
    ),
    "Boehm with t_{i+d-1} (the proof's misprint)": lambda: S.boehm_knot_insertion(
        lambda th, U, k, d: (th - U[k]) / (U[k + d - 1] - U[k]), inserted=[2]
    ),
    "de Boor with t_{i+d+1}": lambda: S.de_boor_cox_de_boor(
        lambda x, U, i, j, d: (x - U[i]) / (U[i + d + 1] - U[i])
    ),
    "NURBS circle with unit weights": lambda: S.nurbs_circle(
        (nurbs.circle()[0], [1] * 7, nurbs.circle()[2])
    ),
}


@pytest.mark.parametrize("label", list(WRONG))
def test_wrong_formula_does_not_verify(label):
    assert WRONG[label]().verify() is False


def test_printed_nurbs_points_with_corrected_knots_do_not_verify():
    P = [(1, 1), (-1, 1), (-1, 0), (-1, -1), (1, -1), (1, 0), (1, 1)]
    w = [1, F(1, 2), F(1, 2), 1, F(1, 2), F(1, 2), 1]
    U = [0, 0, 0, F(1, 4), F(1, 2), F(1, 2), F(3, 4), 1, 1, 1]
    assert S.nurbs_circle((P, w, U)).verify() is False


def test_the_package_keeps_the_names_of_the_single_module():
    assert all(hasattr(S, name) for name in S.__all__)
    assert set(S.TOPICS) == {"bernstein", "bezier", "rational", "bspline"}
    # the names the benchmarks and older tests used
    aliases = {
        "_bpoly": S.common.bernstein_poly,
        "_BENSID_CUBIC_M": S.bernstein.BENSID_CUBIC_M,
        "_text_example_4_1": S.bspline.example_4_1_as_printed,
    }
    assert all(getattr(S, alias) is target for alias, target in aliases.items())
