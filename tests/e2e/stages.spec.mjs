// The pipeline's controls: the K slider (mouse-free too) changes the printed error, the stride
// start (number field and a drag on the raw chart) changes the plots downstream, and one K
// change is measured: the page's own work (User Timing, `gaitwave:k-change`, split into the
// series' computation and the chart's drawing) and the time from the input event to the
// redrawn chart. The figures are printed, never asserted.
import { loadavg } from 'node:os';
import { test, expect, ready, analyses, nextAnalysis, canvasData } from './fixtures.mjs';

test('K slider changes the error, one stride harmonic a step', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.locator('#k-slider').fill('250');
  await page.waitForFunction(() => document.getElementById('k-error').textContent.includes('K = 250)'));
  const before = await page.textContent('#k-error');
  const chartBefore = await canvasData(page, 'chart-series');
  await page.locator('#k-slider').fill('15');
  await page.waitForFunction(() => document.getElementById('k-error').textContent.includes('K = 15)'));
  const after = await page.textContent('#k-error');
  expect(after).not.toBe(before);
  expect(await page.textContent('#k-value')).toBe('15');
  expect(await page.textContent('#k-harmonics')).toBe('= R·H = 5·3 (3 stride harmonics)');
  expect(await canvasData(page, 'chart-series')).not.toBe(chartBefore);
  const rms = (t) => Number(/RMS error ([\d.e+-]+)/.exec(t)[1]);
  expect(rms(after) > rms(before), `${after} vs ${before}`).toBeTruthy();
  await shots.of('#stage-series', 'k-15');
  // No dead step: the slider steps R = 5 bins, and each of the first steps changes the chart
  // and the error (K = 1, 2, 3, 4 drew the same flat line when it stepped bins).
  expect(await page.getAttribute('#k-slider', 'step')).toBe('5');
  const seen = new Set();
  const errors = new Set();
  const slider = page.locator('#k-slider');
  await slider.focus();
  await page.keyboard.press('Home');
  await page.waitForFunction(() => document.getElementById('k-error').textContent.includes('K = 1)'));
  for (let i = 0; i <= 4; i++) {
    if (i > 0) await page.keyboard.press('ArrowRight');
    await page.waitForFunction((k) => document.getElementById('k-error').textContent.includes(`K = ${k})`), Math.max(1, 5 * i));
    seen.add(await canvasData(page, 'chart-series'));
    errors.add(await page.textContent('#k-error'));
  }
  expect(seen.size, 'five steps, five pictures').toBe(5);
  expect(errors.size, 'five steps, five errors').toBe(5);
});

test('keyboard reaches the K slider', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  let reached = false;
  for (let i = 0; i < 80 && !reached; i++) {
    await page.keyboard.press('Tab');
    reached = await page.evaluate(() => document.activeElement && document.activeElement.id === 'k-slider');
  }
  expect(reached, 'Tab reaches the K slider').toBeTruthy();
  // The focus is visible.
  const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
  expect(outline).not.toBe('none');
  // The page opens building up from H = 1 (K = 5); the first key stops it where it is.
  const before = await page.textContent('#k-error');
  const k0 = Number(await page.inputValue('#k-slider'));
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((k) => document.getElementById('k-error').textContent.includes(`K = ${k})`), k0 + 10);
  expect(await page.inputValue('#k-slider'), 'two steps of R = 5 bins').toBe(String(k0 + 10));
  expect(await page.textContent('#k-error')).not.toBe(before);
  await page.keyboard.press('Home');
  await page.waitForFunction(() => document.getElementById('k-error').textContent.includes('K = 1)'));
  await shots.of('#stage-series', 'keyboard-k-1');
});

test('stride start field changes the plots', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const ids = ['chart-raw', 'chart-extension', 'chart-upsampled', 'chart-amplitude', 'chart-series'];
  const before = await Promise.all(ids.map((id) => canvasData(page, id)));
  const start = Number(await page.inputValue('#stride-start'));
  const n = await analyses(page);
  await page.fill('#stride-start', String(start - 20));
  await page.press('#stride-start', 'Enter');
  await page.locator('#stride-start').blur();
  await nextAnalysis(page, n);
  expect(await page.inputValue('#stride-start')).toBe(String(start - 20));
  expect(await page.isVisible('#error')).toBe(false);
  const after = await Promise.all(ids.map((id) => canvasData(page, id)));
  ids.forEach((id, i) => expect(after[i], `${id} redrawn differently`).not.toBe(before[i]));
  // The length field: every signal takes the new length.
  const n2 = await analyses(page);
  await page.fill('#stride-frames', '22');
  await page.locator('#stride-frames').blur();
  await nextAnalysis(page, n2);
  expect(await page.getAttribute('#sum-stride', 'data-stride')).toBe('22');
  await shots.of('#stage-raw', 'start-moved');
  // Back to the proposal.
  const n3 = await analyses(page);
  await page.click('#stride-reset');
  await nextAnalysis(page, n3);
  expect(await page.inputValue('#stride-frames')).toBe('24');
  expect(await page.inputValue('#stride-start')).toBe(String(start));
});

