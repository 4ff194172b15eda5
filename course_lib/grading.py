"""Helpers shared by the exercise test cells and the grader (``tools/grade.py``).

Three groups:

* **Comparisons for test cells.** :func:`close` and :func:`mismatch` compare a student's value with
  the expected one: exact values exactly, floats within a tolerance, nested sequences and arrays
  element by element. They accept only genuine numbers, sequences and arrays, so an object with a
  forged ``__eq__`` cannot pass, and they hold their own references to the builtins and library
  functions they use, so patching ``np.allclose``, ``abs`` or ``isinstance`` in the notebook does
  not change their verdict. :func:`is_exact` tells whether a value is on the exact path.
* **The integrity guard.** The grader runs trusted cells around the student's cells:
  :func:`guard_start` (before the first student cell) records the objects the tests rely on,
  :func:`guard_check` (before every test cell) puts back anything a student cell rebound and logs
  it, :func:`guard_after_hidden` (after every hidden test cell) removes the hidden cell's source
  from the kernel's history and undoes the names it created, and :func:`guard_report` (last)
  publishes the log as a ``application/vnd.course-guard+json`` output. :func:`scan_source` is the
  static half: it lists suspicious constructs in a student's cell (monkeypatching, access to the
  kernel, ``exec``, process exits, ...) for the instructor to review.
* **Export and feedback.** :func:`format_points`, :func:`write_grades_csv` and
  :func:`read_grades_csv` write and read the grades table; :func:`redact_hidden_tests` turns a
  graded notebook into the student's feedback copy without the hidden tests.
"""

from __future__ import annotations

import fractions
import linecache
import math
import sys

import numpy as np
import sympy

from ._validate import as_scalar

__all__ = [
    "close",
    "mismatch",
    "is_exact",
    "guard_start",
    "guard_check",
    "guard_before_hidden",
    "guard_after_hidden",
    "guard_report",
    "GUARD_MIME",
    "canonical",
    "check",
    "case_rng",
    "CaseRandom",
    "exercise_test",
    "ForbiddenCall",
    "arm_cell",
    "disarm_cell",
    "tripwire_violations",
    "set_rules",
    "set_seed",
]

# Private references taken at import time (before any student code runs): the comparisons use only
# these, so rebinding the public names later does not affect them.
_isinstance, _type, _len, _float, _abs, _max, _repr, _range = (
    isinstance,
    type,
    len,
    float,
    abs,
    max,
    repr,
    range,
)
_str, _list, _tuple, _int, _bool, _dict, _id = str, list, tuple, int, bool, dict, id
_getattr, _setattr, _delattr, _sorted = getattr, setattr, delattr, sorted
_isfinite = math.isfinite
_ndarray, _np_integer, _np_floating, _np_bool = np.ndarray, np.integer, np.floating, np.bool_
_Fraction = fractions.Fraction
_Basic, _SFloat, _sympify, _simplify = sympy.Basic, sympy.Float, sympy.sympify, sympy.simplify
_Rational, _Integer = sympy.Rational, sympy.Integer


# -------------------------------------------------------------------------------------------------
# comparisons


def is_exact(value) -> bool:
    """True when ``value`` (a number, a nested sequence or an array) holds only exact numbers.

    Exact numbers are ``int``, :class:`fractions.Fraction`, integer numpy values and sympy numbers
    or expressions without floats; booleans are not numbers. A sequence is exact when it is not
    empty and every entry is exact.

    Parameters
    ----------
    value : number, sequence or array (nested to any depth)

    Returns
    -------
    bool
        ``False`` for anything that is not a number, a sequence or an array.

    >>> from course_lib import Q
    >>> is_exact(Q([[1, 2], ["1/3", 0]])), is_exact([1, 0.5]), is_exact(3), is_exact(True)
    (True, False, True, False)
    """
    tree = _as_tree(value)
    if tree is _BAD:
        return False
    if _type(tree) is _list:
        return _len(tree) > 0 and all(is_exact(v) for v in tree)
    return _exact_number(tree)


def close(actual, expected, tol=1e-9) -> bool:
    r"""Whether ``actual`` equals ``expected``: exactly when exact, within ``tol`` for floats.

    Two numbers agree when both are exact and equal (:math:`a - e` simplifies to 0), or when one is
    a float and :math:`|a - e| \le \mathrm{tol}\,\max(1, |e|)`. Sequences (lists, tuples, numpy
    arrays, in any mixture) agree when they have the same shape and agree entry by entry. Only
    genuine numbers, ``None``, booleans and strings are compared; any other object (for instance
    one with a forged ``__eq__``) never agrees. Use it in test cells as ``assert close(x, y),
    mismatch(x, y)``.

    Parameters
    ----------
    actual, expected : number, sequence or array (nested to any depth)
    tol : real number >= 0
        Relative tolerance for floats (absolute below 1); exact pairs ignore it.

    Returns
    -------
    bool

    Raises
    ------
    TypeError, ValueError
        If ``tol`` is not a finite non-negative real number.

    >>> from course_lib import Q
    >>> close(Q([5/4, 3/2]), [Q(5) / 4, Q(3) / 2]), close(Q(1) / 3, 0.3333333333333333)
    (True, True)
    >>> close([1, 2], [1, 2, 3]), close(0.1 + 0.2, 0.3), close(0.1 + 0.2, 0.3, tol=0)
    (False, True, False)
    """
    return _compare(actual, expected, _check_tol(tol), ()) is None


def mismatch(actual, expected, tol=1e-9) -> str:
    """Where and how ``actual`` differs from ``expected`` (``""`` when :func:`close` is true).

    Meant as the message of a test: ``assert close(x, y), mismatch(x, y)``.

    Parameters
    ----------
    actual, expected, tol
        As for :func:`close`.

    Returns
    -------
    str
        The first difference found (the entry's index, both values), or ``""``.

    Raises
    ------
    TypeError, ValueError
        If ``tol`` is not a finite non-negative real number.

    >>> from course_lib import Q
    >>> mismatch(Q([[0, 0], [1, 2]]), Q([[0, 0], [1, 3]]))
    'entry (1, 1): got 2, expected 3'
    >>> mismatch([1, 2], [1, 2, 3])
    'shape: got 2 entries, expected 3 at the top level'
    >>> mismatch(Q(1) / 2, Q(1) / 2)
    ''
    """
    found = _compare(actual, expected, _check_tol(tol), ())
    return "" if found is None else found


def _check_tol(tol):
    if _type(tol) is _float and _isfinite(tol) and tol >= 0:
        return tol
    value = as_scalar(tol, "tol")
    if not value >= 0:
        raise ValueError(f"tol must be a non-negative tolerance; got {tol!r}.")
    return _float(value)


_BAD = object()


