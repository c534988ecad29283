// Gait events on the page: the footfall (Hildebrand) diagram with its numbers, the stride
// model choice, the frame-rate prompt for a file without a time column, and the stride
// control inside a "no stride" message.
import { test, expect, ready, analyses, nextAnalysis, canvasData, dataFile } from './fixtures.mjs';

test('the footfall diagram shows the stances, duty factors, phases and the gait', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.waitForSelector('#footfall:not([hidden])');
  const chart = page.locator('#footfall-chart');
  expect(await chart.getAttribute('role')).toBe('img');
  expect(await chart.getAttribute('aria-label')).toMatch(/footfall/);
  expect(await chart.getAttribute('aria-label')).toMatch(/lateral-sequence walk/);
  expect(await page.textContent('#footfall-caption')).toMatch(/^Each row is one foot: .*\.$/);
  const numbers = await page.textContent('#footfall-numbers');
  expect(numbers).toMatch(/lateral-sequence walk: hind duty factor 0\.\d\d .* fore footfall 0\.\d\d of the cycle/);
  expect(numbers).toMatch(/Duty factors.*front left 0\.\d\d/);
  expect(numbers).toMatch(/the thesis assumes 0\.50/);
  expect(numbers).toMatch(/24 frames from the cycles/);
  // Stance bars were drawn: the canvas is not blank, and it is as wide as its box.
  const blank = await page.evaluate(() => {
    const c = document.getElementById('footfall-chart');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let inked = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) inked++;
    return { inked, width: c.width, css: c.clientWidth };
  });
  expect(blank.inked).toBeGreaterThan(1000);
  expect(blank.width).toBeGreaterThanOrEqual(blank.css);
  await shots.of('#footfall', 'footfall');
});

test('the stride model is one stride or the mean of the cycles', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.waitForSelector('#footfall:not([hidden])');
  expect(await page.inputValue('#stride-model')).toBe('one');
  expect(await page.textContent('#footfall-numbers')).toMatch(/one stride of the clip/);
  const before = await canvasData(page, 'footfall-chart');
  const rawBefore = await canvasData(page, 'chart-raw');
  const n = await analyses(page);
  await page.selectOption('#stride-model', 'mean');
  await nextAnalysis(page, n);
  await page.waitForFunction(() => /the mean of \d+ cycles/.test(document.getElementById('footfall-numbers').textContent));
  expect(await page.isVisible('#error')).toBe(false);
  // The averaged cycles are shaded behind the bars; the raw chart gets their mean and SD band.
  expect(await canvasData(page, 'footfall-chart')).not.toBe(before);
  expect(await canvasData(page, 'chart-raw')).not.toBe(rawBefore);
  await shots.of('#chart-raw', 'mean-band');
  await shots.of('#footfall', 'mean-stride');
  // Undo goes back to one stride.
  const m = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, m);
  expect(await page.inputValue('#stride-model')).toBe('one');
});

test('an upload without a time column asks for its frame rate', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  // The demo's rate is known: no prompt.
  expect(await page.isVisible('#fps-prompt')).toBe(false);
  const n = await analyses(page);
  await page.setInputFiles('#file-input', dataFile('niknejad-dlc-horse/20210201_cojac_walk_44_1612197647308.csv'));
  await nextAnalysis(page, n);
  await page.waitForSelector('#fps-prompt:not([hidden])');
  expect(await page.textContent('#fps-prompt-text')).toMatch(/no time column: 15 fps is assumed/);
  expect(await page.getAttribute('#fps', 'data-assumed')).toBe('true');
  expect(await page.textContent('#sum-frames')).toMatch(/frame rate assumed/);
  await shots.of('.panel.data', 'fps-prompt');
  const m = await analyses(page);
  await page.click('#fps-confirm');
  await nextAnalysis(page, m);
  expect(await page.isVisible('#fps-prompt')).toBe(false);
  expect(await page.getAttribute('#fps', 'data-assumed')).toBe(null);
  expect(await page.textContent('#sum-frames')).not.toMatch(/assumed/);
});

