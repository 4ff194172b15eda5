"""Driving the explorers in a real browser, for ``tests/test_browser.py`` and
``benchmarks/browser_frames.py``: a throw-away JupyterLab server, Chromium through Playwright, the
scripts the page runs (running cells, asking the kernel for positions), one open notebook
(:class:`NotebookSession`) and the interactions with an explorer (slider, Play, drag, keys).

Frames are counted by the explorers' canvas itself (``course_lib/widgets/static/explorer.js``
keeps ``canvas.__frames``, the number of scenes it has painted).

Every wait here waits for an event (a frame drawn, a readout changed, the kernel idle) with a bound
far above what it takes on a busy machine; nothing compares a duration. Frame rates are measured by
``benchmarks/browser_frames.py`` only.

Nothing here runs on import. Also usable by hand::

    .venv/bin/python -c "from course_tools.browser import *; print(find_chromium())"
"""

from __future__ import annotations

import io
import json
import os
import pathlib
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

from .lab_config import COURSE_DISABLED_PLUGINS  # the plugins the course turns off

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEMO = ROOT / "tests" / "data" / "explorers_demo.ipynb"
ARTIFACTS = ROOT / "artifacts" / "browser"


INSTALL_HINT = "sudo apt-get update && sudo apt-get install -y chromium chromium-driver"
CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "/usr/bin/chromium-browser", "/snap/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
WIDGET_USE = re.compile(r"course_lib\.widgets|from\s+course_lib\s+import\s+[^\n]*\bwidgets\b")

# Browser console errors that are not errors of the course; each is matched on its text AND the
# URL it concerns, and listed with the reason it is harmless.
BENIGN_CONSOLE = [
    {
        "text": re.compile(r"^Failed to load resource: the server responded with a status of 500"),
        "url": re.compile(r"/api/kernels(\?|$)"),
        "log": re.compile(
            r"'last_activity' trait of a ServerKernelManager instance expected a datetime"
        ),
        "why": "jupyter_server race: listing the kernels while one is starting fails once "
        "(the server log shows "
        "the 'last_activity' TraitError); JupyterLab polls again and nothing is lost.",
    },
]


def is_benign(text, url, server_log=""):
    """True when a console error is one of :data:`BENIGN_CONSOLE`."""
    for rule in BENIGN_CONSOLE:
        if rule["text"].search(text or "") and rule["url"].search(url or ""):
            if rule["log"] is None or rule["log"].search(server_log or ""):
                return True
    return False


# JupyterLab settings for the test server: render every cell (no windowing, so every explorer is
# in the
# DOM), never save on its own, never contact the internet for news or updates.
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "checkForUpdates": False,
        "fetchNews": "false",
    },
}


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() == "true"


def find_chromium():
    """Path of a Chromium executable, or None."""
    for path in CHROMIUM_CANDIDATES:
        if os.path.exists(path) and os.access(path, os.X_OK):
            return path
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return None


def try_install_chromium():
    """Run the repository's installer of system packages (root only); return the path found
    after it."""
    script = ROOT / "tools" / "ensure_system_packages.py"
    if (
        script.exists()
        and hasattr(os, "geteuid")
        and os.geteuid() == 0
        and shutil.which("apt-get")
    ):
        subprocess.run([sys.executable, str(script)], check=False, timeout=900)
    return find_chromium()


def uses_widgets(path) -> bool:
    """True when a notebook's code cells use ``course_lib.widgets``."""
    nb = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    source = "\n".join(
        "".join(c.get("source", "")) if isinstance(c.get("source"), list) else c.get("source", "")
        for c in nb.get("cells", [])
        if c.get("cell_type") == "code"
    )
    return bool(WIDGET_USE.search(source))


EXPLORER_CALL = re.compile(r"\b\w+_explorer\s*\(")


def _cell_source(cell):
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _names(source):
    """(names the code defines, names it reads, whether it star-imports) of a cell's code (IPython
    magics and shell lines left out)."""
    import ast

    lines = [ln for ln in source.splitlines() if not ln.lstrip().startswith(("%", "!"))]
    try:
        tree = ast.parse("\n".join(lines))
    except SyntaxError:
        return set(), set(), True  # unknown: keep the cell
    defined, read, star = set(), set(), False
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            (defined if isinstance(node.ctx, (ast.Store, ast.Del)) else read).add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            defined.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                if alias.name == "*":
                    star = True
                else:
                    defined.add((alias.asname or alias.name).split(".")[0])
    return defined, read, star


