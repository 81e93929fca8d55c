// SPDX-License-Identifier: MIT
// The model editor (docs/web.md, "The model editor"): a .brdf source with line numbers,
// compiled as you type onto every object of the scene, its errors by line (a click moves the
// cursor there), its parameters as controls built from its declarations, open and download,
// a starter per model, and "Check against MODEL", `shadelab grade` run in the page. The
// engine's side is src/web/ModelEditor.cpp.
'use strict';

const editor = (() => {
  const el = (id) => document.getElementById(id);
  const source = el('editor-source');
  const gutter = el('editor-lines');
  const debounceMs = 300;
  let context = null;
  let timer = null;
  let fileName = 'my-model.brdf';
  let errors = [];
  let parameters = [];
  let compiled = false; // a file compiled and draws
  let lastReport = null;

  const call = (name, ret, args, values) => Module.ccall(name, ret, args, values);
  const engine = {
    compile: (name, text) => JSON.parse(call('shadelab_model_compile', 'string', ['string', 'string'], [name, text])),
    set: (values) => JSON.parse(call('shadelab_model_set', 'string', ['string'], [JSON.stringify(values)])),
    clear: () => call('shadelab_model_clear', null, [], []),
    starter: (model) => call('shadelab_model_starter', 'string', ['string'], [model]),
    check: (model, probes) => JSON.parse(call('shadelab_model_check', 'string', ['string', 'string'], [model, probes])),
  };

  function numberLines() {
    const count = source.value.split('\n').length;
    let text = '';
    for (let i = 1; i <= count; ++i) text += (i > 1 ? '\n' : '') + i;
    gutter.textContent = text;
    gutter.scrollTop = source.scrollTop;
  }

  // The cursor at the start of `line` (1-based), the line selected and scrolled into view.
  function moveToLine(line) {
    const lines = source.value.split('\n');
    const n = Math.max(1, Math.min(line, lines.length));
    let start = 0;
    for (let i = 0; i < n - 1; ++i) start += lines[i].length + 1;
    source.focus();
    source.setSelectionRange(start, start + lines[n - 1].length);
    const lineHeight = parseFloat(getComputedStyle(source).lineHeight) || 19;
    source.scrollTop = Math.max(0, (n - 3) * lineHeight);
    gutter.scrollTop = source.scrollTop;
  }

  function cursorLine() {
    return source.value.slice(0, source.selectionStart).split('\n').length;
  }

  function showErrors(list) {
    errors = list;
    const ul = el('editor-errors');
    ul.replaceChildren();
    for (const e of list) {
      const li = document.createElement('li');
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = e.message;
      button.title = e.line > 0 ? `line ${e.line}: move the cursor there` : '';
      button.dataset.line = String(e.line);
      if (e.line > 0) button.addEventListener('click', () => moveToLine(e.line));
      li.appendChild(button);
      ul.appendChild(li);
    }
  }

  const hex = (v) => '#' + v.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)
    .toString(16).padStart(2, '0')).join('');
  const fromHex = (text) => [1, 3, 5].map((i) => parseInt(text.slice(i, i + 2), 16) / 255);

  function setValue(name, value) {
    const result = engine.set({[name]: value});
    if (result.error) {
      el('editor-status').textContent = result.error;
      return;
    }
    parameters = result.parameters;
    context.changed();
  }

  // One control per declared parameter: a float a slider over its range, a bool a checkbox,
  // a color a colour picker.
  function buildControls(list) {
    parameters = list;
    const box = el('editor-parameters');
    box.replaceChildren();
    for (const p of list) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      const output = document.createElement('output');
      label.append(p.name, input, output);
      input.dataset.parameter = p.name;
      if (p.type === 'float') {
        input.type = 'range';
        input.min = p.min;
        input.max = p.max;
        input.step = (p.max - p.min) / 1000 || 0.001;
        input.value = p.value;
        output.textContent = Number(p.value).toFixed(3);
        input.addEventListener('input', () => {
          output.textContent = Number(input.value).toFixed(3);
          context.moving();
          setValue(p.name, Number(input.value));
        });
      } else if (p.type === 'bool') {
        label.className = 'check';
        input.type = 'checkbox';
        input.checked = p.value !== 0;
        label.replaceChildren(input, p.name);
        input.addEventListener('change', () => setValue(p.name, input.checked ? 1 : 0));
      } else {
        input.type = 'color';
        input.value = hex(p.value);
        output.textContent = p.value.map((c) => c.toFixed(2)).join(' ');
        input.addEventListener('input', () => {
          const rgb = fromHex(input.value);
          output.textContent = rgb.map((c) => c.toFixed(2)).join(' ');
          setValue(p.name, rgb);
        });
      }
      box.appendChild(label);
    }
  }

  // Compiles the source now; a broken one keeps the last good program and picture.
  function compileNow() {
    clearTimeout(timer);
    timer = null;
    const result = engine.compile(fileName, source.value);
    if (result.errors) {
      showErrors(result.errors);
      el('editor-status').textContent = compiled
        ? `${fileName} does not compile: the picture is the last good one`
        : `${fileName} does not compile yet`;
    } else {
      compiled = true;
      showErrors([]);
      buildControls(result.parameters);
      el('editor-status').textContent = `${fileName} draws every object (${result.parameters.length} parameters)`;
    }
    context.changed();
    return result;
  }

  function setSource(name, text) {
    fileName = name || fileName;
    source.value = text;
    numberLines();
    return compileNow();
  }

  function download() {
    const url = URL.createObjectURL(new Blob([source.value], {type: 'text/plain'}));
    const a = document.createElement('a');
    a.href = url;
    a.download = fileName;
    a.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  function picture(path, caption) {
    const figure = document.createElement('figure');
    const img = document.createElement('img');
    // The engine writes its PNGs as a file of its own, without read permission in the page's
    // memory file system (which checks them).
    Module.FS.chmod(path, 0o644);
    img.src = URL.createObjectURL(new Blob([Module.FS.readFile(path)], {type: 'image/png'}));
    img.alt = caption;
    const text = document.createElement('figcaption');
    text.textContent = caption;
    figure.append(img, text);
    return figure;
  }

  // `shadelab grade` in the page, on the last file that compiled: a line per case, the verdict,
  // and the first failing case's picture, the reference's and their difference (8x).
  function check(model, probes = '') {
    const report = engine.check(model, probes);
    lastReport = report;
    const pre = el('editor-report');
    const pictures = el('editor-pictures');
    pictures.replaceChildren();
    if (report.error) {
      pre.textContent = report.error;
      return report;
    }
    pre.replaceChildren();
    for (const line of report.caseLines) pre.append(line + '\n');
    const verdict = document.createElement('strong');
    verdict.textContent = report.verdictLine;
    if (report.verdict !== 'PASS') verdict.className = 'fail';
    pre.appendChild(verdict);
    const first = report.pictures[0];
    if (first) {
      pictures.append(picture(first.candidate, `${first.case}: ${fileName}`),
                      picture(first.reference, `${first.case}: ${model}, the reference`),
                      picture(first.difference, 'difference, 8x'));
    }
    context.changed();
    return report;
  }

  function install(ctx) {
    context = ctx;
    const models = ctx.api.describe().models.map((m) => m.name);
    for (const name of models) {
      el('editor-starter').add(new Option(name, name));
      el('editor-against').add(new Option(name, name));
    }
    el('editor-against').value = 'phong';
    source.addEventListener('input', () => {
      numberLines();
      clearTimeout(timer);
      timer = setTimeout(compileNow, debounceMs);
    });
    source.addEventListener('scroll', () => { gutter.scrollTop = source.scrollTop; });
    el('editor-open').addEventListener('change', async (event) => {
      const file = event.target.files[0];
      if (file) setSource(file.name, await file.text());
      event.target.value = '';
    });
    el('editor-download').addEventListener('click', download);
    el('editor-starter').addEventListener('change', (event) => {
      const model = event.target.value;
      if (!model) return;
      setSource(`${model}-exercise.brdf`, engine.starter(model));
      el('editor-against').value = model;
      event.target.value = '';
    });
    el('editor-off').addEventListener('click', () => {
      engine.clear();
      compiled = false;
      el('editor-parameters').replaceChildren();
      el('editor-status').textContent = 'the scene draws with its own models';
      context.changed();
    });
    el('editor-check').addEventListener('click', () => {
      el('editor-report').textContent = `checking ${fileName} against ${el('editor-against').value}…`;
      // A frame for the message first: the check holds the page for a few seconds.
      setTimeout(() => check(el('editor-against').value), 30);
    });
    // A shader that never finishes (an endless loop in the file) is stopped by the browser,
    // which then takes the WebGL context away: nothing on the page can draw after that.
    document.getElementById('canvas').addEventListener('webglcontextlost', () => {
      el('editor-status').textContent = 'the browser stopped the GPU (a model that never finishes?): ' +
        'download your .brdf, then reload the page';
    });
    // A starter to begin with, so the editor is never empty (it draws nothing yet: compiled
    // only once the user asks for it).
    source.value = engine.starter('phong');
    fileName = 'phong-exercise.brdf';
    numberLines();
    el('editor-status').textContent = 'edit, open a .brdf or pick a starter: it compiles as you type';
  }

  // For the tests (tests/web/editor.mjs).
  const hooks = {
    setSource, compileNow, check, moveToLine, cursorLine,
    type: (text) => { source.value = text; source.dispatchEvent(new Event('input')); },
    pending: () => timer !== null,
    errors: () => errors,
    parameters: () => parameters,
    report: () => lastReport,
    set: setValue,
    source: () => source.value,
    fileName: () => fileName,
  };

  return {install, hooks};
})();
