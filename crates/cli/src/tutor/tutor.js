// illume's lighting tutor: the page's glue to tutor.wasm (illume-tutor-wasm's plain
// exports; see crates/tutor-wasm/src/lib.rs for the protocol). No network after the page
// and its three files have loaded; every URL is relative.
'use strict';

const enc = new TextEncoder();
const dec = new TextDecoder();
let ex = null;        // the module's exports
let view = null;      // the last reply with a listing
let probe = null;     // the vectors under the mouse
let dirty = true;     // the camera view needs drawing
let lastFrame = null; // the RGBA bytes last drawn (alpha as illume drew it)
let image = null;     // the ImageData the camera view is shown through
const times = [];     // the last frames' draw times, ms
const $ = (sel) => document.querySelector(sel);

function call(command) {
  const bytes = enc.encode(JSON.stringify(command));
  const at = ex.tutor_input(bytes.length);
  new Uint8Array(ex.memory.buffer, at, bytes.length).set(bytes);
  const len = ex.tutor_command(bytes.length);
  const reply = JSON.parse(dec.decode(new Uint8Array(ex.memory.buffer, ex.tutor_output(), len)));
  if (!reply.ok) {
    $('#notes').textContent = reply.error;
    return reply;
  }
  if (reply.code) {
    view = reply;
    $('#notes').textContent = (reply.notes || []).join('\n');
    show();
    dirty = true;
  }
  return reply;
}

function exported(kind) {
  const len = ex.tutor_export(kind);
  return dec.decode(new Uint8Array(ex.memory.buffer, ex.tutor_output(), len));
}

// ---- The camera view ------------------------------------------------------------------

// The camera view's 2D context; read back by the tests (`window.tutor.canvas`).
function viewContext() {
  return $('#view').getContext('2d', { willReadFrequently: true });
}

function draw() {
  const canvas = $('#view');
  if (canvas.width !== view.width || canvas.height !== view.height) {
    canvas.width = view.width;
    canvas.height = view.height;
  }
  const t0 = performance.now();
  const at = ex.tutor_render();
  const n = view.width * view.height * 4;
  if (!image || image.width !== view.width || image.height !== view.height) {
    image = new ImageData(view.width, view.height);
    lastFrame = new Uint8Array(n);
  }
  lastFrame.set(new Uint8Array(ex.memory.buffer, at, n));
  image.data.set(lastFrame);
  // A GL window shows RGB: the frame's alpha (below 1 under a blended shadow) is not a
  // transparency of the window.
  const words = new Uint32Array(image.data.buffer);
  for (let i = 0; i < words.length; i++) words[i] |= 0xff000000;
  viewContext().putImageData(image, 0, 0);
  const ms = performance.now() - t0;
  times.push(ms);
  if (times.length > 30) times.shift();
  const mean = times.reduce((a, b) => a + b, 0) / times.length;
  $('#timing').textContent = `${mean.toFixed(1)} ms a frame, ${(1000 / mean).toFixed(0)} fps, single-threaded`;
}

function frameLoop() {
  if (dirty && view) {
    dirty = false;
    draw();
    drawWorld();
  }
  requestAnimationFrame(frameLoop);
}

function cameraControls() {
  const canvas = $('#view');
  let drag = null;
  canvas.addEventListener('mousedown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    e.preventDefault();
  });
  window.addEventListener('mouseup', () => { drag = null; });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (dx === 0 && dy === 0) return;
    drag = { x: e.clientX, y: e.clientY };
    call({ cmd: 'orbit', azimuth: -dx * 0.5, elevation: dy * 0.5 });
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    call({ cmd: 'zoom', factor: Math.exp(e.deltaY * 0.001) });
  }, { passive: false });
  canvas.addEventListener('mousemove', (e) => {
    if (drag) return;
    const r = canvas.getBoundingClientRect();
    const x = (e.clientX - r.left) * canvas.width / r.width;
    const y = (e.clientY - r.top) * canvas.height / r.height;
    const reply = call({ cmd: 'probe', x, y });
    probe = reply.probe || null;
    const dots = probe ? probe.lights.map((l) =>
      `GL_LIGHT${l.id}: n.l ${l.n_dot_l.toFixed(3)}, n.h ${l.n_dot_h.toFixed(3)}, r.v ${l.r_dot_v.toFixed(3)}`).join('; ') : '';
    $('#dots').textContent = probe ? `(${probe.surface}) ${dots}` : '';
    drawWorld();
  });
  canvas.addEventListener('mouseleave', () => { probe = null; drawWorld(); });
}

