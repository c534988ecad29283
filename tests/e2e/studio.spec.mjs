// The studio, the page's first screen (issue 13): the harmonics slider, the spectrum, the
// partial sum and the walk together on the first screen at 1440x900 (the first two screens at
// 390x844); every slider step repaints the series and the walk; stems read out, toggle and
// scale by pointer and keyboard, with undo; the error and energy chart follows H; the exports
// and the link follow the screen; thesis mode is explained. Timings are printed, never
// asserted: slider step -> repainted series and walk, stem toggle and drag -> repainted walk,
// and one hover repaint drawn in JS against the nearest pictures through Session.draw.
import { loadavg } from 'node:os';
import { test, expect, ready, canvasData, withTestSwitch } from './fixtures.mjs';

// The studio's own (stages 4 and 5 below have a spectrum and a series too).
const spectrum = '#studio [role="img"][aria-label*="spectrum" i]';
const series = '#studio [role="img"][aria-label*="series" i]';
const walk = '#studio [role="img"][aria-label*="walk" i]';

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
  // The bin beside the slider, for the H on screen (the build-up starts at H = 1 and steps up).
  const [, h, bin] = /bin R·H = 5·(\d+) = (\d+)/.exec(await page.textContent('#h-bin'));
  expect(Number(bin), `bin of H = ${h}`).toBe(5 * Number(h));
  await page.screenshot({ path: shots.path('studio-1440x900') });
});

test('on a phone the studio fits the first screens and the charts let the page scroll', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await goto('/');
  await ready(page);
  const widths = await page.evaluate(() => [document.documentElement.clientWidth, document.documentElement.scrollWidth]);
  expect(widths[1], 'no sideways scrolling').toBe(widths[0]);
  // The slider, the series and the walk on the first screen (lesson-phone.spec.mjs); the
  // spectrum follows the walk.
  for (const [name, box] of Object.entries(await boxes(page))) {
    const screens = name === 'spectrum' ? 3 : 1;
    expect(box.y + box.height <= screens * 844, `${name} within ${screens} screen(s): ${JSON.stringify(box)}`).toBeTruthy();
  }
  for (const sel of [spectrum, series, '#chart-raw', '#walk-3d', '#walk-side']) {
    const t = await page.locator(sel).first().evaluate((e) => getComputedStyle(e).touchAction);
    expect(['pan-y', 'auto', 'manipulation'].some((v) => t.includes(v)), `${sel}: touch-action ${t}`).toBeTruthy();
  }
  await page.screenshot({ path: shots.path('phone-390x844-screen-1') });
  await page.evaluate(() => window.scrollTo(0, 844));
  await page.screenshot({ path: shots.path('phone-390x844-screen-2') });
});

/** CSS px of stem h on the spectrum (the margins of studio-draw.js: 54 left, 16 right, 28 top, 34 bottom). */
async function stemAt(page, h, amplitudeShare = 0.5) {
  const box = await page.locator(spectrum).boundingBox();
  const w = box.width - 54 - 16;
  const hMax = Number(await slider(page).getAttribute('max'));
  return { x: box.x + 54 + ((h - 0.5) * w) / hMax, y: box.y + box.height - 34 - amplitudeShare * 10, box };
}

