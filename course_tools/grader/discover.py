"""The course (assignments generated from the source) and the submissions to grade."""

from __future__ import annotations

import dataclasses
import json
import os
import pathlib
import shutil

import nbformat

from .common import (
    HIDDEN_BEGIN,
    STATUS_REFUSED,
    STATUS_UNKNOWN,
    Submission,
    bound_names,
    exercise_of,
    is_answer,
    is_hidden,
    is_test,
    loaded_names,
    module_aliases,
    nbg,
    source_of,
)


@dataclasses.dataclass
class NotebookInfo:
    """What the grader knows about one notebook of an assignment."""

    assignment: str
    name: str
    source: dict  # the source notebook (solutions, hidden tests)
    template: dict  # the release template (what students received)
    exercises: list  # exercise keys in order (auto-graded ones)
    points: dict  # grade id -> points (auto-graded test cells)
    manual: dict  # grade id -> points (hand-graded cells)
    watch: list  # notebook names the tests rely on
    modules: list  # names bound to modules in the notebook
    rules: dict = dataclasses.field(default_factory=dict)  # exercise -> allowed course functions

    @property
    def max_score(self) -> float:
        return float(sum(self.points.values()))


def notebook_info(assignment: str, name: str, source: dict, template: dict) -> NotebookInfo:
    points, manual, exercises, rules = {}, {}, [], {}
    answer_names, test_loads, test_binds = set(), set(), set()
    for cell in source["cells"]:
        m = nbg(cell)
        gid = m.get("grade_id")
        if is_test(cell):
            points[gid] = float(m.get("points", 0))
            if exercise_of(gid) not in exercises:
                exercises.append(exercise_of(gid))
            test_loads |= loaded_names(source_of(cell))
            test_binds |= bound_names(source_of(cell))
        elif m.get("grade") and gid:
            manual[gid] = float(m.get("points", 0))
        if is_answer(cell) and cell.get("cell_type") == "code":
            answer_names |= bound_names(source_of(cell))
            rules[exercise_of(gid)] = allowed_functions(cell)
    for cell in template["cells"]:
        if is_answer(cell) and cell.get("cell_type") == "code":
            answer_names |= bound_names(source_of(cell))
    watch = sorted(test_loads - answer_names - test_binds)
    return NotebookInfo(
        assignment,
        name,
        source,
        template,
        exercises,
        points,
        manual,
        watch,
        sorted(module_aliases(source["cells"])),
        rules,
    )


def allowed_functions(cell) -> list:
    """The course functions an answer cell may call: ``metadata.course.allowed`` of the cell.

    Raises
    ------
    ValueError
        If the metadata is present but not a list of ``module.function`` names.
    """
    meta = (cell.get("metadata") or {}).get("course") or {}
    allowed = meta.get("allowed", [])
    if not isinstance(allowed, list) or not all(
        isinstance(a, str) and a.replace("_", "").replace(".", "").isalnum() for a in allowed
    ):
        raise ValueError(
            "metadata.course.allowed of an answer cell must be a list of course function names "
            f"(module.function); got {allowed!r}."
        )
    return list(allowed)


def apply_overlay(source_dir: pathlib.Path, overlay: pathlib.Path, dest: pathlib.Path) -> list:
    """Copy ``source_dir`` to ``dest`` with the hidden tests of ``overlay`` in place of its own.

    ``overlay/<assignment>/<notebook>.ipynb`` holds cells with the grade ids of hidden test cells
    of the source (other cells are ignored); each replaces the source cell of the same grade id
    (its source, and its points when it has some). Returns the grade ids replaced.

    Raises
    ------
    ValueError
        If an overlay cell names a grade id that is not a hidden test of that notebook, or an
        overlay notebook has no source notebook.
    """
    shutil.copytree(source_dir, dest, dirs_exist_ok=True)
    replaced = []
    for path in sorted(pathlib.Path(overlay).glob("*/*.ipynb")):
        if any(part.startswith(".") for part in path.relative_to(overlay).parts):
            continue
        target = dest / path.parent.name / path.name
        if not target.is_file():
            if (source_dir / path.parent.name).is_dir():
                raise ValueError(
                    f"An overlay notebook must replace a notebook of the source; {path} has none."
                )
            continue
        nb = json.loads(target.read_text(encoding="utf-8"))
        hidden = {nbg(c).get("grade_id"): c for c in nb["cells"] if is_hidden(c)}
        for cell in json.loads(path.read_text(encoding="utf-8")).get("cells", []):
            gid = nbg(cell).get("grade_id")
            if not gid:
                continue
            if gid not in hidden:
                raise ValueError(
                    f"Overlay cells must have the grade id of a hidden test cell; {gid!r} of "
                    f"{path} is not one."
                )
            text = source_of(cell)
            if HIDDEN_BEGIN not in text:
                text = f"{HIDDEN_BEGIN}\n{text.rstrip()}\n### END HIDDEN TESTS"
            hidden[gid]["source"] = text
            if "points" in nbg(cell):
                hidden[gid]["metadata"]["nbgrader"]["points"] = nbg(cell)["points"]
            replaced.append(gid)
        target.write_text(json.dumps(nb, indent=1, ensure_ascii=False), encoding="utf-8")
    return replaced


