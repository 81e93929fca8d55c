// SPDX-License-Identifier: MIT
// make test-web, the page as a user sees it (docs/web.md): what is shown, compared by element
// screenshots with `shadelab render`, at device pixel ratios 1 and 2; time; the keyboard and
// touch; the user's own files; cheap frames while moving. Called by test-web.mjs.
import {mkdirSync, mkdtempSync, copyFileSync} from 'node:fs';
import {join, resolve} from 'node:path';
import {readPng, compareInterior, brightness, coveredShare, median} from './support.mjs';
import {movingFrames} from './moving.mjs';

const repo = resolve(new URL('../..', import.meta.url).pathname);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export async function pageTests({browser, server, nativeDir, shotDir, check, messages}) {
  async function open(query, viewport = {width: 1280, height: 800}) {
    const page = await browser.newPage();
    await page.setViewport(viewport);
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
    await page.goto(server.url + query);
    await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
    return page;
  }
  const hook = (page, fn, arg) => page.evaluate(fn, arg);
  const apply = (page, changes) => hook(page, (c) => window.shadelab.apply(c), changes);
  const state = (page) => hook(page, () => window.shadelab.describe().state);
  const pixels = (page) => hook(page, () => window.shadelab.pixels()).then((a) => Uint8Array.from(a));
  const errorText = (page) => page.$eval('#error', (e) => e.textContent);
  // What the user sees: the canvas element's own pixels on the screen, in device pixels.
  async function seen(page, name) {
    await hook(page, () => window.shadelab.drawn());
    const file = join(shotDir || process.env.TMPDIR || '/tmp', `${name}.png`);
    await (await page.$('#canvas')).screenshot({path: file});
    return readPng(file);
  }
  const shot = async (page, name) => {
    if (shotDir) await page.screenshot({path: join(shotDir, name + '.png'), fullPage: true});
  };

  // 1. Drawn 1:1: size=320x240 is a 320x240 buffer on 320x240 device pixels at ratios 1 and 2,
  // and what is shown is `shadelab render`'s picture within the bounds of the buffer's test.
  for (const ratio of [1, 2]) {
    const page = await open('?scene=four-spheres&size=320x240',
                            {width: 1280, height: 800, deviceScaleFactor: ratio});
    for (const [model, shading] of [['phong', 'phong'], ['blinn', 'gouraud'], ['cook-torrance', 'flat'], ['ward', 'phong']]) {
      await apply(page, {model, shading});
      const shown = await seen(page, `element-ratio${ratio}-${model}-${shading}`);
      const native = readPng(join(nativeDir, `${model}-${shading}.png`));
      const same = shown.width === 320 && shown.height === 240;
      const c = same ? compareInterior(native.rgba, shown.rgba, 320, 240) : {interior: 0, fraction: 0, max: 255};
      check(same && c.interior > 2000 && c.fraction >= 0.995 && c.max <= 8,
            `shown at ratio ${ratio}, ${model}/${shading}: element ${shown.width}x${shown.height}, ` +
            `${(100 * c.fraction).toFixed(2)} % of ${c.interior} interior pixels within 2/255 of shadelab render, max ${c.max}`);
    }
    const buffer = await hook(page, () => window.shadelab.buffer());
    check(buffer[0] === 320 && buffer[1] === 240, `ratio ${ratio}: size=320x240 is a ${buffer.join('x')} buffer`);
    await page.close();
    // The default layout: the buffer is the content box times the ratio.
    const laptop = await open('?scene=four-spheres', {width: 1366, height: 768, deviceScaleFactor: ratio});
    const box = await laptop.$eval('#canvas', (c) => [c.clientWidth, c.clientHeight, c.width, c.height]);
    const shown = await seen(laptop, `element-laptop-ratio${ratio}`);
    check(Math.abs(box[2] - box[0] * ratio) <= 1 && Math.abs(box[3] - box[1] * ratio) <= 1 &&
          shown.width === box[2] && shown.height === box[3],
          `ratio ${ratio}, 1366x768: a ${box[0]}x${box[1]} CSS box holds a ${box[2]}x${box[3]} buffer, shown on ${shown.width}x${shown.height} device pixels`);
    if (ratio === 2) await shot(laptop, 'laptop-ratio2');
    await laptop.close();
  }

  // A model chosen from the menu starts from its preset (the first change a student makes):
  // the preset box is ticked and the picture is the one the preset draws.
  {
    const page = await open('?scene=four-spheres&size=160x120');
    await page.select('#model', 'cook-torrance');
    await hook(page, () => window.shadelab.drawn());
    const s = await state(page);
    const ticked = await page.$eval('#preset', (e) => e.checked);
    const chosen = await pixels(page);
    await apply(page, {model: 'cook-torrance', preset: true});
    const preset = await pixels(page);
    await apply(page, {preset: false});
    const raw = await pixels(page);
    check(s.preset === true && ticked && Buffer.compare(Buffer.from(chosen), Buffer.from(preset)) === 0 &&
          Buffer.compare(Buffer.from(chosen), Buffer.from(raw)) !== 0,
          `the model menu: cook-torrance chosen with its preset (state ${s.preset}, box ${ticked}), ` +
          `the preset's picture, not the raw defaults'`);
    await page.close();
  }

  // 3. Time: the triangle turns in real time, stops when paused, and t= restores the moment.
  {
    const page = await open('?scene=triangle&size=160x120');
    const s0 = await state(page);
    const a = await pixels(page);
    await sleep(1000);
    const b = await pixels(page);
    const s1 = await state(page);
    check(s0.animated && s0.playing && Buffer.compare(Buffer.from(a), Buffer.from(b)) !== 0 && s1.time - s0.time > 0.5,
          `time: the triangle's pixels change over a second (scene time ${s0.time.toFixed(2)} -> ${s1.time.toFixed(2)} s)`);
    await page.click('#play');
    await hook(page, () => window.shadelab.drawn());
    const c = await pixels(page);
    const framesPaused = await hook(page, () => window.shadelab.frames());
    await sleep(1000);
    const d = await pixels(page);
    const framesLater = await hook(page, () => window.shadelab.frames());
    check(Buffer.compare(Buffer.from(c), Buffer.from(d)) === 0 && framesLater === framesPaused,
          `time: paused, the pixels stay and no frame is drawn in a second (${framesLater - framesPaused} frames)`);
    const search = await page.evaluate(() => location.search);
    const linked = await open(search.replace(/size=[^&]*/, 'size=160x120'));
    check(/t=\d/.test(search) && /play=0/.test(search) &&
          Buffer.compare(Buffer.from(await pixels(linked)), Buffer.from(d)) === 0,
          `time: the URL (${search}) restores the paused moment`);
    await linked.close();
    await page.close();
  }
  {
    const page = await open('?scene=four-spheres&size=320x240');
    const before = await hook(page, () => window.shadelab.frames());
    await sleep(1000);
    const after = await hook(page, () => window.shadelab.frames());
    check(after === before, `a resting page draws no frames (${after - before} in a second)`);

    // 5. Moving: a drag draws smaller frames; at rest the full picture, as shadelab render.
    const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return [r.x, r.y]; });
    await hook(page, () => window.shadelab.measureSizes());
    await page.mouse.move(box[0] + 160, box[1] + 120);
    await page.mouse.down();
    for (let i = 1; i <= 10; ++i) await page.mouse.move(box[0] + 160 + 4 * i, box[1] + 120);
    for (let i = 9; i >= 0; --i) await page.mouse.move(box[0] + 160 + 4 * i, box[1] + 120);
    await page.mouse.up();
    await hook(page, () => window.shadelab.drawn());
    const sizes = await hook(page, () => window.shadelab.measureSizes());
    const smaller = sizes.filter(([w, h]) => w < 320 && h < 240).length;
    const last = sizes[sizes.length - 1] || [0, 0];
    check(smaller > 0 && last[0] === 320 && last[1] === 240,
          `moving: ${smaller} of ${sizes.length} frames of a drag drawn smaller (${sizes.slice(0, 4).map((s) => s.join('x')).join(', ')}…), the last at rest ${last.join('x')}`);
    await apply(page, {model: 'phong', shading: 'phong'});
    await page.mouse.move(box[0] + 100, box[1] + 100);
    await page.mouse.down();
    for (let i = 1; i <= 8; ++i) await page.mouse.move(box[0] + 100 + 5 * i, box[1] + 100);
    for (let i = 7; i >= 0; --i) await page.mouse.move(box[0] + 100 + 5 * i, box[1] + 100);
    await page.mouse.up();
    const rest = await seen(page, 'rest-after-drag');
    const c = compareInterior(readPng(join(nativeDir, 'phong-phong.png')).rgba, rest.rgba, 320, 240);
    check(c.interior > 2000 && c.fraction >= 0.995 && c.max <= 8,
          `at rest after a drag there and back: ${(100 * c.fraction).toFixed(2)} % of ${c.interior} interior pixels within 2/255 of shadelab render, max ${c.max}`);

    // 7. Keyboard: Tab and Shift+Tab leave the canvas, Esc too, ] switches the scene, the
    // focus ring shows, the hint says so.
    await page.bringToFront(); // Tab moves focus only in the page that has the window's
    await page.focus('#canvas');
    const ring = await page.$eval('#canvas', (e) => [getComputedStyle(e).outlineStyle, parseFloat(getComputedStyle(e).outlineWidth)]);
    await page.keyboard.press('Tab');
    const afterTab = await page.evaluate(() => document.activeElement.id || document.activeElement.tagName);
    await page.focus('#canvas');
    await page.keyboard.down('Shift');
    await page.keyboard.press('Tab');
    await page.keyboard.up('Shift');
    const afterShiftTab = await page.evaluate(() => document.activeElement.id || document.activeElement.tagName);
    await page.focus('#canvas');
    await page.keyboard.press('Escape');
    const afterEsc = await page.evaluate(() => document.activeElement.id);
    check(afterTab !== 'canvas' && afterShiftTab !== 'canvas' && afterEsc === 'scene' && (await state(page)).scene === 'four-spheres',
          `keyboard: Tab leaves the canvas for ${afterTab}, Shift+Tab for ${afterShiftTab}, Esc for ${afterEsc}; the scene stays`);
    check(ring[0] !== 'none' && ring[1] >= 2, `keyboard: the focused canvas has a ${ring[1]} px ${ring[0]} focus ring`);
    await page.focus('#canvas');
    await page.keyboard.press('BracketRight');
    await hook(page, () => window.shadelab.drawn());
    const hint = await page.$eval('#hint', (e) => e.textContent);
    const next = (await state(page)).scene;
    check(next !== 'four-spheres' && /\[ \]/.test(hint) && /Tab/.test(hint) && !/Tab: next/.test(hint),
          `keyboard: ] switches to ${next}; the hint names [ ] and Tab leaving`);
    await page.close();
  }

  // Touch: a pinch apart zooms in; the hint then speaks of fingers.
  {
    const page = await open('?scene=four-spheres&size=320x240', {width: 1280, height: 800, hasTouch: true});
    const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return [r.x + 160, r.y + 120]; });
    const before = coveredShare(await pixels(page));
    const client = await page.createCDPSession();
    const points = (d) => [{x: box[0] - d, y: box[1], id: 0}, {x: box[0] + d, y: box[1], id: 1}];
    await client.send('Input.dispatchTouchEvent', {type: 'touchStart', touchPoints: points(20)});
    for (let d = 30; d <= 100; d += 10) await client.send('Input.dispatchTouchEvent', {type: 'touchMove', touchPoints: points(d)});
    await client.send('Input.dispatchTouchEvent', {type: 'touchEnd', touchPoints: []});
    await hook(page, () => window.shadelab.drawn());
    const after = coveredShare(await pixels(page));
    const hint = await page.$eval('#hint', (e) => e.textContent);
    check(after > before * 1.2, `touch: a pinch apart zooms in (spheres cover ${(100 * before).toFixed(1)} % -> ${(100 * after).toFixed(1)} %)`);
    check(/pinch/.test(hint) && !/WASD|W A S D/.test(hint), `touch: the hint follows the device ("${hint}")`);
    await page.close();
  }

  // The panel fits a 1366x768 screen (a browser's window on it: 1366x657) without scrolling
  // its main controls; and the phone layout, to look at.
  {
    const page = await open('?scene=forest', {width: 1366, height: 657});
    const main = ['#scene', '#play', '#open', '#model', '#shading', '#parameters label', '#light-x', '#exposure', '#tonemap'];
    const below = await page.evaluate((ids) => ids.filter((id) => {
      const e = document.querySelector(id);
      return !e || e.closest('label, div, fieldset').getBoundingClientRect().bottom > innerHeight;
    }), main);
    check(below.length === 0, `1366x657: the main controls are all in view${below.length ? '; not: ' + below.join(', ') : ''}`);
    await shot(page, 'laptop-1366');
    await page.close();
    const phone = await open('?scene=four-spheres', {width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true});
    const buffer = await hook(phone, () => window.shadelab.buffer());
    const css = await phone.$eval('#canvas', (c) => [c.clientWidth, c.clientHeight]);
    check(Math.abs(buffer[0] - 3 * css[0]) <= 1, `phone (ratio 3): a ${css.join('x')} canvas has a ${buffer.join('x')} buffer`);
    await shot(phone, 'phone');
    await phone.close();
  }

  await fileTests({open, apply, pixels, state, errorText, check, shot});

  // Frames that keep up: the median moving frame at the default laptop layout.
  for (const scene of ['four-spheres', 'forest', 'materials']) {
    const page = await open(`?scene=${scene}`, {width: 1366, height: 768});
    await movingFrames(page, 1000); // the first moving frames build the coarser meshes
    await page.evaluate(() => window.shadelab.drawn());
    const m = await movingFrames(page, 2500);
    console.log(`moving ${scene} at 1366x768: median ${median(m.intervals).toFixed(1)} ms between frames over ${m.intervals.length}, ` +
                `drawn at ${m.sizes.length ? m.sizes[Math.floor(m.sizes.length / 2)].join('x') : '?'} of ${m.buffer.join('x')}`);
    await page.close();
  }
}