test('each slider step repaints the series and the walk, and the bin and error follow', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // paused: only the step changes the walk
  const s = slider(page);
  await s.focus();
  await page.keyboard.press('Home');
  await page.waitForFunction(() => document.getElementById('h-value').textContent === '0');
  expect(await page.textContent('#h-bin')).toMatch(/5·0 = 0 of the FFT/);
  let seriesBefore = await canvasData(page, 'studio-series');
  let walkBefore = await canvasData(page, 'walk-side');
  const errors = [];
  for (let h = 1; h <= 6; h++) {
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction((h) => document.getElementById('h-value').textContent === String(h), h);
    await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
    const seriesNow = await canvasData(page, 'studio-series');
    const walkNow = await canvasData(page, 'walk-side');
    expect(seriesNow, `H = ${h} repaints the series`).not.toBe(seriesBefore);
    expect(walkNow, `H = ${h} repaints the walk`).not.toBe(walkBefore);
    expect(await page.textContent('#h-bin')).toContain(`5·${h} = ${5 * h} of the FFT`);
    expect(await page.inputValue('#k-slider'), 'K = R·H below').toBe(String(5 * h));
    errors.push(Number(/RMS ([\d.e+-]+)/.exec(await page.textContent('#h-error'))[1]));
    [seriesBefore, walkBefore] = [seriesNow, walkNow];
  }
  for (let i = 1; i < errors.length; i++) expect(errors[i] <= errors[i - 1], `RMS falls with H: ${errors}`).toBeTruthy();
  const energy = Number(/([\d.]+) % of the energy/.exec(await page.textContent('#h-error'))[1]);
  expect(energy > 95, `6 harmonics hold ${energy} % of the energy`).toBeTruthy();
  expect(await page.textContent('#studio-error-caption')).toMatch(/With H = 6 harmonics/);
  await page.screenshot({ path: shots.path('studio-h6') });
});

