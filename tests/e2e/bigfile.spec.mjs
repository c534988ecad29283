// Big but valid input stays responsive (issue 6, the page): a 100,000-frame, 60-column
// DeepLabCut CSV (made here from the demo clip, about 54 MB) is read and analysed in the
// worker while the page keeps drawing frames and answering clicks, with a progress line.
// The file is written into the test's `tempDir`, which is removed when the test ends.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { test, expect, ready, analyses, kept } from './fixtures.mjs';
// The file is the benchmark's (cargo xtask bench times it in the page and in Node).
import { bigDlc } from '../../bench/bigfile-data.mjs';

test.describe.configure({ timeout: 300000 });

test('a 100000-frame file keeps the page responsive', async ({ page, goto, shots, tempDir }) => {
  await goto('/');
  await ready(page);
  const demo = await page.evaluate(() => fetch('samples/20210201_JONES_WALK_12_1612185743461.csv').then((r) => r.text()));
  const text = bigDlc(demo, 100000);
  expect(text.split('\n')[3].split(',').length).toBe(61);
  const file = join(tempDir, 'big-100000-frames.csv');
  writeFileSync(file, text);
  console.log(`      file: 100000 frames, 60 data columns, ${(text.length / 1048576).toFixed(1)} MB`);

  // Every frame's time, from now on, kept in the page: what the frame rate was while the
  // worker worked is read from them afterwards, however long the work took (sampling it from
  // here, one round trip at a time, saw only one window of a file analysed in 1.1 s).
  await page.evaluate(() => {
    window.__times = [];
    const tick = (now) => {
      window.__times.push(now);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const n = await analyses(page);
  const started = Date.now();
  const startedAt = await page.evaluate(() => performance.now());
  await page.setInputFiles('#file-input', file);
  await page.waitForSelector('#progress:not([hidden])', { timeout: 30000 });
  expect(await page.textContent('#progress-text')).toMatch(/(Reading|Analysing) big-100000-frames\.csv… \d+\.\d s/);
  // While the worker works, a click is handled at once.
  const clicks = [];
  while ((await analyses(page)) === n) {
    if (clicks.length === 0) await shots.of('.panel.data', 'progress');
    const t0 = Date.now();
    const pressedBefore = await page.getAttribute('#walk-play', 'aria-pressed');
    await page.click('#walk-play', { timeout: 5000 });
    clicks.push(Date.now() - t0);
    expect(await page.getAttribute('#walk-play', 'aria-pressed'), 'the click was handled').not.toBe(pressedBefore);
    await page.waitForTimeout(100);
    if (Date.now() - started > 240000) throw new Error('the large file took more than 4 minutes');
  }
  const seconds = (Date.now() - started) / 1000;
  const stats = await page.evaluate((from) => {
    const to = performance.now();
    const t = window.__times.filter((x) => x >= from);
    // The fewest frames in any 500 ms from the file's choice to its result on screen (windows
    // a quarter-second apart; none when that took under 500 ms), and the longest gap.
    let fewest = Infinity;
    for (let w = from; w + 500 <= to; w += 250) fewest = Math.min(fewest, t.filter((x) => x >= w && x < w + 500).length);
    let gap = 0;
    for (let i = 1; i < t.length; i++) gap = Math.max(gap, t[i] - t[i - 1]);
    return {
      fewest,
      gap,
      workerMs: Number(document.documentElement.dataset.bigWorkerMs),
      longest: Number(document.documentElement.dataset.bigLongestTask || 0),
    };
  }, startedAt);
  console.log('      status: ' + (await page.textContent('#status')));
  expect(await page.getAttribute('html', 'data-mode')).toBe('big');
  expect(await page.textContent('#status')).toMatch(/Analysed big-100000-frames\.csv: 22 signals, 100000 frames at 15 fps/);
  expect(await page.isVisible('#error'), await page.textContent('#error-text')).toBe(false);
  expect(clicks.length >= 1, 'a click while it ran').toBeTruthy();
  console.log(
    `      analysed in ${seconds.toFixed(1)} s (worker ${(stats.workerMs / 1000).toFixed(1)} s); longest main-thread task ` +
      `${stats.longest} ms; longest gap between frames ${stats.gap.toFixed(0)} ms; fewest frames in 500 ms ` +
      `${stats.fewest}; slowest click ${Math.max(...clicks)} ms; ${clicks.length} clicks`,
  );
  // At least 10 frames a second throughout (5 in every 500 ms), and no gap of 2 s.
  expect(stats.fewest >= 5, `frames kept coming (fewest in 500 ms: ${stats.fewest})`).toBeTruthy();
  expect(stats.gap < 2000, `no frame gap of 2 s or more (longest ${stats.gap.toFixed(0)} ms)`).toBeTruthy();
  // The model's charts and the walk are there.
  for (const id of ['chart-amplitude', 'chart-series']) {
    expect(JSON.parse(await page.getAttribute(`#${id}`, 'data-info')).plot.right > 0).toBeTruthy();
  }
  expect(await page.isVisible('#walk-side')).toBe(true);
  await shots.page('big-file-analysed');
  // Kept as a Blob in IndexedDB: a reload analyses it again in the worker.
  await kept(page, 60000);
  await page.reload({ waitUntil: 'load' });
  await ready(page, 120000);
  expect(await page.getAttribute('html', 'data-mode')).toBe('big');
  expect(await page.textContent('#status')).toMatch(/Analysed big-100000-frames\.csv: .*Restored from your last visit/);
});
