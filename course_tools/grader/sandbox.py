"""The bubblewrap sandbox a kernel runs in."""

from __future__ import annotations

import contextlib
import os
import pathlib
import shutil
import subprocess
import sys

from .common import BWRAP, SANDBOX_UID, Settings

# =================================================================================================
# the sandbox


class Sandbox:
    """bubblewrap command line for one kernel.

    Read-only: /usr (and the /bin, /lib... links), a few files of /etc, the Python installation,
    the virtual environment and the ``course_lib`` package. Writable: ``work`` (a private copy of
    the submission folder, the kernel's working directory and $HOME, seen as
    ``/home/student/<assignment>``), ``cache`` (matplotlib and IPython caches, ``/cache``) and
    ``run`` (the connection file and the kernel's ipc sockets, ``/run/kernel``). Nothing else of
    the machine is visible, not even the names of the grader's folders: not the repository, the
    solutions, the gradebook or the other jobs.
    """

    def __init__(self, job_dir: pathlib.Path, settings: Settings, workdir_name: str = "work"):
        self.job = job_dir
        self.work = job_dir / "work"
        self.run = job_dir / "run"
        self.cache = job_dir / "cache"
        self.settings = settings
        self.inside_work = f"/home/student/{workdir_name}"
        self.inside_run = "/run/kernel"
        for d in (self.work, self.run, self.cache):
            d.mkdir(parents=True, exist_ok=True)

    @staticmethod
    def readonly_paths() -> list[str]:
        import course_lib

        paths = []
        for p in (
            sys.base_prefix,
            sys.prefix,
            os.path.dirname(os.path.abspath(course_lib.__file__)),
        ):
            p = os.path.realpath(p)
            if not p.startswith("/usr/") and p not in paths:
                paths.append(p)
        return paths

    @staticmethod
    def course_parent() -> pathlib.Path:
        """The folder holding the ``course_lib`` package the grader imports."""
        import course_lib

        return pathlib.Path(os.path.realpath(os.path.dirname(course_lib.__file__))).parent

    def prefix(self) -> list[str]:
        cmd = [
            BWRAP,
            "--unshare-all",
            "--die-with-parent",
            "--new-session",
            "--uid",
            str(SANDBOX_UID),
            "--gid",
            str(SANDBOX_UID),
            "--hostname",
            "sandbox",
            "--ro-bind",
            "/usr",
            "/usr",
        ]
        for name in ("bin", "lib", "lib32", "lib64", "libx32", "sbin"):
            path = pathlib.Path("/") / name
            if path.is_symlink():
                cmd += ["--symlink", os.readlink(path), str(path)]
            elif path.is_dir():
                cmd += ["--ro-bind", str(path), str(path)]
        for etc in (
            "ld.so.cache",
            "ld.so.conf",
            "ld.so.conf.d",
            "localtime",
            "fonts",
            "mime.types",
        ):
            cmd += ["--ro-bind-try", f"/etc/{etc}", f"/etc/{etc}"]
        # the private /tmp first: a later bind shows through it (the course may live under /tmp)
        s = self.settings
        cmd += ["--dev", "/dev", "--proc", "/proc", "--size", str(s.tmp_size), "--tmpfs", "/tmp"]
        for path in self.readonly_paths():
            cmd += ["--ro-bind", path, path]
        # the working folder is a tmpfs of limited size (the disk quota of the submission), filled
        # by the kernel's launcher from a read-only view of the private copy
        cmd += [
            "--size",
            str(s.work_size),
            "--tmpfs",
            self.inside_work,
            "--ro-bind",
            str(self.work),
            "/submission",
            "--bind",
            str(self.cache),
            "/cache",
            "--bind",
            str(self.run),
            self.inside_run,
            "--chdir",
            self.inside_work,
            "--clearenv",
        ]
        env = {
            "HOME": self.inside_work,
            "PATH": f"{os.path.realpath(sys.prefix)}/bin:/usr/bin:/bin",
            "LANG": "C.UTF-8",
            "LC_ALL": "C.UTF-8",
            "MPLBACKEND": "Agg",
            "MPLCONFIGDIR": "/cache/matplotlib",
            "IPYTHONDIR": "/cache/ipython",
            "JUPYTER_RUNTIME_DIR": "/tmp/jupyter",
            "PYTHONDONTWRITEBYTECODE": "1",
            "OPENBLAS_NUM_THREADS": "1",
            "OMP_NUM_THREADS": "1",
            "MKL_NUM_THREADS": "1",
            "PYDEVD_DISABLE_FILE_VALIDATION": "1",
            "NBGRADER_EXECUTION": "autograde",
            "TMPDIR": "/tmp",
            # the course_lib this grader runs (a checkout may differ from the installed one)
            "PYTHONPATH": str(self.course_parent()),
        }
        for key, value in env.items():
            cmd += ["--setenv", key, value]
        return cmd + ["--"]

    def python_command(self, code: str) -> list[str]:
        return self.prefix() + [
            os.path.join(os.path.realpath(sys.prefix), "bin", "python"),
            "-c",
            code,
        ]

    def kernel_command(self, connection_file: str, extra: list[str]) -> list[str]:
        s = self.settings
        launcher = (
            "import os, resource, runpy, shutil, signal, sys\n"
            "shutil.copytree('/submission', os.getcwd(), dirs_exist_ok=True)\n"
            f"resource.setrlimit(resource.RLIMIT_CPU, ({s.cpu_budget}, {s.cpu_budget + 5}))\n"
            "def _cpu_budget(signum, frame):\n"
            f"    open({self.inside_run + '/cpu-budget'!r}, 'w').close()\n"
            "    os._exit(86)\n"
            "signal.signal(signal.SIGXCPU, _cpu_budget)\n"
            f"resource.setrlimit(resource.RLIMIT_AS, ({s.memory_limit}, {s.memory_limit}))\n"
            f"resource.setrlimit(resource.RLIMIT_FSIZE, ({s.file_size_limit}, "
            f"{s.file_size_limit}))\n"
            "resource.setrlimit(resource.RLIMIT_CORE, (0, 0))\n"
            # no debugger in a grading kernel: ipykernel then skips importing debugpy
            "sys.modules['debugpy'] = None\n"
            f"sys.argv = ['ipykernel_launcher', '-f', {connection_file!r}] + {extra!r}\n"
            "runpy.run_module('ipykernel_launcher', run_name='__main__', alter_sys=True)\n"
        )
        return self.python_command(launcher)


