// SPDX-License-Identifier: MIT
// What the browser test needs besides puppeteer: a static server for build-web/ on
// 127.0.0.1, a PNG reader for the native renders (node's zlib; no more packages), and the
// comparison of two RGBA pictures on interior pixels, with the bounds of the GL tests.
import {createServer} from 'node:http';
import {readFileSync, existsSync, statSync} from 'node:fs';
import {extname, join, normalize} from 'node:path';
import {inflateSync} from 'node:zlib';

const types = {'.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
               '.css': 'text/css', '.json': 'application/json', '.png': 'image/png'};

// Serves `root` on 127.0.0.1 at `port` (0: a free one the system picks); resolves to
// {url, close}. A file with a gzipped copy beside it (FILE.gz, which `make web` writes) goes as
// that copy to a browser that accepts gzip, as docs/web.md advises a server to do.
export function serve(root, port = 0) {
  const server = createServer((request, response) => {
    const path = normalize(decodeURIComponent(new URL(request.url, 'http://x').pathname));
    let file = join(root, path);
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!file.startsWith(root) || !existsSync(file)) {
      response.writeHead(404).end();
      return;
    }
    const headers = {'Content-Type': types[extname(file)] || 'application/octet-stream', 'Vary': 'Accept-Encoding'};
    // Only a copy at least as new as its file: never a stale one.
    const gzipped = /\bgzip\b/.test(request.headers['accept-encoding'] || '') && existsSync(file + '.gz') &&
                    statSync(file + '.gz').mtimeMs >= statSync(file).mtimeMs;
    if (gzipped) headers['Content-Encoding'] = 'gzip';
    response.writeHead(200, headers);
    response.end(readFileSync(gzipped ? file + '.gz' : file));
  });
  return new Promise((resolve) => server.listen(port, '127.0.0.1', () => resolve({
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => server.close(),
  })));
}

// 8-bit RGB or RGBA, not interlaced: what `shadelab render` writes. Returns RGBA.
export function readPng(file) {
  const data = readFileSync(file);
  let offset = 8, width = 0, height = 0, channels = 4;
  const idat = [];
  while (offset < data.length) {
    const length = data.readUInt32BE(offset);
    const type = data.toString('latin1', offset + 4, offset + 8);
    const body = data.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0 || (body[9] !== 2 && body[9] !== 6)) {
        throw new Error(`${file}: only 8-bit RGB(A) PNGs without interlacing are read here`);
      }
      channels = body[9] === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(body);
    }
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? rows[y * stride + x - channels] : 0;
      const b = y > 0 ? rows[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? rows[(y - 1) * stride + x - channels] : 0;
      const p = a + b - c;
      const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const paeth = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      const predictor = [0, a, b, (a + b) >> 1, paeth][filter];
      rows[y * stride + x] = (line[x] + predictor) & 255;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; ++i) {
    for (let k = 0; k < 4; ++k) rgba[i * 4 + k] = k < channels ? rows[i * channels + k] : 255;
  }
  return {width, height, rgba};
}

// Interior pixels: the 3x3 neighbourhood in the native picture is all object (no background
// colour, taken from the corner, and no jump over 24/255 to a neighbour: an object's edge or a
// flat face's, where rasterisers may round a pixel either way). Of those, the share within
// 2/255 on every channel, and the largest difference.
export function compareInterior(native, web, width, height, step = 24) {
  const at = (img, x, y, k) => img[(y * width + x) * 4 + k];
  const background = [0, 1, 2].map((k) => at(native, 0, 0, k));
  const isBackground = (x, y) => [0, 1, 2].every((k) => at(native, x, y, k) === background[k]);
  let interior = 0, within = 0, max = 0;
  for (let y = 1; y < height - 1; ++y) {
    for (let x = 1; x < width - 1; ++x) {
      let inside = true;
      for (let dy = -1; dy <= 1 && inside; ++dy) {
        for (let dx = -1; dx <= 1 && inside; ++dx) {
          if (isBackground(x + dx, y + dy)) inside = false;
          for (let k = 0; k < 3 && inside; ++k) {
            if (Math.abs(at(native, x + dx, y + dy, k) - at(native, x, y, k)) > step) inside = false;
          }
        }
      }
      if (!inside) continue;
      ++interior;
      let d = 0;
      for (let k = 0; k < 3; ++k) d = Math.max(d, Math.abs(at(native, x, y, k) - at(web, x, y, k)));
      if (d <= 2) ++within;
      max = Math.max(max, d);
    }
  }
  return {interior, within, fraction: interior ? within / interior : 0, max};
}

// Mean luminance-ish brightness and the x of the brightness centroid, for "which direction".
export function brightness(rgba, width, height) {
  let sum = 0, sx = 0;
  for (let i = 0; i < width * height; ++i) {
    const v = rgba[i * 4] + rgba[i * 4 + 1] + rgba[i * 4 + 2];
    sum += v;
    sx += v * (i % width);
  }
  return {mean: sum / (width * height * 3), centroidX: sum ? sx / sum : 0};
}

export function distinctColours(rgba) {
  const seen = new Set();
  for (let i = 0; i < rgba.length; i += 4) seen.add((rgba[i] << 16) | (rgba[i + 1] << 8) | rgba[i + 2]);
  return seen.size;
}

// The share of pixels unlike the top-left one (the background, or some sky).
export function coveredShare(rgba) {
  let differ = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    if (rgba[i] !== rgba[0] || rgba[i + 1] !== rgba[1] || rgba[i + 2] !== rgba[2]) ++differ;
  }
  return differ / (rgba.length / 4);
}

export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[Math.floor(sorted.length / 2)] : NaN;
}
