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

  // Runs a change; a failure shows its one line and leaves the state as it was.
  function attempt(changes) {
    try {
      const result = ctx.apply(changes);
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
    input.addEventListener('input', () => onInput(slider.toValue(p, Number(input.value))));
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
    $('scene').value = state.scene.startsWith('/') ? '' : state.scene;
    $('model').value = state.model || '';
    $('shading').value = state.shading || '';
    $('preset').checked = state.preset;
    $('lod').checked = state.lod;
    $('maps').checked = state.maps;
    $('environment').checked = state.environmentLight === true;
    $('environment').disabled = state.environmentLight === null; // no sky to light with
    $('tonemap').value = state.tonemap;
    $('exposure').value = state.exposure;
    $('exposure-value').textContent = Number(state.exposure).toFixed(2) + ' EV';
    buildParameters(state);
    buildLight(state);
  }

  function download(name, blob) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  // A scene file from disk; a bad one shows the loader's located error and keeps the last.
  function openText(name, text) {
    const result = ctx.api.open(name, text);
    if (result.error) {
      showError(result.error);
      return result;
    }
    showError('');
    ctx.changed();
    refresh(result);
    return result;
  }

  function pickAt(event) {
    const box = $('canvas').getBoundingClientRect();
    const x = Math.floor((event.clientX - box.left) * $('canvas').width / box.width);
    const y = Math.floor((event.clientY - box.top) * $('canvas').height / box.height);
    const hit = ctx.api.pick(x, y);
    $('pick').textContent = hit.error ? hit.error : hit.object === null && hit.index === null
      ? `pixel ${x}, ${y}: nothing (sky or background)`
      : `pixel ${x}, ${y}: ${hit.object || '(unnamed)'} #${hit.index}` +
        (hit.position ? ` at ${hit.position.map((v) => v.toFixed(3)).join(', ')}` : '');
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
    if (e.code === 'Tab') {
      const names = description.scenes;
      const now = names.indexOf($('scene').value);
      attempt({scene: names[(now + 1) % names.length]});
      return true;
    }
    if (e.code === 'KeyL') return attempt({flashlight: true}), true;
    if (e.code === 'KeyK') return attempt({skyAnchor: true}), true;
    if (e.code === 'KeyN') return attempt({maps: !$('maps').checked}), true;
    if (e.code === 'KeyI' && !$('environment').disabled) {
      return attempt({environmentLight: !$('environment').checked}), true;
    }
    if (e.code === 'KeyO') return ctx.api.camera(4, 0, 0), ctx.changed(), true;
    return false;
  }

  function build(first, context) {
    ctx = context;
    description = first;
    fillSelect($('scene'), first.scenes);
    fillSelect($('model'), first.models.map((m) => m.name), '(the scene’s own)');
    fillSelect($('shading'), first.shadings, '(the scene’s own)');
    fillSelect($('tonemap'), first.tonemaps);
    $('scene').addEventListener('change', () => attempt({scene: $('scene').value}));
    $('model').addEventListener('change', () => attempt({model: $('model').value || null}));
    $('shading').addEventListener('change', () => attempt({shading: $('shading').value || null}));
    $('preset').addEventListener('change', () => attempt({preset: $('preset').checked}));
    $('lod').addEventListener('change', () => attempt({lod: $('lod').checked}));
    $('maps').addEventListener('change', () => attempt({maps: $('maps').checked}));
    $('environment').addEventListener('change',
                                      () => attempt({environmentLight: $('environment').checked}));
    $('tonemap').addEventListener('change', () => attempt({tonemap: $('tonemap').value}));
    $('exposure').addEventListener('input', () => attempt({exposure: Number($('exposure').value)}));
    $('save-png').addEventListener('click', () => {
      ctx.api.frame(0); // drawn in this task, so the canvas still holds it for toBlob
      $('canvas').toBlob((blob) => download(($('scene').value || 'scene') + '.png', blob));
    });
    $('save-scene').addEventListener('click', () => {
      download(($('scene').value || 'scene') + '.json',
               new Blob([ctx.api.sceneJson()], {type: 'application/json'}));
    });
    $('open').addEventListener('change', async () => {
      const file = $('open').files[0];
      if (file) openText(file.name, await file.text());
      $('open').value = '';
    });
    $('theme').addEventListener('click', () => document.documentElement.classList.toggle('light'));
    $('info').textContent = 'WebGL2: ' + ctx.engine.renderer;
    refresh(first);
  }

  return {build, refresh, showError, openText, pickAt, key};
})();
