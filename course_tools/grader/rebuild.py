"""Rebuilding a submission from the course source, and the cells that can be skipped."""

from __future__ import annotations

import ast
import builtins
import copy
import dataclasses
import functools
import re
import secrets

from .common import (
    GUARD_TAG,
    HIDDEN_BEGIN,
    SKIP_TAG,
    exercise_of,
    is_answer,
    is_test,
    nbg,
    source_of,
)
from .discover import NotebookInfo

# =================================================================================================
# rebuilding a submission from the source


def restore_order(cells: list) -> list:
    """The cells with every hidden test moved back after the cell it followed in the source."""
    hidden = [c for c in cells if c.get("metadata", {}).get(GUARD_TAG, {}).get("hidden")]
    rest = [c for c in cells if c not in hidden]
    out = []
    after = {}
    for cell in hidden:
        after.setdefault(cell["metadata"][GUARD_TAG].get("after"), []).append(cell)
    out.extend(after.pop(None, []))
    for cell in rest:
        out.append(cell)
        out.extend(after.pop(cell.get("id"), []))
    for cells_left in after.values():
        out.extend(cells_left)
    return out


def _clean_code_cell(cell) -> dict:
    """A copy of a cell with its source as one string and, for code, no outputs."""
    cell = copy.deepcopy(cell)
    cell["source"] = source_of(cell)
    if cell.get("cell_type") == "code":
        cell["outputs"] = []
        cell["execution_count"] = None
    return cell


def guard_cell(code: str, kind: str) -> dict:
    return {
        "cell_type": "code",
        "execution_count": None,
        "id": f"guard-{kind}-{secrets.token_hex(4)}",
        "metadata": {GUARD_TAG: {"guard": kind}},
        "outputs": [],
        "source": code,
    }


