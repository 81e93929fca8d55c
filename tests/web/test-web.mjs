// SPDX-License-Identifier: MIT
// make test-web: the page of build-web/ in Debian's headless chromium (puppeteer-core, the
// system browser), against native renders that scripts/test-web.sh made with build/shadelab.
//   node tests/web/test-web.mjs WEB_DIR NATIVE_DIR [SCREENSHOT_DIR]
// NATIVE_DIR holds MODEL-SHADING.png (four-spheres, 320x240), forest-flat.png, forest-phong.png,
// lights-flat.png and lights-phong.png (320x240), term-ambient.png, term-diffuse.png and
// term-specular.png (four-spheres --term, the last with --model ward; 320x240) and pick.jsonl.
import {mkdirSync, readFileSync, writeFileSync} from 'node:fs';
import {resolve, join} from 'node:path';
import puppeteer from 'puppeteer-core';
import {pageTests} from './page-tests.mjs';
import {editorTests} from './editor.mjs';
import {lazyTests} from './lazy-tests.mjs';
import {controlsTests} from './controls-tests.mjs';
import {serve, readPng, compareInterior, brightness, distinctColours, coveredShare, median} from './support.mjs';

const [webDir, nativeDir, shotDir = ''] = process.argv.slice(2).map((p) => p && resolve(p));
const W = 320, H = 240;
let failures = 0, passes = 0;
function check(ok, what) {
  ok ? ++passes : ++failures;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// The flags that give WebGL2 through ANGLE on SwiftShader, and a browser that talks to no one.
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  userDataDir: join(process.env.TMPDIR || '/tmp', `shadelab-chromium-${process.pid}`),
  args: ['--headless=new', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader',
         '--enable-unsafe-swiftshader', '--disable-background-networking', '--force-color-profile=srgb',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});
const server = await serve(webDir);
const messages = [];

async function open(query) {
  const page = await browser.newPage();
  await page.setViewport({width: 1280, height: 800});
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  const started = Date.now();
  await page.goto(server.url + query);
  await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
  return {page, firstFrameMs: Date.now() - started};
}
// Any text in the page's #error fails the test that reads the picture: a program that does
// not link says so there and nowhere else. `errorExpected`: the one test that wants an error.
const pixels = async (page, errorExpected = false) => {
  const shown = errorExpected ? '' : await page.$eval('#error', (e) => e.textContent.trim());
  if (shown) check(false, `the page shows an error: "${shown}"`);
  return page.evaluate(() => window.shadelab.pixels()).then((a) => Uint8Array.from(a));
};
const apply = (page, changes) => page.evaluate((c) => window.shadelab.apply(c), changes);
async function shot(page, name) {
  if (shotDir) await page.screenshot({path: join(shotDir, name + '.png'), fullPage: true});
}

// Flat shading with shadows on the page (no geometry stage: faced meshes, docs/web.md) against
// `shadelab render SCENE --shading flat` (scripts/test-web.sh).
// The page's shadow maps come from SwiftShader, the native ones from llvmpipe, and they differ
// at soft shadow edges and at cut-out leaves by more than 8/255 in a few dozen pixels, in every
// shading mode (docs/web.md, "Flat shading with shadows"). So the flat picture, which the page
// draws without a geometry stage, is held to the share bound of every comparison and to no
// larger a difference than the same scene drawn in Phong shading on the page: the path of its
// own adds no error.
async function flatScenesAgainstNative() {
  const against = async (scene, shading) => {
    const {page} = await open(`?scene=${scene}&shading=${shading}&size=${W}x${H}`);
    const c = compareInterior(readPng(join(nativeDir, `${scene}-${shading}.png`)).rgba, await pixels(page), W, H);
    if (shading === 'flat') await shot(page, `${scene}-flat`);
    await page.close();
    return c;
  };
  for (const scene of ['forest', 'lights']) {
    const flat = await against(scene, 'flat');
    const phong = await against(scene, 'phong');
    check(flat.interior > 2000 && flat.fraction >= 0.995 && flat.max <= Math.max(8, phong.max),
          `${scene}/flat against the native render: ${(100 * flat.fraction).toFixed(2)} % of ${flat.interior} interior pixels within 2/255, max ${flat.max}` +
          ` (${scene}/phong on the page: ${(100 * phong.fraction).toFixed(2)} %, max ${phong.max})`);
  }
}

