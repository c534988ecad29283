// The build-up (issue "The lesson from the first second", point 1): the studio opens at H = 1
// with the grey signal and the gap to the blue sum in view, then adds a harmonic a second on
// its own (the walk and stage 5's K follow); a key press stops it, the "Play the build-up"
// button plays it again; with prefers-reduced-motion: reduce it shows the first step only.
// Waits poll the page; no absolute time is asserted.
import { test, expect, ready } from './fixtures.mjs';

const H = (page) => page.evaluate(() => Number(document.getElementById('h-value').textContent));
const state = (page) => page.evaluate(() => document.documentElement.dataset.buildup);

test('the studio opens at H = 1, builds up on its own, stops at a key and replays from the button', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  // What the first screen says, read at once (the first step comes a second after the start).
  const at = await page.evaluate(() => ({
    h: Number(document.getElementById('h-value').textContent),
    error: document.getElementById('h-error').textContent,
    caption: document.getElementById('studio-series-caption').textContent,
  }));
  const first = at.h;
  expect(first === 0 || first === 1, `H at load: ${first}`).toBeTruthy();
  // The gap is visible: one harmonic misses the signal by degrees, not by 1e-4.
  const rms = Number(/RMS ([\d.e+-]+)/.exec(at.error)[1]);
  expect(rms > 1, `RMS at H = ${first}: ${rms}`).toBeTruthy();
  expect(at.caption).toMatch(/the first H harmonics \(H = 1\)|the mean alone/);
  await page.screenshot({ path: shots.path('first-frame') });
  // It rises on its own, the walk's K with it (K = R·H on stage 5).
  await page.waitForFunction(() => Number(document.getElementById('h-value').textContent) >= 3, null, { timeout: 20000 });
  expect(await state(page)).toBe('playing');
  const h = await H(page);
  expect(Number(await page.inputValue('#k-slider'))).toBe(5 * h);
  // A key stops it where it is.
  await page.keyboard.press('Shift');
  expect(await state(page)).toBe('stopped');
  const stoppedAt = await H(page);
  await page.waitForTimeout(2500); // longer than two steps: none comes
  expect(await H(page), 'no step after the key').toBe(stoppedAt);
  expect(await page.evaluate(() => location.hash)).toContain(`k=${5 * stoppedAt}`);
  // The button plays it again from the start.
  const play = page.getByRole('button', { name: 'Play the build-up' });
  await play.click();
  await page.waitForFunction(() => document.documentElement.dataset.buildup === 'playing');
  await page.waitForFunction((h) => Number(document.getElementById('h-value').textContent) < h || h <= 2, stoppedAt, { timeout: 20000 });
  await page.waitForFunction(() => Number(document.getElementById('h-value').textContent) >= 3, null, { timeout: 20000 });
  // It rests at 8.
  await page.waitForFunction(() => document.documentElement.dataset.buildup === 'resting', null, { timeout: 30000 });
  expect(await H(page)).toBe(8);
  expect(await page.evaluate(() => location.hash)).toContain('k=40');
  await page.screenshot({ path: shots.path('rested') });
});

test('a slider moved by hand stops the build-up', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await page.waitForFunction(() => document.documentElement.dataset.buildup === 'playing');
  await page.getByRole('slider', { name: /harmonics/i }).fill('20');
  expect(await state(page)).toBe('stopped');
  await page.waitForTimeout(2500);
  expect(await H(page)).toBe(20);
});

test('with reduced motion the first step is shown and nothing advances until asked', async ({ page, goto }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await goto('/');
  await ready(page);
  expect(await H(page)).toBe(1);
  expect(await state(page)).toBe('still');
  await page.waitForTimeout(2500);
  expect(await H(page), 'no step without the button').toBe(1);
  await expect(page.getByRole('button', { name: 'Play the build-up' })).toBeVisible();
});
