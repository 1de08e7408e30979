// What the browser tests of taut's pages share: the headless chromium (Debian's; skip with exit
// 77 without it), the checks and their count, pixel statistics of screenshots.

import fs from 'node:fs';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

// Debian's chromium, headless with a software GL; exits 77 (skip) where it is not installed.
export async function launchBrowser() {
  const executable = process.env.TAUT_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(executable)) {
    console.log(`SKIP: no browser at ${executable} (scripts/install-deps.sh installs Debian's chromium)`);
    process.exit(77);
  }
  return chromium.launch({
    executablePath: executable,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
}

let failures = 0;
export function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}
// PASS or the number of failed checks; the exit code.
export function finish() {
  console.log(failures === 0 ? 'PASS' : `${failures} checks failed`);
  process.exit(failures === 0 ? 0 : 1);
}

// The fraction of a PNG's pixels away from the background colour, and its number of distinct
// (quantised) colours.
export function pixelStatistics(buffer, background = [0xf7, 0xf7, 0xf4]) {
  const png = PNG.sync.read(buffer);
  let away = 0;
  const colours = new Set();
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]) > 24) ++away;
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  return { width: png.width, height: png.height, away: away / (png.width * png.height), colours: colours.size };
}

// Pixels of the struts' red (0xc0392b) in a PNG.
export function redPixels(buffer) {
  const png = PNG.sync.read(buffer);
  let red = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (r > 150 && g < 90 && b < 80) ++red;
  }
  return red;
}

// Collects a page's console errors, page errors and requests other than its own file and data: URLs.
export function watch(page, ownUrl) {
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('request', (r) => { if (!r.url().startsWith(ownUrl) && !r.url().startsWith('data:')) requests.push(r.url()); });
  return () => {
    for (const e of errors) console.log(`     ${e}`);
    check(errors.length === 0, 'no console or page errors');
    for (const r of requests) console.log(`     request: ${r}`);
    check(requests.length === 0, 'no network requests');
  };
}
