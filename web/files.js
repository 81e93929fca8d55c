// SPDX-License-Identifier: MIT
// The user's own files (docs/web.md, The user's files): several at once, a folder, or dropped
// on the page. They are written into the engine's memory file system under a folder of their
// own, keeping the folder's layout, and the scene (or model) among them is opened from there,
// so relative paths resolve among the files given and nowhere else.
'use strict';

const files = (() => {
  let ctx = null;
  let opened = 0;
  const $ = (id) => document.getElementById(id);
  const modelFile = /\.(obj|gltf|glb)$/i;
  const namedFile = /\.(png|jpe?g|obj|mtl|gltf|glb|bin)$/i;

  const parentOf = (path) => path.slice(0, path.lastIndexOf('/'));
  const baseName = (path) => path.slice(path.lastIndexOf('/') + 1);

  // "a/./b/../c" -> "a/c"; null when ".." climbs above the start.
  function normalise(path) {
    const parts = [];
    for (const part of path.split('/')) {
      if (part === '' || part === '.') continue;
      if (part === '..') {
        if (!parts.length) return null;
        parts.pop();
      } else {
        parts.push(part);
      }
    }
    return parts.join('/');
  }

  // The file to open: a scene file, else a model, the one nearest the top of the folder.
  function chooseMain(paths) {
    const depth = (p) => p.split('/').length;
    const byDepth = (a, b) => depth(a) - depth(b) || a.localeCompare(b);
    const scenes = paths.filter((p) => /\.json$/i.test(p) && !/\.scene\.json$/i.test(p)).sort(byDepth);
    const models = paths.filter((p) => modelFile.test(p)).sort(byDepth);
    return scenes[0] || models[0] || null;
  }

  // Every string of a scene file that names a file ("textures/bricks.png", a mesh's "file").
  function namedPaths(value, out = []) {
    if (typeof value === 'string') {
      if (namedFile.test(value) && !value.startsWith('builtin:') && !value.startsWith('/')) out.push(value);
    } else if (value && typeof value === 'object') {
      Object.values(value).forEach((v) => namedPaths(v, out));
    }
    return out;
  }

  const exists = (path) => {
    try {
      return Module.FS.analyzePath(path).exists;
    } catch (error) {
      return false;
    }
  };
  function write(path, bytes) {
    Module.FS.mkdirTree(parentOf(path));
    Module.FS.writeFile(path, bytes);
  }

  // A path the scene names that is not where it says: the one file given with its name (files
  // chosen one by one arrive without their folders), else the built-in file of that path.
  // Returns the notes to show.
  function supply(root, scenePath, given, text) {
    let scene;
    try {
      scene = JSON.parse(text);
    } catch (error) {
      return []; // the loader names the line
    }
    const notes = [], builtins = [];
    for (const named of new Set(namedPaths(scene))) {
      const relative = normalise(parentOf(scenePath).slice(root.length + 1) + '/' + named);
      if (relative === null) continue; // outside the files given: the loader refuses it
      const target = `${root}/${relative}`;
      if (exists(target)) continue;
      const same = given.filter((g) => baseName(g.path) === baseName(named));
      if (same.length === 1) {
        write(target, same[0].bytes);
      } else if (Module.FS.mkdirTree(parentOf(target)), ctx.api.builtinCopy(normalise(named), target)) {
        builtins.push(normalise(named));
      }
    }
    if (builtins.length) {
      notes.push(`not among the files opened, so the page's built-in files are drawn: ${builtins.join(', ')}`);
    }
    return notes;
  }

  // The large built-in images (app.js's fetchBuiltins) a scene file names and the files given
  // do not hold, fetched before the fallback below copies them.
  function lazyNamed(text, given) {
    try {
      const names = new Set(given.map((g) => baseName(g.path)));
      return [...new Set(namedPaths(JSON.parse(text)).map(normalise))]
        .filter((n) => n && ctx.engine.lazy.includes(n) && !names.has(baseName(n)));
    } catch (error) {
      return []; // the loader names the line
    }
  }

  // entries: [{path, bytes}], paths relative to the folder (or just names).
  async function openEntries(entries) {
    const paths = entries.map((e) => e.path);
    const main = chooseMain(paths);
    if (!main) {
      page.showError(`none of ${paths.join(', ')} is a scene (.json) or a model (.obj, .gltf, .glb); ` +
                     'open a scene file with the files it names, or a model');
      return {error: 'nothing to open'};
    }
    if (/\.json$/i.test(main)) {
      try {
        await ctx.fetchBuiltins(lazyNamed(new TextDecoder().decode(entries[paths.indexOf(main)].bytes), entries));
      } catch (error) {
        page.showError(error.message);
        return {error: error.message};
      }
    }
    const root = `/files/${++opened}`;
    entries.forEach((e) => write(`${root}/${e.path}`, e.bytes));
    const mainPath = `${root}/${main}`;
    const notes = /\.json$/i.test(main)
      ? supply(root, mainPath, entries, new TextDecoder().decode(entries[paths.indexOf(main)].bytes)) : [];
    const others = paths.filter((p) => p !== main && (/\.json$/i.test(p) || modelFile.test(p)) &&
                                       parentOf(p) === parentOf(main) && !/\.scene\.json$/i.test(p));
    if (others.length && /\.json$/i.test(main)) {
      notes.push(`opened ${main}, the first of ${others.length + 1} scene and model files here; ` +
                 'open one alone (with the files it names) for another');
    }
    // A "builtin:" path to a large image waits for it as a built-in scene does.
    let result;
    try {
      result = await ctx.withFetching(() => {
        const r = ctx.api.openPath(mainPath);
        if (r.needs) throw Object.assign(new Error(r.error), {needs: r.needs});
        return r;
      });
    } catch (error) {
      result = {error: error.message};
    }
    if (result.error) {
      page.showError(result.error.split(root + '/').join(''));
      return result;
    }
    page.showError('');
    ctx.engine.file = baseName(main);
    ctx.adopted(result);
    page.refresh(result);
    page.showNote(notes.join('\n'));
    return result;
  }

  async function openFileList(list) {
    const entries = [];
    for (const file of list) {
      entries.push({path: file.relativePath || file.webkitRelativePath || file.name,
                    bytes: new Uint8Array(await file.arrayBuffer())});
    }
    return entries.length ? openEntries(entries) : null;
  }

  // A dropped folder: its files, each with its path inside it.
  async function readEntry(entry, prefix, out) {
    if (entry.isFile) {
      const file = await new Promise((resolve, reject) => entry.file(resolve, reject));
      file.relativePath = prefix + entry.name;
      out.push(file);
    } else if (entry.isDirectory) {
      const reader = entry.createReader();
      for (;;) {
        const batch = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
        if (!batch.length) break;
        for (const child of batch) await readEntry(child, `${prefix}${entry.name}/`, out);
      }
    }
  }

  async function dropped(event) {
    event.preventDefault();
    document.body.classList.remove('dropping');
    const items = [...(event.dataTransfer.items || [])];
    const entryOf = (item) => item.webkitGetAsEntry && item.webkitGetAsEntry();
    if (items.length && items.every(entryOf)) {
      const list = [];
      for (const entry of items.map(entryOf)) await readEntry(entry, '', list);
      return openFileList(list);
    }
    return openFileList([...event.dataTransfer.files]);
  }

  function install(context) {
    ctx = context;
    for (const id of ['open', 'open-folder']) {
      $(id).addEventListener('change', async () => {
        await openFileList([...$(id).files]);
        $(id).value = '';
      });
    }
    document.addEventListener('dragover', (e) => {
      e.preventDefault();
      document.body.classList.add('dropping');
    });
    document.addEventListener('dragleave', () => document.body.classList.remove('dropping'));
    document.addEventListener('drop', dropped);
  }

  return {install, openEntries};
})();