// ---- The world view: the scene from outside, projected here ---------------------------

const world = { azimuth: 0.8, elevation: 0.45, distance: 16 };

function worldProjector() {
  const canvas = $('#world');
  const ca = Math.cos(world.azimuth), sa = Math.sin(world.azimuth);
  const ce = Math.cos(world.elevation), se = Math.sin(world.elevation);
  const eye = [world.distance * ce * sa, world.distance * se, world.distance * ce * ca];
  // Camera basis looking at the origin.
  const f = eye.map((v) => -v / world.distance);
  const rgt = norm(cross(f, [0, 1, 0]));
  const up = cross(rgt, f);
  const scale = canvas.height / (2 * Math.tan(0.35));
  return (p) => {
    const d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
    const z = dot(d, f);
    if (z < 0.1) return null;
    return [canvas.width / 2 + scale * dot(d, rgt) / z, canvas.height / 2 - scale * dot(d, up) / z];
  };
}

function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function norm(a) { const l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; }
function add(a, b, s = 1) { return [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s]; }

function drawWorld() {
  if (!view) return;
  const w = view.world;
  const ctx = $('#world').getContext('2d');
  ctx.fillStyle = '#0b0c10';
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  const P = worldProjector();
  const line = (a, b, color, width = 1, dash = []) => {
    const pa = P(a), pb = P(b);
    if (!pa || !pb) return;
    ctx.strokeStyle = color; ctx.lineWidth = width; ctx.setLineDash(dash);
    ctx.beginPath(); ctx.moveTo(pa[0], pa[1]); ctx.lineTo(pb[0], pb[1]); ctx.stroke();
    ctx.setLineDash([]);
  };
  const label = (p, text, color) => {
    const q = P(p);
    if (!q) return;
    ctx.fillStyle = color; ctx.font = '12px sans-serif'; ctx.fillText(text, q[0] + 5, q[1] - 5);
  };
  const dotAt = (p, color, r = 4) => {
    const q = P(p);
    if (!q) return;
    ctx.fillStyle = color; ctx.beginPath(); ctx.arc(q[0], q[1], r, 0, 2 * Math.PI); ctx.fill();
  };
  const arrow = (from, dir, length, color, name) => {
    const to = add(from, dir, length);
    line(from, to, color, 2);
    const a = P(from), b = P(to);
    if (a && b) {
      const ang = Math.atan2(b[1] - a[1], b[0] - a[0]);
      ctx.fillStyle = color; ctx.beginPath();
      ctx.moveTo(b[0], b[1]);
      ctx.lineTo(b[0] - 9 * Math.cos(ang - 0.4), b[1] - 9 * Math.sin(ang - 0.4));
      ctx.lineTo(b[0] - 9 * Math.cos(ang + 0.4), b[1] - 9 * Math.sin(ang + 0.4));
      ctx.fill();
    }
    if (name) label(to, name, color);
  };
  // Axes and floor.
  line([0, 0, 0], [1, 0, 0], '#a44'); line([0, 0, 0], [0, 1, 0], '#4a4'); line([0, 0, 0], [0, 0, 1], '#44a');
  if (w.floor.length === 4) for (let i = 0; i < 4; i++) line(w.floor[i], w.floor[(i + 1) % 4], '#565');
  for (const [a, b] of w.edges) line(a, b, '#667');
  // The eye and its frustum.
  const [near, far] = w.frustum;
  for (let i = 0; i < 4; i++) {
    line(near[i], near[(i + 1) % 4], '#9ab');
    line(far[i], far[(i + 1) % 4], '#567');
    line(w.eye, far[i], '#567');
  }
  dotAt(w.eye, '#9ab'); label(w.eye, 'eye', '#9ab');
  line(w.eye, w.center, '#9ab', 1, [3, 3]);
  // The lights.
  for (const l of w.lights) {
    const color = `rgb(${l.color.map((c) => Math.round(80 + 175 * Math.min(1, c))).join(',')})`;
    if (l.position[3] === 0) {
      const d = norm(l.position);
      const from = add([0, 0, 0], d, 6);
      arrow(from, d, -2.5, color, `GL_LIGHT${l.id} (w = 0)`);
    } else {
      const p = l.position.slice(0, 3);
      dotAt(p, color, 5); label(p, `GL_LIGHT${l.id}`, color);
      if (l.spot) {
        const [axis, cutoff] = l.spot;
        const a = norm(axis);
        const side = norm(Math.abs(a[1]) < 0.9 ? cross(a, [0, 1, 0]) : cross(a, [1, 0, 0]));
        const side2 = cross(a, side);
        const len = 2.5, radius = len * Math.tan(cutoff * Math.PI / 180);
        const ring = [];
        for (let k = 0; k < 16; k++) {
          const t = k / 16 * 2 * Math.PI;
          ring.push(add(add(p, a, len), add(side.map((v) => v * Math.cos(t)), side2, Math.sin(t)), radius));
        }
        for (let k = 0; k < 16; k++) {
          line(ring[k], ring[(k + 1) % 16], color);
          if (k % 4 === 0) line(p, ring[k], color);
        }
      }
    }
  }
  // The vectors at the probed point.
  if (probe) {
    const p = probe.point;
    dotAt(p, '#fff', 3);
    arrow(p, probe.n, 1.2, '#6cf', 'n');
    arrow(p, probe.v, 1.2, '#eee', 'v');
    for (const l of probe.lights) {
      line(l.from, p, '#fd5', 1, [4, 3]);
      arrow(p, l.l, 1.2, '#fd5', 'l');
      arrow(p, l.h, 1.2, '#5e5', 'h');
      arrow(p, l.r, 1.2, '#f66', 'r');
    }
  }
}

