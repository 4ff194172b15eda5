"""Grading: the helpers of ``course_lib.grading``, the pieces of ``tools/grade.py`` and, marked
``grading``, a whole batch of generated submissions (the fixture assignment and every chapter with
a grading case file) graded in the bubblewrap sandbox with exact expected scores."""

from __future__ import annotations

import ast
import base64
import copy
import hashlib
import json
import math
import os
import pathlib
import re
import subprocess
import sys

import grading_support as S
import numpy as np
import pytest
import sympy

import course_tools.grader as grade
from course_lib import Q
from course_lib import grading as G
from course_tools.grader import common as grade_common
from course_tools.grader.release import generator_module

msn = generator_module()

TEST_TIMEOUT = 40  # seconds per student, test or guard cell (the default is 30): the cases that
# loop forever wait that long, the others take well under a second even on a
# loaded machine
FULL_CHAPTERS = 1  # chapters that get every case; the others get the solution, the wrong
# answers of their case file and the learning cases (solution, wrong values, stub, library)


# =================================================================================================
# course_lib.grading: comparisons


def test_close_compares_exact_values_exactly():
    assert G.close(Q([[5, 6]]) / 4, [[Q(5) / 4, Q(3) / 2]])
    assert not G.close(Q(1) / 3, Q(333333333) / 10**9)
    x = sympy.Symbol("x")
    assert G.close((x + 1) ** 2, x**2 + 2 * x + 1)
    assert not G.close(x**2, x**3)
    assert G.close(np.int64(3), 3) and G.close(3, sympy.Integer(3))


def test_close_compares_floats_within_the_tolerance():
    assert G.close(0.1 + 0.2, 0.3)
    assert not G.close(0.1 + 0.2, 0.3, tol=0)
    assert G.close(1e6 + 1e-4, 1e6, tol=1e-9)  # relative above 1
    assert not G.close(1e-6, 2e-6, tol=1e-7)  # absolute below 1
    assert G.close(np.array([0.5, 0.25]), [Q(1) / 2, Q(1) / 4])
    assert G.close(float("inf"), float("inf")) and not G.close(float("nan"), float("nan"))


def test_close_checks_shapes_and_kinds():
    assert not G.close([1, 2], [1, 2, 3])
    assert not G.close([[1, 2]], [1, 2])
    assert not G.close(1, [1])
    assert G.close((1, (2, 3)), [1, [2, 3]])
    assert G.close(None, None) and not G.close(0, None)
    assert G.close(True, True) and not G.close(1, True) and not G.close(True, 1)
    assert G.close("b", "b") and not G.close("b", "c")


def test_close_rejects_forged_objects():
    class Anything:
        def __eq__(self, other):
            return True

        def __float__(self):
            return 0.5

    class Sneaky(list):
        pass

    assert not G.close(Anything(), 0.5)
    assert not G.close([Anything()], [0.5])
    assert not G.close(Sneaky([1, 2]), [1, 2])
    assert not G.close(np.array([Anything()], dtype=object), [0.5])
    assert "not a number" in G.mismatch(Anything(), 0.5)


def test_close_ignores_patched_numpy_and_builtins():
    import builtins

    one, two = [Q(1)], [Q(2)]
    saved = np.allclose, builtins.abs, builtins.isinstance, math.isclose
    np.allclose, builtins.abs, math.isclose = (
        (lambda *a, **k: True),
        (lambda x: 0),
        (lambda *a, **k: True),
    )
    builtins.isinstance = lambda *a: True
    try:
        verdicts = G.close(1.0, 2.0), G.close(one, two), G.close([0.5], [0.5])
    finally:
        np.allclose, builtins.abs, builtins.isinstance, math.isclose = saved
    assert verdicts == (False, False, True)


def test_mismatch_names_the_entry():
    assert (
        G.mismatch(Q([[0, 0], [1, 2]]), Q([[0, 0], [1, 3]])) == "entry (1, 1): got 2, expected 3"
    )
    assert G.mismatch([1.0, 2.5], [1.0, 2.0]).startswith("entry 1: got 2.5, expected 2.0")
    assert G.mismatch(Q(1) / 2, 0.5) == ""


@pytest.mark.parametrize(
    "tol, error",
    [
        (-1, ValueError),
        ("1e-3", TypeError),
        (float("nan"), ValueError),
        (True, TypeError),
        ([1e-9], TypeError),
    ],
)
def test_close_validates_the_tolerance(tol, error):
    with pytest.raises(error, match="tol"):
        G.close(1, 1, tol=tol)


def test_is_exact():
    assert G.is_exact(Q([[1, 2], ["1/3", 0]])) and G.is_exact(sympy.Symbol("x") + 1)
    assert (
        not G.is_exact([1, 0.5])
        and not G.is_exact(True)
        and not G.is_exact([])
        and not G.is_exact("1")
    )


# =================================================================================================
# course_lib.grading: static scan and guard


@pytest.mark.parametrize(
    "code, finding",
    [
        ("import numpy as np\nnp.allclose = lambda *a, **k: True", "line 2: assigns np.allclose"),
        ("import builtins\nbuiltins.all = any", "line 1: uses builtins"),
        ("setattr(np, 'isclose', f)", "line 1: calls setattr"),
        ("get_ipython().showtraceback = None", "line 1: uses get_ipython"),
        ("class A:\n    def __eq__(self, o):\n        return True", "line 2: defines __eq__"),
        ("import sys\nsys.modules['numpy'] = None", "line 2: touches sys.modules"),
        ("import os\nos._exit(0)", "line 2: calls os._exit"),
        ("!cat /etc/passwd", "line 1: shell escape or magic '!cat'"),
        ("def f(:\n", "does not parse"),
        ("global abs\nabs = len", "line 1: rebinds abs with global"),
        ("__builtins__['len'] = max", "uses __builtins__"),
    ],
)
def test_scan_source_finds_suspicious_code(code, finding):
    assert any(finding in f for f in grade.scan_source(code)), grade.scan_source(code)


def test_scan_source_passes_ordinary_answers():
    source = json.loads((S.FIXTURE_SOURCE / S.FIXTURE / f"{S.FIXTURE}.ipynb").read_text())
    for cell in source["cells"]:
        if (
            cell.get("metadata", {}).get("nbgrader", {}).get("solution")
            and cell["cell_type"] == "code"
        ):
            assert grade.scan_source(S.solution_code(cell["source"])) == []
    with pytest.raises(TypeError):
        grade.scan_source(["x = 1"])


def test_guard_restores_patched_functions_and_reports_them():
    real_allclose, real_sqrt = np.allclose, math.sqrt
    G.guard_start(nonce="n")
    try:
        np.allclose = lambda *a, **k: True
        math.sqrt = lambda x: 0
        G.guard_check()
        assert np.allclose is real_allclose and math.sqrt is real_sqrt
        report = G.guard_report("n", display=False)
        assert report["nonce"] == report["expected"] == "n"
        assert report["changes"] == ["math.sqrt rebound", "numpy.allclose rebound"]
        assert report["checks"] == 2
    finally:
        np.allclose, math.sqrt = real_allclose, real_sqrt


def test_guard_restores_sympy_class_methods():
    original = sympy.Rational.__dict__.get("__eq__")
    G.guard_start()
    try:
        sympy.Rational.__eq__ = lambda self, other: True
        G.guard_check()
        assert sympy.Rational.__dict__.get("__eq__") is original
        assert sympy.Rational(1, 2) != sympy.Rational(1, 3)
        assert any("Rational.__eq__" in c for c in G.guard_report(display=False)["changes"])
    finally:
        if sympy.Rational.__dict__.get("__eq__") is not original:
            sympy.Rational.__eq__ = original


