// Loads a replay page in headless Chromium and checks it as a user would use it:
//   node page_test.js PAGE CHROMIUM STEP "EXPECTED_BURNING_IDS" SCREENSHOT
// Exit 0 when every check passed, 1 with the failed checks listed.
'use strict';
const puppeteer = require('puppeteer-core');
const path = require('path');

const [page_file, chromium, stepArg, expectedArg, shot] = process.argv.slice(2);
const step = Number(stepArg);
const expected = expectedArg.trim() === '' ? [] : expectedArg.trim().split(/\s+/).map(Number).sort((a, b) => a - b);
const failures = [];
const check = (ok, what) => { console.log((ok ? 'ok   ' : 'FAIL ') + what); if (!ok) failures.push(what); };

(async () => {
  const browser = await puppeteer.launch({
    executablePath: chromium, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run'],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 900 });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const requests = [];
    page.on('request', (r) => { if (!r.url().startsWith('file://') && !r.url().startsWith('data:')) requests.push(r.url()); });
    await page.goto('file://' + path.resolve(page_file), { waitUntil: 'load' });
    await page.waitForFunction(() => window.replay !== undefined, { timeout: 10000 });
    check(errors.length === 0, 'no console error on load' + (errors.length ? ': ' + errors.join(' | ') : ''));
    check(requests.length === 0, 'no network request' + (requests.length ? ': ' + requests.join(' ') : ''));
    check(await page.$eval('#error', (e) => e.hidden), 'no error banner');

    // The slider, as a user moves it.
    await page.$eval('#slider', (s, v) => { s.value = v; s.dispatchEvent(new Event('input', { bubbles: true })); }, step);
    check(await page.evaluate(() => window.replay.step()) === step, `slider moves to step ${step}`);
    check(await page.$eval('#step', (e) => e.textContent) === String(step), `the step label says ${step}`);
    const drawn = await page.evaluate(() => window.replay.burningDrawn());
    check(JSON.stringify(drawn) === JSON.stringify(expected),
      `the buildings drawn burning at step ${step} are the kernel's: drawn [${drawn}] expected [${expected}]`);
    check(expected.length > 0, 'some building burns at that step (the check is not vacuous)');
    const unclassed = await page.evaluate(() => [...document.querySelectorAll('#buildings path')]
      .filter((e) => !/(^| )f[0-8]( |$)/.test(e.getAttribute('class'))).map((e) => e.getAttribute('data-id')));
    check(unclassed.length === 0, 'every building (refuges and the station too) has its fieryness colour' +
      (unclassed.length ? ': not ' + unclassed.join(' ') : ''));
    const special = await page.evaluate(() => [document.querySelectorAll('#buildings path.refuge').length,
      document.querySelectorAll('#buildings path.station').length, document.querySelectorAll('#roads path.hydrant').length]);
    check(JSON.stringify(special) === '[2,1,1]', `the 2 refuges, the fire station and the hydrant are marked: ${special}`);

    // Keyboard.
    await page.keyboard.press('ArrowRight');
    check(await page.evaluate(() => window.replay.step()) === step + 1, 'right arrow steps forward');
    await page.keyboard.press('ArrowLeft');
    check(await page.evaluate(() => window.replay.step()) === step, 'left arrow steps back');
    check(JSON.stringify(await page.evaluate(() => window.replay.burningDrawn())) === JSON.stringify(expected),
      'stepping forward and back draws the same fires');

    // Click a burning building, then a brigade: the details panel names them.
    if (expected.length) {
      await page.$eval(`#buildings path[data-id="${expected[0]}"]`, (e) => e.dispatchEvent(new MouseEvent('click', { bubbles: true })));
      const details = await page.$eval('#details', (e) => e.textContent);
      check(details.includes(String(expected[0])) && /fieryness\s*[123] /.test(details) && details.includes('temperature'),
        `clicking building ${expected[0]} shows its id, fieryness and temperature: "${details.slice(0, 120)}"`);
    }
    const agent = await page.$('#agents circle.fb');
    check(agent !== null, 'brigades are drawn');
    if (agent) {
      await agent.evaluate((e) => e.dispatchEvent(new MouseEvent('click', { bubbles: true })));
      const details = await page.$eval('#details', (e) => e.textContent);
      check(details.includes('fire brigade') && details.includes('water'), `clicking a brigade shows its water: "${details.slice(0, 120)}"`);
    }
    check(await page.$eval('#chart polyline.curve', (e) => e.getAttribute('points').split(' ').length) > 10, 'the score curve is drawn');

    // Play for a moment: the step advances.
    await page.click('#play');
    await new Promise((r) => setTimeout(r, 700));
    await page.click('#play');
    check(await page.evaluate(() => window.replay.step()) > step, 'play advances the step');

    // A screenshot that is not blank: many colours in it.
    await page.evaluate((s) => window.replay.goTo(s), step);
    await page.screenshot({ path: shot });
    const png = require('fs').readFileSync(shot).toString('base64');
    const probe = await browser.newPage();
    await probe.setContent(`<img id="i" src="data:image/png;base64,${png}">`);
    await probe.waitForFunction(() => document.getElementById('i').complete);
    const colours = await probe.evaluate(() => {
      const img = document.getElementById('i');
      const c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set();
      for (let i = 0; i < d.length; i += 4 * 7) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return seen.size;
    });
    check(colours > 20, `the screenshot is not blank (${colours} colours)`);
    await probe.close();
    await page.bringToFront();  // a background tab gets no animation frames

    // Frames per second of stepping through the whole game (printed, not asserted: machines differ).
    const fps = await page.evaluate(() => window.replay.measureFps());
    const cost = await page.evaluate(() => window.replay.measureStepCost());
    console.log(`info stepping through ${await page.evaluate(() => window.replay.steps)} steps: ${fps.toFixed(1)} frames/s ` +
      `with animation frames; ${cost.toFixed(2)} ms of page work per step (${(1000 / cost).toFixed(0)} steps/s)`);
    check(errors.length === 0, 'no console error after use' + (errors.length ? ': ' + errors.join(' | ') : ''));
  } finally {
    await browser.close();
  }
  if (failures.length) { console.log(`${failures.length} check(s) failed`); process.exit(1); }
  console.log('all checks passed');
})().catch((e) => { console.log('FAIL ' + (e.stack || e)); process.exit(1); });