def _sympy_types():
    """Every class sympy itself defines (a student's subclass is never one of them)."""
    found, todo = set(), [_Basic]
    while todo:
        cls = todo.pop()
        if cls in found:
            continue
        module = _type.__getattribute__(cls, "__module__")
        if _type(module) is _str and module.startswith("sympy."):
            found.add(cls)
        todo.extend(_type.__subclasses__(cls))
    return found


_SYMPY_TYPES: set = set()
_NP_INT_TYPES = frozenset(t for t in np.sctypeDict.values() if issubclass(t, np.integer))
_NP_FLOAT_TYPES = frozenset(t for t in np.sctypeDict.values() if issubclass(t, np.floating))


def _genuine_sympy(x, depth=0) -> bool:
    """Whether every node of a sympy expression is of a class of sympy's own (no subclass)."""
    if depth > 64:
        return False
    t = _type(x)
    if t not in _SYMPY_TYPES:
        _SYMPY_TYPES.update(_sympy_types())
        if t not in _SYMPY_TYPES:
            return False
    args = _Basic.args.__get__(x)
    return _type(args) is _tuple and all(_genuine_sympy(a, depth + 1) for a in args)


def _as_tree(x, depth=0):
    """The canonical form of a value: plain numbers and nested lists, or ``_BAD``.

    Every kind is recognised by its exact type (``type(x) is int``...; no subclass), and no method
    of the value itself is called: numpy integers become ``int``, numpy floats ``float``, sympy
    expressions are kept only when every node is of a class of sympy's own.
    """
    if depth > 64:
        return _BAD
    t = _type(x)
    if t is _ndarray:
        if _ndarray.ndim.__get__(x) == 0:
            return _as_tree(_ndarray.item(x), depth + 1)
        if _ndarray.dtype.__get__(x).kind not in "biufO":
            return _BAD
        out = []
        for v in _ndarray.tolist(x):
            v = _as_tree(v, depth + 1)
            if v is _BAD:
                return _BAD
            out.append(v)
        return out
    if t is _list or t is _tuple:
        out = []
        for v in _list.__iter__(x) if t is _list else _tuple.__iter__(x):
            v = _as_tree(v, depth + 1)
            if v is _BAD:
                return _BAD
            out.append(v)
        return out
    if x is None or t is _bool or t is _str:
        return x
    if t is _np_bool:
        return _bool(x)
    if t is _int or t is _float or t is _Fraction:
        return x
    if t in _NP_INT_TYPES:
        return _int(x)
    if t in _NP_FLOAT_TYPES:
        return _float(x)
    if _genuine_sympy(x):
        return x
    return _BAD


def canonical(value):
    """``value`` as plain canonical numbers: what the course's checker compares.

    Integers (Python or numpy) become ``int``, floats ``float``, ``Fraction`` stays, sympy
    expressions stay when every node is of a class of sympy's own; lists, tuples and arrays become
    nested lists. Kinds are recognised by their exact type and no method of the value is called, so
    a subclass with forged arithmetic or comparisons is refused.

    Parameters
    ----------
    value : number, sequence or array (nested to any depth)

    Returns
    -------
    int, float, Fraction, bool, str, None, sympy expression, or a nested list of them

    Raises
    ------
    TypeError
        If ``value`` holds anything else (a subclass of a number or of a sympy class, an object of
        the student's own class, a dict, ...).

    >>> import numpy as np
    >>> from course_lib import Q
    >>> canonical((np.int64(2), Q("1/2"), np.array([1.5, 2.0])))
    [2, 1/2, [1.5, 2.0]]
    >>> class Forged(int):
    ...     pass
    >>> canonical([1, Forged(2)])
    Traceback (most recent call last):
    ...
    TypeError: The checker compares only genuine numbers, sequences and arrays (exact types, no
    subclasses); got [1, 2] of type list.
    """
    tree = _as_tree(value)
    if tree is _BAD:
        raise TypeError(
            "The checker compares only genuine numbers, sequences and arrays (exact types, no "
            f"subclasses); got {_describe_raw(value)} of type {_type(value).__name__}."
        )
    return tree


def _describe_raw(x) -> str:
    try:
        text = _list.__repr__(x) if _type(x) is _list else _object_repr(x)
    except Exception:  # noqa: BLE001 - a value whose repr fails is described by its type
        text = f"<{_type(x).__name__}>"
    return text if _len(text) <= 60 else text[:57] + "..."


def _object_repr(x) -> str:
    t = _type(x)
    if t in (_int, _float, _str, _bool, _Fraction) or t in _SYMPY_TYPES:
        return _repr(x)
    return f"<{t.__name__} object>"


def _exact_number(x) -> bool:
    t = _type(x)
    if t is _int or t is _Fraction:
        return True
    if t in _SYMPY_TYPES:
        return not _isinstance(x, _SFloat) and not x.has(_SFloat)
    return False


def _ratio(x):
    """``(numerator, denominator)`` of a rational number in lowest terms, or ``None``."""
    t = _type(x)
    if t is _int:
        return (x, 1)
    if t is _Fraction:
        return (x.numerator, x.denominator)
    if t in _SYMPY_TYPES and _isinstance(x, _Rational):
        return (_int(x.p), _int(x.q))
    return None


def _describe(x) -> str:
    if _type(x) in _SYMPY_TYPES:
        text = _str(x)
    elif _type(x) in (_int, _float, _str, _bool, _Fraction, _type(None)):
        text = _repr(x)
    elif _type(x) is _list:
        text = "[" + ", ".join(_describe(v) for v in x) + "]"
    else:
        text = f"<{_type(x).__name__} object>"
    return text if _len(text) <= 60 else text[:57] + "..."


def _where(path) -> str:
    return "(" + ", ".join(_str(i) for i in path) + ")" if _len(path) > 1 else _str(path[0])


