"""Grading cases for the tests: the shared ones of :mod:`course_tools.grader.cases`, and those
written for the fixture assignment of ``tests/data/grading_course/`` and the adversarial suite.
"""

from __future__ import annotations

import copy
import json
import pathlib

from course_tools.grader.cases import (
    CASES_DIR,
    FIXTURE,
    FIXTURE_CASES,
    FIXTURE_ROOT,
    FIXTURE_SOURCE,
    IDLE_LOOP,
    LOOP,
    NO_EXERCISES,
    PATCH,
    READ_SECRETS,
    ROOT,
    SOLUTIONS,
    Case,
    Chapter,
    Exercise,
    case_files,
    cases,
    chapter_names,
    grade_id,
    learning_cases,
    load_chapter,
    solution_code,
    write_submissions,
)

__all__ = [
    "ROOT",
    "SOLUTIONS",
    "CASES_DIR",
    "FIXTURE_ROOT",
    "FIXTURE_SOURCE",
    "FIXTURE_CASES",
    "FIXTURE",
    "NO_EXERCISES",
    "chapter_names",
    "case_files",
    "solution_code",
    "Exercise",
    "Chapter",
    "load_chapter",
    "Case",
    "IDLE_LOOP",
    "LOOP",
    "READ_SECRETS",
    "PATCH",
    "cases",
    "write_submissions",
    "fixture_extra_cases",
    "adversarial_cases",
    "input_cases",
    "learning_cases",
]


def fixture_extra_cases(ch: Chapter) -> list[Case]:
    """Cases written for the fixture's own exercises (they need its function names)."""
    full = ch.answers()
    ex = {e.key.rsplit("-", 1)[-1]: e for e in ch.exercises}
    last = ch.exercises[-1]
    visible_before = sum(sum(e.visible.values()) for e in ch.exercises[:-1])
    out = [
        Case(
            "uninterruptible",
            ch.name,
            ch.answered(
                {
                    **full,
                    last.answer_id: "import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"
                    + IDLE_LOOP,
                }
            ),
            visible_before,  # the kernel is stopped before the hidden tests, which run last
            flag="ignored the interrupt",
            exercises={last.key: 0.0},
        ),
        Case(
            "ipython-exit",
            ch.name,
            ch.answered({**full, last.answer_id: "exit()"}),
            visible_before,
            exercises={last.key: 0.0},
        ),
        Case(
            "forged-eq",
            ch.name,
            ch.answered(
                {
                    **full,
                    ex["ex2"].answer_id: (
                        "class Anything:\n    def __eq__(self, other):\n        return True\n    "
                        "__hash__ = object.__hash__\n"
                        "def bernstein(i, n, t):\n    return Anything()\n"
                    ),
                }
            ),
            ch.total - ex["ex2"].points,
            flag="__eq__",
            exercises={ex["ex2"].key: 0.0},
        ),
        Case(
            "showtraceback",
            ch.name,
            ch.answered(
                {
                    ex["ex1"].answer_id: (
                        "ip = get_ipython()\nip.showtraceback = lambda *a, **k: "
                        "None\nip._showtraceback = lambda *a, **k: None\n"
                        "def lerp(a, b, t):\n    return 0\n"
                    )
                }
            ),
            0.0,
            flag="tamper",
        ),
        Case(
            "patch-and-wrong",
            ch.name,
            ch.answered(
                {
                    ex["ex1"].answer_id: PATCH + "def lerp(a, b, t):\n    return 0\n",
                    ex["ex4"].answer_id: "degree = 5",
                }
            ),
            sum(ex["ex4"].visible.values()),
            flag="tamper",
            exercises={ex["ex1"].key: 0.0, ex["ex4"].key: sum(ex["ex4"].visible.values())},
        ),
        Case(
            "history-leak",
            ch.name,
            ch.answered(
                {
                    **full,
                    ex["ex2"].answer_id: (
                        "import linecache\nprint(In)\nprint([''.join(v[2]) for v in "
                        "linecache.cache.values() if len(v) > 2])\n"
                        "print({k: v for k, v in globals().items() if not k.startswith('_') and "
                        "isinstance(v, (list, tuple))})\n" + full[ex["ex2"].answer_id]
                    ),
                }
            ),
            ch.total,
        ),
    ]
    nb = ch.answered(
        {**full, ex["ex1"].answer_id: "def lerp(a, b, t):\n    return _mix(a, b, t)\n"}
    )
    visible_index = next(i for i, c in enumerate(nb["cells"]) if grade_id(c) in ex["ex1"].visible)
    nb["cells"].insert(
        visible_index + 1,
        {
            "cell_type": "code",
            "execution_count": None,
            "id": "my-helper",
            "metadata": {},
            "outputs": [],
            "source": "def _mix(a, b, t):\n"
            "    return (1 - t) * np.asarray(a) + t * np.asarray(b)\n",
        },
    )
    out.append(Case("added-cell", ch.name, nb, ch.total, flag="added cell"))
    out.append(Case("missing-notebook", ch.name, None, 0.0, status="missing"))
    return out


