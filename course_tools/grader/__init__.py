"""The course's grader: sandboxed batch autograding of submitted notebooks with nbgrader.

Modules, in the order a submission meets them:

* :mod:`~course_tools.grader.common`: settings, submissions and the cells of a notebook;
* :mod:`~course_tools.grader.discover`: the course (assignments generated from the source, with an
  optional overlay of private hidden tests) and the submissions found in a folder;
* :mod:`~course_tools.grader.rebuild`: a submission rebuilt from the source, with guard cells;
* :mod:`~course_tools.grader.scan`: the static scan of student cells;
* :mod:`~course_tools.grader.sandbox`: the bubblewrap sandbox of a kernel;
* :mod:`~course_tools.grader.execute`: execution and scoring of one submission;
* :mod:`~course_tools.grader.feedback`: the student's feedback without hidden tests;
* :mod:`~course_tools.grader.export`: the grades table;
* :mod:`~course_tools.grader.cli`: the batch and the command line ``course-grade``.

What runs inside a student's kernel (comparisons, the guard, the tripwire) is
:mod:`course_lib.grading`.
"""

from .cli import grade_batch, main
from .common import Settings, Submission, exercise_of
from .discover import (
    NotebookInfo,
    check_sources,
    discover,
    notebook_info,
    prepare_course,
    read_submission,
    submitted_assignments,
)
from .export import GRADE_COLUMNS, format_points, read_grades_csv, write_grades_csv
from .feedback import redact_hidden_tests
from .rebuild import cell_names, prune, rebuild, restore_order
from .sandbox import Sandbox
from .scan import copied_source, scan_source

__all__ = [
    "GRADE_COLUMNS",
    "NotebookInfo",
    "Sandbox",
    "Settings",
    "Submission",
    "cell_names",
    "discover",
    "exercise_of",
    "format_points",
    "grade_batch",
    "main",
    "notebook_info",
    "prepare_course",
    "check_sources",
    "submitted_assignments",
    "prune",
    "read_grades_csv",
    "read_submission",
    "rebuild",
    "restore_order",
    "redact_hidden_tests",
    "scan_source",
    "copied_source",
    "write_grades_csv",
]