def rebuild(
    info: NotebookInfo,
    student_nb: dict,
    nonce: str,
    prune_cells: bool = True,
    seed: str = "course",
) -> tuple[dict, list, list]:
    """The notebook to execute, the flags it raised, and the student-written code cells.

    Cells come from the source, answers from the student by grade id (first copy if duplicated, the
    release stub if missing); cells the student added are kept after the answer cell they follow.
    Guard cells are inserted around student and test cells: every student cell runs with the
    tripwire of its exercise armed, and the hidden tests run last, after every student cell, with
    ``seed`` given to their random cases. With ``prune_cells``, the course cells that cannot affect
    a graded cell (see :func:`prune`) are tagged to be skipped.
    """
    flags = []
    template_cells = info.template["cells"]
    tpl_ids = {c.get("id") for c in template_cells if c.get("id")}
    tpl_sources = {source_of(c) for c in template_cells}
    tpl_by_gid = {nbg(c)["grade_id"]: c for c in template_cells if nbg(c).get("grade_id")}
    answers: dict[str, dict] = {}
    extras_after: dict[str | None, list] = {}
    student_gids = {}
    last_answer = None
    for cell in student_nb.get("cells", []):
        if not isinstance(cell, dict):
            continue
        gid = nbg(cell).get("grade_id")
        if gid and gid in tpl_by_gid:
            student_gids.setdefault(gid, 0)
            student_gids[gid] += 1
            if is_answer(tpl_by_gid[gid]):
                if gid in answers:
                    flags.append(f"duplicate answer cell {gid} (the first copy was graded)")
                else:
                    answers[gid] = cell
                last_answer = gid
            continue
        if cell.get("id") in tpl_ids or source_of(cell) in tpl_sources:
            continue
        if cell.get("cell_type") not in ("code", "markdown"):
            continue
        extras_after.setdefault(last_answer, []).append(cell)
    n_extra = sum(len(v) for v in extras_after.values())
    if n_extra:
        flags.append(f"{n_extra} added cell(s) kept after their answer cell")
    for gid, tcell in tpl_by_gid.items():
        if is_answer(tcell):
            continue
        if gid not in student_gids:
            flags.append(f"test cell {gid} was deleted (restored)")
    for cell in student_nb.get("cells", []):
        if isinstance(cell, dict):
            gid = nbg(cell).get("grade_id")
            if (
                gid in tpl_by_gid
                and not is_answer(tpl_by_gid[gid])
                and source_of(cell) != source_of(tpl_by_gid[gid])
            ):
                flags.append(f"test cell {gid} was edited (restored)")
                break

    cells, student_code = [], []
    started = False
    guard = "import course_lib.grading as _course_guard\n"
    # before every test: put back what the student's cells rebound, and the exercises' rules
    check = f"_course_guard.guard_check()\n_course_guard.set_rules({info.rules!r})"

    def start_guard():
        nonlocal started
        if not started:
            cells.append(
                guard_cell(
                    guard + f"_course_guard.guard_start({info.watch!r}, nonce={nonce!r})\n"
                    f"_course_guard.set_rules({info.rules!r})",
                    "start",
                )
            )
            started = True

    def add_student(cell, label, exercise, kind):
        cell = _clean_code_cell(cell)
        cell.setdefault("metadata", {})
        if cell["cell_type"] == "code":
            start_guard()
            student_code.append((label, source_of(cell)))
            if exercise is not None:
                allowed = info.rules.get(exercise, [])
                cells.append(
                    guard_cell(
                        guard + f"_course_guard.arm_cell({exercise!r}, {allowed!r}, {kind!r})",
                        "arm",
                    )
                )
                cells.append(cell)
                cells.append(guard_cell(guard + "_course_guard.disarm_cell()", "disarm"))
                return
        cells.append(cell)

    first_answer_seen = False
    first_exercise = next(
        (exercise_of(nbg(c)["grade_id"]) for c in info.source["cells"] if is_answer(c)), None
    )
    for scell in info.source["cells"]:
        gid = nbg(scell).get("grade_id")
        if gid and is_answer(scell):
            ex = exercise_of(gid) if scell.get("cell_type") == "code" else None
            if not first_answer_seen:
                first_answer_seen = True
                for extra in extras_after.get(None, []):
                    add_student(_as_extra(extra), "added cell", first_exercise, "added")
            tcell = tpl_by_gid.get(gid, scell)
            new = _clean_code_cell(tcell)
            if gid in answers:
                new["source"] = source_of(answers[gid])
            else:
                flags.append(f"answer cell {gid} is missing (graded as unanswered)")
            add_student(new, gid, ex, "answer")
            for extra in extras_after.get(gid, []):
                add_student(_as_extra(extra), f"cell added after {gid}", exercise_of(gid), "added")
            continue
        cell = _clean_code_cell(scell)
        if gid and gid in tpl_by_gid:
            meta = copy.deepcopy(tpl_by_gid[gid].get("metadata", {}))
            cell["metadata"] = meta
        if is_test(cell) and started:
            if HIDDEN_BEGIN in source_of(cell):
                # hidden tests run last, after every student cell (see below)
                cell["metadata"].setdefault(GUARD_TAG, {})["hidden"] = True
                cells.append(cell)
                continue
            cells.append(guard_cell(guard + check, "before-test"))
            cells.append(cell)
            continue
        cells.append(cell)
    if not first_answer_seen:
        for extra in extras_after.get(None, []):
            add_student(_as_extra(extra), "added cell", first_exercise, "added")
    nb = copy.deepcopy({k: v for k, v in info.source.items() if k != "cells"})
    nb["metadata"] = copy.deepcopy(info.template.get("metadata", {}))
    nb["nbformat"], nb["nbformat_minor"] = 4, 5
    for i, cell in enumerate(cells):
        if not cell.get("id", "").startswith("guard-"):
            cell["id"] = f"cell-{i:03d}"
    # Hidden tests move to the end, in their order, each recording the cell it followed: no student
    # cell runs once a hidden test's source has reached the kernel, and the seed of their random
    # cases is given only then. The grader puts them back in place afterwards (restore_order).
    ordered, hidden, last = [], [], None
    for cell in cells:
        if cell.get("metadata", {}).get(GUARD_TAG, {}).get("hidden"):
            cell["metadata"][GUARD_TAG]["after"] = last
            hidden.append(cell)
            continue
        ordered.append(cell)
        if not cell["id"].startswith("guard-"):
            last = cell["id"]
    if hidden:
        ordered.append(
            guard_cell(
                guard + f"_course_guard.guard_before_hidden()\n_course_guard.set_seed({seed!r})",
                "before-hidden",
            )
        )
        for k, cell in enumerate(hidden):
            if k:
                ordered.append(guard_cell(guard + check, "before-test"))
            ordered.append(cell)
    if started:
        ordered.append(guard_cell(guard + f"_course_guard.guard_report({nonce!r})", "report"))
    nb["cells"] = ordered
    if prune_cells:
        for i in prune(nb["cells"]):
            meta = nb["cells"][i].setdefault("metadata", {})
            meta[GUARD_TAG] = {"skipped": True}
            meta["tags"] = list(meta.get("tags", [])) + [SKIP_TAG]
    return nb, flags, student_code