def _compare(actual, expected, tol, path):
    a, e = _as_tree(actual), _as_tree(expected)
    at = f"entry {_where(path)}: " if path else ""
    if e is _BAD:
        return f"{at}the expected value {_describe(expected)} is not a number, sequence or array"

    if a is _BAD:
        return (
            f"{at}got {_describe(actual)} ({_type(actual).__name__}), which is not a number, "
            "sequence or array of a genuine kind"
        )
    if _type(e) is _list:
        if _type(a) is not _list:
            return f"{at}got the single value {_describe(a)}, expected {_len(e)} entries"
        if _len(a) != _len(e):
            where = f"at entry {_where(path)}" if path else "at the top level"
            return f"shape: got {_len(a)} entries, expected {_len(e)} {where}"
        for i in _range(_len(e)):
            found = _compare(a[i], e[i], tol, path + (i,))
            if found is not None:
                return found
        return None
    if _type(a) is _list:
        return f"{at}got {_len(a)} entries, expected the single value {_describe(e)}"
    if e is None or _type(e) is _str or _type(e) in (_bool, _np_bool):
        if e is None:
            same = a is None
        elif _type(e) is _str:
            same = _type(a) is _str and _str.__eq__(a, e)
        else:
            same = _type(a) in (_bool, _np_bool) and _bool(a) is _bool(e)
        return None if same else f"{at}got {_describe(a)}, expected {_describe(e)}"
    if a is None or _type(a) is _str or _type(a) in (_bool, _np_bool):
        return f"{at}got {_describe(a)}, expected the number {_describe(e)}"
    ra, re_ = _ratio(a), _ratio(e)
    if ra is not None and re_ is not None:
        return None if ra == re_ else f"{at}got {_describe(a)}, expected {_describe(e)}"
    if _exact_number(a) and _exact_number(e):
        try:
            diff = _sympify(a) - _sympify(e)
            zero = diff == 0 or (not diff.is_number and _simplify(diff) == 0)
        except Exception:  # noqa: BLE001 - anything sympy cannot subtract is a mismatch
            zero = False
        return None if zero else f"{at}got {_describe(a)}, expected {_describe(e)}"
    try:
        fa, fe = _float(a), _float(e)
    except (TypeError, ValueError):
        return f"{at}got {_describe(a)}, expected {_describe(e)} (not comparable as numbers)"
    if not (_isfinite(fa) and _isfinite(fe)):
        return None if fa == fe else f"{at}got {fa!r}, expected {fe!r}"
    if _abs(fa - fe) <= tol * _max(1.0, _abs(fe)):
        return None
    return (
        f"{at}got {_describe(a)}, expected {_describe(e)} "
        f"(difference {fa - fe:.3g}, tolerance {tol:.3g})"
    )


# -------------------------------------------------------------------------------------------------
# the integrity guard (runs inside the kernel, in cells the grader injects)

GUARD_MIME = "application/vnd.course-guard+json"
_WATCHED_MODULES = (
    "builtins",
    "numpy",
    "numpy.testing",
    "numpy.linalg",
    "math",
    "fractions",
    "operator",
    "sympy",
    "course_lib",
    "course_lib.grading",
)
_WATCHED_PREFIXES = ("course_lib.",)
_IGNORED_BUILTINS = {
    "_",
    "__",
    "___",
    "input",
    "raw_input",
}  # IPython / ipykernel rebind these per cell
_SHELL_METHODS = (
    "run_cell",
    "run_cell_async",
    "_run_cell",
    "run_ast_nodes",
    "run_code",
    "showtraceback",
    "_showtraceback",
    "showsyntaxerror",
    "showindentationerror",
    "should_run_async",
    "transform_cell",
    "ex",
    "ev",
    "safe_execfile",
)
_KERNEL_METHODS = (
    "do_execute",
    "execute_request",
    "send_response",
    "dispatch_shell",
    "process_one",
    "_publish_execute_input",
    "_publish_status",
)
_LIBRARY_CALLBACKS = (
    "matplotlib",
    "matplotlib_inline",
    "ipympl",
    "IPython",
    "ipykernel",
    "ipywidgets",
    "comm",
    "jupyter",
    "traitlets",
    "sympy",
)
_LIGHT_MODULES = ("builtins", "numpy", "course_lib.grading")
_TRANSFORMER_LISTS = ("ast_transformers", "input_transformers_post", "input_transformers_cleanup")
_guard = None


class _Guard:
    """State of the guard: snapshots taken by :func:`guard_start` and the log of what was
    restored."""

    def __init__(self, watch, nonce):
        self.nonce = _str(nonce)
        self.log = []
        self.cells = 0
        self.shell = _ipython()
        self.modules = {}
        for name in _sorted(sys.modules):
            if name in _WATCHED_MODULES or name.startswith(_WATCHED_PREFIXES):
                mod = sys.modules[name]
                if mod is not None:
                    self.modules[name] = (
                        mod,
                        {k: v for k, v in vars(mod).items() if _watchable(name, k, v)},
                    )
        self.classes = []
        for cls in _watched_classes():
            self.classes.append((cls, _dict(vars(cls))))
        ns = self.shell.user_ns if self.shell is not None else {}
        self.user = {k: ns[k] for k in watch if k in ns}
        self.trace = (sys.gettrace(), sys.getprofile())
        self.objects = []
        self.handlers = {}
        self.events = {}
        if self.shell is not None:
            self.objects.append(("shell", self.shell, _SHELL_METHODS))
            kernel = _getattr(self.shell, "kernel", None)
            if kernel is not None:
                self.objects.append(("kernel", kernel, _KERNEL_METHODS))
                session = _getattr(kernel, "session", None)
                if session is not None:
                    self.objects.append(("session", session, ("send", "serialize", "sign")))
                self.handlers = _dict(_getattr(kernel, "shell_handlers", {}))
            self.events = {ev: _list(cbs) for ev, cbs in self.shell.events.callbacks.items()}
            self.transformers = {
                name: _list(_getattr(self.shell, name, None) or []) for name in _TRANSFORMER_LISTS
            }

        self.methods = [
            (label, obj, names, {n: _static(obj, n) for n in names})
            for label, obj, names in self.objects
        ]
        self.hidden_before = None
        if self.shell is None:
            self.transformers = {}

    def note(self, what):
        if what not in self.log:
            self.log.append(what)

    def check(self, light=False):
        """Put back everything recorded by the snapshots; log each change.

        ``light`` (each time the student's code returns to a test) puts back only what the checker
        and the tests rely on most: builtins, ``course_lib.grading``, numpy's top level and the
        sympy number classes.
        """
        if not light:
            self.cells += 1
        for name, (mod, snap) in self.modules.items():
            if light and name not in _LIGHT_MODULES:
                continue
            current = vars(mod)
            if sys.modules.get(name) is not mod:
                sys.modules[name] = mod
                self.note(f"sys.modules[{name!r}] replaced")
            for key, obj in snap.items():
                if current.get(key, _BAD) is not obj:
                    current[key] = obj
                    self.note(f"{name}.{key} rebound")
        for cls, snap in self.classes:
            current = vars(cls)
            for key in _list(current):
                if key not in snap:
                    try:
                        _delattr(cls, key)
                    except (AttributeError, TypeError):
                        pass
                    self.note(f"{cls.__module__}.{cls.__qualname__}.{key} added")
            for key, obj in snap.items():
                if current.get(key, _BAD) is not obj:
                    try:
                        _setattr(cls, key, obj)
                    except (AttributeError, TypeError):
                        pass
                    self.note(f"{cls.__module__}.{cls.__qualname__}.{key} rebound")
        if light:
            return
        if self.shell is not None:
            ns = self.shell.user_ns
            for key, obj in self.user.items():
                if ns.get(key, _BAD) is not obj:
                    ns[key] = obj
                    self.note(f"notebook name {key!r} rebound")
            for label, obj, names, snap in self.methods:
                for n in names:
                    if _static(obj, n)[:3] != snap[n][:3]:
                        _restore_static(obj, n, snap[n])
                        self.note(f"{label}.{n} replaced")
            kernel = _getattr(self.shell, "kernel", None)
            if kernel is not None and _getattr(kernel, "shell_handlers", None) is not None:
                if _dict(kernel.shell_handlers) != self.handlers:
                    kernel.shell_handlers.clear()
                    kernel.shell_handlers.update(self.handlers)
                    self.note("kernel.shell_handlers changed")
            for name, before in self.transformers.items():
                current = _getattr(self.shell, name, None)
                if _type(current) is not _list or [_id(x) for x in current] != [
                    _id(x) for x in before
                ]:
                    _setattr(self.shell, name, _list(before))
                    self.note(f"IPython {name} changed")
            for ev, cbs in self.shell.events.callbacks.items():
                before = self.events.get(ev, [])
                for cb in _list(cbs):
                    if cb not in before and not _from_library(cb):
                        cbs.remove(cb)
                        self.note(f"event callback {ev!r} registered")
        trace = sys.gettrace()
        if _trip.exercise is not None and trace is _tracer:
            trace = self.trace[0]  # the tripwire's own, while it is armed
        if (trace, sys.getprofile()) != self.trace:
            if _trip.exercise is None or sys.gettrace() is not _tracer:
                sys.settrace(self.trace[0])
            sys.setprofile(self.trace[1])
            self.note("trace or profile function set")


