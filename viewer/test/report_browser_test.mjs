// Opens taut HTML reports in a real browser (Debian's chromium, headless) from disk and fails on
// any console error, page error or network request; checks from a screenshot that the 3D canvas
// is not blank; drives the controls (struts, colour, surface, player).
//   node report_browser_test.mjs REPORT.html... [--screenshots DIR]
// Exit 0 pass, 1 fail, 77 skip (no chromium).

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { check, finish, launchBrowser, pixelStatistics, redPixels, watch } from './browser_support.mjs';

const args = process.argv.slice(2);
const shotsAt = args.indexOf('--screenshots');
const shotsDir = shotsAt >= 0 ? args.splice(shotsAt, 2)[1] : null;
const reports = args;
if (reports.length === 0) {
  console.error('usage: report_browser_test.mjs REPORT.html... [--screenshots DIR]');
  process.exit(2);
}
const browser = await launchBrowser();

for (const report of reports) {
  const file = path.resolve(report);
  const url = pathToFileURL(file).href;
  console.log(`# ${file} (${(fs.statSync(file).size / 1024).toFixed(0)} kB)`);
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
  const page = await context.newPage();
  const reportErrors = watch(page, url);
  await page.goto(url, { waitUntil: 'load' });
  const ready = await page.waitForFunction(() => document.body.dataset.viewer === 'ready', null, { timeout: 60000 })
    .then(() => true, () => false);
  check(ready, 'the viewer started');
  await page.waitForTimeout(800);
  const canvas = page.locator('#taut-view canvas');
  check((await canvas.count()) === 1, 'one 3D canvas');
  const shot = await canvas.screenshot();
  const stats = pixelStatistics(shot, [0xf7, 0xf7, 0xf4]);
  console.log(`     canvas ${stats.width}x${stats.height}: ${(100 * stats.away).toFixed(1)}% drawn, ${stats.colours} colours`);
  check(stats.away > 0.03 && stats.colours > 20, 'the 3D canvas is not blank');
  if (shotsDir) {
    fs.mkdirSync(shotsDir, { recursive: true });
    const name = path.basename(file) === 'report.html' ? path.basename(path.dirname(file)) : path.basename(file, '.html');
    fs.writeFileSync(path.join(shotsDir, name + '.png'), shot);
  }
  // Drive the controls: every enabled checkbox off and on, the player to its first frame and back.
  for (const id of ['#taut-struts', '#taut-colour', '#taut-surface']) {
    const box = page.locator(id);
    if (await box.isEnabled()) { await box.click(); await box.click(); }
  }
  const frames = Number(await page.locator('#taut-frame').getAttribute('max'));
  if (frames > 0) {
    await page.locator('#taut-frame').fill('0');
    await page.waitForTimeout(200);
    const first = pixelStatistics(await canvas.screenshot(), [0xf7, 0xf7, 0xf4]);
    check(first.away > 0.01, `the player shows frame 0 of ${frames}`);
    await page.locator('#taut-play').click();
    await page.waitForTimeout(500);
    await page.locator('#taut-play').click();
  }
  if (frames > 0) {  // back to the final curve: its legend and struts
    await page.locator('#taut-frame').fill(String(frames));
    await page.waitForTimeout(200);
  }
  const legend = page.locator('#taut-legend');
  const legendShown = (await legend.count()) === 1 && (await legend.evaluate((e) => getComputedStyle(e).visibility)) === 'visible';
  const legendText = legendShown ? await legend.textContent() : '';
  const kind = await page.evaluate(() => JSON.parse(document.getElementById('taut-data').textContent).kind);
  if (kind === 'tighten') check(!(await page.locator('#taut-surface').isVisible()), 'no surface control on a run without a surface');
  if (kind === 'tighten') check(legendShown && /thickness \/ MinRad/.test(legendText), 'the tube\'s colour legend');
  // Struts on: red strut lines drawn over the (opaque) tube.
  if (kind === 'tighten' && (await page.locator('#taut-struts').isEnabled())) {
    await page.locator('#taut-struts').uncheck();
    await page.waitForTimeout(200);
    const off = redPixels(await canvas.screenshot());
    await page.locator('#taut-struts').check();
    await page.waitForTimeout(200);
    const on = redPixels(await canvas.screenshot());
    check(on > off + 50, `toggling struts shows struts (${off} -> ${on} red pixels)`);
  }
  const svgs = await page.locator('figure svg').count();
  check(svgs >= 2, `${svgs} plots`);
  check((await page.locator('table.summary tr').count()) > 5, 'the summary table');
  reportErrors();
  await context.close();
}
await browser.close();
finish();
