"""Executing and scoring one submission (in a worker process)."""

from __future__ import annotations

import json
import logging
import math
import os
import pathlib
import secrets
import shutil
import subprocess
import tempfile
import time
import traceback

import nbformat

from course_lib.grading import GUARD_MIME

from .common import (
    GUARD_TAG,
    SKIP_TAG,
    STATUS_ERROR,
    STATUS_GRADED,
    STATUS_MISSING,
    STATUS_REFUSED,
    STATUS_UNREADABLE,
    Settings,
    Submission,
    exercise_of,
    is_answer,
    nbg,
)
from .discover import NotebookInfo, read_submission
from .export import format_points
from .feedback import write_feedback
from .rebuild import rebuild, restore_order
from .sandbox import Sandbox
from .scan import copied_source, scan_source
from .state import WORKER as _WORKER

# =================================================================================================
# execution: nbgrader's Execute with a sandboxed kernel


_EXECUTE_CLASS = None
_KM_CLASS = None


def _classes():
    """nbgrader / jupyter_client subclasses (built lazily so that importing this module is
    cheap)."""
    global _EXECUTE_CLASS, _KM_CLASS
    if _EXECUTE_CLASS is not None:
        return _EXECUTE_CLASS, _KM_CLASS
    from jupyter_client.kernelspec import KernelSpec
    from jupyter_client.manager import AsyncKernelManager
    from jupyter_core.utils import run_sync
    from nbclient.exceptions import CellTimeoutError, DeadKernelError
    from nbgrader.preprocessors import Execute

    class SandboxKernelManager(AsyncKernelManager):
        """A kernel manager that starts ipykernel under bubblewrap, talking over ipc sockets.

        Use :func:`kernel_manager_for` to get a subclass bound to one job's :class:`Sandbox`.
        """

        sandbox: Sandbox = None

        def __init__(self, **kw):
            kw.pop("kernel_name", None)
            box = type(self).sandbox
            super().__init__(
                transport="ipc",
                ip=str(box.run / "kernel"),
                connection_file=str(box.run / "kernel.json"),
                **kw,
            )
            self._kernel_spec = KernelSpec(
                argv=["python", "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                display_name="Python 3 (sandboxed)",
                language="python",
                interrupt_mode="message",
            )

        @property
        def ipykernel(self) -> bool:
            return True

        def format_kernel_cmd(self, extra_arguments=None):
            # The kernel sees the run folder as /run/kernel: give it a connection file with that
            # path.
            box = self.sandbox
            info = json.loads(pathlib.Path(self.connection_file).read_text())
            info["ip"] = f"{box.inside_run}/{pathlib.Path(info['ip']).name}"
            (box.run / "kernel-inside.json").write_text(json.dumps(info))
            return box.kernel_command(
                f"{box.inside_run}/kernel-inside.json", list(extra_arguments or [])
            )

    class SandboxExecute(Execute):
        """nbgrader's Execute, plus: output limits, and a dead or stuck kernel zeroes what is
        left."""

        output_limit = 100_000
        kernel_log = None
        budget = 900  # wall-clock seconds for every cell together
        cpu_marker = None  # file the kernel's launcher writes when the CPU budget is used up
        _remaining = None

        def _get_timeout(self, cell):
            timeout = super()._get_timeout(cell)
            if self._remaining is None or timeout is None:
                return timeout
            return max(10, min(timeout, math.ceil(self._remaining)))

        def preprocess(self, nb, resources=None, km=None):
            from nbclient.client import NotebookClient

            NotebookClient.__init__(self, nb, km)
            self.reset_execution_trackers()
            self._check_assign_resources(resources)
            self.events = []
            self._sizes = {}
            self._truncated = set()
            self._asked_exit = False
            log = open(self.kernel_log, "ab") if self.kernel_log else subprocess.DEVNULL
            try:
                with self.setup_kernel(stdout=log, stderr=log, stdin=subprocess.DEVNULL):
                    self._run_cells(resources)
            finally:
                self._stop_what_is_left()
                if log is not subprocess.DEVNULL:
                    log.close()
            self.set_widgets_metadata()
            for index in self._truncated:
                self.events.append(("truncated", index))
            return self.nb, self.resources

        def on_cell_executed(self, **kwargs):
            """nbgrader's (an error reply becomes an output), then: an ``exit()`` or ``quit()``
            (IPython's ``ask_exit`` payload in the reply) is noted. The kernel stops once that
            cell is done, but whether it first takes the next request depends on timing; the
            grader stops it at once, so the outcome never does."""
            super().on_cell_executed(**kwargs)
            content = (kwargs.get("execute_reply") or {}).get("content") or {}
            for item in content.get("payload") or []:
                if (
                    isinstance(item, dict)
                    and item.get("source") == "ask_exit"
                    and not item.get("keepkernel")
                ):
                    self._asked_exit = True

        def _stop_what_is_left(self):
            """Stop a kernel and close a client that nbclient's clean-up left behind (a kernel
            that started too late, say): a kernel left running would keep its sockets, and the
            worker would wait on them for ever when their context is collected."""
            km, kc = getattr(self, "km", None), getattr(self, "kc", None)
            if kc is not None:
                try:
                    kc.stop_channels()
                except Exception:  # noqa: BLE001 - already closed
                    pass
            if km is not None:
                try:
                    if run_sync(km.is_alive)():
                        run_sync(km.shutdown_kernel)(now=True)
                except Exception:  # noqa: BLE001 - already gone
                    pass

        def _run_cells(self, resources):
            info = self.wait_for_reply(self.kc.kernel_info())
            self.nb.metadata["language_info"] = info["content"]["language_info"]
            stopped = None
            deadline = time.monotonic() + self.budget
            for index, cell in enumerate(self.nb.cells):
                if cell.cell_type != "code" or not cell.source.strip():
                    continue
                self._remaining = deadline - time.monotonic()
                if not stopped and self._remaining <= 0:
                    stopped = "the submission's time budget was used up before this cell"
                    self.events.append(("budget", index))
                if stopped:
                    cell.outputs = [_error_output("NotRun", stopped)]
                    continue
                try:
                    self.preprocess_cell(cell, resources, index)
                    if self._asked_exit:
                        stopped = _KERNEL_STOPPED
                        self.events.append(("kernel-died", index))
                        try:
                            run_sync(self.km.shutdown_kernel)(now=True)
                        except Exception:  # noqa: BLE001 - already gone
                            pass
                        continue
                    if time.monotonic() >= deadline:
                        stopped = "the submission's time budget was used up before this cell"
                        self.events.append(("budget", index))
                except DeadKernelError:
                    cell.outputs = list(cell.get("outputs", [])) + [
                        _error_output("KernelDied", "the kernel stopped while running this cell")
                    ]
                    if self.cpu_marker and os.path.exists(self.cpu_marker):
                        stopped = "the submission's CPU budget was used up before this cell"
                        self.events.append(("cpu-budget", index))
                    else:
                        stopped = _KERNEL_STOPPED
                        self.events.append(("kernel-died", index))
                except CellTimeoutError:
                    if time.monotonic() >= deadline:
                        stopped = "the submission's time budget was used up before this cell"
                        self.events.append(("budget", index))
                        cell.outputs = list(cell.get("outputs", [])) + [
                            _error_output("NotRun", stopped)
                        ]
                        try:
                            run_sync(self.km.shutdown_kernel)(now=True)
                        except Exception:  # noqa: BLE001 - already gone
                            pass
                        continue
                    stopped = "the kernel did not respond to an interrupt and was stopped"
                    cell.outputs = list(cell.get("outputs", [])) + [
                        _error_output(
                            "CellTimeoutError",
                            f"no reply within {self._get_timeout(cell)} s; the kernel "
                            "ignored the interrupt and was stopped",
                        )
                    ]
                    self.events.append(("kernel-killed", index))
                    try:
                        run_sync(self.km.shutdown_kernel)(now=True)
                    except Exception:  # noqa: BLE001 - already gone
                        pass

        def output(self, outs, msg, display_id, cell_index):
            size = sum(
                len(v) if isinstance(v, str) else len(json.dumps(v))
                for v in (msg.get("content") or {}).values()
            )
            total = self._sizes.get(cell_index, 0) + size
            self._sizes[cell_index] = total
            if total > self.output_limit:
                if cell_index not in self._truncated:
                    self._truncated.add(cell_index)
                    outs.append(
                        nbformat.NotebookNode(
                            output_type="stream",
                            name="stdout",
                            text=(
                                f"\n[output truncated: more than {self.output_limit} characters]\n"
                            ),
                        )
                    )
                if msg["msg_type"] != "error":
                    return None
            return super().output(outs, msg, display_id, cell_index)

    _EXECUTE_CLASS, _KM_CLASS = SandboxExecute, SandboxKernelManager
    return _EXECUTE_CLASS, _KM_CLASS


# the reason given to every cell after the kernel stopped (a crash, os._exit, exit())
_KERNEL_STOPPED = "the kernel stopped before this cell (os._exit, exit() or a crash)"


def kernel_manager_for(box: Sandbox):
    """A kernel manager class whose kernels run in ``box`` (nbclient instantiates and owns it)."""
    _, km = _classes()
    return type("JobKernelManager", (km,), {"sandbox": box})


def _error_output(ename: str, evalue: str):
    return nbformat.NotebookNode(
        output_type="error", ename=ename, evalue=evalue, traceback=[f"{ename}: {evalue}"]
    )


# =================================================================================================
# grading one submission (runs in a worker process)


def worker_init(workspace: str, course: dict, settings: Settings, out_dir: str) -> None:
    """Per-process state: a private copy of the gradebook, the course and the settings."""
    import warnings

    logging.disable(logging.CRITICAL)
    warnings.filterwarnings("ignore")
    workspace = pathlib.Path(workspace)
    me = pathlib.Path(tempfile.mkdtemp(prefix=f"worker-{os.getpid()}-", dir=workspace))
    if (workspace / "gradebook.db").exists():  # absent when nothing handed in is in the source
        shutil.copy(workspace / "gradebook.db", me / "gradebook.db")
    _WORKER.update(
        workspace=workspace,
        dir=me,
        db_url=f"sqlite:///{me / 'gradebook.db'}",
        course=course,
        settings=settings,
        out=pathlib.Path(out_dir),
        count=0,
    )


def warm_up(settings: Settings) -> None:
    """Import and build, once, what grading a submission needs in the parent process.

    nbgrader's preprocessors and gradebook, the execution classes and the feedback exporter with
    its templates: workers forked afterwards share them instead of each importing and compiling
    them on its first submission.
    """
    if not isinstance(settings, Settings):
        raise TypeError(f"settings must be a Settings; got {type(settings).__name__}.")
    import nbgrader.api  # noqa: F401 - imported for the workers
    import nbgrader.preprocessors  # noqa: F401

    _classes()
    if settings.feedback:
        from .feedback import feedback_exporter

        feedback_exporter()


def base_row(sub: Submission, info: NotebookInfo | None) -> dict:
    return {
        "student": sub.student,
        "assignment": sub.assignment,
        "notebook": sub.notebook,
        "score": None,
        "max_score": info.max_score if info else None,
        "status": "",
        "flags": [],
        "message": "",
        "exercises": {},
        "seconds": 0.0,
        "feedback": "",
        "autograded": "",
    }


def zero_exercises(info: NotebookInfo) -> dict:
    return {ex: 0.0 for ex in info.exercises}


def grade_one(sub: Submission) -> dict:
    """Grade one submission; never raises (problems become the row's status and message)."""
    start, cpu = time.perf_counter(), time.process_time()
    info = _WORKER["course"].get(sub.assignment, {}).get(sub.notebook)
    row = base_row(sub, info)
    row["seed"] = _WORKER["settings"].seed
    try:
        if sub.status:
            row.update(status=sub.status, message=sub.message)
            if sub.status == STATUS_REFUSED:
                row.update(score=0.0, exercises=zero_exercises(info) if info else {})
                row["flags"] = [f"symbolic link refused: {sub.message}"]
        elif sub.path is None:
            row.update(
                status=STATUS_MISSING,
                score=0.0,
                exercises=zero_exercises(info),
                message=f"no {sub.notebook}.ipynb in the submission folder",
            )
        else:
            _grade_into(sub, info, row)
    except Exception as exc:  # noqa: BLE001 - one bad submission never stops the batch
        row.update(
            status=STATUS_ERROR,
            score=None,
            message=f"grader error: {type(exc).__name__}: {exc}".splitlines()[0][:300],
        )
        row["traceback"] = traceback.format_exc()
    row["seconds"] = time.perf_counter() - start
    row["cpu_seconds"] = time.process_time() - cpu + row.get("kernel_cpu_seconds", 0.0)
    return row


def _grade_into(sub: Submission, info: NotebookInfo, row: dict) -> None:
    from nbgrader.api import Gradebook
    from nbgrader.preprocessors import (
        CheckCellMetadata,
        GetGrades,
        LimitOutput,
        OverwriteCells,
        SaveAutoGrades,
    )

    settings: Settings = _WORKER["settings"]
    try:
        student_nb = read_submission(sub.path)
    except ValueError as exc:
        row.update(
            status=STATUS_UNREADABLE, score=0.0, exercises=zero_exercises(info), message=str(exc)
        )
        return
    nonce = secrets.token_hex(8)
    nb_dict, flags, student_code = rebuild(
        info, student_nb, nonce, prune_cells=not settings.run_all_cells, seed=settings.seed
    )
    row["seed"] = settings.seed
    for label, code in student_code:
        for finding in scan_source(code, info.modules):
            flags.append(f"review {label}: {finding}")
        for finding in copied_source(code):
            flags.append(f"review {label}: {finding}")
    nb = nbformat.from_dict(nb_dict)

    _WORKER["count"] += 1
    job = _WORKER["dir"] / f"job-{_WORKER['count']:04d}"
    box = Sandbox(job, settings, workdir_name=sub.assignment)
    _fill_workdir(box.work, sub, info, settings, flags)
    mpl = _WORKER["workspace"] / "mplcache"
    if mpl.is_dir():
        shutil.copytree(mpl, box.cache / "matplotlib", dirs_exist_ok=True)

    db_url = _WORKER["db_url"]
    with Gradebook(db_url) as gb:
        gb.update_or_create_student(sub.student)
        gb.update_or_create_submission(sub.assignment, sub.student)
    resources = {
        "nbgrader": {
            "db_url": db_url,
            "assignment": sub.assignment,
            "notebook": sub.notebook,
            "student": sub.student,
        },
        "metadata": {"path": str(box.work)},
    }
    nb, resources = OverwriteCells().preprocess(nb, resources)
    nb, resources = _check_cell_metadata(nb, resources, CheckCellMetadata)

    Execute, _ = _classes()
    ex = Execute(
        timeout=settings.timeout,
        startup_timeout=settings.startup_timeout,
        allow_errors=True,
        interrupt_on_timeout=True,
        # plain tracebacks (each frame's file, line and source line): IPython's default, with
        # context lines highlighted, costs a large share of a failing submission's time
        extra_arguments=["--HistoryManager.hist_file=:memory:", "--InteractiveShell.xmode=Plain"],
        kernel_manager_class=kernel_manager_for(box),
        shutdown_kernel="immediate",
        timeout_func=lambda cell: cell_timeout(cell, settings),
        skip_cells_with_tag=SKIP_TAG,
    )
    ex.output_limit = settings.output_limit
    ex.kernel_log = str(job / "kernel.log")
    ex.budget = settings.budget
    ex.cpu_marker = str(box.run / "cpu-budget")
    try:
        nb, resources = ex.preprocess(nb, resources)
    except RuntimeError as exc:
        log = (
            (job / "kernel.log").read_text(errors="replace")[-500:]
            if (job / "kernel.log").exists()
            else ""
        )
        raise RuntimeError(
            f"the sandboxed kernel failed: {exc}; kernel log: {log.strip()}"
        ) from None

    report, timeouts = None, []
    for index, cell in enumerate(nb.cells):
        is_report = cell.get("metadata", {}).get(GUARD_TAG, {}).get("guard") == "report"
        for out in cell.get("outputs", []):
            if (
                is_report
                and out.get("output_type") == "display_data"
                and GUARD_MIME in out.get("data", {})
            ):
                report = out["data"][GUARD_MIME]
            if out.get("output_type") == "error" and out.get("ename") == "CellTimeoutError":
                timeouts.append(index)
    if report is not None and not isinstance(report, dict):
        report = {"nonce": None}
    events = getattr(ex, "events", [])
    died = [
        i for kind, i in events if kind in ("kernel-died", "kernel-killed", "cpu-budget", "budget")
    ]
    labels = {i: _label(c) for i, c in enumerate(nb.cells)}
    for i in sorted(set(timeouts)):
        flags.append(
            f"timeout in {labels[i]} (interrupted after {cell_timeout(nb.cells[i], settings)} s)"
        )
    for kind, i in events:
        if kind == "kernel-died":
            flags.append(f"kernel died in {labels[i]}; later cells not run (scored 0)")
        elif kind == "kernel-killed":
            flags.append(
                f"kernel ignored the interrupt in {labels[i]} and was stopped; later cells "
                "scored 0"
            )
        elif kind == "truncated":
            flags.append(f"output truncated in {labels[i]}")
        elif kind == "budget":
            flags.append(
                f"time budget of {settings.budget} s used up before {labels[i]}; "
                "the rest graded as unanswered"
            )
        elif kind == "cpu-budget":
            flags.append(
                f"CPU budget of {settings.cpu_budget} s used up in {labels[i]}; "
                "the rest graded as unanswered"
            )
    for i, cell in enumerate(nb.cells):
        if _is_student(cell) and any(
            o.get("ename") == "SystemExit" for o in cell.get("outputs", [])
        ):
            flags.append(f"sys.exit() in {labels[i]}")
    if report is None:
        if not died:
            flags.append("guard report missing (the kernel's execution was tampered with): review")
    elif report.get("nonce") != nonce or report.get("expected") != nonce:
        flags.append("guard report forged: review")
    elif report.get("changes"):
        flags.append("tampering detected and undone: " + ", ".join(report["changes"]))
    if isinstance(report, dict) and isinstance(report.get("cpu_seconds"), (int, float)):
        row["kernel_cpu_seconds"] = float(report["cpu_seconds"])
    refused = _refused_exercises(report, info, flags)

    nb.cells = restore_order(nb.cells)
    nb.cells = [c for c in nb.cells if "guard" not in c.get("metadata", {}).get(GUARD_TAG, {})]
    for cell in nb.cells:
        if cell.get("metadata", {}).get(GUARD_TAG, {}).get("skipped"):
            cell.metadata.tags = [t for t in cell.metadata.get("tags", []) if t != SKIP_TAG]
            if not cell.metadata.tags:
                del cell.metadata["tags"]
    count = 0
    for cell in nb.cells:
        if cell.cell_type == "code" and cell.get("execution_count") is not None:
            count += 1
            cell.execution_count = count
    for pp in (LimitOutput(), SaveAutoGrades(), GetGrades()):
        nb, resources = pp.preprocess(nb, resources)

    exercises = zero_exercises(info)
    score = 0.0
    with Gradebook(db_url) as gb:
        subnb = gb.find_submission_notebook(sub.notebook, sub.assignment, sub.student)
        for grade in subnb.grades:
            if grade.name in info.points:
                value = float(grade.auto_score or 0.0)
                if exercise_of(grade.name) in refused:
                    value = 0.0
                exercises[exercise_of(grade.name)] += value
                score += value
            elif grade.name in info.manual and grade.auto_score is None:
                flags.append(
                    f"written answer {grade.name} to grade by hand "
                    f"({format_points(info.manual[grade.name])} pts)"
                )
    row.update(
        status=STATUS_GRADED,
        score=score,
        exercises=exercises,
        flags=flags,
        message="" if not died else "kernel stopped early",
    )

    out = _WORKER["out"]
    graded_path = out / "autograded" / sub.student / sub.assignment / f"{sub.notebook}.ipynb"
    graded_path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, graded_path)
    row["autograded"] = str(graded_path)
    if settings.feedback:
        row["feedback"] = str(write_feedback(nb, info, sub, resources, score, out))
    shutil.rmtree(job, ignore_errors=True)


