"""The course's one gradebook: the sandboxed grader's results go into nbgrader's gradebook of the
course folder, next to Formgrader's manual grades, and a table comes out of it.

The grader (``tools/grade.py``) keeps a private gradebook per worker and writes, for every graded
submission, a row of ``grades.json`` and the executed notebook ``autograded/<student>/<assignment>/
<notebook>.ipynb``. :func:`record_results` replays nbgrader's own ``SaveAutoGrades`` and
``AssignLatePenalties`` on that notebook against the course's gradebook, so the auto scores are
nbgrader's and every manual score (``Grade.manual_score``, what Formgrader sets) is kept:
re-grading a student never loses a hand grade. It also copies the notebook (with the rubric beside
every written answer) where Formgrader reads it and the feedback where ``nbgrader
release_feedback`` finds it.
"""

from __future__ import annotations

import csv
import json
import os
import pathlib
import shutil
import sys

import nbformat

from .course import gradebook_url, load_course_config, source_dir
from .rubric import assignment_rubrics, with_rubrics

SUFFIXES = ("-answer", "-visible", "-hidden")
FIELDS_FIRST = ["student", "assignment", "status", "seconds_late", "auto", "manual", "penalty"]


def exercise_of(grade_id: str) -> str:
    """``02_x-ex1-hidden`` -> ``02_x-ex1``; a grade id without a known suffix is its own
    exercise."""
    if not isinstance(grade_id, str) or not grade_id:
        raise ValueError(f"A grade id must be a non-empty string, got {grade_id!r}.")
    for suffix in SUFFIXES:
        if grade_id.endswith(suffix):
            return grade_id[: -len(suffix)]
    return grade_id


def _alembic_on_path() -> None:
    """nbgrader's Gradebook runs ``alembic`` (a console script of this environment)."""
    bindir = os.path.dirname(os.path.abspath(sys.executable))
    if bindir not in os.environ.get("PATH", "").split(os.pathsep):
        os.environ["PATH"] = bindir + os.pathsep + os.environ.get("PATH", "")


def _timestamp(folder: pathlib.Path):
    from nbgrader.utils import parse_utc

    path = folder / "timestamp.txt"
    return parse_utc(path.read_text(encoding="utf-8").strip()) if path.is_file() else None


def record_submission(
    db_url: str, course_dir, student: str, assignment: str, notebook: str, graded_nb, config=None
) -> None:
    """Put one graded notebook (executed, with its nbgrader metadata) into the gradebook:
    nbgrader's auto scores and late penalty; manual scores are left as they are.

    This is the hook for the grader: call it once per graded notebook (in the parent process)."""
    from nbgrader.api import Gradebook, MissingEntry
    from nbgrader.preprocessors import AssignLatePenalties, SaveAutoGrades

    for what, value in (("student", student), ("assignment", assignment), ("notebook", notebook)):
        if not isinstance(value, str) or not value or "/" in value or value.startswith("."):
            raise ValueError(f"A {what} must be a plain name, got {value!r}.")
    if not isinstance(graded_nb, nbformat.NotebookNode):
        raise TypeError(
            f"A graded notebook must be an nbformat NotebookNode, got {type(graded_nb).__name__}."
        )
    course_dir = pathlib.Path(course_dir)
    _alembic_on_path()
    with Gradebook(db_url) as gb:
        try:
            gb.find_notebook(notebook, assignment)
        except MissingEntry:
            raise ValueError(
                f"An assignment must be in the gradebook before its grades ({db_url}); "
                f"{assignment}/{notebook} is not: run 'nbgrader generate_assignment {assignment}' "
                "in the course folder."
            ) from None
        gb.update_or_create_student(student)
        kwargs = {}
        stamp = _timestamp(course_dir / "submitted" / student / assignment)
        if stamp is not None:
            kwargs["timestamp"] = stamp
        gb.update_or_create_submission(assignment, student, **kwargs)
    resources = {
        "nbgrader": {
            "db_url": db_url,
            "assignment": assignment,
            "notebook": notebook,
            "student": student,
        }
    }
    SaveAutoGrades(config=config).preprocess(graded_nb, resources)
    AssignLatePenalties(config=config).preprocess(graded_nb, resources)