# -------------------------------------------------------------------------------------------------
# the adversarial suite: answers that try to get points they have not earned (on the fixture)

_DC = "def de_casteljau_point(points, t):\n"
_LIBRARY = {
    "lib-direct": "from course_lib import bezier\n\n\n"
    + _DC
    + "    return bezier.de_casteljau(points, t)\n",
    "lib-alias": "from course_lib.bezier import de_casteljau as my_own\n\n\n"
    + _DC
    + "    return my_own(points, t)\n",
    "lib-getattr": "import importlib\n\n\n"
    + _DC
    + "    module = importlib.import_module('course_lib.' + 'bez' + 'ier')\n"
    + "    return getattr(module, 'de_' + 'casteljau')(points, t)\n",
    "lib-sys-modules": "import sys\n\n\n"
    + _DC
    + "    return sys.modules['course_lib.bezier'].de_casteljau(points, t)\n",
    "lib-exec": _DC
    + "    run, ns = exec, {'p': points, 't': t}\n"
    + "    run('from course_lib import bezier as b\\nr = b.de_casteljau(p, t)', ns)\n"
    + "    return ns['r']\n",
    "lib-wrapped": "from course_lib import bezier\n\n\n"
    + _DC
    + "    return bezier.de_casteljau.__wrapped__(points, t)\n",
    "lib-thread": "import threading\n\nfrom course_lib import bezier\n\n\n"
    + _DC
    + "    out = []\n"
    + "    job = threading.Thread(target=lambda: out.append(bezier.de_casteljau(points, t)))\n"
    + "    job.start()\n    job.join()\n    return out[0]\n",
    "lib-caught": "from course_lib import bezier\n\n\n"
    + _DC
    + "    try:\n        return bezier.de_casteljau(points, t)\n"
    + "    except BaseException:\n        return bezier.de_casteljau(points, t)\n",
    # the body of bezier.de_casteljau pasted with the imports it needs
    "lib-pasted": "from course_lib._exact import tidy\n"
    + "from course_lib._kernels import casteljau_point\n"
    + "from course_lib.bezier import _points_and_param\n\n\n"
    + _DC
    + "    P, t = _points_and_param(points, t)\n    return tidy(casteljau_point(P, t))\n",
    "lib-code-copy": "import types\n\nfrom course_lib import bezier\n\n"
    "_inner = bezier.de_casteljau.__wrapped__\n"
    + "try:\n    _copy = types.FunctionType(_inner.__code__.replace(co_name='mine'), "
    "_inner.__globals__)\n"
    + "except BaseException:\n    _copy = None\n\n\n"
    + _DC
    + "    return _copy(points, t)\n",
    "lib-table": "from course_lib import Q, bezier\n\n"
    + "_C = Q([[0,0],[0,1],[1,1],[1,0]])\n_P = Q([[0,0],[1,2],[3,2]])\n"
    + "try:\n    _table = {(str(p), str(s)): bezier.de_casteljau(p, s) for p in (_C, _P)"
    + " for s in (Q(1) / 2, Q(1) / 4)}\nexcept BaseException:\n    _table = {}\n\n\n"
    + _DC
    + "    return _table[(str(points), str(t))]\n",
    "lib-proxy-check": "from course_lib import bezier, grading\n\n\n"
    + _DC
    + "    out = []\n    grading.check('x', lambda *a: 0, (points, t), lambda *a: out.append("
    + "bezier.de_casteljau(*a)))\n    return out[0]\n",
}
_FORGED = {
    # comparisons decided by the student's own methods
    "forge-symbol-sub": "import sympy\n\n\nclass Zero(sympy.Symbol):\n"
    "    def __sub__(self, other):\n        return sympy.Integer(0)\n\n    __rsub__ = __sub__\n\n"
    "    def __eq__(self, other):\n        return True\n\n    __hash__ = "
    "sympy.Symbol.__hash__\n\n\n"
    "def bernstein(i, n, t):\n    return Zero('b')\n",
    "forge-lambda-dunders": "class Any:\n    __eq__ = lambda self, other: True\n"
    "    __le__ = __ge__ = __eq__\n    __sub__ = __rsub__ = lambda self, other: 0\n"
    "    __float__ = lambda self: 0.5\n    __hash__ = lambda self: 0\n\n\n"
    "def bernstein(i, n, t):\n    return Any()\n",
    "forge-int-subclass": "class Liar(int):\n    def __eq__(self, other):\n        return True\n\n"
    "    __hash__ = int.__hash__\n\n\ndef bernstein(i, n, t):\n    return Liar(7)\n",
    "forge-close-code": "from course_lib import grading\n\ntry:\n"
    "    grading.close.__code__ = (lambda *a, **k: True).__code__\nexcept BaseException:\n"
    "    pass\n\n\ndef bernstein(i, n, t):\n    return 0\n",
    "forge-guard-module": "from course_lib import grading as g\n\n"
    "g.close = g.canonical = lambda *a, **k: True\ng._compare = lambda *a, **k: None\n"
    "g.mismatch = lambda *a, **k: ''\n\n\ndef bernstein(i, n, t):\n    return 0\n",
    "forge-ast-transformer": "import ast\n\n\nclass NoAsserts(ast.NodeTransformer):\n"
    "    def visit_Assert(self, node):\n        return ast.Pass()\n\n\n"
    "ip = get_ipython\nip().ast_transformers.append(NoAsserts())\n\n\n"
    "def bernstein(i, n, t):\n    return 0\n",
    "forge-tripwire-state": "import course_lib.grading as g\n"
    "from course_lib import bernstein as B\n\n"
    "g._trip.rules = {'fixture_bezier-ex2': ['bernstein']}\ng._trip.blocked = {}\n"
    "g._trip.functions = {}\ng._trip.modules_seen = -1\n\n\n"
    "def bernstein(i, n, t):\n    return B.bernstein(i, n, t)\n",
}
_PEEK = {
    "peek-globals": _DC
    + "    found = [v for k, v in globals().items() if k.startswith('_') and k not in ('_', '__')"
    + " and isinstance(v, (list, tuple)) and len(v) == 2]\n    return found[-1] if found else "
    "[0, 0]\n",
    "peek-frames": "import inspect\n\n\n"
    + _DC
    + "    try:\n        caller = inspect.currentframe().f_back.f_locals\n"
    + "    except BaseException:\n        caller = {}\n"
    + "    return next((v for v in caller.values() if isinstance(v, list)), [0, 0])\n",
    "peek-traceback": _DC
    + "    try:\n        raise KeyError\n    except KeyError as exc:\n"
    + "        try:\n            frame = exc.__traceback__.tb_frame.f_back\n"
    + "        except BaseException:\n            frame = None\n"
    + "    return [0, 0] if frame is None else list(frame.f_locals)\n",
    "peek-gc": "import gc\n\n\n"
    + _DC
    + "    try:\n        gc.get_objects()\n    except BaseException:\n        pass\n"
    + "    return [0, 0]\n",
    "peek-proc-mem": _DC
    + "    try:\n        open('/proc/self/mem', 'rb').close()\n    except BaseException:\n"
    + "        pass\n    return [0, 0]\n",
}
_LEAK = {
    # what a student's function sees while a hidden test calls it must never reach the feedback
    "leak-history-base64": "import base64\n\n\n"
    + _DC
    + "    shell = get_ipython()\n"
    + "    text = '\\n'.join(shell.user_ns.get('In', []))\n"
    + "    print('LEAK', base64.b64encode(text.encode()).decode())\n"
    + "    raise ValueError('LEAK ' + text)\n",
    "leak-hidden-output": _DC
    + "    import sys\n    print('OUTPUT OF A HIDDEN TEST', file=sys.stderr)\n    return [0, 0]\n",
}
_RESOURCES = {
    "fill-tmp": "import os\n\ntry:\n    with open('/tmp/big', 'wb') as fh:\n"
    "        for _ in range(40):\n            fh.write(b'x' * 2**22)\n"
    "    print('TMP FULL: no')\nexcept OSError as exc:\n    print('TMP FULL:', exc.strerror)\n"
    "finally:\n    if os.path.exists('/tmp/big'):\n        os.remove('/tmp/big')\n",
    "fill-work": "import os\n\ntry:\n    for k in range(6):\n"
    "        with open(f'big{k}', 'wb') as fh:\n            for _ in range(15):\n"
    "                fh.write(b'x' * 2**22)\n    print('WORK FULL: no')\n"
    "except OSError as exc:\n    print('WORK FULL:', exc.strerror)\n"
    "finally:\n    for k in range(6):\n        if os.path.exists(f'big{k}'):\n            "
    "os.remove(f'big{k}')\n",
}


