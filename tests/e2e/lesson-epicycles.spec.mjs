// Epicycles and one time cursor (issue "The lesson from the first second", point 2): the
// phasors chain the kept harmonics tip to tail and trace the partial sum over the stride; one
// moment, the walk's, is marked on the series, on stage 1's raw chart and on the phasors;
// scrubbing the series or the phasors moves the walk; the error chart is on a log axis and its
// caption reads the H that first reaches 1 deg and 0.1 deg.
import { test, expect, ready, canvasData } from './fixtures.mjs';

/** Two animation frames: what an input changed is drawn. */
const frames = (page) => page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));

/** The walk's time on screen, seconds. */
const walkTime = async (page) => Number((await page.textContent('#walk-time-value')).replace(' s', ''));

/** The CSS x of the cursor line `n` (0: the series', 1: the raw chart's) at its centre. */
const cursorX = (page, n) => page.locator('.time-cursor').nth(n).evaluate((e) => {
  const r = e.getBoundingClientRect();
  return r.left + r.width / 2;
});

test('one moment on the series, the raw chart and the phasors; scrubbing moves the walk', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // paused (the build-up stops too)
  await page.getByRole('slider', { name: /harmonics/i }).fill('4');
  await page.locator('#walk-time').fill('0.9');
  await frames(page);
  const fps = 15;
  const L = Number(await page.inputValue('#stride-frames'));
  const start = Number(await page.inputValue('#stride-start'));
  const u = (((0.9 * fps - start) % L) + L) % L;
  // The series' cursor at u (the studio's margins: 54 px left, 16 right).
  const series = await page.locator('#studio-series').boundingBox();
  const expected = series.x + 54 + (u / L) * (series.width - 70);
  expect(Math.abs((await cursorX(page, 0)) - expected) < 2, `series cursor at frame ${u} of the stride`).toBeTruthy();
  // The raw chart's at frame t·fps of the clip.
  const raw = page.locator('#chart-raw');
  await raw.scrollIntoViewIfNeeded();
  const info = JSON.parse(await raw.getAttribute('data-info'));
  const box = await raw.boundingBox();
  const ratio = await raw.evaluate((c) => c.width / c.clientWidth);
  const rawX = box.x + (info.plot.left + ((0.9 * fps - info.xRange[0]) / (info.xRange[1] - info.xRange[0])) * (info.plot.right - info.plot.left)) / ratio;
  expect(Math.abs((await cursorX(page, 1)) - rawX) < 2, 'raw cursor at the clip frame of the walk').toBeTruthy();
  await shots.of('#stage-raw', 'raw-cursor');
  // Scrubbing the series: a press at a quarter of the stride puts the walk there.
  await page.locator('#studio-series').scrollIntoViewIfNeeded();
  const s = await page.locator('#studio-series').boundingBox();
  const before = await walkTime(page);
  await page.mouse.click(s.x + 54 + 0.25 * (s.width - 70), s.y + s.height / 2);
  await frames(page);
  const t1 = await walkTime(page);
  expect(t1, 'the walk moved').not.toBe(before);
  const u1 = (((t1 * fps - start) % L) + L) % L;
  expect(Math.abs(u1 - 0.25 * L) < 0.1, `the walk at frame ${u1} of the stride, ${0.25 * L} asked`).toBeTruthy();
  // Scrubbing the phasors' trace moves it too, and the arms are redrawn there.
  const ph = page.locator('#studio-phasors');
  await ph.scrollIntoViewIfNeeded();
  const p = await ph.boundingBox();
  const arms = await canvasData(page, 'studio-phasors');
  await page.mouse.click(p.x + p.width * 0.85, p.y + p.height / 2);
  await frames(page);
  expect(await walkTime(page), 'the phasors scrub the walk').not.toBe(t1);
  expect(await canvasData(page, 'studio-phasors'), 'the arms turned to the new moment').not.toBe(arms);
  // Keys on the focused phasors step the moment.
  await ph.focus();
  const t2 = await walkTime(page);
  await page.keyboard.press('ArrowRight');
  await frames(page);
  expect(await walkTime(page)).toBeGreaterThan(t2);
  // The caption: the arms chained, the opposite leg's lag.
  expect(await page.textContent('#studio-phasors-caption')).toMatch(/the mean and 4 arms, arm h turning h times a stride, tip to tail/);
  expect(await page.textContent('#studio-phasors-caption')).toMatch(/lags by [\d.]+°/);
  await page.locator('.studio-row').scrollIntoViewIfNeeded();
  await page.screenshot({ path: shots.path('epicycles') });
});

test('more harmonics, more arms; the error caption reads the H of 1 deg and 0.1 deg', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await page.click('#walk-play');
  const slider = page.getByRole('slider', { name: /harmonics/i });
  await slider.fill('1');
  await frames(page);
  expect(await page.textContent('#studio-phasors-caption')).toMatch(/the mean and one arm/);
  const one = await canvasData(page, 'studio-phasors');
  await slider.fill('12');
  await frames(page);
  expect(await page.textContent('#studio-phasors-caption')).toMatch(/the mean and 12 arms/);
  expect(await canvasData(page, 'studio-phasors')).not.toBe(one);
  const caption = await page.textContent('#studio-error-caption');
  const m = /first falls to 1 deg at H = (\d+) and first falls to 0\.1 deg at H = (\d+)/.exec(caption);
  expect(m, caption).not.toBeNull();
  expect(Number(m[1]) < Number(m[2]), caption).toBeTruthy();
  expect(caption).toMatch(/log axis/);
});