def prepare_course(source_dirs, workspace: pathlib.Path, overlay=None, assignments=None) -> dict:
    """Generate the assignments of the source folders into ``workspace``; describe them.

    ``nbgrader generate_assignment`` writes the release templates to ``workspace/release`` and the
    assignments (with their hidden tests) to the gradebook ``workspace/gradebook.db``. With
    ``overlay`` (a folder, see :func:`apply_overlay`), the hidden tests it holds replace those of
    the source. ``assignments`` (names; default every assignment) keeps only those: a batch
    generates the assignments its submissions hand in (:func:`submitted_assignments`), not the
    whole course. Returns ``{assignment: {notebook: NotebookInfo}}``.
    """
    from .release import generate

    if assignments is not None:
        if isinstance(assignments, str) or not all(isinstance(a, str) for a in assignments):
            raise TypeError(
                f"assignments must be a collection of assignment names; got {assignments!r}."
            )
        assignments = set(assignments)
    release = workspace / "release"
    db = workspace / "gradebook.db"
    course = {}
    for k, source_dir in enumerate(source_dirs):
        source_dir = pathlib.Path(source_dir).resolve()
        wanted = None
        if assignments is not None:
            wanted = sorted(assignments & _assignment_names(source_dir))
            if not wanted:
                continue
        if overlay is not None:
            merged = workspace / "source" / str(k)
            apply_overlay(source_dir, pathlib.Path(overlay), merged)
            source_dir = merged
        for aid in generate(source_dir, release, db_url=f"sqlite:///{db}", assignments=wanted):
            if aid in course:
                raise ValueError(
                    f"Assignment names must be unique across source folders; {aid!r} appears "
                    "twice."
                )
            course[aid] = {}
            for tpl_path in sorted((release / aid).glob("*.ipynb")):
                src = json.loads((source_dir / aid / tpl_path.name).read_text(encoding="utf-8"))
                tpl = json.loads(tpl_path.read_text(encoding="utf-8"))
                course[aid][tpl_path.stem] = notebook_info(aid, tpl_path.stem, src, tpl)
    return course


def _assignment_names(source_dir: pathlib.Path) -> set:
    """The assignments of a source folder, by the generator's own rule (``NAME/NAME.ipynb``)."""
    from .release import generator_module

    return {p.name for p in generator_module().assignment_folders(pathlib.Path(source_dir))}


def check_sources(source_dirs) -> list[pathlib.Path]:
    """The source folders, resolved; raise ValueError unless each is a folder of assignments
    (one folder per assignment, with its notebooks)."""
    out = []
    for src in source_dirs:
        src = pathlib.Path(src).resolve()
        if not src.is_dir():
            raise ValueError(
                "Each source must be a folder of assignments (one folder per assignment, with "
                f"its notebooks); {src} is not a folder."
            )
        if not _assignment_names(src):
            raise ValueError(
                "Each source must be a folder of assignments (one folder per assignment, with "
                f"its notebooks); {src} holds none."
            )
        out.append(src)
    return out


def submitted_assignments(submissions: pathlib.Path) -> set:
    """The assignment names that the submissions folder hands in: ``STUDENT/ASSIGNMENT/`` folders
    and ``STUDENT__ASSIGNMENT[__NOTEBOOK].ipynb`` files (what :func:`discover` reads; symbolic
    links are only named, never followed)."""
    submissions = pathlib.Path(submissions)
    found = set()
    for entry in sorted(submissions.iterdir()) if submissions.is_dir() else []:
        if entry.name in _SYSTEM_NAMES or entry.is_symlink():
            continue
        if entry.is_dir():
            found |= {
                sub.name
                for sub in entry.iterdir()
                if sub.name not in _SYSTEM_NAMES and sub.is_dir() and not sub.is_symlink()
            }
        elif entry.suffix == ".ipynb" and "__" in entry.stem:
            found.add(entry.stem.partition("__")[2].partition("__")[0])
    return found


# =================================================================================================
# discovery


_SYSTEM_NAMES = {".ipynb_checkpoints", ".git", ".DS_Store", "__MACOSX", ".jupyter_ystore.db"}


