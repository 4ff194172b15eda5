r"""Symbolic derivations of the course: every identity of the three texts derived by sympy.

Each public function builds one :class:`Derivation`: a title, the seed section it comes from, the
list of intermediate expressions a student should see, and a *check*, the last step of the proof,
an expression that must reduce to 0 (or a boolean that must be true). :meth:`Derivation.verify`
reduces the check with exact algebra (expand, powsimp, cancel, combsimp; ``simplify`` only as a last
resort) and returns True or False; it never falls back on floating point.

Scope. An identity proved with a symbolic degree :math:`n` (and symbolic index :math:`i`,
parameter :math:`t`, points and weights) has scope ``"general n"``. When sympy cannot handle the
general case the identity is checked for every degree of a range, with symbolic points, weights and
parameters, and the check is the conjunction over the range (scope ``"n = 1..8"`` by default; the
functions take a ``degrees`` argument to change the range).

Derivations about an algorithm run the course's own implementation on symbolic input (for example
:func:`course_lib.bezier.de_casteljau_levels` on symbolic control points), so they also check the
library. Most derivations take an optional argument with the formula or data under test (the
correct one by default): passing a wrong formula, for example a text's misprint, gives a derivation
whose :meth:`~Derivation.verify` is False.

Symbols. The general-n derivations use the module symbols :data:`t` (parameter), :data:`n` and
:data:`i` (non-negative integers); the symbols of the other derivations are named in their
docstrings and can be rebuilt with ``sympy.Symbol(name, **assumptions)``.

Sources: Notes §2.2–§2.13, Benítez §4, §5.3 and Problema 5, Bensid chapitres 1–6.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from importlib import import_module

import numpy as np
import sympy
from sympy import Rational, binomial, factorial

from ._validate import Q, as_count

__all__ = [
    "Derivation",
    "Table",
    "all_derivations",
    "TOPICS",
    "EXAMPLE_4_1_KNOTS",
    "bernstein_expr",
    "t",
    "n",
    "i",
    # Bernstein polynomials
    "bernstein_recurrence",
    "bernstein_partition_of_unity",
    "bernstein_nonnegativity",
    "bernstein_symmetry",
    "bernstein_derivative_ratio",
    "bernstein_second_derivative",
    "bernstein_derivative_difference",
    "bernstein_maximum",
    "bernstein_integral",
    "casteljau_matrix_power",
    "power_basis_matrix",
    # Bézier curves
    "de_casteljau_lemma",
    "bezier_subdivision",
    "bezier_degree_elevation",
    "bezier_derivatives",
    "integral_coefficients",
    "explicit_curve",
    "bezier_endpoint_curvature",
    "bezier_joint_continuity",
    "cubic_circle_error",
    # rational Bézier curves
    "rational_endpoint_tangent",
    "rational_endpoint_curvature",
    "rational_reparametrization",
    "rational_derivatives_leibniz",
    "rational_quarter_circle",
    "circular_arc_length",
    "full_circle_degree5",
    # B-splines and NURBS
    "bspline_basis_example",
    "bspline_derivative_recurrence",
    "bspline_partition_of_unity",
    "boehm_knot_insertion",
    "de_boor_cox_de_boor",
    "nurbs_circle",
]

#: The curve parameter of every derivation.
t = sympy.Symbol("t")
#: The degree of the general-n derivations (a non-negative integer).
n = sympy.Symbol("n", integer=True, nonnegative=True)
#: The index of the general-n derivations (a non-negative integer).
i = sympy.Symbol("i", integer=True, nonnegative=True)

_k = sympy.Symbol("k", integer=True, nonnegative=True)
_j = sympy.Symbol("j", integer=True, nonnegative=True)
_z = sympy.Symbol("z")
_ZERO = sympy.Integer(0)
_ONE = sympy.Integer(1)
_DEFAULT_DEGREES = range(1, 9)
_LATEX_LIMIT = 1500


def _lib(name: str):
    """The course module ``course_lib.<name>`` (imported when a derivation needs it)."""
    return import_module(f"course_lib.{name}")


# ----------------------------------------------------------------------------------------------
# reduction of checks
# ----------------------------------------------------------------------------------------------


def _cancel_bases(e):
    """Cancel the base of every power with a non-integer exponent (``((1-t)(1 + t/(1-t)))^n -> 1``)."""
    return e.replace(
        lambda x: isinstance(x, sympy.Pow) and not x.exp.is_Integer and (x.base.is_Add or x.base.is_Mul),
        lambda x: sympy.Pow(sympy.cancel(x.base), x.exp),
    )


def _stage_powsimp(e):
    """Combine powers of the same base (before expanding), then expand."""
    return sympy.expand(sympy.powsimp(e, combine="exp"))


def _stage_expand_powsimp(e):
    """Expand, combine powers of the same base, expand again."""
    return sympy.expand(sympy.powsimp(sympy.expand(e), combine="exp"))


def _stage_bases(e):
    """Combine powers with the same exponent and cancel their bases (``(1-t)^n (1 + t/(1-t))^n -> 1``)."""
    return _stage_expand_powsimp(_cancel_bases(sympy.powsimp(e, force=True)))


def _needs_simplify(e) -> bool:
    """True when the cheaper stages cannot be conclusive: absolute values, trigonometric, exponential
    or logarithmic functions, or roots (non-integer rational exponents)."""
    if e.has(sympy.Abs, sympy.sign, sympy.Piecewise, sympy.exp, sympy.log, sympy.sin, sympy.cos, sympy.tan):
        return True
    return any(p.exp.is_Rational and not p.exp.is_Integer for p in e.atoms(sympy.Pow))


def _reductions(e):
    """Candidate reductions of e, cheapest first (generated lazily)."""
    yield sympy.expand(e)
    for start in (_stage_powsimp(e), _stage_expand_powsimp(e)):
        yield start
        b = _stage_bases(start)
        yield b
        c = sympy.combsimp(b)
        yield c
        yield sympy.cancel(_stage_expand_powsimp(c))
    if _needs_simplify(e) and sympy.count_ops(e) <= 4000:
        yield sympy.simplify(e)


def _is_zero(e) -> bool:
    """True when the expression is proved to be 0 by exact reductions, tried from cheap to costly."""
    e = sympy.sympify(e)
    if e == 0:
        return True
    if e.is_number:
        e = sympy.expand(e)
        if e == 0:
            return True
        if e.is_algebraic:
            x = sympy.Dummy("x")
            try:
                return sympy.minimal_polynomial(e, x) == x
            except (NotImplementedError, sympy.polys.polyerrors.PolynomialError):
                pass
        return sympy.simplify(e) == 0
    expanded = sympy.expand(e)
    if expanded.is_polynomial():
        return expanded == 0  # the expanded form of a polynomial is canonical
    if expanded.is_rational_function():
        return sympy.cancel(expanded) == 0  # and so is the cancelled form of a rational function
    return any(r == 0 for r in _reductions(e))


def _is_nonzero(e) -> bool:
    """True when the expression is proved to be non-zero (a non-zero canonical rational function)."""
    e = sympy.cancel(sympy.expand(sympy.sympify(e)))
    if e.is_number:
        return e.is_zero is False
    if e.is_zero is False:
        return True
    if e.is_rational_function() and not e.atoms(sympy.Function):
        return e != 0
    return False


def _sign_holds(rel) -> bool:
    d = sympy.sympify(rel.lhs - rel.rhs)
    ops = {
        sympy.StrictLessThan: ("is_negative",),
        sympy.LessThan: ("is_nonpositive",),
        sympy.StrictGreaterThan: ("is_positive",),
        sympy.GreaterThan: ("is_nonnegative",),
    }
    (attr,) = ops[type(rel)]
    for candidate in (d, _cancel_bases(d).rewrite(sympy.factorial), sympy.cancel(sympy.expand(d)), sympy.factor(d), sympy.simplify(d)):
        value = getattr(candidate, attr)
        if value is not None:
            return bool(value)
    return False


def _holds(check) -> bool:
    """Decide a check: 0-expression, equation, inequality, conjunction, matrix or tuple of them."""
    if check is True or check is sympy.true:
        return True
    if check is False or check is sympy.false or check is None:
        return False
    if isinstance(check, np.ndarray):
        return all(_holds(v) for v in check.ravel())
    if isinstance(check, (list, tuple, sympy.Tuple)):
        return all(_holds(v) for v in check)
    if isinstance(check, sympy.MatrixBase):
        return all(_is_zero(v) for v in check)
    if isinstance(check, sympy.And):
        return all(_holds(a) for a in check.args)
    if isinstance(check, sympy.Or):
        return any(_holds(a) for a in check.args)
    if isinstance(check, sympy.Equality):
        lhs, rhs = check.lhs, check.rhs
        if lhs == rhs:
            return True
        if isinstance(lhs, sympy.MatrixBase) or isinstance(rhs, sympy.MatrixBase):
            return all(_is_zero(v) for v in (sympy.Matrix(lhs) - sympy.Matrix(rhs)))
        return _is_zero(lhs - rhs)
    if isinstance(check, sympy.Unequality):
        return _is_nonzero(check.lhs - check.rhs)
    if isinstance(check, (sympy.StrictLessThan, sympy.LessThan, sympy.StrictGreaterThan, sympy.GreaterThan)):
        return _sign_holds(check)
    if isinstance(check, (int, Fraction)) and not isinstance(check, bool):
        return check == 0
    if isinstance(check, sympy.Expr):
        return _is_zero(check)
    raise TypeError(f"A check must be a sympy expression, relation, boolean, matrix or tuple of them; got {check!r}.")


def _eq(lhs, rhs=0):
    """An unevaluated equation (so that the check shows what is being compared)."""
    lhs, rhs = sympy.sympify(lhs), sympy.sympify(rhs)
    if isinstance(lhs, sympy.MatrixBase) or isinstance(rhs, sympy.MatrixBase):
        return sympy.Eq(sympy.ImmutableMatrix(lhs), sympy.ImmutableMatrix(rhs), evaluate=False)
    return sympy.Eq(lhs, rhs, evaluate=False)


def _all(*conditions):
    """Conjunction of checks without evaluating them (a single condition is returned as it is)."""
    flat = []
    for c in conditions:
        if isinstance(c, (list, tuple)):
            flat.extend(c)
        else:
            flat.append(c)
    if len(flat) == 1:
        return flat[0]
    return sympy.And._from_args(tuple(flat))


# ----------------------------------------------------------------------------------------------
# LaTeX and Markdown
# ----------------------------------------------------------------------------------------------

# MathJax (the notebooks' renderer) reads \text{} literally apart from braces and $...$ math;
# braces are escaped, and the TeX comment character is spelled out.
_TEXT_ESCAPES = {"\\": "∖", "{": r"\{", "}": r"\}", "%": " percent"}


def _text(s: str) -> str:
    """Plain text for a LaTeX ``\\text{}`` block; ``$...$`` segments are kept as inline math."""
    parts = str(s).split("$")
    out = []
    for k, part in enumerate(parts):
        if k % 2:
            out.append("$" + part + "$")
        else:
            out.append("".join(_TEXT_ESCAPES.get(c, c) for c in part))
    return r"\text{" + "".join(out) + "}"


def _latex(obj) -> str:
    """LaTeX of a step or a check; very long expressions are summarised."""
    if isinstance(obj, str):
        return _text(obj)
    if isinstance(obj, np.ndarray):
        obj = sympy.ImmutableMatrix(obj.tolist()) if obj.ndim == 2 else sympy.ImmutableMatrix([list(obj)])
    if isinstance(obj, (list, tuple)):
        obj = sympy.Tuple(*obj)
    if obj is True or obj is False:
        obj = sympy.true if obj else sympy.false
    text = sympy.latex(obj)
    if len(text) > _LATEX_LIMIT and not isinstance(obj, Table):
        size = len(sympy.Add.make_args(obj)) if isinstance(obj, sympy.Expr) else None
        what = f"{size}-term expression" if size else "long expression"
        return _text(f"[{what}; {len(text)} characters of LaTeX, not shown]")
    return text


class Table(sympy.Tuple):
    """A table for a derivation step: the first row holds the column names, the others sympy objects.

    It prints as a LaTeX array.

    Examples
    --------
    >>> import sympy
    >>> print(sympy.latex(Table(("x", "square"), (2, 4))))
    \\begin{array}{ll}\\text{x} & \\text{square} \\\\ \\hline 2 & 4\\end{array}
    """

    def __new__(cls, header, *rows):
        header = sympy.Tuple(*[sympy.Symbol(str(h)) for h in header])
        rows = [sympy.Tuple(*r) for r in rows]
        for k, row in enumerate(rows):
            if len(row) != len(header):
                raise ValueError(f"Every row of a Table must have {len(header)} entries like the header; row {k} has {len(row)}.")
        return super().__new__(cls, header, *rows)

    @property
    def header(self):
        return tuple(str(h) for h in self.args[0])

    @property
    def rows(self):
        return tuple(tuple(r) for r in self.args[1:])

    def _latex(self, printer):
        cols = "l" * len(self.args[0])
        head = " & ".join(r"\text{" + str(h) + "}" for h in self.args[0])
        body = r" \\ ".join(" & ".join(printer.doprint(v) for v in row) for row in self.args[1:])
        return r"\begin{array}{" + cols + "}" + head + r" \\ \hline " + body + r"\end{array}"


def _check_piece_latex(check) -> str:
    """One condition of a check: long zero-vector equations are summarised by their size."""
    if isinstance(check, sympy.Equality) and isinstance(check.lhs, sympy.MatrixBase) and isinstance(check.rhs, sympy.MatrixBase):
        if check.rhs.is_zero_matrix and len(check.lhs) > 4:
            return _text(f"the {len(check.lhs)} differences") + r"\;=\;0"
    if isinstance(check, sympy.Expr) and not isinstance(check, sympy.Equality):
        return _latex(check) + " = 0"
    return _latex(check)


def _check_latex(check) -> str:
    """The check as LaTeX: conjunctions with more than three cases are shown by their first case."""
    if isinstance(check, sympy.And) and len(check.args) > 3:
        first = check.args[0]
        return _check_piece_latex(first) + r"\quad" + _text(f"and {len(check.args) - 1} more conditions")
    if isinstance(check, sympy.And):
        return r"\;\wedge\;".join(_check_piece_latex(a) for a in check.args)
    return _check_piece_latex(check)


@dataclass(frozen=True)
class Derivation:
    r"""One derivation: the labelled steps of a proof and the check that ends it.

    Parameters
    ----------
    title : str
        E.g. ``"Bernstein recurrence"``.
    source : str
        Seed citation (CONTRIBUTING.md), e.g. ``"Bensid §1.2.1"``.
    steps : sequence of (str, object)
        The intermediate expressions a student should see, each with a label (stored as a tuple).
    check : sympy object or bool
        The last step of the proof: an expression that must reduce to 0, an equation, an inequality,
        a matrix that must be zero, ``True``, or a conjunction (``sympy.And``) of these.
    scope : str
        ``"general n"`` or the range of degrees checked, e.g. ``"n = 1..8"``.
    notes : sequence of str
        Plain remarks, in particular where a text states a formula wrongly (stored as a tuple).

    Examples
    --------
    >>> import sympy
    >>> x = sympy.Symbol("x")
    >>> d = Derivation("Square of a sum", "Notes §2.3", [("expand", sympy.expand((x + 1)**2))],
    ...                (x + 1)**2 - x**2 - 2*x - 1, "general n")
    >>> d.verify()
    True
    >>> print(d.as_markdown().splitlines()[0])
    ### Square of a sum
    """

    title: str
    source: str
    steps: tuple
    check: object
    scope: str
    notes: tuple = ()

    def __post_init__(self):
        for name in ("title", "source", "scope"):
            value = getattr(self, name)
            if not isinstance(value, str) or not value.strip():
                raise TypeError(f"Derivation {name} must be a non-empty string; got {value!r}.")
        if isinstance(self.steps, (str, bytes)):
            raise TypeError(f"Derivation steps must be a sequence of (label, expression) pairs; got the string {self.steps!r}.")
        steps = []
        for k, step in enumerate(self.steps):
            if not isinstance(step, (tuple, list)) or len(step) != 2 or not isinstance(step[0], str):
                raise TypeError(f"Derivation steps must be (label, expression) pairs; step {k} is {step!r}.")
            steps.append((step[0], step[1]))
        notes = (self.notes,) if isinstance(self.notes, str) else tuple(self.notes)
        for k, note in enumerate(notes):
            if not isinstance(note, str):
                raise TypeError(f"Derivation notes must be strings; note {k} is {note!r}.")
        object.__setattr__(self, "steps", tuple(steps))
        object.__setattr__(self, "notes", notes)

    def __repr__(self) -> str:
        return f"Derivation({self.title!r}, {self.source!r}, scope={self.scope!r}, {len(self.steps)} steps, {len(self.notes)} notes)"

    def verify(self) -> bool:
        """Reduce the check with exact algebra; True when it is proved (the result is cached)."""
        cached = self.__dict__.get("_verified")
        if cached is None:
            cached = bool(_holds(self.check))
            object.__setattr__(self, "_verified", cached)
        return cached

    def _repr_latex_(self) -> str:
        lines = [
            r"\textbf{" + _text(self.title)[6:-1] + "}",
            _text(f"Source: {self.source}") + r"\qquad " + _text(f"Scope: {self.scope}"),
        ]
        for k, (label, obj) in enumerate(self.steps, start=1):
            lines.append(_text(f"{k}. {label}:"))
            lines.append(r"\quad " + _latex(obj))
        mark = r"\;\checkmark" if self.verify() else r"\;\times\ \text{(not verified)}"
        lines.append(_text("Check:") + r"\quad " + _check_latex(self.check) + mark)
        for note in self.notes:
            for k, piece in enumerate(textwrap.wrap("Note: " + note, 100)):
                lines.append((r"\quad " if k else "") + _text(piece))
        return "$$\\begin{array}{l}\n" + " \\\\\n".join(lines) + "\n\\end{array}$$"

    def as_markdown(self) -> str:
        """The derivation as Markdown with LaTeX (title, source, scope, numbered steps, check, notes)."""
        out = [f"### {self.title}", "", f"*Source:* {self.source} · *Scope:* {self.scope}", ""]
        for k, (label, obj) in enumerate(self.steps, start=1):
            out.append(f"{k}. {label}")
            out.append("")
            out.append(f"   $$ {_latex(obj)} $$")
            out.append("")
        verdict = "✓ verified" if self.verify() else "✗ not verified"
        out.append(f"**Check:** $$ {_check_latex(self.check)} $$ {verdict}")
        for note in self.notes:
            out.append("")
            out.append(f"> **Note.** {note}")
        return "\n".join(out)

    def display(self):
        """Show the derivation in a notebook (LaTeX); print its Markdown outside IPython."""
        try:
            from IPython.display import Latex, display
        except ImportError:  # pragma: no cover - IPython is installed with the course
            print(self.as_markdown())
            return None
        display(Latex(self._repr_latex_()))
        return None


# ----------------------------------------------------------------------------------------------
# small helpers
# ----------------------------------------------------------------------------------------------


def bernstein_expr(i, n, x=None):
    r"""The Bernstein polynomial :math:`B_i^n(x) = \binom{n}{i} x^i (1-x)^{n-i}` as a sympy expression.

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
            raise TypeError(f"{name} must be an integer or a sympy expression; got {v!r} ({type(v).__name__}).")
    i, n = sympy.sympify(int(i) if isinstance(i, np.integer) else i), sympy.sympify(int(n) if isinstance(n, np.integer) else n)
    if i.is_Integer and n.is_Integer and not 0 <= i <= n:
        return _ZERO
    return binomial(n, i) * x**i * (1 - x) ** (n - i)