test('stems read out by pointer and keys, toggle with undo, and scale by a drag', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // the walk paused (and the build-up stopped)
  await slider(page).fill('50'); // every harmonic kept
  await page.waitForFunction(() => document.getElementById('h-value').textContent === '50');
  // Hover: harmonic 2's cosine and the sum up to it are drawn, and the read-out names it.
  const series0 = await canvasData(page, 'studio-series');
  const stem2 = await stemAt(page, 2);
  await page.mouse.move(stem2.x, stem2.y);
  await page.waitForFunction(() => /^Harmonic 2 \(bin 10/.test(document.getElementById('studio-readout').textContent));
  expect(await canvasData(page, 'studio-series'), 'the hovered cosine is drawn').not.toBe(series0);
  expect(await page.textContent('#studio-readout')).toMatch(/amplitude [\d.]+ deg, phase [-\d.]+ rad, [\d.]+ % of the energy; kept\./);
  // Keyboard: focus the spectrum, arrows move between stems.
  await page.locator(spectrum).focus();
  await page.keyboard.press('Home');
  await page.waitForFunction(() => /^Harmonic 1 \(/.test(document.getElementById('studio-readout').textContent));
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /^Harmonic 2 \(/.test(document.getElementById('studio-readout').textContent));
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => /^Harmonic 1 \(/.test(document.getElementById('studio-readout').textContent));
  // Enter turns harmonic 1 off: the walk, the series and the error follow; undo brings it back.
  const walk0 = await canvasData(page, 'walk-side');
  const error0 = await page.textContent('#h-error');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /turned off\.$/.test(document.getElementById('studio-readout').textContent));
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await canvasData(page, 'walk-side'), 'harmonic 1 off changes the walk').not.toBe(walk0);
  expect(await page.textContent('#h-error')).not.toBe(error0);
  const energyOff = Number(/([\d.]+) % of the energy/.exec(await page.textContent('#h-error'))[1]);
  expect(energyOff < 60, `without harmonic 1: ${energyOff} %`).toBeTruthy();
  await page.screenshot({ path: shots.path('harmonic-1-off') });
  expect(await page.isDisabled('#undo')).toBe(false);
  await page.click('#undo');
  await page.waitForFunction((e) => document.getElementById('h-error').textContent === e, error0);
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await canvasData(page, 'walk-side'), 'undo gives the walk back').toBe(walk0);
  await page.click('#redo');
  await page.waitForFunction((e) => document.getElementById('h-error').textContent !== e, error0);
  await page.click('#undo');
  await page.waitForFunction((e) => document.getElementById('h-error').textContent === e, error0);
  // A click toggles too. Clicking undo and redo may have scrolled them into view, so the
  // stem is found again where it is now.
  await page.locator(spectrum).scrollIntoViewIfNeeded();
  const stem2again = await stemAt(page, 2);
  await page.mouse.click(stem2again.x, stem2again.y);
  await page.waitForFunction(() => /^Harmonic 2 .*turned off\.$/.test(document.getElementById('studio-readout').textContent));
  await page.mouse.click(stem2again.x, stem2again.y);
  await page.waitForFunction(() => /^Harmonic 2 .*kept\.$/.test(document.getElementById('studio-readout').textContent));
  // A drag up scales harmonic 2.
  const walk1 = await canvasData(page, 'walk-side');
  await page.mouse.move(stem2again.x, stem2again.y);
  await page.mouse.down();
  await page.mouse.move(stem2again.x, stem2again.y - 60, { steps: 6 });
  await page.mouse.up();
  await page.waitForFunction(() => /×[\d.]+ of/.test(document.getElementById('studio-readout').textContent));
  const gain = Number(/×([\d.]+) of/.exec(await page.textContent('#studio-readout'))[1]);
  expect(gain > 1, `dragged up: ×${gain}`).toBeTruthy();
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await canvasData(page, 'walk-side'), 'a scaled harmonic changes the walk').not.toBe(walk1);
  // Page Down scales it back down by keys.
  await page.locator(spectrum).focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /^Harmonic 2 .*×[\d.]+ of/.test(document.getElementById('studio-readout').textContent));
  await page.keyboard.press('PageDown');
  await page.waitForFunction((g) => /×([\d.]+) of/.exec(document.getElementById('studio-readout').textContent)[1] !== String(g), gain);
  const lower = Number(/×([\d.]+) of/.exec(await page.textContent('#studio-readout'))[1]);
  expect(Math.abs(lower - 0.8 * gain) < 0.01, `Page Down: ×${gain} -> ×${lower}`).toBeTruthy();
  // ] turns its phase by 15 degrees: the read-out says so and the walk follows.
  const walk2 = await canvasData(page, 'walk-side');
  await page.keyboard.press(']');
  await page.waitForFunction(() => /phase turned 0\.262 rad/.test(document.getElementById('studio-readout').textContent));
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await canvasData(page, 'walk-side'), 'a turned phase changes the walk').not.toBe(walk2);
  await page.keyboard.press('[');
  await page.waitForFunction(() => !/phase turned/.test(document.getElementById('studio-readout').textContent));
  // Shift and a sideways drag turn it too.
  const s2 = await stemAt(page, 2);
  await page.mouse.move(s2.x, s2.y);
  await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(s2.x + 30, s2.y, { steps: 4 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await page.waitForFunction(() => /^Harmonic 2 .*phase turned [\d.]+ rad/.test(document.getElementById('studio-readout').textContent));
  await shots.of('#studio', 'stems-edited');
});

