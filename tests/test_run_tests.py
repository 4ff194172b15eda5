"""The tier runner of ``make test`` (``tools/run_tests.py``): which notebooks it runs, how it
restricts itself to one chapter, and how it counts."""

from __future__ import annotations

import importlib.util
import json
import os
import pathlib
import subprocess
import sys

import pytest

from course_tools import run_tests as R

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _course(tmp_path):
    for name in ("01_a", "02_b", "03_c"):
        (tmp_path / "solutions" / name).mkdir(parents=True)
        (tmp_path / "solutions" / name / f"{name}.ipynb").write_text(json.dumps({"cells": []}))
    # what JupyterLab leaves beside a chapter: never a notebook of the course
    (tmp_path / "solutions" / "02_b" / "02_b-Copy1.ipynb").write_text("{}")
    (tmp_path / "solutions" / "02_b" / ".ipynb_checkpoints").mkdir()
    (tmp_path / "solutions" / "02_b" / ".ipynb_checkpoints" / "02_b-checkpoint.ipynb").write_text(
        "{}"
    )
    (tmp_path / "solutions" / "04_empty").mkdir()
    return tmp_path


def test_only_each_chapters_own_notebook_is_run(tmp_path):
    root = _course(tmp_path)
    assert [p.name for p in R.chapter_notebooks(root)] == [
        "01_a.ipynb",
        "02_b.ipynb",
        "03_c.ipynb",
    ]
    assert [p.name for p in R.chapter_notebooks(root, "02")] == ["02_b.ipynb"]
    assert [p.name for p in R.chapter_notebooks(root, "02_b")] == ["02_b.ipynb"]


def test_the_real_chapters_and_a_chapter_option():
    names = [p.stem for p in R.chapter_notebooks()]
    assert (
        names
        and names == sorted(names)
        and all(p.parent.name == p.stem for p in R.chapter_notebooks())
    )
    first = names[0]
    assert R.resolve_chapter(first.split("_", 1)[0]) == first
    with pytest.raises(SystemExit, match="--chapter must name one chapter"):
        R.resolve_chapter("no_such_chapter")
    tiers = {tier: (argv, env) for tier, argv, env in R.commands(R.TIERS, chapter=first)}
    assert tiers["notebooks"][0][-1].endswith(f"{first}/{first}.ipynb")
    assert tiers["grading"][1] == {"GRADING_CHAPTERS": first} and tiers["browser"][1] == {
        "BROWSER_CHAPTERS": first
    }
    assert tiers["unit"][0][-2:] == ["-k", first]


def test_every_tier_runs_and_the_summary_counts(tmp_path):
    quick = dict((t, a) for t, a, _e in R.commands(["lint", "unit"], quick=True))
    assert "not slow" in " ".join(quick["unit"]) and "-n" in quick["unit"]
    envs = {t: e for t, _a, e in R.commands(["unit"], quick=True)}
    assert envs["unit"] == {"COURSE_QUICK": "1"}  # fewer property examples
    assert {t: e for t, _a, e in R.commands(["unit"])}["unit"] == {}  # make test: all of them
    assert R.TIERS[0] == "lint" and "ruff" in " ".join(quick["lint"])  # style errors fail first
    full = [t for t, _a, _e in R.commands(R.TIERS)]
    assert full == ["lint", "unit", "notebooks", "grading", "browser", "book", "hub"]
    ok = tmp_path / "test_ok.py"
    ok.write_text("def test_a():\n    assert True\n\ndef test_b():\n    assert True\n")
    bad = tmp_path / "test_bad.py"
    bad.write_text("def test_c():\n    assert 1 == 2\n")
    py = [
        sys.executable,
        "-m",
        "pytest",
        "-p",
        "no:cacheprovider",
        "-q",
        "-o",
        "addopts=",
        "--rootdir",
        str(tmp_path),
    ]
    quiet = {"PYTEST_DISABLE_PLUGIN_AUTOLOAD": "1"}  # the installed plugins are not needed here
    status, seconds, counts, cpu = R.run("x", py + [str(ok)], quiet)
    assert (status, counts) == (0, {"passed": 2}) and seconds > 0 and cpu > 0
    status, _s, counts, _cpu = R.run("y", py + [str(ok), str(bad)], quiet)
    assert status == 1 and counts == {"failed": 1, "passed": 2}


def test_waits_for_the_background_system_packages(tmp_path, capsys):
    status = tmp_path / "system-packages.status"
    (tmp_path / "system-packages.log").write_text("system packages: installing chromium\n")
    assert R.wait_for_system_packages(status, bound=0.2) == 1  # never came: a failure
    assert "no status after" in capsys.readouterr().out
    status.write_text("0\n")
    assert R.wait_for_system_packages(status, bound=5) == 0
    out = capsys.readouterr().out
    assert "installing chromium" in out and "status 0" in out
    status.write_text("1\n")
    assert R.wait_for_system_packages(status, bound=5) == 1