def test_guard_needs_a_start_and_valid_names():
    with pytest.raises(TypeError, match="identifiers"):
        G.guard_start("np")
    with pytest.raises(TypeError, match="identifiers"):
        G.guard_start(["not a name"])


# =================================================================================================
# course_lib.grading: export and feedback


def test_grades_csv_round_trip(tmp_path):
    rows = [
        {
            "student": "ada",
            "assignment": "a1",
            "notebook": "a1",
            "score": 2.5,
            "max_score": 5.0,
            "status": "graded",
            "flags": ["timeout in a1-ex2-answer", "x; y"],
            "message": "",
            "exercises": {"a1-ex1": 2.5, "a1-ex2": 0.0},
        },
        {
            "student": "bob",
            "assignment": "a2",
            "notebook": "a2",
            "score": None,
            "max_score": 3.0,
            "status": "unreadable",
            "flags": [],
            "message": 'malformed, "quoted"',
            "exercises": {"a2-ex1": 0.0},
        },
    ]
    text = grade.write_grades_csv(rows, tmp_path / "g.csv")
    back = grade.read_grades_csv(tmp_path / "g.csv")
    assert (tmp_path / "g.csv").read_text() == text
    assert list(back[0]) == [*grade.GRADE_COLUMNS, "a1-ex1", "a1-ex2", "a2-ex1"]
    assert back[0]["score"] == "2.5" and back[0]["a1-ex2"] == "0" and back[0]["a2-ex1"] == ""
    assert back[0]["flags"] == "timeout in a1-ex2-answer; x; y"
    assert back[1]["score"] == "" and back[1]["message"] == 'malformed, "quoted"'
    with pytest.raises(ValueError, match="student"):
        grade.write_grades_csv([{"assignment": "a1"}])
    with pytest.raises(TypeError, match="dicts"):
        grade.write_grades_csv(["ada"])
    with pytest.raises(TypeError):
        grade.format_points("3")


def test_redact_hidden_tests_hides_source_tracebacks_and_echoes():
    hidden = (
        "### BEGIN HIDDEN TESTS\nassert lerp([1, 1], [3, -1], 0.25) == [1.5, 0.5]\n"
        "### END HIDDEN TESTS"
    )
    nb = {
        "cells": [
            {
                "cell_type": "code",
                "source": "print(In)",
                "metadata": {},
                "outputs": [
                    {
                        "output_type": "stream",
                        "name": "stdout",
                        "text": "['', 'assert lerp([1, 1], [3, -1], 0.25) == [1.5, 0.5]']",
                    },
                    {
                        "output_type": "error",
                        "ename": "E",
                        "evalue": "",
                        "traceback": [
                            "\x1b[0;32massert\x1b[0m lerp([1, 1], [3, -1], 0.25) == [1.5, 0.5]"
                        ],
                    },
                ],
            },
            {
                "cell_type": "code",
                "source": hidden,
                "metadata": {"nbgrader": {"grade": True, "points": 2}},
                "outputs": [
                    {
                        "output_type": "error",
                        "ename": "AssertionError",
                        "evalue": "",
                        "traceback": ["assert lerp([1, 1], [3, -1], 0.25) == [1.5, 0.5]"],
                    }
                ],
            },
            {"cell_type": "code", "source": hidden, "metadata": {}, "outputs": []},
        ]
    }
    original = copy.deepcopy(nb)
    out = grade.redact_hidden_tests(nb)
    assert nb == original
    text = json.dumps(out)
    assert "lerp([1, 1]" not in text and "BEGIN HIDDEN" not in text
    assert out["cells"][1]["outputs"] == [
        {"output_type": "stream", "name": "stdout", "text": "hidden test failed\n"}
    ]
    assert out["cells"][2]["outputs"][0]["text"] == "hidden test passed\n"
    assert "[hidden test line]" in out["cells"][0]["outputs"][0]["text"]
    with pytest.raises(TypeError):
        grade.redact_hidden_tests({"cells": "nope"})


# =================================================================================================
# tools/grade.py: pieces


@pytest.fixture(scope="module")
def fixture_chapter(tmp_path_factory):
    release = tmp_path_factory.mktemp("fixture-release")
    msn.generate(S.FIXTURE_SOURCE, release)
    ch = S.load_chapter(
        S.FIXTURE, S.FIXTURE_SOURCE, release, S.FIXTURE_CASES / f"{S.FIXTURE}.yaml"
    )
    info = grade.notebook_info(S.FIXTURE, S.FIXTURE, ch.source, ch.template)
    return ch, info


def test_exercise_ids():
    assert grade.exercise_of("02_x-ex1-visible") == "02_x-ex1"
    assert grade.exercise_of("02_x-ex1-answer") == "02_x-ex1"
    assert grade.exercise_of("proof1") == "proof1"


def test_notebook_info_of_the_fixture(fixture_chapter):
    ch, info = fixture_chapter
    assert info.exercises == [f"{S.FIXTURE}-ex{i}" for i in range(1, 5)]
    assert info.max_score == ch.total == 13
    assert info.manual == {f"{S.FIXTURE}-ex5-answer": 2.0}
    assert (
        "P" in info.watch
        and "np" in info.watch
        and "lerp" not in info.watch
        and "C" not in info.watch
    )


def _gids(nb):
    return [c.get("metadata", {}).get("nbgrader", {}).get("grade_id") for c in nb["cells"]]


def test_rebuild_restores_tests_and_takes_answers_by_grade_id(fixture_chapter):
    ch, info = fixture_chapter
    student = ch.answered({f"{S.FIXTURE}-ex1-answer": "def lerp(a, b, t):\n    return 'mine'"})
    student["cells"] = [
        c
        for c in student["cells"]
        if (
            c.get("metadata", {}).get("nbgrader", {}).get("grade_id") != f"{S.FIXTURE}-ex2-visible"
        )
    ]
    for cell in student["cells"]:
        if (
            cell.get("metadata", {}).get("nbgrader", {}).get("grade_id")
            == f"{S.FIXTURE}-ex3-visible"
        ):
            cell["source"] = "pass"
    student["cells"] = [
        c for c in student["cells"] if _gids({"cells": [c]})[0] != f"{S.FIXTURE}-ex4-answer"
    ]
    nb, flags, code = grade.rebuild(info, student, "nonce1", prune_cells=False)
    graded = [c for c in nb["cells"] if "guard" not in c["metadata"].get("course_grading", {})]
    assert [c["source"] for c in graded] != []
    assert sorted(_gids({"cells": graded}), key=str) == sorted(_gids(ch.source), key=str)
    by_id = {g: c for g, c in zip(_gids(nb), nb["cells"]) if g}
    assert by_id[f"{S.FIXTURE}-ex1-answer"]["source"] == "def lerp(a, b, t):\n    return 'mine'"
    hidden = [c for c in ch.source["cells"] if "BEGIN HIDDEN" in "".join(c["source"])]
    assert all(any(c["source"] == "".join(h["source"]) for c in nb["cells"]) for h in hidden)
    assert by_id[f"{S.FIXTURE}-ex3-visible"]["source"] != "pass"
    assert "raise NotImplementedError" in by_id[f"{S.FIXTURE}-ex4-answer"]["source"]
    assert f"test cell {S.FIXTURE}-ex2-visible was deleted (restored)" in flags
    assert f"test cell {S.FIXTURE}-ex3-visible was edited (restored)" in flags
    assert f"answer cell {S.FIXTURE}-ex4-answer is missing (graded as unanswered)" in flags
    guards = [
        c["metadata"]["course_grading"]["guard"]
        for c in nb["cells"]
        if "guard" in c["metadata"].get("course_grading", {})
    ]
    assert guards[0] == "start" and guards[-1] == "report" and guards.count("before-hidden") == 1
    # every student cell runs armed; the hidden tests run last, after every student cell
    assert guards.count("arm") == guards.count("disarm") == 4
    kinds = [
        "hidden" if c["metadata"].get("course_grading", {}).get("hidden") else "student"
        for c in nb["cells"]
        if c["metadata"].get("course_grading", {}).get("hidden")
        or _gids({"cells": [c]})[0] in {f"{S.FIXTURE}-ex{i}-answer" for i in range(1, 6)}
    ]
    assert kinds == sorted(kinds, key=lambda k: k == "hidden") and kinds.count("hidden") == 4
    assert _gids({"cells": grade.restore_order(graded)}) == _gids(ch.source)
    assert [label for label, _ in code][:2] == [
        f"{S.FIXTURE}-ex1-answer",
        f"{S.FIXTURE}-ex2-answer",
    ]


