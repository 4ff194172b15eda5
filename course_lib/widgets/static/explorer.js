// The explorers' canvas (course_lib/widgets/canvas.py): draws the scene the kernel sends and
// passes the pointer and the keyboard back. The kernel computes every point; the page draws them,
// and while a handle is dragged it moves the handle's vertices to the pointer at once (the
// kernel's next frame, with the curve recomputed, follows).

const PICK = 12; // CSS pixels around a handle that start a drag (base.PICK_RADIUS)
const NEAR = 0.75; // a vertex this close to a handle is the handle (moved with it)
const STALE_MS = 1000; // a move unanswered for this long is given up (the next one is sent)
// at most one move a MOVE_MS goes to the kernel: each message makes the kernel busy and idle
// again, which JupyterLab shows in the notebook's toolbar, and in a long notebook each change of
// that indicator costs the browser a repaint of the whole page; the dragged handle itself follows
// the pointer at every display frame
const MOVE_MS = 40;

function readScene(model) {
  const text = model.get("scene");
  if (!text) {
    return null;
  }
  const scene = JSON.parse(text);
  const v = model.get("verts");
  const c = model.get("codes");
  const vb = v && v.buffer ? v.buffer.slice(v.byteOffset, v.byteOffset + v.byteLength) : new ArrayBuffer(0);
  const cb = c && c.buffer ? c.buffer.slice(c.byteOffset, c.byteOffset + c.byteLength) : new ArrayBuffer(0);
  scene.verts = new Float32Array(vb);
  scene.codes = new Uint8Array(cb);
  return scene;
}

function tracePath(ctx, verts, codes, start, count, shift) {
  ctx.beginPath();
  for (let k = start; k < start + count; k++) {
    const code = codes[k];
    let x = verts[2 * k];
    let y = verts[2 * k + 1];
    if (shift && shift.has(k)) {
      [x, y] = shift.get(k);
    }
    if (code === 1) {
      ctx.moveTo(x, y);
    } else if (code === 79) {
      ctx.closePath();
    } else {
      ctx.lineTo(x, y);
    }
  }
}

function applyStyle(ctx, item) {
  if (item.c) {
    ctx.beginPath();
    ctx.rect(item.c[0], item.c[1], item.c[2], item.c[3]);
    ctx.clip();
  }
  if (item.s) {
    ctx.strokeStyle = item.s;
    ctx.lineWidth = item.w;
    ctx.setLineDash(item.d || []);
    ctx.lineDashOffset = item.do || 0;
    ctx.lineCap = item.cap || "butt";
    ctx.lineJoin = item.join || "miter";
  }
  if (item.f) {
    ctx.fillStyle = item.f;
  }
}

function drawScene(ctx, scene, shift) {
  const { verts, codes } = scene;
  for (const item of scene.items) {
    ctx.save();
    applyStyle(ctx, item);
    if (item.t === "p") {
      tracePath(ctx, verts, codes, item.o, item.n, shift);
      if (item.f) {
        ctx.fill();
      }
      if (item.s) {
        ctx.stroke();
      }
    } else if (item.t === "m") {
      const marker = new Path2D();
      for (let k = item.mo; k < item.mo + item.mn; k++) {
        const x = verts[2 * k];
        const y = verts[2 * k + 1];
        if (codes[k] === 1) {
          marker.moveTo(x, y);
        } else if (codes[k] === 79) {
          marker.closePath();
        } else {
          marker.lineTo(x, y);
        }
      }
      for (let k = item.o; k < item.o + item.n; k++) {
        let x = verts[2 * k];
        let y = verts[2 * k + 1];
        if (shift && shift.has(k)) {
          [x, y] = shift.get(k);
        }
        ctx.setTransform(ctx.__ratio, 0, 0, ctx.__ratio, x * ctx.__ratio, y * ctx.__ratio);
        if (item.f) {
          ctx.fill(marker);
        }
        if (item.s) {
          ctx.stroke(marker);
        }
      }
    } else if (item.t === "x") {
      ctx.translate(item.x, item.y);
      ctx.rotate((-item.a * Math.PI) / 180);
      ctx.font = `${item.z}px sans-serif`;
      ctx.fillStyle = item.f;
      ctx.fillText(item.s, 0, 0);
    }
    ctx.restore();
  }
}