def _Bsym(i, n, x=None):
    """The symbol :math:`B_i^n(x)` for display."""
    x = t if x is None else x
    return sympy.Function(f"B_{{{sympy.latex(i)}}}^{{{sympy.latex(n)}}}")(x)


def _degrees(degrees, name="degrees", minimum=1):
    """Validate a range of degrees (integers >= minimum, via course_lib._validate.as_count); returns a
    sorted tuple of ints."""
    if isinstance(degrees, (str, bytes)) or not hasattr(degrees, "__iter__"):
        raise TypeError(f"{name} must be an iterable of integers; got {degrees!r} ({type(degrees).__name__}).")
    out = sorted({as_count(v, name, minimum=minimum) for v in degrees})
    if not out:
        raise ValueError(f"{name} must contain at least one degree; got an empty sequence.")
    return tuple(out)


def _scope(degrees) -> str:
    lo, hi = degrees[0], degrees[-1]
    if list(degrees) == list(range(lo, hi + 1)):
        return f"n = {lo}..{hi}" if hi > lo else f"n = {lo}"
    return "n = " + ", ".join(str(d) for d in degrees)


def _points(name: str, count: int, start: int = 0):
    """Symbols name0, name1, ... (real)."""
    return [sympy.Symbol(f"{name}{k}", real=True) for k in range(start, start + count)]


def _callable(f, name):
    if f is not None and not callable(f):
        raise TypeError(f"{name} must be a function (or None for the default); got {f!r} ({type(f).__name__}).")
    return f


def _expr(value, name):
    try:
        return sympy.sympify(value)
    except (sympy.SympifyError, TypeError):
        raise TypeError(f"{name} must be a sympy expression; got {value!r} ({type(value).__name__}).") from None


def _bsum(coeffs, deg, x=None):
    """:math:`\\sum_i c_i B_i^{deg}(x)` with explicit integers (expanded)."""
    x = t if x is None else x
    return sympy.expand(sum((c * bernstein_expr(k, deg, x) for k, c in enumerate(coeffs)), _ZERO))


def _solve_linear(expr, x):
    """The root of an expression linear in ``x`` (a = d expr/dx must not vanish)."""
    expr = sympy.expand(expr)
    a = sympy.diff(expr, x)
    return sympy.factor(sympy.cancel(-expr.subs(x, 0) / a))


def _pexpand(e):
    return sympy.expand(sympy.powsimp(sympy.expand(e), combine="exp"))


# ==============================================================================================
# Bernstein polynomials
# ==============================================================================================


def bernstein_recurrence(claimed=None):
    r"""Derivation of :math:`B_i^n(t) = (1-t)B_i^{n-1}(t) + tB_{i-1}^{n-1}(t)` for symbolic n and i.

    Dividing the right-hand side by :math:`t^i(1-t)^{n-i}` leaves
    :math:`\binom{n-1}{i} + \binom{n-1}{i-1}`, which ``combsimp`` turns into :math:`\binom{n}{i}`
    (Pascal's rule); the end cases i = 0 and i = n use :math:`B_{-1}^{n-1} = B_n^{n-1} = 0`.

    Bensid §1.2.1 (récurrence).

    Parameters
    ----------
    claimed : sympy expression, optional
        The right-hand side to check, in :data:`t`, :data:`n`, :data:`i`; by default
        :math:`(1-t)B_i^{n-1} + tB_{i-1}^{n-1}`.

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
    >>> d = bernstein_recurrence()
    >>> d.verify(), d.scope
    (True, 'general n')
    >>> bernstein_recurrence((1 - t) * bernstein_expr(i, n - 1) + t * bernstein_expr(i + 1, n - 1)).verify()
    False
    """
    default = (1 - t) * bernstein_expr(i, n - 1) + t * bernstein_expr(i - 1, n - 1)
    rhs = default if claimed is None else _expr(claimed, "claimed")
    lhs = bernstein_expr(i, n)
    norm = t**i * (1 - t) ** (n - i)
    pascal_ratio = (binomial(n - 1, i) + binomial(n - 1, i - 1)) / binomial(n, i)
    reduced = _pexpand(rhs / norm)
    main = (rhs - lhs) / norm
    end0 = (1 - t) * bernstein_expr(0, n - 1) - bernstein_expr(0, n)
    endn = t * bernstein_expr(n - 1, n - 1) - bernstein_expr(n, n)
    steps = [
        ("Definition (1.1)", _eq(_Bsym(i, n), lhs)),
        ("Right-hand side under test", rhs),
        ("Right-hand side divided by $t^i(1-t)^{n-i}$", reduced),
        ("Pascal's rule by combsimp: $(\\binom{n-1}{i} + \\binom{n-1}{i-1})/\\binom{n}{i}$", sympy.combsimp(pascal_ratio)),
        ("End cases i = 0 and i = n: $(1-t)B_0^{n-1} - B_0^n$ and $tB_{n-1}^{n-1} - B_n^n$", sympy.Tuple(end0, endn)),
    ]
    check = _all(_eq(main), _eq(end0), _eq(endn))
    return Derivation(
        "Bernstein recurrence",
        "Bensid §1.2.1",
        steps,
        check,
        "general n",
        ("Proved for symbolic n and i (1 <= i <= n - 1) and for the end cases i = 0, i = n.",),
    )


def bernstein_partition_of_unity(claimed=1, degrees=_DEFAULT_DEGREES):
    r"""Derivation of :math:`\sum_{i=0}^n B_i^n(t) = 1` for symbolic n by the binomial theorem.

    Factor out :math:`(1-t)^n` and put :math:`z = t/(1-t)`: ``sympy.summation`` gives
    :math:`\sum_i \binom{n}{i} z^i = (1+z)^n`, and :math:`(1-t)^n(1 + t/(1-t))^n = 1^n = 1`. The
    identity is also expanded for every degree in ``degrees`` with
    :func:`course_lib.bernstein.bernstein`.

    Bensid §1.2.2; Notes chapter 2 (the masses sum to 1).

    Parameters
    ----------
    claimed : sympy expression, default 1
        The value claimed for the sum.
    degrees : iterable of int, default 1..8
        Degrees of the explicit check.

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError, ValueError
        For a claimed value that is not an expression or a bad range of degrees.

    Examples
    --------
    >>> bernstein_partition_of_unity(degrees=[1, 2]).verify()
    True
    >>> bernstein_partition_of_unity(claimed=t, degrees=[1, 2]).verify()
    False
    """
    claimed = _expr(claimed, "claimed")
    degrees = _degrees(degrees)
    bern = _lib("bernstein").bernstein
    total = sympy.Sum(bernstein_expr(i, n), (i, 0, n))
    inner = sympy.Sum(binomial(n, i) * _z**i, (i, 0, n))
    summed = sympy.summation(binomial(n, i) * _z**i, (i, 0, n))
    branch = summed.args[0].expr if isinstance(summed, sympy.Piecewise) else summed
    general = (1 - t) ** n * branch.subs(_z, t / (1 - t))
    combined = sympy.powsimp(general, force=True)
    explicit = [sum((bern(k, d, t) for k in range(d + 1)), _ZERO) for d in degrees]
    steps = [
        ("The sum", total),
        ("Factor out $(1-t)^n$, with $z = t/(1-t)$", _eq(total, (1 - t) ** n * inner)),
        ("sympy.summation (binomial theorem)", _eq(inner, summed)),
        ("Substitute $z = t/(1-t)$", general),
        ("Combine the powers", combined),
        ("Cancel the base", _stage_bases(combined)),
        (f"Explicit sums for {_scope(degrees)}", sympy.Tuple(*[sympy.expand(e) for e in explicit])),
    ]
    check = _all(_eq(general, claimed), [_eq(e, claimed) for e in explicit])
    return Derivation(
        "Partition of unity",
        "Bensid §1.2.2",
        steps,
        check,
        "general n",
        (
            "sympy.summation returns the binomial theorem with the side condition |z| <= 1, an artefact of "
            "its method for sums with a symbolic bound; with z = t/(1-t) it covers 0 <= t <= 1/2, and for "
            "each n the difference is a polynomial in t vanishing on an interval, hence identically zero.",
        ),
    )


def bernstein_nonnegativity(claimed=None):
    r"""Derivation of :math:`B_i^n(t) \ge 0` on [0, 1] for symbolic n and i, by sympy's assumptions.

    On [0, 1] both :math:`a = t` and :math:`b = 1 - t` are non-negative. With :math:`n = i + k`
    (k a non-negative integer), :math:`B_i^n = \binom{i+k}{i} a^i b^k` is a product of
    non-negative factors, which sympy's assumption system decides.

    Bensid §1.2.3 (positivité).

    Parameters
    ----------
    claimed : sympy expression, optional
        The function claimed non-negative on [0, 1], in :data:`t`, :data:`n`, :data:`i`;
        :math:`B_i^n(t)` by default.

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
    >>> bernstein_nonnegativity().verify()
    True
    >>> bernstein_nonnegativity(binomial(n, i) * t**i * (t - 1)**(n - i)).verify()
    False
    """
    expr = bernstein_expr(i, n) if claimed is None else _expr(claimed, "claimed")
    a = sympy.Symbol("a", nonnegative=True)
    b = sympy.Symbol("b", nonnegative=True)
    in_ab = expr.subs(n, i + _k).subs(1 - t, b).subs(t, a)
    factors = sympy.Mul.make_args(in_ab)
    signs = sympy.Tuple(*[sympy.Tuple(f, sympy.true if f.is_nonnegative else sympy.false) for f in factors])
    steps = [
        ("Function under test", expr),
        ("With $a = t \\ge 0$, $b = 1 - t \\ge 0$ on [0, 1] and $n = i + k$", in_ab),
        ("Each factor and whether sympy proves it non-negative", signs),
    ]
    check = sympy.Ge(in_ab, 0)
    return Derivation("Non-negativity on [0, 1]", "Bensid §1.2.3", steps, check, "general n")


def bernstein_symmetry(claimed=None):
    r"""Derivation of :math:`B_i^n(1-t) = B_{n-i}^n(t)` for symbolic n and i.

    Substituting :math:`t \mapsto 1-t` swaps the two powers; ``combsimp`` proves
    :math:`\binom{n}{n-i} = \binom{n}{i}`.

    Bensid §1.2.4 (symétrie).

    Parameters
    ----------
    claimed : sympy expression, optional
        The right-hand side, :math:`B_{n-i}^n(t)` by default.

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
    >>> bernstein_symmetry().verify()
    True
    >>> bernstein_symmetry(bernstein_expr(i, n)).verify()
    False
    """
    rhs = bernstein_expr(n - i, n) if claimed is None else _expr(claimed, "claimed")
    lhs = bernstein_expr(i, n).subs(t, 1 - t)
    steps = [
        ("Substitute $t \\mapsto 1 - t$ in $B_i^n$", _eq(_Bsym(i, n, 1 - t), lhs)),
        ("Right-hand side under test", rhs),
        ("Binomial symmetry by combsimp: $\\binom{n}{n-i}/\\binom{n}{i}$", sympy.combsimp(binomial(n, n - i) / binomial(n, i))),
    ]
    check = _eq((lhs - rhs) / (t ** (n - i) * (1 - t) ** i))
    return Derivation("Symmetry of the Bernstein polynomials", "Bensid §1.2.4", steps, check, "general n")


def _derivative_steps(claimed, order, default, title, source, label):
    B = bernstein_expr(i, n)
    rhs = default if claimed is None else _expr(claimed, "claimed")
    d = sympy.diff(B, t, order)
    ratio = sympy.factor(sympy.cancel(_pexpand(d / B)))
    steps = [
        ("$B_i^n(t)$", B),
        (f"Derivative of order {order} (product rule)", d),
        ("Divided by $B_i^n(t)$ and brought to one fraction", ratio),
        (label, rhs),
    ]
    check = _eq((d - rhs) / (t**i * (1 - t) ** (n - i)))
    return Derivation(title, source, steps, check, "general n", ("(1.2) and (1.3) divide by t(1 - t): they hold for 0 < t < 1.",) if order else ())


def bernstein_derivative_ratio(claimed=None):
    r"""Derivation of Bensid (1.2): :math:`B_i^{n\prime}(t) = \frac{i - nt}{t(1-t)} B_i^n(t)`, symbolic n, i.

    Differentiate the product :math:`\binom{n}{i}t^i(1-t)^{n-i}` and divide by :math:`B_i^n`:
    :math:`i/t - (n-i)/(1-t) = (i - nt)/(t(1-t))`.

    Bensid théorème 1.1 (1.2).

    Parameters
    ----------
    claimed : sympy expression, optional
        The derivative claimed, by default :math:`\frac{i-nt}{t(1-t)}B_i^n(t)`.

    Returns
    -------
    Derivation
        Scope ``"general n"`` (for 0 < t < 1).

    Raises
    ------
    TypeError
        If ``claimed`` is not a sympy expression.

    Examples
    --------
    >>> bernstein_derivative_ratio().verify()
    True
    >>> bernstein_derivative_ratio((i + n*t) / (t*(1 - t)) * bernstein_expr(i, n)).verify()
    False
    """
    default = (i - n * t) / (t * (1 - t)) * bernstein_expr(i, n)
    return _derivative_steps(claimed, 1, default, "First derivative of $B_i^n$, form (1.2)", "Bensid théorème 1.1 (1.2)", "Formula (1.2)")


def bernstein_second_derivative(claimed=None):
    r"""Derivation of Bensid (1.3), the second derivative of :math:`B_i^n` for symbolic n and i.

    .. math:: B_i^{n\prime\prime}(t) = \frac{i(i-1) - 2i(n-1)t + n(n-1)t^2}{t^2(1-t)^2}B_i^n(t)

    Differentiate twice, divide by :math:`B_i^n` and cancel.

    Bensid théorème 1.1 (1.3).

    Parameters
    ----------
    claimed : sympy expression, optional
        The second derivative claimed, (1.3) by default.

    Returns
    -------
    Derivation
        Scope ``"general n"`` (for 0 < t < 1).

    Raises
    ------
    TypeError
        If ``claimed`` is not a sympy expression.

    Examples
    --------
    >>> bernstein_second_derivative().verify()
    True
    """
    default = (i * (i - 1) - 2 * i * (n - 1) * t + n * (n - 1) * t**2) / (t**2 * (1 - t) ** 2) * bernstein_expr(i, n)
    return _derivative_steps(claimed, 2, default, "Second derivative of $B_i^n$, form (1.3)", "Bensid théorème 1.1 (1.3)", "Formula (1.3)")


def bernstein_derivative_difference(claimed=None):
    r"""Derivation of Bensid (1.4): :math:`B_i^{n\prime}(t) = n[B_{i-1}^{n-1}(t) - B_i^{n-1}(t)]`.

    Divide both sides by :math:`t^{i-1}(1-t)^{n-i-1}`: the powers become integers and the two
    coefficients match by :math:`i\binom{n}{i} = n\binom{n-1}{i-1}` and
    :math:`(n-i)\binom{n}{i} = n\binom{n-1}{i}` (``combsimp``). Symbolic n and i.

    Bensid théorème 1.1 (1.4).

    Parameters
    ----------
    claimed : sympy expression, optional
        The derivative claimed, (1.4) by default.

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
    >>> bernstein_derivative_difference().verify()
    True
    >>> bernstein_derivative_difference(n * (bernstein_expr(i - 1, n - 1) + bernstein_expr(i, n - 1))).verify()
    False
    """
    default = n * (bernstein_expr(i - 1, n - 1) - bernstein_expr(i, n - 1))
    d = _derivative_steps(claimed, 1, default, "First derivative of $B_i^n$, form (1.4)", "Bensid théorème 1.1 (1.4)", "Formula (1.4)")
    coeffs = sympy.Tuple(
        sympy.combsimp(i * binomial(n, i) / (n * binomial(n - 1, i - 1))),
        sympy.combsimp((n - i) * binomial(n, i) / (n * binomial(n - 1, i))),
    )
    steps = list(d.steps) + [("Coefficient ratios $i\\binom{n}{i}/(n\\binom{n-1}{i-1})$ and $(n-i)\\binom{n}{i}/(n\\binom{n-1}{i})$", coeffs)]
    return Derivation(d.title, d.source, steps, d.check, d.scope)


