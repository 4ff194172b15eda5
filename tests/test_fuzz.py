"""Fuzz suite: malformed input at scale over every public function of bernstein, bezier, rational,
bspline, nurbs, differencing and plotting (issue 20).

From a valid base call (tests/fuzz_cases.py), one argument at a time is replaced by a malformed
value: a catalogue of known bad values for its kind (NaN and infinities of every number kind,
sympy's included; None, strings, booleans, complex numbers, symbols, wrong shapes, huge and tiny
floats, huge sizes) and hypothesis-generated values (arbitrary floats and nested lists of them,
arbitrary integers). Every call must

* raise only ``ValueError`` or ``TypeError``, and then with a message that names the argument;
* return only finite numbers when it succeeds;
* finish within ``CALL_SECONDS`` (a hang fails instead of blocking).

``test_every_public_name_is_fuzzed`` fails on a public function, class or method without an entry.
"""

from __future__ import annotations

import dataclasses
import inspect
import os
import re
import signal
import time
from fractions import Fraction

import numpy as np
import pytest
import sympy
from fuzz_cases import CASES, MODULES, NAMES, NON_FINITE_OK
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from property_support import examples

# A hang guard on the process's own CPU time (not the clock), so the verdict does not depend on
# what else the machine runs; far above the slowest legitimate call (a symbolic curvature, ~1 s).
CALL_SECONDS = 30.0
x = sympy.Symbol("x")

# Values that are not a finite real number, in every form the library might meet.
NOT_FINITE = [
    float("nan"),
    float("inf"),
    -float("inf"),
    np.float64("nan"),
    np.float32("inf"),
    sympy.nan,
    sympy.zoo,
    sympy.oo,
    -sympy.oo,
    sympy.Float("nan"),
    x + sympy.nan,
    sympy.oo * x,
]
NOT_A_NUMBER = [
    None,
    "abc",
    "1",
    b"1",
    True,
    np.bool_(False),
    1 + 2j,
    np.complex128(1j),
    sympy.I,
    2 + sympy.I,
    [],
    {},
    object(),
    Fraction(1, 3) * 1j if False else (),
    {1, 2},
]
EXTREME = [
    1e300,
    -1e300,
    1e-320,
    -5e-324,
    1e200,
    10**5000,
    Fraction(1, 10**5000),
    sympy.Integer(10) ** 400,
    np.float64(1e308),
    np.int64(2**62),
]
SIZES = [
    10**6,
    10**18,
    10**100,
    -1,
    -(10**6),
    2.5,
    3.0,
    np.float64(2.0),
    sympy.Rational(1, 2),
    sympy.Integer(10**6),
    np.int64(10**9),
    float("nan"),
    float("inf"),
    x,
]