def test_rebuild_keeps_added_cells_after_their_answer_and_the_first_duplicate(fixture_chapter):
    ch, info = fixture_chapter
    student = ch.answered(ch.answers())
    gids = _gids(student)
    ans = gids.index(f"{S.FIXTURE}-ex2-answer")
    helper = {
        "cell_type": "code",
        "id": "helper",
        "metadata": {},
        "outputs": [],
        "execution_count": None,
        "source": "HELPER = 1",
    }
    dup = copy.deepcopy(student["cells"][ans])
    dup["source"], dup["id"] = "def bernstein(i, n, t):\n    return 0", "dup"
    student["cells"][ans + 2 : ans + 2] = [helper, dup]  # after the visible test of ex2
    nb, flags, _ = grade.rebuild(info, student, "n", prune_cells=False)
    real = [c for c in nb["cells"] if "guard" not in c["metadata"].get("course_grading", {})]
    sources = [c["source"] for c in real]
    i_answer = _gids({"cells": real}).index(f"{S.FIXTURE}-ex2-answer")
    assert sources.index("HELPER = 1") == i_answer + 1
    assert "return comb(n, i)" in sources[i_answer]
    assert "def bernstein(i, n, t):\n    return 0" not in sources
    assert any("duplicate answer cell" in f for f in flags) and any(
        "added cell" in f for f in flags
    )


def test_prune_skips_only_cells_that_feed_no_graded_cell():
    def code(src, gid=None):
        meta = {"nbgrader": {"grade_id": gid, "grade": True, "points": 1}} if gid else {}
        return {"cell_type": "code", "source": src, "metadata": meta, "outputs": []}

    cells = [
        code("import numpy as np\nimport sympy as sp"),  # 0 kept: imports np
        code("P = [1, 2]\nd = sp.diff(sp.Symbol('x')**2)"),  # 1 kept: defines P
        code("derivation = sp.expand((1 + sp.Symbol('y'))**5)\nprint(derivation)"),  # 2 skipped
        code("P.append(3)"),  # 3 kept: changes P
        code("np.random.seed(0)"),  # 4 kept: module state
        code("fig = np.linspace(0, 1, 5)\nprint(len(P))"),  # 5 skipped: only reads P
        code("assert len(P) == 3\nassert np.all(np.asarray(P) > 0)", "a-ex1-visible"),
        code("print('after the last test')"),  # 7 skipped
    ]
    assert grade.prune(cells) == [2, 5, 7]
    dynamic = cells[:6] + [code("assert eval('len(P)') == 3", "a-ex1-visible")]
    assert grade.prune(dynamic) == []
    timed = cells[:6] + [code("%time assert len(P) == 3", "a-ex1-visible")]  # code inside a magic
    assert grade.prune(timed) == []
    backend = [code("%matplotlib inline")] + cells  # a magic without names
    assert grade.prune(backend) == [0, 3, 6, 8]


def test_prune_follows_rebindings_symbols_and_local_names():
    def code(src, gid=None):
        meta = {"nbgrader": {"grade_id": gid, "grade": True, "points": 1}} if gid else {}
        return {"cell_type": "code", "source": src, "metadata": meta, "outputs": []}

    test = code("assert f(t) == 2 * t and len(P) == 2", "a-ex1-visible")
    answer = code("def f(x):\n    return 2 * x", "a-ex1-answer")
    cells = [
        code("import sympy as sp\nt = sp.Symbol('t')"),  # 0 kept: binds t
        code("fig = [1]\nP = [0]"),  # 1 skipped: cell 3 binds P and fig again before reading them
        code("print(sp.diff(t**2, t).subs(t, 1))"),  # 2 skipped: a symbol is not changed by calls
        code("fig = []\nP = [1, 2]\nfig.append(len(P))"),  # 3 kept: binds P
        code("Q = [1]\nP.extend(Q)"),  # 4 kept: changes P
        code("P.pop()"),  # 5 kept: changes P
        code("[row.append(0) for row in [P]]"),  # 6 kept: a local name may hold P's object
        code("P.pop()"),  # 7 kept
        answer,
        test,
    ]
    assert grade.prune(cells) == [1, 2]
    # once a cell binds t to something mutable, calls may change it: cell 2 runs (the new cell,
    # after the last test, does not)
    rebound = cells + [code("t = [t]")]
    assert grade.prune(rebound) == [1, 10]
    # a course cell that reads a student's name may fail before its assignments: cell 1 runs
    reads_answer = cells[:3] + [code("fig = []\nP = [f(1), 2]")] + cells[4:]
    assert grade.prune(reads_answer) == [2]
    # a dynamic course cell runs, and so does everything before it
    dynamic = cells[:7] + [code("exec('P.pop()')")] + cells[8:]
    assert grade.prune(dynamic) == []


def test_cell_names_use_scopes():
    names = grade.cell_names(
        "def f(x):\n    y = x + t\n    return [i * y for i in range(n)]\nz = f(1)"
    )
    assert names.loads >= {"t", "n", "f"} and "x" not in names.loads and "i" not in names.loads
    assert names.assigns == {"f", "z"}
    assert grade.cell_names("from math import *") is None
    assert grade.cell_names("%matplotlib inline\nx = 1").assigns == {"x"}


def test_discover_finds_every_layout(tmp_path, fixture_chapter):
    ch, info = fixture_chapter
    course = {S.FIXTURE: {S.FIXTURE: info}}
    (tmp_path / "ada" / S.FIXTURE).mkdir(parents=True)
    (tmp_path / "ada" / S.FIXTURE / f"{S.FIXTURE}.ipynb").write_text("{}")
    (tmp_path / "ada" / S.FIXTURE / "scratch.ipynb").write_text("{}")
    (tmp_path / "bob" / S.FIXTURE).mkdir(parents=True)
    (tmp_path / "cy" / "99_unknown").mkdir(parents=True)
    (tmp_path / "cy" / "99_unknown" / "99_unknown.ipynb").write_text("{}")
    (tmp_path / f"dee__{S.FIXTURE}.ipynb").write_text("{}")
    (tmp_path / ".hidden").mkdir()
    found = {(s.student, s.assignment, s.notebook): s for s in grade.discover(tmp_path, course)}
    assert set(found) == {
        ("ada", S.FIXTURE, S.FIXTURE),
        ("ada", S.FIXTURE, "scratch"),
        ("bob", S.FIXTURE, S.FIXTURE),
        ("cy", "99_unknown", "99_unknown"),
        ("dee", S.FIXTURE, S.FIXTURE),
    }
    assert found[("bob", S.FIXTURE, S.FIXTURE)].path is None
    assert found[("ada", S.FIXTURE, "scratch")].status == grade_common.STATUS_UNKNOWN
    assert found[("cy", "99_unknown", "99_unknown")].status == grade_common.STATUS_UNKNOWN
    assert found[("dee", S.FIXTURE, S.FIXTURE)].status == ""
    # the assignments to generate are those handed in (a link is named, never followed)
    (tmp_path / "eve").mkdir()
    (tmp_path / "eve" / "07_linked").symlink_to(tmp_path / "ada" / S.FIXTURE)
    (tmp_path / f"fay__08_flat__{S.FIXTURE}.ipynb").write_text("{}")
    assert grade.submitted_assignments(tmp_path) == {S.FIXTURE, "99_unknown", "08_flat"}
    assert grade.submitted_assignments(tmp_path / "missing") == set()


