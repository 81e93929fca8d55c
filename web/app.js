// SPDX-License-Identifier: MIT
// The bridge between the page and the engine (shadelab.wasm): start-up, the frame loop, the
// drawing buffer's size, the URL state and the hooks for tests (window.shadelab,
// window.shadelabReady). The controls are built by page.js from what the engine describes; the
// canvas's input is input.js's, the user's files files.js's.
'use strict';

const canvas = document.getElementById('canvas');
const params = new URLSearchParams(location.search);
const fixedSize = /^(\d+)x(\d+)$/.exec(params.get('size') || '');

// false while a change is waiting for its frame; true once a frame of the current state is drawn.
window.shadelabReady = false;
const engine = {
  call: null, dirty: true, held: 0, last: 0, frameTimes: [], waiters: [], frames: 0,
  // Frames that keep up (docs/web.md): while something moves, frames are drawn at `scale` of
  // each side, adjusted so that the time between frames stays under `budgetMs`.
  movingUntil: 0, wasMoving: false, scale: 0.5, budgetMs: 50, lastMovingAt: 0,
  state: null, devicePixels: null, file: null, sizeLog: [],
  fetching: 0, // changes waiting for built-in images (fetchBuiltins)
};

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
  start: (w, h, scene) => call('shadelab_start', {ret: 'string', args: ['number', 'number', 'string']}, [w, h, scene]),
  describe: () => JSON.parse(call('shadelab_describe', {ret: 'string', args: []}, [])),
  apply: (changes) => JSON.parse(call('shadelab_apply', {ret: 'string', args: ['string']}, [JSON.stringify(changes)])),
  open: (name, text) => JSON.parse(call('shadelab_open', {ret: 'string', args: ['string', 'string']}, [name, text])),
  openPath: (path) => JSON.parse(call('shadelab_open_path', {ret: 'string', args: ['string']}, [path])),
  builtinCopy: (relative, to) => call('shadelab_builtin_copy', {ret: 'number', args: ['string', 'string']}, [relative, to]) === 1,
  sceneJson: () => call('shadelab_scene_json', {ret: 'string', args: []}, []),
  resize: (w, h) => call('shadelab_resize', {ret: null, args: ['number', 'number']}, [w, h]),
  frame: (dt, scale) => call('shadelab_frame', {ret: 'string', args: ['number', 'number']}, [dt, scale]),
  drawnSize: () => {
    const packed = call('shadelab_drawn_size', {ret: 'number', args: []}, []);
    return [Math.floor(packed / 65536), packed % 65536];
  },
  pixels: () => call('shadelab_pixels', {ret: 'number', args: []}, []),
  camera: (what, a, b) => call('shadelab_camera', {ret: null, args: ['number', 'number', 'number']}, [what, a, b]),
  pick: (x, y) => JSON.parse(call('shadelab_pick', {ret: 'string', args: ['number', 'number']}, [x, y])),
};

// The drawing buffer: size=WxH exactly, else the canvas's content box in device pixels, so
// that one pixel of the picture is one pixel of the screen at any devicePixelRatio.
function bufferSize() {
  if (fixedSize) return [Number(fixedSize[1]), Number(fixedSize[2])];
  if (engine.devicePixels) return engine.devicePixels;
  const ratio = window.devicePixelRatio || 1;
  return [Math.max(1, Math.round(canvas.clientWidth * ratio)),
          Math.max(1, Math.round(canvas.clientHeight * ratio))];
}

function fitCanvas() {
  if (fixedSize) {
    // W x H device pixels: W / devicePixelRatio CSS pixels. Custom properties, because
    // emscripten's GLFW clears the canvas's inline width and height when it resizes it.
    const ratio = window.devicePixelRatio || 1;
    canvas.classList.add('fixed');
    canvas.style.setProperty('--fixed-width', `${Number(fixedSize[1]) / ratio}px`);
    canvas.style.setProperty('--fixed-height', `${Number(fixedSize[2]) / ratio}px`);
  }
  const [w, h] = bufferSize();
  if (canvas.width !== w || canvas.height !== h) {
    api.resize(w, h);
    changed();
  }
}

