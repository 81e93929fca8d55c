// SPDX-License-Identifier: MIT
// make test-web, the viewer's controls on the page (docs/web.md, "The viewer's controls"): a
// click selects an object and the panel names it and its material; an edit then changes that
// object alone, or the named material it wears for every object that wears it; a light edit,
// the shadow maps, the sky's intensity; undo and redo by keys and buttons give back the
// pictures before and after, pixel for pixel. Called by test-web.mjs.
import {join} from 'node:path';
import {brightness} from './support.mjs';

export async function controlsTests({browser, server, shotDir, check, messages}) {
  async function open(query) {
    const page = await browser.newPage();
    await page.setViewport({width: 1280, height: 800});
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
    await page.goto(server.url + query);
    await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
    return page;
  }
  const W = 320, H = 240;
  const errorText = (page) => page.$eval('#error', (e) => e.textContent.trim());
  const pixels = async (page) => {
    const shown = await errorText(page);
    if (shown) check(false, `the page shows an error: "${shown}"`);
    await page.evaluate(() => window.shadelab.drawn());
    return Buffer.from(await page.evaluate(() => window.shadelab.pixels()));
  };
  const apply = (page, changes) => page.evaluate((c) => window.shadelab.apply(c), changes);
  const state = (page) => page.evaluate(() => window.shadelab.describe().state);
  const shot = async (page, name) => {
    if (shotDir) await page.screenshot({path: join(shotDir, name + '.png'), fullPage: true});
  };
  const clickAt = async (page, x, y) => {
    const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return [r.x, r.y]; });
    await page.mouse.click(box[0] + x + 0.5, box[1] + y + 0.5);
    await page.evaluate(() => window.shadelab.drawn());
  };
  // The pixels that differ by more than 8/255 between two pictures, as [x, y].
  const changedPixels = (a, b) => {
    const out = [];
    for (let i = 0; i < W * H; ++i) {
      const d = Math.max(Math.abs(a[4 * i] - b[4 * i]), Math.abs(a[4 * i + 1] - b[4 * i + 1]), Math.abs(a[4 * i + 2] - b[4 * i + 2]));
      if (d > 8) out.push([i % W, Math.floor(i / W)]);
    }
    return out;
  };
  // Whether every one of (at most 60, spread evenly) changed pixels shows object `index`.
  const allOn = async (page, changed, index) => {
    const step = Math.max(1, Math.floor(changed.length / 60));
    for (let k = 0; k < changed.length; k += step) {
      const hit = await page.evaluate((p) => window.shadelab.pick(p[0], p[1]), changed[k]);
      if (hit.index !== index) return `pixel ${changed[k]} shows #${hit.index}`;
    }
    return '';
  };

  // Selecting by a click: four-spheres' west sphere at (100, 120), as `shadelab pick` finds it.
  const page = await open(`?scene=four-spheres&size=${W}x${H}`);
  const before = await pixels(page);
  await clickAt(page, 100, 120);
  const selected = (await state(page)).edit.selected;
  const legend = await page.$eval('#material-legend', (e) => e.textContent);
  check(selected && selected.index === 1 && /west #1/.test(legend) && /lecture-blue/.test(legend),
        `a click selects the object: "${legend}"`);
  // An edit of the selected object changes it alone, and makes its material its own.
  await apply(page, {values: {rd: [0.9, 0.1, 0.05]}});
  const edited = await pixels(page);
  const changed = changedPixels(before, edited);
  const stray = await allOn(page, changed, 1);
  const afterEdit = (await state(page)).edit;
  check(changed.length > 300 && !stray && afterEdit.selected.own &&
        /its own/.test(await page.$eval('#material-legend', (e) => e.textContent)),
        `the selected object's rd edited: ${changed.length} pixels change, every one on west #1${stray ? '; ' + stray : ''}`);
  await shot(page, 'controls-selected-edit');
  // Undo and redo: Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and the buttons, each the picture exactly.
  const keys = async (...combo) => {
    for (const k of combo) await page.keyboard.down(k);
    for (const k of combo.reverse()) await page.keyboard.up(k);
    await page.evaluate(() => window.shadelab.drawn());
  };
  await page.focus('#canvas');
  await keys('Control', 'z');
  const undone = await pixels(page);
  await keys('Control', 'Shift', 'z');
  const redone = await pixels(page);
  await keys('Control', 'z');
  await keys('Control', 'y');
  const redoneY = await pixels(page);
  await page.click('#undo');
  const undoneButton = await pixels(page);
  const undoState = (await state(page)).edit;
  await page.click('#redo');
  const redoneButton = await pixels(page);
  check(undone.equals(before) && redone.equals(edited) && redoneY.equals(edited) && undoneButton.equals(before) &&
        redoneButton.equals(edited) && undoState.undo === 0 && undoState.redo === 1,
        'undo and redo (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y, the buttons) give back the pictures before and after the edit');
  // A light edit: its colour halved darkens the picture; undone, the picture is back.
  await apply(page, {select: null});
  const lit = await pixels(page);
  await apply(page, {lightEdit: {index: 0, color: [0.4, 0.4, 0.4]}});
  const dimmed = await pixels(page);
  const light = (await state(page)).edit.lights[0];
  await apply(page, {undo: true});
  const relit = await pixels(page);
  // The ambient term stays, so the picture loses less than the light's 60 %: at least 10 %.
  check(brightness(dimmed, W, H).mean < 0.9 * brightness(lit, W, H).mean && Math.abs(light.color[0] - 0.4) < 1e-6 && relit.equals(lit),
        `a light edit: colour 0.4 darkens the picture (${brightness(lit, W, H).mean.toFixed(1)} -> ${brightness(dimmed, W, H).mean.toFixed(1)}), undone exactly`);
  // A slider held is one undo entry: three moves of ambient, one undo.
  const undos = (await state(page)).edit.undo;
  for (const a of [0.3, 0.5, 0.7]) await apply(page, {ambient: [a, a, a]});
  await apply(page, {closeEdit: true});
  check((await state(page)).edit.undo === undos + 1, 'a slider held (three ambient moves) is one undo entry');
  await page.close();
  await namedMaterialTests();

  // The forest: one tree's material edited alone; the shadow maps' filter; every change named.
  const forest = await open(`?scene=forest&size=${W}x${H}`);
  const trees = await forest.evaluate(() => {
    for (let y = 40; y < 200; y += 4) for (let x = 20; x < 300; x += 4) {
      const hit = window.shadelab.pick(x, y);
      if (hit.object && /tree|canopy|leaves|trunk/i.test(hit.object)) return [x, y, hit.index, hit.object];
    }
    return null;
  });
  if (trees) {
    const plain = await pixels(forest);
    await clickAt(forest, trees[0], trees[1]);
    const picked = await forest.$eval('#pick', (e) => e.textContent);
    const legendTree = await forest.$eval('#material-legend', (e) => e.textContent);
    await apply(forest, {values: {rd: [0.9, 0.1, 0.6]}});
    const pink = await pixels(forest);
    const treeChanged = changedPixels(plain, pink);
    const strayTree = await allOn(forest, treeChanged, trees[2]);
    await shot(forest, 'controls-one-tree');
    check(treeChanged.length > 20 && !strayTree,
          `forest: ${trees[3]} #${trees[2]} edited alone ("${legendTree}"; ${picked}): ${treeChanged.length} pixels change, all on it${strayTree ? '; ' + strayTree : ''}`);
    await apply(forest, {select: null});
  } else {
    check(false, 'forest: no tree found to select');
  }
  const pcf = await pixels(forest);
  await apply(forest, {shadowMaps: {filter: 'hard', size: 1024}});
  const hard = await pixels(forest);
  const maps = (await state(forest)).edit.shadowMaps;
  check(changedPixels(pcf, hard).length > 20 && maps.filter === 'hard' && maps.size === 1024,
        `shadow maps: hard and 1024 change ${changedPixels(pcf, hard).length} pixels of the PCF picture`);
  let refused = '';
  try {
    await apply(forest, {shadowMaps: {size: 1000}});
  } catch (e) {
    refused = String(e.message || e);
  }
  check(/power of two/.test(refused), `shadow map size 1000 refused: "${refused}"`);
  await forest.close();

  // The sky's intensity (materials lights its copper with the sky): doubled, brighter.
  const sky = await open(`?scene=materials&size=${W}x${H}`);
  const once = await pixels(sky);
  await sky.$eval('#lights-more', (d) => { d.open = true; });
  const slider = await sky.$('#sky-intensity');
  check(slider !== null, 'the sky intensity slider is on the panel');
  await apply(sky, {environmentIntensity: 4});
  const bright = await pixels(sky);
  check(brightness(bright, W, H).mean > brightness(once, W, H).mean && (await state(sky)).edit.environmentIntensity === 4,
        `sky intensity 4: brighter (${brightness(once, W, H).mean.toFixed(1)} -> ${brightness(bright, W, H).mean.toFixed(1)})`);
  await shot(sky, 'controls-lights-panel');
  await sky.close();

  // A named material edited for every object that wears it: four-spheres' four spheres all
  // wear "lecture-blue". The scope chooser sends the rows to it; an object edited alone first
  // keeps its own material through a later edit of the named one; undo gives the picture back.
  async function namedMaterialTests() {
    const spheres = await open(`?scene=four-spheres&size=${W}x${H}`);
    // The objects a spread of (at most 80) changed pixels show, as a sorted list of indices.
    const shownBy = async (changed) => {
      const step = Math.max(1, Math.floor(changed.length / 80));
      const seen = new Set();
      for (let k = 0; k < changed.length; k += step) {
        seen.add((await spheres.evaluate((p) => window.shadelab.pick(p[0], p[1]), changed[k])).index);
      }
      return [...seen].sort();
    };
    const plain = await pixels(spheres);
    await clickAt(spheres, 100, 120); // west #1
    const scopeShown = !(await spheres.$eval('#edit-scope-row', (e) => e.hidden));
    await spheres.select('#edit-scope', 'material');
    await spheres.evaluate(() => window.shadelab.drawn());
    const scoped = (await state(spheres)).edit.selected;
    const legendTitle = await spheres.$eval('#material-legend', (e) => e.title);
    check(scopeShown && scoped.scope === 'material' && scoped.users === 4 && scoped.material === 'lecture-blue' &&
          /lecture-blue.*4 objects/.test(legendTitle),
          `the scope chooser offers "lecture-blue" on its 4 wearers: scope ${scoped.scope}, users ${scoped.users}, "${legendTitle}"`);
    await apply(spheres, {values: {rd: [0.9, 0.1, 0.05]}});
    const red = await pixels(spheres);
    const redChanged = changedPixels(plain, red);
    const redOn = await shownBy(redChanged);
    const after = (await state(spheres)).edit.selected;
    check(redChanged.length > 4 * 300 && redOn.length === 4 && !redOn.includes(null) && !after.own &&
          after.material === 'lecture-blue',
          `"lecture-blue" edited: ${redChanged.length} pixels change, on objects ${redOn.join(', ')} (the four spheres); ` +
          `west still wears it (own ${after.own})`);
    await shot(spheres, 'controls-named-material');
    // Another sphere edited alone, then the named material again: that sphere keeps its own.
    const other = redOn.find((i) => i !== 1);
    const [ox, oy] = await spheres.evaluate((i) => {
      for (let y = 4; y < 240; y += 8) for (let x = 4; x < 320; x += 8) if (window.shadelab.pick(x, y).index === i) return [x, y];
      return [0, 0];
    }, other);
    await clickAt(spheres, ox, oy);
    await apply(spheres, {scope: 'object', values: {rd: [0.1, 0.8, 0.1]}});
    const green = await pixels(spheres);
    const greenOn = await shownBy(changedPixels(red, green));
    await clickAt(spheres, 100, 120);
    await apply(spheres, {scope: 'material', values: {rd: [0.1, 0.1, 0.9]}});
    const blue = await pixels(spheres);
    const blueOn = await shownBy(changedPixels(green, blue));
    check(greenOn.length === 1 && greenOn[0] === other && blueOn.length === 3 && !blueOn.includes(other),
          `#${other} edited alone changes only ${greenOn.join(', ')}; "lecture-blue" again changes ${blueOn.join(', ')}, not #${other}`);
    await apply(spheres, {undo: true});
    const undone = await pixels(spheres);
    await apply(spheres, {undo: true});
    await apply(spheres, {undo: true});
    const first = await pixels(spheres);
    check(undone.equals(green) && first.equals(plain), 'undo gives back each picture before the named and the own edits, exactly');
    let refused = '';
    try {
      await apply(spheres, {scope: 'everything'});
    } catch (e) {
      refused = String(e.message || e);
    }
    check(/scope: "everything" is not "object" or "material"/.test(refused), `a bad scope refused: "${refused}"`);
    // A light's type by its name (scene/LightTypeNames.h); no name the file lacks, and no
    // light but the camera's is a flashlight.
    await apply(spheres, {lightEdit: {index: 0, type: 'spot'}});
    const spot = (await state(spheres)).edit.lights[0].type;
    const refusedType = async (type) => {
      try {
        await apply(spheres, {lightEdit: {index: 0, type}});
      } catch (e) {
        return String(e.message || e);
      }
      return '';
    };
    const sun = await refusedType('sun'), flash = await refusedType('flashlight');
    check(spot === 'spot' && /"sun" is not one of point, directional, spot/.test(sun) && /"flashlight" is not one of/.test(flash),
          `a light's type set by name: ${spot}; "sun" refused ("${sun}"), and "flashlight" ("${flash}")`);
    await spheres.close();
  }
}
