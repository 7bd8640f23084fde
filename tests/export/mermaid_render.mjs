// Renders a Mermaid file with the npm package mermaid in headless Chromium
// (Debian's, driven by playwright-core) and writes the SVG; a parse or render
// error exits 1 with mermaid's message.
// Usage: node mermaid_render.mjs NODE_MODULES FILE.mmd OUT.svg PROFILE-DIR
import { createRequire } from 'module';
import { readFileSync, writeFileSync } from 'fs';

const [modules, input, output, profile] = process.argv.slice(2);
const require = createRequire(modules + '/');
const { chromium } = require('playwright-core');
const text = readFileSync(input, 'utf8');

const context = await chromium.launchPersistentContext(profile, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu'],
});
let failed = false;
try {
  const page = await context.newPage();
  await page.setContent('<!doctype html><html><body></body></html>');
  await page.addScriptTag({ path: modules + '/mermaid/dist/mermaid.min.js' });
  const result = await page.evaluate(async (source) => {
    try {
      window.mermaid.initialize({ startOnLoad: false, securityLevel: 'strict' });
      await window.mermaid.parse(source); // throws on a syntax error
      const { svg } = await window.mermaid.render('chart', source);
      return { svg };
    } catch (e) {
      return { error: String(e && e.message ? e.message : e) };
    }
  }, text);
  if (result.error) {
    console.error(`${input}: mermaid: ${result.error}`);
    failed = true;
  } else {
    writeFileSync(output, result.svg);
  }
} finally {
  await context.close();
}
process.exit(failed ? 1 : 0);