// The term menu (docs/lighting.md, "Term views") against `shadelab render --term` (scripts/
// test-web.sh): each part alone, with the usual bounds. The specular view is Ward's, whose
// broader lobe has some interior pixels (56 at 320x240; the lecture's Phong highlight has none).
async function termViewsAgainstNative() {
  const {page} = await open(`?scene=four-spheres&size=${W}x${H}`);
  const offered = await page.$$eval('#term option', (o) => o.map((e) => e.value));
  check(offered.join() === 'all,ambient,diffuse,specular,emissive', `the term menu offers ${offered.join(', ')}`);
  for (const [term, model, least] of [['ambient', null, 2000], ['diffuse', null, 500], ['specular', 'ward', 40]]) {
    await apply(page, {term, model});
    const c = compareInterior(readPng(join(nativeDir, `term-${term}.png`)).rgba, await pixels(page), W, H);
    check(c.interior > least && c.fraction >= 0.995 && c.max <= 8,
          `term ${term} against shadelab render --term: ${(100 * c.fraction).toFixed(2)} % of ${c.interior} interior pixels within 2/255, max ${c.max}`);
    await shot(page, `term-${term}`);
  }
  await page.close();
}

try {
  if (shotDir) mkdirSync(shotDir, {recursive: true});
  const {page, firstFrameMs} = await open(`?scene=four-spheres&size=${W}x${H}`);
  console.log(`first frame: ${firstFrameMs} ms after navigation`);
  const renderer = await page.evaluate(() => window.shadelab.renderer());
  check(/WebGL 2\.0/.test(renderer), `WebGL2 context (${renderer})`);
  await shot(page, 'four-spheres');

  // Every model in every mode against `shadelab render` at the same size.
  const models = (await page.evaluate(() => window.shadelab.describe())).models.map((m) => m.name);
  const worst = [];
  for (const model of models) {
    for (const shading of ['flat', 'gouraud', 'phong']) {
      await apply(page, {model, shading});
      const web = await pixels(page);
      const native = readPng(join(nativeDir, `${model}-${shading}.png`));
      const c = compareInterior(native.rgba, web, W, H);
      // For the record: every covered pixel, edges included (not held to the bounds).
      const all = compareInterior(native.rgba, web, W, H, 255);
      worst.push(c.fraction);
      check(c.interior > 2000 && c.fraction >= 0.995 && c.max <= 8,
            `${model}/${shading}: ${(100 * c.fraction).toFixed(2)} % of ${c.interior} interior pixels within 2/255, max ${c.max}` +
            ` (edges too: ${(100 * all.fraction).toFixed(2)} % of ${all.interior}, max ${all.max})`);
    }
  }
  console.log(`lowest share within 2/255 over the 24 pairs: ${(100 * Math.min(...worst)).toFixed(2)} %`);

  // The controls move the picture the expected way.
  await apply(page, {model: 'phong', shading: 'phong', preset: false});
  const base = brightness(await pixels(page), W, H);
  await apply(page, {values: {rd: [0.9, 0.9, 0.9]}});
  const light = brightness(await pixels(page), W, H);
  await apply(page, {values: {rd: [0.1, 0.1, 0.1]}});
  const dark = brightness(await pixels(page), W, H);
  check(light.mean > dark.mean * 1.3, `rd slider: brighter with rd 0.9 (${light.mean.toFixed(1)}) than 0.1 (${dark.mean.toFixed(1)})`);
  await apply(page, {values: {h: [4]}});
  const wide = brightness(await pixels(page), W, H);
  await apply(page, {values: {h: [256]}});
  const narrow = brightness(await pixels(page), W, H);
  check(wide.mean > narrow.mean, `h slider: a lower exponent spreads the highlight (${wide.mean.toFixed(1)} > ${narrow.mean.toFixed(1)})`);
  await shot(page, 'after-slider');
  // The surface rows follow the model's own, from the same table: opacity with alphaMode
  // blend lets the black background through; a value out of its row's range is refused.
  const phongRows = (await page.evaluate(() => window.shadelab.describe())).models.find((m) => m.name === 'phong').parameters;
  const surfaceKeys = phongRows.filter((p) => p.surface).map((p) => p.key);
  const alphaSelect = await page.$('#parameters select[data-key="alphaMode"]');
  check(['opacity', 'alphaMode', 'alphaCutoff'].every((k) => surfaceKeys.includes(k)) && alphaSelect !== null,
        `surface rows on the page: ${surfaceKeys.join(', ')}`);
  const opaque = brightness(await pixels(page), W, H);
  await apply(page, {values: {opacity: [0.3], alphaMode: [1]}});
  const glass = brightness(await pixels(page), W, H);
  check(glass.mean < opaque.mean * 0.6, `opacity 0.3, blend: the spheres let the background through (${glass.mean.toFixed(1)} < ${opaque.mean.toFixed(1)})`);
  await shot(page, 'after-opacity');
  let refused = '';
  try {
    await apply(page, {values: {opacity: [5]}});
  } catch (e) {
    refused = String(e.message || e);
  }
  check(/values\.opacity: 5[.0]* is out of range/.test(refused), `an opacity of 5 is refused: "${refused.split('\n')[0]}"`);
  await apply(page, {values: {opacity: [1], alphaMode: [0]}});
  await apply(page, {model: 'lambert', values: {}});
  const lambert = await pixels(page);
  await apply(page, {model: 'phong'});
  const phong = await pixels(page);
  const maxOf = (p) => p.reduce((m, v, i) => (i % 4 === 3 ? m : Math.max(m, v)), 0);
  check(maxOf(phong) > maxOf(lambert), `model: phong's highlights are brighter than lambert's (${maxOf(phong)} > ${maxOf(lambert)})`);
  await apply(page, {shading: 'flat'});
  const flat = await pixels(page);
  check(distinctColours(flat) < distinctColours(phong), `shading: flat has fewer colours than phong (${distinctColours(flat)} < ${distinctColours(phong)})`);
  await shot(page, 'after-shading-flat');
  await apply(page, {shading: 'phong'});
  const state = (await page.evaluate(() => window.shadelab.describe())).state;
  const [lx, ly, lz] = state.light;
  await apply(page, {light: [-Math.abs(lx) - 5, ly, lz]});
  const left = brightness(await pixels(page), W, H);
  await apply(page, {light: [Math.abs(lx) + 5, ly, lz]});
  const right = brightness(await pixels(page), W, H);
  check(right.centroidX > left.centroidX, `light: moved right, the light moves right (${left.centroidX.toFixed(1)} -> ${right.centroidX.toFixed(1)})`);
  await apply(page, {light: [lx, ly, lz], exposure: 1});
  const exposed = brightness(await pixels(page), W, H);
  check(exposed.mean > base.mean, `exposure: +1 EV is brighter (${exposed.mean.toFixed(1)} > ${base.mean.toFixed(1)})`);
  await apply(page, {exposure: 0});

  // The camera: a drag turns the view and the wheel zooms, through the page's own events.
  const still = Buffer.from(await pixels(page));
  const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return [r.x, r.y]; });
  await page.mouse.move(box[0] + 160, box[1] + 120);
  await page.mouse.down();
  await page.mouse.move(box[0] + 200, box[1] + 130, {steps: 4});
  await page.mouse.up();
  await page.evaluate(() => window.shadelab.drawn());
  const dragged = Buffer.from(await pixels(page));
  check(Buffer.compare(still, dragged) !== 0, 'camera: a drag on the canvas turns the view');
  await page.mouse.wheel({deltaY: -100});
  await page.evaluate(() => window.shadelab.drawn());
  const zoomed = brightness(Buffer.from(await pixels(page)), W, H);
  check(zoomed.mean > brightness(dragged, W, H).mean, 'camera: the wheel zooms in (the spheres cover more)');
  await apply(page, {scene: 'four-spheres'});

  // A bad scene file: the loader's located error, and the last good scene stays.
  const before = await pixels(page);
  const bad = await page.evaluate(() => window.shadelab.open('bad.json',
    '{\n  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},\n  "objects": [{"mesh": "spheer"}]\n}\n'));
  const shown = await page.$eval('#error', (e) => e.textContent);
  const after = await pixels(page, true);
  await page.$eval('#error', (e) => { e.textContent = ''; }); // seen; the next tests want none
  check(/bad\.json:3:/.test(shown) && /spheer/.test(shown), `bad scene file: the page shows "${shown}"`);
  check(Buffer.compare(Buffer.from(before), Buffer.from(after)) === 0 && bad.error, 'bad scene file: the last good scene stays');
  await shot(page, 'bad-scene');

  // Download scene: the saved file opens again and draws the same picture.
  await apply(page, {model: 'blinn', shading: 'gouraud'});
  const beforeSave = await pixels(page);
  const saved = await page.evaluate(() => window.shadelab.sceneJson());
  const reopened = await page.evaluate((text) => window.shadelab.open('saved.json', text), saved);
  await apply(page, {model: null, shading: null});
  check(!reopened.error && Buffer.compare(Buffer.from(await pixels(page)), Buffer.from(beforeSave)) === 0,
        `Download scene: the saved file (${saved.length} bytes) reopens to the same picture${reopened.error ? ': ' + reopened.error : ''}`);
  await apply(page, {scene: 'four-spheres'});

  // Picking: the same object and point as `shadelab pick` at three pixels.
  await apply(page, {model: null, shading: null, preset: false});
  for (const line of readFileSync(join(nativeDir, 'pick.jsonl'), 'utf8').trim().split('\n')) {
    const expected = JSON.parse(line);
    const got = await page.evaluate((p) => window.shadelab.pick(p[0], p[1]), expected.pixel);
    const near = !expected.position || (got.position &&
      got.position.every((v, i) => Math.abs(v - expected.position[i]) < 0.02));
    check(got.object === expected.object && got.index === expected.index && near,
          `pick ${expected.pixel}: ${got.object} #${got.index} ${got.position || ''} (native: ${expected.object} #${expected.index} ${expected.position || ''})`);
  }
  await page.close();

  await flatScenesAgainstNative();
  await termViewsAgainstNative();

  // The URL restores the state, and follows it.
  const query = `?scene=forest&model=cook-torrance&shading=gouraud&preset=1&size=${W}x${H}`;
  const {page: linked} = await open(query);
  const restored = (await linked.evaluate(() => window.shadelab.describe())).state;
  check(restored.scene === 'forest' && restored.model === 'cook-torrance' &&
        restored.shading === 'gouraud' && restored.preset === true, `URL ${query} restores the state`);
  await shot(linked, 'forest-link');
  await apply(linked, {model: 'ward', shading: 'flat'});
  const search = await linked.evaluate(() => location.search);
  check(search.includes('model=ward') && search.includes('shading=flat') && search.includes('scene=forest'),
        `the URL follows a change (${search})`);
  const wardPixels = await pixels(linked);
  const {page: again} = await open(search);
  check(Buffer.compare(Buffer.from(await pixels(again)), Buffer.from(wardPixels)) === 0,
        'opening the followed URL gives the same picture');
  await again.close();

  // Every built-in scene draws a picture.
  const scenes = (await linked.evaluate(() => window.shadelab.describe())).scenes;
  await apply(linked, {model: null, shading: null, preset: false});
  for (const scene of scenes) {
    await apply(linked, {scene});
    const picture = await pixels(linked);
    const drawn = coveredShare(picture);
    check(drawn >= 0.01, `${scene}: not blank (${(100 * drawn).toFixed(1)} % of pixels differ from the corner's, ${distinctColours(picture)} colours)`);
    if (scene === 'forest') await shot(linked, 'forest');
  }

  // The maps checkbox (the viewer's N): off, the materials scene loses its bricks' bevels and
  // the lamp's glowing checker; the URL says so; on again, the same picture as before.
  await apply(linked, {scene: 'materials'});
  const mapped = Buffer.from(await pixels(linked));
  await linked.click('#maps');
  await linked.evaluate(() => window.shadelab.drawn());
  const unmapped = Buffer.from(await pixels(linked));
  const mapsState = (await linked.evaluate(() => window.shadelab.describe())).state.maps;
  let changedByMaps = 0;
  for (let i = 0; i < mapped.length; i += 4) {
    changedByMaps += Math.max(Math.abs(mapped[i] - unmapped[i]), Math.abs(mapped[i + 1] - unmapped[i + 1]),
                              Math.abs(mapped[i + 2] - unmapped[i + 2])) > 8;
  }
  check(mapsState === false && changedByMaps > 200 && (await linked.evaluate(() => location.search)).includes('maps=0'),
        `maps checkbox off: ${changedByMaps} pixels change by more than 8/255, and the URL says maps=0`);
  await linked.click('#maps');
  await linked.evaluate(() => window.shadelab.drawn());
  check(Buffer.compare(Buffer.from(await pixels(linked)), mapped) === 0, 'maps checkbox on again: the same picture');

  // The sky light checkbox (the viewer's I): on in the materials scene, which asks for it;
  // off, the copper loses its reflection of the sky; on again, the same picture. A scene
  // without a sky has nothing to light with, so the checkbox is disabled there.
  const lit = Buffer.from(await pixels(linked));
  const litState = (await linked.evaluate(() => window.shadelab.describe())).state.environmentLight;
  await linked.click('#environment');
  await linked.evaluate(() => window.shadelab.drawn());
  const unlit = Buffer.from(await pixels(linked));
  let changedBySky = 0;
  for (let i = 0; i < lit.length; i += 4) {
    changedBySky += Math.max(Math.abs(lit[i] - unlit[i]), Math.abs(lit[i + 1] - unlit[i + 1]),
                             Math.abs(lit[i + 2] - unlit[i + 2])) > 8;
  }
  const unlitState = (await linked.evaluate(() => window.shadelab.describe())).state.environmentLight;
  check(litState === true && unlitState === false && changedBySky > 200,
        `sky light checkbox off: ${changedBySky} pixels change by more than 8/255`);
  await linked.click('#environment');
  await linked.evaluate(() => window.shadelab.drawn());
  check(Buffer.compare(Buffer.from(await pixels(linked)), lit) === 0, 'sky light checkbox on again: the same picture');
  await apply(linked, {scene: 'four-spheres'});
  check(await linked.$eval('#environment', (e) => e.disabled), 'sky light checkbox: disabled in a scene without a sky');

  // Frame times (requestAnimationFrame intervals) for docs/performance.md.
  for (const [scene, lod] of [['four-spheres', false], ['forest', false], ['forest', true]]) {
    await apply(linked, {scene, lod});
    const t = await linked.evaluate(() => window.shadelab.measure(60));
    console.log(`frame time ${scene}${lod ? ' (level of detail)' : ''} ${W}x${H}: median ${median(t.intervals).toFixed(2)} ms between frames, ` +
                `${median(t.frame).toFixed(2)} ms to draw one (until its pixels are there)`);
  }
  await linked.close();

  // The page as a user sees it: tests/web/page-tests.mjs.
  await pageTests({browser, server, nativeDir, shotDir, check, messages});
  // The first frame and the images fetched when first needed: tests/web/lazy-tests.mjs.
  await lazyTests({browser, server, nativeDir, shotDir, check, messages});
  // The viewer's controls (selection, lights, shadows, undo): tests/web/controls-tests.mjs.
  await controlsTests({browser, server, nativeDir, shotDir, check, messages});
  // The model editor: tests/web/editor.mjs.
  await editorTests({browser, server, nativeDir, shotDir, check, messages});

  const unexpected = messages.filter((m) => !/GPU stall due to ReadPixels/.test(m));
  check(unexpected.length === 0, `no console error or warning${unexpected.length ? ': ' + unexpected.join(' | ') : ''}`);
} catch (error) {
  check(false, `the test itself: ${error.stack || error}`);
} finally {
  await browser.close();
  server.close();
}
writeFileSync(join(process.env.TMPDIR || '/tmp', 'shadelab-test-web.txt'), `${passes} ${failures}\n`);
console.log(`test-web: ${passes} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