test('exports and the link follow the screen and say so; SVG is off for the walk views', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await slider(page).fill('4');
  await page.waitForFunction(() => document.getElementById('h-value').textContent === '4');
  await page.locator(spectrum).focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('Enter'); // harmonic 1 of the first signal off
  await page.waitForFunction(() => /turned off\.$/.test(document.getElementById('studio-readout').textContent));
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const doc = JSON.parse(await streamText(json));
  expect(doc.studio.harmonics).toBe(4);
  expect(doc.components).toBe(20);
  expect(doc.studio.note).toMatch(/H = 4 stride harmonics \(K = 20 .*harmonic 1 off/);
  expect(doc.signals[0].amplitude.length).toBe(21);
  expect(doc.signals[0].amplitude[5]).toBe(0);
  expect(await page.textContent('#export-note')).toMatch(/^Model JSON: as on screen: H = 4/);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  expect(await streamText(csv)).toMatch(/^# as on screen: H = 4 stride harmonics \(K = 20/);
  const [bvh] = await Promise.all([page.waitForEvent('download'), page.click('#export-bvh')]);
  const full = await page.evaluate(() => document.documentElement.dataset.linkLength);
  expect(full).toBeUndefined();
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  const short = Number(await page.evaluate(() => document.documentElement.dataset.linkLength));
  expect(await page.textContent('#export-note')).toMatch(/^The link: as on screen: H = 4/);
  // The link opens what the screen showed: 4 harmonics, harmonic 1 off, and the same figures
  // (the link carries the whole model, H and the edits: the receiver compares the same sum
  // with the same whole series).
  const link = await page.evaluate(() => location.href);
  const figures = await page.textContent('#h-error');
  // A further edit moves the link in the address along (and undo moves it back).
  await page.locator(spectrum).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Enter');
  await page.waitForFunction((l) => location.href !== l, link);
  await page.click('#undo');
  await page.waitForFunction((l) => location.href === l, link);
  const other = await page.context().newPage();
  await other.goto(link);
  await ready(other);
  expect(await other.getAttribute('html', 'data-mode')).toBe('model');
  expect(await other.inputValue('#h-slider')).toBe('4');
  expect(await other.getAttribute('#h-slider', 'max'), 'the whole model: every harmonic').toBe('50');
  expect(await other.textContent('#h-error'), 'the sender\'s figures').toBe(figures);
  await other.locator(spectrum).focus();
  await other.keyboard.press('Home');
  await other.waitForFunction(() => /^Harmonic 1 .*turned off\.$/.test(document.getElementById('studio-readout').textContent));
  await other.close();
  expect(short < 20000, `${short} characters`).toBeTruthy();
  expect((await streamText(bvh)).startsWith('HIERARCHY')).toBeTruthy();
  // SVG cannot serve the walk views: disabled, with its reason.
  await page.selectOption('#export-chart', 'walk-side');
  expect(await page.isDisabled('#export-svg')).toBe(true);
  expect(await page.textContent('#export-reason')).toMatch(/PNG only/);
  await page.selectOption('#export-chart', 'series');
  expect(await page.isDisabled('#export-svg')).toBe(false);
});

test('thesis mode says what differs and its studio error is the series\' own', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const plain = Number(/RMS ([\d.e+-]+)/.exec(await page.textContent('#h-error'))[1]);
  await page.click('.advanced summary');
  await page.check('#thesis-exact');
  await page.waitForSelector('#studio-thesis:not([hidden])');
  expect(await page.textContent('#studio-thesis')).toMatch(/without the 2\/N.*drops bin 0/);
  const rms = Number(/RMS ([\d.e+-]+)/.exec(await page.textContent('#h-error'))[1]);
  expect(rms < 100, `thesis mode's studio RMS ${rms} deg (plain ${plain})`).toBeTruthy();
  // Its walk still plays (scaled back like the studio's series): two instants differ on screen.
  await page.click('#walk-play');
  const at = async (t) => {
    await page.locator('#walk-time').fill(String(t));
    await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
    return canvasData(page, 'walk-side');
  };
  expect(await at(0.3), 'the thesis walk moves on screen').not.toBe(await at(0.9));
  const persp = async (t) => (await at(t), canvasData(page, 'walk-3d'));
  expect(await persp(0.3), 'and in the 3-D view').not.toBe(await persp(0.9));
  expect(await page.textContent('#studio-thesis')).toMatch(/the walk here are the series' own/);
  await shots.of('#studio', 'thesis-mode');
});

test('phasors turn with the walk, the opposite leg half a turn behind', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const knee = await page.evaluate(() => [...document.querySelectorAll('#signal option')].find((o) => o.textContent.startsWith('LeftKnee')).value);
  await page.selectOption('#signal', knee);
  await slider(page).fill('4');
  await page.waitForFunction(() => /lags by/.test(document.getElementById('studio-phasors-caption').textContent));
  const caption = await page.textContent('#studio-phasors-caption');
  const lag = Number(/turns the same wheels ([\d.]+) of a stride later/.exec(caption)[1]);
  expect(Math.abs(lag - 0.5) < 0.15, caption).toBeTruthy();
  expect(await page.getAttribute('#studio-phasors', 'aria-label')).toMatch(/Phasors/);
  const a = await canvasData(page, 'studio-phasors');
  await page.waitForTimeout(300);
  expect(await canvasData(page, 'studio-phasors'), 'the arms turn while the walk plays').not.toBe(a);
  await page.click('#walk-play');
  await page.locator('#walk-time').fill('0.5');
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  const b = await canvasData(page, 'studio-phasors');
  await page.locator('#walk-time').fill('0.9');
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await canvasData(page, 'studio-phasors'), 'scrubbing the walk turns the arms').not.toBe(b);
  await shots.of('.studio-row', 'error-and-phasors');
});