function worldControls() {
  const canvas = $('#world');
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY }; e.preventDefault(); });
  window.addEventListener('mouseup', () => { drag = null; });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    world.azimuth -= (e.clientX - drag.x) * 0.01;
    world.elevation = Math.max(-1.5, Math.min(1.5, world.elevation + (e.clientY - drag.y) * 0.01));
    drag = { x: e.clientX, y: e.clientY };
    drawWorld();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    world.distance = Math.max(4, Math.min(60, world.distance * Math.exp(e.deltaY * 0.001)));
    drawWorld();
  }, { passive: false });
}

// ---- The command panel ----------------------------------------------------------------

let dragging = null; // { param, start, y, steps }

function show() {
  const code = $('#code');
  code.textContent = '';
  for (const t of view.code) {
    if (t.p === undefined) {
      code.appendChild(document.createTextNode(t.t));
    } else {
      const span = document.createElement('span');
      span.className = 'num';
      if (dragging && dragging.param === t.p) span.classList.add('dragging');
      span.dataset.p = t.p;
      span.textContent = t.v;
      code.appendChild(span);
    }
  }
  for (const b of document.querySelectorAll('#pages button')) {
    b.classList.toggle('active', b.dataset.page === view.page);
  }
  const o = view.options;
  for (const name of ['shading', 'normals', 'viewer', 'specular', 'frame']) {
    for (const input of document.querySelectorAll(`input[name=${name}]`)) input.checked = input.value === o[name];
  }
  for (const name of ['two_side', 'floor', 'shadow']) $(`input[name=${name}]`).checked = o[name];
  $('select[name=model]').value = o.model;
  o.lights.forEach((on, i) => {
    const box = $(`#light-${i}`);
    if (box) box.checked = on;
  });
}

function helpFor(p) {
  const info = view.params[p];
  if (!info) return;
  $('#help').textContent = `${info.help}. Range ${info.min} to ${info.max}, step ${info.step}.`;
}

function panelControls() {
  const code = $('#code');
  code.addEventListener('mouseover', (e) => {
    const p = e.target.dataset && e.target.dataset.p;
    if (p) helpFor(p);
  });
  code.addEventListener('mousedown', (e) => {
    const p = e.target.dataset && e.target.dataset.p;
    if (!p) return;
    e.preventDefault();
    dragging = { param: p, start: parseFloat(e.target.textContent), y: e.clientY, steps: 0 };
    e.target.classList.add('dragging');
    helpFor(p);
  });
  window.addEventListener('mousemove', (e) => {
    if (!dragging) return;
    const steps = Math.round((dragging.y - e.clientY) / 3);
    if (steps === dragging.steps) return;
    dragging.steps = steps;
    call({ cmd: 'drag', param: dragging.param, start: dragging.start, steps });
  });
  window.addEventListener('mouseup', () => {
    if (!dragging) return;
    dragging = null;
    show();
  });
}