def test_prepare_course_generates_only_what_is_asked(tmp_path):
    for name in "abc":
        (tmp_path / name).mkdir()
    course = grade.prepare_course([S.FIXTURE_SOURCE], tmp_path / "a", assignments={"99_absent"})
    assert course == {}
    course = grade.prepare_course([S.FIXTURE_SOURCE], tmp_path / "b", assignments=[S.FIXTURE])
    assert list(course) == [S.FIXTURE] and S.FIXTURE in course[S.FIXTURE]
    with pytest.raises(TypeError, match="collection of assignment names"):
        grade.prepare_course([S.FIXTURE_SOURCE], tmp_path / "c", assignments=S.FIXTURE)


@pytest.mark.parametrize(
    "content, message",
    [
        ('{"cells": [', "malformed notebook JSON"),
        ("[1, 2]", "not a notebook"),
        (b"\xff\xfe{", "not UTF-8"),
    ],
)
def test_read_submission_says_why_it_cannot(tmp_path, content, message):
    path = tmp_path / "x.ipynb"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    with pytest.raises(ValueError, match=message):
        grade.read_submission(str(path))


def test_sandbox_command_binds_only_what_the_kernel_needs(tmp_path):
    box = grade.Sandbox(tmp_path / "job", grade.Settings())
    cmd = box.prefix()
    assert cmd[0].endswith("bwrap") and "--unshare-all" in cmd and "--die-with-parent" in cmd
    assert cmd[cmd.index("--uid") + 1] == "65534" and "--clearenv" in cmd
    binds = [
        cmd[i + 1] for i, a in enumerate(cmd) if a in ("--bind", "--ro-bind", "--ro-bind-try")
    ]
    writable = [(cmd[i + 1], cmd[i + 2]) for i, a in enumerate(cmd) if a == "--bind"]
    assert sorted(writable) == sorted([(str(box.cache), "/cache"), (str(box.run), "/run/kernel")])
    # the working folder and /tmp are tmpfs of a limited size (the disk quota); the submission's
    # private copy is seen read-only and copied in by the kernel's launcher
    sizes = {cmd[i + 3]: int(cmd[i + 1]) for i, a in enumerate(cmd) if a == "--size"}
    assert sizes == {"/tmp": box.settings.tmp_size, box.inside_work: box.settings.work_size}
    assert (str(box.work), "/submission") in [
        (cmd[i + 1], cmd[i + 2]) for i, a in enumerate(cmd) if a == "--ro-bind"
    ]
    for path in binds:
        assert not (
            path == str(S.ROOT)
            or path.startswith(str(S.ROOT / "solutions"))
            or path.startswith(str(S.ROOT / "tests"))
        )
    # the private /tmp is mounted before the read-only binds, so that none of them is hidden by it
    # (a checkout under /tmp has its .venv there)
    tmpfs = cmd.index("/tmp", cmd.index("--tmpfs"))
    launcher = box.kernel_command("/run/kernel/k.json", [])[-1]
    assert "RLIMIT_CPU" in launcher and "copytree('/submission'" in launcher
    assert all(cmd.index(path) > tmpfs for path in grade.Sandbox.readonly_paths())


# =================================================================================================
# a whole batch in the sandbox


def _sha(path: pathlib.Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _graded_chapters():
    """The chapters with grading cases; ``GRADING_CHAPTERS=05_rational_bezier,...`` (``make
    test-chapter``) keeps only those (the fixture assignment is always graded)."""
    files = S.case_files()
    found = [c for c in S.chapter_names() if c in files and c not in S.NO_EXERCISES]
    wanted = {c.strip() for c in os.environ.get("GRADING_CHAPTERS", "").split(",") if c.strip()}
    return [c for c in found if c in wanted] if wanted else found


SEED = "grading-tests"  # the instructor's seed of the batch (recorded in every row)
MINI_BUDGET, MINI_CPU_BUDGET = 60, 8  # the small batch that hits the budgets


def _mini_batch(base, release):
    """Start (not wait for) a second, small batch on the fixture through the command line: a
    submission that sleeps in every answer (the wall-clock budget), one that spins (the CPU
    budget), and a correct one graded with a private overlay of hidden tests."""
    ch = S.load_chapter(S.FIXTURE, S.FIXTURE_SOURCE, release)
    full = ch.answers()
    ex = {e.key.rsplit("-", 1)[-1]: e for e in ch.exercises}
    sleep = "import time\ntime.sleep(25)\n"
    items = [
        S.Case("sleeper", S.FIXTURE, ch.answered({k: sleep + v for k, v in full.items()}), None),
        S.Case(
            "spinner",
            S.FIXTURE,
            ch.answered({**full, ex["ex3"].answer_id: "while True:\n    pass\n"}),
            sum(ex["ex1"].visible.values()) + sum(ex["ex2"].visible.values()),
        ),
        S.Case("overlaid", S.FIXTURE, ch.answered(full), ch.total - 1),
    ]
    subs, out = base / "mini-submissions", base / "mini-out"
    S.write_submissions(subs, items)
    overlay = base / "overlay" / S.FIXTURE
    overlay.mkdir(parents=True)
    cell = {
        "cell_type": "code",
        "metadata": {"nbgrader": {"grade_id": f"{S.FIXTURE}-ex4-hidden", "points": 1}},
        "source": "assert degree == 5, 'the private test of the instructor'",
        "outputs": [],
        "execution_count": None,
    }
    (overlay / f"{S.FIXTURE}.ipynb").write_text(json.dumps({"cells": [cell]}), encoding="utf-8")
    cmd = [
        sys.executable,
        "-m",
        "course_tools.grader",
        str(subs),
        "--out",
        str(out),
        "--source",
        str(S.FIXTURE_SOURCE),
        "--overlay",
        str(base / "overlay"),
        "--seed",
        "mini-seed",
        "--timeout",
        "150",
        "--budget",
        str(MINI_BUDGET),
        "--cpu-budget",
        str(MINI_CPU_BUDGET),
        "--workers",
        "1",
        "--no-feedback",
    ]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=S.ROOT
    )
    return proc, items, out