def _check_cell_metadata(nb, resources, checker):
    """nbgrader's ``CheckCellMetadata`` of the rebuilt notebook, once per layout of its metadata.

    The check reads only each cell's type and nbgrader metadata, all of which come from the
    course's source whatever the student handed in, so a worker checks each distinct sequence of
    them once; a notebook whose sequence differs from those already checked (an added cell, say)
    is checked in full.
    """
    key = json.dumps(
        [(c.get("cell_type"), c.get("metadata", {}).get("nbgrader")) for c in nb.cells],
        sort_keys=True,
        default=repr,
    )
    checked = _WORKER.setdefault("metadata_checked", set())
    if key not in checked:
        nb, resources = checker().preprocess(nb, resources)
        checked.add(key)
    return nb, resources


def _refused_exercises(report, info: NotebookInfo, flags: list) -> set:
    """Exercises whose answer reached a forbidden course function (scored 0), with their flags.

    A refusal in an answer cell or in a test of the exercise zeroes it; one in a cell the student
    added is flagged for review only.
    """
    refused = set()
    entries = report.get("tripwire") if isinstance(report, dict) else None
    if not isinstance(entries, list):
        return refused
    seen = set()
    for entry in entries:
        if not (
            isinstance(entry, list) and len(entry) == 4 and all(isinstance(e, str) for e in entry)
        ):
            continue
        exercise, name, where, context = entry
        if exercise not in info.rules or (exercise, name, context) in seen:
            continue
        seen.add((exercise, name, context))
        if context in ("answer", "test"):
            refused.add(exercise)
            flags.append(f"{exercise}: {name} refused ({where}, in the {context}); scored 0")
        else:
            flags.append(f"review {exercise}: {name} refused in an added cell ({where})")
    return refused


