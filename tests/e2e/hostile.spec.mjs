// The bad-input catalogue in the browser (issue 15): every hostile case of the issue through
// the page, each timed (the slowest is printed at the end). Links and models open in the
// worker, so a hostile link never freezes the page: the main thread's longest task while one
// opens is measured here (a PerformanceObserver the test adds, not the page) and stays under
// 200 ms; a refused one leaves the work on screen as it was.
import { readFile, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect, ready, analyses, canvasData } from './fixtures.mjs';
import { denseLink } from '../fixtures/hostile/links.mjs';

const bad = join(dirname(fileURLToPath(import.meta.url)), '..', 'fixtures', 'bad');

/** The longest main-thread task the page may have while a hostile input opens, ms. */
const MAX_TASK_MS = 200;

const timings = [];
test.afterAll(() => {
  timings.sort((a, b) => b.ms - a.ms);
  console.log(`      browser catalogue: ${timings.length} cases; slowest ${timings[0]?.name} (${timings[0]?.ms.toFixed(0)} ms)`);
  for (const t of timings) console.log(`        ${t.name}: ${t.ms.toFixed(0)} ms, longest task ${t.task.toFixed(0)} ms`);
});

test.beforeEach(async ({ page }) => {
  // Long tasks from the page's start on, with their start times.
  await page.addInitScript(() => {
    window.__long = [];
    try {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) window.__long.push({ start: e.startTime, ms: e.duration });
      }).observe({ type: 'longtask' });
    } catch {
      // no long-task timing: the test's figures say 0
    }
  });
});

/**
 * Runs `act` (a hostile input given to the page showing the demo) and waits for `done`: the
 * time it took and the main thread's longest task meanwhile, recorded as case `name`.
 */
async function timed(page, name, act, done) {
  const t0 = await page.evaluate(() => performance.now());
  await act();
  await done();
  const { ms, task } = await page.evaluate(async (t0) => {
    await new Promise((r) => setTimeout(r, 100)); // a long task is reported when it ends
    const tasks = window.__long.filter((e) => e.start >= t0).map((e) => e.ms);
    return { ms: performance.now() - t0 - 100, task: Math.max(0, ...tasks) };
  }, t0);
  timings.push({ name, ms, task });
  return { ms, task };
}

/** The page with the demo on screen; returns what shows it (status, one chart's pixels). */
async function demo(page, goto) {
  await goto('/');
  await ready(page);
  return { status: await page.textContent('#status'), series: await canvasData(page, 'chart-series') };
}

/** A link pasted into the address of the open page. */
const paste = (page, m) => page.evaluate((m) => (location.hash = `#m=${m}`), m);
const alerted = (page, re) =>
  page.waitForFunction((re) => new RegExp(re).test(document.getElementById('error-text').textContent) && !document.getElementById('error').hidden, re.source, { timeout: 60000 });

/** The demo still on screen after a refusal. */
async function demoStays(page, before) {
  expect(await page.getAttribute('html', 'data-mode')).toBe('file');
  expect(await page.textContent('#status')).toContain('JONES');
  expect(await canvasData(page, 'chart-series')).toBe(before.series);
}

test('a heavy link opens off the main thread, cut to what the page shows', async ({ page, goto }) => {
  await demo(page, goto);
  const n = await analyses(page);
  // 60 signals x 8192 harmonics (6.5 KB): froze the page for 156 s.
  const link = denseLink(60, 8192);
  const { task } = await timed(page, 'link 60 x 8192 harmonics (opens)', () => paste(page, link), () =>
    page.waitForFunction((n) => Number(document.documentElement.dataset.analyses) > n, n, { timeout: 120000 }));
  expect(await page.getAttribute('html', 'data-mode')).toBe('model');
  expect(await page.textContent('#status')).toMatch(/The model has 8192 components; the page shows and walks its first 250/);
  expect(task, `longest main-thread task ${task} ms`).toBeLessThan(MAX_TASK_MS);
  // The address keeps the whole link; a reload opens it again (kept), without freezing.
  expect(await page.evaluate(() => location.hash)).toContain(link.slice(0, 200));
  await page.reload({ waitUntil: 'load' });
  await ready(page, 120000);
  expect(await page.getAttribute('html', 'data-mode')).toBe('model');
});