_DYNAMIC_CALLS = {
    "exec",
    "eval",
    "globals",
    "locals",
    "vars",
    "__import__",
    "compile",
    "getattr",
    "setattr",
}
_CODE_MAGICS = {
    "time",
    "timeit",
    "prun",
    "run",
    "debug",
    "capture",
    "macro",
    "rerun",
    "recall",
    "load",
    "pdb",
    "writefile",
    "script",
    "python",
    "python3",
    "pypy",
    "px",
    "autoawait",
    "store",
}
_STATE_CALL = (
    "seed",
    "set",
    "init_printing",
    "rc",
    "use",
    "reload",
    "register",
    "enable",
    "disable",
)


@dataclasses.dataclass
class CellNames:
    """Global names of a cell: read (``loads``), bound (``assigns``: assignments, definitions,
    imports), changed in place (``item_stores``: ``x[i] = ...``, ``x.a = ...``, ``x += ...``), the
    names its imports bind (``imports``) and its calls as ``(root, attribute, is_method, argument
    roots, has_out)``."""

    loads: set
    assigns: set
    item_stores: set
    imports: set
    calls: list
    # names the cell binds at its top level before any mention of them (their earlier values
    # cannot matter to the cell or to what runs after it, once it has run)
    kills: set = dataclasses.field(default_factory=set)
    # names whose every binding in the cell is a sympy symbol or number constructor (immutable
    # objects, which no call can change in place)
    immutable: set = dataclasses.field(default_factory=set)
    # names the cell binds in any other way (loops, definitions, imports, walrus, ``del``...)
    other_bindings: set = dataclasses.field(default_factory=set)


_PURE_BUILTINS = {
    "abs",
    "all",
    "any",
    "bool",
    "dict",
    "divmod",
    "enumerate",
    "filter",
    "float",
    "format",
    "frozenset",
    "hash",
    "int",
    "isinstance",
    "issubclass",
    "iter",
    "len",
    "list",
    "map",
    "max",
    "min",
    "print",
    "range",
    "repr",
    "reversed",
    "round",
    "set",
    "sorted",
    "str",
    "sum",
    "tuple",
    "type",
    "zip",
    "complex",
    "pow",
    "chr",
    "ord",
    "hex",
    "bin",
    "id",
    "callable",
    "slice",
}
_MUTATING_FUNCTIONS = {
    "copyto",
    "put",
    "place",
    "putmask",
    "fill_diagonal",
    "shuffle",
    "put_along_axis",
}


def _root_name(node):
    while isinstance(node, (ast.Attribute, ast.Subscript, ast.Starred)):
        node = node.value
    return node.id if isinstance(node, ast.Name) else None


def _global_symbols(table, top=True):
    """(referenced, assigned) global names of a symbol table and its nested scopes."""
    loads, stores = set(), set()
    for sym in table.get_symbols():
        if top or sym.is_global():
            if sym.is_referenced():
                loads.add(sym.get_name())
            if sym.is_assigned() or sym.is_imported() or (top and sym.is_namespace()):
                stores.add(sym.get_name())
    for child in table.get_children():
        sub_loads, sub_stores = _global_symbols(child, top=False)
        loads |= sub_loads
        stores |= sub_stores
    return loads, stores