// The device-pixel box where the browser reports it (Chrome, Edge, Firefox 93+); the rounded
// CSS box times devicePixelRatio elsewhere (Safari). A change of ratio (a zoom, a window moved
// to another screen) changes the box, so the observer sees it too.
function observeSize() {
  window.addEventListener('resize', fitCanvas);
  if (!('ResizeObserver' in window)) return;
  const observer = new ResizeObserver((entries) => {
    const entry = entries[entries.length - 1];
    const box = entry.devicePixelContentBoxSize && entry.devicePixelContentBoxSize[0];
    const ratio = window.devicePixelRatio || 1;
    // Trusted where it agrees with the CSS box times the ratio, up to the snapping of the
    // edges: an emulated ratio (a browser's device mode) leaves it at the screen's own.
    const agrees = box && Math.abs(box.inlineSize - canvas.clientWidth * ratio) <= 2 &&
                   Math.abs(box.blockSize - canvas.clientHeight * ratio) <= 2;
    engine.devicePixels = agrees ? [Math.max(1, box.inlineSize), Math.max(1, box.blockSize)] : null;
    fitCanvas();
  });
  try {
    observer.observe(canvas, {box: 'device-pixel-content-box'});
  } catch (error) {
    observer.observe(canvas, {box: 'content-box'});
  }
}

// Something the picture depends on changed: the next animation frame draws it.
function changed() {
  engine.dirty = true;
  window.shadelabReady = false;
}

// A continuous change (a drag, the wheel, a slider held): cheap frames until it rests.
function moving() {
  engine.movingUntil = performance.now() + 200;
  changed();
}

const playingAnimation = () => engine.state && engine.state.animated && engine.state.playing;

// The next moving frame's scale, from the time between the last two: the share of pixels
// follows the budget, within a quarter of each side and the full picture.
function adjustScale(now) {
  if (engine.wasMoving && engine.lastMovingAt) {
    const interval = now - engine.lastMovingAt;
    if (interval > engine.budgetMs) {
      engine.scale *= Math.sqrt(engine.budgetMs / interval);
    } else if (interval < 0.6 * engine.budgetMs) {
      engine.scale *= 1.1;
    }
    // An animation that only plays keeps at least half of each side: nothing is held still
    // to look at, so it is watched, not steered.
    const floor = now < engine.movingUntil || engine.held > 0 ? 0.25 : 0.5;
    engine.scale = Math.min(1, Math.max(floor, engine.scale));
  }
  engine.lastMovingAt = now;
}

function loop(now) {
  const dt = engine.last ? Math.min((now - engine.last) / 1000, 0.5) : 0;
  engine.last = now;
  const isMoving = now < engine.movingUntil || engine.held > 0 || playingAnimation();
  // The first frame at rest after moving is the full picture.
  if (engine.wasMoving && !isMoving) engine.dirty = true;
  // Until the URL's scene has its images, nothing is drawn (not the scene it replaces).
  const waitingFirst = engine.fetching > 0 && engine.frames === 0;
  if (!waitingFirst && (engine.dirty || isMoving || engine.continuous)) {
    if (isMoving && !engine.continuous) adjustScale(now);
    const scale = isMoving && !engine.continuous ? engine.scale : 1;
    const t0 = performance.now();
    const failure = api.frame(dt, scale);
    // Measuring: a one-pixel read waits for the GPU (here the GPU process's SwiftShader),
    // so the call's time is the frame's whole cost, not only its submission.
    if (engine.continuous) engine.gl.readPixels(0, 0, 1, 1, engine.gl.RGBA, engine.gl.UNSIGNED_BYTE, engine.pixel);
    if (failure && failure !== engine.failure) page.showError(failure);
    engine.failure = failure;
    engine.frames += 1;
    engine.drawn = api.drawnSize();
    engine.frameTimes.push({at: now, cpu: performance.now() - t0, size: engine.drawn});
    if (engine.frameTimes.length > 600) engine.frameTimes.shift();
    if (engine.sizeLog.length < 1000) engine.sizeLog.push(engine.drawn);
    engine.dirty = false;
    if (playingAnimation()) page.clockTick();
    // A scene waiting for its images is not drawn yet: the old picture is not the new state's.
    window.shadelabReady = (!isMoving || playingAnimation()) && engine.fetching === 0;
    if (window.shadelabReady) engine.waiters.splice(0).forEach((resolve) => resolve());
  }
  if (!isMoving) engine.lastMovingAt = 0;
  engine.wasMoving = isMoving;
  requestAnimationFrame(loop);
}

