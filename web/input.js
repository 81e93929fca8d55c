// SPDX-License-Identifier: MIT
// The canvas's input: the viewer's camera by mouse (drag, middle drag, wheel), by touch (one
// finger looks, two pinch to zoom and move together to pan) and by keyboard (the fly keys held;
// page.js's key() for the rest). Tab and Shift+Tab are the browser's, so focus can always
// leave the canvas; Esc hands it to the panel.
'use strict';

const input = (() => {
  let ctx = null;
  const canvas = document.getElementById('canvas');
  const pointers = new Map(); // pointerId -> {x, y}, the fingers or the mouse down now
  let dragging = null; // one pointer: {x, y, button}
  let gesture = null; // two pointers: {distance, x, y} of the last step
  let moved = false;

  const hints = {
    mouse: 'drag: look (orbit: O) · middle drag: pan · wheel: zoom · W A S D Q E: fly · 1–8: model · ' +
           'F G P: shading · [ ]: previous / next scene · Space: play / pause · L: flashlight · K: sky · ' +
           'N: maps · I: sky light · click: select · Ctrl+Z, Ctrl+Y: undo, redo · Tab, Esc: leave the picture',
    touch: 'one finger: look · pinch: zoom · two fingers: pan · tap: select · the panel: everything else',
  };
  // The hint names the keys of the device in hand: a touch screen has no wheel or WASD.
  function showHint(kind) {
    const hint = document.getElementById('hint');
    if (hint.dataset.kind === kind) return;
    hint.dataset.kind = kind;
    hint.textContent = hints[kind];
  }

  function twoFingers() {
    const [a, b] = [...pointers.values()];
    return {distance: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2};
  }

  function down(e) {
    showHint(e.pointerType === 'touch' ? 'touch' : 'mouse');
    pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
    canvas.setPointerCapture(e.pointerId);
    canvas.focus({focusVisible: false});
    if (pointers.size === 1) {
      dragging = {x: e.clientX, y: e.clientY, button: e.button};
      moved = false;
    } else if (pointers.size === 2) {
      dragging = null; // a second finger: no look, no pick
      gesture = twoFingers();
    }
  }

  function move(e) {
    if (!pointers.has(e.pointerId)) return;
    pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
    if (pointers.size === 2 && gesture) {
      const now = twoFingers();
      // Pinching apart zooms in: one wheel notch per 10 % of the fingers' distance.
      if (gesture.distance > 0 && now.distance > 0) {
        ctx.api.camera(1, Math.log(now.distance / gesture.distance) / Math.log(1.1), 0);
      }
      ctx.api.camera(2, now.x - gesture.x, now.y - gesture.y);
      gesture = now;
      ctx.moving();
      return;
    }
    if (!dragging) return;
    const dx = e.clientX - dragging.x, dy = e.clientY - dragging.y;
    if (dx === 0 && dy === 0) return;
    moved = moved || Math.abs(dx) + Math.abs(dy) > 2;
    ctx.api.camera(dragging.button === 1 ? 2 : 0, dx, dy);
    dragging.x = e.clientX;
    dragging.y = e.clientY;
    ctx.moving();
  }

  function up(e) {
    if (dragging && !moved && e.button === 0 && pointers.size === 1) page.pickAt(e);
    pointers.delete(e.pointerId);
    if (pointers.size < 2) gesture = null;
    dragging = null;
  }

  function install(context) {
    ctx = context;
    showHint(window.matchMedia('(pointer: coarse)').matches ? 'touch' : 'mouse');
    canvas.addEventListener('pointerdown', down);
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', up);
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      showHint('mouse');
      ctx.api.camera(1, e.deltaY < 0 ? 1 : -1, 0);
      ctx.moving();
    }, {passive: false});
    const moves = {KeyW: 0, KeyS: 1, KeyA: 2, KeyD: 3, KeyQ: 4, KeyE: 5};
    const held = new Set();
    const hold = (e, pressed) => {
      if (!(e.code in moves) || e.ctrlKey || e.metaKey || e.altKey) return false;
      if (pressed === held.has(e.code)) return true;
      pressed ? held.add(e.code) : held.delete(e.code);
      ctx.engine.held = held.size;
      ctx.api.camera(3, moves[e.code], pressed ? 1 : 0);
      ctx.changed();
      return true;
    };
    canvas.addEventListener('keydown', (e) => {
      if (e.code === 'Escape') {
        document.getElementById('scene').focus();
        e.preventDefault();
        return;
      }
      if (e.code === 'Tab') return; // the browser's: focus moves on
      if (hold(e, true) || page.key(e)) e.preventDefault();
    });
    canvas.addEventListener('keyup', (e) => hold(e, false));
    canvas.addEventListener('blur', () => [...held].forEach((code) => hold({code}, false)));
  }

  // Emscripten's GLFW cancels every Tab and Backspace on the window, in the capture phase,
  // which would trap the focus in the page. Registered before it (this script runs before the
  // engine's), this listener keeps both keys from it, so Tab does what it does on any page.
  window.addEventListener('keydown', (e) => {
    if (e.code === 'Tab' || e.code === 'Backspace') e.stopImmediatePropagation();
  }, true);

  return {install};
})();
