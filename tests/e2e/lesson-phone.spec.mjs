// A phone's first screen (issue "The lesson from the first second", point 7): at 390 x 844
// the studio's slider, its series and the walk (its side view) are all within the first 844
// px, with no sideways scrolling; the spectrum follows below.
import { test, expect, ready, withTestSwitch } from './fixtures.mjs';

test('slider, series and walk together on a phone\'s first screen', async ({ browser, baseURL, shots }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const page = await context.newPage();
  await page.goto(withTestSwitch(`${baseURL}/`));
  await ready(page);
  const box = async (locator) => locator.boundingBox();
  const parts = {
    slider: await box(page.getByRole('slider', { name: /harmonics/i })),
    series: await box(page.locator('#studio-series')),
    walk: await box(page.locator('#walk-side')),
  };
  for (const [name, b] of Object.entries(parts)) {
    expect(b, name).not.toBeNull();
    expect(b.y >= 0 && b.y + b.height <= 844, `${name} within the first 844 px: ${JSON.stringify(b)}`).toBeTruthy();
    expect(b.width >= 300, `${name} is wide enough: ${b.width} px`).toBeTruthy();
  }
  expect(parts.series.height >= 150 && parts.walk.height >= 130, JSON.stringify(parts)).toBeTruthy();
  const widths = await page.evaluate(() => [document.documentElement.clientWidth, document.documentElement.scrollWidth]);
  expect(widths[1], 'no sideways scrolling').toBe(widths[0]);
  const spectrum = await box(page.locator('#studio-spectrum'));
  expect(spectrum.y > parts.walk.y, 'the spectrum follows the walk').toBeTruthy();
  await page.screenshot({ path: shots.path('first-screen') });
  await context.close();
});