// Resolves once a frame of the state as it is now has been drawn (the full picture, unless an
// animation plays).
function drawn() {
  if (window.shadelabReady) return Promise.resolve();
  return new Promise((resolve) => engine.waiters.push(resolve));
}

// The URL follows the state, so a link restores it (a teacher's slide).
function writeUrl(state) {
  const q = new URLSearchParams();
  // A file opened from disk has no address to link to: the link names it, to be opened again.
  if (!state.scene.startsWith('/')) q.set('scene', state.scene);
  else if (engine.file) q.set('file', engine.file);
  if (state.model) q.set('model', state.model);
  if (state.shading) q.set('shading', state.shading);
  if (state.preset) q.set('preset', '1');
  if (state.lod) q.set('lod', '1');
  if (!state.maps) q.set('maps', '0');
  // Paused, the moment shown; while playing, the time runs on and a link starts from 0.
  if (state.animated && !state.playing) q.set('t', String(Math.round(state.time * 100) / 100));
  if (state.animated && !state.playing) q.set('play', '0');
  if (state.speed !== 1) q.set('speed', String(state.speed));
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
  if (params.get('t')) changes.time = Number(params.get('t'));
  if (params.get('play')) changes.playing = params.get('play') !== '0';
  if (params.get('speed')) changes.speed = Number(params.get('speed'));
  return changes;
}

// Applies changes to the engine; returns its description, or throws its one-line error. A
// scene that waits for built-in images throws an error with `needs`: applyFetching() fetches.
function applyChanges(changes) {
  const result = api.apply(changes);
  if (result.error) throw Object.assign(new Error(result.error), {needs: result.needs});
  adopted(result);
  return result;
}

