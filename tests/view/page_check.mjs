// SPDX-License-Identifier: MIT
// Loads fdisim's view page (a live server's URL or a report.html file) in headless Chromium
// (Debian's /usr/bin/chromium, driven by playwright-core) and checks what the page says about
// itself on <body> (app/view/web/view.js): data-plots, data-last-step, data-state.
//   node page_check.mjs URL --min-plots N [--advance] [--screenshot FILE [--settle S]
//     [--width PX]] [--expect TEXT] [--timeout S]
// --advance: the last plotted step must grow while the page is open (a live run).
// Exit 0 when every check holds; 1 with the reason otherwise. Every wait is bounded.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../app/view/web/package.json'));
const { chromium } = require('playwright-core');

const args = process.argv.slice(2);
const url = args[0];
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const minPlots = Number(opt('--min-plots', '1'));
const advance = args.includes('--advance');
const screenshot = opt('--screenshot', '');
const timeoutMs = Number(opt('--timeout', '30')) * 1000;
const settleMs = Number(opt('--settle', '0')) * 1000;  // wait before the screenshot
const width = Number(opt('--width', '1360'));
const expectText = opt('--expect', '');  // text the page must show (e.g. a legend entry)

const fail = (why) => { console.error(`page_check: FAIL: ${why}`); process.exitCode = 1; };
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox'] });
const errors = [];
try {
  const page = await browser.newPage({ viewport: { width, height: 1000 } });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') console.log(`page_check: console ${m.type()}: ${m.text()}`); });
  await page.goto(url, { timeout: timeoutMs });
  const body = () => page.evaluate(() => ({ ...document.body.dataset }));
  await page.waitForFunction((n) => Number(document.body.dataset.plots) >= n && Number(document.body.dataset.lastStep) >= 0,
    minPlots, { timeout: timeoutMs });
  const first = await body();
  console.log(`page_check: first look: ${JSON.stringify(first)}`);
  if (advance) {
    if (!['loading', 'running'].includes(first.state)) throw new Error(`the run is ${first.state} already: nothing can advance`);
    const step0 = Number(first.lastStep);
    await page.waitForFunction((s) => Number(document.body.dataset.lastStep) > s, step0, { timeout: timeoutMs });
    const later = await body();
    console.log(`page_check: advanced: ${JSON.stringify(later)}`);
  }
  // Every chart has drawn something: a canvas with non-blank pixels.
  const blank = await page.evaluate(() => {
    let n = 0;
    for (const c of document.querySelectorAll('.plot canvas')) {
      if (c.offsetParent === null) continue;  // hidden (no live history of a finished run)
      const ctx = c.getContext('2d');
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let ink = 0;
      for (let i = 3; i < d.length; i += 16) if (d[i] > 0) ++ink;
      if (ink === 0) ++n;
    }
    return n;
  });
  if (blank > 0) fail(`${blank} chart(s) drew nothing`);
  if (expectText && !(await page.evaluate((t) => document.body.innerText.includes(t), expectText))) {
    fail(`the page does not show "${expectText}"`);
  }
  if (settleMs > 0) await page.waitForTimeout(settleMs);
  if (screenshot) await page.screenshot({ path: screenshot, fullPage: true });
  if (errors.length) fail(`page errors: ${errors.join('; ')}`);
  const last = await body();
  console.log(`page_check: ${process.exitCode ? 'failed' : 'ok'}: ${JSON.stringify(last)}`);
} catch (e) {
  fail(String(e) + (errors.length ? ` (page errors: ${errors.join('; ')})` : ''));
} finally {
  await browser.close();
}
