// Compare and blend (docs/blend.md, the page): two more horses added to the demo's JONES are
// overlaid over a normalised stride and in their stride harmonics, with a legend naming the
// three animals, and walk side by side; the blend of the first two walks as a model alone on
// JONES's proportions, shares and exports.
import { readFileSync } from 'node:fs';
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
  await expect(page.locator('#compare-legend li')).toHaveText([/^JONES, \d+ cycles from the left hind's strike/, /^cojac, \d+ cycles/, /^bob, \d+ cycles/]);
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
  // The model JSON has no clip: its series from the left hind's strike its events name, no band.
  const legend = [/^JONES, \d+ cycles from the left hind's strike/, /^jones-model, its model from the left hind's strike \(no clip/];
  await expect(page.locator('#compare-legend li')).toHaveText(legend);
  await expect(page.locator('#compare-walks figcaption')).toHaveText(['JONES', 'jones-model']);
  // A model the core refuses: an error in view, the two animals kept.
  const bad = JSON.stringify({ ...JSON.parse(model), fps: -1 });
  await page.setInputFiles('#compare-input', { name: 'bad-model.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
  await page.waitForFunction(() => !document.getElementById('error').hidden && /fps/.test(document.getElementById('error-text').textContent));
  await expect(page.locator('#compare-legend li')).toHaveText(legend);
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
    const { drawStride, drawSpectrum } = await import('/js/compare-draw.js');
    const { modelCurves } = await import('/js/compare-align.js');
    const text = await (await fetch('/samples/20210201_JONES_WALK_12_1612185743461.csv')).text();
    const model = pkg.analyze(text, { fps: 15 }).model;
    const c = Object.fromEntries(pkg.palette().map((s) => [s.name, s.hex]));
    const api = { synthesize: (m, t) => pkg.synthesize(m, t) };
    const entries = [c.signal, c.model, c.accent].map((colour) => ({ model, colour, aligned: modelCurves(api, model) }));
    const key = [...entries[0].aligned.curves.keys()][0];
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

test('every animal from its reference foot strike: the mean of its cycles with an SD band, ticked axes, no blank canvas before a file', async ({ page, goto }) => {
  await goto('/?test');
  await ready(page);
  // Before a file: no chart laid out, a sentence saying what will appear.
  await expect(page.locator('#compare-chart')).toBeHidden();
  await expect(page.locator('#compare-spectrum')).toBeHidden();
  await expect(page.locator('#compare-empty')).toBeVisible();
  await expect(page.locator('#compare-empty')).toContainText("reference foot's strike");
  const cojac = dataFile('niknejad-dlc-horse/20210201_cojac_walk_44_1612197647308.csv');
  await page.setInputFiles('#compare-input', [cojac]);
  await expect(page.locator('#compare-chart')).toBeVisible();
  await expect(page.locator('#compare-spectrum')).toBeVisible();
  await expect(page.locator('#compare-empty')).toBeHidden();
  await expect(page.locator('#compare-legend li')).toHaveText([/^JONES, \d+ cycles from the left hind's strike$/, /^cojac, \d+ cycles from the left hind's strike$/]);
  await page.waitForFunction(() => document.getElementById('compare-chart').dataset.aligned);
  // The page's curves against the clips' own analyses: each animal's mean over the left hind's
  // whole cycles starts at the mean of its signal at those strikes and ends at the next strikes.
  const r = await page.evaluate(async (texts) => {
    const pkg = await import('/pkg/gaitwave.js'); // the page's instance, started
    const { analysisOptions, initialSettings } = await import('/js/state.js');
    const hook = JSON.parse(document.getElementById('compare-chart').dataset.aligned);
    const expected = texts.map((text) => {
      const a = pkg.analyze(text, analysisOptions(initialSettings()));
      const n = a.signals[0].raw.length;
      const cycles = a.legs.find((l) => l.leg === 'rear-left').cycles.filter((c) => c.start >= a.firstRow && c.end - a.firstRow <= n - 1);
      const raw = a.signals.find((s) => `${s.leg}.${s.joint}.${s.kind}` === hook.signal).raw;
      const at = (f) => raw[f - a.firstRow];
      const mean = (xs) => xs.reduce((p, q) => p + q, 0) / xs.length;
      const m0 = mean(cycles.map((c) => at(c.start)));
      const sd0 = Math.sqrt(cycles.map((c) => (at(c.start) - m0) ** 2).reduce((p, q) => p + q, 0) / (cycles.length - 1));
      return { strikes: cycles.map((c) => c.start), first: m0, last: mean(cycles.map((c) => at(c.end))), sd0 };
    });
    return { hook, expected, label: document.getElementById('compare-chart').getAttribute('aria-label') };
  }, [readFileSync(new URL('../../www/samples/20210201_JONES_WALK_12_1612185743461.csv', import.meta.url), 'utf8'), readFileSync(cojac, 'utf8')]);
  const { hook, expected } = r;
  expect(hook.animals.map((a) => a.name)).toEqual(['JONES', 'cojac']);
  hook.animals.forEach((a, i) => {
    const e = expected[i];
    expect(a.reference, a.name).toBe('rear-left');
    expect(a.source, a.name).toBe('clip');
    expect(a.strikes, a.name).toEqual(e.strikes);
    expect(a.cycles, a.name).toBe(e.strikes.length);
    expect(a.cycles, `${a.name}: a band needs two cycles`).toBeGreaterThanOrEqual(2);
    expect(a.mean[0], `${a.name} starts at the strike`).toBeCloseTo(e.first, 6);
    expect(a.mean[a.mean.length - 1], `${a.name} ends at the next strike`).toBeCloseTo(e.last, 6);
    expect(a.sd[0], `${a.name}'s SD at the strike`).toBeCloseTo(e.sd0, 6);
    expect(a.sd.every((v) => v >= 0)).toBe(true);
  });
  await expect(page.locator('#compare-legend li').first()).toHaveText(`JONES, ${expected[0].strikes.length} cycles from the left hind's strike`);
  // Ticks: the y axis in the signal's unit, the x axis at quarters of the stride.
  expect(hook.unit).toBe('deg');
  expect(hook.xTicks).toEqual(['0 %', '25 %', '50 %', '75 %', '100 %']);
  expect(hook.yTicks.length).toBeGreaterThanOrEqual(3);
  expect(hook.yTicks.every((t) => Number.isFinite(Number(t)))).toBe(true);
  const lo = Math.min(...hook.animals.flatMap((a) => a.mean.map((v, i) => v - a.sd[i])));
  const hi = Math.max(...hook.animals.flatMap((a) => a.mean.map((v, i) => v + a.sd[i])));
  const step = Number(hook.yTicks[1]) - Number(hook.yTicks[0]);
  expect(Number(hook.yTicks[0])).toBeGreaterThanOrEqual(lo - 1e-9);
  expect(Number(hook.yTicks[0]) - step).toBeLessThan(lo);
  expect(Number(hook.yTicks.at(-1)) + step).toBeGreaterThan(hi);
  expect(r.label).toContain(`ticks ${hook.yTicks.join(', ')}`);
  expect(r.label).toContain('JONES, ');
});
