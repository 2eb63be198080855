// Opens a page with neatfx's live WebGL 2 preview (web/preview.js) in Debian's chromium-headless-shell
// (SwiftShader's software WebGL 2), driven by puppeteer-core, and checks it. Reusable on any URL: a
// page of `neatfx export webgl` (served here with --serve) or the gallery server's /effects/ID.
//
//   node check_preview.mjs [--serve DIR] [--link HREF]... URL
//     The preview runs with no WebGL, shader or page error in the console; its canvas has lit
//     pixels, which change between two frames WAIT_MS apart; every --link HREF (a lineage or
//     child link, e.g. /effects/ID) is on the page.
//   node check_preview.mjs [--serve DIR] --still T --reference PNG_URL... URL
//     The page's still frame at T seconds (URL?t=T) and PNGs of the same size (neatfx render
//     --warmup T): prints the mean colour of the lit pixels and their boxes for each, as JSON; with
//     more than one reference (the render, then the same with other seeds) it also checks that the
//     page is about as close to the first as the other seeds are (compare(), below);
//     --save FILE writes the page's still frame as a PNG.
// With --serve DIR, a static server on 127.0.0.1 serves DIR and URL (and PNG_URL) are paths in it.
// Exit 0 when every check passed, 1 when one failed (each failure printed), 2 when the browser
// could not be run.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

// puppeteer-core, installed once for the tests by scripts/setup (npm ci in tests/export/godot4).
const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '..', 'export', 'godot4', 'package.json'));
const puppeteer = require('puppeteer-core');

const START_MS = 60000;  // page load, shader compile and the first frame on a software renderer
const WAIT_MS = 1500;    // between the two frames compared
const LIT = 24;          // a pixel is lit when its largest channel is at least this (background: 5, 5, 10)

function die(message) {
  console.error('check_preview: ' + message);
  process.exit(2);
}

const args = process.argv.slice(2);
let serveDir = null, still = null, save = null, url = null;
const links = [], references = [];
for (let i = 0; i < args.length; ++i) {
  const a = args[i];
  if (a === '--serve') serveDir = args[++i];
  else if (a === '--link') links.push(args[++i]);
  else if (a === '--still') still = Number(args[++i]);
  else if (a === '--reference') references.push(args[++i]);
  else if (a === '--save') save = args[++i];
  else if (url === null) url = a;
  else die('unexpected argument ' + a);
}
if (url === null) die('no URL given');
if (still !== null && (!Number.isFinite(still) || references.length === 0)) die('--still needs a time and --reference');
const chromium = '/usr/bin/chromium-headless-shell';
if (!fs.existsSync(chromium)) die(chromium + ' is missing (scripts/setup installs chromium-headless-shell)');