def bernstein_maximum(at=None):
    r"""Derivation that :math:`B_k^n` has its maximum on [0, 1] at :math:`t = k/n` (symbolic n, k).

    For 0 < k < n (write n = k + m with k, m positive integers): by (1.2)
    :math:`B' = \frac{k - nt}{t(1-t)}B` vanishes at t = k/n only; by (1.3) the ratio
    :math:`B''/B` there equals :math:`-n^3/(k(n-k))`, which sympy proves negative, and
    :math:`B(k/n) > 0`. For k = 0 and k = n the function is monotone on [0, 1]
    (:math:`B_0^{n\prime} = -n(1-t)^{n-1} \le 0`, :math:`B_n^{n\prime} = nt^{n-1} \ge 0`), so the
    maximum is at t = 0 = k/n and t = 1 = k/n.

    Benítez §5.4 (extremos de :math:`B_k^n`); Bensid théorème 1.1.

    Parameters
    ----------
    at : sympy expression, optional
        The claimed position of the maximum in the symbols ``k``, ``m`` (positive integers,
        n = k + m); :math:`k/(k+m)` by default.

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError
        If ``at`` is not a sympy expression.

    Examples
    --------
    >>> bernstein_maximum().verify()
    True
    """
    k = sympy.Symbol("k", integer=True, positive=True)
    m = sympy.Symbol("m", integer=True, positive=True)
    deg = k + m
    point = k / deg if at is None else _expr(at, "at")
    B = bernstein_expr(k, deg)
    d1 = sympy.diff(B, t)
    ratio2 = sympy.factor(sympy.cancel(_pexpand(sympy.diff(B, t, 2) / B)))
    at_point = sympy.factor(sympy.cancel(ratio2.subs(t, point)))
    value = _cancel_bases(B.subs(t, point))
    d1_at = d1.subs(t, point)
    pos = sympy.Symbol("n", integer=True, positive=True)
    b = sympy.Symbol("b", nonnegative=True)
    a = sympy.Symbol("a", nonnegative=True)
    end0 = sympy.powsimp(sympy.diff(bernstein_expr(0, pos), t).subs(1 - t, b), combine="exp")
    endn = sympy.powsimp(sympy.diff(bernstein_expr(pos, pos), t).subs(t, a), combine="exp")
    steps = [
        ("$B_k^n$ with $n = k + m$, $k, m \\ge 1$", B),
        ("First derivative", d1),
        ("First derivative at the claimed point", d1_at),
        ("$B''/B$ (from (1.3))", ratio2),
        ("$B''/B$ at the claimed point", at_point),
        ("Value at the claimed point", value),
        ("End cases: $B_0^{n\\prime}$ with $b = 1 - t \\ge 0$ and $B_n^{n\\prime}$ with $a = t \\ge 0$", sympy.Tuple(end0, endn)),
    ]
    check = _all(_eq(d1_at / (point ** (k - 1) * (1 - point) ** (m - 1))), sympy.Lt(at_point, 0), sympy.Gt(value, 0), sympy.Le(end0, 0), sympy.Ge(endn, 0))
    notes = ("On (0, 1) B > 0, so by (1.2) the only critical point is t = k/n; with B'' < 0 there it is the maximum.",)
    return Derivation("Maximum of $B_k^n$ at $t = k/n$", "Benítez §5.4; Bensid théorème 1.1", steps, check, "general n", notes)


def bernstein_integral(claimed=None):
    r"""Derivation of :math:`\int_0^1 B_i^n(t)\,dt = \frac{1}{n+1}` for symbolic n and i (Beta function).

    With :math:`I(i, k) = \int_0^1 t^i (1-t)^k dt`: the derivative of :math:`t^{i+1}(1-t)^k`
    (which vanishes at 0 and 1 for k >= 1) gives :math:`(i+1)I(i,k) = kI(i+1,k-1)`; the Beta function
    :math:`B(i+1,k+1) = \frac{i!\,k!}{(i+k+1)!}` satisfies this recurrence and the start
    :math:`I(i+k, 0) = \frac{1}{i+k+1}` (``combsimp``), so :math:`I(i,k) = B(i+1,k+1)` by induction on
    k, and :math:`\binom{n}{i}B(i+1, n-i+1) = \frac{1}{n+1}`.

    Notes §2.13 (integrating Bernstein polynomials).

    Parameters
    ----------
    claimed : sympy expression, optional
        The value claimed for the integral, in :data:`n`, :data:`i`; :math:`1/(n+1)` by default.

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
    >>> bernstein_integral().verify()
    True
    >>> bernstein_integral(1 / n).verify()
    False
    """
    value = 1 / (n + 1) if claimed is None else _expr(claimed, "claimed")
    kp = sympy.Symbol("k", integer=True, positive=True)
    ii = sympy.Symbol("i", integer=True, nonnegative=True)

    def F(a, b):
        return factorial(a) * factorial(b) / factorial(a + b + 1)

    g = t ** (ii + 1) * (1 - t) ** kp
    dg = sympy.diff(g, t)
    parts = (ii + 1) * t**ii * (1 - t) ** kp - kp * t ** (ii + 1) * (1 - t) ** (kp - 1)
    boundary = sympy.Tuple(g.subs(t, 0), g.subs(t, 1))
    recurrence = (ii + 1) * F(ii, kp) - kp * F(ii + 1, kp - 1)
    start = sympy.integrate(t**_j, (t, 0, 1))
    beta = sympy.beta(ii + 1, _k + 1)
    final = binomial(n, i) * F(i, n - i)
    steps = [
        ("Derivative of $t^{i+1}(1-t)^k$", _eq(dg, parts)),
        ("It vanishes at t = 0 and t = 1 (k >= 1), so $(i+1)I(i,k) = kI(i+1,k-1)$", boundary),
        ("Closed form $F(i,k) = i!k!/(i+k+1)!$ in the recurrence: $(i+1)F(i,k) - kF(i+1,k-1)$", sympy.combsimp(recurrence)),
        ("Start of the induction, $\\int_0^1 t^j dt$", start),
        ("Beta function", _eq(beta, sympy.gammasimp(beta.rewrite(sympy.gamma)))),
        ("$\\int_0^1 B_i^n = \\binom{n}{i}F(i, n-i)$ by combsimp", sympy.combsimp(final)),
    ]
    check = _all(
        _eq((dg - parts) / (t**ii * (1 - t) ** (kp - 1))),
        _eq(boundary[0]),
        _eq(boundary[1]),
        _eq(recurrence),
        _eq(start - F(_j, 0)),
        _eq(sympy.gammasimp(beta.rewrite(sympy.gamma)) - F(ii, _k)),
        _eq(final - value),
    )
    return Derivation("Integral of a Bernstein polynomial", "Notes §2.13", steps, check, "general n")


def casteljau_matrix_power(degrees=_DEFAULT_DEGREES):
    r"""Derivation of Benítez's matrix form: :math:`C(t)^n = \sum_k B_k^n(t) L^k` and
    :math:`\mathbf B[p_0..p_n](t)` = first column of :math:`P\,C(t)^n = \sum_k B_k^n(t)\,p_k`.

    :math:`C(t) = tL + (1-t)I` (:func:`course_lib.bernstein.casteljau_matrix`,
    :func:`~course_lib.bernstein.shift_matrix`); the two terms commute, so the binomial theorem
    applies. For each degree the power is computed exactly (polynomial matrices over
    :math:`\mathbb Z[t]`), compared with :math:`\sum_k B_k^n L^k`; the first column of
    :math:`PL^k` is :math:`p_k`, and the first column of :math:`PC^n` equals
    :func:`course_lib.bezier.de_casteljau` on the symbolic points.

    Benítez §4 (ecuación 4, ecuación 5, ecuación 6).

    Parameters
    ----------
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad range of degrees.

    Examples
    --------
    >>> casteljau_matrix_power(degrees=[1, 2]).verify()
    True
    """
    from sympy.polys.matrices import DomainMatrix

    degrees = _degrees(degrees)
    bern = _lib("bernstein")
    bez = _lib("bezier")
    conditions = []
    shown = {}
    for d in degrees:
        C = sympy.Matrix(bern.casteljau_matrix(d, t).tolist())
        L = sympy.Matrix(bern.shift_matrix(d).tolist())
        I = sympy.eye(d + 1)
        commutator = (t * L) * ((1 - t) * I) - ((1 - t) * I) * (t * L)
        Cd = DomainMatrix.from_Matrix(C)
        power = (Cd**d).to_Matrix()
        Lk = [L**k for k in range(d + 1)]
        series = sympy.zeros(d + 1, d + 1)
        for k in range(d + 1):
            series += bern.bernstein(k, d, t) * Lk[k]
        P = sympy.Matrix([_points("p", d + 1)])
        first_columns = sympy.Matrix([[(P * Lk[k])[0, 0] - P[0, k] for k in range(d + 1)]])
        curve = (P * power)[0, 0]
        lib_point = bez.de_casteljau(list(P), t)
        conditions += [
            _eq(commutator.applyfunc(sympy.expand), sympy.zeros(d + 1, d + 1)),
            _eq((power - series).applyfunc(sympy.expand), sympy.zeros(d + 1, d + 1)),
            _eq(first_columns, sympy.zeros(1, d + 1)),
            _eq(curve - lib_point),
        ]
        if d == min(max(degrees), 3) or (d == degrees[0] and not shown):
            shown = {"d": d, "C": C, "L": L, "power": power.applyfunc(sympy.factor), "series": series, "curve": sympy.collect(sympy.expand(curve), P)}
    d = shown["d"]
    steps = [
        (f"$C(t) = tL + (1-t)I$ for n = {d}", shown["C"]),
        (f"$L$ for n = {d}", shown["L"]),
        ("$tL$ and $(1-t)I$ commute, so $(tL + (1-t)I)^n = \\sum_k \\binom{n}{k} t^k(1-t)^{n-k}L^k$", sympy.Symbol("[tL,(1-t)I] = 0")),
        (f"$C(t)^{d}$", shown["power"]),
        (f"$\\sum_k B_k^{d}(t) L^k$", shown["series"]),
        (f"First column of $P\\,C(t)^{d}$ (the de Casteljau point)", shown["curve"]),
    ]
    notes = (
        "Benítez §4 says 'la primera fila de PL^k es p_k'; it is the first column of PL^k (P has one column per "
        "point, so its first row holds first coordinates).",
    )
    return Derivation("Matrix form of de Casteljau: $C(t)^n = \\sum_k B_k^n(t)L^k$", "Benítez §4", steps, _all(conditions), _scope(degrees), notes)


_BENSID_CUBIC_M = ((1, -3, 3, 1), (0, 3, -6, 3), (0, 0, 3, -3), (0, 0, 0, 1))


def power_basis_matrix(matrix=None, degrees=_DEFAULT_DEGREES):
    r"""Derivation of the power-basis matrix: :math:`b^n(t) = P\,M\,[1, t, \dots, t^n]^T` with
    :math:`m_{ij} = (-1)^{j-i}\binom{n}{j}\binom{j}{i}`.

    Row i of M must hold the power coefficients of :math:`B_i^n(t)`: for each degree the rows of
    ``matrix(n)`` (by default :func:`course_lib.bernstein.bernstein_to_power_matrix`) are compared
    with the expansion of :math:`B_i^n` and with the formula for :math:`m_{ij}`; the cubic matrix
    printed by Bensid is compared with the computed one.

    Bensid §2.3 (représentation matricielle, exemple 2.1).

    Parameters
    ----------
    matrix : callable, optional
        ``matrix(n)`` returns the (n + 1) x (n + 1) matrix under test.
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"n = 1..8"`` for the default degrees.

    Raises
    ------
    TypeError, ValueError
        For a bad ``matrix`` or range of degrees.

    Examples
    --------
    >>> power_basis_matrix(degrees=[3]).verify()
    True
    >>> power_basis_matrix(lambda n: _BENSID_CUBIC_M, degrees=[3]).verify()
    False
    """
    degrees = _degrees(degrees)
    matrix = _callable(matrix, "matrix") or _lib("bernstein").bernstein_to_power_matrix
    conditions = []
    for d in degrees:
        M = sympy.Matrix(np.asarray(matrix(d), dtype=object).tolist())
        if M.shape != (d + 1, d + 1):
            raise ValueError(f"matrix({d}) must have shape ({d + 1}, {d + 1}); got {M.shape}.")
        T = sympy.Matrix([t**j for j in range(d + 1)])
        rows = M * T
        formula = sympy.Matrix(d + 1, d + 1, lambda r, c: (-1) ** (c - r) * math.comb(d, c) * math.comb(c, r))
        conditions.append(_eq(sympy.Matrix([sympy.expand(rows[r] - bernstein_expr(r, d)) for r in range(d + 1)]), sympy.zeros(d + 1, 1)))
        conditions.append(_eq(M - formula, sympy.zeros(d + 1, d + 1)))
    M3 = sympy.Matrix(3 + 1, 3 + 1, lambda r, c: (-1) ** (c - r) * math.comb(3, c) * math.comb(c, r))
    printed = sympy.Matrix(_BENSID_CUBIC_M)
    conditions.append(sympy.Ne(printed[0, 3], M3[0, 3]))
    steps = [
        ("$m_{ij} = (-1)^{j-i}\\binom{n}{j}\\binom{j}{i}$ for n = 3", M3),
        ("Row 0 times $[1, t, t^2, t^3]^T$ is $(1-t)^3$", sympy.factor((M3 * sympy.Matrix([1, t, t**2, t**3]))[0])),
        ("Matrix printed by Bensid for n = 3", printed),
        ("Printed minus computed", printed - M3),
        ("Row 0 of the printed matrix gives", sympy.factor((printed * sympy.Matrix([1, t, t**2, t**3]))[0])),
    ]
    notes = ("Bensid §2.3 prints m_03 = 1 in the cubic matrix; the definition and (1-t)^3 = 1 - 3t + 3t^2 - t^3 give -1.",)
    return Derivation("Power-basis matrix $M$", "Bensid §2.3", steps, _all(conditions), _scope(degrees), notes)


# ==============================================================================================
# Bézier curves
# ==============================================================================================


@lru_cache(maxsize=None)
def _bpoly(k: int, d: int, gens: tuple = (t,), arg=None):
    """:math:`B_k^d(arg)` as a Poly in ``gens`` (zero outside 0..d); ``arg`` defaults to ``gens[0]``.

    Built with Poly arithmetic (binomial times powers of ``arg`` and ``1 - arg``)."""
    X = sympy.Poly(gens[0] if arg is None else arg, *gens)
    if not 0 <= k <= d:
        return sympy.Poly(0, *gens)
    return X**k * (sympy.Poly(1, *gens) - X) ** (d - k) * math.comb(d, k)


def _coeffs(expr, syms):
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
            raise ValueError(f"Expected an expression linear in {list(syms)}; the term {term} is not.")
        key = hit[0] if hit else _ONE
        rest = sympy.Mul(*[f for f in factors if f is not key]) if hit else term
        parts.setdefault(key, []).append(rest)
    return {key: sympy.Add(*v) for key, v in parts.items()}


def _linear_residuals(values, syms, expected, gens):
    """Residual Polys ``sum_k coeff(values[k], s_j) * expected_basis`` style checks.

    ``expected(j)`` returns the Poly that the combination for symbol j must equal; ``values`` is a
    list of pairs ``(expr, basis_poly)``. Returns the list of residual expressions (one per symbol,
    plus the symbol-free part)."""
    table = [(_coeffs(v, syms), basis) for v, basis in values]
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
        r = c.get(_ONE, 0)
        if r != 0:
            rest = rest + sympy.Poly(r, *gens) * basis
    out.append(rest.as_expr())
    return out


def _zero_vector(residuals):
    """One check: the column of residuals is the zero vector."""
    return _eq(sympy.ImmutableMatrix(residuals), sympy.zeros(len(residuals), 1))


def de_casteljau_lemma(levels=None, degrees=_DEFAULT_DEGREES):
    r"""Derivation of Bensid lemme 2.1, :math:`b_i^r(t) = \sum_{j=i}^{i+r} b_j B_{j-i}^r(t)`, and hence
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
    >>> swapped = lambda P, x: _lib("bezier").de_casteljau_levels(P, 1 - x)
    >>> de_casteljau_lemma(swapped, degrees=[2]).verify()
    False
    """
    degrees = _degrees(degrees)
    levels = _callable(levels, "levels") or _lib("bezier").de_casteljau_levels
    conditions = []
    shown = None
    for d in degrees:
        b = _points("b", d + 1)
        lv = levels(b, t)
        res = []
        for r in range(d + 1):
            for k in range(d + 1 - r):
                res += _linear_residuals([(lv[r][k], sympy.Poly(1, t))], b, lambda j: _bpoly(j - k, r), (t,))
        conditions.append(_zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, b, lv)
    d, b, lv = shown
    steps = [(f"Level r = {r} of the triangle for n = {d}", sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in lv[r]])) for r in range(d + 1)]
    steps.append((f"Lemma 2.1 for r = n = {d}, i = 0 (the Bernstein form)", sympy.Add(*[b[j] * bernstein_expr(j, d) for j in range(d + 1)])))
    return Derivation("De Casteljau lemma and the Bernstein form", "Bensid lemme 2.1, §2.4.2", steps, _all(conditions), _scope(degrees))