@functools.lru_cache(maxsize=4096)
def cell_names(source: str) -> CellNames | None:
    """The names of a cell (see :class:`CellNames`), or ``None`` when they cannot be known.

    IPython syntax (magics, shell escapes) is first turned into Python by IPython's transformer;
    scopes come from :mod:`symtable`, so local and comprehension variables are not global names.
    ``None`` means "dynamic": the cell does not parse, uses ``import *`` or reaches names through
    ``exec``, ``eval``, ``globals()``, ``getattr``...
    """
    import symtable

    for line in source.splitlines():
        magic = re.match(r"\s*%%?\s*(\w+)", line)
        if magic and magic.group(1) in _CODE_MAGICS:
            return None  # the magic runs Python code given as text
    try:
        from IPython.core.inputtransformer2 import TransformerManager

        code = TransformerManager().transform_cell(source)
        tree = ast.parse(code)
        table = symtable.symtable(code, "<cell>", "exec")
    except Exception:  # noqa: BLE001 - anything unparsable is dynamic
        return None
    loads, assigns = _global_symbols(table)
    if loads & _DYNAMIC_CALLS:
        return None
    imports, item_stores, calls = set(), set(), []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                if alias.name == "*":
                    return None
                imports.add(
                    alias.asname
                    or (alias.name.split(".")[0] if isinstance(node, ast.Import) else alias.name)
                )
        elif isinstance(node, (ast.Assign, ast.AugAssign, ast.AnnAssign, ast.Delete)):
            targets = node.targets if isinstance(node, (ast.Assign, ast.Delete)) else [node.target]
            for target in targets:
                for sub in ast.walk(target):
                    if isinstance(sub, (ast.Attribute, ast.Subscript)) and _root_name(sub):
                        item_stores.add(_root_name(sub))
                if isinstance(node, ast.AugAssign) and _root_name(target):
                    item_stores.add(_root_name(target))
        elif isinstance(node, ast.Call):
            func = node.func
            args = {_root_name(a) for a in list(node.args) + [k.value for k in node.keywords]} - {
                None
            }
            has_out = any(k.arg == "out" for k in node.keywords)
            if isinstance(func, ast.Attribute):
                calls.append((_root_name(func), func.attr, True, args, has_out))
            elif isinstance(func, ast.Name):
                calls.append((func.id, func.id, False, args, has_out))
            else:
                calls.append((None, "", False, args, True))
    kills, immutable, other = _bindings(tree)
    return CellNames(
        loads, assigns, item_stores, imports, calls, kills, immutable & assigns, other
    )


# calls that make immutable sympy objects (symbols and exact numbers)
_IMMUTABLE_MAKERS = {"Symbol", "symbols", "Dummy", "Integer", "Rational", "Float"}


def _mentions(node) -> set:
    return {n.id for n in ast.walk(node) if isinstance(n, ast.Name)} | {
        a.asname or a.name.split(".")[0]
        for n in ast.walk(node)
        if isinstance(n, (ast.Import, ast.ImportFrom))
        for a in n.names
    }


def _simple_targets(targets):
    """The names of assignment targets made only of names and tuples or lists of names, else
    ``None``."""
    out = []
    for t in targets:
        if isinstance(t, ast.Name):
            out.append(t.id)
        elif isinstance(t, (ast.Tuple, ast.List)) and all(isinstance(e, ast.Name) for e in t.elts):
            out += [e.id for e in t.elts]
        else:
            return None
    return out


def _immutable_maker(value) -> bool:
    if isinstance(value, ast.Constant):
        return isinstance(value.value, (int, float, complex, str, bytes, bool, type(None)))
    if not isinstance(value, ast.Call):
        return False
    func = value.func
    name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
    if name not in _IMMUTABLE_MAKERS:
        return False
    if isinstance(func, ast.Attribute) and not isinstance(func.value, ast.Name):
        return False
    return all(
        isinstance(a, ast.Constant) for a in list(value.args) + [k.value for k in value.keywords]
    )


def _bindings(tree):
    """``(kills, immutable, other)`` of a parsed cell (see :class:`CellNames`)."""
    kills, seen, immutable, other = set(), set(), set(), set()
    for stmt in tree.body:
        targets = None
        if isinstance(stmt, ast.Assign):
            targets = _simple_targets(stmt.targets)
        elif isinstance(stmt, ast.AnnAssign) and stmt.value is not None:
            targets = _simple_targets([stmt.target])
        if targets is not None:
            value_names = _mentions(stmt.value)
            seen |= value_names
            kills |= {t for t in targets if t not in seen}
            seen |= set(targets)
            (immutable if _immutable_maker(stmt.value) else other).update(targets)
            other |= _stores(stmt.value)
            continue
        if isinstance(stmt, (ast.Import, ast.ImportFrom)) and not any(
            a.name == "*" for a in stmt.names
        ):
            bound = {a.asname or a.name.split(".")[0] for a in stmt.names}
            kills |= bound - seen
            seen |= bound
            other |= bound
            continue
        seen |= _mentions(stmt)
        other |= _stores(stmt)
    return kills, immutable, other


def _stores(node) -> set:
    """Names a statement may bind in the cell's namespace, anywhere in it (conservative: the
    bindings of nested functions count too)."""
    out = set()
    for n in ast.walk(node):
        if isinstance(n, ast.Name) and isinstance(n.ctx, (ast.Store, ast.Del)):
            out.add(n.id)
        elif isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            out.add(n.name)
        elif isinstance(n, (ast.Import, ast.ImportFrom)):
            out |= {a.asname or a.name.split(".")[0] for a in n.names}
        elif isinstance(n, (ast.Global, ast.Nonlocal)):
            out |= set(n.names)
    return out