// 4. The user's files, through the page's own file inputs.
async function fileTests({open, pixels, state, errorText, check, shot, apply}) {
  const scenes = join(repo, 'scenes');
  const textures = ['bricks', 'earth', 'ground', 'plant', 'sky-nx', 'sky-ny', 'sky-nz', 'sky-px', 'sky-py', 'sky-pz', 'wood']
    .map((t) => join(scenes, 'textures', t + '.png'));
  const page = await open('?scene=textures&size=320x240&play=0');
  const builtin = await pixels(page);
  const upload = async (id, paths) => {
    const was = (await state(page)).scene;
    const input = await page.$(id);
    await input.uploadFile(...paths);
    await page.waitForFunction((w) => window.shadelab.describe().state.scene !== w ||
                                      document.getElementById('error').textContent !== '', {timeout: 15000}, was)
      .catch(() => {});
    await apply(page, {playing: false, time: 0});
  };
  await upload('#open', [join(scenes, 'textures.json'), ...textures]);
  const own = await pixels(page);
  const listed = await page.$eval('#scene', (s) => s.selectedOptions[0].textContent);
  const search = await page.evaluate(() => location.search);
  check((await errorText(page)) === '' && Buffer.compare(Buffer.from(own), Buffer.from(builtin)) === 0,
        `files: scenes/textures.json with its ${textures.length} images draws the built-in's picture${await errorText(page)}`);
  check(/textures\.json/.test(listed) && /file=textures\.json/.test(search),
        `files: the scene list ("${listed}") and the URL (${search}) follow the file`);
  await shot(page, 'opened-textures');
  await upload('#open', [join(scenes, 'textures.json')]);
  const note = await page.$eval('#note', (e) => e.textContent);
  check((await errorText(page)) === '' && /built-in/.test(note) &&
        Buffer.compare(Buffer.from(await pixels(page)), Buffer.from(builtin)) === 0,
        `files: textures.json alone falls back to the built-in images with a note ("${note.split('\n')[0]}")`);
  const models = join(scenes, 'models');
  await upload('#open', ['crate.obj', 'crate.mtl', 'crate.png'].map((f) => join(models, f)));
  const crate = await pixels(page);
  check((await errorText(page)) === '' && coveredShare(crate) > 0.05 && (await state(page)).scene.endsWith('crate.obj'),
        `files: an OBJ with its .mtl and image draws (${(100 * coveredShare(crate)).toFixed(1)} % covered)${await errorText(page)}`);
  await shot(page, 'opened-crate');
  await upload('#open', [join(models, 'gem.glb')]);
  const gem = await pixels(page);
  check((await errorText(page)) === '' && coveredShare(gem) > 0.05,
        `files: a .glb alone is framed and lit (${(100 * coveredShare(gem)).toFixed(1)} % covered)${await errorText(page)}`);
  await shot(page, 'opened-gem');
  // A folder: models.json with the models/ folder it names.
  const folder = mkdtempSync(join(process.env.TMPDIR || '/tmp', 'lab-'));
  mkdirSync(join(folder, 'models'));
  copyFileSync(join(scenes, 'models.json'), join(folder, 'models.json'));
  for (const f of ['crate.obj', 'crate.mtl', 'crate.png', 'vase.obj', 'gem.glb']) copyFileSync(join(models, f), join(folder, 'models', f));
  await upload('#open-folder', [folder]);
  const opened = await pixels(page);
  await apply(page, {scene: 'models'});
  const models2 = await pixels(page);
  check((await errorText(page)) === '' && Buffer.compare(Buffer.from(opened), Buffer.from(models2)) === 0,
        `files: a folder (models.json and models/) draws the built-in models scene's picture`);
  await page.close();
}
