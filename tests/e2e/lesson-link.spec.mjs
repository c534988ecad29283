// A shared link is the sender's view (issue "The lesson from the first second", point 6): H,
// the stem edits, the selected signal and the lesson's step travel in the link; the receiver
// reads the sender's figures (the link carries the whole model and the sender's figures
// beside it: before, a link shared at H = 3 was the model cut to K = 15, which the receiver
// compared with itself, "RMS 1.18e-4 deg ... 100 %" against the sender's "RMS 0.754 deg"); a
// hidden stage says why it is hidden. The round trip's figures are printed.
import { test, expect, ready, withTestSwitch } from './fixtures.mjs';

test('the receiver of a link sees the sender\'s H, edits, signal, lesson step and figures', async ({ page, goto, browser }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  // The sender: the LeftKnee angle, H = 3, harmonic 2 scaled down, the lesson at step 6.
  const knee = await page.evaluate(() => [...document.querySelectorAll('#signal option')].find((o) => o.textContent.startsWith('LeftKnee')).value);
  await page.selectOption('#signal', knee);
  const slider = page.getByRole('slider', { name: /harmonics/i });
  await slider.fill('3');
  await page.waitForFunction(() => document.getElementById('h-value').textContent === '3');
  const plain = await page.textContent('#h-error');
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('PageDown');
  await page.waitForFunction(() => /^Harmonic 2 .*×0\.8 of/.test(document.getElementById('studio-readout').textContent));
  await page.getByRole('button', { name: 'Lesson' }).click();
  for (let i = 1; i < 6; i++) await page.click('#lesson-next');
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  const sent = {
    signal: await page.evaluate(() => document.getElementById('signal').selectedOptions[0].textContent),
    figures: await page.textContent('#h-error'),
    caption: await page.textContent('#studio-error-caption'),
  };
  const link = await page.evaluate(() => location.href);
  const params = new URLSearchParams(new URL(link).hash.slice(1));
  expect(params.get('k')).toBe('15');
  expect(params.get('lesson')).toBe('6');
  expect(JSON.parse(params.get('edits'))).toEqual([[expect.stringMatching(/LeftKnee/), 2, 0, 0.8, 0]]);
  expect(params.get('figures').split('_').length).toBe(3);

  const fresh = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const other = await fresh.newPage();
  await other.goto(withTestSwitch(link));
  await ready(other);
  expect(await other.getAttribute('html', 'data-mode')).toBe('model');
  expect(await other.evaluate(() => document.getElementById('signal').selectedOptions[0].textContent)).toBe(sent.signal);
  expect(await other.textContent('#h-value')).toBe('3');
  expect(await other.getAttribute('#h-slider', 'max'), 'the whole model').toBe('50');
  expect(await other.textContent('#h-error'), 'the sender\'s figures').toBe(sent.figures);
  expect(await other.textContent('#studio-error-caption')).toMatch(/the sender's figures, measured against the tracks/);
  expect(await other.evaluate(() => document.documentElement.dataset.buildup)).not.toBe('playing');
  await expect(other.getByRole('dialog', { name: 'The harmonics add up' })).toBeVisible();
  // The edit came along: harmonic 2 scaled to 0.8.
  await other.locator('#studio-spectrum').focus();
  await other.keyboard.press('Home');
  await other.keyboard.press('ArrowRight');
  await other.waitForFunction(() => /^Harmonic 2 .*×0\.8 of/.test(document.getElementById('studio-readout').textContent));
  // Another H is the receiver's own view: measured against the model's own series, said so.
  await other.getByRole('slider', { name: /harmonics/i }).fill('4');
  await other.waitForFunction(() => /against the model's own whole series/.test(document.getElementById('studio-error-caption').textContent));
  // The hidden stages say why.
  for (const id of ['stage-raw', 'stage-extension', 'stage-upsampled']) {
    expect(await other.isVisible(`#${id}`)).toBe(false);
    await expect(other.locator(`#${id}-why`)).toBeVisible();
    expect(await other.textContent(`#${id}-why`)).toMatch(/is not shown: it is drawn from every frame of the tracked file/);
  }
  await expect(other.locator('#stage-spectrum-why')).toBeHidden();
  console.log(`      link round trip at H = 3 (${sent.signal}, harmonic 2 ×0.8): sender "${sent.figures}" (plain "${plain}"); receiver "${await other.textContent('#h-error')}" at H = 4 (its own)`);
  await fresh.close();
  // The sender's own page keeps its stages (the lines stay hidden).
  await expect(page.locator('#stage-raw-why')).toBeHidden();
});