def test_the_system_packages_are_awaited_before_the_tiers_that_need_them():
    assert set(R.NEEDS_SYSTEM_PACKAGES) == {"grading", "browser", "book", "hub"}
    tiers = [t for t, _a, _e in R.commands(R.TIERS)]
    first = min(tiers.index(t) for t in R.NEEDS_SYSTEM_PACKAGES)
    assert all(t not in R.NEEDS_SYSTEM_PACKAGES for t in tiers[:first])


def test_system_packages_status_file(tmp_path):
    """The status file is written whole (never half) and a wrong argument changes nothing (the
    install itself is left to make test: a second apt-get beside it would wait on its lock)."""

    script = ROOT / "tools" / "ensure_system_packages.py"
    spec = importlib.util.spec_from_file_location("ensure_system_packages", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    status = tmp_path / "st"
    module._write_status(str(status), 1)
    assert status.read_text() == "1\n" and not (tmp_path / "st.tmp").exists()
    bad = subprocess.run([sys.executable, str(script), "--nope"], capture_output=True, text=True)
    assert bad.returncode == 2 and "usage" in bad.stderr


def test_tiers_side_by_side_wait_for_what_they_need(tmp_path, capsys):
    """With --jobs 2, two tiers run at once, a tier waits for the status file it needs, each
    tier's output is kept in its own log and printed whole, and each is timed and measured."""
    status = tmp_path / "system-packages.status"
    slow = tmp_path / "slow.py"
    slow.write_text(
        "import pathlib, sys, time\n"
        "print('slow tier begins', flush=True)\n"
        "time.sleep(0.5)\n"
        f"pathlib.Path({str(status)!r}).write_text('0\\n')\n"
        "sum(range(3 * 10**6))\n"
        "print('1 passed in 0.6s')\n"
    )
    waiting = tmp_path / "waiting.py"
    waiting.write_text(
        f"import pathlib, sys\nassert pathlib.Path({str(status)!r}).exists()\n"
        "print('1 failed, 2 passed in 0.1s')\nsys.exit(1)\n"
    )
    planned = [
        ("waiting", [sys.executable, str(waiting)], {}),
        ("slow", [sys.executable, str(slow)], {}),
    ]
    rows = R.run_side_by_side(planned, 2, {"waiting": [status]}, tmp_path / "logs", bound=60)
    assert [r[0] for r in rows] == ["waiting", "slow"]
    (w, w_status, w_seconds, w_counts, _l, w_cpu), (s, s_status, _s, s_counts, _l2, s_cpu) = rows
    assert (w_status, w_counts) == (1, {"failed": 1, "passed": 2})
    assert (s_status, s_counts) == (0, {"passed": 1})
    assert s_cpu > w_cpu >= 0 and w_seconds > 0
    out = capsys.readouterr().out
    # the waiting tier started only once the slow tier had written the status
    assert out.index("--- slow: started") < out.index("--- waiting: started")
    assert (
        "slow tier begins" in out
        and "slow tier begins" in (tmp_path / "logs/slow.log").read_text()
    )
    assert "--- waiting: FAILED" in out and "--- slow: ok" in out


def test_a_status_that_never_comes_lets_the_tier_run_and_report(tmp_path, capsys):
    never = tmp_path / "never.status"
    ok = [sys.executable, "-c", "print('1 passed in 0.0s')"]
    rows = R.run_side_by_side([("t", ok, {})], 2, {"t": [never]}, tmp_path / "logs", bound=0.3)
    assert rows[0][1] == 0 and rows[0][3] == {"passed": 1}
    assert "never: no status after" in capsys.readouterr().out


def test_jobs_must_be_positive(capsys):
    with pytest.raises(SystemExit):
        R.main(["--jobs", "0", "lint"])
    assert "--jobs must be a whole number of at least 1; got 0" in capsys.readouterr().err


def test_quick_runs_draw_fewer_property_examples(monkeypatch):
    import property_support

    assert property_support.examples(25) == (5 if property_support.QUICK else 25)
    monkeypatch.setattr(property_support, "QUICK", True)
    assert [property_support.examples(n) for n in (1, 12, 40)] == [1, 3, 8]
    monkeypatch.setattr(property_support, "QUICK", False)
    assert property_support.examples(12) == 12
    for bad in (0, -3, 2.5, True, "9"):
        with pytest.raises(ValueError, match="positive whole number"):
            property_support.examples(bad)


def test_machine_cpu_reads_proc_stat(tmp_path):
    stat = tmp_path / "stat"
    stat.write_text("cpu  300 0 100 500 100 0 0 0 0 0\ncpu0 1 2 3 4\n")
    hz = os.sysconf("SC_CLK_TCK")
    assert R.machine_cpu(stat) == (400 / hz, 1000 / hz)
    line = R._machine_line((0.0, 0.0), (400 / hz, 1000 / hz), 2)
    assert "40% of 2 cores" in line
    (tmp_path / "other").write_text("intr 1 2 3\n")
    assert R.machine_cpu(tmp_path / "other") is None
    assert R.machine_cpu(tmp_path / "missing") is None
    assert "not measured" in R._machine_line(None, (1.0, 2.0), 2)