BAD = {
    "param": NOT_FINITE + NOT_A_NUMBER + EXTREME + [x, np.array(0.5), np.array([0.5, 1])],
    "params": NOT_FINITE
    + NOT_A_NUMBER
    + EXTREME
    + [
        [0, float("nan")],
        [0, float("inf")],
        [[0, 1], [1, 2]],
        [0, "a"],
        [0, None],
        [0, sympy.nan],
        np.zeros(10**6),
        [1e300, -1e300],
        [0, True],
        np.array([1j]),
        [x],
        list(range(5)),
    ],
    "param_or_params": NOT_FINITE
    + NOT_A_NUMBER
    + EXTREME
    + [[0, float("nan")], [1e300], np.zeros(10**6)],
    "count": SIZES + NOT_A_NUMBER + NOT_FINITE + [0, 1, 64, 65, 1000, 1001],
    "index": SIZES + NOT_A_NUMBER + NOT_FINITE + [0, 1, 5, -5, 10**30],
    "tol": NOT_FINITE + NOT_A_NUMBER + [-1, -1e-300, 1e300, x, np.array([1.0]), "1e-9"],
    "option": NOT_A_NUMBER + NOT_FINITE + ["", "nope", " curve", 0, 1.5, x],
    "flag": NOT_A_NUMBER[:4] + [0, 1, 2.5, "True", float("nan"), x, np.array([True, False])],
    "color": ["notacolour", 12345, float("nan"), [1, 2], None, object()],
    "ax": [1, "ax", object(), x, [1]],
    "symbol": [1, "t", None, x + 1, sympy.nan, 2.5, sympy.Integer(1)],
    "pair": NOT_A_NUMBER
    + [
        (0,),
        (0, 1, 2),
        (1, 0),
        (0, 0),
        (0, float("nan")),
        (0, float("inf")),
        (sympy.nan, 1),
        (x, 1),
        (0, 1e300),
        (-1e300, 1e300),
        ("a", 1),
        (None, 1),
        (0, sympy.zoo),
    ],
    "point": NOT_A_NUMBER
    + NOT_FINITE
    + [
        [0],
        [0, 0, 0],
        [float("nan"), 0],
        [0, sympy.nan],
        [0, float("inf")],
        [1e300, 1e300],
        [x, 0],
        [[0, 0]],
        ["a", 0],
        [None, 0],
        [True, 0],
        [1j, 0],
    ],
    "points": NOT_A_NUMBER
    + NOT_FINITE
    + [
        [[0, 0], [1]],
        [[0, 0], [1, 1, 1]],
        [[float("nan"), 0], [1, 1]],
        [[sympy.nan, 0], [1, 1]],
        [[sympy.zoo, 0], [1, 1]],
        [[0, 0], [float("inf"), 1]],
        [[1e300, 1e300], [-1e300, 1e300], [1e300, 0]],
        [[1e-320, 0], [1, 1]],
        [[0, 0], [[1, 1]]],
        [["a", 0], [1, 1]],
        [[None, 0], [1, 1]],
        [[True, 0], [1, 1]],
        [[1j, 0], [1, 1]],
        [[x, 0], [1, 1]],
        [[]],
        [[0, 0]] * 70,
        [[0.0, 0.0]] * 1005,
        np.zeros((10**5, 2)),
        np.full((3, 2), np.nan),
        [[0, 0], [0, 0], [0, 0]],
        [[0, 0], [0, 0], [0, 0], [0, 0]],
        [0, 1, 2],
        [[0, 0, 0], [1, 1, 1], [2, 0, 1]],
        np.zeros((3, 2, 2)),
        [[10**5000, 0], [1, 1]],
        list(range(70)),
    ],
    "weights": NOT_A_NUMBER
    + NOT_FINITE
    + [
        [1, 2],
        [1, 2, 3, 4, 5],
        [0, 0, 0],
        [0, 0, 0, 0],
        [1, float("nan"), 1],
        [1, sympy.nan, 1],
        [1, float("inf"), 1],
        [1e-320, 1, 1],
        [1, 1e-320, 1, 1],
        [1.0, 1e-300, 1.0],
        [1e300, 1, 1e300],
        [1e300, 1, 1e300, 1],
        [-1, 1, 1],
        [-1, 1, 1, 1],
        [1, -2, 1],
        [1, "a", 1],
        [1, None, 1],
        [1, True, 1],
        [1, 1j, 1],
        [x, 1, 1],
        [[1], [2], [1]],
        [1, 0, 1],
        [1, 0, 0, 1],
        [0, 1, 1, 0],
    ],
    "knots": NOT_A_NUMBER
    + NOT_FINITE
    + [
        [0, 0, 0, 1, 2, 2, 2][::-1],
        [0, 0, 0, 0, 1, 2, 2],
        [0, 0, 0, 1, 1, 1, 1],
        [0, 0, 0, 0, 0, 0, 0],
        [0, 0, 0, 1, 2, 2],
        [0, 0, 0, 1, 2, 2, 2, 2],
        [0, float("nan"), 0, 1, 2, 2, 2],
        [0, 0, 0, sympy.nan, 2, 2, 2],
        [0, 0, 0, float("inf"), 2, 2, 2],
        [0, 0, 0, 1e300, 1e301, 1e302, 1e303],
        [0, 0, 0, 1e-320, 2e-320, 3e-320, 4e-320],
        [0, 0, 0, x, 2, 2, 2],
        [0, 0, 0, "a", 2, 2, 2],
        [0, 0, 0, None, 2, 2, 2],
        [0, 0, 0, 1j, 2, 2, 2],
        [0, 0, 0, True, 2, 2, 2],
        [[0, 0], [1, 1]],
        [0],
        [0, 1],
        list(range(10**5)),
        np.zeros(10**6),
        [0, 1, 1, 1, 1, 2, 3],
    ],
    "matrix": NOT_A_NUMBER
    + NOT_FINITE
    + [
        [[1, 0], [0]],
        [[1, float("nan")], [0, 1]],
        [[1e300, 0], [0, 1e300]],
        [[1, 0, 0], [0, 1, 0]],
        [[x, 0], [0, 1]],
        [[1, 0], [0, sympy.zoo]],
        [[0, 0, 0], [0, 0, 0], [0, 0, 0]],
        np.eye(5),
    ],
    "pieces": NOT_A_NUMBER
    + [
        [[[0, 0], [1, float("nan")]]],
        [[[0, 0], [1, 1]], [[0, 0, 0], [1, 1, 1]]],
        [[[0, 0], [1, 1]], []],
        [[[0, 0], [1e300, 1e300]], [[1, 1], [2, 2]]],
    ],
    "tuple": NOT_A_NUMBER + [(float("nan"),), (sympy.nan,), (sympy.zoo,), [1]],
    "levels": NOT_A_NUMBER
    + [[], [[[0, 0], [1, float("nan")]], [[0, 0]]], [[[0, 0]], "a"], [np.zeros((2, 3))] * 2],
    "table": NOT_A_NUMBER
    + [object(), dataclasses.make_dataclass("T", ["points"])(points=[{0: [0, float("nan")]}])],
    "table_levels": NOT_A_NUMBER + [[{0: float("nan")}], [{0: sympy.zoo}], ["a"], [[1, 2]]],
    "dict": NOT_A_NUMBER + [{1: float("nan")}, {1: sympy.oo}, [1]],
    "array": NOT_A_NUMBER + [np.array([np.nan]), np.array([np.inf]), [1.0]],
    "arrays": [(v,) for v in NOT_A_NUMBER]
    + [
        ("a",),
        (None,),
        ([[0, 0], [1]],),
        ([1, 2, 3],),
        (np.zeros((10**7, 2)),),
        ([[0, 1j]],),
        ([["a", "b"]],),
        (object(),),
    ],
}


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang()


