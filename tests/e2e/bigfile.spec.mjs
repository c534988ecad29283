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

  // A frame counter and the longest gap between frames, from now on.
  await page.evaluate(() => {
    window.__gap = 0;
    window.__frames = 0;
    let last = performance.now();
    const tick = (now) => {
      window.__gap = Math.max(window.__gap, now - last);
      last = now;
      window.__frames += 1;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const n = await analyses(page);
  const started = Date.now();
  await page.setInputFiles('#file-input', file);
  await page.waitForSelector('#progress:not([hidden])', { timeout: 30000 });
  expect(await page.textContent('#progress-text')).toMatch(/(Reading|Analysing) big-100000-frames\.csv… \d+\.\d s/);
  await shots.of('.panel.data', 'progress');
  // While the worker works: frames keep coming and a click is handled at once.
  const samples = [];
  while ((await analyses(page)) === n) {
    const f0 = await page.evaluate(() => window.__frames);
    const t0 = Date.now();
    const pressedBefore = await page.getAttribute('#walk-play', 'aria-pressed');
    await page.click('#walk-play', { timeout: 5000 });
    const clickMs = Date.now() - t0;
    expect(await page.getAttribute('#walk-play', 'aria-pressed'), 'the click was handled').not.toBe(pressedBefore);
    // Short windows, so that a file analysed in about a second is still sampled twice.
    await page.waitForTimeout(100);
    const f1 = await page.evaluate(() => window.__frames);
    samples.push({ frames: f1 - f0, ms: Date.now() - t0, clickMs });
    if (Date.now() - started > 240000) throw new Error('the large file took more than 4 minutes');
  }
  const seconds = (Date.now() - started) / 1000;
  const stats = await page.evaluate(() => ({
    gap: window.__gap,
    bigMs: Number(document.documentElement.dataset.bigMs),
    workerMs: Number(document.documentElement.dataset.bigWorkerMs),
    longest: Number(document.documentElement.dataset.bigLongestTask || 0),
  }));
  console.log('      status: ' + (await page.textContent('#status')));
  expect(await page.getAttribute('html', 'data-mode')).toBe('big');
  expect(await page.textContent('#status')).toMatch(/Analysed big-100000-frames\.csv: 22 signals, 100000 frames at 15 fps/);
  expect(await page.isVisible('#error'), await page.textContent('#error-text')).toBe(false);
  expect(samples.length >= 2, 'sampled while it ran').toBeTruthy();
  // At least 10 frames a second in every window but the last (5 per 500 ms before).
  for (const s of samples.slice(0, -1)) expect(s.frames * 100 >= s.ms, `frames kept coming (${JSON.stringify(samples)})`).toBeTruthy();
  const maxClick = Math.max(...samples.map((s) => s.clickMs));
  console.log(
    `      analysed in ${seconds.toFixed(1)} s (worker ${(stats.workerMs / 1000).toFixed(1)} s); longest main-thread task ` +
      `${stats.longest} ms; longest gap between frames ${stats.gap.toFixed(0)} ms; slowest click ${maxClick} ms; ` +
      `${samples.length} samples`,
  );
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
