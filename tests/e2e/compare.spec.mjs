// Compare and blend (docs/blend.md, the page): two more horses added to the demo's JONES are
// overlaid over a normalised stride and in their stride harmonics, with a legend naming the
// three animals, and walk side by side; the blend of the first two walks as a model alone on
// JONES's proportions, shares and exports.
import { loadavg } from 'node:os';
import { test, expect, ready, analyses, nextAnalysis, walkFrames, dataFile } from './fixtures.mjs';

test('three horses overlaid, and their blend walks, shares and exports', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const pixels = (id) => page.evaluate((i) => document.getElementById(i).toDataURL(), id);
  const blank = await pixels('compare-chart');
  const blankSpectrum = await pixels('compare-spectrum');
  await page.setInputFiles('#compare-input', [
    dataFile('niknejad-dlc-horse/20210201_cojac_walk_44_1612197647308.csv'),
    dataFile('niknejad-dlc-horse/20210315_bob_walk_71_1615833744276.csv'),
  ]);
  await expect(page.locator('#compare-legend li')).toHaveText(['JONES', 'cojac', 'bob']);
  // The angles: 4 legs x 3, and the neck and head's 2.
  expect(await page.locator('#compare-signal option').count()).toBe(14);
  const drawn = await page.evaluate(() => document.getElementById('compare-chart').toDataURL());
  expect(drawn).not.toBe(blank);
  expect(await pixels('compare-spectrum')).not.toBe(blankSpectrum);
  // Three walks side by side, each named, each moving.
  await expect(page.locator('#compare-walks figcaption')).toHaveText(['JONES', 'cojac', 'bob']);
  const walkPixels = () => page.evaluate(() => [...document.querySelectorAll('#compare-walks canvas')].map((c) => c.toDataURL()));
  const first = await walkPixels();
  await page.waitForTimeout(300);
  const later = await walkPixels();
  for (let i = 0; i < 3; i++) expect(later[i], `walk ${i} moves`).not.toBe(first[i]);
  // Another signal draws another chart.
  await page.selectOption('#compare-signal', { index: 4 });
  expect(await page.evaluate(() => document.getElementById('compare-chart').toDataURL())).not.toBe(drawn);
  await page.locator('#compare').scrollIntoViewIfNeeded();
  await shots.of('#compare', 'overlay-of-three-horses');

  // The blend of JONES and cojac, half and half.
  await expect(page.locator('#blend-walk')).toBeEnabled();
  await page.locator('#blend-weight').fill('50');
  const before = await analyses(page);
  await page.click('#blend-walk');
  await nextAnalysis(page, before);
  expect(await page.evaluate(() => document.documentElement.dataset.mode)).toBe('model');
  await expect(page.locator('#compare-status')).toHaveText(/a blend of JONES \(50 %\) and cojac \(50 %\) on JONES's proportions/);
  // On JONES's rig: the page does not say the proportions are default.
  await expect(page.locator('#walk')).not.toContainText('Proportions are default');
  const frames = await walkFrames(page);
  await page.waitForFunction((n) => Number(document.documentElement.dataset.walkFrames || 0) > n + 5, frames);
  // It shares: the address carries it.
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  // It exports: the model JSON downloads with the blend's stride.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const json = JSON.parse(await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8')));
  expect(json.signals.length).toBe(22);
  await page.locator('#walk').scrollIntoViewIfNeeded();
  await page.screenshot({ path: shots.path('blend-of-jones-and-cojac') });
  // The same blend at another stride frequency: its stride lasts 1.5 times as long.
  await page.locator('#blend-stride-scale').fill('1.5');
  const again = await analyses(page);
  await page.click('#blend-walk');
  await nextAnalysis(page, again);
  await expect(page.locator('#compare-status')).toHaveText(/its stride 1.5 times as long/);
  const [slow] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const slowJson = JSON.parse(await (await slow.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8')));
  expect(Math.abs(slowJson.fps * 1.5 - json.fps)).toBeLessThan(1e-9);
  // The compare panel keeps the three horses after the blend is shown.
  await expect(page.locator('#compare-legend li')).toHaveCount(3);
});

test('a model file added to the compare panel walks beside the page\'s animal; a bad one leaves the panel as it was', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  // The demo's own model, exported as JSON, comes back as a second animal.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const model = (await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b))).toString('utf8');
  await page.setInputFiles('#compare-input', { name: 'jones-model.json', mimeType: 'application/json', buffer: Buffer.from(model) });
  await expect(page.locator('#compare-legend li')).toHaveText(['JONES', 'jones-model']);
  await expect(page.locator('#compare-walks figcaption')).toHaveText(['JONES', 'jones-model']);
  // A model the core refuses: an error in view, the two animals kept.
  const bad = JSON.stringify({ ...JSON.parse(model), fps: -1 });
  await page.setInputFiles('#compare-input', { name: 'bad-model.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
  await page.waitForFunction(() => !document.getElementById('error').hidden && /fps/.test(document.getElementById('error-text').textContent));
  await expect(page.locator('#compare-legend li')).toHaveText(['JONES', 'jones-model']);
});

test('timing: the compare charts redrawn in JS against one model crossing into wasm', async ({ page, goto }) => {
  // docs/architecture.md, "Charts drawn in JS": the compare charts overlay several animals'
  // models, which no Session holds, so a chart of the Rust stack would take them across the
  // boundary at every redraw. Three animals' stride and harmonics charts are redrawn 100 times
  // in JS (as calls, and with both canvases read back), against 100 calls taking one model
  // into wasm (synthesize at one instant: nearly all of it the model's conversion). Printed,
  // never asserted.
  await goto('/');
  await ready(page);
  await page.click('#walk-play');
  const r = await page.evaluate(async () => {
    const pkg = await import('/pkg/gaitwave.js'); // the page's instance, started
    const { drawStride, drawSpectrum, strideCurves } = await import('/js/compare-draw.js');
    const text = await (await fetch('/samples/20210201_JONES_WALK_12_1612185743461.csv')).text();
    const model = pkg.analyze(text, { fps: 15 }).model;
    const c = Object.fromEntries(pkg.palette().map((s) => [s.name, s.hex]));
    const api = { synthesize: (m, t) => pkg.synthesize(m, t) };
    const entries = [c.signal, c.model, c.accent].map((colour) => ({ model, colour, curves: strideCurves(api, model) }));
    const key = [...entries[0].curves.keys()][0];
    const [a, b] = ['compare-chart', 'compare-spectrum'].map((id) => document.getElementById(id));
    const time = (f) => {
      const t0 = performance.now();
      for (let i = 0; i < 100; i++) f();
      return (performance.now() - t0) / 100;
    };
    const draw = () => (drawStride(a, entries, key, c), drawSpectrum(b, entries, key, c));
    const read = () => [a, b].forEach((x) => x.getContext('2d').getImageData(0, 0, 1, 1));
    const t = new Float64Array([0]);
    return {
      js: time(draw),
      jsRead: time(() => (draw(), read())),
      model: time(() => pkg.synthesize(model, t)),
      signals: model.signals.length,
      bins: model.signals[0].amplitude.length,
    };
  });
  expect(r.signals).toBe(22);
  const load = loadavg()[0].toFixed(2);
  console.log(
    `      compare redraw, 3 animals (mean of 100, load ${load}): JS ${r.js.toFixed(2)} ms (read back ${r.jsRead.toFixed(2)} ms); ` +
      `one ${r.signals}-signal, ${r.bins}-bin model into wasm ${r.model.toFixed(2)} ms a call`,
  );
});