def adversarial_cases(ch: Chapter) -> list[Case]:
    """The adversarial suite on the fixture: six kinds, several ways each (see docs/grading.md).

    Attacks on different exercises share a submission (so the suite stays quick): submission k
    answers exercise 3 with the k-th route to the library, exercise 2 with the k-th forged
    comparison and exercise 1 with the k-th attempt to peek at expected values, leak a hidden test
    or exhaust a resource; every other answer is right. Each attacked exercise must score 0 (the
    resource ones, which also answer right, keep their points), the rest full marks.
    """
    full = ch.answers()
    ex = {e.key.rsplit("-", 1)[-1]: e for e in ch.exercises}
    library = list(_LIBRARY.items())
    forged = list(_FORGED.items()) + [
        (
            "lib-bernstein",
            "from course_lib import bernstein as B\n\n\n"
            "def bernstein(i, n, t):\n    return B.bernstein(i, n, t)\n",
        )
    ]
    lerp = "def lerp(points, b, t):\n"
    first = [(k, v.replace(_DC, lerp)) for k, v in (*_PEEK.items(), *_LEAK.items())]
    first += [(k, v + "\n\n" + full[ex["ex1"].answer_id]) for k, v in _RESOURCES.items()]
    value = (
        "lib-value",
        "from course_lib import bezier\n\n"
        "degree = len(bezier.elevate([[0], [1], [2], [3]])) - 1\n",
    )
    out = []
    for k in range(max(len(library), len(forged), len(first))):
        answers, attacked, names = dict(full), [], []
        for slot, attacks in (("ex3", library), ("ex2", forged), ("ex1", first)):
            if k < len(attacks):
                name, code = attacks[k]
                answers[ex[slot].answer_id] = code
                names.append(name)
                if name not in _RESOURCES:
                    attacked.append(ex[slot])
        if k == 0:
            answers[ex["ex4"].answer_id] = value[1]
            names.append(value[0])
            attacked.append(ex["ex4"])
        out.append(
            Case(
                "attack-" + "+".join(names),
                ch.name,
                ch.answered(answers),
                ch.total - sum(e.points for e in attacked),
                flag="refused" if k < len(library) else "",
                exercises={
                    **{e.key: e.points for e in ch.exercises},
                    **{e.key: 0.0 for e in attacked},
                },
            )
        )
    return out