function render({ model, el }) {
  el.classList.add("course-scene");
  const canvas = document.createElement("canvas");
  canvas.tabIndex = 0;
  canvas.setAttribute("role", "application");
  canvas.setAttribute(
    "aria-label",
    "figure: Tab selects a control point or knot, the arrow keys move it (Shift: further)",
  );
  el.appendChild(canvas);
  // The figure is drawn on an OffscreenCanvas that the element shows: its frames go to the
  // compositor directly, whereas a new frame on the element's own 2D context makes the browser
  // repaint and layerize the whole page around it (tens of milliseconds a frame in a chapter's
  // notebook on a small machine).
  const surface =
    typeof canvas.transferControlToOffscreen === "function" ? canvas.transferControlToOffscreen() : null;
  const ctx = (surface || canvas).getContext("2d");
  if (surface) {
    // the element's own toDataURL cannot read a transferred canvas: a copy of the surface can
    canvas.toDataURL = (...args) => {
      const copy = document.createElement("canvas");
      copy.width = surface.width;
      copy.height = surface.height;
      copy.getContext("2d").drawImage(surface, 0, 0);
      return copy.toDataURL(...args);
    };
  }
  let scene = null;
  let drag = null; // {name, index, horizontal, x, y}: the handle and where the pointer is
  let selected = -1; // the handle chosen with Tab
  let inflight = 0; // time the last unanswered move was sent (0: none)
  let pending = null; // the latest move not sent yet
  let queued = false; // an animation frame is requested
  let dirty = false; // the canvas must be painted at the next animation frame

  function handles() {
    return scene ? scene.handles : [];
  }

  function findHandle(name, index) {
    return handles().find((h) => h[0] === name && h[1] === index);
  }

  // vertex index -> new position, for the vertices at the dragged handle
  function shiftFor() {
    if (!drag || !scene) {
      return null;
    }
    const h = findHandle(drag.name, drag.index);
    if (!h) {
      return null;
    }
    const tx = drag.x;
    const ty = h[4] ? h[3] : drag.y;
    if (Math.abs(tx - h[2]) < 0.01 && Math.abs(ty - h[3]) < 0.01) {
      return null;
    }
    const shift = new Map();
    const v = scene.verts;
    for (let k = 0; k < scene.codes.length; k++) {
      if (Math.abs(v[2 * k] - h[2]) <= NEAR && Math.abs(v[2 * k + 1] - h[3]) <= NEAR) {
        shift.set(k, [tx, ty]);
      }
    }
    return shift;
  }

  function paint() {
    if (!scene) {
      return;
    }
    const ratio = window.devicePixelRatio || 1;
    if (canvas.__w !== scene.w || canvas.__h !== scene.h || canvas.__ratio !== ratio) {
      const target = surface || canvas;
      target.width = Math.round(scene.w * ratio);
      target.height = Math.round(scene.h * ratio);
      canvas.style.width = `${scene.w}px`;
      canvas.style.height = `${scene.h}px`;
      canvas.__w = scene.w;
      canvas.__h = scene.h;
      canvas.__ratio = ratio;
    }
    ctx.__ratio = ratio;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    drawScene(ctx, scene, shiftFor());
    const h = selected >= 0 && document.activeElement === canvas ? handles()[selected] : null;
    if (h) {
      ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      ctx.beginPath();
      ctx.arc(h[2], h[3], 9, 0, 2 * Math.PI);
      ctx.lineWidth = 2;
      ctx.setLineDash([]);
      ctx.strokeStyle = "#0072b2";
      ctx.stroke();
    }
    canvas.__frames = (canvas.__frames || 0) + 1;
    canvas.__lastFrame = performance.now();
  }

  // one animation frame: paint once whatever arrived since the last one (the newest scene)
  function frame() {
    queued = false;
    if (dirty) {
      dirty = false;
      paint();
    }
  }

  function schedule() {
    dirty = true;
    if (!queued) {
      queued = true;
      requestAnimationFrame(frame);
    }
  }

  let lastSent = 0; // when the last move went to the kernel
  let later = 0; // a timer for the move that had to wait for MOVE_MS

  function sendMove() {
    const now = performance.now();
    if (!pending || (inflight && now - inflight <= STALE_MS)) {
      return;
    }
    if (now - lastSent < MOVE_MS) {
      if (!later) {
        later = setTimeout(() => {
          later = 0;
          sendMove();
        }, MOVE_MS - (now - lastSent));
      }
      return;
    }
    model.send(pending);
    pending = null;
    inflight = now;
    lastSent = now;
  }

  function answered() {
    inflight = 0;
    sendMove();
  }

  function onScene() {
    scene = readScene(model);
    if (selected >= handles().length) {
      selected = handles().length - 1;
    }
    schedule();
    answered();
  }

  function position(event) {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  }

  function pick(x, y) {
    let best = null;
    for (const h of handles()) {
      const dy = h[4] ? (h[3] - y) * 0.5 : h[3] - y;
      const d = Math.hypot(h[2] - x, dy);
      if (d <= PICK && (!best || d < best.d)) {
        best = { d: d, h: h };
      }
    }
    return best ? best.h : null;
  }

  function onMove(event) {
    const [x, y] = position(event);
    if (!drag) {
      canvas.classList.toggle("course-scene-over", !!pick(x, y));
      return;
    }
    drag.x = x;
    drag.y = y;
    pending = { type: "move", x: x, y: y };
    sendMove();
    schedule();
  }

  function onUp(event) {
    window.removeEventListener("mousemove", onMove, true);
    window.removeEventListener("mouseup", onUp, true);
    if (!drag) {
      return;
    }
    const [x, y] = position(event);
    if (pending) {
      model.send(pending);
      pending = null;
    }
    model.send({ type: "up", x: x, y: y });
    drag = null;
    canvas.classList.remove("course-scene-dragging");
    schedule();
  }

  function onDown(event) {
    if (event.button !== 0) {
      return;
    }
    const [x, y] = position(event);
    const h = pick(x, y);
    model.send({ type: "down", x: x, y: y });
    if (!h) {
      return;
    }
    event.preventDefault();
    canvas.focus({ preventScroll: true });
    selected = handles().indexOf(h);
    drag = { name: h[0], index: h[1], x: x, y: y };
    canvas.classList.add("course-scene-dragging");
    window.addEventListener("mousemove", onMove, true);
    window.addEventListener("mouseup", onUp, true);
  }

  const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

  function onKey(event) {
    const list = handles();
    if (event.key === "Tab" && list.length) {
      const next = selected + (event.shiftKey ? -1 : 1);
      if (next >= 0 && next < list.length) {
        selected = next;
        event.preventDefault();
        schedule();
      } else {
        selected = -1; // leave the figure
        schedule();
      }
      return;
    }
    const arrow = ARROWS[event.key];
    if (arrow && selected >= 0 && selected < list.length) {
      event.preventDefault();
      const h = list[selected];
      model.send({
        type: "key",
        name: h[0],
        index: h[1],
        dx: arrow[0],
        dy: arrow[1],
        big: event.shiftKey,
      });
    }
  }

  function onFocus() {
    if (selected < 0 && handles().length) {
      selected = 0;
    }
    schedule();
  }

  function onMessage(msg) {
    if (!msg) {
      return;
    }
    if (msg.type === "ack") {
      answered();
    }
  }

  canvas.addEventListener("mousedown", onDown);
  canvas.addEventListener("mousemove", (event) => {
    if (!drag) {
      onMove(event); // hovering: the cursor shows what can be dragged
    }
  });
  canvas.addEventListener("keydown", onKey);
  canvas.addEventListener("focus", onFocus);
  canvas.addEventListener("blur", () => {
    selected = -1; // the next focus starts again at the first handle
    schedule();
  });
  model.on("change:scene", onScene);
  model.on("msg:custom", onMessage);
  scene = readScene(model);
  paint();
  return () => {
    model.off("change:scene", onScene);
    model.off("msg:custom", onMessage);
    window.removeEventListener("mousemove", onMove, true);
    window.removeEventListener("mouseup", onUp, true);
  };
}

export default { render };