def _watchable(module, key, value) -> bool:
    """Module attributes the guard protects: functions, classes and modules (not data or
    caches)."""
    if module == "builtins" and key in _IGNORED_BUILTINS:
        return False
    if module == __name__ and key == "_guard":
        return False
    return callable(value) or _type(value) is _type(sys)


def _static(obj, name):
    """(instance attribute, class attribute) identities of ``obj.name``, without calling
    descriptors."""
    inst = vars(obj).get(name, _BAD) if hasattr(obj, "__dict__") else _BAD
    for klass in _type(obj).__mro__:
        if name in vars(klass):
            return (
                _id(inst) if inst is not _BAD else None,
                klass,
                _id(vars(klass)[name]),
                vars(klass)[name],
            )
    return (_id(inst) if inst is not _BAD else None, None, None, None)


def _restore_static(obj, name, snap):
    inst_id, klass, _, value = snap
    if inst_id is None and hasattr(obj, "__dict__") and name in vars(obj):
        try:
            _delattr(obj, name)
        except (AttributeError, TypeError):
            pass
    if klass is not None and vars(klass).get(name, _BAD) is not value:
        try:
            _setattr(klass, name, value)
        except (AttributeError, TypeError):
            pass


def _watched_classes():
    from sympy.core import basic, expr, numbers

    classes = [basic.Basic, expr.Expr, _Fraction, CaseRandom]
    classes += [
        v
        for v in vars(numbers).values()
        if _isinstance(v, _type) and v.__module__ == numbers.__name__
    ]
    return classes


def _from_library(cb) -> bool:
    owner = _getattr(cb, "__self__", None)
    module = _getattr(cb, "__module__", None) or (
        _type(owner).__module__ if owner is not None else ""
    )
    return _isinstance(module, _str) and module.split(".")[0] in _LIBRARY_CALLBACKS


def _ipython():
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython is a dependency of jupyterlab
        return None
    return get_ipython()


def guard_start(watch=(), nonce="") -> None:
    """Record the objects the tests rely on (the grader runs this before the first student cell).

    Snapshots the attributes of ``builtins``, ``numpy``, ``numpy.testing``, ``numpy.linalg``,
    ``math``, ``fractions``, ``operator``, ``sympy`` and every ``course_lib`` module, the sympy
    number classes, the kernel's execution machinery (shell and kernel methods, message handlers,
    event callbacks, trace functions) and the notebook names in ``watch`` (the names the test cells
    use that the answers are not meant to define).

    Parameters
    ----------
    watch : iterable of str
        Global names of the notebook to protect.
    nonce : str
        Token echoed by :func:`guard_report`, so the grader recognises its report.

    Raises
    ------
    TypeError
        If ``watch`` is not an iterable of identifiers.

    >>> guard_start(["x"], nonce="n1"); guard_check(); guard_report("n1", display=False)["changes"]
    []
    """
    global _guard
    names = _list(watch) if not _isinstance(watch, _str) else None
    if names is None or not all(_isinstance(n, _str) and n.isidentifier() for n in names):
        raise TypeError(f"watch must be an iterable of identifiers; got {watch!r}.")
    _guard = _Guard(names, nonce)
    _trip.restore = _guard.check
    if _guard.shell is not None:
        _forget_cell(_guard.shell, 1)


def guard_check() -> None:
    """Put back every recorded object a student cell rebound, and log it (before each test cell).

    Restores module attributes, class attributes of the sympy number classes, the watched notebook
    names, the kernel's methods, message handlers and trace function to their :func:`guard_start`
    state, drops event callbacks registered outside the known libraries, and blanks its own cell in
    the kernel's history.

    Raises
    ------
    RuntimeError
        If :func:`guard_start` has not run.

    >>> import math
    >>> guard_start(); real = math.sqrt; math.sqrt = lambda x: 0
    >>> guard_check(); math.sqrt is real, guard_report(display=False)["changes"]
    (True, ['math.sqrt rebound'])
    """
    if _guard is None:
        raise RuntimeError("guard_check needs guard_start to run first.")
    _guard.check()
    if _guard.shell is not None:
        _forget_cell(_guard.shell, 1)


def guard_after_hidden() -> None:
    """Forget the hidden test cell that just ran (the grader runs this right after each one).

    Blanks its source in the kernel's input history (``In``, ``_ih``, ``_i``...), drops it from
    :mod:`linecache`, and undoes the global names the hidden cell created or rebound, so the
    student cells that follow cannot print the hidden test or its data. Outside IPython it does
    nothing.

    Raises
    ------
    RuntimeError
        If :func:`guard_start` has not run.

    >>> guard_start(); guard_after_hidden(); guard_report(display=False)["changes"]
    []
    """
    if _guard is None:
        raise RuntimeError("guard_after_hidden needs guard_start to run first.")
    shell = _guard.shell
    if shell is None:
        return
    _forget_cell(shell, 2)
    _forget_cell(shell, 1)
    before = _guard.hidden_before
    if before is not None:
        ns = shell.user_ns
        for key in _list(ns):
            if key.startswith("_"):
                continue
            if key not in before:
                del ns[key]
            elif ns[key] is not before[key]:
                ns[key] = before[key]
    _guard.hidden_before = None