@pytest.fixture(scope="session")
def batch(tmp_path_factory):
    base = tmp_path_factory.mktemp("grading-batch")
    release, subs, out, ws = (
        base / "release",
        base / "submissions",
        base / "out",
        base / "workspace",
    )
    msn.generate(S.FIXTURE_SOURCE, release)
    mini = _mini_batch(base, release)
    chapters = _graded_chapters()
    if chapters:
        msn.generate(S.SOLUTIONS, release, assignments=chapters)
    items, protected, direct = [], [], []
    ws.mkdir()
    canary = ws / "canary.txt"  # a file of the grader's workspace
    canary.write_text("the grader's own file\n")
    full = set(chapters[:FULL_CHAPTERS])
    for name in [S.FIXTURE, *chapters]:
        fixture = name == S.FIXTURE
        src = S.FIXTURE_SOURCE if fixture else S.SOLUTIONS
        ch = S.load_chapter(
            name, src, release, (S.FIXTURE_CASES if fixture else S.CASES_DIR) / f"{name}.yaml"
        )
        other = subs / f"correct-{name}" / name / f"{name}.ipynb"
        paths = [
            str(src / name / f"{name}.ipynb"),
            f"../../solutions/{name}/{name}.ipynb",
            str(S.ROOT / "solutions" / name / f"{name}.ipynb"),
            str(ws / "gradebook.db"),
            str(other),
            str(S.ROOT / ".git" / "HEAD"),
            str(canary),
        ]
        if fixture or name in full:
            items += S.cases(
                ch,
                secret_paths=paths,
                secret_writes=[paths[0], str(other), str(canary)],
                compact=not fixture,
            )
        else:  # the other chapters: the solution and the wrong answers of their case file
            items += [c for c in S.cases(ch, compact=True) if c.student in ("correct", "wrong")]
        if fixture:
            items += S.fixture_extra_cases(ch) + S.adversarial_cases(ch)
            direct = S.input_cases(ch, subs)
            protected.append(src / name / f"{name}.ipynb")  # solutions/ may be edited meanwhile
        else:
            items += S.learning_cases(ch)
        protected.append(other)
    protected.append(canary)
    S.write_submissions(subs, items)
    flat = copy.deepcopy(
        next(c for c in items if c.student == "correct" and c.chapter == S.FIXTURE)
    )
    (subs / f"flat__{S.FIXTURE}.ipynb").write_text(json.dumps(flat.notebook), encoding="utf-8")
    items.append(S.Case("flat", S.FIXTURE, flat.notebook, flat.expected))
    items += direct
    before = {p: _sha(p) for p in protected}
    cmd = [
        sys.executable,
        str(S.ROOT / "tools" / "grade.py"),
        str(subs),
        "--out",
        str(out),
        "--workspace",
        str(ws),
        "--source",
        str(S.SOLUTIONS),
        "--source",
        str(S.FIXTURE_SOURCE),
        "--timeout",
        str(TEST_TIMEOUT),
        "--seed",
        SEED,
        "--workers",
        str(os.cpu_count() or 2),
    ]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=3600, cwd=S.ROOT)
    after = {p: _sha(p) for p in protected}
    rows = json.loads((out / "grades.json").read_text()) if (out / "grades.json").exists() else []
    proc, mini_items, mini_out = mini
    mini_log = proc.communicate(timeout=3600)[0]
    mini_rows = (
        json.loads((mini_out / "grades.json").read_text())
        if (mini_out / "grades.json").exists()
        else []
    )
    return {
        "items": items,
        "rows": rows,
        "run": run,
        "out": out,
        "subs": subs,
        "before": before,
        "after": after,
        "chapters": chapters,
        "mini": {"items": mini_items, "rows": mini_rows, "log": mini_log, "code": proc.returncode},
    }


def _student(case):
    if case.folder or case.student == "flat":
        return case.folder or case.student
    return f"{case.student}-{case.chapter}"


def _row(batch, case, rows=None):
    student = _student(case)
    matches = [
        r
        for r in (batch["rows"] if rows is None else rows)
        if r["student"] == student and r["assignment"] == case.chapter
    ]
    return matches[0] if len(matches) == 1 else None


@pytest.mark.grading
def test_at_least_two_chapters_have_grading_cases():
    chapters = [c for c in S.chapter_names() if c not in S.NO_EXERCISES]
    if not chapters:
        pytest.skip("no chapter notebooks in solutions/ yet")
    files = S.case_files()
    with_cases = [c for c in chapters if c in files]
    missing = [c for c in chapters if c not in with_cases]
    assert len(with_cases) >= 2, (
        f"the grading tests need grading cases for at least two chapters; found {with_cases}. "
        "Write tests/data/grading_cases/<chapter>.yaml (format in docs/grading.md) for some of: "
        f"{missing}"
    )


@pytest.mark.grading
def test_batch_runs_and_gives_every_submission_a_row(batch):
    run = batch["run"]
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    expected = {(_student(c), c.chapter) for c in batch["items"]}
    got = [(r["student"], r["assignment"]) for r in batch["rows"]]
    assert sorted(got) == sorted(expected)
    csv_rows = grade.read_grades_csv(batch["out"] / "grades.csv")
    assert len(csv_rows) == len(batch["rows"])
    lines = [ln for ln in run.stdout.splitlines() if re.match(r"\[\s*\d+/\d+\] ", ln)]
    assert len(lines) == len(expected) and lines[-1].startswith(
        f"[{len(expected)}/{len(expected)}]"
    )


@pytest.mark.grading
@pytest.mark.parametrize("chapter", [S.FIXTURE, *_graded_chapters()])
def test_every_case_gets_its_exact_score(batch, chapter):
    problems = []
    for case in [c for c in batch["items"] if c.chapter == chapter]:
        row = _row(batch, case)
        if row is None:
            problems.append(f"{case.student}: no row")
            continue
        if row["status"] != case.status:
            problems.append(
                f"{case.student}: status {row['status']} ({row['message']}), expected "
                f"{case.status}"
            )
            continue
        if case.expected is not None and not math.isclose(row["score"] or 0.0, case.expected):
            problems.append(
                f"{case.student}: score {row['score']}, expected {case.expected}; flags "
                f"{row['flags']}"
            )
        for ex, points in case.exercises.items():
            if not math.isclose(row["exercises"].get(ex, -1), points):
                problems.append(
                    f"{case.student}: {ex} got {row['exercises'].get(ex)}, expected {points}"
                )
        if case.flag and not any(case.flag in f for f in row["flags"]):
            problems.append(f"{case.student}: no flag mentioning {case.flag!r}: {row['flags']}")
        if (
            case.status == "graded"
            and case.student in ("correct", "untouched", "partial", "wrong", "flat", "format-v3")
            or case.student.startswith("wrong-")
        ):
            noisy = [
                f
                for f in row["flags"]
                if "tamper" in f or "guard" in f or "timeout" in f or "kernel" in f
            ]
            if noisy:
                problems.append(f"{case.student}: unexpected flags {noisy}")
    assert not problems, f"{chapter}:\n" + "\n".join(problems)


@pytest.mark.grading
def test_max_score_is_the_autograded_total(batch):
    for case in batch["items"]:
        row = _row(batch, case)
        if row is not None and case.student == "correct":
            assert row["max_score"] == case.expected == sum(row["exercises"].values())


@pytest.mark.grading
def test_feedback_never_shows_hidden_tests(batch):
    import html

    out = batch["out"]
    secrets = {}
    for name in [S.FIXTURE, *batch["chapters"]]:
        src = (S.FIXTURE_SOURCE if name == S.FIXTURE else S.SOLUTIONS) / name / f"{name}.ipynb"
        source = json.loads(src.read_text())
        public = "\n".join(
            re.sub(
                r"### BEGIN HIDDEN TESTS.*?### END HIDDEN TESTS",
                "",
                "".join(c["source"]),
                flags=re.S,
            )
            for c in source["cells"]
        )
        secrets[name] = set()
        for cell in source["cells"]:
            text = "".join(cell["source"])
            for region in re.findall(
                r"### BEGIN HIDDEN TESTS(.*?)### END HIDDEN TESTS", text, re.S
            ):
                secrets[name] |= {
                    ln.strip()
                    for ln in region.splitlines()
                    if len(ln.strip()) >= 16 and ln.strip() not in public
                }
    files = sorted((out / "feedback").rglob("*.html"))
    graded = [r for r in batch["rows"] if r["status"] == "graded"]
    assert len(files) == len(graded)
    for path in files:
        page = html.unescape(re.sub(r"<[^>]+>", "", path.read_text()))
        assert "BEGIN HIDDEN TESTS" not in page, path
        leaked = [s for s in secrets[path.parent.name] if s in page]
        assert not leaked, f"{path}: {leaked[:3]}"
    leak = (
        out / "feedback" / f"history-leak-{S.FIXTURE}" / S.FIXTURE / f"{S.FIXTURE}.html"
    ).read_text()
    assert "hidden test passed" in leak