// The large built-in images (the Earth, the sky's faces) are not in the .wasm: they lie beside
// the page as assets/PATH and are fetched the first time a scene names them, into the memory
// file system's /builtin/, where the engine reads them (docs/web.md, Size and speed).
const fetches = new Map(); // path -> the promise of its fetch
function fetchBuiltins(names) {
  return Promise.all(names.map((name) => {
    if (!fetches.has(name)) {
      fetches.set(name, fetch('assets/' + name).then(async (response) => {
        if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`);
        const bytes = new Uint8Array(await response.arrayBuffer());
        Module.FS.mkdirTree('/builtin/' + name.slice(0, name.lastIndexOf('/')));
        Module.FS.writeFile('/builtin/' + name, bytes);
      }).catch((error) => {
        fetches.delete(name); // a later try fetches it again
        throw new Error(`could not fetch the built-in image assets/${name} (${error.message}); ` +
                        'the scene needs it: serve the folder assets/ of the build beside the page');
      }));
    }
    return fetches.get(name);
  }));
}

// Runs `attempt` (a function that throws an error with `needs`, as applyChanges does) again
// once the images it waits for are fetched; the picture stays the last one until then.
async function withFetching(attempt) {
  for (let round = 0; ; ++round) {
    try {
      return attempt();
    } catch (error) {
      if (!error.needs || round > 2) throw error;
      const status = document.getElementById('status');
      status.textContent = `fetching ${error.needs.join(', ')}…`;
      engine.fetching += 1;
      window.shadelabReady = false;
      try {
        await fetchBuiltins(error.needs);
      } finally {
        engine.fetching -= 1;
        changed();
      }
      status.textContent = 'ready';
    }
  }
}
const applyFetching = (changes) => withFetching(() => applyChanges(changes));

// A new state from the engine (a change, or a file opened): the loop and the URL follow it.
function adopted(result) {
  if (!result.state.scene.startsWith('/')) engine.file = null;
  engine.state = result.state;
  changed();
  writeUrl(result.state);
}

// The WebGL2 context is made as soon as the page is parsed, while shadelab.wasm still downloads
// and compiles off the main thread: making one takes 0.3 s to 1 s in SwiftShader, which the
// first picture would otherwise wait for after the engine (docs/web.md, Size and speed). The
// attributes are those emscripten's GLFW then asks for (platform/WebContext.cpp), so it takes
// this same context.
document.addEventListener('DOMContentLoaded', () => {
  canvas.getContext('webgl2', {alpha: false, depth: true, stencil: true, antialias: false});
}, {once: true});

function start() {
  const [w, h] = bufferSize();
  const failure = api.start(w, h, params.get('scene') || 'four-spheres');
  if (failure) {
    page.showError(failure);
    document.getElementById('status').textContent = 'no picture: ' + failure;
    return;
  }
  fitCanvas();
  let description;
  const changes = readUrl();
  // The engine opened with the URL's scene where it could (one load for the first picture);
  // one that waits for its images is applied once they are fetched.
  const wanted = changes.scene;
  delete changes.scene;
  try {
    description = applyChanges(changes);
  } catch (error) {
    page.showError(error.message);
    description = api.describe();
    engine.state = description.state;
  }
  const later = wanted && wanted !== description.state.scene ? wanted : null;
  const gl = canvas.getContext('webgl2');
  const unmasked = gl && gl.getExtension('WEBGL_debug_renderer_info');
  engine.gl = gl;
  engine.pixel = new Uint8Array(4);
  engine.renderer = !gl ? 'no WebGL2'
    : gl.getParameter(gl.VERSION) + ', ' + gl.getParameter(unmasked ? unmasked.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
  engine.lazy = description.lazyAssets;
  const context = {apply: applyChanges, applyFetching, withFetching, fetchBuiltins, adopted, api, changed, moving, engine};
  page.build(description, context);
  files.install(context);
  controls.install(context);
  input.install(context);
  editor.install(context);
  observeSize();
  requestAnimationFrame(loop);
  const status = document.getElementById('status');
  status.textContent = params.get('file') && !params.get('scene')
    ? `ready: ${params.get('file')} was opened from disk; open it again to see it` : 'ready';
  window.shadelab = testHooks();
  if (later) {
    const urlChanges = readUrl();
    delete urlChanges.scene;
    // The scene first, then the URL's other choices again (a new scene clears the sliders).
    page.attemptFetching({scene: later}).then(() => page.attempt(urlChanges));
  }
}

// For any test tool: the state, changes that resolve once drawn, and the canvas's pixels.
function testHooks() {
  return {
    describe: () => api.describe(),
    apply: async (changes) => {
      const result = await applyFetching(changes);
      page.refresh(result);
      await drawn();
      return result;
    },
    // RGBA, row 0 at the top, of a full frame drawn now: exactly what the canvas then shows.
    pixels: () => {
      const pointer = api.pixels();
      return Array.from(Module.HEAPU8.subarray(pointer, pointer + canvas.width * canvas.height * 4));
    },
    pick: (x, y) => api.pick(x, y),
    open: async (name, text) => {
      const result = await page.openText(name, text);
      changed(); // a failed open changes nothing, but the promise still waits for a frame
      await drawn();
      return result;
    },
    sceneJson: () => api.sceneJson(),
    drawn,
    // Frames drawn since the page started, and the size the last was drawn at.
    frames: () => engine.frames,
    drawnSize: () => engine.drawn,
    buffer: () => [canvas.width, canvas.height],
    // The sizes frames were drawn at since the last call.
    measureSizes: () => engine.sizeLog.splice(0),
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
    editor: editor.hooks,
  };
}