def _non_finite(value, depth=0) -> bool:
    if depth > 8 or value is None or isinstance(value, (bool, str, int, np.integer, np.bool_)):
        return False
    if isinstance(value, (float, np.floating, complex, np.complexfloating)):
        return not np.isfinite(value)
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "fc":
            return not bool(np.isfinite(value).all())
        if value.dtype == object:
            return any(_non_finite(v, depth + 1) for v in value.ravel().tolist())
        return False
    if isinstance(value, sympy.Basic):
        return bool(value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo))
    if isinstance(value, (list, tuple, set)):
        return any(_non_finite(v, depth + 1) for v in value)
    if isinstance(value, dict):
        return any(_non_finite(v, depth + 1) for v in value.values())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return any(
            _non_finite(getattr(value, f.name), depth + 1) for f in dataclasses.fields(value)
        )
    return False


def _names_argument(message: str, arg: str) -> bool:
    words = (arg,) + NAMES.get(arg, ())
    if len(arg) > 3 and arg.endswith("s"):
        words += (arg[:-1],)  # "weight 1 is 0" names the weights, "point 2" the points
    for word in words:
        if re.search(
            rf"(?<![A-Za-z0-9]){re.escape(word)}(?![a-z0-9])",
            message,
            re.IGNORECASE if len(word) > 2 else 0,
        ):
            return True
    return False


def _repr(value) -> str:
    try:
        text = repr(value)
    except ValueError:  # an integer beyond Python's printing limit
        text = f"<{type(value).__name__} holding a very long integer>"
    return text[:80]


def check_call(name: str, arg: str, value) -> None:
    """Run one malformed call and fail on anything but a clear error or a finite result."""
    call, base, _ = CASES[name]
    kwargs = dict(base)
    kwargs[arg] = value
    old = signal.signal(signal.SIGVTALRM, _alarm)
    signal.setitimer(signal.ITIMER_VIRTUAL, CALL_SECONDS)
    start = time.process_time()
    try:
        result = call(**kwargs)
    except Hang:
        pytest.fail(
            f"{name}({arg}={_repr(value)}) did not finish within {CALL_SECONDS} s of CPU time"
        )
    except (ValueError, TypeError) as exc:
        message = str(exc)
        assert _names_argument(message, arg), (
            f"{name}({arg}={_repr(value)}): the message does not name {arg!r}: {message}"
        )
        return
    except Exception as exc:  # noqa: BLE001 - any other exception is the failure we look for
        pytest.fail(f"{name}({arg}={_repr(value)}) raised {type(exc).__name__}: {exc}")
    finally:
        signal.setitimer(signal.ITIMER_VIRTUAL, 0)
        signal.signal(signal.SIGVTALRM, old)
    elapsed = time.process_time() - start
    assert elapsed < CALL_SECONDS, f"{name}({arg}={_repr(value)}) took {elapsed:.1f} s of CPU"
    if name not in NON_FINITE_OK:
        assert not _non_finite(result), (
            f"{name}({arg}={_repr(value)}) returned a non-finite value: {result!r:.200}"
        )