test('links the page refuses leave the work on screen', async ({ page, goto }) => {
  const before = await demo(page, goto);
  for (const [name, link, re] of [
    ['link of 1024 signals (over the page\'s 256)', denseLink(1024, 50), /has 1024 signals, more than the 256 this page shows/],
    ['link of 1025 signals', denseLink(1025, 2), /the signal count is 1025, more than 1024/],
    ['link at fps 5e-324', denseLink(3, 10, { fps: 5e-324 }), /fps: must be in \[0\.001, 10000\], got 5e-324/],
    ['link at fps NaN', denseLink(3, 10, { fps: NaN }), /fps: must be in \[0\.001, 10000\], got NaN/],
  ]) {
    const { task } = await timed(page, name, () => paste(page, link), () => alerted(page, re));
    expect(await page.textContent('#error-text')).toMatch(/^This link could not be opened: /);
    expect(task, `${name}: longest main-thread task ${task} ms`).toBeLessThan(MAX_TASK_MS);
    await demoStays(page, before);
  }
});

test('a link at fps 5e-324 as the first address: the demo and the message', async ({ page, goto }) => {
  // The page stuck at "Starting the WebAssembly module..." and the NaN walk came back on reload.
  await goto(`/#m=${denseLink(3, 10, { fps: 5e-324 })}`);
  await ready(page);
  expect(await page.textContent('#error-text')).toMatch(/got 5e-324/);
  expect(await page.textContent('#status')).toContain('JONES');
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  expect(await page.textContent('#status')).toContain('JONES');
});

test('a model JSON of 100,000 signals is refused in the worker', async ({ page, goto, tempDir }) => {
  const before = await demo(page, goto);
  const one = { name: 's', leg: 'front-left', joint: 'j', kind: 'angle', unit: 'deg', startFrame: 0, bias: 0, amplitude: [0, 1], phase: [0, 0] };
  const json = { schema: 'gaitwave-model', format: 1, fps: 30, strideFrames: 20, repeats: 1, components: 1, thesisExact: false, signals: Array.from({ length: 100000 }, (_, i) => ({ ...one, name: `s${i}`, joint: `j${i}` })) };
  // From a file on disk: a buffer would cross into the page through its main thread.
  const path = join(tempDir, 'wide.json');
  await writeFile(path, JSON.stringify(json));
  const { task } = await timed(page, 'model JSON of 100,000 signals', () => page.setInputFiles('#model-input', path), () =>
    alerted(page, /^wide\.json: .*1024 signals/));
  expect(task).toBeLessThan(MAX_TASK_MS);
  await demoStays(page, before);
});

test('a file of non-finite size is refused, the analysis stays', async ({ page, goto }) => {
  const before = await demo(page, goto);
  for (const file of ['coords_times_1e200.csv', 'coords_1e153.csv', 'overflow_1e309.csv', 'nan_everywhere.csv']) {
    const buffer = await readFile(join(bad, file));
    await timed(page, `file ${file}`, () => page.setInputFiles('#file-input', { name: file, mimeType: 'text/csv', buffer }), () =>
      alerted(page, new RegExp(`^${file.replace(/\./g, '\\.')}: `)));
    await demoStays(page, before);
  }
  // Nothing non-finite is kept: a reload shows the demo.
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  expect(await page.textContent('#status')).toContain('JONES');
});

test('signal names that are formulas export neutralised', async ({ page, goto }) => {
  await demo(page, goto);
  const names = ['=HYPERLINK("http://example.invalid","x")', '@SUM(A1)', '+cmd|calc', '-2+3'];
  const quote = (s) => `"${s.replace(/"/g, '""')}"`;
  let text = `# signals\ntime_s,${names.map((s) => quote(`${s}_deg`)).join(',')}\n`;
  for (let f = 0; f < 96; f++) {
    text += `${(f / 15).toFixed(4)},${names.map((_, i) => (90 + 20 * Math.sin((2 * Math.PI * f) / 24 + i)).toFixed(3)).join(',')}\n`;
  }
  const n = await analyses(page);
  await timed(page, 'signals file with formula names', () =>
    page.setInputFiles('#file-input', { name: 'formulas.csv', mimeType: 'text/csv', buffer: Buffer.from(text) }), () =>
    page.waitForFunction((n) => Number(document.documentElement.dataset.analyses) > n, n));
  const [d] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const csv = await readFile(await d.path(), 'utf8');
  const header = csv.split('\n').find((l) => l.startsWith('time_s'));
  for (const name of names) {
    const cell = quote(`'${name}_deg.raw_deg`);
    expect(header, name).toContain(cell);
  }
  expect(header.split(',').some((c) => /^[=+\-@]/.test(c)), header).toBe(false);
});