function toggles() {
  const send = (name, value) => call({ cmd: 'option', name, value });
  for (const input of document.querySelectorAll('#controls input[type=radio]')) {
    input.addEventListener('change', () => send(input.name, input.value));
  }
  for (const name of ['two_side', 'floor', 'shadow']) {
    const input = $(`input[name=${name}]`);
    input.addEventListener('change', () => send(name, input.checked ? 'on' : 'off'));
  }
  const lights = $('#lights');
  for (let i = 0; i < 8; i++) {
    const label = document.createElement('label');
    label.innerHTML = `<input type="checkbox" id="light-${i}"> ${i}`;
    label.title = i === 0 ? 'GL_LIGHT0: white diffuse and specular by default'
      : `GL_LIGHT${i}: black diffuse and specular by default (set them on the Lights page)`;
    lights.appendChild(label);
    label.firstChild.addEventListener('change', (e) => send('light', `${i} ${e.target.checked ? 'on' : 'off'}`));
  }
  $('select[name=model]').addEventListener('change', (e) => send('model', e.target.value));
  const presets = $('select[name=preset]');
  for (const name of view.options.presets) {
    const option = document.createElement('option');
    option.textContent = name;
    presets.appendChild(option);
  }
  presets.addEventListener('change', () => {
    if (presets.value) send('preset', presets.value);
    presets.value = '';
  });
  for (const b of document.querySelectorAll('#pages button')) {
    b.addEventListener('click', () => send('page', b.dataset.page));
  }
  $('#reset').addEventListener('click', () => call({ cmd: 'reset' }));
  $('#export-toml').addEventListener('click', () => download('tutor.toml', exported(0), 'application/toml'));
  $('#export-c').addEventListener('click', () => download('tutor.c', exported(1), 'text/x-c'));
}

function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function dropControls() {
  document.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dropping'); });
  document.addEventListener('dragleave', () => document.body.classList.remove('dropping'));
  document.addEventListener('drop', async (e) => {
    e.preventDefault();
    document.body.classList.remove('dropping');
    const file = e.dataTransfer.files[0];
    if (file) importText(await file.text());
  });
}

function importText(text) {
  return call({ cmd: 'import', text });
}

// ---- For tests and measurements -------------------------------------------------------

function base64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

window.tutor = {
  call,
  exportToml: () => exported(0),
  exportC: () => exported(1),
  importText,
  // The RGBA bytes illume drew, and the canvas's pixels, as base64.
  frame: () => base64(lastFrame),
  canvas: () => {
    const c = $('#view');
    return base64(new Uint8Array(viewContext().getImageData(0, 0, c.width, c.height).data.buffer));
  },
  // Draws any scene file's text (not the state) and returns its RGBA bytes as base64,
  // or the parser's error.
  // With `gl`, through its GL calls on illume_gl::Context instead of illume_render.
  renderScene: (text, gl = false) => {
    const reply = call({ cmd: 'render_scene', text, gl });
    if (!reply.ok) return { error: reply.error };
    const n = reply.width * reply.height * 4;
    return { frame: base64(new Uint8Array(ex.memory.buffer, ex.tutor_frame(), n)) };
  },
  // Draws the current state `n` times and returns each draw's milliseconds.
  bench: (n) => {
    const out = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      ex.tutor_render();
      out.push(performance.now() - t0);
    }
    return out;
  },
  // Draws and shows (copy, opaque alpha, putImageData) `n` times; each one's milliseconds.
  benchDraw: (n) => {
    const out = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      draw();
      out.push(performance.now() - t0);
    }
    return out;
  },
  ready: false,
};

async function main() {
  const bytes = await (await fetch('tutor.wasm')).arrayBuffer();
  const { instance } = await WebAssembly.instantiate(bytes, {});
  ex = instance.exports;
  call({ cmd: 'view' });
  toggles();
  show();
  cameraControls();
  worldControls();
  panelControls();
  dropControls();
  draw();
  drawWorld();
  dirty = false;
  requestAnimationFrame(frameLoop);
  window.tutor.ready = true;
}

main().catch((e) => {
  $('#notes').textContent = `the tutor did not start: ${e}`;
  console.error(e);
});