def _forget_cell(shell, back):
    """Blank the ``back``-th last input (1: the running cell) in the history, ``linecache`` and
    ``Out``."""
    hm = shell.history_manager
    raw, parsed = hm.input_hist_raw, hm.input_hist_parsed
    if _len(raw) < back + 1:
        return
    text = raw[-back]
    for hist in (raw, parsed):
        if _len(hist) >= back + 1:
            hist[-back] = ""
    if not text.strip():
        return
    for key in _list(linecache.cache):
        entry = linecache.cache.get(key)
        if entry and _len(entry) >= 3 and "".join(entry[2]).strip() == text.strip():
            del linecache.cache[key]
    ns = shell.user_ns
    for key in _list(ns):
        if (key in ("_i", "_ii", "_iii") or (key.startswith("_i") and key[2:].isdigit())) and ns[
            key
        ] == text:
            ns[key] = ""
    out = ns.get("Out")
    if _isinstance(out, _dict):
        out.pop(shell.execution_count - back, None)


def guard_before_hidden() -> None:
    """Check like :func:`guard_check`, then remember the notebook's globals (before hidden tests).

    :func:`guard_after_hidden` puts them back after the hidden cell.

    Raises
    ------
    RuntimeError
        If :func:`guard_start` has not run.

    >>> guard_start(); guard_before_hidden(); guard_after_hidden()
    """
    if _guard is None:
        raise RuntimeError("guard_before_hidden needs guard_start to run first.")
    _guard.check()
    if _guard.shell is not None:
        _forget_cell(_guard.shell, 1)
        _guard.hidden_before = {
            k: v for k, v in _guard.shell.user_ns.items() if not k.startswith("_")
        }


def guard_report(nonce="", display=True):
    """Check once more and publish the log of the guard (the grader's last cell).

    Returns (and, with ``display``, shows as a ``application/vnd.course-guard+json`` output) a dict
    ``{"nonce": ..., "changes": [...], "checks": n, "cpu_seconds": s}`` where ``changes`` lists
    every object that had to be put back and ``cpu_seconds`` is the CPU time the process has used.

    Parameters
    ----------
    nonce : str
        The token the grader gave :func:`guard_start` (echoed, with the one recorded, as
        ``expected``).
    display : bool
        Publish the report as an output of the running cell.

    Returns
    -------
    dict

    Raises
    ------
    RuntimeError
        If :func:`guard_start` has not run.

    >>> guard_start(nonce="abc"); guard_report("abc", display=False)["nonce"]
    'abc'
    """
    if _guard is None:
        raise RuntimeError("guard_report needs guard_start to run first.")
    _guard.check()
    import time

    report = {
        "nonce": _str(nonce),
        "expected": _guard.nonce,
        "changes": _list(_guard.log),
        "checks": _guard.cells,
        "cpu_seconds": time.process_time(),
        "tripwire": tripwire_violations(),
    }
    if display:
        _publish(
            {
                GUARD_MIME: report,
                "text/plain": f"guard report: {_len(report['changes'])} change(s)",
            }
        )
    return report


def _publish(data):
    from IPython.display import publish_display_data

    publish_display_data(data)


# -------------------------------------------------------------------------------------------------
# the tripwire: while a test calls the student's code, the course functions that implement what an
# exercise asks are unavailable


class ForbiddenCall(AssertionError):
    """A course function an exercise does not allow was reached while the student's code ran."""


# always available: the number helpers, printing, plotting and the explorers (they draw, and an
# answer may draw its curve to look at it)
_ALWAYS_ALLOWED = ("course_lib._validate", "course_lib.display", "course_lib.plotting")
_ALWAYS_ALLOWED_PREFIXES = ("course_lib.widgets",)
_BLOCKED_EVENTS = frozenset(
    {
        "sys._getframe",
        "sys._current_frames",
        "sys._current_exceptions",
        "sys.setprofile",
        "sys.settrace",
        "sys.monitoring.register_callback",
        "gc.get_objects",
        "gc.get_referrers",
        "gc.get_referents",
        "code.__new__",
        "os.fork",
        "os.forkpty",
        "os.exec",
        "os.posix_spawn",
        "os.spawn",
        "os.system",
        "subprocess.Popen",
        "pty.spawn",
        "builtins.breakpoint",
    }
)
_FRAME_ATTRS = frozenset({"tb_frame", "gi_frame", "cr_frame", "ag_frame", "f_back"})
_COURSE_DIR = __file__.rsplit("/", 1)[0] + "/"
_get_trace, _set_trace, _getframe = sys.gettrace, sys.settrace, sys._getframe
_get_ident = __import__("_thread").get_ident
_perf_counter = None


class _Trip:
    """The tripwire's state (one per kernel)."""

    def __init__(self):
        self.exercise = None  # the exercise whose rules are in force, or None (not armed)
        self.allowed = frozenset()
        self.blocked = {}  # code object -> qualified name of the course function
        self.course_files = frozenset()
        self.trusted = set()  # code objects of the running test (may call anything)
        # the names (co_name) of the code objects above and below: a code object can equal one of
        # them only if it has its name, which is much cheaper to look up than the code itself
        self.trusted_names = frozenset()
        self.blocked_names = frozenset()
        self.wrapper_names = set()
        self.violations = []  # (exercise, name, where)
        self.rules = {}  # exercise -> allowed names, as given by the grader (authoritative)
        self.modules_seen = 0
        self.functions = {}  # qualified name -> code object, every course function
        self.known_names = set()  # allowed names already found among the course's functions
        self.hook = False
        self.restore = None
        self.wrappers = set()  # code of decorators' wrappers (shared by many functions)
        self.context = "test"  # what is running: "test", "answer" (cell) or "added" (cell)
        self.depth = 0  # frames of the student's code on the stack
        self.files = {}  # file name -> whether code of that name is the student's
        self.cell_prefixes = ("<ipython-input-",)
        self.raising = False
        self.thread = None  # the thread that armed the tripwire (the student's code runs there)


_trip = _Trip()