test('on a touch screen a tap reads out a stem and a chart, and never moves the stride', async ({ browser, baseURL, shots }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await page.goto(withTestSwitch(`${baseURL}/`));
  await ready(page);
  await slider(page).fill('50'); // every harmonic kept (the build-up stops)
  await page.waitForFunction(() => document.getElementById('h-value').textContent === '50');
  // First tap picks the stem (its read-out and cosine), the second turns it off.
  const stem = await stemAt(page, 3);
  await page.locator(spectrum).scrollIntoViewIfNeeded();
  const again = await stemAt(page, 3);
  await page.touchscreen.tap(again.x, again.y);
  await page.waitForFunction(() => /^Harmonic 3 .*kept\.$/.test(document.getElementById('studio-readout').textContent));
  await page.touchscreen.tap(again.x, again.y);
  await page.waitForFunction(() => /^Harmonic 3 .*turned off\.$/.test(document.getElementById('studio-readout').textContent));
  expect(stem.box.width > 300).toBeTruthy();
  // A tap on the raw chart beside the stride reads out the value there and leaves the stride.
  const start = await page.inputValue('#stride-start');
  const raw = page.locator('#chart-raw');
  await raw.scrollIntoViewIfNeeded();
  const box = await raw.boundingBox();
  await page.touchscreen.tap(box.x + box.width * 0.3, box.y + box.height * 0.5);
  await page.waitForFunction(() => /^frame \d+/.test(document.getElementById('readout-raw').textContent));
  await page.waitForTimeout(300);
  expect(await page.inputValue('#stride-start'), 'a tap does not move the stride').toBe(start);
  await page.screenshot({ path: shots.path('touch-tap') });
  await context.close();
});

/** A download's text. */
async function streamText(download) {
  const { readFile } = await import('node:fs/promises');
  return readFile(await download.path(), 'utf8');
}

