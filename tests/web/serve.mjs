// SPDX-License-Identifier: MIT
// make serve-web: the page's folder on 127.0.0.1, sending the gzipped copies `make web` writes
// beside each file to a browser that accepts them (tests/web/support.mjs, docs/web.md).
//   node tests/web/serve.mjs WEB_DIR PORT
import {resolve} from 'node:path';
import {serve} from './support.mjs';

const [webDir, port = '8000'] = process.argv.slice(2);
const {url} = await serve(resolve(webDir), Number(port));
console.log(`shadelab: open ${url} (Ctrl+C stops)`);