def bezier_subdivision(split=None, degrees=_DEFAULT_DEGREES):
    r"""Derivation of the subdivision theorem: the de Casteljau points at :math:`t = \alpha` are the
    control points of the two halves, :math:`b_g(s) = b(\alpha s)` and :math:`b_d(s) = b(\alpha + (1-\alpha)s)`.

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
    degrees = _degrees(degrees)
    split = _callable(split, "split") or _lib("bezier").subdivide
    alpha = sympy.Symbol("alpha")
    s = sympy.Symbol("s")
    gens = (alpha, s)
    conditions = []
    shown = None
    for d in degrees:
        b = _points("b", d + 1)
        left, right = split(b, alpha)
        basis = [_bpoly(k, d, gens, s) for k in range(d + 1)]
        res = _linear_residuals(list(zip(left, basis)), b, lambda j: _bpoly(j, d, gens, alpha * s), gens)
        res += _linear_residuals(list(zip(right, basis)), b, lambda j: _bpoly(j, d, gens, alpha + (1 - alpha) * s), gens)
        conditions.append(_zero_vector(res))
        if d == min(max(degrees), 2) or shown is None:
            shown = (d, b, left, right)
    d, b, left, right = shown
    steps = [
        (f"Left control points $b_0^0, b_0^1, \\dots, b_0^n$ at $t = \\alpha$, n = {d}", sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in left])),
        (f"Right control points $b_0^n, b_1^{{n-1}}, \\dots, b_n^0$, n = {d}", sympy.Tuple(*[sympy.collect(sympy.expand(v), b) for v in right])),
        ("Left half in s", sympy.collect(sympy.expand(sum(left[k] * bernstein_expr(k, d, s) for k in range(d + 1))), b)),
        ("$b(\\alpha s)$", sympy.collect(sympy.expand(sum(b[k] * bernstein_expr(k, d, alpha * s) for k in range(d + 1))), b)),
        ("Right half in s", sympy.collect(sympy.expand(sum(right[k] * bernstein_expr(k, d, s) for k in range(d + 1))), b)),
        ("$b(\\alpha + (1-\\alpha)s)$", sympy.collect(sympy.expand(sum(b[k] * bernstein_expr(k, d, alpha + (1 - alpha) * s) for k in range(d + 1))), b)),
    ]
    notes = ("The proof in Bensid §2.8 ends with sum_i B_{i,n}(alpha t) b_i = sum_i B_{i,n}(t) b_i 'pour t in [0, alpha]'; "
             "what it shows is b_g(s) = b(alpha s) for s in [0, 1].",)
    return Derivation("Subdivision of a Bézier curve", "Bensid théorème 2.3", steps, _all(conditions), _scope(degrees), notes)


def bezier_degree_elevation(elevate=None, degrees=_DEFAULT_DEGREES):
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
    degrees = _degrees(degrees)
    elevate = _callable(elevate, "elevate") or _lib("bezier").elevate
    up = t * bernstein_expr(i, n) - (i + 1) / (n + 1) * bernstein_expr(i + 1, n + 1)
    down = (1 - t) * bernstein_expr(i, n) - (n + 1 - i) / (n + 1) * bernstein_expr(i, n + 1)
    conditions = [_eq(up / (t ** (i + 1) * (1 - t) ** (n - i))), _eq(down / (t**i * (1 - t) ** (n - i + 1)))]
    shown = None
    for d in degrees:
        P = _points("P", d + 1)
        E = list(elevate(P))
        if len(E) != d + 2:
            raise ValueError(f"elevate must return n + 2 = {d + 2} points for degree {d}; got {len(E)}.")
        res = _linear_residuals([(E[k], _bpoly(k, d + 1)) for k in range(d + 2)], P, lambda j: _bpoly(j, d), (t,))
        conditions.append(_zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, P, E)
    d, P, E = shown
    steps = [
        ("$tB_i^n - \\frac{i+1}{n+1}B_{i+1}^{n+1}$, divided by $t^{i+1}(1-t)^{n-i}$ (general n)", sympy.factor(_pexpand(up / (t ** (i + 1) * (1 - t) ** (n - i))))),
        ("$(1-t)B_i^n - \\frac{n+1-i}{n+1}B_i^{n+1}$, divided by $t^i(1-t)^{n-i+1}$ (general n)", sympy.factor(_pexpand(down / (t**i * (1 - t) ** (n - i + 1))))),
        (f"Elevated points for n = {d}", sympy.Tuple(*E)),
        (f"Both curves for n = {d}", sympy.Tuple(sympy.collect(_bsum(E, d + 1), P), sympy.collect(_bsum(P, d), P))),
    ]
    return Derivation("Degree elevation", "Notes §2.3", steps, _all(conditions), _scope(degrees), ("The two basis identities are proved for general n.",))


def bezier_derivatives(factor=None, degrees=_DEFAULT_DEGREES):
    r"""Derivation of the derivative formulas of a Bézier curve for every order r <= n:

    .. math:: \frac{d^r}{dt^r}\sum_{i=0}^n b_i B_i^n(t) = \frac{n!}{(n-r)!}\sum_{i=0}^{n-r}\Delta^r b_i\,B_i^{n-r}(t)
              = \frac{n!}{(n-r)!}\Delta^r b_0^{n-r}(t),

    with :math:`\Delta^r b_i = \sum_j \binom{r}{j}(-1)^{r-j}b_{i+j}`, and the end tangents
    :math:`n(b_1 - b_0)`, :math:`n(b_n - b_{n-1})`. The differences come from
    :func:`course_lib.bezier.forward_differences` on symbolic points, and both sides are compared
    coefficient by coefficient in the points. The intermediate points :math:`b_i^{n-r}(t)` are linear
    in the control points, so (2.3) is checked on each unit vector :math:`b = e_j` with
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
    degrees = _degrees(degrees)
    factor = _callable(factor, "factor") or (lambda d, r: sympy.factorial(d) / sympy.factorial(d - r))
    bez = _lib("bezier")
    conditions = []
    shown = None
    one = sympy.Poly(1, t)
    for d in degrees:
        b = _points("b", d + 1)
        unit_levels = [bez.de_casteljau_levels([1 if m == j else 0 for m in range(d + 1)], t) for j in range(d + 1)]
        res = []
        for r in range(d + 1):
            c = sympy.sympify(factor(d, r))
            delta = list(bez.forward_differences(b, r))
            for k in range(d - r + 1):
                coeffs = _coeffs(delta[k], b)
                expected = {b[k + m]: math.comb(r, m) * (-1) ** (r - m) for m in range(r + 1)}
                res += [sympy.expand(coeffs.get(key, 0) - expected.get(key, 0)) for key in set(coeffs) | set(expected)]
            targets = [_bpoly(j, d).diff(*([t] * r)) if r else _bpoly(j, d) for j in range(d + 1)]
            target = targets.__getitem__
            res += _linear_residuals([(c * delta[k], _bpoly(k, d - r)) for k in range(d - r + 1)], b, target, (t,))
            for j in range(d + 1):
                level = unit_levels[j][d - r]
                via = c * sum((math.comb(r, m) * (-1) ** (r - m) * level[m] for m in range(r + 1)), _ZERO)
                res.append((sympy.Poly(via, t) - target(j)).as_expr())
        d1 = sum((b[j] * _bpoly(j, d).diff(t).as_expr() for j in range(d + 1)), _ZERO)
        res += [sympy.expand(d1.subs(t, 0) - d * (b[1] - b[0])), sympy.expand(d1.subs(t, 1) - d * (b[d] - b[d - 1]))]
        conditions.append(_zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, b)
    d, b = shown
    r = min(2, d)
    delta2 = list(bez.forward_differences(b, r))
    curve = _bsum(b, d)
    steps = [
        (f"Curve for n = {d}", curve),
        (f"$\\Delta^{r} b_i$ (forward differences)", sympy.Tuple(*delta2)),
        (f"Derivative of order {r}, directly", sympy.collect(sympy.diff(curve, t, r), b)),
        (f"$\\frac{{n!}}{{(n-r)!}}\\sum_i \\Delta^{r} b_i B_i^{{n-{r}}}(t)$", sympy.collect(sympy.expand(factor(d, r) * _bsum(delta2, d - r)), b)),
        ("End tangents $b'(0)$, $b'(1)$", sympy.Tuple(sympy.factor(sympy.diff(curve, t).subs(t, 0)), sympy.factor(sympy.diff(curve, t).subs(t, 1)))),
    ]
    notes = (
        "Bensid définition 2.1 prints the recurrence as Delta^r b_j = Delta^r b_{j+1} - Delta^{r-1} b_j 'pour r = 1'; "
        "it must read Delta^r b_j = Delta^{r-1} b_{j+1} - Delta^{r-1} b_j for r >= 1 (and Delta b_i is defined for i = 0..n-1).",
    )
    return Derivation("Derivatives of a Bézier curve", "Bensid théorème 2.1, corollaires 2.1, 2.2", steps, _all(conditions), _scope(degrees), notes)


def integral_coefficients(integrate=None, degrees=_DEFAULT_DEGREES):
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
    degrees = _degrees(degrees)
    bez = _lib("bezier")
    integrate = _callable(integrate, "integrate") or bez.integrate
    conditions = []
    shown = None
    one = sympy.Poly(1, t)
    for d in degrees:
        p = _points("p", d + 1)
        q = list(integrate(p))
        if len(q) != d + 2:
            raise ValueError(f"integrate must return n + 2 = {d + 2} coefficients for degree {d}; got {len(q)}.")
        res = _linear_residuals([(q[k], _bpoly(k, d + 1).diff(t)) for k in range(d + 2)], p, lambda j: _bpoly(j, d), (t,))
        res.append(sympy.expand(q[0]))
        areas = [_bpoly(j, d).integrate().eval(1) - _bpoly(j, d).integrate().eval(0) for j in range(d + 1)]
        area = sum((areas[j] * p[j] for j in range(d + 1)), _ZERO)
        res += [sympy.expand(area - q[-1]), sympy.expand(area - bez.explicit_area(p)), sympy.expand(area - sum(p, _ZERO) / (d + 1))]
        conditions.append(_zero_vector(res))
        if d == min(max(degrees), 3) or shown is None:
            shown = (d, p, q, area)
    d, p, q, area = shown
    steps = [
        (f"Coefficients $q_0..q_{{n+1}}$ for n = {d}", sympy.Tuple(*q)),
        ("$(n+1)(q_{i+1} - q_i)$ gives back $p_i$", sympy.Tuple(*[sympy.expand((d + 1) * (q[k + 1] - q[k])) for k in range(d + 1)])),
        ("$\\int_0^1 p(t)\\,dt$ (each $\\int_0^1 B_j^n = 1/(n+1)$)", area),
    ]
    notes = ("Notes (2.7) writes the range as 'i = 1, n + 1'; it means i = 1, ..., n + 1.",)
    return Derivation("Integral coefficients and the area under an explicit curve", "Notes §2.13", steps, _all(conditions), _scope(degrees), notes)


def explicit_curve(degrees=_DEFAULT_DEGREES):
    r"""Derivation of :math:`\sum_{i=0}^n \frac{i}{n}B_i^n(t) = t` for symbolic n (explicit curves x = t).

    With :math:`z = t/(1-t)`, ``sympy.summation`` gives :math:`\sum_i i\binom{n}{i}z^i = nz(1+z)^{n-1}`,
    so the sum is :math:`\frac{(1-t)^n}{n}\,n\frac{t}{1-t}\big(\frac{1}{1-t}\big)^{n-1} = t`. For each
    degree the x-coordinates of :func:`course_lib.bezier.explicit_points` are also summed with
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
    degrees = _degrees(degrees)
    bez = _lib("bezier")
    npos = sympy.Symbol("n", integer=True, positive=True)
    summed = sympy.summation(i * binomial(npos, i) * _z**i, (i, 0, npos))
    branch = summed.args[0].expr if isinstance(summed, sympy.Piecewise) else summed
    general = (1 - t) ** npos / npos * sympy.combsimp(branch).subs(_z, t / (1 - t))
    conditions = [_eq(general - t)]
    for d in degrees:
        ys = _points("y", d + 1)
        xs = bez.explicit_points(ys)[:, 0]
        conditions.append(_eq(sympy.expand(bez.bernstein_sum(xs, t)) - t))
    steps = [
        ("The sum, with $z = t/(1-t)$", _eq(sympy.Sum(i / npos * bernstein_expr(i, npos), (i, 0, npos)), (1 - t) ** npos / npos * sympy.Sum(i * binomial(npos, i) * _z**i, (i, 0, npos)))),
        ("sympy.summation", summed),
        ("Substituted", general),
        ("Powers combined and bases cancelled", _stage_bases(general)),
    ]
    notes = ("As in the partition of unity, the side condition |z| <= 1 of sympy.summation covers 0 <= t <= 1/2, which suffices for a polynomial identity.",)
    return Derivation("Explicit Bézier curves: $\\sum_i \\frac{i}{n}B_i^n(t) = t$", "Notes §2.12", steps, _all(conditions), "general n", notes)


def _truncated(coeffs, deg, x=None):
    """:math:`\\sum_{k<len} c_k B_k^{deg}(x)` for a symbolic degree (the terms that matter near x = 0)."""
    x = t if x is None else x
    return sum((c * bernstein_expr(k, deg, x) for k, c in enumerate(coeffs)), _ZERO)


def _vanishing_tail(x=None, at=0):
    """First and second derivatives at ``at`` (0 or 1) of :math:`(x - at)^{j+3} g(x)` for any smooth g
    (j >= 0): both 0. This is why only three Bernstein terms matter for derivatives of order <= 2 at an
    end point. At ``at = 1`` the variable :math:`y = 1 - x` is used (:math:`d/dx = -d/dy`)."""
    x = t if x is None else x
    g = sympy.Function("g")
    if at == 0:
        y, f, sign = x, x ** (_j + 3) * g(x), 1
    else:
        y = sympy.Symbol("y")
        f, sign = y ** (_j + 3) * g(1 - y), -1
    return sympy.Tuple(*[sign**r * sympy.powsimp(sympy.expand(sympy.diff(f, y, r)), combine="exp").subs(y, 0) for r in (1, 2)])


def bezier_endpoint_curvature(claimed=None):
    r"""Derivation of the end curvature :math:`\kappa(0) = \frac{n-1}{n}\frac{h}{a^2}` for symbolic n.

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
    value = (N - 1) / N * h / a**2 if claimed is None else _expr(claimed, "claimed")
    x = _truncated([0, a, p], N)
    y = _truncated([0, 0, h], N)
    d = {}
    for name, f in (("x", x), ("y", y)):
        d[name + "1"] = sympy.factor(sympy.diff(f, t).subs(t, 0))
        d[name + "2"] = sympy.factor(sympy.expand(sympy.diff(f, t, 2).subs(t, 0)))
    kappa = sympy.Abs(d["x1"] * d["y2"] - d["y1"] * d["x2"]) / (d["x1"] ** 2 + d["y1"] ** 2) ** Rational(3, 2)
    steps = [
        ("The terms $B_0, B_1, B_2$ (symbolic n)", sympy.Tuple(x, y)),
        ("Terms $t^{j+3}g(t)$ ($B_i^n$, i >= 3): first and second derivatives at 0", _vanishing_tail()),
        ("$x'(0), y'(0), x''(0), y''(0)$", sympy.Tuple(d["x1"], d["y1"], d["x2"], d["y2"])),
        ("$\\kappa(0) = |x'y'' - y'x''|/(x'^2+y'^2)^{3/2}$", sympy.factor(kappa)),
    ]
    check = _all(_eq(kappa - value), [_eq(v) for v in _vanishing_tail()])
    return Derivation("End curvature of a Bézier curve", "Notes §2.6", steps, check, "general n", ("Curvature is invariant under rigid motions, so the normalised position is no restriction.",))


