#!/usr/bin/env python3
"""Generate the student notebooks ``notebooks/NN_topic/`` from ``solutions/NN_topic/`` with nbgrader.

Every chapter folder of ``solutions/`` is one nbgrader assignment. ``nbgrader generate_assignment``
(run here as a library, with the configuration of ``nbgrader_config.py`` and a throw-away gradebook
in a temporary folder) removes the solution code, the hidden tests and every output, locks the test
cells and records checksums. The notebooks are then written in the normalised form of
``tools/execute_notebooks.py`` (sorted keys, one-space indentation, cell ids ``cell-000``, ...), so
that generating twice gives a byte-identical tree.

    python tools/make_student_notebooks.py            # rewrite notebooks/
    python tools/make_student_notebooks.py --check    # exit 1 (with a summary) if notebooks/ is stale
    python tools/make_student_notebooks.py --source DIR --release DIR   # another course folder

Without nbgrader importable (e.g. the system ``python3``) the script re-executes itself with the
repository's ``.venv/bin/python`` when that exists.
"""

from __future__ import annotations

import argparse
import difflib
import filecmp
import json
import logging
import os
import pathlib
import shutil
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIG_FILE = ROOT / "nbgrader_config.py"
_REEXEC_FLAG = "COURSE_MAKE_NOTEBOOKS_REEXEC"


def _venv_on_path() -> None:
    """nbgrader runs ``alembic`` (a console script of the environment) when it creates a gradebook."""
    bindir = os.path.dirname(os.path.abspath(sys.executable))
    if bindir not in os.environ.get("PATH", "").split(os.pathsep):
        os.environ["PATH"] = bindir + os.pathsep + os.environ.get("PATH", "")


def _ensure_nbgrader() -> None:
    """Re-execute with the repository's virtual environment when nbgrader is missing."""
    try:
        import nbgrader  # noqa: F401
    except ImportError:
        venv_python = ROOT / ".venv" / "bin" / "python"
        in_venv = pathlib.Path(sys.prefix).resolve() == (ROOT / ".venv").resolve()
        if venv_python.exists() and not in_venv and not os.environ.get(_REEXEC_FLAG):
            os.environ[_REEXEC_FLAG] = "1"
            os.execv(str(venv_python), [str(venv_python), str(pathlib.Path(__file__).resolve()), *sys.argv[1:]])
        sys.exit("make_student_notebooks: nbgrader is not installed; run `make notebooks` (it creates .venv).")


def assignment_folders(source: pathlib.Path) -> list[pathlib.Path]:
    """The assignment folders of a source tree: sub-folders holding at least one notebook."""
    if not source.is_dir():
        return []
    return sorted(
        p for p in source.iterdir()
        if p.is_dir() and not p.name.startswith((".", "_")) and any(p.glob("*.ipynb"))
    )


def nbgrader_config(overrides: dict | None = None):
    """The course's nbgrader configuration (``nbgrader_config.py``) with ``overrides`` applied.

    ``overrides`` maps ``"Class.trait"`` to a value.
    """
    from traitlets.config import Config
    from traitlets.config.loader import PyFileConfigLoader

    config = PyFileConfigLoader(CONFIG_FILE.name, path=str(CONFIG_FILE.parent)).load_config()
    extra = Config()
    for key, value in (overrides or {}).items():
        cls, trait = key.split(".")
        extra[cls][trait] = value
    config.merge(extra)
    return config


def normalise_student(nb):
    """Student form of a generated notebook, in the repository's normalised layout (in place).

    Reuses :func:`execute_notebooks.normalise` (metadata, cell ids) and then drops every output and
    execution count, so no cell carries a result.
    """
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from execute_notebooks import normalise
    finally:
        sys.path.pop(0)
    normalise(nb)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
    return nb


def _fast_gradebooks() -> None:
    """Make throw-away gradebooks cheap: the alembic revision is read in-process (nbgrader would
    start an ``alembic heads`` subprocess) and SQLite does not wait for the disk on every commit."""
    import nbgrader
    import nbgrader.api
    from sqlalchemy import event
    from sqlalchemy.engine import Engine

    if getattr(nbgrader.api, "_course_fast", False):
        return
    from alembic.config import Config
    from alembic.script import ScriptDirectory

    cfg = Config()
    cfg.set_main_option("script_location", os.path.join(os.path.dirname(nbgrader.__file__), "alembic"))
    head = ScriptDirectory.from_config(cfg).get_current_head()
    nbgrader.api.get_alembic_version = lambda: head

    @event.listens_for(Engine, "connect")
    def _sqlite_pragmas(dbapi_connection, _record):
        if type(dbapi_connection).__module__.startswith("sqlite3"):
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA synchronous=OFF")
            cursor.execute("PRAGMA journal_mode=MEMORY")
            cursor.close()

    nbgrader.api._course_fast = True


def notebook_text(nb) -> str:
    """The normalised JSON text of a notebook (sorted keys, indent 1, trailing newline)."""
    return json.dumps(nb, sort_keys=True, indent=1, ensure_ascii=False) + "\n"