# ------------------------------------------------------------------------------------------------
# the catalogue: every known bad value of its kind, for every argument of every function
# ------------------------------------------------------------------------------------------------

CATALOGUE = [
    (name, arg, i)
    for name, (_, _, kinds) in CASES.items()
    for arg, kind in kinds.items()
    for i in range(len(BAD[kind]))
]


@pytest.mark.parametrize("name", sorted(CASES))
def test_catalogue(name):
    _, _, kinds = CASES[name]
    for arg, kind in kinds.items():
        for value in BAD[kind]:
            check_call(name, arg, value)


def test_base_calls_succeed_with_finite_results():
    for name, (call, base, _) in CASES.items():
        result = call(**base)
        if name not in NON_FINITE_OK:
            assert not _non_finite(result), name


# ------------------------------------------------------------------------------------------------
# hypothesis: generated values of every shape for a drawn argument
# ------------------------------------------------------------------------------------------------

anything_float = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True)
scalars = st.one_of(
    anything_float,
    st.integers(min_value=-(10**30), max_value=10**30),
    st.fractions(max_denominator=10**6),
    st.sampled_from(NOT_FINITE + NOT_A_NUMBER + EXTREME),
)
rows = st.lists(scalars, min_size=0, max_size=4)
point_sets = st.one_of(
    st.lists(rows, min_size=0, max_size=6), st.lists(scalars, min_size=0, max_size=8)
)


def generated(kind):
    if kind in ("param", "tol", "param_or_params"):
        return scalars
    if kind in ("count", "index"):
        return st.one_of(st.integers(min_value=-(10**20), max_value=10**20), scalars)
    if kind in ("params", "weights", "knots"):
        return st.one_of(st.lists(scalars, min_size=0, max_size=9), point_sets)
    if kind in ("points", "point", "matrix"):
        return point_sets
    if kind == "pair":
        return st.tuples(scalars, scalars)
    return st.sampled_from(BAD[kind])


@st.composite
def malformed_call(draw, name):
    _, _, kinds = CASES[name]
    arg = draw(st.sampled_from(sorted(kinds)))
    value = draw(st.one_of(st.sampled_from(BAD[kinds[arg]]), generated(kinds[arg])))
    return arg, value


FUZZED = sorted(name for name, (_, _, kinds) in CASES.items() if kinds)


@pytest.mark.parametrize("name", FUZZED)
@settings(
    max_examples=examples(int(os.environ.get("FUZZ_EXAMPLES", "12"))),
    deadline=None,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(data=st.data())
def test_generated(name, data):
    arg, value = data.draw(malformed_call(name))
    check_call(name, arg, value)


# ------------------------------------------------------------------------------------------------
# coverage: every public name has an entry
# ------------------------------------------------------------------------------------------------


def public_names():
    out = []
    for mod_name, mod in MODULES.items():
        names = getattr(mod, "__all__", None) or [n for n in vars(mod) if not n.startswith("_")]
        for n in names:
            obj = getattr(mod, n)
            if not callable(obj) or getattr(obj, "__module__", mod.__name__) != mod.__name__:
                continue
            out.append(f"{mod_name}.{n}")
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if inspect.isfunction(member) and not attr.startswith("_"):
                        out.append(f"{mod_name}.{n}.{attr}")
    return out


def test_every_public_name_is_fuzzed():
    missing = [n for n in public_names() if n not in CASES]
    assert not missing, f"public names without a fuzz entry: {missing}"


def test_every_argument_is_fuzzed():
    for name, (call, base, kinds) in CASES.items():
        parts = name.split(".")
        obj = getattr(MODULES[parts[0]], parts[1])
        if len(parts) == 3:
            obj = getattr(obj, parts[2])
        params = [
            p
            for p in inspect.signature(obj).parameters.values()
            if p.name != "self" and p.kind != p.VAR_KEYWORD
        ]
        if any(p.kind == p.VAR_POSITIONAL for p in params):
            params = [p for p in params if p.kind != p.VAR_POSITIONAL]
            assert "arrays" in kinds, name
        missing = [p.name for p in params if p.name not in kinds]
        assert not missing, f"{name}: arguments without a fuzz kind: {missing}"
        assert all(k in BAD for k in kinds.values()), name