def explorer_cells(path):
    """Indices (among all cells) of the code cells an explorer of the notebook needs: the cells
    that make an explorer (a call of ``*_explorer(``), and, before each, the cells that define a
    name it reads, and so on (cells with magics or star imports are always kept)."""
    nb = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    code = [
        (i, _cell_source(c)) for i, c in enumerate(nb.get("cells", [])) if c["cell_type"] == "code"
    ]
    info = {i: _names(src) for i, src in code}
    keep = {i for i, src in code if EXPLORER_CALL.search(src)}
    keep |= {i for i, src in code if info[i][2] or src.lstrip().startswith("%")}
    frontier = sorted(keep)
    while frontier:
        j = frontier.pop()
        wanted = info[j][1]
        for i, _src in code:
            if i >= j or i in keep:
                continue
            if info[i][0] & wanted:
                keep.add(i)
                frontier.append(i)
    return sorted(keep)


def chapter_notebooks(root=ROOT):
    """Every ``solutions/NN_*/NN_*.ipynb`` whose code uses the explorers."""
    return sorted(
        p
        for p in (pathlib.Path(root) / "solutions").glob("[0-9][0-9]_*/[0-9][0-9]_*.ipynb")
        if uses_widgets(p)
    )


def select_chapters(chapters, spec: str):
    """Filter chapter notebooks by a comma-separated list of stems; "" keeps all, "none" none."""
    spec = (spec or "").strip()
    if not spec:
        return list(chapters)
    if spec.lower() == "none":
        return []
    wanted = {s.strip() for s in spec.split(",") if s.strip()}
    return [p for p in chapters if p.stem in wanted]


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def copy_notebooks(target: pathlib.Path, chapters) -> dict:
    """Copy the demo notebook and the chapter directories into ``target``; return name ->
    relative path."""
    target.mkdir(parents=True, exist_ok=True)
    (target / "demo").mkdir(exist_ok=True)
    shutil.copy2(DEMO, target / "demo" / DEMO.name)
    paths = {"demo": f"demo/{DEMO.name}"}
    for nb in chapters:
        dest = target / nb.parent.name
        shutil.copytree(
            nb.parent,
            dest,
            dirs_exist_ok=True,
            ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"),
        )
        paths[nb.stem] = f"{nb.parent.name}/{nb.name}"
    return paths


