// SPDX-License-Identifier: MIT
// The bridge between the page and the engine (shadelab.wasm): start-up, the frame loop, the
// camera's input, the URL state and the hooks for tests (window.shadelab, window.shadelabReady).
// The controls themselves are built by page.js from what the engine describes.
'use strict';

const canvas = document.getElementById('canvas');
const params = new URLSearchParams(location.search);
const fixedSize = /^(\d+)x(\d+)$/.exec(params.get('size') || '');

// false while a change is waiting for its frame; true once a frame of the current state is drawn.
window.shadelabReady = false;
const engine = {call: null, dirty: true, held: 0, last: 0, frameTimes: [], waiters: []};

var Module = {
  canvas,
  print: (text) => console.log(text),
  printErr: (text) => console.error(text),
  onRuntimeInitialized: start,
};

function call(name, types, args) {
  return Module.ccall(name, types.ret, types.args, args);
}
const api = {
  start: (w, h) => call('shadelab_start', {ret: 'string', args: ['number', 'number']}, [w, h]),
  describe: () => JSON.parse(call('shadelab_describe', {ret: 'string', args: []}, [])),
  apply: (changes) => JSON.parse(call('shadelab_apply', {ret: 'string', args: ['string']}, [JSON.stringify(changes)])),
  open: (name, text) => JSON.parse(call('shadelab_open', {ret: 'string', args: ['string', 'string']}, [name, text])),
  sceneJson: () => call('shadelab_scene_json', {ret: 'string', args: []}, []),
  resize: (w, h) => call('shadelab_resize', {ret: null, args: ['number', 'number']}, [w, h]),
  frame: (dt) => call('shadelab_frame', {ret: 'string', args: ['number']}, [dt]),
  pixels: () => call('shadelab_pixels', {ret: 'number', args: []}, []),
  camera: (what, a, b) => call('shadelab_camera', {ret: null, args: ['number', 'number', 'number']}, [what, a, b]),
  pick: (x, y) => JSON.parse(call('shadelab_pick', {ret: 'string', args: ['number', 'number']}, [x, y])),
};

// The drawing buffer's size: size=WxH exactly, else the canvas's CSS box.
function bufferSize() {
  if (fixedSize) return [Number(fixedSize[1]), Number(fixedSize[2])];
  const box = canvas.getBoundingClientRect();
  return [Math.max(1, Math.round(box.width)), Math.max(1, Math.round(box.height))];
}

function fitCanvas() {
  const [w, h] = bufferSize();
  if (canvas.width !== w || canvas.height !== h) {
    api.resize(w, h);
    changed();
  }
  if (fixedSize) {
    canvas.classList.add('fixed');
    canvas.style.width = w + 'px';
    canvas.style.height = h + 'px';
  }
}

// Something the picture depends on changed: the next animation frame draws it.
function changed() {
  engine.dirty = true;
  window.shadelabReady = false;
}

function loop(now) {
  const dt = engine.last ? Math.min((now - engine.last) / 1000, 0.1) : 0;
  engine.last = now;
  if (engine.dirty || engine.held > 0 || engine.continuous) {
    const t0 = performance.now();
    const failure = api.frame(dt);
    // Measuring: a one-pixel read waits for the GPU (here the GPU process's SwiftShader),
    // so the call's time is the frame's whole cost, not only its submission.
    if (engine.continuous) engine.gl.readPixels(0, 0, 1, 1, engine.gl.RGBA, engine.gl.UNSIGNED_BYTE, engine.pixel);
    if (failure && failure !== engine.failure) page.showError(failure);
    engine.failure = failure;
    engine.frameTimes.push({at: now, cpu: performance.now() - t0});
    if (engine.frameTimes.length > 600) engine.frameTimes.shift();
    engine.dirty = false;
    window.shadelabReady = true;
    const waiting = engine.waiters.splice(0);
    waiting.forEach((resolve) => resolve());
  }
  requestAnimationFrame(loop);
}

// Resolves once a frame of the state as it is now has been drawn.
function drawn() {
  if (window.shadelabReady) return Promise.resolve();
  return new Promise((resolve) => engine.waiters.push(resolve));
}

// The URL follows the state, so a link restores it (a teacher's slide).
function writeUrl(state) {
  const q = new URLSearchParams();
  // A file opened from disk has no address to link to; the link then names no scene.
  if (!state.scene.startsWith('/')) q.set('scene', state.scene);
  if (state.model) q.set('model', state.model);
  if (state.shading) q.set('shading', state.shading);
  if (state.preset) q.set('preset', '1');
  if (state.lod) q.set('lod', '1');
  if (!state.maps) q.set('maps', '0');
  if (fixedSize) q.set('size', fixedSize[0]);
  history.replaceState(null, '', '?' + q.toString().replace(/%2F/g, '/'));
}