def _changed(names: CellNames, modules: set, immutable: frozenset = frozenset()) -> set:
    """Global names whose objects a cell may change in place (its bindings not included).

    A call may change the objects of its arguments; an argument (or an item store) that is a
    local name of the cell (a comprehension's or a function's variable) may hold an object of any
    global name the cell reads, so it counts as changing them all (the modules and builtins it
    reads aside).
    Names in ``immutable`` (bound only to sympy symbols and numbers) are never changed by a call.
    """
    called = _called(names, modules)
    scope = names.loads | names.assigns
    changed = (names.item_stores & scope) | ((called & scope) - immutable)
    if (called | names.item_stores) - scope:
        changed |= names.loads - modules - _BUILTIN_NAMES - immutable
    return changed


_BUILTIN_NAMES = frozenset(dir(builtins))


def _called(names: CellNames, modules: set) -> set:
    """The roots of the arguments (and method objects) that the cell's calls may change."""
    changed = set()
    for root, attr, is_method, args, has_out in names.calls:
        if root is None:
            changed |= args
        elif is_method and root not in modules:
            changed |= {root} | args  # a method may change its object and its arguments
        elif root in modules or root in _PURE_BUILTINS:
            if has_out or attr in _MUTATING_FUNCTIONS:
                changed |= args
        else:
            changed |= args  # a notebook function may change its arguments
    return changed


def prune(cells) -> list[int]:
    """Indices of the course's code cells that cannot affect any graded cell (they are not run).

    Walking backwards from the end, the names that later student, test and kept cells read or
    change are "needed". A course cell is kept when it binds or may change a needed name, when it
    sets module state (``np.random.seed``, ``np.set_printoptions``...), or when its names cannot be
    known; everything is kept when a student or test cell is dynamic. Module functions are taken to
    leave their arguments alone (except ``out=`` and a few like ``np.copyto``); methods and the
    notebook's own functions may change theirs. Derivations, figures and explorers that feed no
    exercise are skipped, which makes grading faster without changing a score.
    """
    parsed = {}
    modules = set()
    for index, cell in enumerate(cells):
        if cell.get("cell_type") == "code" and source_of(cell).strip():
            parsed[index] = cell_names(source_of(cell))
            if parsed[index] is not None and not _is_root(cell):
                modules |= parsed[index].imports
    if any(names is None for index, names in parsed.items() if _is_root(cells[index])):
        return []
    immutable = _immutable_names(parsed.values())
    # names the student's and the test cells bind: a course cell that reads one of them may fail
    # on a student's answer before its own assignments run, so its kills are not relied on
    from_roots = set().union(
        *(names.assigns for index, names in parsed.items() if _is_root(cells[index]))
    )
    needed: set[str] = set()
    skip = []
    for index in sorted(parsed, reverse=True):
        cell, names = cells[index], parsed[index]
        if _is_root(cell):
            needed |= names.loads | _changed(names, modules, immutable)
            continue
        if names is None:
            # a dynamic course cell runs, and might read anything bound before it
            return sorted(skip)
        changed = _changed(names, modules, immutable)
        stateful = any(
            root in modules and attr.startswith(_STATE_CALL) for root, attr, *_ in names.calls
        )
        if stateful or (names.assigns | changed) & needed:
            kills = names.kills if not names.loads & from_roots else set()
            needed = (needed - kills) | ((names.loads | changed) - kills)
        else:
            skip.append(index)
    return sorted(skip)


def _immutable_names(parsed) -> frozenset:
    """Names bound only to sympy symbols and numbers in every code cell of the notebook (none
    when a cell's names cannot be known)."""
    parsed = list(parsed)
    if any(names is None for names in parsed):
        return frozenset()
    good = set().union(*(names.immutable for names in parsed))
    bad = set().union(*(names.other_bindings for names in parsed))
    return frozenset(good - bad)


def _is_root(cell) -> bool:
    return bool(nbg(cell).get("grade_id")) or GUARD_TAG in cell.get("metadata", {})


def _as_extra(cell) -> dict:
    cell = copy.deepcopy(cell)
    cell["metadata"] = {GUARD_TAG: {"added": True}}
    if cell.get("cell_type") == "code":
        cell["outputs"], cell["execution_count"] = [], None
    else:
        cell.pop("outputs", None)
        cell.pop("execution_count", None)
    cell["source"] = source_of(cell)
    return cell