def generate(source: pathlib.Path, dest: pathlib.Path, *, assignments=None, db_url: str | None = None,
             keep_release: pathlib.Path | None = None) -> list[str]:
    """Run ``nbgrader generate_assignment`` for each assignment of ``source`` into ``dest``.

    ``dest/<assignment>/`` is replaced for every generated assignment. ``db_url`` is the gradebook
    that receives the assignments (cells, points, hidden tests); without it, nbgrader's ``--no-db``
    mode is used and its ``SaveCells`` step (which only writes to the gradebook) is left out, so no
    gradebook is made at all. Returns the generated assignment ids.
    """
    import nbformat
    from nbgrader.converters import GenerateAssignment
    from nbgrader.coursedir import CourseDirectory
    from nbgrader.preprocessors import SaveCells

    _venv_on_path()
    source = pathlib.Path(source).resolve()
    dest = pathlib.Path(dest).resolve()
    folders = assignment_folders(source)
    if assignments is not None:
        wanted = set(assignments)
        folders = [f for f in folders if f.name in wanted]
        missing = wanted - {f.name for f in folders}
        if missing:
            raise ValueError(f"Assignments must be folders of {source} holding notebooks; not found: {sorted(missing)}.")
    logging.getLogger("traitlets").setLevel(logging.ERROR)
    done = []
    with tempfile.TemporaryDirectory(prefix="course-generate-") as tmp:
        tmp = pathlib.Path(tmp)
        release = tmp / "release"
        overrides = {
            "CourseDirectory.root": str(tmp),
            "CourseDirectory.source_directory": str(source),
            "CourseDirectory.release_directory": str(release),
            "CourseDirectory.db_url": db_url or f"sqlite:///{tmp / 'unused-gradebook.db'}",
            "GenerateAssignment.force": True,
        }
        if db_url is None:
            overrides["GenerateAssignment.no_database"] = True
            overrides["GenerateAssignment.preprocessors"] = [
                pp for pp in GenerateAssignment.class_traits()["preprocessors"].default() if pp is not SaveCells]
        else:
            _fast_gradebooks()
        config = nbgrader_config(overrides)
        for folder in folders:
            coursedir = CourseDirectory(config=config, assignment_id=folder.name)
            converter = GenerateAssignment(coursedir=coursedir, config=config)
            converter.log.setLevel(logging.ERROR)
            converter.start()
            out = release / folder.name
            for path in sorted(out.rglob("*.ipynb")):
                nb = nbformat.read(path, as_version=4)
                path.write_text(notebook_text(normalise_student(nb)), encoding="utf-8")
            target = dest / folder.name
            if target.exists():
                shutil.rmtree(target)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copytree(out, target)
            for p in [target, *target.rglob("*")]:
                os.chmod(p, 0o755 if p.is_dir() else 0o644)
            done.append(folder.name)
        if keep_release is not None:
            shutil.copytree(release, keep_release, dirs_exist_ok=True)
    return done


def tree(root: pathlib.Path, assignments) -> dict[str, pathlib.Path]:
    """Files of the given assignment folders, by path relative to ``root``."""
    files = {}
    for name in assignments:
        base = root / name
        if base.is_dir():
            for p in sorted(base.rglob("*")):
                if p.is_file():
                    files[str(p.relative_to(root))] = p
    return files


def compare(expected_root: pathlib.Path, actual_root: pathlib.Path, expected_names, actual_names) -> list[str]:
    """Differences between two generated trees (empty when identical).

    A few lines of diff per differing notebook come first, then one summary line per file
    (``differs:``, ``missing:``, ``stale:``), so the end of the output names every file.
    """
    expected = tree(expected_root, expected_names)
    actual = tree(actual_root, actual_names)
    details, summary = [], []
    for rel in sorted(set(expected) | set(actual)):
        if rel not in actual:
            summary.append(f"missing: {actual_root.name}/{rel}")
        elif rel not in expected:
            summary.append(f"stale:   {actual_root.name}/{rel} (its source is gone)")
        elif not filecmp.cmp(expected[rel], actual[rel], shallow=False):
            summary.append(f"differs: {actual_root.name}/{rel}")
            try:
                a = actual[rel].read_text(encoding="utf-8").splitlines()
                b = expected[rel].read_text(encoding="utf-8").splitlines()
            except UnicodeDecodeError:
                continue
            diff = list(difflib.unified_diff(a, b, "committed", "regenerated", n=0, lineterm=""))[2:]
            details.append(f"{actual_root.name}/{rel}: {sum(1 for d in diff if d[:1] in '+-')} changed line(s)")
            details.extend("    " + (d if len(d) <= 150 else d[:147] + "...") for d in diff[:6])
    if summary:
        summary.append(f"{len(summary)} file(s) out of date: run python tools/make_student_notebooks.py")
    return details + summary


def release_folders(release: pathlib.Path) -> list[str]:
    """Assignment folders present in a release tree (folders holding notebooks)."""
    return [p.name for p in assignment_folders(release)]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="regenerate into a temporary folder and compare")
    ap.add_argument("--source", type=pathlib.Path, default=ROOT / "solutions", help="source folder (default solutions/)")
    ap.add_argument("--release", type=pathlib.Path, default=ROOT / "notebooks", help="release folder (default notebooks/)")
    ap.add_argument("assignments", nargs="*", help="only these assignment folders (default: all)")
    args = ap.parse_args(argv)
    _ensure_nbgrader()
    only = args.assignments or None
    if args.check:
        with tempfile.TemporaryDirectory(prefix="course-check-") as tmp:
            fresh = pathlib.Path(tmp) / args.release.name
            names = generate(args.source, fresh, assignments=only)
            current = only or release_folders(args.release)
            problems = compare(fresh, args.release, names, current)
        if problems:
            print(f"{args.release} differs from what {args.source} generates:")
            print("\n".join(problems))
            return 1
        print(f"{args.release}: up to date ({len(names)} assignment(s))")
        return 0
    names = generate(args.source, args.release, assignments=only)
    if not only:
        for stale in sorted(set(release_folders(args.release)) - set(names)):
            shutil.rmtree(args.release / stale)
            print(f"removed {args.release.name}/{stale} (no source)")
    for name in names:
        print(f"generated {args.release.name}/{name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
