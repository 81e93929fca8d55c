// SPDX-License-Identifier: MIT
// The page's frames while the camera is dragged: the time between frames drawn during a drag
// of `ms` milliseconds across the canvas, and the size each was drawn at where the page says
// (docs/web.md, Frames that keep up). Works on any build of the page: it reads only the frame
// loop's own record (app.js's engine.frameTimes).
//   node tests/web/moving.mjs WEB_DIR [SCENE...]   (prints the medians at 1366x768)
import {resolve, join} from 'node:path';

export async function movingFrames(page, ms) {
  const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; });
  const buffer = await page.$eval('#canvas', (c) => [c.width, c.height]);
  await page.mouse.move(box[0], box[1]);
  await page.mouse.down();
  const t0 = await page.evaluate(() => performance.now());
  const started = Date.now();
  for (let i = 0; Date.now() - started < ms; ++i) {
    await page.mouse.move(box[0] + 60 * Math.sin(i / 10), box[1] + 20 * Math.cos(i / 10));
  }
  const t1 = await page.evaluate(() => performance.now());
  await page.mouse.up();
  // eslint-disable-next-line no-undef
  const frames = await page.evaluate(() => engine.frameTimes.filter((f) => f.at !== undefined));
  const during = frames.filter((f) => f.at > t0 + 200 && f.at < t1); // past the first frames
  const intervals = during.slice(1).map((f, i) => f.at - during[i].at);
  return {intervals, sizes: during.filter((f) => f.size).map((f) => f.size), buffer};
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].split('/').pop())) {
  const {default: puppeteer} = await import('puppeteer-core');
  const {serve, median} = await import('./support.mjs');
  const [webDir, ...scenes] = process.argv.slice(2);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
    userDataDir: join(process.env.TMPDIR || '/tmp', `shadelab-moving-${process.pid}`),
    args: ['--headless=new', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader',
           '--enable-unsafe-swiftshader', '--disable-background-networking', '--no-first-run'],
  });
  const server = await serve(resolve(webDir));
  for (const scene of scenes.length ? scenes : ['four-spheres', 'forest', 'materials']) {
    const page = await browser.newPage();
    await page.setViewport({width: 1366, height: 768});
    await page.goto(`${server.url}?scene=${scene}`);
    await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
    await movingFrames(page, 1500); // first moving frames build the coarser meshes and programs
    await page.evaluate(() => window.shadelab.drawn());
    const m = await movingFrames(page, 4000);
    console.log(`${scene}: median ${median(m.intervals).toFixed(1)} ms between moving frames (${m.intervals.length}), buffer ${m.buffer.join('x')}` +
                (m.sizes.length ? `, drawn at ${m.sizes[Math.floor(m.sizes.length / 2)].join('x')}` : ''));
    await page.close();
  }
  await browser.close();
  server.close();
}