def _refused(path: pathlib.Path, student: str, why: str) -> Submission:
    parts = path.name.split("__") if path.suffix == ".ipynb" else [student, path.name]
    assignment = parts[1] if len(parts) > 1 else path.stem
    return Submission(
        student, assignment, assignment, str(path), None, STATUS_REFUSED, f"{why}: not graded"
    )


def discover(submissions: pathlib.Path, course: dict) -> list[Submission]:
    """Every notebook to grade (plus rows for missing notebooks and unknown assignments)."""
    submissions = pathlib.Path(submissions)
    found: list[Submission] = []

    def add_folder(student, folder: pathlib.Path):
        aid = folder.name
        if aid not in course:
            for nb in sorted(folder.glob("*.ipynb")):
                found.append(
                    Submission(
                        student,
                        aid,
                        nb.stem,
                        str(nb),
                        str(folder),
                        STATUS_UNKNOWN,
                        f"assignment {aid!r} is not in the course source",
                    )
                )
            return
        present = {p.stem: p for p in folder.glob("*.ipynb") if p.name not in _SYSTEM_NAMES}
        for name in course[aid]:
            path = present.pop(name, None)
            if path is not None and path.is_symlink():
                found.append(
                    Submission(
                        student,
                        aid,
                        name,
                        str(path),
                        None,
                        STATUS_REFUSED,
                        f"{path.name} is a symbolic link: not graded",
                    )
                )
                continue
            found.append(Submission(student, aid, name, str(path) if path else None, str(folder)))
        for name, path in sorted(present.items()):
            found.append(
                Submission(
                    student,
                    aid,
                    name,
                    str(path),
                    str(folder),
                    STATUS_UNKNOWN,
                    f"notebook {name!r} is not part of assignment {aid!r}",
                )
            )

    for entry in sorted(submissions.iterdir()) if submissions.is_dir() else []:
        if entry.name in _SYSTEM_NAMES:
            continue
        if entry.is_symlink():
            if entry.suffix == ".ipynb" or not entry.is_dir():
                found.append(_refused(entry, entry.name.partition("__")[0], "a symbolic link"))
                continue
            for name in sorted(os.listdir(entry)):  # names only: nothing behind the link is read
                if name not in _SYSTEM_NAMES:
                    found.append(
                        _refused(
                            entry / name, entry.name, "the student's folder is a symbolic link"
                        )
                    )
            continue
        if entry.is_dir():
            for sub in sorted(entry.iterdir()):
                if sub.name in _SYSTEM_NAMES:
                    continue
                if sub.is_symlink():
                    found.append(
                        _refused(sub, entry.name, "the assignment folder is a symbolic link")
                    )
                elif sub.is_dir():
                    add_folder(entry.name, sub)
        elif entry.suffix == ".ipynb" and "__" in entry.stem:
            student, _, aid = entry.stem.partition("__")
            aid, _, name = aid.partition("__")
            name = name or aid
            if aid in course and name in course[aid]:
                found.append(Submission(student, aid, name, str(entry), None))
            else:
                found.append(
                    Submission(
                        student,
                        aid,
                        name,
                        str(entry),
                        None,
                        STATUS_UNKNOWN,
                        f"{entry.name}: no assignment/notebook {aid}/{name} in the course source",
                    )
                )
    return found


def read_submission(path: str):
    """The submitted notebook as a dict (nbformat 4), or raise ValueError saying why it cannot be.

    Notebooks of nbformat 3 (and older) are converted by nbformat; those of an older 4.x get the
    cell ids of 4.5. A symbolic link is refused.
    """
    if pathlib.Path(path).is_symlink():
        raise ValueError("the notebook is a symbolic link (refused)")
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"malformed notebook JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}"
        ) from None
    if not isinstance(data, dict):
        raise ValueError("not a notebook: the JSON is not an object")
    major, minor = data.get("nbformat"), data.get("nbformat_minor", 0)
    if type(major) is int and major < 4:
        try:
            data = json.loads(nbformat.writes(nbformat.reads(text, as_version=4)))
        except Exception as exc:  # noqa: BLE001 - whatever nbformat cannot convert is unreadable
            raise ValueError(
                f"an nbformat {major} notebook that cannot be converted: {exc}"
            ) from None
    if not isinstance(data.get("cells"), list):
        raise ValueError("not a notebook: the JSON has no list of cells")
    if major == 4 and type(minor) is int and minor < 5:
        for i, cell in enumerate(data["cells"]):
            if isinstance(cell, dict):
                cell.setdefault("id", f"converted-{i:03d}")
        data["nbformat_minor"] = 5
    return data