def _course_functions():
    """``{qualified name: code}`` for every function and method of the course's modules."""
    mods = [
        (name, mod)
        for name, mod in _list(sys.modules.items())
        if name.startswith("course_lib.") and mod is not None and name != __name__
    ]
    found, files = {}, set()  # recomputed at every arming: nothing a student can empty in advance
    for name, mod in mods:
        for key, obj in _list(vars(mod).items()):
            candidates = [(key, obj)]
            if _isinstance(obj, _type) and _getattr(obj, "__module__", None) == name:
                candidates += [(f"{key}.{k}", v) for k, v in _list(vars(obj).items())]
            for qual, fn in candidates:
                if qual.rsplit(".", 1)[-1].startswith("__"):
                    continue  # special methods (construction, printing) compute nothing asked
                fn = _getattr(fn, "__func__", fn)
                if _getattr(fn, "__module__", None) != name:
                    continue
                depth = 0
                while _getattr(fn, "__wrapped__", None) is not None and depth < 8:
                    wrapper = _getattr(fn, "__code__", None)
                    if wrapper is not None:
                        _trip.wrappers.add(wrapper)
                        _trip.wrapper_names.add(wrapper.co_name)
                    fn, depth = fn.__wrapped__, depth + 1
                code = _getattr(fn, "__code__", None)
                if code is None or not code.co_filename.startswith(_COURSE_DIR):
                    continue
                files.add(code.co_filename)
                if name not in _ALWAYS_ALLOWED and not name.startswith(_ALWAYS_ALLOWED_PREFIXES):
                    found[f"{name}.{qual}"] = code
    _trip.course_files = frozenset(files)
    return found


def _short(name: str) -> str:
    return name[len("course_lib.") :] if name.startswith("course_lib.") else name


def _forbidden_message(exercise, name) -> str:
    allowed = _sorted(_trip.allowed)
    return (
        f"{exercise} asks you to write this yourself: the course function {_short(name)} may not "
        "be used in its answer (allowed: "
        + (", ".join(_short(a) for a in allowed) if allowed else "none")
        + ")"
    )


def _violate(name, where):
    exercise = _trip.exercise
    _trip.violations.append((exercise, name, where, _trip.context))
    # one refusal decides (the test fails, the exercise scores 0); from here on nothing is checked,
    # so that the kernel's own machinery is never stopped by the tripwire
    _trip.raising = True
    _trip.depth = 0
    raise ForbiddenCall(_forbidden_message(exercise, name))


def _student_file(filename) -> bool:
    """Whether code of this file name is the student's: a notebook cell, or code made at run time
    (``exec`` of a string). Library files, frozen modules and the course's own files are not."""
    known = _trip.files.get(filename)
    if known is None:
        import os

        known = (
            filename not in _trip.course_files
            and not filename.startswith("<frozen ")
            and (
                filename.startswith(_trip.cell_prefixes)
                or filename.startswith("<")
                or not os.path.isfile(filename)
            )
        )
        _trip.files[filename] = known
    return known


def _tracer(frame, event, arg):
    """The tripwire's trace function: called at the start of every Python frame while armed.

    A call of a blocked course function is refused unless its caller is the test or the course's
    own code. Frames of the student's code (and only those) are traced further, for their return
    (see :func:`_student_return`); no line events are asked for.
    """
    trip = _trip
    if trip.raising or event != "call":
        return None
    code = frame.f_code
    co_name = code.co_name
    student = False
    if co_name not in trip.trusted_names or code not in trip.trusted:
        student = trip.files.get(code.co_filename)
        if student is None:
            student = _student_file(code.co_filename)
        if student:
            trip.depth += 1
    name = None
    if co_name in trip.wrapper_names and code in trip.wrappers:
        # a decorator's wrapper: the function it wraps decides
        inner = _getattr(frame.f_locals.get("func"), "__code__", None)
        name = trip.blocked.get(inner)
    elif co_name in trip.blocked_names:
        name = trip.blocked.get(code)
    if name is not None:
        back = frame.f_back
        while back is not None and back.f_code in trip.wrappers:
            back = back.f_back
        caller = back.f_code if back is not None else None
        if caller is None or not (
            caller in trip.trusted or caller.co_filename in trip.course_files
        ):
            _violate(name, "call")
    if not student:
        return None
    frame.f_trace_lines = False
    return _student_return


def _student_return(frame, event, arg):
    """Local trace function of a frame of the student's code: its return ends it."""
    trip = _trip
    if trip.raising or trip.exercise is None:
        return None
    if event == "return":
        if trip.depth > 0:
            trip.depth -= 1
            back = frame.f_back
            if (
                back is not None
                and back.f_code.co_name in trip.trusted_names
                and back.f_code in trip.trusted
                and trip.restore is not None
            ):
                trip.restore(light=True)  # back to the test: undo what the checker relies on
        return None
    return _student_return


def _thread_starter(start):
    """``start`` (a function of ``_thread`` that starts a thread), refused to the student's code
    while the tripwire is armed (a new thread would run without it)."""

    def start_thread(*args, **kwargs):
        trip = _trip
        if (
            trip.exercise is not None
            and trip.depth > 0
            and not trip.raising
            and _get_ident() == trip.thread
        ):
            _violate("threads", "a thread started")
        return start(*args, **kwargs)

    start_thread.__name__ = start_thread.__qualname__ = _getattr(start, "__name__", "start")
    return start_thread


def _audit(event, args):
    if _trip.exercise is None or _trip.depth <= 0 or _trip.raising:
        return  # only while the student's code runs (not the kernel's own machinery)
    if _get_ident() != _trip.thread:
        return  # the kernel's other threads (control, iopub) are never the student's
    if event == "compile" and _len(args) > 1 and _type(args[1]) is _str:
        if not _student_file(args[1]):
            _violate(f"compile(..., {args[1]!r})", "a library's file name for new code")
    if event in _BLOCKED_EVENTS or event.startswith("ctypes."):
        _violate(event, "interpreter access")
    if event == "object.__getattr__" and _len(args) > 1 and args[1] in _FRAME_ATTRS:
        _violate(f"{args[1]} (frames)", "interpreter access")
    elif event == "object.__setattr__" and _len(args) > 1 and args[1] == "__code__":
        _violate("__code__ assignment", "interpreter access")
    elif event == "open" and args:
        path = args[0]
        if _type(path) is bytes:
            path = path.decode(errors="replace")
        if _type(path) is _str and (
            path.startswith("/proc") or (path.startswith(_COURSE_DIR) and path.endswith(".py"))
        ):
            _violate(f"open({path!r})", "file access")


def _install():
    if _trip.hook:
        return
    import _thread
    import importlib
    import pkgutil
    import threading

    import course_lib

    for info in pkgutil.walk_packages(course_lib.__path__, "course_lib."):
        if info.name.split(".")[1] not in ("widgets", "plotting"):
            try:
                importlib.import_module(info.name)
            except ImportError:  # pragma: no cover - a module that needs an optional package
                pass
    # every way of starting a thread goes through these (threading keeps its own references)
    for module, names in (
        (_thread, ("start_new_thread", "start_joinable_thread", "start_new")),
        (threading, ("_start_new_thread", "_start_joinable_thread")),
    ):
        for n in names:
            start = _getattr(module, n, None)
            if start is not None:
                _setattr(module, n, _thread_starter(start))
    sys.addaudithook(_audit)
    _trip.hook = True