def bezier_joint_continuity(claimed=None):
    r"""Derivation of the C¹ and C² joint conditions of two Bézier pieces of degree n on intervals of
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
    left = pn * bernstein_expr(N, N, u) + pn1 * bernstein_expr(N - 1, N, u) + pn2 * bernstein_expr(N - 2, N, u)
    right = _truncated([q0, q1, q2], N, u)
    L1 = sympy.factor(sympy.diff(left, u).subs(u, 1) / hL)
    L2 = sympy.factor(sympy.expand(sympy.diff(left, u, 2).subs(u, 1)) / hL**2)
    R1 = sympy.factor(sympy.diff(right, u).subs(u, 0) / hR)
    R2 = sympy.factor(sympy.expand(sympy.diff(right, u, 2).subs(u, 0)) / hR**2)
    c0 = {q0: pn}
    sol1 = _solve_linear(L1 - R1.subs(c0), q1)
    sol2 = _solve_linear(L2 - R2.subs(c0).subs(q1, sol1), q2)
    if claimed is None:
        c1, c2 = sol1, sol2
    else:
        if not isinstance(claimed, (tuple, list)) or len(claimed) != 2:
            raise TypeError(f"claimed must be a pair (q_1, q_2) of sympy expressions; got {claimed!r}.")
        c1, c2 = _expr(claimed[0], "claimed q_1"), _expr(claimed[1], "claimed q_2")
    tail = _vanishing_tail(u, 1)
    steps = [
        ("Last three terms of the left piece (u = (t - t_0)/h_L) and first three of the right one", sympy.Tuple(left, right)),
        ("Terms $(1-u)^{j+3}g(u)$ ($B_{n-k}^n$, k >= 3): derivatives of order 1, 2 at u = 1", tail),
        ("Left derivatives at the joint, $d/dt = (1/h_L)\\,d/du$", sympy.Tuple(L1, L2)),
        ("Right derivatives at the joint", sympy.Tuple(R1, R2)),
        ("C¹ solved for $q_1$ (with $q_0 = p_n$)", _eq(q1, sol1)),
        ("C² solved for $q_2$", _eq(q2, sympy.factor(sol2))),
        ("Equal lengths $h_L = h_R$: $q_1 - q_0 = p_n - p_{n-1}$", sympy.expand(sol1.subs(hR, hL) - pn)),
    ]
    check = _all(
        _eq(L1 - N * (pn - pn1) / hL),
        _eq(R1 - N * (q1 - q0) / hR),
        _eq(L2 - N * (N - 1) * (pn - 2 * pn1 + pn2) / hL**2),
        _eq(R2 - N * (N - 1) * (q2 - 2 * q1 + q0) / hR**2),
        _eq((L1 - R1).subs(c0).subs(q1, c1)),
        _eq((L2 - R2).subs(c0).subs({q1: c1, q2: c2})),
        _eq(tail[0]),
        _eq(tail[1]),
    )
    return Derivation("C¹ and C² joints of two Bézier pieces", "Notes §2.6; Bensid théorème 2.4", steps, check, "general n")


# ==============================================================================================
# rational Bézier curves
# ==============================================================================================


def _end_terms(deg, values, end=0, x=None):
    """The three Bernstein terms of degree ``deg`` next to an end: values for i = 0, 1, 2 (end 0) or
    i = n, n-1, n-2 (end 1)."""
    x = t if x is None else x
    if end == 0:
        return sum((v * bernstein_expr(k, deg, x) for k, v in enumerate(values)), _ZERO)
    return sum((v * bernstein_expr(deg - k, deg, x) for k, v in enumerate(values)), _ZERO)


def _taylor(expr, x, at, order=2):
    """Values of the derivatives of order 0..order at ``at`` (symbolic exponents allowed)."""
    out = []
    for r in range(order + 1):
        e = sympy.diff(expr, x, r) if r else expr
        out.append(sympy.expand(sympy.powsimp(sympy.expand(e), combine="exp").subs(x, at)))
    return out


def _quotient_derivatives(N, D):
    """First and second derivatives of N/D at a point from the values (N0, N1, N2), (D0, D1, D2)."""
    N0, N1, N2 = N
    D0, D1, D2 = D
    d1 = (D0 * N1 - D1 * N0) / D0**2
    d2 = (N2 - 2 * D1 * d1 - D2 * N0 / D0) / D0
    return d1, d2


def rational_endpoint_tangent(claimed=None):
    r"""Derivation of the end tangents of a rational Bézier curve of symbolic degree n:
    :math:`P'(0) = \frac{w_1}{w_0} n (P_1 - P_0)` and :math:`P'(1) = \frac{w_{n-1}}{w_n} n (P_n - P_{n-1})`.

    Only the first terms of the numerator :math:`\sum w_i P_i B_i^n` and the denominator
    :math:`d = \sum w_i B_i^n` matter at t = 0 (the others contain :math:`t^2`); the quotient rule
    :math:`\dot x(0) = (d(0)\dot x_n(0) - \dot d(0)x_n(0))/d(0)^2` is applied with a symbolic degree
    to points :math:`P_k = (x_k, y_k)`.

    Notes §2.9; Bensid §3.5.3.

    Parameters
    ----------
    claimed : sympy Matrix, optional
        The claimed :math:`P'(0)` (a 2 x 1 Matrix) in the symbols ``n`` (positive integer), ``w0``,
        ``w1``, ``w2`` (positive), ``x0``, ``y0``, ``x1``, ``y1`` (real); by default
        :math:`\frac{w_1}{w_0} n (P_1 - P_0)`.

    Returns
    -------
    Derivation
        Scope ``"general n"``.

    Raises
    ------
    TypeError
        If ``claimed`` is not a 2 x 1 matrix.

    Examples
    --------
    >>> rational_endpoint_tangent().verify()
    True
    >>> n_, w1, w2 = sympy.Symbol("n", integer=True, positive=True), *sympy.symbols("w1 w2", positive=True)
    >>> x0, y0, x1, y1 = sympy.symbols("x0 y0 x1 y1", real=True)
    >>> rational_endpoint_tangent(w1 / w2 * n_ * sympy.Matrix([x1 - x0, y1 - y0])).verify()
    False
    """
    N = sympy.Symbol("n", integer=True, positive=True)
    w = sympy.symbols("w0 w1 w2", positive=True)
    wn = sympy.symbols("w_n w_n1 w_n2", positive=True)
    xs = sympy.symbols("x0 x1 x2", real=True)
    ys = sympy.symbols("y0 y1 y2", real=True)
    xe = sympy.symbols("x_n x_n1 x_n2", real=True)
    ye = sympy.symbols("y_n y_n1 y_n2", real=True)
    default = w[1] / w[0] * N * sympy.Matrix([xs[1] - xs[0], ys[1] - ys[0]])
    if claimed is None:
        value = default
    else:
        value = sympy.Matrix(claimed)
        if value.shape != (2, 1):
            raise TypeError(f"claimed must be a 2 x 1 matrix (the tangent vector); got shape {value.shape}.")
    D = _taylor(_end_terms(N, w), t, 0, 1)
    tangent = []
    for coords in (xs, ys):
        Nx = _taylor(_end_terms(N, [wk * c for wk, c in zip(w, coords)]), t, 0, 1)
        tangent.append(sympy.factor((D[0] * Nx[1] - D[1] * Nx[0]) / D[0] ** 2))
    tangent = sympy.Matrix(tangent)
    De = _taylor(_end_terms(N, wn, end=1), t, 1, 1)
    tangent1 = []
    for coords in (xe, ye):
        Ne = _taylor(_end_terms(N, [wk * c for wk, c in zip(wn, coords)], end=1), t, 1, 1)
        tangent1.append(sympy.factor((De[0] * Ne[1] - De[1] * Ne[0]) / De[0] ** 2))
    tangent1 = sympy.Matrix(tangent1)
    bensid = w[1] / w[2] * N * sympy.Matrix([xs[1] - xs[0], ys[1] - ys[0]])
    steps = [
        ("Denominator $d(0)$, $\\dot d(0)$ (first terms, symbolic n)", sympy.Tuple(*D)),
        ("Quotient rule at t = 0: $P'(0)$", tangent),
        ("At t = 1: $P'(1)$", tangent1),
        ("Bensid §3.5.3 prints $n\\frac{w_1}{w_2}(b_1 - b_0)$; difference from the derived tangent", (bensid - tangent).applyfunc(sympy.factor)),
    ]
    check = _all(
        _eq(tangent, value),
        _eq(tangent1, wn[1] / wn[0] * N * sympy.Matrix([xe[0] - xe[1], ye[0] - ye[1]])),
        sympy.Ne((bensid - tangent)[0], 0),
    )
    notes = ("Bensid §3.5.3 prints B'(0) = n (w_1/w_2)(b_1 - b_0); the quotient rule gives n (w_1/w_0)(b_1 - b_0) (Notes §2.9). "
             "The printed B'(1) = n (w_{n-1}/w_n)(b_n - b_{n-1}) is right.",)
    return Derivation("End tangent of a rational Bézier curve", "Notes §2.9; Bensid §3.5.3", steps, check, "general n", notes)


def rational_endpoint_curvature(claimed=None):
    r"""Derivation of :math:`\kappa(0) = \frac{w_0w_2}{w_1^2}\frac{n-1}{n}\frac{h}{a^2}` for symbolic n.

    With :math:`P_0 = (0,0)`, :math:`P_1 = (a, 0)`, :math:`P_2 = (p, h)` (a rigid motion, Notes
    figure 2.15) only the first three terms of the numerator and the denominator matter at t = 0;
    their values and first two derivatives at 0 are taken with a symbolic degree, the quotient rule
    gives :math:`\dot x, \ddot x, \dot y, \ddot y`, and
    :math:`\kappa = |\dot x\ddot y - \dot y\ddot x|/(\dot x^2 + \dot y^2)^{3/2}`.

    Notes §2.9.

    Parameters
    ----------
    claimed : sympy expression, optional
        The claimed curvature in the symbols ``n`` (positive integer), ``w0``, ``w1``, ``w2``, ``a``,
        ``h`` (positive).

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
    >>> rational_endpoint_curvature().verify()
    True
    """
    N = sympy.Symbol("n", integer=True, positive=True)
    w0, w1, w2 = sympy.symbols("w0 w1 w2", positive=True)
    a, h = sympy.symbols("a h", positive=True)
    p = sympy.Symbol("p", real=True)
    value = w0 * w2 / w1**2 * (N - 1) / N * h / a**2 if claimed is None else _expr(claimed, "claimed")
    D = _taylor(_end_terms(N, [w0, w1, w2]), t, 0)
    X = _taylor(_end_terms(N, [0, w1 * a, w2 * p]), t, 0)
    Y = _taylor(_end_terms(N, [0, 0, w2 * h]), t, 0)
    x1, x2 = (sympy.factor(v) for v in _quotient_derivatives(X, D))
    y1, y2 = (sympy.factor(v) for v in _quotient_derivatives(Y, D))
    kappa = sympy.factor(sympy.Abs(sympy.factor(x1 * y2 - y1 * x2)) / (x1**2 + y1**2) ** Rational(3, 2))
    steps = [
        ("Denominator $d, \\dot d, \\ddot d$ at t = 0 (three terms, symbolic n)", sympy.Tuple(*D)),
        ("Numerators $x_n, y_n$ and their derivatives at 0", sympy.Tuple(sympy.Tuple(*X), sympy.Tuple(*Y))),
        ("Quotient rule: $\\dot x(0), \\ddot x(0)$", sympy.Tuple(x1, x2)),
        ("$\\dot y(0), \\ddot y(0)$", sympy.Tuple(y1, y2)),
        ("Terms $t^{j+3}g(t)$: no contribution", _vanishing_tail()),
        ("$\\kappa(0)$", kappa),
    ]
    check = _all(_eq(kappa - value), [_eq(v) for v in _vanishing_tail()])
    return Derivation("End curvature of a rational Bézier curve", "Notes §2.9", steps, check, "general n")


def rational_reparametrization(new_weights=None, degrees=_DEFAULT_DEGREES):
    r"""Derivation that the weights :math:`b^i w_i` and the substitution :math:`t = \frac{bu}{(1-u)+bu}`
    give the same rational curve.

    With :math:`s = (1-u) + bu`: :math:`t = bu/s` and :math:`1 - t = (1-u)/s`, so
    :math:`t^i(1-t)^{n-i}s^n = (bu)^i(1-u)^{n-i}` for symbolic n and i (b > 0, 0 < u < 1); numerator
    and denominator are both multiplied by :math:`s^n`. For each degree in ``degrees`` the numerator and
    denominator with the weights of :func:`course_lib.rational.reparametrize` (symbolic weights,
    points and b) are compared with the old ones at :math:`t(u)`, times :math:`s^n`.

    Notes §2.10.

    Parameters
    ----------
    new_weights : callable, optional
        ``new_weights(weights, b)`` returns the new weights (default the course's function).
    degrees : iterable of int, default 1..8

    Returns
    -------
    Derivation
        Scope ``"general n"`` (termwise identity); the whole curves are compared for ``degrees``.

    Raises
    ------
    TypeError, ValueError
        For a bad ``new_weights`` or range of degrees.

    Examples
    --------
    >>> rational_reparametrization(degrees=[1, 2]).verify()
    True
    >>> rational_reparametrization(lambda w, b: [wi * b**(2*k) for k, wi in enumerate(w)], degrees=[2]).verify()
    False
    """
    degrees = _degrees(degrees)
    new_weights = _callable(new_weights, "new_weights") or _lib("rational").reparametrize
    b = sympy.Symbol("b", positive=True)
    u = sympy.Symbol("u", positive=True)
    s = (1 - u) + b * u
    tu = b * u / s
    one_minus = (1 - u) / s
    termwise = tu**i * one_minus ** (n - i) * s**n - (b * u) ** i * (1 - u) ** (n - i)
    conditions = [_eq(termwise)]
    gens = (u, b)
    for d in degrees:
        w = list(sympy.symbols(f"w0:{d + 1}", positive=True))
        x = _points("x", d + 1)
        v = list(new_weights(w, b))
        if len(v) != d + 1:
            raise ValueError(f"new_weights must return {d + 1} weights for degree {d}; got {len(v)}.")
        # B_k^n(t(u)) s^n with t = N/s, 1 - t = (s - N)/s: binom(n, k) N^k (s - N)^(n-k), a polynomial in u
        # and b, compared with its closed form binom(n, k) (bu)^k (1-u)^(n-k)
        Np, Sp = sympy.Poly(b * u, *gens), sympy.Poly(s, *gens)
        scaled = [Np**k * (Sp - Np) ** (d - k) * math.comb(d, k) for k in range(d + 1)]
        res = [(scaled[k] - sympy.Poly(math.comb(d, k) * (b * u) ** k * (1 - u) ** (d - k), *gens)).as_expr() for k in range(d + 1)]
        new_basis = [_bpoly(k, d, gens, u) for k in range(d + 1)]
        # denominator sum v_k B_k(u) against s^n sum w_k B_k(t(u)); numerator likewise with x_k
        res += _linear_residuals([(v[k], new_basis[k]) for k in range(d + 1)], w, scaled.__getitem__, gens)
        res += _linear_residuals([(v[k] * x[k], new_basis[k]) for k in range(d + 1)], x, lambda j: scaled[j] * w[j], gens)
        conditions.append(_zero_vector(res))
    steps = [
        ("Substitution", sympy.Tuple(_eq(t, tu), _eq(1 - t, one_minus))),
        ("$t^i(1-t)^{n-i}s^n$ with $s = (1-u) + bu$", tu**i * one_minus ** (n - i) * s**n),
        ("Powers combined (b > 0, 0 < u < 1)", _stage_bases(sympy.powsimp(tu**i * one_minus ** (n - i) * s**n, force=True))),
        ("So weight $w_i$ becomes", _eq(sympy.Symbol("w_i'"), b**i * sympy.Symbol("w_i"))),
    ]
    return Derivation("Rational reparametrization $t = bu/((1-u)+bu)$", "Notes §2.10", steps, _all(conditions), "general n",
                      (f"The whole numerator and denominator are also compared for {_scope(degrees)} with symbolic weights and points.",))


_LEIBNIZ_DATA = ((1, 2, Rational(1, 3), Rational(3, 2), 5), (0, 3, -1, 2, Rational(7, 2)))
_LEIBNIZ_PARAMETERS = (0, Rational(1, 5), Rational(1, 3), Rational(1, 2), Rational(3, 4), 1)


def rational_derivatives_leibniz(binomials=None, degrees=range(1, 5), orders=3):
    r"""Derivation of Bensid théorème 3.2 (Leibniz rule) for the derivatives of a rational curve:

    .. math:: B^{(r)}(t) = \frac{p^{(r)}(t) - \sum_{j=1}^r \binom{r}{j} w^{(j)}(t) B^{(r-j)}(t)}{w(t)},
              \qquad p = \sum w_i b_i B_i^n, \; w = \sum w_i B_i^n.

    Direct differentiation of the quotient by the quotient rule keeps :math:`B^{(k)} = N_k/w^{k+1}`
    with :math:`N_0 = p` and :math:`N_{k+1} = N_k' w - (k+1) N_k w'`. For each degree in ``degrees``
    and each r <= ``orders``, with symbolic weights, control values and t, the formula times
    :math:`w^{r+1}` is expanded and compared with :math:`N_r` (polynomials in t, the weights and the
    control values). :func:`course_lib.rational.rational_derivatives` is compared with
    :math:`N_r/w^{r+1}` on exact data (weights 1, 2, 1/3, 3/2, 5 and values 0, 3, -1, 2, 7/2,
    truncated to the degree) at t = 0, 1/5, 1/3, 1/2, 3/4, 1: on symbolic input its simplification
    of the quotients is too slow for the time budget of the course.

    Bensid théorème 3.1, théorème 3.2.

    Parameters
    ----------
    binomials : callable, optional
        ``binomials(r, j)`` replaces :math:`\binom{r}{j}` in the formula (to test a wrong rule).
    degrees : iterable of int, default 1..4
    orders : int, default 3
        Highest derivative order r.

    Returns
    -------
    Derivation
        Scope ``"n = 1..4, r = 1..3"`` by default.

    Raises
    ------
    TypeError, ValueError
        For a bad ``binomials``, range of degrees or order.

    Examples
    --------
    >>> rational_derivatives_leibniz(degrees=[1, 2], orders=2).verify()
    True
    >>> rational_derivatives_leibniz(lambda r, j: 1, degrees=[2], orders=2).verify()
    False
    """
    degrees = _degrees(degrees)
    if max(degrees) > len(_LEIBNIZ_DATA[0]) - 1:
        raise ValueError(f"degrees must be at most {len(_LEIBNIZ_DATA[0]) - 1} for this derivation; got {max(degrees)}.")
    orders = _degrees([orders], "orders")[0]
    binomials = _callable(binomials, "binomials") or (lambda r, j: math.comb(r, j))
    from sympy.polys.rings import ring

    rat = _lib("rational")
    conditions = []
    shown = None

    def quotient_numerators(R, T, pw, ww):
        """p, w and N_0..N_orders in the sparse ring R (pw, ww: coefficients of p and w)."""
        B = [T**k * (1 - T) ** (d - k) * math.comb(d, k) for k in range(d + 1)]
        P = sum((B[k] * pw[k] for k in range(d + 1)), R.zero)
        W = sum((B[k] * ww[k] for k in range(d + 1)), R.zero)
        Nq = [P]
        for k in range(orders):
            Nq.append(Nq[k].diff(T) * W - Nq[k] * W.diff(T) * (k + 1))
        return P, W, Nq

    def derivative(f, T, r):
        for _ in range(r):
            f = f.diff(T)
        return f

    for d in degrees:
        w = list(sympy.symbols(f"w0:{d + 1}", positive=True))
        x = _points("x", d + 1)
        R, T, *g = ring([t] + w + x, sympy.QQ)
        wg, xg = g[: d + 1], g[d + 1 :]
        P, W, N = quotient_numerators(R, T, [wg[k] * xg[k] for k in range(d + 1)], wg)
        dW = [derivative(W, T, r) for r in range(orders + 1)]
        res = []
        for r in range(1, orders + 1):
            # W^(r+1) times the formula: p^(r) W^r - sum_j binom(r, j) W^(j) N_(r-j) W^(j-1)
            formula = derivative(P, T, r) * W**r - sum((dW[j] * N[r - j] * W ** (j - 1) * binomials(r, j) for j in range(1, r + 1)), R.zero)
            res.append((formula - N[r]).as_expr())
        wv, xv = [list(v[: d + 1]) for v in _LEIBNIZ_DATA]
        R1, T1 = ring([t], sympy.QQ)
        _, W1, N1 = quotient_numerators(R1, T1, [R1(wv[k] * xv[k]) for k in range(d + 1)], [R1(v) for v in wv])
        for tv in _LEIBNIZ_PARAMETERS:
            lib = rat.rational_derivatives(xv, wv, tv, orders)
            Wt = W1(tv)
            for r in range(1, orders + 1):
                res.append(lib[r] - sympy.Rational(N1[r](tv)) / sympy.Rational(Wt) ** (r + 1))
        conditions.append(_zero_vector(res))
        if shown is None or d == min(max(degrees), 2):
            shown = (d, P.as_expr(), W.as_expr(), N[1].as_expr(), dict(zip(w + x, wv + xv)))
    d, p, W, N1, values = shown
    tv = _LEIBNIZ_PARAMETERS[1]
    lib = rat.rational_derivatives([values[k] for k in _points("x", d + 1)], [values[k] for k in sympy.symbols(f"w0:{d + 1}", positive=True)], tv, orders)
    steps = [
        ("Leibniz rule on $p = wB$ (théorème 3.1)", _eq(sympy.Symbol("p^{(r)}"), sympy.Sum(binomial(sympy.Symbol("r"), _j) * sympy.Symbol("w^{(j)}") * sympy.Symbol("B^{(r-j)}"), (_j, 0, sympy.Symbol("r"))))),
        (f"$p$ and $w$ for n = {d}", sympy.Tuple(sympy.collect(p, t), sympy.collect(W, t))),
        ("$B' = N_1/w^2$ with $N_1 = p'w - pw'$", sympy.factor(N1)),
        (f"course_lib.rational.rational_derivatives on the exact data at t = {tv}: $B, B', \\dots$", sympy.Tuple(*lib)),
    ]
    notes = ("Bensid théorème 3.2 writes w^j(t) for the derivative w^(j)(t) (and théorème 6.1 writes B^j(t) for B^(j)(t)).",)
    scope = f"{_scope(degrees)}, r = 1..{orders}" if orders > 1 else f"{_scope(degrees)}, r = 1"
    return Derivation("Derivatives of a rational Bézier curve (Leibniz rule)", "Bensid théorème 3.2", steps, _all(conditions), scope, notes)


def rational_quarter_circle(weights=None):
    r"""Derivation that Bensid exemple 3.2 is a quarter of the unit circle: points (1,0), (1,1), (0,1),
    weights 1, 1, 2 give :math:`B(t) = \big(\frac{1-t^2}{1+t^2}, \frac{2t}{1+t^2}\big)` and
    :math:`x^2 + y^2 = 1`.

    The curve is computed with :func:`course_lib.rational.rational_de_casteljau` at a symbolic t and
    compared with the numerator and denominator printed by the text; :math:`x^2 + y^2 - 1` is
    cancelled to 0. With :math:`t = \tan(\theta/2)` it is :math:`(\cos\theta, \sin\theta)`.

    Bensid exemple 3.2 (figure 3.2), exemple 3.3.

    Parameters
    ----------
    weights : sequence of 3 numbers, optional
        The weights, (1, 1, 2) by default.

    Returns
    -------
    Derivation
        Scope ``"n = 2"`` (one curve).

    Raises
    ------
    TypeError, ValueError
        As :func:`course_lib.rational.rational_de_casteljau`.

    Examples
    --------
    >>> rational_quarter_circle().verify()
    True
    >>> rational_quarter_circle([1, 1, 1]).verify()
    False
    """
    rat = _lib("rational")
    w = [1, 1, 2] if weights is None else list(weights)
    P = [[1, 0], [1, 1], [0, 1]]
    x, y = rat.rational_de_casteljau(P, w, t)
    num = [sympy.expand(sum(w[k] * P[k][c] * bernstein_expr(k, 2) for k in range(3))) for c in range(2)]
    den = sympy.expand(sum(w[k] * bernstein_expr(k, 2) for k in range(3)))
    theta = sympy.Symbol("theta")
    circle = sympy.cancel(x**2 + y**2 - 1)
    half = [sympy.simplify(sympy.trigsimp(v.subs(t, sympy.tan(theta / 2)))) for v in (x, y)]
    steps = [
        ("Numerator $\\sum w_i b_i B_i^2(t)$", sympy.Tuple(*num)),
        ("Denominator $\\sum w_i B_i^2(t)$", den),
        ("Curve (course_lib.rational.rational_de_casteljau, symbolic t)", sympy.Tuple(x, y)),
        ("$x^2 + y^2 - 1$", circle),
        ("With $t = \\tan(\\theta/2)$", sympy.Tuple(*half)),
        ("Bensid exemple 3.3: $B(1/2)$", sympy.Tuple(x.subs(t, Rational(1, 2)), y.subs(t, Rational(1, 2)))),
    ]
    check = _all(_eq(x**2 + y**2 - 1), _eq(num[0] - (1 - t**2)), _eq(num[1] - 2 * t), _eq(den - (1 + t**2)))
    return Derivation("Quarter circle as a rational quadratic", "Bensid exemple 3.2", steps, check, "n = 2")


def _reduce_trig(expr, c, s):
    """Reduce a polynomial in c = cos and s = sin modulo :math:`c^2 + s^2 = 1` (remainder in s)."""
    num, den = sympy.fraction(sympy.cancel(sympy.together(expr)))
    relation = sympy.Poly(s**2 + c**2 - 1, s)
    r = sympy.Poly(sympy.expand(num), s).rem(relation)
    return sympy.cancel(r.as_expr() / den)


def circular_arc_length(weight=None):
    r"""Derivation of :math:`e = \frac{2\sin(\theta/2)}{1 + 2\cos(\theta/2)}\,r` for the cubic circular arc,
    and of :math:`e \to \infty` as :math:`\theta \to 240°`.

    The quadratic arc of angle :math:`\theta`, symmetric about the x-axis, has
    :math:`P_0 = r(c, -s)`, :math:`P_1 = (r/c, 0)`, :math:`P_2 = r(c, s)` and weights
    :math:`1, c, 1` with :math:`c = \cos\frac\theta2`, :math:`s = \sin\frac\theta2`; it lies on
    :math:`x^2 + y^2 = r^2` (reduced modulo :math:`c^2 + s^2 = 1`). Degree elevation of the
    homogeneous points (:func:`course_lib.rational.rational_elevate`) gives the cubic; its first
    leg is :math:`P_1^* - P_0 = \frac{2rs}{1+2c}(s, c)`, tangent to the circle, of length e. The
    formula holds for :math:`0 < \theta < 4\pi/3` (:math:`1 + 2c > 0`) and is compared with
    :func:`course_lib.rational.arc_e_length`.

    Notes §2.11 (figure 2.18).

    Parameters
    ----------
    weight : sympy expression, optional
        The middle weight of the quadratic arc in the symbols ``c``, ``s`` (real); c by default.

    Returns
    -------
    Derivation
        Scope ``"n = 2, 3"`` (general angle).

    Raises
    ------
    TypeError
        If ``weight`` is not a sympy expression.

    Examples
    --------
    >>> circular_arc_length().verify()
    True
    >>> circular_arc_length(sympy.Integer(1)).verify()
    False
    """
    rat = _lib("rational")
    c, s = sympy.symbols("c s", real=True)
    r = sympy.Symbol("r", positive=True)
    theta = sympy.Symbol("theta", positive=True)
    w1 = c if weight is None else _expr(weight, "weight")
    P = [[r * c, -r * s], [r / c, 0], [r * c, r * s]]
    W = [1, w1, 1]
    num = [sum(W[k] * P[k][m] * bernstein_expr(k, 2) for k in range(3)) for m in range(2)]
    den = sum(W[k] * bernstein_expr(k, 2) for k in range(3))
    on_circle = _reduce_trig((num[0] ** 2 + num[1] ** 2 - r**2 * den**2) / r**2, c, s)
    Q, V = rat.rational_elevate(P, W)
    leg = [sympy.cancel(Q[1][m] - Q[0][m]) for m in range(2)]
    e = 2 * r * s / (1 + 2 * c)
    leg_expected = [e * s, e * c]
    tangency = _reduce_trig(leg[0] * P[0][0] + leg[1] * P[0][1], c, s)
    length2 = _reduce_trig(leg[0] ** 2 + leg[1] ** 2 - e**2, c, s)
    e_theta = e.subs({s: sympy.sin(theta / 2), c: sympy.cos(theta / 2)})
    lib_e = rat.arc_e_length(theta, r)
    limit_e = sympy.limit(e_theta, theta, 4 * sympy.pi / 3, "-")
    limit_p1 = sympy.limit(r / sympy.cos(theta / 2), theta, sympy.pi, "-")
    steps = [
        ("Quadratic arc: points and weights", sympy.Tuple(sympy.Tuple(*[sympy.Tuple(*p) for p in P]), sympy.Tuple(*W))),
        ("$x_n^2 + y_n^2 - r^2 d^2$ reduced with $c^2 + s^2 = 1$", on_circle),
        ("Degree elevation (course_lib.rational.rational_elevate): points", sympy.Tuple(*[sympy.Tuple(*[sympy.factor(v) for v in q]) for q in Q])),
        ("weights", sympy.Tuple(*V)),
        ("First leg $P_1^* - P_0^*$", sympy.Tuple(*[sympy.factor(v) for v in leg])),
        ("Its length e, from $|P_1^* - P_0^*|^2 = e^2$ modulo $c^2 + s^2 = 1$", _eq(sympy.Symbol("e"), e_theta)),
        ("Tangency: $(P_1^* - P_0^*)\\cdot P_0^* = 0$ modulo $c^2+s^2=1$", tangency),
        ("$e$ as $\\theta \\to 4\\pi/3$ (240°) from below", limit_e),
        ("Degree 2: $|P_1| = r/\\cos(\\theta/2)$ as $\\theta \\to \\pi$ from below", limit_p1),
    ]
    check = _all(
        _eq(on_circle),
        _eq(sympy.Matrix([_reduce_trig(a - b, c, s) for a, b in zip(leg, leg_expected)]), sympy.zeros(2, 1)),
        _eq(length2),
        _eq(tangency),
        _eq(e_theta - lib_e),
        _eq(limit_e, sympy.oo),
        _eq(limit_p1, sympy.oo),
    )
    return Derivation("Circular arcs: the length e of the cubic arc", "Notes §2.11", steps, check, "n = 2, 3",
                      ("e > 0 needs 1 + 2 cos(theta/2) > 0, i.e. 0 < theta < 240 degrees; the weights 1, (1 + 2c)/3, (1 + 2c)/3, 1 stay positive there.",))


def full_circle_degree5(points=None, weights=None):
    r"""Derivation of the full circle as one rational Bézier curve of degree 5 with weights
    :math:`1, \frac15, \frac15, \frac15, \frac15, 1` (the Notes give no control points).

    Own derivation: with :math:`P_0 = P_5 = (1, 0)` and the mirror ansatz :math:`P_4 = \bar P_1`,
    :math:`P_3 = \bar P_2` (reflection in the x-axis), the identity
    :math:`|\sum w_i P_i B_i^5|^2 - (\sum w_i B_i^5)^2 \equiv 0` gives 10 coefficient equations in
    :math:`x_1, y_1, x_2, y_2`, solved by ``sympy.solve``: the constant curve and
    :math:`(1, \pm 4), (-3, \pm 2)`. The points of :func:`course_lib.rational.full_circle_degree5` are
    then verified: they satisfy the identity, the curve is closed, the angle increases
    (:math:`xy' - yx'` has no root in [0, 1]) and the curve meets its start point only at t = 0 and
    t = 1 (exact root counts), so it runs round the circle exactly once.

    Notes §2.11 (figure 2.19).

    Parameters
    ----------
    points, weights : sequences, optional
        The data to verify (by default those of the course's function).

    Returns
    -------
    Derivation
        Scope ``"n = 5"``.

    Raises
    ------
    TypeError, ValueError
        For points or weights of the wrong shape.

    Examples
    --------
    >>> full_circle_degree5().verify()
    True
    >>> full_circle_degree5(weights=[1, 1, 1, 1, 1, 1]).verify()
    False
    """
    rat = _lib("rational")
    lib_points, lib_weights = rat.full_circle_degree5()
    P = [list(map(sympy.sympify, p)) for p in (lib_points if points is None else points)]
    w = [sympy.sympify(v) for v in (lib_weights if weights is None else weights)]
    if len(P) != 6 or len(w) != 6 or any(len(p) != 2 for p in P):
        raise ValueError(f"points and weights must describe a degree-5 planar curve: 6 points (x, y) and 6 weights; got {len(P)} points and {len(w)} weights.")
    x1, y1, x2, y2 = sympy.symbols("x1 y1 x2 y2", real=True)
    fifth = Rational(1, 5)
    ws = [1, fifth, fifth, fifth, fifth, 1]
    ansatz = [(1, 0), (x1, y1), (x2, y2), (x2, -y2), (x1, -y1), (1, 0)]

    def parts(pts, wts):
        X = sympy.expand(sum(wts[k] * pts[k][0] * bernstein_expr(k, 5) for k in range(6)))
        Y = sympy.expand(sum(wts[k] * pts[k][1] * bernstein_expr(k, 5) for k in range(6)))
        W = sympy.expand(sum(wts[k] * bernstein_expr(k, 5) for k in range(6)))
        return X, Y, W

    X, Y, W = parts(ansatz, ws)
    equations = [e for e in sympy.Poly(sympy.expand(X**2 + Y**2 - W**2), t).all_coeffs() if e != 0]
    solutions = sympy.solve(equations, [x1, y1, x2, y2], dict=True)
    X, Y, W = parts(P, w)
    identity = sympy.expand(X**2 + Y**2 - W**2)
    angle = sympy.Poly(sympy.expand(X * sympy.diff(Y, t) - Y * sympy.diff(X, t)), t)
    start = [sympy.expand(X - P[0][0] * W), sympy.expand(Y - P[0][1] * W)]
    meet = sympy.Poly(sympy.gcd(start[0], start[1]), t)
    interior_meetings = meet.count_roots(0, 1) - sum(1 for v in (0, 1) if meet.eval(v) == 0)
    steps = [
        ("Ansatz: $P_0 = P_5 = (1, 0)$, $P_4, P_3$ mirror images of $P_1, P_2$", sympy.Tuple(*[sympy.Tuple(*p) for p in ansatz])),
        ("Coefficient equations of $|\\sum w_iP_iB_i^5|^2 - (\\sum w_iB_i^5)^2$", sympy.Tuple(*equations)),
        ("Solutions (sympy.solve)", sympy.Tuple(*[sympy.Dict(sol) for sol in solutions])),
        ("Points verified (course_lib.rational.full_circle_degree5)", sympy.Tuple(*[sympy.Tuple(*p) for p in P])),
        ("$x_n^2 + y_n^2 - d^2$", identity),
        ("Angle speed numerator $x_n y_n' - y_n x_n'$", angle.as_expr()),
        ("Its roots in [0, 1] (exact count)", angle.count_roots(0, 1)),
        ("Meetings with the start point for 0 < t < 1", interior_meetings),
    ]
    check = _all(
        _eq(identity),
        _eq(sympy.Matrix(P[0]) - sympy.Matrix(P[5]), sympy.zeros(2, 1)),
        _eq(angle.count_roots(0, 1)),
        sympy.Gt(angle.eval(0), 0),
        _eq(interior_meetings),
        _eq(sympy.Integer(len([sol for sol in solutions if sol[y1] != 0])) - 2),
    )
    notes = ("The points depend on the choice of start point and orientation; with P_0 = (1, 0) and counter-clockwise motion "
             "they are (1, 0), (1, 4), (-3, 2), (-3, -2), (1, -4), (1, 0) for the unit circle.",)
    return Derivation("Full circle as a degree-5 rational Bézier curve", "Notes §2.11", steps, check, "n = 5", notes)


def cubic_circle_error(lam=None):
    r"""Derivation of the cubic quarter circle :math:`\lambda = 4(\sqrt2 - 1)/3` and of the exact maximum
    of :math:`|x^2 + y^2 - 1|` on [0, 1].

    :func:`course_lib.bezier.de_casteljau` at t = 1/2 on :math:`(1,0), (1,\lambda), (\lambda,1), (0,1)`
    with a symbolic :math:`\lambda` gives :math:`((4+3\lambda)/8, (4+3\lambda)/8)`; solving
    :math:`(4+3\lambda)/8 = \sqrt2/2` gives :math:`\lambda`. Then
    :math:`f(t) = x^2 + y^2 - 1 = 8(3 - 2\sqrt2)^2\,t^2(1-t)^2(t-\tfrac12)^2 \ge 0`; the roots of
    :math:`f'` are found exactly (sympy.roots), the maximum is
    :math:`f(\tfrac12 \pm \tfrac{\sqrt3}{6}) = \tfrac{17}{54} - \tfrac{2\sqrt2}{9} \approx 0.000545134`,
    slightly above the maximum 0.00054259 of Benítez's grid t = 0, 0.05, ..., 1.

    Benítez §5.3 (Ejemplo, figura 9), Problema 5.

    Parameters
    ----------
    lam : number or sympy expression, optional
        The value of :math:`\lambda` to test; by default :func:`course_lib.bezier.cubic_circle_lambda`.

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
    bez = _lib("bezier")
    L = sympy.Symbol("lambda", real=True)
    mid = bez.de_casteljau([[1, 0], [1, L], [L, 1], [0, 1]], Rational(1, 2))
    solved = sympy.solve(sympy.Eq(mid[0], sympy.sqrt(2) / 2), L)
    value = bez.cubic_circle_lambda() if lam is None else _expr(lam, "lam")
    if not value.is_number or value.is_real is False:
        raise TypeError(f"lam must be a real number (exact or a sympy constant expression); got {value}.")
    x, y = bez.de_casteljau([[1, 0], [1, value], [value, 1], [0, 1]], t)
    f = sympy.expand(x**2 + y**2 - 1)
    closed = 8 * (3 - 2 * sympy.sqrt(2)) ** 2 * t**2 * (1 - t) ** 2 * (t - Rational(1, 2)) ** 2
    df = sympy.expand(sympy.diff(f, t))
    lead = sympy.Poly(df, t).LC()
    crit = sympy.roots(sympy.Poly(sympy.expand(sympy.cancel(df / lead)), t)) if lead != 0 else {}
    crit = [r for r in crit if r.is_real and 0 <= r <= 1]
    candidates = sorted(set(crit) | {_ZERO, _ONE}, key=lambda r: sympy.N(r, 30))
    values = [sympy.radsimp(sympy.expand(f.subs(t, r))) for r in candidates]
    best = max(range(len(values)), key=lambda k: abs(sympy.N(values[k], 40)))
    t_star, f_max = candidates[best], values[best]
    grid = [Rational(k, 20) for k in range(21)]
    grid_values = [sympy.expand(f.subs(t, q)) for q in grid]
    g_best = max(range(21), key=lambda k: abs(sympy.N(grid_values[k], 40)))
    printed_q4 = ((-1, 0), (-1, value), (-value, 1), (0, 1))
    q4 = tuple(tuple(sympy.sympify(v) for v in row) for row in bez.quarter_circle_cubic(quadrant=4))
    s3 = tuple((sympy.sympify(p[0]), -sympy.sympify(p[1])) for p in ((1, 0), (1, value), (value, 1), (0, 1)))
    steps = [
        ("$r(1/2)$ by de Casteljau with symbolic $\\lambda$", sympy.Tuple(*mid)),
        ("$(4 + 3\\lambda)/8 = \\sqrt2/2$ solved", sympy.Tuple(*solved)),
        ("$f(t) = x^2 + y^2 - 1$", sympy.collect(f, t)),
        ("Factored", closed),
        ("Critical points of f in [0, 1] (sympy.roots of f')", sympy.Tuple(*candidates)),
        ("f at the critical points", sympy.Tuple(*values)),
        ("Exact maximum of |f| on [0, 1] and where", sympy.Tuple(f_max, t_star)),
        ("Its decimal value", sympy.N(f_max, 12)),
        (f"Grid maximum (Benítez Problema 5), at t = {grid[g_best]}", sympy.Tuple(grid_values[g_best], sympy.N(grid_values[g_best], 12))),
        ("Fourth quadrant: image of the first under $S_3(x, y) = (x, -y)$", sympy.Tuple(*[sympy.Tuple(*p) for p in s3])),
    ]
    check = _all(
        _eq(sympy.Matrix(list(mid)), sympy.Matrix([(4 + 3 * L) / 8, (4 + 3 * L) / 8])),
        _eq(mid[0].subs(L, value), sympy.sqrt(2) / 2),
        _eq(value, 4 * (sympy.sqrt(2) - 1) / 3),
        _eq(f - sympy.expand(closed)),
        _eq(df.subs(t, t_star)),
        sympy.Lt(sympy.diff(f, t, 2).subs(t, t_star), 0),
        _eq(f_max - (Rational(17, 54) - 2 * sympy.sqrt(2) / 9)),
        sympy.Gt(f_max - grid_values[g_best], 0),
        _eq(sympy.Matrix(q4) - sympy.Matrix(s3), sympy.zeros(4, 2)),
        sympy.Ne((sympy.Matrix(printed_q4) - sympy.Matrix(s3))[0, 0], 0),
    )
    notes = (
        f"The grid value 0.00054259 of Benítez Problema 5 is the maximum over t = 0, 0.05, ..., 1 (reached at t = 0.2 and 0.8); "
        f"the exact maximum over [0, 1] is 17/54 - 2*sqrt(2)/9 = {sympy.N(Rational(17, 54) - 2 * sympy.sqrt(2) / 9, 9)} at t = 1/2 -+ sqrt(3)/6.",
        "Benítez §5.3 lists the fourth-quadrant cubic as B[(-1,0),(-1,lambda),(-lambda,1),(0,1)], which repeats the second quadrant; "
        "the image of the first quadrant under S_3(x, y) = (x, -y) is B[(1,0),(1,-lambda),(lambda,-1),(0,-1)].",
    )
    return Derivation("Cubic approximation of a quarter circle and its error", "Benítez §5.3, Problema 5", steps, check, "n = 3", notes)


# ==============================================================================================
# B-splines and NURBS
# ==============================================================================================

#: Knot vector of Bensid exemple 4.1 (and exemples 5.1, 5.3).
EXAMPLE_4_1_KNOTS = (1, 2, 4, 5, 7, 9, 11)


def _text_example_4_1():
    """The basis functions of Bensid exemple 4.1 as printed: {(i, d): [((a, b), expr), ...]}."""
    U = EXAMPLE_4_1_KNOTS
    T = {(k, 0): [((U[k], U[k + 1]), _ONE)] for k in range(6)}
    half = Rational(1, 2)
    T[(0, 1)] = [((1, 2), t - 1), ((2, 4), (4 - t) * half)]
    T[(1, 1)] = [((2, 4), (t - 2) * half), ((4, 5), 5 - t)]
    T[(2, 1)] = [((4, 5), t - 4), ((5, 7), (7 - t) * half)]
    T[(3, 1)] = [((5, 7), (t - 5) * half), ((7, 9), (9 - t) * half)]
    T[(4, 1)] = [((7, 9), (t - 7) * half), ((9, 11), (11 - t) * half)]
    T[(0, 2)] = [((1, 2), (t - 1) ** 2 / 3), ((2, 4), (4 - t) * (t - 1) / 6 + (t - 2) * (5 - t) / 6), ((4, 5), (5 - t) ** 2 / 3)]
    T[(1, 2)] = [((2, 4), (t - 2) ** 2 / 6), ((4, 5), (5 - t) * (t - 2) / 3 + (t - 4) * (7 - t) / 3), ((5, 7), (7 - t) ** 2 / 6)]
    T[(2, 2)] = [((4, 5), (t - 4) ** 2 / 3), ((5, 7), (7 - t) * (t - 4) / 6 + (t - 5) * (9 - t) / 8), ((7, 9), (9 - t) ** 2 / 8)]
    T[(3, 2)] = [((5, 7), (t - 5) ** 2 / 8), ((7, 9), (9 - t) * (t - 5) / 8 + (t - 7) * (11 - t) / 8), ((9, 11), (11 - t) ** 2 / 8)]
    return T


def _pieces(i, d, knots):
    """{(a, b): expr} of N_{i,d} from course_lib.bspline.basis_piecewise (symbol t)."""
    return {tuple(span): expr for span, expr in _lib("bspline").basis_piecewise(i, d, list(knots), t)}


def _span_basis(U, d, j, x=None):
    """All :math:`N_{k,p}` (p <= d) on the span :math:`[U_j, U_{j+1})` by the Cox–de Boor recursion,
    for numeric or symbolic knots (a term whose denominator is structurally zero is dropped)."""
    x = t if x is None else x
    m = len(U) - 1
    N = {(k, 0): (_ONE if k == j else _ZERO) for k in range(m)}
    for p in range(1, d + 1):
        for k in range(m - p):
            value = _ZERO
            left, right = U[k + p] - U[k], U[k + p + 1] - U[k + 1]
            if N[(k, p - 1)] != 0 and left != 0:
                value += (x - U[k]) / left * N[(k, p - 1)]
            if N[(k + 1, p - 1)] != 0 and right != 0:
                value += (U[k + p + 1] - x) / right * N[(k + 1, p - 1)]
            N[(k, p)] = value
    return N


def bspline_basis_example(text=None):
    r"""Derivation of every basis function of Bensid exemple 4.1, :math:`U = (1, 2, 4, 5, 7, 9, 11)`,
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
    >>> wrong = _text_example_4_1()
    >>> wrong[(2, 2)] = [((4, 5), (t - 4)**2 / 3), ((5, 7), (7 - t)*(t - 4)/6 + (t - 5)*(9 - t)/6), ((7, 9), (9 - t)**2 / 8)]
    >>> bspline_basis_example(wrong).verify()
    False
    """
    printed = _text_example_4_1() if text is None else text
    if not isinstance(printed, dict):
        raise TypeError(f"text must be a dict {{(i, d): [((a, b), expr), ...]}}; got {type(printed).__name__}.")
    U = EXAMPLE_4_1_KNOTS
    rows = []
    residuals = []
    for d in range(3):
        for k in range(len(U) - 1 - d):
            derived = _pieces(k, d, U)
            given = {tuple(span): sympy.sympify(e) for span, e in printed.get((k, d), [])}
            for span in sorted(set(derived) | set(given)):
                a = derived.get(span, _ZERO)
                b = given.get(span, _ZERO)
                diff = sympy.expand(a - b)
                residuals.append(diff)
                rows.append((sympy.Symbol(f"N_{{{k},{d}}}"), sympy.Interval.Ropen(*span), sympy.factor(a), b, diff))
    table = Table(("function", "span", "derived", "text", "difference"), *rows)
    n02 = _pieces(0, 2, U)[(4, 5)]
    printed_51 = (5 - t**2) / 3
    steps = [
        ("Cox–de Boor recursion (définition 4.1)", _eq(sympy.Symbol("N_{i,d}"), (t - sympy.Symbol("t_i")) / (sympy.Symbol("t_{i+d}") - sympy.Symbol("t_i")) * sympy.Symbol("N_{i,d-1}") + (sympy.Symbol("t_{i+d+1}") - t) / (sympy.Symbol("t_{i+d+1}") - sympy.Symbol("t_{i+1}")) * sympy.Symbol("N_{i+1,d-1}"))),
        ("Every function and span: derived, printed, difference", table),
        ("Bensid exemple 5.1 writes $N_{0,2} = (5 - t^2)/3$ on [4, 5); derived", sympy.factor(n02)),
    ]
    check = _all(_zero_vector(residuals), sympy.Ne(sympy.expand(n02 - printed_51), 0))
    notes = (
        "All basis functions printed in Bensid exemple 4.1 agree with the recursion.",
        "Bensid définition 4.1 says the recursion holds 'pour d > 1'; it is needed (and used in exemple 4.1) for d >= 1.",
        "Bensid exemple 5.1 copies N_{0,2} on [4, 5) as (5 - t^2)/3; the function is (5 - t)^2/3.",
        "Bensid §4.3.2 states N_{i,k}(t) > 0 for every real t; the functions vanish outside [t_i, t_{i+k+1}), so the property is N_{i,k}(t) >= 0.",
    )
    return Derivation("B-spline basis functions of Bensid exemple 4.1", "Bensid exemple 4.1", steps, check, "d = 0..2", notes)


def bspline_derivative_recurrence(factor=None, degrees=range(1, 4)):
    r"""Derivation of Bensid lemme 4.1,
    :math:`N'_{i,d}(t) = \frac{d}{t_{i+d} - t_i}N_{i,d-1}(t) - \frac{d}{t_{i+d+1} - t_{i+1}}N_{i+1,d-1}(t)`.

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
    degrees = _degrees(degrees)
    if max(degrees) > 3:
        raise ValueError(f"degrees must be at most 3 (the symbolic case has 5 knots); got {max(degrees)}.")
    factor = _callable(factor, "factor") or (lambda d: d)
    U = EXAMPLE_4_1_KNOTS
    m = len(U) - 1
    residuals = []
    for d in degrees:
        c = sympy.sympify(factor(d))
        for k in range(m - d):
            own, lower, upper = _pieces(k, d, U), _pieces(k, d - 1, U), _pieces(k + 1, d - 1, U)
            for span in sorted(set(own) | set(lower) | set(upper)):
                rhs = c / (U[k + d] - U[k]) * lower.get(span, _ZERO) - c / (U[k + d + 1] - U[k + 1]) * upper.get(span, _ZERO)
                residuals.append(sympy.expand(sympy.diff(own.get(span, _ZERO), t) - rhs))
    tau = sympy.symbols("tau0:5", real=True)
    symbolic = []
    for d in degrees:
        c = sympy.sympify(factor(d))
        for j in range(4):
            N = _span_basis(tau, d, j)
            for k in range(4 - d):
                rhs = c / (tau[k + d] - tau[k]) * N[(k, d - 1)] - c / (tau[k + d + 1] - tau[k + 1]) * N[(k + 1, d - 1)]
                symbolic.append(sympy.cancel(sympy.diff(N[(k, d)], t) - rhs))
    example = _span_basis(tau, 2, 1)
    steps = [
        ("Example knots (1, 2, 4, 5, 7, 9, 11): $N_{0,2}'$ on [2, 4)", sympy.factor(sympy.diff(_pieces(0, 2, U)[(2, 4)], t))),
        ("Right-hand side on [2, 4)", sympy.factor(2 * _pieces(0, 1, U)[(2, 4)] / 3 - 2 * _pieces(1, 1, U)[(2, 4)] / 3)),
        ("Symbolic knots: $N_{0,2}$ on $[\\tau_1, \\tau_2)$", sympy.factor(example[(0, 2)])),
        ("Its derivative minus the right-hand side, cancelled", sympy.cancel(sympy.diff(example[(0, 2)], t) - 2 / (tau[2] - tau[0]) * example[(0, 1)] + 2 / (tau[3] - tau[1]) * example[(1, 1)])),
    ]
    notes = ("In the proof of Bensid lemme 4.1 some denominators lose a term (t_{i+d+1} for t_{i+d+1} - t_{i+1}) and the induction "
             "hypothesis is said to be applied to N'_{i,d+1} instead of N'_{i+1,d}; the statement itself is right.",)
    scope = f"d = {degrees[0]}..{degrees[-1]}" if len(degrees) > 1 else f"d = {degrees[0]}"
    return Derivation("Derivative of the B-spline basis functions", "Bensid lemme 4.1", steps, _all(_zero_vector(residuals), _zero_vector(symbolic)), scope, notes)


def bspline_partition_of_unity(valid=None, degrees=range(0, 4)):
    r"""Derivation of the partition of unity :math:`\sum_{j=r-d}^{r} N_{j,d}(t) = 1` on the spans
    :math:`[t_r, t_{r+1})` with :math:`d \le r \le m-d-1`, i.e. on the domain :math:`[t_d, t_{m-d}]`,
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
    degrees = _degrees(degrees, minimum=0)
    valid = _callable(valid, "valid") or (lambda d, m: range(d, m - d))
    bsp = _lib("bspline")
    U = EXAMPLE_4_1_KNOTS
    m = len(U) - 1
    conditions = []
    rows = []
    for d in degrees:
        claimed = set(valid(d, m))
        funcs = [_pieces(k, d, U) for k in range(m - d)]
        for r in range(m):
            span = (U[r], U[r + 1])
            total = sympy.expand(sum((funcs[k].get(span, _ZERO) for k in range(max(0, r - d), min(r, m - d - 1) + 1)), _ZERO))
            rows.append((d, sympy.Interval.Ropen(*span), sympy.factor(total)))
            conditions.append(_eq(total - 1) if r in claimed else sympy.Ne(total, 1))
        lo, hi = bsp.partition_of_unity_range(list(U), d) if d <= 2 else (U[d], U[m - d])
        conditions.append(_eq(sympy.Matrix([lo - U[d], hi - U[m - d]]), sympy.zeros(2, 1)))
    steps = [
        ("Sum of the basis functions on every span", Table(("d", "span", "sum"), *rows)),
        ("Counterexample to Bensid §4.3.4: d = 2, r = 0, on [1, 2)", sympy.factor(_pieces(0, 2, U)[(1, 2)])),
    ]
    notes = ("Bensid §4.3.4 claims the sum is 1 on [t_r, t_{r+1}] for every 0 <= r <= m; it holds only for d <= r <= m - d - 1, "
             "i.e. on [t_d, t_{m-d}] (with the sum over the functions that exist).",)
    scope = f"d = {degrees[0]}..{degrees[-1]}" if len(degrees) > 1 else f"d = {degrees[0]}"
    return Derivation("Partition of unity of the B-spline basis", "Bensid §4.3.4", steps, _all(conditions), scope, notes)


def _piece_at(pieces, span):
    """The polynomial of a piecewise function on ``span`` (a sub-interval of one of its spans), or 0."""
    for (a, b), expr in pieces.items():
        if a <= span[0] and span[1] <= b:
            return expr
    return _ZERO


def _curve_on_span(points, knots, d, span):
    """:math:`\\sum_i b_i N_{i,d}(t)` on ``span`` (expanded), from basis_piecewise."""
    return sympy.expand(sum((points[k] * _piece_at(_pieces(k, d, knots), span) for k in range(len(knots) - d - 1)), _ZERO))


def boehm_knot_insertion(alpha=None, inserted=(2, 1, Rational(1, 2))):
    r"""Derivation that Boehm's knot insertion leaves a B-spline curve unchanged (Bensid théorème 5.1).

    For the knot vector of exemple 5.4, (0, 0, 0, 1, 3, 3, 3), degree 2 and symbolic control points
    :math:`b_0, \dots, b_3`, each knot of ``inserted`` is inserted with
    :func:`course_lib.bspline.insert_knot`; the old and the new curve are compared on every span of the
    new knot vector. Bensid lemme 5.2 (each old basis function as a combination of the new ones) is
    checked on every span too.

    Bensid lemme 5.2, théorème 5.1, exemple 5.4.

    Parameters
    ----------
    alpha : callable, optional
        ``alpha(that, knots, i, d)`` gives :math:`\alpha_i`; when given, the new points are computed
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
    alpha = _callable(alpha, "alpha")
    bsp = _lib("bspline")
    U = (0, 0, 0, 1, 3, 3, 3)
    d = 2
    b = _points("b", 4)
    conditions = []
    shown = []
    if isinstance(inserted, (str, bytes)) or not hasattr(inserted, "__iter__"):
        raise TypeError(f"inserted must be a sequence of exact numbers; got {inserted!r}.")
    for th in inserted:
        th = _expr(th, "inserted knot")
        if not th.is_Rational:
            raise TypeError(f"Inserted knots must be exact rational numbers; got {th}.")
        if not U[d] <= th <= U[len(U) - 1 - d]:
            raise ValueError(f"An inserted knot must lie in the domain [t_{d}, t_{len(U) - 1 - d}] = [{U[d]}, {U[len(U) - 1 - d]}]; got {th}.")
        if alpha is None:
            newP, newU = bsp.insert_knot(b, list(U), d, th)
            newP, newU = list(newP), tuple(newU)
        else:
            s = max(k for k in range(len(U) - 1) if U[k] <= th and U[k] < U[k + 1]) if th < U[-1] else len(U) - d - 2
            newU = tuple(U[: s + 1]) + (th,) + tuple(U[s + 1 :])
            a = {k: alpha(th, U, k, d) for k in range(s - d + 1, s + 1)}
            newP = [b[k] for k in range(s - d + 1)] + [(1 - a[k]) * b[k - 1] + a[k] * b[k] for k in range(s - d + 1, s + 1)] + [b[k - 1] for k in range(s + 1, len(b) + 1)]
        spans = [(newU[k], newU[k + 1]) for k in range(d, len(newU) - d - 1) if newU[k] < newU[k + 1]]
        for span in spans:
            conditions.append(_eq(_curve_on_span(newP, newU, d, span) - _curve_on_span(b, U, d, span)))
        # lemme 5.2 on every span of the new knots, with s the span of the inserted knot
        s = max(k for k in range(len(U) - 1) if U[k] <= th and U[k] < U[k + 1])
        old = [_pieces(k, d, U) for k in range(len(U) - d - 1)]
        new = [_pieces(k, d, newU) for k in range(len(newU) - d - 1)]
        all_spans = [(newU[k], newU[k + 1]) for k in range(len(newU) - 1) if newU[k] < newU[k + 1]]
        for k in range(len(old)):
            for span in all_spans:
                if k <= s - d - 1:
                    comb = new[k].get(span, _ZERO)
                elif k <= s:
                    comb = _ZERO
                    if newU[k + d + 1] != newU[k]:
                        comb += (th - newU[k]) / (newU[k + d + 1] - newU[k]) * new[k].get(span, _ZERO)
                    if newU[k + d + 2] != newU[k + 1]:
                        comb += (newU[k + d + 2] - th) / (newU[k + d + 2] - newU[k + 1]) * new[k + 1].get(span, _ZERO)
                else:
                    comb = new[k + 1].get(span, _ZERO)
                conditions.append(_eq(sympy.expand(_piece_at(old[k], span) - comb)))
        shown.append((th, newU, newP))
    th, newU, newP = shown[0]
    numeric = bsp.insert_knot([[0, 0], [6, 12], [12, 12], [16, 4]], list(U), d, 2)[0]
    steps = [
        (f"Insert $\\hat t = {sympy.latex(th)}$: new knots", sympy.Tuple(*newU)),
        ("New control points", sympy.Tuple(*[sympy.expand(v) for v in newP])),
        ("Old curve on the first span of the domain", _curve_on_span(b, U, d, (0, 1))),
        ("Bensid exemple 5.4 with its numbers: new points", sympy.Tuple(*[sympy.Tuple(*row) for row in numeric.tolist()])),
    ]
    notes = (
        "Bensid théorème 5.1: the restatement at the end of the proof writes alpha_i = (t^ - t_i)/(t_{i+d-1} - t_i); "
        "the statement's t_{i+d} is right (it is what exemple 5.4 uses).",
        "Bensid lemme 5.2 gives the third case for i > s + 1; it holds for i >= s + 1 (i = s + 1 is in no other case).",
    )
    return Derivation("Boehm knot insertion", "Bensid théorème 5.1, lemme 5.2", steps, _all(conditions), "d = 2", notes)


def de_boor_cox_de_boor(alpha=None):
    r"""Derivation that the de Boor triangle equals the Cox–de Boor sum :math:`\sum_i b_i N_{i,d}(t)`
    on a span (Bensid lemme 5.1, §5.5.2).

    With the knots of exemple 5.1, degree 2, symbolic control points and a symbolic t, the de Boor
    recursion :math:`b_i^j = (1-\alpha_i^j)b_{i-1}^{j-1} + \alpha_i^j b_i^{j-1}`,
    :math:`\alpha_i^j = \frac{t - t_i}{t_{i+d-j+1} - t_i}`, is run on the spans [4, 5) and [5, 7);
    every level j satisfies lemme 5.1, :math:`B(t) = \sum_{i=r-d+j}^{r} b_i^j N_{i,d-j}(t)`, and the
    last one is the curve. :func:`course_lib.bspline.de_boor` (symbolic points, exact t) agrees at
    t = 17/4 and t = 6; the exact values of exemple 5.3 are compared with the printed ones.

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
    >>> de_boor_cox_de_boor(lambda x, U, i, j, d: (x - U[i]) / (U[i + d + 1] - U[i])).verify()
    False
    """
    alpha = _callable(alpha, "alpha") or (lambda x, U, k, j, d: (x - U[k]) / (U[k + d - j + 1] - U[k]))
    bsp = _lib("bspline")
    U = EXAMPLE_4_1_KNOTS
    d = 2
    b = _points("b", 4)
    conditions = []
    tables = {}
    for r, probe in ((2, Rational(17, 4)), (3, 6)):
        span = (U[r], U[r + 1])
        level = {k: b[k] for k in range(r - d, r + 1)}
        levels = [level]
        for j in range(1, d + 1):
            level = {k: sympy.expand((1 - alpha(t, U, k, j, d)) * levels[-1][k - 1] + alpha(t, U, k, j, d) * levels[-1][k]) for k in range(r - d + j, r + 1)}
            levels.append(level)
        curve = _curve_on_span(b, U, d, span)
        for j, lev in enumerate(levels):
            lemma = sum((lev[k] * _pieces(k, d - j, U).get(span, _ZERO) for k in lev), _ZERO)
            conditions.append(_eq(sympy.expand(lemma - curve)))
        lib_point = bsp.de_boor(b, list(U), d, probe)
        conditions.append(_eq(sympy.expand(lib_point - levels[-1][r].subs(t, probe))))
        tables[r] = levels
    example = bsp.de_boor_levels([[-4, -1], [-2, 1], [1, 3], [3, 1]], list(U), d, Rational(17, 4))
    b21, b22 = example.points[1][2], example.points[2][2]
    printed_b21, printed_b22 = Q(["-1.751", "0.667"]), Q(["-2.313", "0.542"])
    steps = [
        ("de Boor levels on [4, 5) (r = 2)", sympy.Tuple(*[sympy.Tuple(*[sympy.collect(v, b) for v in lev.values()]) for lev in tables[2]])),
        ("Cox–de Boor sum on [4, 5)", sympy.collect(_curve_on_span(b, U, d, (4, 5)), b)),
        ("Bensid exemple 5.3 exactly: $b_2^1$ and $B(17/4) = b_2^2$", sympy.Tuple(sympy.Tuple(*b21), sympy.Tuple(*b22))),
        ("As printed", sympy.Tuple(sympy.Tuple(*printed_b21), sympy.Tuple(*printed_b22))),
    ]
    check = _all(conditions, sympy.Ne(b21[1], printed_b21[1]), sympy.Ne(b22[1], printed_b22[1]))
    notes = ("Bensid exemple 5.3 prints b_2^1 = (-1.751, 0.667); exactly b_2^1 = (11/12)(-2, 1) + (1/12)(1, 3) = (-7/4, 7/6), "
             "and the slip propagates: B(4.25) = (-37/16, 2/3) = (-2.3125, 0.6667), not (-2.313, 0.542).",)
    return Derivation("De Boor triangle = Cox–de Boor sum", "Bensid §5.5, lemme 5.1", steps, check, "d = 2", notes)


def nurbs_circle(data=None):
    r"""Derivation that the corrected 7-point NURBS circle (and the 9-point one) satisfies
    :math:`x^2 + y^2 = 1` exactly on every span.

    The data come from :func:`course_lib.nurbs.circle`: points (1,0), (1,1), (-1,1), (-1,0), (-1,-1),
    (1,-1), (1,0), weights 1, 1/2, 1/2, 1, 1/2, 1/2, 1, knots (0,0,0,1/4,1/2,1/2,3/4,1,1,1), degree 2.
    On each span the numerators :math:`\sum w_i x_i N_{i,2}`, :math:`\sum w_i y_i N_{i,2}` and the
    denominator :math:`\sum w_i N_{i,2}` (:func:`course_lib.bspline.basis_piecewise`) satisfy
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
    >>> P, w, U, d = _lib("nurbs").circle()
    >>> nurbs_circle((P, [1] * 7, U)).verify()
    False
    """
    nb = _lib("nurbs")
    d = 2
    cases = []
    if data is None:
        for kind in ("seven", "nine"):
            P, w, U, _ = nb.circle(kind=kind)
            cases.append((kind, [list(p) for p in P], list(w), tuple(U)))
    else:
        if not isinstance(data, (tuple, list)) or len(data) != 3:
            raise TypeError(f"data must be a tuple (points, weights, knots); got {data!r}.")
        P, w, U = data
        cases.append(("given", [list(map(sympy.sympify, p)) for p in P], [sympy.sympify(v) for v in w], tuple(sympy.sympify(v) for v in U)))
    conditions = []
    rows = []
    for kind, P, w, U in cases:
        if len(U) != len(P) + d + 1:
            raise ValueError(f"Expected {len(P) + d + 1} knots for {len(P)} control points of degree 2; got {len(U)}.")
        funcs = [_pieces(k, d, U) for k in range(len(P))]
        spans = [(U[k], U[k + 1]) for k in range(d, len(U) - d - 1) if U[k] < U[k + 1]]
        for span in spans:
            X = sum((w[k] * P[k][0] * funcs[k].get(span, _ZERO) for k in range(len(P))), _ZERO)
            Y = sum((w[k] * P[k][1] * funcs[k].get(span, _ZERO) for k in range(len(P))), _ZERO)
            W = sum((w[k] * funcs[k].get(span, _ZERO) for k in range(len(P))), _ZERO)
            identity = sympy.expand(X**2 + Y**2 - W**2)
            conditions.append(_eq(identity))
            rows.append((sympy.Symbol(kind), sympy.Interval.Ropen(*span), sympy.factor(sympy.cancel(X / W)), sympy.factor(sympy.cancel(Y / W)), identity))
        if kind == "seven":
            probe = Rational(1, 8)
            X = sum((w[k] * P[k][0] * funcs[k].get((0, Rational(1, 4)), _ZERO) for k in range(len(P))), _ZERO)
            Y = sum((w[k] * P[k][1] * funcs[k].get((0, Rational(1, 4)), _ZERO) for k in range(len(P))), _ZERO)
            W = sum((w[k] * funcs[k].get((0, Rational(1, 4)), _ZERO) for k in range(len(P))), _ZERO)
            lib = nb.de_boor(P, w, list(U), d, probe)
            conditions.append(_eq(sympy.Matrix(list(lib)) - sympy.Matrix([(X / W).subs(t, probe), (Y / W).subs(t, probe)]), sympy.zeros(2, 1)))
    printed_knots = (0, 0, 0, Rational(1, 4), Rational(1, 4), Rational(1, 2), Rational(1, 2), Rational(3, 4), 1, 1, 1)
    printed_first = (1, 1)
    conditions.append(sympy.Ne(len(printed_knots), 7 + d + 1))
    conditions.append(sympy.Ne(printed_first[0] ** 2 + printed_first[1] ** 2, 1))
    steps = [
        ("Curve and $X^2 + Y^2 - W^2$ on every span", Table(("circle", "span", "x(t)", "y(t)", "X^2+Y^2-W^2"), *rows)),
        ("Bensid exemple 6.1 as printed: number of knots, and knots needed (m = n + d + 1)", sympy.Tuple(len(printed_knots), 7 + d + 1)),
        ("Its first control point (interpolated by a clamped curve): $x^2 + y^2$", sympy.Integer(printed_first[0] ** 2 + printed_first[1] ** 2)),
    ]
    notes = ("Bensid exemple 6.1 gives 11 knots (0,0,0,1/4,1/4,1/2,1/2,3/4,1,1,1) for 7 control points of degree 2 (10 are needed) and "
             "starts the points at (1, 1), which the curve would interpolate although it is not on the unit circle; the corrected data are "
             "points (1,0), (1,1), (-1,1), (-1,0), (-1,-1), (1,-1), (1,0), weights 1, 1/2, 1/2, 1, 1/2, 1/2, 1, knots (0,0,0,1/4,1/2,1/2,3/4,1,1,1).",)
    return Derivation("NURBS circle", "Bensid exemple 6.1", steps, _all(conditions), "d = 2", notes)


# ==============================================================================================
# registry
# ==============================================================================================

#: The derivations by topic, in the order of the course.
TOPICS = {
    "bernstein": (
        bernstein_recurrence,
        bernstein_partition_of_unity,
        bernstein_nonnegativity,
        bernstein_symmetry,
        bernstein_derivative_ratio,
        bernstein_second_derivative,
        bernstein_derivative_difference,
        bernstein_maximum,
        bernstein_integral,
        casteljau_matrix_power,
        power_basis_matrix,
    ),
    "bezier": (
        de_casteljau_lemma,
        bezier_subdivision,
        bezier_degree_elevation,
        bezier_derivatives,
        integral_coefficients,
        explicit_curve,
        bezier_endpoint_curvature,
        bezier_joint_continuity,
        cubic_circle_error,
    ),
    "rational": (
        rational_endpoint_tangent,
        rational_endpoint_curvature,
        rational_reparametrization,
        rational_derivatives_leibniz,
        rational_quarter_circle,
        circular_arc_length,
        full_circle_degree5,
    ),
    "bspline": (
        bspline_basis_example,
        bspline_derivative_recurrence,
        bspline_partition_of_unity,
        boehm_knot_insertion,
        de_boor_cox_de_boor,
        nurbs_circle,
    ),
}


def all_derivations(topic=None):
    """Every derivation function by name, grouped by topic (bernstein, bezier, rational, bspline).

    Parameters
    ----------
    topic : str, optional
        One of the keys of :data:`TOPICS`; all topics (in course order) by default.

    Returns
    -------
    dict
        ``{name: function}``; calling a function with no argument builds its :class:`Derivation`.

    Raises
    ------
    ValueError
        For an unknown topic.

    Examples
    --------
    >>> list(all_derivations("rational"))[:2]
    ['rational_endpoint_tangent', 'rational_endpoint_curvature']
    >>> len(all_derivations())
    33
    """
    if topic is None:
        groups = list(TOPICS.values())
    else:
        if topic not in TOPICS:
            raise ValueError(f"topic must be one of {', '.join(TOPICS)}; got {topic!r}.")
        groups = [TOPICS[topic]]
    return {f.__name__: f for group in groups for f in group}
