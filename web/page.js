// SPDX-License-Identifier: MIT
// The page's HTML controls, built from the engine's description (src/web/Describe.cpp): the
// scene and model lists and each model's sliders come from the C++ registry, never from a
// table here. Every change goes through app.js's apply(), which redraws and updates the URL.
'use strict';

const page = (() => {
  const $ = (id) => document.getElementById(id);
  let ctx = null; // {apply, api, changed, engine} from app.js
  let description = null;

  function showError(message) {
    const box = $('error');
    box.textContent = message || '';
    box.hidden = !message;
  }

  // What the page did for the user that they should know (a built-in image used instead of a
  // missing one); not an error.
  function showNote(message) {
    $('note').textContent = message || '';
    $('note').hidden = !message;
  }

  // Runs a change; a failure shows its one line and leaves the state as it was. A scene that
  // waits for built-in images is loaded once they are fetched (attemptFetching).
  function attempt(changes) {
    try {
      const result = ctx.apply(changes);
      showError('');
      refresh(result);
      return result;
    } catch (error) {
      if (error.needs) {
        attemptFetching(changes);
        return {pending: true};
      }
      showError(error.message);
      return {error: error.message};
    }
  }
  async function attemptFetching(changes) {
    try {
      const result = await ctx.applyFetching(changes);
      showError('');
      refresh(result);
      return result;
    } catch (error) {
      showError(error.message);
      return {error: error.message};
    }
  }

  function fillSelect(select, names, own) {
    select.replaceChildren();
    if (own) select.append(new Option(own, ''));
    names.forEach((name) => select.append(new Option(name, name)));
  }

  // A logarithmic slider maps 0..1000 to min..max on log(1 + v), so 0 stays reachable.
  const slider = {
    toValue: (p, t) => p.log ? Math.expm1(t / 1000 * Math.log1p(p.max)) : p.min + (p.max - p.min) * t / 1000,
    toPosition: (p, v) => Math.round(1000 * (p.log ? Math.log1p(Math.max(v, 0)) / Math.log1p(p.max)
                                                  : (v - p.min) / (p.max - p.min))),
  };
  const format = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : v.toFixed(3));

  function rangeInput(p, value, onInput) {
    const input = document.createElement('input');
    input.type = 'range';
    input.min = 0;
    input.max = 1000;
    input.value = slider.toPosition(p, value);
    input.addEventListener('input', () => {
      ctx.moving();
      onInput(slider.toValue(p, Number(input.value)));
    });
    return input;
  }

  // One row per parameter of the active model: a slider, three for a colour, or a choice.
  function buildParameters(state) {
    const model = description.models.find((m) => m.name === state.activeModel);
    const box = $('parameters');
    box.replaceChildren();
    let surface = false;
    for (const p of model.parameters) {
      // The surface rows (emission, normal strength, opacity, alpha mode, cutoff) follow the
      // model's own under a heading, as in the viewer's panel.
      if (p.surface && !surface) {
        surface = true;
        const heading = document.createElement('p');
        heading.className = 'subhead';
        heading.textContent = 'surface';
        box.append(heading);
      }
      const current = state.values[p.key] || p.default;
      const label = document.createElement('label');
      label.title = `${p.key}: default ${p.default.join(', ')}; preset ${p.preset.join(', ')}`;
      label.append(p.label);
      const out = document.createElement('output');
      if (p.kind === 'choice') {
        const select = document.createElement('select');
        p.options.forEach((name, i) => select.append(new Option(name, i)));
        select.value = current[0];
        select.dataset.key = p.key;
        select.addEventListener('change', () => attempt({values: {[p.key]: [Number(select.value)]}}));
        label.append(select);
      } else if (p.kind === 'color') {
        const channels = document.createElement('span');
        channels.className = 'channels';
        const value = current.slice();
        // A swatch (the linear value shown through sRGB) and the numbers on hover.
        const show = () => {
          const srgb = value.map((c) => Math.round(255 * Math.min(1, Math.max(0, c)) ** (1 / 2.2)));
          out.className = 'swatch';
          out.style.background = `rgb(${srgb.join(',')})`;
          out.title = value.map((c) => c.toFixed(3)).join(' ');
        };
        show();
        value.forEach((v, i) => {
          const input = rangeInput(p, v, (x) => {
            value[i] = x;
            show();
            attempt({values: {[p.key]: value}});
          });
          input.dataset.key = p.key;
          input.dataset.channel = i;
          input.setAttribute('aria-label', `${p.label} ${'rgb'[i]}`);
          channels.append(input);
        });
        label.append(channels);
      } else {
        out.textContent = format(current[0]);
        const input = rangeInput(p, current[0], (x) => {
          out.textContent = format(x);
          attempt({values: {[p.key]: [x]}});
        });
        input.dataset.key = p.key;
        label.append(input);
      }
      label.append(out);
      box.append(label);
    }
  }

  function buildLight(state) {
    const box = $('light');
    box.replaceChildren();
    if (state.lightKind === 'none') return;
    const value = state.light.slice();
    ['x', 'y', 'z'].forEach((axis, i) => {
      const p = {min: -10, max: 10, log: false};
      const label = document.createElement('label');
      const out = document.createElement('output');
      out.textContent = value[i].toFixed(2);
      const input = rangeInput(p, value[i], (v) => {
        value[i] = v;
        out.textContent = v.toFixed(2);
        attempt({light: value});
      });
      input.id = 'light-' + axis;
      label.append(`light ${state.lightKind === 'direction' ? 'direction' : ''} ${axis}`, input, out);
      box.append(label);
    });
  }

  // Shows `result`'s state in every control (after a change from a key, the URL or a test).
  function refresh(result) {
    const state = result.state;
    // A file opened from disk joins the list under its own name.
    const own = $('scene').querySelector('option[data-opened]');
    if (state.scene.startsWith('/')) {
      const option = own || new Option('', '');
      option.dataset.opened = '1';
      option.value = state.scene;
      option.textContent = `${ctx.engine.file || state.scene.split('/').pop()} (opened)`;
      if (!own) $('scene').prepend(option);
    } else if (own) {
      own.remove();
    }
    $('scene').value = state.scene;
    $('model').value = state.model || '';
    $('shading').value = state.shading || '';
    $('preset').checked = state.preset;
    $('lod').checked = state.lod;
    $('maps').checked = state.maps;
    $('environment').checked = state.environmentLight === true;
    $('environment').disabled = state.environmentLight === null; // no sky to light with
    $('tonemap').value = state.tonemap;
    $('term').value = state.term;
    $('exposure').value = state.exposure;
    $('exposure-value').textContent = Number(state.exposure).toFixed(2) + ' EV';
    buildParameters(state);
    buildLight(state);
    refreshClock(state);
    controls.refresh(state);
  }

  // The time row: play or pause, the scene time, the speed; only for a scene that moves.
  function refreshClock(state) {
    for (const id of ['play', 'time', 'speed']) $(id).disabled = !state.animated;
    $('play').textContent = state.playing ? 'pause' : 'play';
    $('play').setAttribute('aria-pressed', String(!state.playing));
    $('speed').value = String(state.speed);
    showTime(state.time);
  }
  function showTime(seconds) {
    $('time').max = Math.max(60, Math.ceil(seconds));
    $('time').value = seconds;
    $('time-value').textContent = seconds.toFixed(2) + ' s';
  }
  // While an animation plays: the row follows the clock, four times a second.
  let lastTick = 0;
  function clockTick() {
    const now = performance.now();
    if (now - lastTick < 250) return;
    lastTick = now;
    showTime(ctx.api.describe().state.time);
  }

  // Downloads are named after the scene shown: a built-in's name, or the file's stem.
  const downloadStem = () => (ctx.engine.file || $('scene').value || 'scene').replace(/\.[^.]*$/, '');

  function download(name, blob) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  // A scene file from disk; a bad one shows the loader's located error and keeps the last.
  // One that names a built-in image not fetched yet ("builtin:textures/earth.png") waits for it.
  async function openText(name, text) {
    let result;
    try {
      result = await ctx.withFetching(() => {
        const r = ctx.api.open(name, text);
        if (r.needs) throw Object.assign(new Error(r.error), {needs: r.needs});
        return r;
      });
    } catch (error) {
      result = {error: error.message};
    }
    if (result.error) {
      showError(result.error);
      return result;
    }
    showError('');
    ctx.engine.file = name;
    ctx.adopted(result);
    refresh(result);
    return result;
  }

  function pickAt(event) {
    const box = $('canvas').getBoundingClientRect();
    // The content box, inside the border, holds the picture.
    const canvas = $('canvas');
    const left = box.left + canvas.clientLeft, top = box.top + canvas.clientTop;
    const x = Math.floor((event.clientX - left) * canvas.width / canvas.clientWidth);
    const y = Math.floor((event.clientY - top) * canvas.height / canvas.clientHeight);
    const hit = ctx.api.pick(x, y);
    $('pick').textContent = hit.error ? hit.error : hit.object === null && hit.index === null
      ? `pixel ${x}, ${y}: nothing (sky or background)`
      : `pixel ${x}, ${y}: ${hit.object || '(unnamed)'} #${hit.index}` +
        (hit.position ? ` at ${hit.position.map((v) => v.toFixed(3)).join(', ')}` : '');
    // A left click selects what it hit, as in the viewer (nothing: every object again).
    if (!hit.error) attempt({select: hit.index === null ? null : hit.index});
    ctx.changed();
  }

  // The viewer's keys (viewer/KeyBindings.cpp) where a page can have them.
  function key(e) {
    const models = description.models;
    if (/^Digit[1-8]$/.test(e.code)) {
      const model = models[Number(e.code.slice(5)) - 1];
      if (model) attempt({model: model.name, preset: true});
      return true;
    }
    const shadings = {KeyF: 'flat', KeyG: 'gouraud', KeyP: 'phong'};
    if (e.code in shadings) return attempt({shading: shadings[e.code]}), true;
    // [ and ] switch scenes (the viewer's Tab): the page's Tab moves focus, as everywhere.
    if (e.code === 'BracketRight' || e.code === 'BracketLeft') {
      const names = description.scenes;
      const now = names.indexOf($('scene').value);
      const step = e.code === 'BracketRight' ? 1 : names.length - 1;
      attempt({scene: names[now < 0 ? 0 : (now + step) % names.length]});
      return true;
    }
    if (e.code === 'Space') return togglePlay(), true;
    if (e.code === 'KeyL') return attempt({flashlight: true}), true;
    if (e.code === 'KeyK') return attempt({skyAnchor: true}), true;
    if (e.code === 'KeyN') return attempt({maps: !$('maps').checked}), true;
    if (e.code === 'KeyI' && !$('environment').disabled) {
      return attempt({environmentLight: !$('environment').checked}), true;
    }
    if (e.code === 'KeyO') return ctx.api.camera(4, 0, 0), ctx.changed(), true;
    return false;
  }

  function togglePlay() {
    const state = ctx.api.describe().state;
    // A pause lands on a hundredth of a second, the moment the URL then names exactly.
    if (state.animated) {
      attempt(state.playing ? {playing: false, time: Math.round(state.time * 100) / 100} : {playing: true});
    }
  }

  function build(first, context) {
    ctx = context;
    description = first;
    fillSelect($('scene'), first.scenes);
    fillSelect($('model'), first.models.map((m) => m.name), '(the scene’s own)');
    fillSelect($('shading'), first.shadings, '(the scene’s own)');
    fillSelect($('tonemap'), first.tonemaps);
    fillSelect($('term'), first.terms);
    $('scene').addEventListener('change', () => attempt({scene: $('scene').value}));
    // A model chosen from the menu starts from its preset, as the viewer's keys 1-8 and
    // `shadelab compare` do (the raw defaults hide Cook-Torrance's highlight, wash Strauss
    // out and blacken Ashikhmin-Shirley); the preset box turns it off again.
    $('model').addEventListener('change', () => {
      const model = $('model').value || null;
      attempt(model ? {model, preset: true} : {model: null});
    });
    $('shading').addEventListener('change', () => attempt({shading: $('shading').value || null}));
    $('preset').addEventListener('change', () => attempt({preset: $('preset').checked}));
    $('lod').addEventListener('change', () => attempt({lod: $('lod').checked}));
    $('maps').addEventListener('change', () => attempt({maps: $('maps').checked}));
    $('environment').addEventListener('change',
                                      () => attempt({environmentLight: $('environment').checked}));
    $('tonemap').addEventListener('change', () => attempt({tonemap: $('tonemap').value}));
    $('term').addEventListener('change', () => attempt({term: $('term').value}));
    $('exposure').addEventListener('input', () => attempt({exposure: Number($('exposure').value)}));
    $('save-png').addEventListener('click', () => {
      ctx.api.frame(0); // drawn in this task, so the canvas still holds it for toBlob
      $('canvas').toBlob((blob) => download(downloadStem() + '.png', blob));
    });
    $('save-scene').addEventListener('click', () => {
      download(downloadStem() + '.json', new Blob([ctx.api.sceneJson()], {type: 'application/json'}));
    });
    $('play').addEventListener('click', togglePlay);
    $('time').addEventListener('input', () => {
      ctx.moving();
      attempt({time: Number($('time').value)});
    });
    [0.25, 0.5, 1, 2, 4].forEach((v) => $('speed').append(new Option(`${v}×`, String(v))));
    $('speed').addEventListener('change', () => attempt({speed: Number($('speed').value)}));
    $('theme').addEventListener('click', () => document.documentElement.classList.toggle('light'));
    $('info').textContent = 'WebGL2: ' + ctx.engine.renderer;
    refresh(first);
  }

  return {build, refresh, showError, showNote, openText, pickAt, key, clockTick, attempt, attemptFetching, rangeInput};
})();
