// SPDX-License-Identifier: MIT
// The time from navigation to the page's first picture (window.shadelabReady), each scene in a
// browser context of its own (an empty cache: nothing compiled or fetched before), and the
// bytes the page fetched for it as they came over the wire (docs/web.md, Size and speed).
//   node tests/web/first-frame.mjs WEB_DIR [SCENE...]   (four-spheres, forest, materials)
import {resolve, join} from 'node:path';

// Opens `query` in a fresh context; {ms, bytes: {file: transferred}} once the first frame is drawn.
export async function firstFrame(browser, url, query, viewport = {width: 1366, height: 768}) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  await page.setViewport(viewport);
  const bytes = {};
  const client = await page.createCDPSession();
  await client.send('Network.enable');
  const names = new Map();
  client.on('Network.responseReceived', (e) => names.set(e.requestId, new URL(e.response.url).pathname));
  client.on('Network.loadingFinished', (e) => {
    const name = names.get(e.requestId);
    if (name) bytes[name] = e.encodedDataLength;
  });
  const started = Date.now();
  await page.goto(url + query);
  await page.waitForFunction(() => window.shadelabReady === true && window.shadelab, {timeout: 60000});
  const ms = Date.now() - started;
  const error = await page.$eval('#error', (e) => e.textContent.trim());
  await context.close();
  return {ms, bytes, error};
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].split('/').pop())) {
  const {default: puppeteer} = await import('puppeteer-core');
  const {serve, median} = await import('./support.mjs');
  const [webDir, ...scenes] = process.argv.slice(2);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
    userDataDir: join(process.env.TMPDIR || '/tmp', `shadelab-first-${process.pid}`),
    args: ['--headless=new', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader',
           '--enable-unsafe-swiftshader', '--disable-background-networking', '--no-first-run'],
  });
  const server = await serve(resolve(webDir));
  for (const scene of scenes.length ? scenes : ['four-spheres', 'forest', 'materials']) {
    const runs = [];
    let last = null;
    for (let i = 0; i < 3; ++i) {
      last = await firstFrame(browser, server.url, `?scene=${scene}`);
      runs.push(last.ms);
    }
    const total = Object.values(last.bytes).reduce((a, b) => a + b, 0);
    console.log(`${scene}: first frame median ${median(runs)} ms of ${runs.join(', ')}; ${total} bytes over the wire` +
                ` (${Object.entries(last.bytes).map(([n, b]) => `${n.split('/').pop()} ${b}`).join(', ')})${last.error ? '; error: ' + last.error : ''}`);
  }
  await browser.close();
  server.close();
}