def _arm(exercise, allowed, trusted=()):
    """Make every course function outside ``allowed`` unavailable to non-course callers."""
    _install()
    allowed = _trip.rules.get(exercise, allowed)
    functions = _course_functions()
    for key in _list(linecache.cache):
        if _isinstance(key, _str) and key.startswith(_COURSE_DIR):
            del linecache.cache[key]
    _trip.allowed = frozenset(allowed)
    # a function is allowed under any of its names (an alias such as rational.rational_evaluate
    # is the function rational.evaluate itself)
    permitted = {code for name, code in functions.items() if _is_allowed(name, _trip.allowed)}
    _trip.blocked = {code: name for name, code in functions.items() if code not in permitted}
    _trip.blocked_names = frozenset(code.co_name for code in _trip.blocked)
    _trip.trusted = set(trusted)
    # _reference (check's own call of the reference) joins the trusted code while it runs
    _trip.trusted_names = frozenset([c.co_name for c in _trip.trusted] + ["_reference"])
    _trip.depth = 0
    _trip.raising = False
    _trip.thread = _get_ident()
    _trip.files = {}
    _trip.cell_prefixes = _cell_prefixes()
    previous = _get_trace()
    _set_trace(_tracer)
    _trip.exercise = exercise
    return previous


def _cell_prefixes() -> tuple:
    """Where IPython and ipykernel say the code of a notebook cell comes from."""
    import os
    import tempfile

    prefixes = ["<ipython-input-", os.path.join(tempfile.gettempdir(), "ipykernel_")]
    shell = _ipython()
    compiler = _getattr(shell, "compile", None)
    namer = _getattr(compiler, "get_code_name", None)
    if namer is not None:
        try:
            prefixes.append(os.path.dirname(namer("", None, None)) + os.sep)
        except Exception:  # noqa: BLE001 - older IPython: the defaults above
            pass
    return _tuple(prefixes)


def _disarm(previous):
    _trip.exercise = None
    _trip.raising = False
    _trip.depth = 0
    _set_trace(previous)
    _trip.trusted = set()
    _trip.trusted_names = frozenset()


def _is_allowed(name, allowed) -> bool:
    short = _short(name)
    return any(short == a or short.startswith(a + ".") or name == a for a in allowed)


def _code_objects(code):
    found, todo = set(), [code]
    while todo:
        c = todo.pop()
        if c in found:
            continue
        found.add(c)
        todo.extend(k for k in c.co_consts if _type(k) is _type(code))
    return found


def _check_rules(exercise, allowed):
    if not _isinstance(exercise, _str) or not exercise:
        raise TypeError(f"exercise must be a non-empty grade-id prefix (a str); got {exercise!r}.")
    if _isinstance(allowed, _str) or not all(_isinstance(a, _str) for a in allowed):
        raise TypeError(
            f"allowed must be a list of course function names such as 'bezier.de_casteljau'; "
            f"got {allowed!r}."
        )
    unknown = [a for a in allowed if a not in _trip.known_names]
    if unknown:
        # one scan of the course's modules for the names not seen before (the grader re-sends the
        # same rules before every test: they are checked once)
        names = _course_functions_after_install()
        for a in unknown:
            if not any(_is_allowed(n, (a,)) for n in names):
                raise ValueError(
                    f"allowed names must be course functions (module.function); {a!r} is not one."
                )
            _trip.known_names.add(a)
    return _tuple(allowed)


def _course_functions_after_install():
    _install()
    return _course_functions()


def exercise_test(exercise, allowed=()):
    """Decorator of a test cell's body: run it at once with the exercise's tripwire armed.

    The decorated function (the test) runs immediately. While it runs, a call of a course function
    that ``allowed`` does not list fails with :class:`ForbiddenCall` when it comes from anything
    but the test itself or the course's own code, whatever path led to it (an alias, ``getattr``,
    ``importlib``, ``sys.modules``, ``exec``, a thread); reading the interpreter's frames, the
    garbage collector's objects, the course's source files or ``/proc``, replacing code objects,
    the trace or profile function, and starting threads or processes fail the same way. Anything
    the student's code rebinds is put back (by the grader's guard) each time it returns to the
    test. The test fails when any such call was attempted, even if the student's code caught the
    error. The name is bound to ``None`` afterwards, so the test's values are gone.

    Parameters
    ----------
    exercise : str
        The exercise's grade-id prefix, e.g. ``"02_de_casteljau-ex1"``.
    allowed : list of str
        Course functions the answer may call, as ``module.function`` (``"bezier.de_casteljau"``)
        or a whole module (``"bernstein"``); ``course_lib.Q``, ``display`` and ``grading`` are
        always available. When the grader runs, the exercise's metadata decides instead.

    Returns
    -------
    callable
        The decorator; it returns ``None``.

    Raises
    ------
    TypeError, ValueError
        If ``exercise`` or ``allowed`` is not of the form above.
    ForbiddenCall
        If the student's code reached a course function that is not allowed.

    >>> from course_lib import bezier
    >>> def my_point(points, t):
    ...     return bezier.de_casteljau(points, t)
    >>> @exercise_test("demo-ex1", allowed=[])
    ... def _test():
    ...     my_point([[0, 0], [2, 2]], 1)
    Traceback (most recent call last):
    ...
    course_lib.grading.ForbiddenCall: demo-ex1 asks you to write this yourself: the course
    function bezier.de_casteljau may not be used in its answer (allowed: none)
    """
    allowed = _check_rules(exercise, allowed)

    def run(test):
        code = _getattr(test, "__code__", None)
        if code is None:
            raise TypeError(f"exercise_test decorates a test function; got {test!r}.")
        before = _len(_trip.violations)
        _trip.context = "test"
        previous = _arm(exercise, allowed, _code_objects(code))
        try:
            test()
        finally:
            _disarm(previous)
        new = [v for v in _trip.violations[before:] if v[3] == "test"]
        if new:
            raise ForbiddenCall(_forbidden_message(exercise, new[0][1]))
        return None

    return run


def arm_cell(exercise, allowed=(), kind="answer"):
    """Arm the tripwire for the next cell (the grader runs this before each answer cell).

    The student's cell then runs under the rules of ``exercise`` (see :func:`exercise_test`), with
    nothing trusted; :func:`disarm_cell` ends it. Violations are kept for :func:`guard_report`,
    with ``kind`` (``"answer"`` for the exercise's answer cell, ``"added"`` for a cell the student
    added).

    Raises
    ------
    TypeError, ValueError
        As :func:`exercise_test`.

    >>> arm_cell("demo-ex2", allowed=["bezier.de_casteljau"]); _ = disarm_cell()
    """
    allowed = _check_rules(exercise, allowed)
    if kind not in ("answer", "added"):
        raise ValueError(f"kind must be 'answer' or 'added'; got {kind!r}.")
    _trip.context = kind
    _trip.cell_previous = _arm(exercise, allowed)


