// Compare and blend (docs/blend.md, the page): two more horses added to the demo's JONES are
// overlaid over a normalised stride and in their stride harmonics, with a legend naming the
// three animals, and walk side by side; the blend of the first two walks as a model alone on
// JONES's proportions, shares and exports.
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