const types = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.png': 'image/png' };
let server = null;
if (serveDir !== null) {
  const root = path.resolve(serveDir);
  server = http.createServer((req, res) => {
    const name = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    const file = path.resolve(root, '.' + (name.endsWith('/') ? name + 'index.html' : name));
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const base = 'http://127.0.0.1:' + server.address().port;
  url = new URL(url, base).href;
  references.forEach((r, k) => { references[k] = new URL(r, base).href; });
}

// In the page: the lit pixels of an image source (the preview canvas, or a loaded PNG): how many,
// their mean colour (0..255), their bounding box (x0, y0, x1, y1 inclusive) and the box between the
// 2nd and 98th percentiles of their x and y (a few strays do not move it), and a hash of the pixels.
const measure = (source, lit) => {
  const c = document.createElement('canvas');
  c.width = source.width;
  c.height = source.height;
  const g = c.getContext('2d');
  g.drawImage(source, 0, 0);
  const px = g.getImageData(0, 0, c.width, c.height).data;
  let n = 0, r = 0, gr = 0, b = 0, x0 = c.width, y0 = c.height, x1 = -1, y1 = -1, hash = 0;
  const xs = [], ys = [];
  for (let i = 0; i < px.length; i += 4) {
    hash = (Math.imul(hash, 31) + px[i] + 7 * px[i + 1] + 13 * px[i + 2]) | 0;
    if (Math.max(px[i], px[i + 1], px[i + 2]) < lit) continue;
    const x = (i / 4) % c.width, y = Math.floor(i / 4 / c.width);
    ++n; r += px[i]; gr += px[i + 1]; b += px[i + 2];
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    xs.push(x); ys.push(y);
  }
  const cut = (v, q) => (v.length ? v.sort((u, w) => u - w)[Math.floor(q * (v.length - 1))] : -1);
  const inner = [cut(xs, 0.02), cut(ys, 0.02), cut(xs, 0.98), cut(ys, 0.98)];
  return { width: c.width, height: c.height, lit: n, mean: n ? [r / n, gr / n, b / n] : [0, 0, 0],
           box: [x0, y0, x1, y1], inner, hash };
};

// The page's still against neatfx render's frame `ref`, judged by how far `others` (the same render
// with other seeds) are from `ref`: the page makes its own spawn draws, so it can match only in
// distribution. Each channel of the lit pixels' mean colour and each edge of their 2-98% box may
// differ from `ref` by twice the most any other seed does, and at least COLOUR_FLOOR (of 0..255) or
// BOX_FLOOR of the image's side. Returns the failures.
const COLOUR_FLOOR = 4, BOX_FLOOR = 0.03;
function compare(page, ref, others) {
  const out = [];
  if (page.width !== ref.width || page.height !== ref.height)
    return ['the page is ' + page.width + 'x' + page.height + ', the render ' + ref.width + 'x' + ref.height];
  if (page.lit === 0 || ref.lit === 0) return ['no lit pixels (page ' + page.lit + ', render ' + ref.lit + ')'];
  const check = (what, get, floor) => {
    const d = Math.abs(get(page) - get(ref));
    const seeds = Math.max(...others.map((o) => Math.abs(get(o) - get(ref))));
    const allowed = Math.max(floor, 2 * seeds);
    console.log('  ' + what + ': page ' + get(page).toFixed(1) + ', render ' + get(ref).toFixed(1) + ', other seeds up to ' +
                seeds.toFixed(1) + ' away; page ' + d.toFixed(1) + ' away, allowed ' + allowed.toFixed(1));
    if (d > allowed) out.push(what + ': the page is ' + d.toFixed(1) + ' from the render, more than ' + allowed.toFixed(1));
  };
  ['R', 'G', 'B'].forEach((ch, k) => check('mean ' + ch, (x) => x.mean[k], COLOUR_FLOOR));
  ['x0', 'y0', 'x1', 'y1'].forEach((e, k) => check('box ' + e, (x) => x.inner[k], BOX_FLOOR * (k % 2 ? ref.height : ref.width)));
  return out;
}

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'neatfx-preview-'));
const failures = [];
let browser = null, exitCode = 0;
try {
  browser = await puppeteer.launch({
    executablePath: chromium, headless: 'shell', userDataDir: profile,
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--no-first-run',
           '--disable-gpu-sandbox', '--mute-audio'],
  });
  const page = await browser.newPage();
  const messages = [];
  page.on('console', (m) => messages.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => messages.push({ type: 'error', text: 'page error: ' + e.message }));
  page.on('requestfailed', (r) => messages.push({ type: 'error', text: 'request failed: ' + r.url() }));
  const target = still === null ? url : url + (url.includes('?') ? '&' : '?') + 't=' + still;
  const response = await page.goto(target, { waitUntil: 'load' });
  if (!response || !response.ok()) failures.push(target + ': HTTP ' + (response ? response.status() : 'no answer'));
  const want = still === null ? 'running' : 'still';
  try {
    await page.waitForFunction((w) => {
      const c = document.querySelector('canvas[data-preview]');
      return c && (c.dataset.state === w || c.dataset.state === 'error');
    }, { timeout: START_MS, polling: 100 }, want);
  } catch {
    failures.push('the preview did not reach "' + want + '" in ' + START_MS / 1000 + ' s');
  }
  const state = await page.evaluate(() => document.querySelector('canvas[data-preview]')?.dataset.state ?? 'no canvas');
  if (state !== want) failures.push('the preview is "' + state + '", not "' + want + '"');
  if (failures.length === 0 && still === null) {
    await page.evaluate(() => new Promise((r) => setTimeout(r, 500)));  // a few steps in
    const a = await page.evaluate(measure, await page.$('canvas[data-preview]'), LIT);
    await page.evaluate((ms) => new Promise((r) => setTimeout(r, ms)), WAIT_MS);
    const b = await page.evaluate(measure, await page.$('canvas[data-preview]'), LIT);
    const steps = await page.evaluate(() => Number(document.querySelector('canvas[data-preview]').dataset.steps));
    console.log(JSON.stringify({ first: a, second: b, steps }));
    if (a.lit === 0 || b.lit === 0) failures.push('no lit pixels (' + a.lit + ', then ' + b.lit + ')');
    if (a.hash === b.hash) failures.push('the two frames ' + WAIT_MS + ' ms apart are the same');
    for (const href of links) {
      const found = await page.evaluate((h) => [...document.querySelectorAll('a')].some((x) => x.getAttribute('href') === h), href);
      if (!found) failures.push('no link to ' + href);
    }
  }
  if (failures.length === 0 && still !== null) {
    const pageStats = await page.evaluate(measure, await page.$('canvas[data-preview]'), LIT);
    const refStats = [];
    for (const r of references) {
      refStats.push(await page.evaluate(async (src, lit, m) => {
        const img = new Image();
        img.src = src;
        await img.decode();
        return eval('(' + m + ')')(img, lit);  // the same measure, in the page
      }, r, LIT, measure.toString()));
    }
    console.log(JSON.stringify({ page: pageStats, references: refStats }));
    if (refStats.length >= 2) failures.push(...compare(pageStats, refStats[0], refStats.slice(1)));
    if (save !== null) {  // the still frame as a PNG, to look at
      const png = await page.evaluate(() => document.querySelector('canvas[data-preview]').toDataURL('image/png'));
      fs.writeFileSync(save, Buffer.from(png.split(',')[1], 'base64'));
    }
  }
  const bad = messages.filter((m) => m.type === 'error' || /WebGL|GL_INVALID|shader/i.test(m.text));
  for (const m of bad) failures.push('console ' + m.type + ': ' + m.text);
} catch (e) {
  console.error('check_preview: ' + e.message);
  exitCode = 2;
} finally {
  if (browser) await browser.close().catch(() => {});
  if (server) server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
for (const f of failures) console.log('FAIL: ' + f);
process.exit(exitCode || (failures.length ? 1 : 0));