test('a clip with no stride offers a stride control in the message', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const n = await analyses(page);
  // 20 frames of a 24-frame stride: neither the signals nor the feet give a stride.
  await page.setInputFiles('#file-input', dataFile('../bad/short_clip_dlc.csv'));
  await page.waitForSelector('#error:not([hidden])');
  expect(await page.textContent('#error-text')).toMatch(/^short_clip_dlc\.csv: no clear stride/);
  await page.waitForSelector('#error-stride:not([hidden])');
  // The message is where the user is looking.
  const box = await page.locator('#error').boundingBox();
  const viewport = page.viewportSize();
  expect(box.y >= 0 && box.y + box.height <= viewport.height).toBeTruthy();
  await shots.of('#error', 'stride-control');
  expect(await analyses(page)).toBe(n);
  // A setting touched now applies to the refused file, not to the demo still on screen.
  await page.fill('#fps', '14');
  await page.press('#fps', 'Tab');
  await page.waitForFunction(() => /^short_clip_dlc\.csv: no clear stride/.test(document.getElementById('error-text').textContent));
  expect(await analyses(page)).toBe(n);
  expect(await page.inputValue('#stride-frames')).toBe('24');
  await page.waitForSelector('#error-stride:not([hidden])');
  await page.fill('#error-stride-frames', '8');
  await page.click('#error-stride-apply');
  await nextAnalysis(page, n);
  expect(await page.isVisible('#error')).toBe(false);
  expect(await page.textContent('#status')).toMatch(/Analysed short_clip_dlc\.csv/);
  expect(await page.inputValue('#stride-frames')).toBe('8');
  expect(await page.textContent('#sum-frames')).toMatch(/at 14 fps/);
});

test('a file waiting for its joint map gets the stride control where no stride is found', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  // 20 frames of a made-up animal (points a, b, c, d) striding every 18: its names fit no
  // preset, and once mapped it holds no stride twice.
  const rows = ['frame,a_x,a_y,b_x,b_y,c_x,c_y,d_x,d_y'];
  for (let f = 0; f < 20; f++) {
    const w = (2 * Math.PI * f) / 18;
    const ax = 100 + 3 * f;
    const bx = ax + 20 * Math.sin(w);
    const cx = bx + 15 * Math.sin(w + 1);
    const dx = cx + 10 * Math.sin(w + 2);
    rows.push([f, ax, 100, bx, 150, cx, 200, dx, 240].map((v) => v.toFixed(3)).join(','));
  }
  const n = await analyses(page);
  await page.setInputFiles('#file-input', { name: 'stub.csv', mimeType: 'text/csv', buffer: Buffer.from(rows.join('\n')) });
  await page.waitForSelector('#jointmap[open] #jointmap-hint:not([hidden])');
  // A setting touched while the file waits for its joint map is the file's.
  await page.fill('#fps', '12');
  await page.press('#fps', 'Tab');
  expect(await analyses(page)).toBe(n);
  const leg = page.locator('.jm-leg[data-leg="front-left"]');
  for (const [i, p] of ['a', 'b', 'c', 'd'].entries()) {
    if ((await leg.locator('select').count()) <= i) await leg.getByRole('button', { name: 'Add point' }).click();
    await leg.locator('select').nth(i).selectOption(p);
  }
  await page.click('#jm-apply');
  await page.waitForSelector('#error:not([hidden])');
  expect(await page.textContent('#error-text')).toMatch(/^stub\.csv: no (clear stride|stride found)/);
  // The stride control is in the message, and the message where the user is looking.
  await page.waitForSelector('#error-stride:not([hidden])');
  const box = await page.locator('#error').boundingBox();
  const viewport = page.viewportSize();
  expect(box.y >= 0 && box.y + box.height <= viewport.height).toBeTruthy();
  await shots.of('#error', 'stride-control-jointmap');
  expect(await analyses(page)).toBe(n);
  await page.fill('#error-stride-frames', '9');
  await page.click('#error-stride-apply');
  await nextAnalysis(page, n);
  expect(await page.isVisible('#error')).toBe(false);
  expect(await page.textContent('#status')).toMatch(/Analysed stub\.csv/);
  expect(await page.inputValue('#stride-frames')).toBe('9');
  expect(await page.textContent('#sum-frames')).toMatch(/at 12 fps/);
});

test('the footfall diagram reads out which feet are on the ground and exports as SVG', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await page.waitForSelector('#footfall:not([hidden])');
  const chart = page.locator('#footfall-chart');
  await chart.scrollIntoViewIfNeeded();
  const b = await chart.boundingBox();
  await chart.hover({ position: { x: b.width * 0.6, y: b.height * 0.5 } });
  await page.waitForFunction(() => /^frame \d+: on the ground /.test(document.getElementById('footfall-readout').textContent));
  expect(await page.textContent('#footfall-readout')).toMatch(/^frame \d+: on the ground [a-z ,]+; in the air [a-z ,]+/);
  // The same chart as an SVG document, from the crate's SVG backend.
  await page.selectOption('#export-chart', 'footfall');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-svg')]);
  expect(download.suggestedFilename()).toBe('gaitwave-footfall.svg');
  const svg = await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8'));
  expect(svg).toMatch(/^<svg/);
  expect(svg).toMatch(/Footfalls: lateral-sequence walk/);
});
