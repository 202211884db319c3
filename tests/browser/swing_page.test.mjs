// Opens a written swing.html from disk in headless Chromium, with every network request
// refused, and checks that it draws the model, that the scrubber moves the swing, and that at
// the impact it shows the impact readouts of results.json as printed.
//
// Usage: node swing_page.test.mjs OUT_DIR [SCREENSHOT.png]
// OUT_DIR holds swing.html and results.json (`swingsim simulate|optimize|compare --out`).
import { chromium } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import assert from 'node:assert/strict';

const [outDir, screenshot] = process.argv.slice(2);
if (!outDir) {
  console.error('usage: node swing_page.test.mjs OUT_DIR [SCREENSHOT.png]');
  process.exit(2);
}
const results = JSON.parse(readFileSync(resolve(outDir, 'results.json'), 'utf8'));
const pageUrl = pathToFileURL(resolve(outDir, 'swing.html')).href;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--disable-gpu',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    // WebGL without a GPU.
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
  ],
});
const failures = [];
try {
  const context = await browser.newContext({ viewport: { width: 1200, height: 800 }, offline: true });
  // The page must need nothing but itself: any request for something else fails the test.
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url === pageUrl || url.startsWith('blob:') || url.startsWith('data:')) return route.continue();
    failures.push(`request for ${url}`);
    return route.abort();
  });
  const page = await context.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error') failures.push(`console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => failures.push(`page error: ${e.message}`));
  await page.goto(pageUrl);
  await page.waitForSelector('body[data-ready=true]', { timeout: 30000 });

  // Pixels of the canvas that differ from the background, inside and outside `box`.
  const count = (box) =>
    page.evaluate((box) => {
      const view = document.getElementById('view');
      const copy = document.createElement('canvas');
      copy.width = view.width;
      copy.height = view.height;
      const ctx = copy.getContext('2d');
      ctx.drawImage(view, 0, 0);
      const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
      const bg = [0xdf, 0xe9, 0xf3];
      let inside = 0;
      let area = 0;
      let hash = 0;
      for (let y = 0; y < copy.height; y++) {
        for (let x = 0; x < copy.width; x++) {
          const i = 4 * (y * copy.width + x);
          const differs = Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]) > 30;
          hash = (hash * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) >>> 0;
          if (x >= box.left && x <= box.right && y >= box.top && y <= box.bottom) {
            area++;
            if (differs) inside++;
          }
        }
      }
      return { inside, area, hash, width: copy.width, height: copy.height };
    }, box);

  const box = await page.evaluate(() => window.swingPage.modelBox());
  const pad = 10;
  const region = { left: box.left - pad, top: box.top - pad, right: box.right + pad, bottom: box.bottom + pad };
  const first = await count(region);
  // The model is on the canvas: its box lies within it and is drawn on (limbs, shaft, head).
  assert.ok(box.right - box.left > 50 && box.bottom - box.top > 50, `model box ${JSON.stringify(box)}`);
  assert.ok(box.left >= 0 && box.top >= 0 && box.right <= first.width && box.bottom <= first.height, `model box ${JSON.stringify(box)} outside the canvas`);
  assert.ok(first.inside > 0.02 * first.area, `only ${first.inside} of ${first.area} pixels of the model's box drawn`);
  // The sky above the golfer (the canvas's top strip) is the background.
  const sky = await count({ left: 0, top: 0, right: first.width, bottom: 20 });
  assert.ok(sky.inside < 0.05 * sky.area, `the sky is drawn on: ${sky.inside} of ${sky.area}`);

  // The scrubber to each shaft's impact changes the frame and shows that shaft's impact
  // readouts as results.json has them, to the digits the page prints.
  const impacts = await page.evaluate(() => window.swingPage.impacts);
  assert.equal(impacts.length, results.length, 'one swing on the page per result');
  const digits = await page.evaluate(() => JSON.parse(document.getElementById('swing-scene').textContent).readout_digits);
  for (const [k, r] of results.entries()) {
    await page.evaluate((t) => {
      const s = document.getElementById('scrubber');
      s.value = String(window.swingPage.scrubberValue(t));
      s.dispatchEvent(new Event('input'));
    }, impacts[k]);
    const later = await count(region);
    assert.notEqual(later.hash, first.hash, 'the frame did not change');
    const shown = await page.evaluate((name) => {
      const row = document.getElementById(`readout-${name}`);
      return Object.fromEntries([...row.querySelectorAll('td')].map((td) => [td.dataset.readout, td.textContent]));
    }, r.shaft);
    const expect = {
      t: r.impact_time_s.toFixed(digits.t),
      speed: r.clubhead_speed_mps.toFixed(digits.speed),
      face: r.face_angle_deg.toFixed(digits.face),
    };
    for (const [key, value] of Object.entries(expect)) {
      assert.equal(shown[key], value, `${r.shaft}: ${key} at impact: page ${shown[key]}, results.json ${value}`);
    }
    // The tip deflection at the impact is at most the swing's largest.
    assert.ok(Number(shown.tip) <= 1e3 * r.max_tip_deflection_m + 0.05, `${r.shaft}: tip ${shown.tip} mm`);
    console.log(`${r.shaft}: impact readouts match results.json: ${JSON.stringify(shown)}`);
  }
  // Each shaft's toggle hides its swing and its readouts.
  if (results.length > 1) {
    const before = await count(region);
    const name = results[results.length - 1].shaft;
    await page.click(`#toggle-${name}`);
    assert.equal(await page.isHidden(`#readout-${name}`), true, `${name}'s readouts still shown`);
    assert.notEqual((await count(region)).hash, before.hash, `hiding ${name} did not change the frame`);
    await page.click(`#toggle-${name}`);
  }

  // Bend exaggeration and camera presets redraw without errors.
  await page.evaluate(() => {
    const b = document.getElementById('bend');
    b.value = '10';
    b.dispatchEvent(new Event('input'));
  });
  assert.equal(await page.textContent('#bend-label'), '×10');
  for (const name of ['down-the-line', 'above', 'face-on']) await page.click(`#camera-${name}`);
  await page.evaluate(() => {
    const b = document.getElementById('bend');
    b.value = '1';
    b.dispatchEvent(new Event('input'));
    window.swingPage.setTime(window.swingPage.impacts[0] - 0.03);
  });
  if (screenshot) await page.screenshot({ path: screenshot });
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(failures.join('\n'));
  process.exit(1);
}
console.log(`swing page OK: ${pageUrl}`);