class JupyterLab:
    """A JupyterLab server on a free localhost port with a random token, isolated configuration.

    Root directory is a temporary copy of the notebooks, so nothing is ever saved into the
    repository.
    """

    def __init__(self, root_dir: pathlib.Path, work_dir: pathlib.Path, lab_defaults: bool = False):
        self.root_dir = pathlib.Path(root_dir)
        self.work_dir = pathlib.Path(work_dir)
        # True: the plugins the course turns off in its environment (tools/configure_lab.py) are on
        # again for this server, as in a JupyterLab without the course's configuration (benchmarks)
        self.lab_defaults = lab_defaults
        self.token = secrets.token_hex(16)
        self.port = None
        self.proc = None
        self.log_path = self.work_dir / "jupyterlab.log"
        self.runtime_dir = None

    def _environment(self):
        env = dict(os.environ)
        for name in ("config", "data", "ipython", "settings", "workspaces"):
            (self.work_dir / name).mkdir(parents=True, exist_ok=True)
        # the kernels' local sockets live in the runtime folder, and a socket's path may not be
        # longer than 107 bytes: a short folder of its own, whatever the depth of work_dir
        if self.runtime_dir is None:
            self.runtime_dir = pathlib.Path(tempfile.mkdtemp(prefix="lab-"))
        env.update(
            JUPYTER_CONFIG_DIR=str(self.work_dir / "config"),
            JUPYTER_DATA_DIR=str(self.work_dir / "data"),
            JUPYTER_RUNTIME_DIR=str(self.runtime_dir),
            IPYTHONDIR=str(self.work_dir / "ipython"),
            PYDEVD_DISABLE_FILE_VALIDATION="1",
            JUPYTER_PLATFORM_DIRS="1",
        )
        env.pop("MPLBACKEND", None)
        never = "jupyterlab.handlers.announcements.NeverCheckForUpdate"
        config = {"LabApp": {"news_url": None, "check_for_updates_class": never}}
        (self.work_dir / "config" / "jupyter_server_config.json").write_text(
            json.dumps(config), encoding="utf-8"
        )
        if self.lab_defaults:
            # a folder first on JUPYTER_CONFIG_PATH outranks the environment's page config
            first = self.work_dir / "config-path"
            (first / "labconfig").mkdir(parents=True, exist_ok=True)
            page = {"disabledExtensions": {name: False for name in COURSE_DISABLED_PLUGINS}}
            (first / "labconfig" / "page_config.json").write_text(
                json.dumps(page), encoding="utf-8"
            )
            env["JUPYTER_CONFIG_PATH"] = os.pathsep.join(
                [str(first)]
                + [p for p in env.get("JUPYTER_CONFIG_PATH", "").split(os.pathsep) if p]
            )
        for rel, value in LAB_SETTINGS.items():
            path = self.work_dir / "settings" / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(value), encoding="utf-8")
        return env

    def command(self, port):
        lab = pathlib.Path(sys.executable).with_name("jupyter-lab")
        start = [str(lab)] if lab.exists() else [sys.executable, "-m", "jupyterlab"]
        return (
            start
            + [
                "--no-browser",
                f"--port={port}",
                "--port-retries=0",
                "--ip=127.0.0.1",
                f"--IdentityProvider.token={self.token}",
                f"--ServerApp.root_dir={self.root_dir}",
                f"--LabApp.user_settings_dir={self.work_dir / 'settings'}",
                f"--LabApp.workspaces_dir={self.work_dir / 'workspaces'}",
                "--LabApp.expose_app_in_browser=True",
                "--ServerApp.terminals_enabled=False",
            ]
            + (["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else [])
        )

    def start(self, timeout=180, attempts=3):
        last = ""
        for _ in range(attempts):
            env = self._environment()  # again after a failed attempt (stop() removed its runtime)
            port = free_port()
            log = open(self.log_path, "ab")
            self.proc = subprocess.Popen(
                self.command(port),
                cwd=self.root_dir,
                env=env,
                stdout=log,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
            log.close()
            self.port = port
            deadline = time.monotonic() + timeout
            while time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    break
                try:
                    with urllib.request.urlopen(
                        f"{self.base}/api/status?token={self.token}", timeout=5
                    ) as r:
                        if r.status == 200:
                            return self
                except (urllib.error.URLError, ConnectionError, OSError):
                    pass
                time.sleep(0.5)
            last = self.log()[-3000:]
            self.stop()
        raise RuntimeError(f"JupyterLab did not start; its log ends with:\n{last}")

    @property
    def base(self):
        return f"http://127.0.0.1:{self.port}"

    def url(self, rel_path):
        return f"{self.base}/lab/tree/{rel_path}?token={self.token}&reset"

    def api(self, method, path, body=None, timeout=30):
        """Call the server's REST API; returns the decoded JSON (or None)."""
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(
            f"{self.base}{path}",
            data=data,
            method=method,
            headers={"Authorization": f"token {self.token}", "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(req, timeout=timeout) as r:
            text = r.read().decode() or "null"
        return json.loads(text)

    def start_kernel_for(self, rel_path, timeout=180):
        """Start the notebook's kernel session before the page opens (the page then attaches to
        it)."""
        body = {
            "path": rel_path,
            "name": rel_path.split("/")[-1],
            "type": "notebook",
            "kernel": {"name": "python3"},
        }
        for attempt in range(3):
            try:
                session = self.api("POST", "/api/sessions", body)
                break
            except urllib.error.HTTPError as err:
                # jupyter_server's race (see BENIGN_CONSOLE): a kernel still starting can make
                # the request fail once; the next one succeeds
                if err.code != 500 or attempt == 2:
                    raise
                time.sleep(2.0)
        kid = session["kernel"]["id"]

        def listed():
            try:
                return any(
                    k["id"] == kid and k.get("last_activity")
                    for k in self.api("GET", "/api/kernels")
                )
            except urllib.error.HTTPError:  # the listing fails while a kernel is still starting
                return False

        wait_for(listed, timeout, interval=0.5, message=f"the kernel of {rel_path} to be started")
        return session

    def log(self):
        try:
            return self.log_path.read_text(errors="replace")
        except OSError:
            return ""

    def stop(self):
        if self.proc is None:
            return
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
            except (ProcessLookupError, PermissionError):
                self.proc.terminate()
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    self.proc.kill()
                self.proc.wait(timeout=10)
        self.proc = None
        if self.runtime_dir is not None:
            shutil.rmtree(self.runtime_dir, ignore_errors=True)
            self.runtime_dir = None


# ----------------------------------------------------------------------------------------------
# scripts run in the page
# ----------------------------------------------------------------------------------------------

LAB_PLUGINS = """
(names) => {
  // the page configuration JupyterLab was served with, and whether each plugin named is running
  const app = window.jupyterapp;
  const data = document.getElementById('jupyter-config-data');
  const config = data ? JSON.parse(data.textContent) : {};
  const activated = {};
  for (const name of names) { activated[name] = app.isPluginActivated(name); }
  return {disabled: config.disabledExtensions || [], activated: activated};
}
"""

NOTEBOOK_STATE = """
() => {
  const app = window.jupyterapp;
  const w = app && app.shell.currentWidget;
  if (!w || !w.content || !w.sessionContext) { return {ready: false}; }
  const kernel = w.sessionContext.session && w.sessionContext.session.kernel;
  const prompts = Array.from(w.node.querySelectorAll('.jp-CodeCell .jp-InputArea-prompt'))
    .map(e => e.textContent.trim());
  return {ready: true, status: kernel ? kernel.status : 'none',
          connection: kernel ? kernel.connectionStatus : 'none',
          prompts: prompts, path: w.context ? w.context.path : ''};
}
"""

RUN_ALL = """
async () => {
  const app = window.jupyterapp;
  await app.commands.execute('notebook:run-all-cells');
  return true;
}
"""

RUN_CELLS = """
async (indices) => {
  // run the notebook's cells of these indices (all cells counted), one after the other
  const app = window.jupyterapp;
  const w = app.shell.currentWidget;
  for (const i of indices) {
    w.content.activeCellIndex = i;
    await app.commands.execute('notebook:run-cell');
  }
  return true;
}
"""

KERNEL_EXECUTE = """
async (code) => {
  const w = window.jupyterapp.shell.currentWidget;
  const kernel = w.sessionContext.session.kernel;
  const future = kernel.requestExecute({code: code, silent: false, store_history: false});
  let out = '';
  future.onIOPub = (msg) => {
    const t = msg.header.msg_type;
    if (t === 'stream') { out += msg.content.text; }
    if (t === 'error') { out += '\\nKERNEL ERROR ' + msg.content.ename + ': ' +
    msg.content.evalue; }
  };
  await future.done;
  return out;
}
"""

OUTPUT_PROBLEMS = """
() => {
  const w = window.jupyterapp.shell.currentWidget;
  const problems = [];
  w.node.querySelectorAll('.jp-OutputArea-output').forEach((el) => {
    const mime = el.getAttribute('data-mime-type') || '';
    const text = el.textContent || '';
    const bad = /Error displaying widget|Failed to load model class|Traceback \\(most recent/
      .test(text);
    if (mime === 'application/vnd.jupyter.stderr' || bad) {
      problems.push(text.slice(0, 2000));
    }
  });
  return problems;
}
"""


def kernel_json(page, code, timeout=60):
    """Run ``code`` in the notebook's kernel (not in a cell) and parse the JSON it prints last."""
    deadline = time.monotonic() + timeout
    out = ""
    while time.monotonic() < deadline:
        out = page.evaluate(KERNEL_EXECUTE, code)
        if "KERNEL ERROR" in out:
            raise AssertionError(f"kernel code failed: {out}")
        lines = [ln for ln in out.strip().splitlines() if ln.strip()]
        if lines:
            return json.loads(lines[-1])
        time.sleep(0.5)
    raise AssertionError(f"no output from the kernel for {code!r}: {out!r}")


SNAP_CODE = (
    "import json\n"
    "from course_lib import widgets as _w\n"
    "_e = [e for e in _w.live_explorers() if e._uid == {uid!r}][0]\n"
    "_was = bool(_e.state()['snap'])\n"
    "_e.update(snap={on!r})\n"
    "print(json.dumps(_was))\n"
)


def set_snap(page, uid, on: bool) -> bool:
    """Turn the grid snapping of the explorer ``uid`` on or off (in the kernel); return what it
    was."""
    return bool(kernel_json(page, SNAP_CODE.format(uid=uid, on=bool(on))))


DESCRIBE_CODE = (
    "import json\n"
    "from course_lib import widgets as _w\n"
    "print(json.dumps([e.describe() for e in _w.live_explorers()]))\n"
)


def wait_for(predicate, timeout, interval=0.25, message="condition"):
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        last = predicate()
        if last:
            return last
        time.sleep(interval)
    raise AssertionError(
        f"timed out after {timeout} s waiting for {message} (last value {last!r})"
    )


def wait_until_idle(page, timeout=300):
    """Wait until the kernel is idle and no cell is running or queued; return the notebook state.

    Run-all stops at a cell that raises: the later cells are then left unexecuted, which the caller
    sees in the returned prompts (and in the error output).
    """

    def quiet():
        st = page.evaluate(NOTEBOOK_STATE)
        if not st.get("ready") or st.get("status") != "idle":
            return False
        prompts = st.get("prompts", [])
        if not prompts or any(p == "[*]:" for p in prompts):
            return False
        return st

    # the state must hold twice, a second apart (comm messages can follow the last cell)
    first = wait_for(quiet, timeout, message="all cells executed and the kernel idle")
    while True:
        time.sleep(1.0)
        again = wait_for(quiet, timeout, message="the kernel idle")
        if again["prompts"] == first["prompts"]:
            return again
        first = again


CLOSE_NOTEBOOKS = """
async () => {
  const app = window.jupyterapp;
  const closed = [];
  for (const w of Array.from(app.shell.widgets('main'))) {
    if (w.sessionContext && w.context) {
      closed.push(w.context.path);
      try { await w.sessionContext.shutdown(); } catch (e) { /* already gone */ }
      w.dispose();
    }
  }
  return closed;
}
"""

OPEN_DOCUMENT = """
async (path) => {
  await window.jupyterapp.commands.execute('docmanager:open', {path: path});
  return true;
}
"""


def lab_loaded(page) -> bool:
    try:
        return bool(page.evaluate("() => !!(window.jupyterapp && window.jupyterapp.shell)"))
    except Exception:
        return False


def open_notebook(page, lab, rel_path, timeout=180):
    """Open a notebook: load JupyterLab with it, or, when JupyterLab is already loaded in the
    page, close
    the open notebooks (shutting their kernels down) and open this one in place."""
    if lab_loaded(page):
        page.evaluate(CLOSE_NOTEBOOKS)
        page.evaluate(OPEN_DOCUMENT, rel_path)
    else:
        page.goto(lab.url(rel_path), wait_until="domcontentloaded", timeout=timeout * 1000)
        wait_for(lambda: lab_loaded(page), timeout, message="JupyterLab to start in the page")

    def kernel_ready():
        st = page.evaluate(NOTEBOOK_STATE)
        return (
            st.get("ready")
            and st.get("path", "").endswith(rel_path.split("/")[-1])
            and st.get("status") == "idle"
            and st
        )

    return wait_for(
        kernel_ready, timeout, interval=0.5, message=f"the notebook {rel_path} and its kernel"
    )


def image_of(locator):
    """The pixels of a canvas element (its own bitmap, so that overlays such as the toolbar do
    not count)."""
    import base64

    from PIL import Image

    url = locator.evaluate("(c) => c.toDataURL('image/png')")
    data = base64.b64decode(url.split(",", 1)[1])
    return Image.open(io.BytesIO(data)).convert("RGB")


def changed_pixels(a, b) -> int:
    """Number of pixels that differ between two images of the same size."""
    from PIL import ImageChops

    if a.size != b.size:
        return a.size[0] * a.size[1]
    diff = ImageChops.difference(a, b).convert("L").point(lambda v: 255 if v > 16 else 0)
    return int(sum(diff.histogram()[255:]))


def distinct_colours(img) -> int:
    colours = img.getcolors(maxcolors=1 << 16)
    return len(colours) if colours is not None else 1 << 16


SYNTHETIC_DRAG = """
async ([canvas, x0, y0, dx, dy, ms, sweeps]) => {
  // Mouse events as a real mouse sends them, one per display frame (requestAnimationFrame), on the
  // explorer's canvas; positions are page (client) coordinates. The pointer goes from (x0, y0) to
  // (x0 + dx, y0 + dy) and back, ``sweeps`` times one way (odd: it ends at the far end), at a
  // steady speed. ``changes`` counts the moves to a new whole pixel.
  const top = canvas.parentElement.querySelectorAll('canvas');
  const target = top[top.length - 1];
  const fire = (type, x, y, buttons) => target.dispatchEvent(new MouseEvent(type, {
    bubbles: true, cancelable: true, view: window, clientX: x, clientY: y, button: 0, buttons:
    buttons}));
  const along = (f) => {  // f in [0, 1] of the whole drag -> fraction of the segment
    const s = Math.min(f, 1) * sweeps, k = Math.min(Math.floor(s), sweeps - 1), r = s - k;
    return k % 2 === 0 ? r : 1 - r;
  };
  fire('mouseenter', x0, y0, 0);
  fire('mousemove', x0, y0, 0);
  fire('mousedown', x0, y0, 1);
  const start = performance.now();
  let moves = 0, changes = 0, last = '';
  await new Promise((done) => {
    const step = (now) => {
      const f = Math.min((now - start) / ms, 1), a = along(f);
      const x = x0 + dx * a, y = y0 + dy * a;
      fire('mousemove', x, y, 1);
      const key = Math.floor(x) + ',' + Math.floor(y);
      if (key !== last) { changes += 1; last = key; }
      moves += 1;
      if (f < 1) { requestAnimationFrame(step); } else { done(); }
    };
    requestAnimationFrame(step);
  });
  const seconds = (performance.now() - start) / 1000;
  fire('mouseup', x0 + dx, y0 + dy, 0);
  return {moves: moves, seconds: seconds, changes: changes};
}
"""


def frames(locator) -> int:
    return int(locator.evaluate("(c) => c.__frames || 0"))


def settle(locator, quiet=0.6, timeout=20):
    """Wait until no new frame has been drawn on the canvas for ``quiet`` seconds."""
    deadline = time.monotonic() + timeout
    last, since = frames(locator), time.monotonic()
    while time.monotonic() < deadline:
        time.sleep(0.1)
        now = frames(locator)
        if now != last:
            last, since = now, time.monotonic()
        elif time.monotonic() - since >= quiet:
            return now
    return last


# ----------------------------------------------------------------------------------------------
# one notebook in the page, and the interactions with its explorers
# ----------------------------------------------------------------------------------------------

# generous bounds for the events the checks wait for: a loaded two-core machine takes seconds where
# an idle one takes a tenth of a second; a bound is only hit when something is broken
EVENT_TIMEOUT = 120


class NotebookSession:
    """One notebook open in the page (the previous one is closed and its kernel shut down), its
    cells run: all of them, or with ``cells="explorers"`` only those its explorers need
    (:func:`explorer_cells`; every cell of a chapter is run by the notebooks tier already)."""

    def __init__(self, page, lab, rel_path, cells="all"):
        if cells not in ("all", "explorers"):
            raise ValueError(f"cells must be 'all' or 'explorers'; got {cells!r}")
        self.page = page
        self.lab = lab
        self.rel_path = rel_path
        self.name = rel_path.split("/")[-1].removesuffix(".ipynb")
        lab.start_kernel_for(rel_path)
        open_notebook(page, lab, rel_path)
        nb = json.loads((lab.root_dir / rel_path).read_text(encoding="utf-8"))
        kinds = [c["cell_type"] for c in nb["cells"]]
        if cells == "all":
            self.page.evaluate(RUN_ALL)
            run = [i for i, k in enumerate(kinds) if k == "code"]
        else:
            run = explorer_cells(lab.root_dir / rel_path)
            self.page.evaluate(RUN_CELLS, run)
        self.cells_run = run
        self.state = wait_until_idle(self.page, timeout=600)
        self.problems = self.page.evaluate(OUTPUT_PROBLEMS)
        # the prompts are those of the code cells, in order
        ordinal = {i: k for k, i in enumerate(i for i, kind in enumerate(kinds) if kind == "code")}
        prompts = self.state["prompts"]
        self.unexecuted = [
            i
            for i in run
            if ordinal[i] >= len(prompts) or not re.fullmatch(r"\[\d+\]:", prompts[ordinal[i]])
        ]
        self.explorers = []
        if not self.problems and not self.unexecuted:
            self.explorers = wait_for(
                self._all_rendered,
                2 * EVENT_TIMEOUT,
                interval=0.5,
                message="every explorer's canvas to be drawn",
            )

    def check_executed(self):
        assert self.problems == [], (
            f"error or stderr output in {self.rel_path}:\n" + "\n---\n".join(self.problems)
        )
        assert self.unexecuted == [], (
            f"{self.rel_path}: code cells {self.unexecuted} were not executed"
        )

    def _all_rendered(self):
        explorers = self.describe()
        for e in explorers:
            canvas = self.canvas(e)
            if canvas.count() == 0 or frames(canvas) < 1:
                return None
        return explorers

    def describe(self):
        return kernel_json(self.page, DESCRIBE_CODE, timeout=EVENT_TIMEOUT)

    def current(self, explorer):
        """The explorer's description as the kernel gives it now (handles where they are now)."""
        return [e for e in self.describe() if e["uid"] == explorer["uid"]][0]

    def root(self, explorer):
        return self.page.locator(f".{explorer['css_class']}")

    def canvas(self, explorer):
        return self.root(explorer).locator(".course-scene canvas").first

    def readout(self, explorer):
        return self.root(explorer).locator(".explorer-readout").first

    def shot(self, explorer, step):
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        self.canvas(explorer).screenshot(
            path=str(ARTIFACTS / f"{self.name}-{explorer['kind']}-{step}.png")
        )

    def screenshot(self):
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        self.page.screenshot(path=str(ARTIFACTS / f"{self.name}-page.png"), full_page=True)


def wait_for_frame(canvas, after: int, what: str, timeout=EVENT_TIMEOUT) -> int:
    """Wait until the canvas has drawn more than ``after`` images; return the count."""
    return wait_for(
        lambda: frames(canvas) > after and frames(canvas),
        timeout,
        interval=0.1,
        message=f"a frame drawn after {what}",
    )


def wait_change(session, explorer, before_text, before_img, what, timeout=EVENT_TIMEOUT):
    """Wait until the readout differs from ``before_text`` and the figure from ``before_img``
    (more than 30 pixels); return the new readout and image."""
    readout, canvas = session.readout(explorer), session.canvas(explorer)
    wait_for(
        lambda: readout.inner_text() != before_text,
        timeout,
        message=f"{explorer['kind']}: readout change after {what}",
    )

    def new_picture():
        settle(canvas)
        img = image_of(canvas)
        return (img,) if changed_pixels(before_img, img) > 30 else None

    img = wait_for(
        new_picture,
        timeout,
        interval=0.2,
        message=f"{explorer['kind']}: the figure to change after {what} (its readout did)",
    )[0]
    return readout.inner_text(), img


def slider_handle(session, explorer):
    handle = session.root(explorer).locator(".explorer-main-slider .noUi-handle").first
    assert handle.count() == 1, f"{explorer['kind']}: no main slider handle"
    handle.scroll_into_view_if_needed()
    return handle


def press_slider(session, explorer, presses=6):
    """Move the main slider with the keyboard (arrow keys on the focused handle)."""
    handle = slider_handle(session, explorer)
    handle.focus()
    for _ in range(presses):
        session.page.keyboard.press("ArrowRight")


def drag_slider(session, explorer, dx=40):
    """Move the main slider with the mouse."""
    box = slider_handle(session, explorer).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    mouse = session.page.mouse
    mouse.move(x, y)
    mouse.down()
    mouse.move(x + dx, y, steps=8)
    mouse.up()


def play_buttons(session, explorer):
    buttons = session.root(explorer).locator(".explorer-play button")
    assert buttons.count() >= 2, f"{explorer['kind']}: play widget without play/pause buttons"
    return buttons


def play_until_frame(session, explorer, timeout=EVENT_TIMEOUT) -> int:
    """Press Play, wait until the canvas draws a new frame, press pause; return the frames
    drawn."""
    canvas = session.canvas(explorer)
    buttons = play_buttons(session, explorer)
    f0 = frames(canvas)
    buttons.nth(0).click()
    try:
        f1 = wait_for_frame(canvas, f0, "pressing Play", timeout)
    finally:
        buttons.nth(1).click()  # pause
    return f1 - f0


def handle_to_drag(session, explorer):
    """The handle the tests drag, and by how much: an interior knot (basis) or the second point."""
    handles = session.current(explorer)["handles"]
    assert handles, f"{explorer['kind']}: nothing to drag"
    if explorer["kind"] == "basis":
        # an interior knot with room on its right (a knot is held between its neighbours)
        inner = [h for h in handles[1:-1] if h["data"][0] < handles[h["index"] + 1]["data"][0]]
        assert inner, f"basis: no interior knot can move right: {[h['data'][0] for h in handles]}"
        return inner[len(inner) // 2], 28.0, 0.0
    return (handles[1] if len(handles) > 2 else handles[-1]), 26.0, -22.0


def drag(session, explorer, steps=30):
    """Drag the handle of :func:`handle_to_drag` with Playwright's mouse; return it with dx, dy."""
    canvas = session.canvas(explorer)
    canvas.scroll_into_view_if_needed()
    h, dx, dy = handle_to_drag(session, explorer)
    box = canvas.bounding_box()
    x0, y0 = box["x"] + h["x"], box["y"] + h["y"]
    mouse = session.page.mouse
    mouse.move(x0, y0)
    mouse.down()
    mouse.move(x0 + dx, y0 + dy, steps=steps)
    mouse.up()
    return {**h, "dx": dx, "dy": dy}


def keyboard_move(session, explorer, presses=3, key="ArrowRight"):
    """Select the handle of :func:`handle_to_drag` with the keyboard (focus the figure, which
    selects the first handle, then Tab to it) and press ``key`` ``presses`` times; return it."""
    canvas = session.canvas(explorer)
    canvas.scroll_into_view_if_needed()
    h, _dx, _dy = handle_to_drag(session, explorer)
    order = [(d["name"], d["index"]) for d in session.current(explorer)["handles"]]
    canvas.evaluate("(c) => c.blur()")  # focusing the figure selects its first handle
    canvas.focus()
    keyboard = session.page.keyboard
    for _ in range(order.index((h["name"], h["index"]))):
        keyboard.press("Tab")
    for _ in range(presses):
        keyboard.press(key)
    return h


KERNEL_BUSY = """
async (seconds) => {
  // keep the kernel busy for ``seconds`` (not awaited: resolves when the kernel has started)
  const w = window.jupyterapp.shell.currentWidget;
  const kernel = w.sessionContext.session.kernel;
  window.__courseBusy = kernel.requestExecute(
    {code: 'import time; time.sleep(' + seconds + ')', silent: true, store_history: false});
  for (let k = 0; k < 400 && kernel.status !== 'busy'; k++) {
    await new Promise((r) => setTimeout(r, 25));
  }
  return kernel.status;
}
"""

KERNEL_BUSY_DONE = "async () => { await window.__courseBusy.done; return true; }"

TWO_FRAMES = "() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))"


def moved_handles(before_explorer, after_explorer):
    """(name, index) of the handles whose data differ between two descriptions of one explorer."""
    import math

    before = {(h["name"], h["index"]): h["data"] for h in before_explorer["handles"]}
    return [
        (h["name"], h["index"])
        for h in after_explorer["handles"]
        if (h["name"], h["index"]) in before
        and not all(
            math.isclose(a, b, abs_tol=1e-9)
            for a, b in zip(h["data"], before[(h["name"], h["index"])])
        )
    ]


def page_drag(session, explorer, handle, dx, dy, seconds=2.0, sweeps=1):
    """The page itself drags ``handle`` with one mouse event per display frame (as a real mouse
    does), back and forth ``sweeps`` times between the handle and ``(dx, dy)`` away from it, ending
    there, with snapping off (so every move to a new pixel changes the figure). Returns the frames
    drawn and what the page reports (moves, moves to a new pixel, seconds)."""
    canvas = session.canvas(explorer)
    snapping = set_snap(session.page, explorer["uid"], False)
    try:
        settle(canvas)
        box = canvas.bounding_box()
        x0, y0 = box["x"] + handle["x"], box["y"] + handle["y"]
        f0 = frames(canvas)
        run = canvas.evaluate(
            f"(c) => ({SYNTHETIC_DRAG})([c, {x0}, {y0}, {dx}, {dy}, {seconds * 1000}, {sweeps}])"
        )
        drawn = frames(canvas) - f0
    finally:
        set_snap(session.page, explorer["uid"], snapping)
    return drawn, run