test('timing: slider step -> series and walk repainted; stem toggle and drag -> walk repainted', async ({ page, goto }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // paused: each walk frame drawn is the change's
  const moves = 50;
  const r = await page.evaluate(async (moves) => {
    const seen = [];
    const observer = new PerformanceObserver((list) => seen.push(...list.getEntries()));
    observer.observe({ type: 'measure' });
    const frame = () => new Promise((res) => requestAnimationFrame(res));
    const entries = () => [...seen, ...performance.getEntriesByType('measure')];
    /** Waits for the first `name` measure starting at or after `t`; returns it. */
    async function measured(name, t) {
      for (let i = 0; i < 600; i++) {
        const e = entries().find((x) => x.name === name && x.startTime >= t);
        if (e) return e;
        await frame();
      }
      throw new Error(`no ${name} after ${t}`);
    }
    const end = (e) => e.startTime + e.duration;
    /** From `t0`: the studio's own work (`work`) done, then the next walk frame drawn. */
    async function repainted(work, t0) {
      const w = await measured(work, t0);
      const walk = await measured('gaitwave:walk-frame', end(w));
      return { work: w.duration, series: end(w) - t0, walk: end(walk) - t0 };
    }
    const out = { step: [], toggle: [], drag: [] };
    const slider = document.getElementById('h-slider');
    for (let i = 0; i < moves; i++) {
      const h = 1 + ((i * 7) % 50);
      slider.value = String(h === Number(slider.value) ? h + 1 : h);
      const t0 = performance.now();
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      out.step.push(await repainted('gaitwave:h-step', t0));
    }
    const spectrum = document.getElementById('studio-spectrum');
    spectrum.focus();
    for (let i = 0; i < moves; i++) {
      const t0 = performance.now();
      spectrum.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
      out.toggle.push(await repainted('gaitwave:edit', t0));
    }
    const box = spectrum.getBoundingClientRect();
    const stemX = box.left + 54 + (2 - 0.5) * ((box.width - 70) / Number(slider.max));
    const y0 = box.bottom - 40;
    const pointer = (type, y) =>
      spectrum.dispatchEvent(new PointerEvent(type, { pointerId: 1, pointerType: 'mouse', isPrimary: true, button: 0, buttons: type === 'pointerup' ? 0 : 1, clientX: stemX, clientY: y, bubbles: true }));
    for (let i = 0; i < moves; i++) {
      pointer('pointerdown', y0);
      const t0 = performance.now();
      pointer('pointermove', y0 - 10 - (i % 20));
      out.drag.push(await repainted('gaitwave:edit', t0));
      pointer('pointerup', y0 - 10 - (i % 20));
      await frame();
    }
    observer.disconnect();
    return { out, readout: document.getElementById('studio-readout').textContent };
  }, moves);
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    const m = s.length >> 1;
    return (s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2).toFixed(2);
  };
  const of = (list, key) => median(list.map((x) => x[key]));
  for (const [what, list] of Object.entries(r.out)) expect(list.length, what).toBe(moves);
  expect(r.readout, 'the drag scaled harmonic 2').toMatch(/^Harmonic 2 .*×[\d.]+ of/);
  const { step, toggle, drag } = r.out;
  console.log(
    `      studio (median of ${moves}): slider step: work ${of(step, 'work')} ms, input -> series repainted ${of(step, 'series')} ms, ` +
      `-> walk repainted ${of(step, 'walk')} ms; stem toggle: work ${of(toggle, 'work')} ms, -> walk repainted ${of(toggle, 'walk')} ms; ` +
      `stem drag: work ${of(drag, 'work')} ms, -> walk repainted ${of(drag, 'walk')} ms`,
  );
});

/**
 * Times a studio hover repaint both ways on `page` (ready, at the studio's size): the JS
 * pictures (studio-draw.js: the spectrum of the stride harmonics and the partial sum's four
 * 257-point curves) and the nearest pictures of the Rust stack (Session.draw: the amplitude
 * stems of the first 100 bins and the K-term series), 100 repaints each way, in blocks of 10
 * timed together (performance.now() is coarsened to 0.1 ms), the two ways alternating, once
 * as calls and once with both canvases read back (a one-pixel getImageData waits for the
 * drawing to be rasterised). Returns per-repaint ms: `{ js, rust, jsRead, rustRead, curves }`.
 */