test('dragging the stride changes the plots', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const raw = page.locator('#chart-raw');
  await raw.scrollIntoViewIfNeeded();
  const box = await raw.boundingBox();
  const geo = await page.evaluate(() => {
    const c = document.getElementById('chart-raw');
    return { info: JSON.parse(c.dataset.info), ratio: c.width / c.clientWidth };
  });
  const cssOf = (frame) => {
    const { plot, xRange } = geo.info;
    return (plot.left + ((frame - xRange[0]) / (xRange[1] - xRange[0])) * (plot.right - plot.left)) / geo.ratio;
  };
  const start = Number(await page.inputValue('#stride-start'));
  const rawBefore = await canvasData(page, 'chart-raw');
  const extBefore = await canvasData(page, 'chart-extension');
  const n = await analyses(page);
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + cssOf(start + 8), y);
  await page.mouse.down();
  for (let f = 1; f <= 10; f++) await page.mouse.move(box.x + cssOf(start + 8 - f * 3), y);
  await page.mouse.up();
  await nextAnalysis(page, n);
  await page.waitForFunction((s) => document.getElementById('stride-start').value === String(s), start - 30);
  expect(await page.inputValue('#stride-frames'), 'a body drag keeps the length').toBe('24');
  expect(await canvasData(page, 'chart-raw')).not.toBe(rawBefore);
  expect(await canvasData(page, 'chart-extension')).not.toBe(extBefore);
  // Dragging the right edge changes the length.
  const s2 = start - 30;
  const n2 = await analyses(page);
  await page.mouse.move(box.x + cssOf(s2 + 24), y);
  await page.mouse.down();
  await page.mouse.move(box.x + cssOf(s2 + 26), y, { steps: 3 });
  await page.mouse.up();
  await nextAnalysis(page, n2);
  await page.waitForFunction(() => document.getElementById('stride-frames').value === '26');
  expect(await page.inputValue('#stride-start')).toBe(String(s2));
  await shots.of('#stage-raw', 'after-drag');
  // And the keyboard on the focused chart: ArrowRight moves the start by one frame.
  const n3 = await analyses(page);
  await raw.focus();
  await page.keyboard.press('ArrowRight');
  await nextAnalysis(page, n3);
  expect(await page.inputValue('#stride-start')).toBe(String(s2 + 1));
});

test('small multiple selects the signal', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const before = await page.inputValue('#signal');
  await page.locator('#multiples .multiple').nth(1).click();
  await page.waitForFunction((b) => document.getElementById('signal').value !== b, before);
  expect(await page.getAttribute('#multiples .multiple >> nth=1', 'aria-pressed')).toBe('true');
  expect(await page.textContent('#seam-fact')).toMatch(/LeftKnee/);
  // The picker switches leg, and the small multiples follow.
  const rear = await page.evaluate(() =>
    [...document.querySelectorAll('#signal option')].find((o) => o.textContent.startsWith('LeftHock')).value,
  );
  await page.selectOption('#signal', rear);
  await page.waitForFunction(() => document.getElementById('multiples-caption').textContent.startsWith('Rear left'));
  expect(await page.locator('#multiples .multiple[aria-pressed="true"]').textContent()).toMatch(/LeftHock/);
});

test('K change work and redraw time', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await page.locator('#chart-series').scrollIntoViewIfNeeded();
  const moves = 50;
  const r = await page.evaluate(async (moves) => {
    const names = ['gaitwave:k-change', 'gaitwave:k-change:compute', 'gaitwave:k-change:draw', 'gaitwave:k-change:walk'];
    const seen = Object.fromEntries(names.map((n) => [n, []]));
    const note = (entries) => {
      for (const e of entries) if (seen[e.name]) seen[e.name].push(e.duration);
    };
    const observer = new PerformanceObserver((list) => note(list.getEntries()));
    observer.observe({ type: 'measure' });
    const slider = document.getElementById('k-slider');
    const canvas = document.getElementById('chart-series');
    const inputToFrame = [];
    const errors = [];
    for (let i = 0; i < moves; i++) {
      const k = 1 + ((i * 97) % 250);
      const dt = await new Promise((resolve) => {
        let t0 = 0;
        canvas.addEventListener('chartdrawn', () => resolve(performance.now() - t0), { once: true });
        slider.value = String(k === Number(slider.value) ? k + 1 : k);
        t0 = performance.now();
        slider.dispatchEvent(new Event('input', { bubbles: true }));
      });
      inputToFrame.push(dt);
      errors.push(document.getElementById('k-error').textContent);
    }
    note(observer.takeRecords());
    observer.disconnect();
    return { seen, inputToFrame, errors, k: slider.value };
  }, moves);
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    const m = s.length >> 1;
    return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
  };
  const ms = (xs) => median(xs).toFixed(2);
  for (const [name, list] of Object.entries(r.seen)) {
    expect(list.length, `${name}: one measure per K change`).toBe(moves);
  }
  expect(r.inputToFrame.length).toBe(moves);
  expect(r.errors.at(-1).includes(`(K = ${r.k})`), r.errors.at(-1)).toBeTruthy();
  expect(new Set(r.errors).size > moves / 2, 'the printed error follows K').toBeTruthy();
  const load = loadavg()[0].toFixed(2);
  const w = r.seen;
  console.log(
    `      K change (median of ${moves}, load ${load}): work ${ms(w['gaitwave:k-change'])} ms ` +
      `(series compute ${ms(w['gaitwave:k-change:compute'])} ms, chart draw ${ms(w['gaitwave:k-change:draw'])} ms); ` +
      `then the walk's new model ${ms(w['gaitwave:k-change:walk'])} ms; ` +
      `input event -> chart redrawn ${ms(r.inputToFrame)} ms (includes the wait for the next animation frame)`,
  );
});
