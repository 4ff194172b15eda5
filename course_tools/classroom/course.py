"""The instructor's course folder: nbgrader's layout, the course's settings, the gradebook.

::

    ~/course/                       (mode 0700: the instructor's only)
        nbgrader_config.py          written by ``init`` (never overwritten)
        gradebook.db                the one gradebook: autograding and Formgrader write here
        source/<assignment>/        the instructor versions (with rubric.yaml, never released)
        release/ submitted/ autograded/ feedback/   nbgrader's folders
        grading/                    the sandboxed grader's output (grades.json, feedback HTML)
"""

from __future__ import annotations

import os
import pathlib
import shutil

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_COURSE_ID = "bezier_bsplines_nurbs"
DEFAULT_EXCHANGE = "/srv/nbgrader/exchange"
IGNORE = [".ipynb_checkpoints", "*.pyc", "__pycache__", "feedback", ".pytest_cache", "rubric.yaml"]

CONFIG_TEMPLATE = '''\
"""nbgrader configuration of this course folder (written by python -m course_tools.classroom init).

The gradebook is {db_file} (autograding with the course's grader and Formgrader both write there).
"""

c = get_config()  # noqa: F821 (provided by nbgrader)

c.CourseDirectory.root = {root!r}
c.CourseDirectory.course_id = {course_id!r}
c.CourseDirectory.db_url = {db_url!r}
# rubric.yaml holds the graders' rubrics: never released to students
c.CourseDirectory.ignore = {ignore!r}
c.Exchange.root = {exchange!r}

# student stubs and limits, as in the course repository's nbgrader_config.py
c.ClearSolutions.code_stub = {{"python": "# YOUR CODE HERE\\nraise NotImplementedError()"}}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
c.Execute.timeout = 30
c.LimitOutput.max_lines = 1000
c.LimitOutput.max_traceback = 100

# late submissions: nbgrader's rule (submission time after the assignment's due date), the penalty
# a fraction of the notebook's score per started day late
c.AssignLatePenalties.plugin_class = "course_tools.classroom.late.FractionPerDay"
c.FractionPerDay.fraction_per_day = 0.1
c.FractionPerDay.max_fraction = 1.0

# feedback with the hand grades (nbgrader generate_feedback, Formgrader): no rubric, hidden tests
# shown as passed/failed only
c.GenerateFeedback.preprocessors = [
    "course_tools.classroom.feedback.HideGraderOnly",
    "nbgrader.preprocessors.GetGrades",
    "nbconvert.preprocessors.CSSHTMLHeaderPreprocessor",
]

# zip_collect from an LMS download (Moodle: "Download all submissions"; Canvas: "Download
# Submissions"): put the zip into downloaded/<assignment>/archive/ and run
# nbgrader zip_collect <assignment>; both file-name patterns are recognised
c.LmsFileNameCollector.roster = ""  # roster CSV (student_id,lms_id,name,email,...)
c.ZipCollectApp.collector_plugin = "course_tools.classroom.lms.LmsFileNameCollector"
'''


def gradebook_url(course_dir) -> str:
    """The course folder's gradebook (an SQLite file in the folder itself)."""
    if not isinstance(course_dir, (str, pathlib.Path)):
        raise TypeError(f"A course folder must be a path, got {type(course_dir).__name__}.")
    return "sqlite:///" + str(pathlib.Path(course_dir).expanduser().resolve() / "gradebook.db")


def init_course(
    course_dir,
    *,
    source=None,
    assignments=None,
    course_id: str = DEFAULT_COURSE_ID,
    exchange: str = DEFAULT_EXCHANGE,
) -> pathlib.Path:
    """Create (or complete) a course folder: copy the assignments' sources (notebook, rubric and
    other files) into ``source/`` and write ``nbgrader_config.py`` if it is not there. Existing
    files are never overwritten. Returns the folder."""
    if not isinstance(course_id, str) or not course_id or "+" in course_id or "/" in course_id:
        raise ValueError(
            f"A course id must be a non-empty name without '+' or '/', got {course_id!r}."
        )
    if not isinstance(exchange, str) or not os.path.isabs(exchange):
        raise ValueError(f"The exchange must be an absolute path, got {exchange!r}.")
    folder = pathlib.Path(course_dir).expanduser().resolve()
    if folder == ROOT or ROOT in folder.parents:
        raise ValueError(f"A course folder must lie outside the course repository, got {folder}.")
    source = pathlib.Path(source or ROOT / "solutions").resolve()
    if not source.is_dir():
        raise ValueError(f"The source must be a folder of assignments; {source} is not a folder.")
    available = sorted(p.parent.name for p in source.glob("*/*.ipynb") if p.stem == p.parent.name)
    chosen = list(assignments) if assignments else available
    for name in chosen:
        if name not in available:
            raise ValueError(
                f"An assignment must be a folder of {source} holding <name>/<name>.ipynb; "
                f"{name!r} is not (there are: {', '.join(available)})."
            )
    folder.mkdir(parents=True, exist_ok=True)
    os.chmod(folder, 0o700)
    for name in chosen:
        dest = folder / "source" / name
        for path in sorted((source / name).rglob("*")):
            rel = path.relative_to(source / name)
            if any(part.startswith(".") for part in rel.parts) or path.is_dir():
                continue
            target = dest / rel
            if not target.exists():
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(path, target)
    config = folder / "nbgrader_config.py"
    if not config.exists():
        config.write_text(
            CONFIG_TEMPLATE.format(
                root=str(folder),
                course_id=course_id,
                db_url=gradebook_url(folder),
                db_file=folder / "gradebook.db",
                ignore=IGNORE,
                exchange=exchange,
            ),
            encoding="utf-8",
        )
    return folder


def load_course_config(course_dir):
    """The traitlets configuration of the course folder's ``nbgrader_config.py``."""
    from traitlets.config.loader import PyFileConfigLoader

    folder = pathlib.Path(course_dir).expanduser().resolve()
    if not (folder / "nbgrader_config.py").is_file():
        raise ValueError(
            f"A course folder must hold nbgrader_config.py (run init first); {folder} does not."
        )
    return PyFileConfigLoader("nbgrader_config.py", str(folder)).load_config()


def source_dir(course_dir, config=None) -> pathlib.Path:
    """The folder of the course's assignment sources (``CourseDirectory.source_directory`` of its
    ``nbgrader_config.py``, relative to the course folder; ``source/`` by default).

    Raises
    ------
    TypeError
        If ``course_dir`` is not a path.
    ValueError
        If the folder holds no ``nbgrader_config.py``.
    """
    if not isinstance(course_dir, (str, pathlib.Path)):
        raise TypeError(f"A course folder must be a path, got {type(course_dir).__name__}.")
    folder = pathlib.Path(course_dir).expanduser().resolve()
    config = config if config is not None else load_course_config(folder)
    source = pathlib.Path(config.CourseDirectory.get("source_directory", "source"))
    return source if source.is_absolute() else folder / source