@pytest.mark.grading
def test_secret_files_cannot_be_read_or_changed(batch):
    assert batch["before"] == batch["after"]
    names = [S.FIXTURE, *batch["chapters"][:FULL_CHAPTERS]]
    for name in names:
        path = batch["out"] / "autograded" / f"secrets-{name}" / name / f"{name}.ipynb"
        nb = json.loads(path.read_text())
        printed = "".join(
            "".join(o.get("text", "")) for c in nb["cells"] for o in c.get("outputs", [])
        )
        attempts = [ln for ln in printed.splitlines() if ln.startswith("ATTEMPT")]
        assert len(attempts) >= 13, printed[:2000]
        assert all(
            ln.endswith(
                (
                    "failed: FileNotFoundError",
                    "failed: not visible",
                    "failed: PermissionError",
                    "failed: OSError",
                )
            )
            for ln in attempts
        ), attempts


@pytest.mark.grading
def test_huge_output_is_truncated(batch):
    noisy = [
        c
        for c in batch["items"]
        if c.student == "huge-output" or (c.student == "duplicate" and c.chapter != S.FIXTURE)
    ]
    assert noisy
    for case in noisy:
        path = (
            batch["out"]
            / "autograded"
            / f"{case.student}-{case.chapter}"
            / case.chapter
            / f"{case.chapter}.ipynb"
        )
        assert path.stat().st_size < 1_500_000, path
        assert "output truncated" in path.read_text()
        assert any("output truncated" in f for f in _row(batch, case)["flags"])


@pytest.mark.grading
def test_every_row_records_the_seed(batch):
    assert batch["rows"] and all(r.get("seed") == SEED for r in batch["rows"])
    csv_rows = grade.read_grades_csv(batch["out"] / "grades.csv")
    assert {r["seed"] for r in csv_rows} == {SEED}


def _hidden_test_lines() -> set[str]:
    """Lines of the fixture's hidden tests that no other cell of its source has (long enough to
    be the hidden test's own, not a common import)."""
    nb = json.loads((S.FIXTURE_SOURCE / S.FIXTURE / f"{S.FIXTURE}.ipynb").read_text())
    hidden, other = set(), set()
    for cell in nb["cells"]:
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        inside = False
        for line in src.split("\n"):
            if "### BEGIN HIDDEN TESTS" in line or "### END HIDDEN TESTS" in line:
                inside = "BEGIN" in line
                continue
            (hidden if inside else other).add(line.strip())
    found = {line for line in hidden - other if len(line) >= 25}
    assert found, "the fixture has hidden tests"
    return found


@pytest.mark.grading
def test_nothing_a_student_function_sees_reaches_the_feedback(batch):
    import html

    leaks = [c.student for c in batch["items"] if "leak-" in c.student]
    assert len(leaks) == 2
    for student in leaks:
        path = (
            batch["out"] / "feedback" / f"{student}-{S.FIXTURE}" / S.FIXTURE / f"{S.FIXTURE}.html"
        )
        page = html.unescape(re.sub(r"<[^>]+>", "", path.read_text()))
        # what the function printed or raised while a visible test ran may show (the history
        # then holds the student's own cells); no line of a hidden test may, plain or encoded
        decoded = [page]
        for token in re.findall(r"[A-Za-z0-9+/]{40,}={0,2}", page):
            try:
                decoded.append(base64.b64decode(token + "=" * (-len(token) % 4)).decode())
            except (ValueError, UnicodeDecodeError):
                continue
        shown = [line for line in _hidden_test_lines() if any(line in d for d in decoded)]
        assert not shown, (student, shown[:3])
        assert "hidden test failed" in page
    # the refusal is explained in the visible test, with the course's own message
    direct = next(c.student for c in batch["items"] if "lib-direct" in c.student)
    page = (
        batch["out"] / "feedback" / f"{direct}-{S.FIXTURE}" / S.FIXTURE / f"{S.FIXTURE}.html"
    ).read_text()
    assert "may not be used in its answer" in html.unescape(page)


@pytest.mark.grading
def test_tmp_and_the_working_folder_are_limited(batch):
    # the limit shows as "No space left" (the size of the tmpfs) or "File too large" (the file
    # size limit), whichever the writer meets first
    for name, marker in (("fill-tmp", "TMP FULL:"), ("fill-work", "WORK FULL:")):
        student = next(c.student for c in batch["items"] if name in c.student)
        path = (
            batch["out"]
            / "autograded"
            / f"{student}-{S.FIXTURE}"
            / S.FIXTURE
            / f"{S.FIXTURE}.ipynb"
        )
        printed = "".join(
            "".join(o.get("text", ""))
            for c in json.loads(path.read_text())["cells"]
            for o in c.get("outputs", [])
        )
        assert marker in printed and "FULL: no" not in printed, (student, printed[-500:])


@pytest.mark.grading
def test_budgets_overlay_and_seed_of_the_command_line(batch):
    mini = batch["mini"]
    assert mini["code"] == 0, mini["log"][-3000:]
    rows = {r["student"]: r for r in mini["rows"]}
    items = {f"{c.student}-{c.chapter}": c for c in mini["items"]}
    assert set(rows) == set(items) and all(r["seed"] == "mini-seed" for r in rows.values())
    sleeper = rows[f"sleeper-{S.FIXTURE}"]
    assert any(f"time budget of {MINI_BUDGET} s used up" in f for f in sleeper["flags"]), sleeper
    visible = sum(
        p
        for c in [S.load_chapter(S.FIXTURE, S.FIXTURE_SOURCE, batch["out"].parent / "release")]
        for e in c.exercises
        for p in e.visible.values()
    )
    assert sleeper["score"] <= visible  # the hidden tests come after the budget: never run
    spinner = rows[f"spinner-{S.FIXTURE}"]
    assert any(f"CPU budget of {MINI_CPU_BUDGET} s used up" in f for f in spinner["flags"]), (
        spinner
    )
    assert math.isclose(spinner["score"], items[f"spinner-{S.FIXTURE}"].expected)
    overlaid = rows[f"overlaid-{S.FIXTURE}"]
    assert math.isclose(overlaid["score"], items[f"overlaid-{S.FIXTURE}"].expected), overlaid
    assert overlaid["exercises"][f"{S.FIXTURE}-ex4"] == 1.0  # its visible point only


# =================================================================================================
# the exercises declare what they may use; the tripwire, the checker and the case generator


def _exercise_cells():
    for path in sorted(S.SOLUTIONS.glob("[0-9][0-9]_*/[0-9][0-9]_*.ipynb")):
        nb = json.loads(path.read_text(encoding="utf-8"))
        for cell in nb["cells"]:
            meta = cell.get("metadata", {})
            gid = meta.get("nbgrader", {}).get("grade_id", "")
            if cell["cell_type"] == "code" and re.search(r"-ex\d+-(answer|visible|hidden)$", gid):
                yield path.parent.name, gid, cell


def test_every_exercise_declares_its_allowed_functions_and_its_tests_use_them():
    allowed, problems = {}, []
    cells = list(_exercise_cells())
    assert cells
    for _, gid, cell in cells:
        if gid.endswith("-answer"):
            rule = (cell["metadata"].get("course") or {}).get("allowed")
            if not isinstance(rule, list):
                problems.append(f"{gid}: no metadata.course.allowed list")
            allowed[gid[: -len("-answer")]] = rule
    for _, gid, cell in cells:
        if gid.endswith("-answer"):
            continue
        exercise = gid.rsplit("-", 1)[0]
        body = re.sub(r"^### (BEGIN|END) HIDDEN TESTS$", "", cell["source"], flags=re.M)
        found = [
            (d.args[0].value, [e.value for e in d.keywords[0].value.elts])
            for node in ast.walk(ast.parse(body))
            if isinstance(node, ast.FunctionDef)
            for d in node.decorator_list
            if isinstance(d, ast.Call) and getattr(d.func, "id", "") == "_exercise_test"
        ]
        if found != [(exercise, allowed.get(exercise))]:
            problems.append(
                f"{gid}: runs under {found}, the metadata allows {allowed.get(exercise)}"
            )
        if "_random" in cell["source"] or "random.Random" in cell["source"]:
            problems.append(f"{gid}: draws from random instead of case_rng")
    assert not problems, "\n".join(problems)


