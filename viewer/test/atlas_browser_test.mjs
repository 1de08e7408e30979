// Opens the atlas page (taut atlas --page) in a real browser (Debian's chromium, headless) from
// disk: no console error, page error or network request; the 3D canvas is drawn; the panel shows
// the chosen type's figures, its contact map (struts, ticks on both axes) and its curvature plot;
// clicking another row shows that type; the page opened at #NAME shows NAME.
//   node atlas_browser_test.mjs ATLAS.html [--screenshots DIR]
// Exit 0 pass, 1 fail, 77 skip (no chromium).

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { check, finish, launchBrowser, pixelStatistics, watch } from './browser_support.mjs';

const args = process.argv.slice(2);
const shotsAt = args.indexOf('--screenshots');
const shotsDir = shotsAt >= 0 ? args.splice(shotsAt, 2)[1] : null;
const [pageFile] = args;
if (!pageFile) {
  console.error('usage: atlas_browser_test.mjs ATLAS.html [--screenshots DIR]');
  process.exit(2);
}
const drawn = (buffer) => pixelStatistics(buffer).away;
const browser = await launchBrowser();

const file = path.resolve(pageFile);
const url = pathToFileURL(file).href;
console.log(`# ${file} (${(fs.statSync(file).size / 1024).toFixed(0)} kB)`);
const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
const page = await context.newPage();
const pageErrors = watch(page, url);

async function open(at) {
  await page.goto(url + at, { waitUntil: 'load' });
  return page.waitForFunction(() => document.body.dataset.atlas === 'ready', null, { timeout: 60000 })
    .then(() => true, () => false);
}

check(await open(''), 'the atlas page started');
await page.waitForTimeout(800);
const rows = await page.locator('#taut-atlas-table tr[data-index]').count();
check(rows > 0, `${rows} rows in the table`);
const canvas = page.locator('#taut-view canvas');
const first = drawn(await canvas.screenshot());
check(first > 0.03, `the 3D canvas is drawn (${(100 * first).toFixed(1)} %)`);
const title = await page.locator('#taut-atlas-title').textContent();
const firstName = await page.locator('#taut-atlas-table tr[data-index="0"] td').first().textContent();
check(title === firstName, `the panel shows the first row (${title})`);
const figures = await page.locator('#taut-atlas-figures dd').allTextContents();
check(figures.length >= 8, `${figures.length} figures in the panel`);
const strutDots = await page.locator('#taut-atlas-contacts svg circle.strut').count();
check(strutDots > 0, `the contact map has ${strutDots} strut marks`);
for (const plot of ['#taut-atlas-contacts', '#taut-atlas-curvature']) {
  const x = await page.locator(`${plot} svg text.tick.x`).count();
  const y = await page.locator(`${plot} svg text.tick.y`).count();
  check(x >= 3 && y >= 3, `${plot}: tick labels on both axes (${x}, ${y})`);
}
check((await page.locator('#taut-atlas-curvature svg path').count()) === 1, 'the curvature plot has its curve');
if (shotsDir) {
  fs.mkdirSync(shotsDir, { recursive: true });
  await page.screenshot({ path: path.join(shotsDir, 'atlas.png'), fullPage: false });
}
// Another row: the panel follows.
if (rows > 1) {
  const last = page.locator(`#taut-atlas-table tr[data-index="${rows - 1}"]`);
  const lastName = await last.locator('td').first().textContent();
  await last.click();
  await page.waitForTimeout(500);
  check((await page.locator('#taut-atlas-title').textContent()) === lastName, `a click shows ${lastName}`);
  check(drawn(await canvas.screenshot()) > 0.03, 'its 3D canvas is drawn');
  // Opened at #NAME: that type.
  check(await open('#' + encodeURIComponent(lastName)), 'the page opened at #NAME');
  check((await page.locator('#taut-atlas-title').textContent()) === lastName, `#${lastName} shows ${lastName}`);
}
// Struts off and on.
await page.locator('#taut-struts').click();
await page.locator('#taut-struts').click();
pageErrors();
await context.close();
await browser.close();
finish();
