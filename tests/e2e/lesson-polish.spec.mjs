// Polish (issue "The lesson from the first second", point 8): the load's layout shift at most
// 0.05 (measured and printed, at 1440 x 900 and 390 x 844); no text overflowing its panel or
// clipped in its control at either size; round numbers in the status lines and no "harmonics 1
// to 0" or energy over 100 % read as a share; every canvas an image with a name.
import { test, expect, ready, withTestSwitch } from './fixtures.mjs';

/** Opens the page at `size` and returns its load's layout shift (entries without input). */
async function shiftOfLoad(browser, baseURL, size) {
  const context = await browser.newContext({ viewport: size });
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.__shift = 0;
    window.__shifts = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        if (e.hadRecentInput) continue;
        window.__shift += e.value;
        window.__shifts.push({ value: e.value, at: Math.round(e.startTime), nodes: e.sources.map((s) => s.node && (s.node.id || s.node.className || s.node.nodeName)).join(' ') });
      }
    }).observe({ type: 'layout-shift', buffered: true });
  });
  await page.goto(withTestSwitch(`${baseURL}/`));
  await ready(page);
  // Two steps of the build-up and the charts below drawn: their shifts count too.
  await page.waitForFunction(() => Number(document.getElementById('h-value').textContent) >= 3, null, { timeout: 20000 });
  const r = await page.evaluate(() => ({ total: window.__shift, shifts: window.__shifts }));
  await context.close();
  return r;
}

test('the load shifts the layout by 0.05 at most', async ({ browser, baseURL }) => {
  for (const size of [{ width: 1440, height: 900 }, { width: 390, height: 844 }]) {
    const { total, shifts } = await shiftOfLoad(browser, baseURL, size);
    console.log(`      layout shift of the load at ${size.width}x${size.height}: ${total.toFixed(4)} (${shifts.length} shifts${shifts.length ? ': ' + shifts.map((s) => `${s.value.toFixed(4)} at ${s.at} ms [${s.nodes}]`).join('; ') : ''})`);
    expect(total, JSON.stringify(shifts)).toBeLessThanOrEqual(0.05);
  }
});

/** What overflows: elements reaching past their panel, selects whose chosen text is clipped. */
function overflows() {
  const out = [];
  for (const d of document.querySelectorAll('details')) d.open = true;
  const ctx = document.createElement('canvas').getContext('2d');
  for (const panel of document.querySelectorAll('.panel, .stage')) {
    const box = panel.getBoundingClientRect();
    if (box.width === 0) continue;
    for (const e of panel.querySelectorAll('*')) {
      if (e.closest('.visually-hidden, [hidden], canvas')) continue;
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) continue;
      if (r.right > box.right + 1 || r.left < box.left - 1) out.push(`${e.tagName.toLowerCase()}#${e.id || e.className} reaches ${Math.round(r.left)}..${Math.round(r.right)} past ${panel.id || panel.className} ${Math.round(box.left)}..${Math.round(box.right)}`);
    }
  }
  for (const s of document.querySelectorAll('select')) {
    if (s.getClientRects().length === 0 || !s.selectedOptions[0]) continue;
    const st = getComputedStyle(s);
    ctx.font = `${st.fontWeight} ${st.fontSize} ${st.fontFamily}`;
    const text = ctx.measureText(s.selectedOptions[0].textContent).width;
    const room = s.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight) - 20; // the arrow
    if (text > room) out.push(`select#${s.id}: "${s.selectedOptions[0].textContent}" needs ${Math.round(text)} px, has ${Math.round(room)}`);
  }
  return out;
}

for (const size of [{ width: 1440, height: 900 }, { width: 390, height: 844 }]) {
  test(`no text overflows its panel or its control at ${size.width}x${size.height}`, async ({ page, goto }) => {
    await page.setViewportSize(size);
    await goto('/');
    await ready(page);
    await page.waitForSelector('#jm-legs select', { state: 'attached' });
    expect(await page.evaluate(overflows)).toEqual([]);
  });
}

test('the words: H = 0, a stem scaled up, a blend\'s frame rate; every canvas named', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const slider = page.getByRole('slider', { name: /harmonics/i });
  await slider.fill('0');
  expect(await page.textContent('#studio-series-caption')).toMatch(/the mean alone/);
  expect(await page.textContent('#studio-series-caption')).not.toMatch(/harmonics 1 to 0/);
  // Harmonic 1 scaled up: the sum holds more energy than the signal, said as such.
  await slider.fill('50');
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  for (let i = 0; i < 4; i++) await page.keyboard.press('PageUp');
  await page.waitForFunction(() => /×2\.44 of/.test(document.getElementById('studio-readout').textContent));
  const said = await page.textContent('#h-error');
  expect(said, said).not.toMatch(/\d{3} % of the energy/);
  expect(said).toMatch(/more energy than the signal/);
  // Every canvas on the page: an image with a name.
  const unnamed = await page.evaluate(() =>
    [...document.querySelectorAll('canvas')]
      // A picture inside a named control (a small multiple's button) is hidden from the tree.
      .filter((c) => (c.getClientRects().length > 0 || c.closest('main')) && !c.closest('[aria-hidden="true"]'))
      .filter((c) => c.getAttribute('role') !== 'img' || !((c.getAttribute('aria-label') || '').trim() || c.getAttribute('aria-labelledby')))
      .map((c) => c.id || c.outerHTML.slice(0, 80)),
  );
  expect(unnamed).toEqual([]);
});

test('a blend\'s status says its frame rate in round numbers', async ({ page, goto }) => {
  const { analysedStatus } = await import('../../www/js/words.js');
  const said = analysedStatus({ kind: 'model', name: 'the blend' }, { signals: [1, 2], strideFrames: 23, fps: 15.329867433875352 });
  expect(said).toContain('at 15.3 fps');
  void page;
  void goto;
});