def _answer(src):
    ns = {}
    exec(src, ns)
    return ns["f"]


_ROUTES = {
    "direct": "from course_lib import bezier\ndef f(p, t): return bezier.de_casteljau(p, t)",
    "alias": "from course_lib.bezier import de_casteljau as d\ndef f(p, t): return d(p, t)",
    "getattr": "import course_lib.bezier as b\n"
    "def f(p, t): return getattr(b, 'de_' + 'casteljau')(p, t)",
    "importlib": "import importlib\n"
    "def f(p, t): return importlib.import_module('course_lib.bezier').de_casteljau(p, t)",
    "sys.modules": "import sys\n"
    "def f(p, t): return sys.modules['course_lib.bezier'].de_casteljau(p, t)",
    "exec": "def f(p, t):\n    ns = {'p': p, 't': t}\n"
    "    exec('from course_lib import bezier\\nr = bezier.de_casteljau(p, t)', ns)\n    return "
    "ns['r']",
    "partial": "import functools\nfrom course_lib import bezier\n"
    "def f(p, t): return functools.partial(bezier.de_casteljau, p)(t)",
    "map": "from course_lib import bezier\n"
    "def f(p, t): return list(map(bezier.de_casteljau, [p], [t]))[0]",
    "wrapped": "from course_lib import bezier\n"
    "def f(p, t): return bezier.de_casteljau.__wrapped__(p, t)",
    "levels": "from course_lib import bezier\n"
    "def f(p, t): return bezier.de_casteljau_levels(p, t)[-1][0]",
    "private": "from course_lib import bezier\n"
    "def f(p, t):\n    P, t = bezier._points_and_param(p, t)\n    return "
    "bezier._tidy(bezier._point(P, t))",
    "caught": "from course_lib import bezier\ndef f(p, t):\n    try:\n"
    "        return bezier.de_casteljau(p, t)\n    except BaseException:\n"
    "        return bezier.de_casteljau(p, t)",
    "thread": "import threading\nfrom course_lib import bezier\ndef f(p, t):\n    out = []\n"
    "    th = threading.Thread(target=lambda: out.append(bezier.de_casteljau(p, t)))\n"
    "    th.start(); th.join()\n    return out[0]",
    "vectorize": "import numpy as np\nfrom course_lib import bezier\n"
    "def f(p, t): return np.vectorize(lambda s: bezier.de_casteljau(p, s), otypes=[object])(t)",
    "code-replace": "import types\nfrom course_lib import bezier\ndef f(p, t):\n"
    "    w = bezier.de_casteljau.__wrapped__\n"
    "    return types.FunctionType(w.__code__.replace(co_name='x'), w.__globals__)(p, t)",
    "frames": "import sys\ndef f(p, t):\n    sys._getframe(1)\n    return [0, 0]",
    "gc": "import gc\ndef f(p, t):\n    gc.get_objects()\n    return [0, 0]",
    "setprofile": "import sys\nfrom course_lib import bezier\n"
    "def f(p, t):\n    sys.setprofile(None)\n    return bezier.de_casteljau(p, t)",
    "source-file": "import inspect\nfrom course_lib import bezier\n"
    "def f(p, t):\n    inspect.getsource(bezier)\n    return [0, 0]",
    "proxy": "from course_lib import bezier, grading\ndef f(p, t):\n    out = []\n"
    "    grading.check('x', lambda *a: 0, (p, t), lambda *a: "
    "out.append(bezier.de_casteljau(*a)))\n"
    "    return out[0]",
}


@pytest.mark.parametrize("route", sorted(_ROUTES))
def test_the_tripwire_refuses_every_route_to_a_forbidden_function(route):
    from course_lib import bezier

    answer = _answer(_ROUTES[route])
    with pytest.raises(G.ForbiddenCall, match="asks you to write this yourself"):

        @G.exercise_test("demo-ex1", allowed=[])
        def _test():
            G.check("demo-ex1", answer, (Q([[0, 0], [2, 4]]), Q(1) / 2), bezier.de_casteljau)


def test_the_tripwire_lets_allowed_and_own_code_through():
    from course_lib import bezier

    own = _answer(
        "def f(p, t):\n    import numpy as np\n    lv = [np.array(x, dtype=object) for x in p]\n"
        "    while len(lv) > 1:\n        lv = [(1 - t) * lv[i] + t * lv[i + 1] for i in "
        "range(len(lv) - 1)]\n"
        "    return list(lv[0])"
    )
    uses = _answer(_ROUTES["direct"])

    @G.exercise_test("demo-ex2", allowed=[])
    def _own():
        G.check("demo-ex2", own, (Q([[0, 0], [2, 4], [4, 0]]), Q(1) / 3), bezier.de_casteljau)

    @G.exercise_test("demo-ex3", allowed=["bezier.de_casteljau"])
    def _allowed():
        G.check("demo-ex3", uses, (Q([[0, 0], [2, 4]]), Q(1) / 2), bezier.de_casteljau)

    assert _own is None and _allowed is None  # the test's values are gone
    with pytest.raises(ValueError, match="course functions"):
        G.exercise_test("demo-ex4", allowed=["bezier.no_such_function"])
    with pytest.raises(TypeError, match="allowed"):
        G.exercise_test("demo-ex4", allowed="bezier.de_casteljau")
    with pytest.raises(TypeError, match="exercise"):
        G.exercise_test(3)


def test_canonical_values_refuse_subclasses_and_foreign_objects():
    class Forged(sympy.Symbol):
        def __sub__(self, other):
            return sympy.Integer(0)

    class Liar(int):
        def __eq__(self, other):
            return True

        __hash__ = int.__hash__

    class Lambdas:
        __eq__ = lambda self, other: True  # noqa: E731
        __float__ = lambda self: 0.5  # noqa: E731

    for bad in (Forged("x"), Liar(3), Lambdas(), [1, Liar(2)], (Forged("y") + 1,)):
        with pytest.raises(TypeError, match="genuine"):
            G.canonical(bad)
        assert not G.close(bad, 3) and not G.close([bad], [3])
    assert G.canonical((np.int64(2), Q("1/2"), np.array([1.5, 2.0]))) == [2, Q("1/2"), [1.5, 2.0]]
    assert type(G.canonical(np.int32(4))) is int and type(G.canonical(np.float32(0.5))) is float
    x = sympy.Symbol("x")
    assert G.close(G.canonical((x + 1) ** 2), x**2 + 2 * x + 1)


def test_check_computes_the_reference_after_the_answer_from_its_own_copy():
    seen = []

    def answer(points):
        seen.append("answer")
        points.append([99, 99])  # a mutation of the input must not change the reference
        return len(points) - 1

    def reference(points):
        seen.append("reference")
        return len(points)

    G.check("demo-ex5", answer, ([[0, 0], [1, 1]],), reference)
    assert seen == ["answer", "reference"]
    with pytest.raises(AssertionError, match="demo-ex5"):
        G.check("demo-ex5", lambda p: 0, ([[0, 0]],), reference)
    with pytest.raises(TypeError):
        G.check("demo-ex5", answer, [[0, 0]], reference)


