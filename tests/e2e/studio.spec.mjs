// The studio, the page's first screen (issue 13): the harmonics slider, the spectrum, the
// partial sum and the walk together on the first screen at 1440x900 (the first two screens at
// 390x844); every slider step repaints the series and the walk; stems read out, toggle and
// scale by pointer and keyboard, with undo; the error and energy chart follows H; the exports
// and the link follow the screen; thesis mode is explained. Two timings are printed, never
// asserted: slider step -> repainted series and walk, stem toggle and drag -> repainted walk.
import { test, expect, ready, canvasData } from './fixtures.mjs';

const spectrum = '[role="img"][aria-label*="spectrum" i]';
const series = '[role="img"][aria-label*="series" i]';
const walk = '[role="img"][aria-label*="walk" i]';

/** The studio's slider, by its accessible name. */
const slider = (page) => page.getByRole('slider', { name: /harmonics/i });

/** Boxes of the four parts (the first walk view). */
async function boxes(page) {
  return {
    slider: await slider(page).boundingBox(),
    spectrum: await page.locator(spectrum).first().boundingBox(),
    series: await page.locator(series).first().boundingBox(),
    walk: await page.locator(walk).first().boundingBox(),
  };
}

test('the studio holds the slider, spectrum, series and walk on the first screen at 1440x900', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  for (const [name, box] of Object.entries(await boxes(page))) {
    expect(box, name).not.toBeNull();
    expect(box.y >= 0 && box.y + box.height <= 900, `${name} within the first screen: ${JSON.stringify(box)}`).toBeTruthy();
    expect(box.width > 100 || name === 'slider', `${name} is large enough: ${box.width} px`).toBeTruthy();
  }
  // The spectrum is large enough to point at one stem (50 harmonics).
  const sp = await page.locator(spectrum).boundingBox();
  expect(sp.width / 50 >= 8, `${sp.width / 50} px a stem`).toBeTruthy();
  // The bin beside the slider.
  expect(await page.textContent('#h-bin')).toMatch(/bin R·H = 5·50 = 250/);
  await page.screenshot({ path: shots.path('studio-1440x900') });
});

test('on a phone the studio fits the first two screens and the charts let the page scroll', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await goto('/');
  await ready(page);
  const widths = await page.evaluate(() => [document.documentElement.clientWidth, document.documentElement.scrollWidth]);
  expect(widths[1], 'no sideways scrolling').toBe(widths[0]);
  for (const [name, box] of Object.entries(await boxes(page))) {
    expect(box.y + box.height <= 2 * 844, `${name} within two screens: ${JSON.stringify(box)}`).toBeTruthy();
  }
  for (const sel of [spectrum, series, '#chart-raw', '#walk-3d', '#walk-side']) {
    const t = await page.locator(sel).first().evaluate((e) => getComputedStyle(e).touchAction);
    expect(['pan-y', 'auto', 'manipulation'].some((v) => t.includes(v)), `${sel}: touch-action ${t}`).toBeTruthy();
  }
  await page.screenshot({ path: shots.path('phone-390x844-screen-1') });
  await page.evaluate(() => window.scrollTo(0, 844));
  await page.screenshot({ path: shots.path('phone-390x844-screen-2') });
});