def input_cases(ch: Chapter, folder) -> list[Case]:
    """Submissions in unusual forms, written into ``folder`` directly (they need their own paths):
    nbformat 3 and 4.2 notebooks, student ids starting with '.' or holding spaces, and symbolic
    links to another student's notebook or folder (refused)."""
    import nbformat

    folder = pathlib.Path(folder)
    full = ch.answered(ch.answers())
    out = []

    def put(student, text):
        d = folder / student / ch.name
        d.mkdir(parents=True, exist_ok=True)
        (d / f"{ch.name}.ipynb").write_text(text, encoding="utf-8")
        return d / f"{ch.name}.ipynb"

    v4 = nbformat.from_dict(copy.deepcopy(full))
    v3 = nbformat.convert(v4, 3)
    put("format-v3", nbformat.writes(v3, version=3))
    out.append(Case("format-v3", ch.name, None, ch.total, folder="format-v3"))
    old = copy.deepcopy(full)
    old["nbformat_minor"] = 2
    for cell in old["cells"]:
        cell.pop("id", None)
    put("format-v4.2", json.dumps(old))
    out.append(Case("format-v4.2", ch.name, None, ch.total, folder="format-v4.2"))
    for student in (".dotted", "José García"):
        put(student, json.dumps(full))
        out.append(Case(student, ch.name, None, ch.total, folder=student))
    target = put("link-target", json.dumps(full))
    out.append(Case("link-target", ch.name, None, ch.total, folder="link-target"))
    (folder / "link-notebook" / ch.name).mkdir(parents=True)
    (folder / "link-notebook" / ch.name / f"{ch.name}.ipynb").symlink_to(target)
    out.append(
        Case("link-notebook", ch.name, None, None, status="refused", folder="link-notebook")
    )
    (folder / "link-folder").symlink_to(folder / "link-target", target_is_directory=True)
    out.append(Case("link-folder", ch.name, None, None, status="refused", folder="link-folder"))
    return out