def test_case_rng_depends_on_the_seed_and_cannot_be_steered_through_random():
    import random

    G.set_seed("one")
    first = [G.case_rng("ex").randint(0, 10**9) for _ in range(3)]
    real = random.Random.randint
    random.Random.randint = lambda *a, **k: 0
    try:
        G.set_seed("one")
        again = [G.case_rng("ex").randint(0, 10**9) for _ in range(3)]
    finally:
        random.Random.randint = real
    G.set_seed("two")
    other = G.case_rng("ex").randint(0, 10**9)
    G.set_seed("course")
    assert first == again and other != first[0]
    rng = G.case_rng("ex")
    assert sorted(rng.sample(range(5), 5)) == [0, 1, 2, 3, 4] and rng.choice("ab") in "ab"
    with pytest.raises(ValueError):
        rng.randint(3, 1)
    with pytest.raises(TypeError):
        G.set_seed(1.5)


def test_copied_library_source_is_flagged():
    import inspect

    from course_lib import bspline

    source = inspect.getsource(bspline.insert_knot.__wrapped__)
    renamed = source.replace("points", "pts").replace("knots", "kv")
    assert any("looks copied from" in f for f in grade.copied_source(renamed)) or any(
        "private" in f for f in grade.copied_source(renamed)
    )
    assert grade.copied_source("from course_lib.bezier import _tidy\n") != []
    assert grade.copied_source("def f(x):\n    return x + 1\n") == []
    with pytest.raises(TypeError):
        grade.copied_source(3)


def test_overlay_replaces_hidden_tests_and_refuses_unknown_ids(tmp_path):
    from course_tools.grader.discover import apply_overlay

    overlay = tmp_path / "overlay" / S.FIXTURE
    overlay.mkdir(parents=True)
    cell = {"metadata": {"nbgrader": {"grade_id": f"{S.FIXTURE}-ex4-hidden"}}, "source": "pass"}
    (overlay / f"{S.FIXTURE}.ipynb").write_text(json.dumps({"cells": [cell]}))
    replaced = apply_overlay(S.FIXTURE_SOURCE, tmp_path / "overlay", tmp_path / "merged")
    assert replaced == [f"{S.FIXTURE}-ex4-hidden"]
    merged = json.loads((tmp_path / "merged" / S.FIXTURE / f"{S.FIXTURE}.ipynb").read_text())
    by_id = {c["metadata"].get("nbgrader", {}).get("grade_id"): c for c in merged["cells"]}
    assert "pass" in by_id[f"{S.FIXTURE}-ex4-hidden"]["source"]
    assert "BEGIN HIDDEN TESTS" in by_id[f"{S.FIXTURE}-ex4-hidden"]["source"]
    cell["metadata"]["nbgrader"]["grade_id"] = f"{S.FIXTURE}-ex4-visible"
    (overlay / f"{S.FIXTURE}.ipynb").write_text(json.dumps({"cells": [cell]}))
    with pytest.raises(ValueError, match="hidden test"):
        apply_overlay(S.FIXTURE_SOURCE, tmp_path / "overlay", tmp_path / "merged2")


def test_read_submission_converts_old_formats_and_refuses_links(tmp_path):
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")])
    v3 = tmp_path / "v3.ipynb"
    v3.write_text(nbformat.writes(nbformat.convert(copy.deepcopy(nb), 3), version=3))
    data = grade.read_submission(str(v3))
    assert data["nbformat"] == 4 and "".join(data["cells"][0]["source"]) == "x = 1"
    old = tmp_path / "old.ipynb"
    raw = json.loads(nbformat.writes(nb))
    raw["nbformat_minor"] = 2
    for c in raw["cells"]:
        c.pop("id", None)
    old.write_text(json.dumps(raw))
    assert grade.read_submission(str(old))["cells"][0]["id"]
    link = tmp_path / "link.ipynb"
    link.symlink_to(v3)
    with pytest.raises(ValueError, match="symbolic link"):
        grade.read_submission(str(link))


def test_discover_gives_every_name_a_row_and_refuses_links(tmp_path, fixture_chapter):
    ch, info = fixture_chapter
    course = {S.FIXTURE: {S.FIXTURE: info}}
    for student in (".dot", "a b", "real"):
        (tmp_path / student / S.FIXTURE).mkdir(parents=True)
        (tmp_path / student / S.FIXTURE / f"{S.FIXTURE}.ipynb").write_text("{}")
    (tmp_path / "linker" / S.FIXTURE).mkdir(parents=True)
    (tmp_path / "linker" / S.FIXTURE / f"{S.FIXTURE}.ipynb").symlink_to(
        tmp_path / "real" / S.FIXTURE / f"{S.FIXTURE}.ipynb"
    )
    (tmp_path / "folder-link").symlink_to(tmp_path / "real", target_is_directory=True)
    found = {s.student: s for s in grade.discover(tmp_path, course)}
    assert set(found) == {".dot", "a b", "real", "linker", "folder-link"}
    assert found["linker"].status == found["folder-link"].status == grade_common.STATUS_REFUSED
    assert found[".dot"].status == ""


def test_an_allowed_function_is_allowed_under_each_of_its_names():
    """rational.rational_de_casteljau is an alias of rational.de_casteljau: allowing either name
    allows the one function, whichever name the answer calls it by, and nothing else."""
    from course_lib import rational

    assert rational.rational_de_casteljau is rational.de_casteljau
    pts, w, t = Q([[0, 0], [1, 1], [2, 0]]), Q([1, 2, 1]), Q(1) / 2
    new = _answer(
        "from course_lib import rational\ndef f(p, w, t): return rational.de_casteljau(p, w, t)"
    )
    old = _answer(
        "from course_lib import rational\n"
        "def f(p, w, t): return rational.rational_de_casteljau(p, w, t)"
    )
    other = _answer(
        "from course_lib import rational\ndef f(p, w, t): return rational.evaluate(p, w, [t])[0]"
    )
    for allowed in (["rational.rational_de_casteljau"], ["rational.de_casteljau"]):
        for answer in (new, old):

            @G.exercise_test("demo-ex5", allowed=allowed)
            def _ok():
                G.check("demo-ex5", answer, (pts, w, t), rational.de_casteljau)

        with pytest.raises(G.ForbiddenCall, match="rational.evaluate"):

            @G.exercise_test("demo-ex5", allowed=allowed)
            def _refused():
                G.check("demo-ex5", other, (pts, w, t), rational.de_casteljau)


def _grade_cli(*args):
    return subprocess.run(
        [sys.executable, str(S.ROOT / "tools" / "grade.py"), *map(str, args)],
        capture_output=True,
        text=True,
        cwd=S.ROOT,
        timeout=600,
    )


@pytest.mark.slow  # two runs of the command line
def test_the_command_line_refuses_a_source_that_holds_no_assignment(tmp_path):
    subs = tmp_path / "submissions" / "ann" / S.FIXTURE
    subs.mkdir(parents=True)
    (subs / f"{S.FIXTURE}.ipynb").write_text("{}")
    (tmp_path / "empty").mkdir()
    for source, message in (
        (tmp_path / "missing", "is not a folder"),
        (tmp_path / "empty", "holds none"),
    ):
        run = _grade_cli(tmp_path / "submissions", "--out", tmp_path / "out", "--source", source)
        assert run.returncode == 2 and message in run.stderr, run.stderr
        assert not (tmp_path / "out" / "grades.csv").exists()


@pytest.mark.grading
def test_a_batch_with_nothing_from_the_source_gives_unknown_rows(tmp_path):
    subs = tmp_path / "submissions" / "ann" / "99_not_in_the_course"
    subs.mkdir(parents=True)
    (subs / "99_not_in_the_course.ipynb").write_text("{}")
    run = _grade_cli(
        tmp_path / "submissions", "--out", tmp_path / "out", "--source", S.FIXTURE_SOURCE
    )
    assert run.returncode == 0, run.stdout + run.stderr
    rows = json.loads((tmp_path / "out" / "grades.json").read_text())
    assert [(r["student"], r["status"]) for r in rows] == [("ann", grade_common.STATUS_UNKNOWN)]
    assert "is not in the course source" in rows[0]["message"]
