// SPDX-License-Identifier: MIT
// make test-web, the first picture (docs/web.md, Size and speed): four-spheres' first frame
// within the budget, and the large built-in images fetched when a scene first needs them, drawn
// as `shadelab render` draws them, with a clear line when a fetch fails. Called by test-web.mjs.
import {cpus, loadavg} from 'node:os';
import {readFileSync} from 'node:fs';
import {join, resolve} from 'node:path';
import {readPng, compareInterior, median} from './support.mjs';
import {firstFrame} from './first-frame.mjs';

const repo = resolve(new URL('../..', import.meta.url).pathname);

export async function lazyTests({browser, server, nativeDir, shotDir, check, messages}) {
  // The first frame: navigation to window.shadelabReady at the default laptop layout, each
  // load in a browser context of its own (nothing cached or compiled before), the median of
  // three after one that starts the browser's GPU process (a user's browser runs one already).
  // The aim is 2 s on this machine idle; the machine is shared by builds, and a load average
  // of L on N cores leaves a CPU-bound page about N/L of them, so the budget is 2 s times
  // max(1, L/N), with L read as the test runs.
  await firstFrame(browser, server.url, '?scene=four-spheres');
  const runs = [];
  let last = null;
  for (let i = 0; i < 3; ++i) {
    last = await firstFrame(browser, server.url, '?scene=four-spheres');
    runs.push(last.ms);
  }
  const slowdown = Math.max(1, loadavg()[0] / cpus().length);
  const budget = 2000 * slowdown;
  const wire = Object.values(last.bytes).reduce((a, b) => a + b, 0);
  check(median(runs) <= budget && !last.error,
        `four-spheres' first frame: median ${median(runs)} ms of ${runs.join(', ')} ms, budget ${budget.toFixed(0)} ms` +
        ` (2 s at a load of ${loadavg()[0].toFixed(1)} on ${cpus().length} cores)${last.error ? '; error: ' + last.error : ''}`);
  // The bytes do not depend on the load: no image of assets/ for four-spheres, and the engine
  // gzipped (the .wasm was 4.1 MB, 2.4 MB gzipped, when it embedded every image).
  const images = Object.keys(last.bytes).filter((n) => n.includes('/assets/'));
  const wasm = Object.entries(last.bytes).find(([n]) => n.endsWith('.wasm'));
  check(images.length === 0 && wasm && wasm[1] < 1200000 && wire < 1300000,
        `four-spheres fetches ${wire} bytes over the wire (shadelab.wasm ${wasm && wasm[1]}), no large image${images.length ? ': ' + images.join(', ') : ''}`);

  async function open(query) {
    const page = await browser.newPage();
    await page.setViewport({width: 1280, height: 800});
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
    const fetched = [];
    page.on('requestfinished', (r) => {
      if (r.url().includes('/assets/')) fetched.push(r.url().split('/assets/')[1]);
    });
    await page.goto(server.url + query);
    await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
    return {page, fetched};
  }
  const pixels = (page) => page.evaluate(() => window.shadelab.pixels()).then((a) => Uint8Array.from(a));
  const errorText = (page) => page.$eval('#error', (e) => e.textContent.trim());

  // A scene of the fetched images ("builtin:textures/earth.png" and the sky's faces, lambert,
  // no shadows), opened as a file, against `shadelab render` of the same file: the bounds of
  // every four-spheres comparison, >= 99.5 % of the interior within 2/255 and none over 8/255.
  {
    const {page, fetched} = await open('?scene=four-spheres&size=320x240');
    const text = readFileSync(join(repo, 'tests/data/web/lazy-earth.json'), 'utf8');
    const result = await page.evaluate((t) => window.shadelab.open('lazy-earth.json', t), text);
    const shown = await errorText(page);
    const c = compareInterior(readPng(join(nativeDir, 'lazy-earth.png')).rgba, await pixels(page), 320, 240);
    if (shotDir) await page.screenshot({path: join(shotDir, 'lazy-earth.png'), fullPage: true});
    check(!shown && !result.error && fetched.includes('textures/earth.png') && fetched.length === 7 &&
          c.interior > 2000 && c.fraction >= 0.995 && c.max <= 8,
          `lazy-earth.json with its fetched images (${fetched.join(', ')}): ${(100 * c.fraction).toFixed(2)} % of ${c.interior}` +
          ` interior pixels within 2/255 of shadelab render, max ${c.max}${shown ? '; #error: ' + shown : ''}`);
    await page.close();
  }
  // The built-in textures (the Earth and the sky): from the URL, and switched to from the scene
  // list, the same picture; its images fetched once. (page-tests.mjs holds it to the picture
  // drawn from scenes/textures.json with its images as the user's files, pixel for pixel.)
  {
    const {page: linked, fetched: first} = await open('?scene=textures&size=320x240&play=0');
    const fromUrl = await pixels(linked);
    await linked.close();
    const {page, fetched} = await open('?scene=four-spheres&size=320x240');
    await page.select('#scene', 'textures');
    await page.waitForFunction(() => window.shadelab.describe().state.scene === 'textures' && window.shadelabReady, {timeout: 60000});
    await page.evaluate(() => window.shadelab.apply({playing: false, time: 0}));
    const fromList = await pixels(page);
    const shown = await errorText(page);
    if (shotDir) await page.screenshot({path: join(shotDir, 'lazy-textures.png'), fullPage: true});
    check(!shown && first.length === 7 && fetched.length === 7 && Buffer.compare(Buffer.from(fromUrl), Buffer.from(fromList)) === 0,
          `textures from the URL and from the scene list: the same picture, fetching ${fetched.join(', ')}${shown ? '; #error: ' + shown : ''}`);
    await page.close();
  }
  // A fetch that fails: the page names the file and what to do, and keeps the last picture.
  {
    const {page} = await open('?scene=four-spheres&size=320x240');
    await page.setRequestInterception(true);
    page.on('request', (r) => (r.url().includes('/assets/') ? r.respond({status: 404, body: ''}) : r.continue()));
    const before = await pixels(page);
    const logged = messages.length;
    await page.select('#scene', 'solar-system');
    await page.waitForFunction(() => document.getElementById('error').textContent.trim() !== '', {timeout: 30000});
    // The browser's own line for the 404 is expected here, and only here.
    const extra = messages.splice(logged);
    messages.push(...extra.filter((m) => !/Failed to load resource.*404/.test(m)));
    const shown = await errorText(page);
    const after = await pixels(page);
    check(/could not fetch the built-in image assets\/textures\/earth\.png \(HTTP 404/.test(shown) &&
          Buffer.compare(Buffer.from(before), Buffer.from(after)) === 0 &&
          (await page.evaluate(() => window.shadelab.describe().state.scene)) === 'four-spheres',
          `a failed fetch: "${shown}", and four-spheres stays`);
    await page.close();
  }
}