def check_sandbox(workspace: pathlib.Path, settings: Settings) -> None:
    """Fail early, with the reason, when bubblewrap cannot start Python here."""
    if not os.path.exists(BWRAP):
        raise SystemExit(
            "grade: bubblewrap (bwrap) is not installed; run `python "
            "tools/ensure_system_packages.py` "
            "or `sudo apt-get install bubblewrap`. Submissions are never run outside the sandbox."
        )
    box = Sandbox(workspace / "sandbox-check", settings)
    probe = "import numpy, course_lib, ipykernel, os; print('ok', os.getuid())"
    result = subprocess.run(box.python_command(probe), capture_output=True, text=True, timeout=120)
    if result.returncode != 0 or not result.stdout.startswith("ok"):
        raise SystemExit(
            f"grade: the bubblewrap sandbox does not start Python here:\n{result.stderr.strip()}"
        )
    shutil.rmtree(box.job, ignore_errors=True)


def prepare_bytecode() -> bool:
    """Compile the bytecode of the ``course_lib`` package the sandbox binds (once per batch).

    Kernels run with ``PYTHONDONTWRITEBYTECODE`` on a read-only view of the package: without its
    ``__pycache__`` every kernel would compile every course module again. Files already up to date
    are left alone. Returns False when the package cannot be written to (kernels then compile).
    """
    import compileall
    import io

    package = Sandbox.course_parent() / "course_lib"
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            return bool(compileall.compile_dir(str(package), quiet=2))
        except OSError:
            return False


def prepare_matplotlib_cache(workspace: pathlib.Path) -> pathlib.Path | None:
    """Build matplotlib's font cache once (copied into every sandbox so kernels do not rebuild
    it)."""
    cache = workspace / "mplcache"
    cache.mkdir(exist_ok=True)
    env = {**os.environ, "MPLCONFIGDIR": str(cache), "MPLBACKEND": "Agg"}
    try:
        subprocess.run(
            [sys.executable, "-c", "import matplotlib.font_manager"],
            env=env,
            timeout=300,
            capture_output=True,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return cache