function readUrl() {
  const changes = {};
  if (params.get('scene')) changes.scene = params.get('scene');
  if (params.get('model')) changes.model = params.get('model');
  if (params.get('shading')) changes.shading = params.get('shading');
  if (params.get('preset')) changes.preset = params.get('preset') === '1';
  if (params.get('lod')) changes.lod = params.get('lod') === '1';
  if (params.get('maps')) changes.maps = params.get('maps') === '1';
  return changes;
}

// Applies changes to the engine; returns its description, or throws its one-line error.
function applyChanges(changes) {
  const result = api.apply(changes);
  if (result.error) throw new Error(result.error);
  changed();
  writeUrl(result.state);
  return result;
}

function start() {
  const [w, h] = bufferSize();
  const failure = api.start(w, h);
  if (failure) {
    page.showError(failure);
    document.getElementById('status').textContent = 'no picture: ' + failure;
    return;
  }
  fitCanvas();
  let description;
  try {
    description = applyChanges(readUrl());
  } catch (error) {
    page.showError(error.message);
    description = api.describe();
  }
  const gl = canvas.getContext('webgl2');
  const unmasked = gl && gl.getExtension('WEBGL_debug_renderer_info');
  engine.gl = gl;
  engine.pixel = new Uint8Array(4);
  engine.renderer = !gl ? 'no WebGL2'
    : gl.getParameter(gl.VERSION) + ', ' + gl.getParameter(unmasked ? unmasked.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
  page.build(description, {apply: applyChanges, api, changed, engine});
  window.addEventListener('resize', fitCanvas);
  installInput();
  requestAnimationFrame(loop);
  document.getElementById('status').textContent = 'ready';
  window.shadelab = testHooks();
}

// Mouse and keyboard on the canvas: the viewer's camera and keys (viewer/KeyBindings.cpp).
function installInput() {
  let dragging = null;
  let moved = false;
  canvas.addEventListener('pointerdown', (e) => {
    dragging = {x: e.clientX, y: e.clientY, button: e.button};
    moved = false;
    canvas.setPointerCapture(e.pointerId);
    canvas.focus();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const dx = e.clientX - dragging.x, dy = e.clientY - dragging.y;
    if (dx === 0 && dy === 0) return;
    moved = moved || Math.abs(dx) + Math.abs(dy) > 2;
    api.camera(dragging.button === 1 ? 2 : 0, dx, dy);
    dragging.x = e.clientX;
    dragging.y = e.clientY;
    changed();
  });
  canvas.addEventListener('pointerup', (e) => {
    if (dragging && !moved && e.button === 0) page.pickAt(e);
    dragging = null;
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    api.camera(1, e.deltaY < 0 ? 1 : -1, 0);
    changed();
  }, {passive: false});
  const moves = {KeyW: 0, KeyS: 1, KeyA: 2, KeyD: 3, KeyQ: 4, KeyE: 5};
  const down = new Set();
  const hold = (e, pressed) => {
    if (!(e.code in moves)) return false;
    if (pressed === down.has(e.code)) return true;
    pressed ? down.add(e.code) : down.delete(e.code);
    engine.held = down.size;
    api.camera(3, moves[e.code], pressed ? 1 : 0);
    changed();
    return true;
  };
  canvas.addEventListener('keydown', (e) => {
    if (hold(e, true) || page.key(e)) e.preventDefault();
  });
  canvas.addEventListener('keyup', (e) => hold(e, false));
  canvas.addEventListener('blur', () => [...down].forEach((code) => hold({code}, false)));
}

// For any test tool: the state, changes that resolve once drawn, and the canvas's pixels.
function testHooks() {
  return {
    describe: () => api.describe(),
    apply: async (changes) => {
      const result = applyChanges(changes);
      page.refresh(result);
      await drawn();
      return result;
    },
    // RGBA, row 0 at the top, of a frame drawn now: exactly what the canvas shows.
    pixels: () => {
      const pointer = api.pixels();
      return Array.from(Module.HEAPU8.subarray(pointer, pointer + canvas.width * canvas.height * 4));
    },
    pick: (x, y) => api.pick(x, y),
    open: async (name, text) => {
      const result = page.openText(name, text);
      changed(); // a failed open changes nothing, but the promise still waits for a frame
      await drawn();
      return result;
    },
    sceneJson: () => api.sceneJson(),
    drawn,
    // Frame times of `frames` continuous frames: rAF intervals and the engine's own calls.
    measure: async (frames) => {
      engine.frameTimes = [];
      engine.continuous = true;
      while (engine.frameTimes.length < frames + 1) {
        changed();
        await drawn();
      }
      engine.continuous = false;
      const t = engine.frameTimes;
      const intervals = t.slice(1).map((f, i) => f.at - t[i].at);
      return {intervals, frame: t.slice(1).map((f) => f.cpu)};
    },
    renderer: () => engine.renderer,
  };
}
