// SPDX-License-Identifier: MIT
// make test-web, the model editor (docs/web.md, "The model editor"): a good file draws as the
// built-in it writes (against `shadelab render`), a mistake is listed at its line and a click
// puts the cursor there while the last good picture stays, the fix draws again, a desktop-only
// integer literal gets its fix named, and "Check against" passes a right file and names the
// mistake of a wrong one, with the failing case's pictures. Called by test-web.mjs.
import {readFileSync} from 'node:fs';
import {join, resolve} from 'node:path';
import {readPng, compareInterior, brightness} from './support.mjs';

const repo = resolve(new URL('../..', import.meta.url).pathname);
const grade = (name) => readFileSync(join(repo, 'tests/data/grade', name), 'utf8');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const W = 320, H = 240;

export async function editorTests({browser, server, nativeDir, shotDir, check, messages}) {
  const page = await browser.newPage();
  await page.setViewport({width: 1280, height: 1400});
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  await page.goto(server.url + `?scene=four-spheres&shading=phong&size=${W}x${H}`);
  await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
  const ed = (fn, arg) => page.evaluate(fn, arg);
  const pixels = async () => {
    await ed(() => window.shadelab.drawn());
    return ed(() => window.shadelab.pixels()).then((a) => Uint8Array.from(a));
  };
  const shot = async (name) => {
    if (shotDir) await page.screenshot({path: join(shotDir, name + '.png'), fullPage: true});
  };
  // Types the whole source as a user would, then waits for the debounced compile.
  const type = async (text) => {
    await ed((t) => window.shadelab.editor.type(t), text);
    await page.waitForFunction(() => !window.shadelab.editor.pending(), {timeout: 30000});
    return ed(() => window.shadelab.editor.errors());
  };

  // A good file: the lecture's Phong written in the file, drawn as the built-in phong is.
  const right = grade('phong-right.brdf');
  const compiled = await ed(([t]) => window.shadelab.editor.setSource('phong-right.brdf', t), [right]);
  const names = (compiled.parameters || []).map((p) => p.name).join(' ');
  check(!compiled.errors && names === 'ra rd rs h', `editor: a good file compiles, its parameters ${names}`);
  const good = await pixels();
  const native = readPng(join(nativeDir, 'phong-phong.png'));
  const c = compareInterior(native.rgba, good, W, H);
  check(c.interior > 2000 && c.fraction >= 0.995 && c.max <= 8,
        `editor: phong-right.brdf on the page against shadelab render --model phong: ${(100 * c.fraction).toFixed(2)} % of ${c.interior} interior pixels within 2/255, max ${c.max}`);
  const controls = await page.$$eval('#editor-parameters input', (inputs) => inputs.map((i) => `${i.dataset.parameter}:${i.type}`));
  check(controls.join(' ') === 'ra:color rd:color rs:color h:range', `editor: controls from the declarations: ${controls.join(' ')}`);
  // A control changes the picture: h down to 2 spreads the highlight.
  await ed(() => window.shadelab.editor.set('h', 2));
  const spread = brightness(await pixels(), W, H).mean;
  check(spread > brightness(good, W, H).mean, `editor: the h control spreads the highlight (${spread.toFixed(1)} > ${brightness(good, W, H).mean.toFixed(1)})`);
  await ed(() => window.shadelab.editor.set('h', 32));
  const before = await pixels(); // the values stay through every compile that follows

  // A mistake in the shader: listed with its line, the last good picture kept.
  const broken = right.replace('c += rs * pow(max(dot(R, V), 0.0), h);', 'c += rs * pow(max(dot(R, V), 0.0), hh);');
  const brokenLine = broken.split('\n').findIndex((l) => l.includes('hh)')) + 1;
  const errors = await type(broken);
  const first = errors[0] || {line: 0, message: ''};
  check(errors.length >= 1 && first.line === brokenLine && first.message.startsWith(`phong-right.brdf:${brokenLine}:`),
        `editor: the error is listed at line ${brokenLine}: "${first.message}"`);
  const kept = await pixels();
  check(Buffer.compare(Buffer.from(kept), Buffer.from(before)) === 0, 'editor: the last good picture stays while the source is broken');
  await page.click('#editor-errors button');
  const cursor = await ed(() => window.shadelab.editor.cursorLine());
  check(cursor === brokenLine, `editor: a click on the error moves the cursor to line ${cursor}`);
  await shot('editor-error');

  // The fix: no error, the good picture again.
  const fixed = await type(right);
  const again = await pixels();
  check(fixed.length === 0 && Buffer.compare(Buffer.from(again), Buffer.from(before)) === 0,
        `editor: the fix compiles and draws the good picture again (${fixed.length} errors)`);

  // Desktop GLSL's int-to-float conversion, as BRDF Explorer's files use it: the line and the fix.
  const desktop = right.replace('vec3 c = rd * max(nl, 0.0);', 'vec3 c = rd * max(nl, 0);');
  const intLine = desktop.split('\n').findIndex((l) => l.includes('max(nl, 0)')) + 1;
  const intErrors = await type(desktop);
  const intError = (intErrors[0] || {}).message || '';
  check(intErrors.length >= 1 && intErrors[0].line === intLine && /write 0\.0 for 0/.test(intError),
        `editor: an integer literal for a float is located at line ${intLine} with its fix: "${intError}"`);
  await type(right);

  // Check against phong: the right file passes, the one without the guard is named.
  const probes = process.env.SHADELAB_WEB_GRADE_PROBES || '';
  const t0 = Date.now();
  const pass = await ed(([p]) => window.shadelab.editor.check('phong', p), [probes]);
  const passMs = Date.now() - t0;
  check(pass.verdict === 'PASS' && pass.cases.length === 14 && /PASS (\d+)\/\1/.test(pass.verdictLine),
        `editor: check against phong: "${pass.verdictLine}" (${pass.cases.length} cases, ${passMs} ms)`);
  await ed(([t]) => window.shadelab.editor.setSource('phong-no-guard.brdf', t), [grade('phong-no-guard.brdf')]);
  const t1 = Date.now();
  const fail = await ed(([p]) => window.shadelab.editor.check('phong', p), [probes]);
  const failMs = Date.now() - t1;
  check(fail.verdict === 'FAIL' && fail.verdictLine.includes('it matches the mistake "specular without the facing guard"'),
        `editor: a file without the facing guard: "${fail.verdictLine}" (${failMs} ms)`);
  const shown = await page.$$eval('#editor-pictures img', (imgs) => imgs.map((i) => i.complete && i.naturalWidth));
  check(fail.pictures.length >= 1 && shown.length === 3 && shown.every((w) => w === 96),
        `editor: the failing case's picture, reference and difference are shown (${fail.pictures.length} failing cases, ${shown.join(', ')} px wide)`);
  await sleep(100);
  await shot('editor-check-fail');
  await page.close();
}