async function repaintTimes(page) {
  return page.evaluate(async () => {
    const { palette, Session } = await import('/pkg/gaitwave.js'); // the page's instance, started
    const { fit } = await import('/js/canvas.js');
    const { colours } = await import('/js/palette.js');
    const { drawSeries, drawSpectrum } = await import('/js/studio-draw.js');
    const c = colours(palette());
    const text = await (await fetch('/samples/20210201_JONES_WALK_12_1612185743461.csv')).text();
    const session = new Session();
    session.load(text, { fps: 15 });
    const like = document.getElementById('studio-spectrum');
    const canvas = () => {
      const c = document.createElement('canvas');
      c.style.cssText = `position:absolute;left:0;top:0;width:${like.clientWidth}px;height:${like.clientHeight}px`;
      document.body.append(c);
      fit(c);
      return c;
    };
    const [jsSpectrum, jsSeries, rsSpectrum, rsSeries] = [canvas(), canvas(), canvas(), canvas()];
    const minScale = 0.9 * (window.devicePixelRatio || 1); // as wasm.js draws
    const st = session.studio(0, [], 256);
    const H = st.maxHarmonic;
    const curves = Array.from({ length: H }, (_, i) => session.studioCurves(0, H, i + 1, [], 256));
    const read = (...cs) => cs.forEach((c) => c.getContext('2d').getImageData(0, 0, 1, 1));
    const ways = {
      js: (i, flush) => {
        drawSpectrum(jsSpectrum, st, H, 1 + (i % H), [], c);
        drawSeries(jsSeries, st, curves[i % H], H, 1 + (i % H), c);
        if (flush) read(jsSpectrum, jsSeries);
      },
      rust: (i, flush) => {
        session.draw('amplitude', rsSpectrum, 0, undefined, minScale);
        session.draw('series', rsSeries, 0, st.repeats * (1 + (i % H)), minScale);
        if (flush) read(rsSpectrum, rsSeries);
      },
      curves: (i) => session.studioCurves(0, H, 1 + (i % H), [], 256),
    };
    const out = { js: [], rust: [], jsRead: [], rustRead: [], curves: [] };
    for (const way of Object.values(ways)) way(0, true); // warm: compiled, sized
    const frame = () => new Promise((res) => requestAnimationFrame(res));
    for (let round = 0; round < 20; round++) {
      const flush = round % 2 === 1;
      const order = round % 4 < 2 ? ['js', 'rust', 'curves'] : ['rust', 'js', 'curves'];
      for (const name of order) {
        if (name === 'curves' && flush) continue;
        const t0 = performance.now();
        for (let i = 0; i < 10; i++) ways[name](round * 10 + i, flush);
        out[flush ? `${name}Read` : name].push((performance.now() - t0) / 10);
        await frame();
      }
    }
    session.free();
    for (const c of [jsSpectrum, jsSeries, rsSpectrum, rsSeries]) c.remove();
    return out;
  });
}

test('timing: a studio hover repaint drawn in JS against the same pictures through Session.draw', async ({ page, goto, browser, baseURL }) => {
  // docs/architecture.md, "Charts drawn in JS": the studio repaints its spectrum and its series
  // on every pointer move over a stem. Measured at 1440x900 at 1x, and on a phone's 390x844
  // at 2x with the CPU slowed 4 times (Chromium's CPU throttling). Printed, never asserted.
  const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1].toFixed(2);
  const said = (r) =>
    `JS ${median(r.js)} ms (read back ${median(r.jsRead)} ms), Session.draw ${median(r.rust)} ms (read back ${median(r.rustRead)} ms); ` +
    `the JS path's curves (studioCurves) ${median(r.curves)} ms`;
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // paused: no walk frames between the draws
  const desk = await repaintTimes(page);
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  const p2 = await phone.newPage();
  await p2.goto(withTestSwitch(`${baseURL}/`));
  await ready(p2);
  await p2.click('#walk-play');
  const cdp = await phone.newCDPSession(p2);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
  const slow = await repaintTimes(p2);
  await phone.close();
  for (const r of [desk, slow]) for (const [k, list] of Object.entries(r)) expect(list.length, k).toBe(10);
  const load = loadavg()[0].toFixed(2);
  console.log(`      studio hover repaint, per repaint (median of 10 blocks of 10, load ${load}): 1440x900 at 1x: ${said(desk)}`);
  console.log(`      390x844 at 2x, CPU / 4: ${said(slow)}`);
});