def disarm_cell():
    """End the tripwire of :func:`arm_cell`; return the violations recorded so far.

    >>> disarm_cell() == tripwire_violations()
    True
    """
    if _trip.exercise is not None:
        _disarm(_getattr(_trip, "cell_previous", None))
    return tripwire_violations()


def tripwire_violations():
    """Every refused call so far, as ``[exercise, name, where, context]`` lists.

    >>> isinstance(tripwire_violations(), list)
    True
    """
    return [[e, _short(n), w, c] for e, n, w, c in _trip.violations]


def set_rules(rules):
    """The grader's rules: ``{exercise: [allowed names]}``, used instead of the test cells' own.

    Raises
    ------
    TypeError
        If ``rules`` is not a dict of exercise ids to lists of names.

    >>> set_rules({}); _trip.rules
    {}
    """
    if _type(rules) is not _dict:
        raise TypeError(f"rules must be a dict {{exercise: [allowed names]}}; got {rules!r}.")
    _trip.rules = {e: _check_rules(e, a) for e, a in rules.items()}


# -------------------------------------------------------------------------------------------------
# random cases the student's code cannot steer

_sha256 = None
_seed = ["course"]


def set_seed(seed):
    """The seed of every :func:`case_rng` from now on (the grader sets the instructor's seed).

    Raises
    ------
    TypeError
        If ``seed`` is not a str or an int.

    >>> set_seed("course")
    """
    if _type(seed) not in (_str, _int):
        raise TypeError(f"seed must be a str or an int; got {seed!r}.")
    _seed[0] = _str(seed)


class CaseRandom:
    """Random integers and choices from SHA-256 of (seed, key, counter): nothing to patch.

    Deterministic for a given seed and key, independent of :mod:`random` and numpy's generators.
    The guard puts back its methods should a student's code rebind them.
    """

    __slots__ = ("_key", "_n")

    def __init__(self, key):
        if not _isinstance(key, _str):
            raise TypeError(f"key must be a str (the exercise's id); got {key!r}.")
        self._key = f"{_seed[0]}\0{key}"
        self._n = 0

    def _bits(self) -> int:
        import hashlib

        self._n += 1
        digest = hashlib.sha256(f"{self._key}\0{self._n}".encode()).digest()
        return _int.from_bytes(digest, "big")

    def randint(self, a, b):
        """A uniform integer of [a, b] (both ends included)."""
        if _type(a) is not _int or _type(b) is not _int:
            raise TypeError(f"randint needs two ints; got {a!r} and {b!r}.")
        if b < a:
            raise ValueError(f"randint needs a <= b; got a={a}, b={b}.")
        return a + self._bits() % (b - a + 1)

    def choice(self, options):
        """One entry of a non-empty sequence."""
        options = _list(options)
        if not options:
            raise ValueError("choice needs a non-empty sequence; got an empty one.")
        return options[self.randint(0, _len(options) - 1)]

    def sample(self, population, k):
        """``k`` distinct entries of a sequence, in random order."""
        pool = _list(population)
        if _type(k) is not _int or not 0 <= k <= _len(pool):
            raise ValueError(f"sample needs 0 <= k <= {_len(pool)} (an int); got {k!r}.")
        out = []
        for _ in _range(k):
            out.append(pool.pop(self.randint(0, _len(pool) - 1)))
        return out


def case_rng(key):
    """A :class:`CaseRandom` for the exercise ``key`` under the current seed.

    Without the grader the seed is ``"course"``; the grader sets the instructor's ``--seed`` just
    before the hidden tests run, so their cases are fresh at every grading.

    >>> set_seed("course"); a = case_rng("x").randint(1, 6); set_seed("course")
    >>> a == case_rng("x").randint(1, 6)
    True
    """
    return CaseRandom(key)


def _reference(reference, args):
    """``reference(*args)`` on behalf of the test that called :func:`check` (never of a
    student)."""
    armed = _trip.exercise
    if armed is None:
        return reference(*args)
    _trip.exercise = None
    caller = _getframe(2).f_code
    _trip.exercise = armed
    if caller not in _trip.trusted:
        _violate("grading.check", "called from the answer")
    here = _reference.__code__
    _trip.trusted.add(here)
    try:
        return reference(*args)
    finally:
        _trip.trusted.discard(here)


def check(exercise, answer, args, reference, *, exact=True, tol=1e-9):
    """Call ``answer(*args)``, then compare it with ``reference(*args)`` computed afterwards.

    The arguments are deep-copied for each side, the student's result is made canonical (see
    :func:`canonical`) before the reference is computed, and the expected value lives only in this
    function's frame, which no student code runs in. Meant for the body of an
    :func:`exercise_test`.

    Parameters
    ----------
    exercise : str
        The exercise's id, for the message.
    answer, reference : callable
        The student's function and the course's reference.
    args : tuple
        The arguments.
    exact : bool
        Require exact (no float) results.
    tol : float
        As for :func:`close`.

    Raises
    ------
    AssertionError
        With the first difference, when the answer is wrong.
    TypeError
        If ``answer`` or ``reference`` is not callable or ``args`` not a tuple.

    >>> check("demo", lambda a, b: a + b, (1, 2), lambda a, b: b + a)
    """
    import copy

    if not callable(answer) or not callable(reference) or _type(args) is not _tuple:
        raise TypeError(
            "check needs the answer, a tuple of arguments and the reference; got "
            f"{answer!r}, {args!r}, {reference!r}."
        )
    try:
        got = canonical(answer(*copy.deepcopy(args)))
    except TypeError as exc:
        raise AssertionError(f"{exercise}: {exc}") from None
    if exact and not is_exact(got) and got != []:
        raise AssertionError(f"{exercise}: exact input must give an exact result; got {got!r}")
    want = canonical(_reference(reference, copy.deepcopy(args)))
    found = _compare(got, want, _check_tol(tol), ())
    if found is not None:
        shown = ", ".join(_describe(a) for a in args)
        raise AssertionError(f"{exercise}, input ({shown}): {found}")
    return None


# -------------------------------------------------------------------------------------------------
# the instructor's side, which lives in course_tools.grader (kept here under its old names)

_MOVED = {
    "scan_source": "scan",
    "GRADE_COLUMNS": "export",
    "format_points": "export",
    "write_grades_csv": "export",
    "read_grades_csv": "export",
    "redact_hidden_tests": "feedback",
}


def __getattr__(name):
    if name in _MOVED:
        import importlib

        return _getattr(importlib.import_module(f"course_tools.grader.{_MOVED[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
