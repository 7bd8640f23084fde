// First paint of a replay page in headless Chromium (Debian's, driven by
// playwright-core): first-contentful-paint, and when the page's script has
// drawn the first frame (body[data-tick] set), in ms from navigation start,
// over fresh browser pages. Prints the figures; a bench, not a test.
//   node bench/replay_paint.mjs NODE_MODULES PAGE.html [RUNS]
import fs from 'fs';
import path from 'path';
import { createRequire } from 'module';

const [, , modules, file, runsArg] = process.argv;
if (!modules || !file) { console.error('usage: node replay_paint.mjs NODE_MODULES PAGE.html [RUNS]'); process.exit(2); }
if (!fs.existsSync(path.join(modules, 'playwright-core'))) { console.error(`no playwright-core in ${modules}: run ./setup.sh test`); process.exit(2); }
const { chromium } = createRequire(path.join(modules, '/'))('playwright-core');
const runs = Number(runsArg || 10), url = 'file://' + path.resolve(file);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
const fcp = [], drawn = [];
for (let k = 0; k < runs; ++k) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.tick !== undefined &&
    performance.getEntriesByName('first-contentful-paint').length > 0);
  const [p, d] = await page.evaluate(() => [performance.getEntriesByName('first-contentful-paint')[0].startTime,
    performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd]);
  fcp.push(p); drawn.push(d);
  await context.close();
}
await browser.close();
const stats = v => { const s = [...v].sort((a, b) => a - b); return `median ${s[s.length >> 1].toFixed(0)} ms, min ${s[0].toFixed(0)}, max ${s[s.length - 1].toFixed(0)}`; };
console.log(`${file}: ${fs.statSync(file).size} bytes, ${runs} loads`);
console.log(`  first-contentful-paint  ${stats(fcp)}`);
console.log(`  script done (DOMContentLoaded end)  ${stats(drawn)}`);