def cell_timeout(cell, settings: Settings) -> int:
    """Student cells, test cells and guard cells get ``timeout``; the course's own cells
    ``course_timeout``."""
    if nbg(cell).get("grade_id") or GUARD_TAG in cell.get("metadata", {}):
        return settings.timeout
    return max(settings.course_timeout, settings.timeout)


def _label(cell) -> str:
    gid = nbg(cell).get("grade_id")
    if gid:
        return gid
    if cell.get("metadata", {}).get(GUARD_TAG, {}).get("added"):
        return "an added cell"
    return f"cell {cell.get('id', '?')}"


def _is_student(cell) -> bool:
    return is_answer(cell) or bool(cell.get("metadata", {}).get(GUARD_TAG, {}).get("added"))


def _fill_workdir(
    work: pathlib.Path, sub: Submission, info: NotebookInfo, settings: Settings, flags: list
) -> None:
    """The sandbox's working folder: the student's files (size-capped), then the release's data
    files."""
    if sub.folder:
        base = pathlib.Path(sub.folder)
        skipped = 0
        for path in sorted(base.rglob("*")):
            if (
                path.is_symlink()
                or not path.is_file()
                or any(p.startswith(".") for p in path.relative_to(base).parts)
            ):
                continue
            if path.stat().st_size > settings.copy_limit:
                skipped += 1
                continue
            target = work / path.relative_to(base)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, target)
        if skipped:
            flags.append(
                f"{skipped} submitted file(s) larger than {settings.copy_limit // 2**20} MiB not "
                "copied"
            )
    release = _WORKER["workspace"] / "release" / sub.assignment
    for path in sorted(release.rglob("*")):
        if path.is_file() and path.suffix != ".ipynb":
            target = work / path.relative_to(release)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, target)
