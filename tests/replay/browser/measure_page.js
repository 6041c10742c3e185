// Measures a replay page in headless Chromium (not a test: prints, asserts nothing):
//   node measure_page.js PAGE [CHROMIUM]
// load time, frames per second stepping with animation frames, and the page's own work per step.
'use strict';
const puppeteer = require('puppeteer-core');
const path = require('path');

(async () => {
  const [file, chromium = process.env.CHROMIUM || '/usr/bin/chromium'] = process.argv.slice(2);
  const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 900 });
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    const t0 = Date.now();
    await page.goto('file://' + path.resolve(file), { waitUntil: 'load' });
    await page.waitForFunction(() => window.replay !== undefined);
    const loadMs = Date.now() - t0;
    const steps = await page.evaluate(() => window.replay.steps);
    const fps = [];
    for (let i = 0; i < 3; i++) fps.push(await page.evaluate(() => window.replay.measureFps()));
    const cost = await page.evaluate(() => window.replay.measureStepCost());
    console.log(`${path.basename(file)}: ${steps} steps, load ${loadMs} ms, ` +
      `animation-frame stepping ${fps.map((f) => f.toFixed(1)).join(' / ')} frames/s, ` +
      `page work ${cost.toFixed(2)} ms per step, ${errors.length} console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  } finally {
    await browser.close();
  }
})().catch((e) => { console.error(e); process.exit(1); });
