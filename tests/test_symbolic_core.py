"""course_lib.symbolic.core: the Derivation class, Table and their LaTeX and Markdown."""

from __future__ import annotations

import pytest
import sympy

from course_lib import symbolic as S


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