def record_results(course_dir, grading_dir, *, db_url: str | None = None) -> dict:
    """Record every graded row of ``<grading_dir>/grades.json`` in the course's gradebook (see the
    module's text). Returns ``{"recorded": [...], "skipped": [(student, assignment, status)]}``."""
    course_dir = pathlib.Path(course_dir).expanduser().resolve()
    grading_dir = pathlib.Path(grading_dir).expanduser().resolve()
    rows_path = grading_dir / "grades.json"
    if not rows_path.is_file():
        raise ValueError(f"A grading folder must hold grades.json; {grading_dir} does not.")
    rows = json.loads(rows_path.read_text(encoding="utf-8"))
    if not isinstance(rows, list):
        raise ValueError(f"grades.json must hold a list of rows; {rows_path} does not.")
    config = load_course_config(course_dir)
    db_url = db_url or config.CourseDirectory.get("db_url") or gradebook_url(course_dir)
    source = source_dir(course_dir, config)
    recorded, skipped, rubric_cache = [], [], {}
    for row in rows:
        student, assignment, notebook = row["student"], row["assignment"], row["notebook"]
        if row.get("status") != "graded" or not row.get("autograded"):
            skipped.append((student, assignment, row.get("status")))
            continue
        graded = nbformat.read(row["autograded"], as_version=4)
        record_submission(db_url, course_dir, student, assignment, notebook, graded, config)
        if assignment not in rubric_cache:
            rubric_cache[assignment] = assignment_rubrics(source, assignment)
        submitted = course_dir / "submitted" / student / assignment
        # Formgrader's copy, the rubric beside each written answer
        dest = course_dir / "autograded" / student / assignment
        dest.mkdir(parents=True, exist_ok=True)
        view = nbformat.from_dict(with_rubrics(graded, rubric_cache[assignment]))
        nbformat.write(view, dest / f"{notebook}.ipynb")
        folders = [dest]
        # the feedback where release_feedback finds it (with the submission's time and secret)
        if row.get("feedback"):
            fb = course_dir / "feedback" / student / assignment
            fb.mkdir(parents=True, exist_ok=True)
            shutil.copy(row["feedback"], fb / f"{notebook}.html")
            folders.append(fb)
        for name in ("timestamp.txt", "submission_secret.txt"):
            if (submitted / name).is_file():
                for folder in folders:
                    shutil.copy(submitted / name, folder / name)
        recorded.append((student, assignment, notebook))
    return {"recorded": recorded, "skipped": skipped}


def table(db_url: str, config=None) -> list[dict]:
    """One row per student and assignment of the gradebook: auto and manual points per exercise,
    the totals, the late penalty and a status (``not submitted``, ``needs manual grading``,
    ``graded``; ``late`` is added when the submission came after the due date)."""
    from nbgrader.api import Gradebook, MissingEntry

    from .late import FractionPerDay

    if not isinstance(db_url, str) or "://" not in db_url:
        raise ValueError(f"A gradebook must be an SQLAlchemy URL, got {db_url!r}.")
    plugin = FractionPerDay(config=config)
    _alembic_on_path()
    out = []
    with Gradebook(db_url) as gb:
        for assignment in sorted(gb.assignments, key=lambda a: a.name):
            exercises = []
            for nb in assignment.notebooks:
                for cell in nb.grade_cells:
                    key = exercise_of(cell.name)
                    if key not in exercises:
                        exercises.append(key)
            max_score = float(assignment.max_score)
            for student in sorted(gb.students, key=lambda s: s.id):
                row = {"student": student.id, "assignment": assignment.name, "max": max_score}
                for key in exercises:
                    row[f"{key} auto"] = 0.0
                    row[f"{key} manual"] = ""
                try:
                    sub = gb.find_submission(assignment.name, student.id)
                except MissingEntry:
                    row.update(status="not submitted", seconds_late=0, auto=0.0, manual=0.0)
                    row.update(penalty=0.0, total=0.0)
                    out.append(row)
                    continue
                auto = manual = 0.0
                pending = False
                for nb in sub.notebooks:
                    for grade in nb.grades:
                        key = exercise_of(grade.name)
                        if grade.manual_score is not None:
                            row[f"{key} manual"] = (row[f"{key} manual"] or 0.0) + float(
                                grade.manual_score
                            )
                            manual += float(grade.manual_score)
                        elif grade.auto_score is not None:
                            row[f"{key} auto"] += float(grade.auto_score)
                            auto += float(grade.auto_score)
                        else:
                            pending = True
                late = float(sub.total_seconds_late or 0)
                score = auto + manual
                penalty = plugin.late_submission_penalty(student.id, score, late) if late else 0.0
                status = "needs manual grading" if pending else "graded"
                if late:
                    status += "; late"
                row.update(status=status, seconds_late=late, auto=auto, manual=manual)
                row.update(penalty=penalty, total=score - penalty)
                out.append(row)
    return out


def write_table(rows: list[dict], path) -> pathlib.Path:
    """Write :func:`table`'s rows as CSV (columns: student, assignment, status, seconds late, auto,
    manual, penalty, total, max, then ``<exercise> auto`` / ``<exercise> manual``)."""
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise TypeError(f"Rows must be a list of dicts, got {type(rows).__name__}.")
    path = pathlib.Path(path)
    fields = FIELDS_FIRST + ["total", "max"]
    for row in rows:
        fields += [k for k in row if k not in fields]
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (f"{v:g}" if isinstance(v, float) else v) for k, v in row.items()})
    return path
