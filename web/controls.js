// SPDX-License-Identifier: MIT
// The desktop viewer's controls on the page (docs/web.md, "The viewer's controls"): which
// object a click selected and whose material the panel edits (it alone, or the named material
// it wears for every object that wears it), every light, the ambient light,
// the sky's light and its intensity, the shadow maps, and undo and redo. Each asks the engine
// through app.js's apply() for the edit the viewer makes (src/web/EditJson.cpp).
'use strict';

const controls = (() => {
  const $ = (id) => document.getElementById(id);
  let ctx = null;
  let chosenLight = 0;

  const row = (text, ...inputs) => {
    const label = document.createElement('label');
    label.append(text, ...inputs);
    return label;
  };
  // A slider that asks `send(value)` as it moves and ends its edit (one undo entry) when let go.
  function slider(min, max, value, send, log = false) {
    const p = {min, max, log};
    const input = page.rangeInput(p, value, send);
    input.addEventListener('change', () => page.attempt({closeEdit: true}));
    return input;
  }
  // Three sliders for a vector; `send` gets all three.
  function triple(text, min, max, value, send, log = false) {
    const v = value.slice();
    const span = document.createElement('span');
    span.className = 'channels';
    v.forEach((x, i) => {
      const input = slider(min, max, x, (y) => {
        v[i] = y;
        send(v);
      }, log);
      input.setAttribute('aria-label', `${text} ${'xyz'[i]}`);
      span.append(input);
    });
    return row(text, span);
  }
  function select(options, value, send) {
    const s = document.createElement('select');
    options.forEach(([v, text]) => s.append(new Option(text, v)));
    s.value = String(value);
    s.addEventListener('change', () => send(s.value));
    return s;
  }

  // The material fieldset's legend says what the rows edit: every object, one object and the
  // material it wears, or that named material for every object that wears it (the scope
  // chooser, shown where the object wears a named material).
  function showSelection(edit) {
    const s = edit.selected;
    const legend = $('material-legend');
    const named = s && s.users > 0;
    legend.textContent = !s ? 'material: every object'
      : `material of ${s.name || '(unnamed)'} #${s.index}: ` + (s.own || !s.material ? 'its own' : `"${s.material}"`);
    legend.title = !s ? 'the rows edit every object (click an object to edit it alone)'
      : named && s.scope === 'material' ? `the rows edit "${s.material}" for the ${s.users} objects that wear it`
        : 'the rows edit this object alone: an edit makes the material its own';
    $('deselect').hidden = !s;
    $('edit-scope-row').hidden = !named;
    if (named) {
      const scope = $('edit-scope');
      scope.replaceChildren(new Option('this object alone', 'object'),
                            new Option(`all ${s.users}: "${s.material}"`, 'material'));
      scope.value = s.scope;
      scope.title = `this object alone, or "${s.material}" on all ${s.users} objects that wear it`;
    }
  }

  function buildLights(state) {
    const edit = state.edit;
    const box = $('lights');
    box.replaceChildren();
    const lights = edit.lights;
    if (lights.length) {
      chosenLight = Math.min(chosenLight, lights.length - 1);
      const i = chosenLight;
      const l = lights[i];
      const send = (changes) => page.attempt({lightEdit: {index: i, ...changes}});
      const chooser = select(lights.map((x, k) => [k, `light ${k} (${x.type})`]), i, (v) => {
        chosenLight = Number(v);
        buildLights(ctx.api.describe().state);
      });
      chooser.id = 'light-chooser';
      box.append(row('light', chooser));
      if (l.type !== 'flashlight') {
        const type = select([['point', 'point'], ['directional', 'directional'], ['spot', 'spot']], l.type,
                            (v) => send({type: v}));
        type.id = 'light-type';
        box.append(row('type', type));
      }
      box.append(triple('colour Li', 0, 4, l.color, (v) => send({color: v}), true));
      if (l.type === 'point' || l.type === 'spot') box.append(triple('position', -10, 10, l.position, (v) => send({position: v})));
      if (l.type === 'directional' || l.type === 'spot') box.append(triple('direction', -1, 1, l.direction, (v) => send({direction: v})));
      if (l.type === 'spot' || l.type === 'flashlight') {
        box.append(row('cone inner°', slider(0, 89, l.inner, (v) => send({inner: Math.min(v, l.outer)}))));
        box.append(row('cone outer°', slider(0, 89, l.outer, (v) => send({outer: Math.max(v, l.inner)}))));
      }
      if (l.type !== 'directional') box.append(triple('attenuation', 0, 2, l.attenuation, (v) => send({attenuation: v}), true));
      const casts = document.createElement('input');
      casts.type = 'checkbox';
      casts.id = 'light-shadows';
      casts.checked = l.castsShadows;
      casts.addEventListener('change', () => send({castsShadows: casts.checked}));
      const label = row('', casts, ' casts shadows');
      label.className = 'check';
      box.append(label);
    }
    box.append(triple('ambient Ia', 0, 1, edit.ambient, (v) => page.attempt({ambient: v})));
    if (edit.environmentIntensity !== null || state.environmentLight !== null) {
      const intensity = edit.environmentIntensity === null ? 1 : edit.environmentIntensity;
      const input = slider(0, 16, intensity, (v) => page.attempt({environmentIntensity: v}), true);
      input.id = 'sky-intensity';
      box.append(row('sky intensity', input));
    }
    const m = edit.shadowMaps;
    const size = select([256, 512, 1024, 2048, 4096, 8192].map((s) => [s, String(s)]), m.size,
                        (v) => page.attempt({shadowMaps: {size: Number(v)}}));
    size.id = 'shadow-size';
    const filter = select([['hard', 'hard'], ['pcf', 'pcf']], m.filter, (v) => page.attempt({shadowMaps: {filter: v}}));
    filter.id = 'shadow-filter';
    const radius = slider(0, 8, m.radius, (v) => page.attempt({shadowMaps: {radius: v}}));
    radius.id = 'shadow-radius';
    box.append(row('shadow map size', size), row('shadow filter', filter), row('filter radius', radius));
  }

  function refresh(state) {
    showSelection(state.edit);
    buildLights(state);
    $('undo').disabled = state.edit.undo === 0;
    $('redo').disabled = state.edit.redo === 0;
    $('undo').title = `undo (Ctrl+Z): ${state.edit.undo} to undo`;
    $('redo').title = `redo (Ctrl+Shift+Z, Ctrl+Y): ${state.edit.redo} to redo`;
  }

  // Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y, as in the viewer; a text field keeps its own undo.
  function key(e) {
    if (!(e.ctrlKey || e.metaKey) || /^(INPUT|TEXTAREA)$/.test(e.target.tagName) && e.target.type !== 'range' && e.target.type !== 'checkbox') return false;
    const undo = e.code === 'KeyZ' && !e.shiftKey;
    const redo = (e.code === 'KeyZ' && e.shiftKey) || e.code === 'KeyY';
    if (!undo && !redo) return false;
    e.preventDefault();
    page.attempt(undo ? {undo: true} : {redo: true});
    return true;
  }

  function install(context) {
    ctx = context;
    $('undo').addEventListener('click', () => page.attempt({undo: true}));
    $('redo').addEventListener('click', () => page.attempt({redo: true}));
    $('deselect').addEventListener('click', () => page.attempt({select: null}));
    $('edit-scope').addEventListener('change', () => page.attempt({scope: $('edit-scope').value}));
    window.addEventListener('keydown', key);
  }

  return {install, refresh};
})();
