// The page's half of `cargo xtask bench` (BENCHMARKS.md), in headless Chromium (Debian's
// /usr/bin/chromium driven by tests/node_modules/playwright-core), against a server the xtask
// runs on loopback:
//
//   node bench/page.mjs http://127.0.0.1:PORT/
//
// 1. Cold loads, alternating, each in a fresh browser context (its own empty HTTP cache):
//    - `page.bare_compile`: an otherwise empty page on the same origin that only runs
//      `WebAssembly.compileStreaming(fetch('pkg/gaitwave_bg.wasm'))`; the figure is the time
//      from navigation start to its promise resolving;
//    - `page.first_chart`: the page itself (the demo horse): navigation start to the first
//      stroke on any canvas (CanvasRenderingContext2D.stroke, wrapped before the page runs);
//    - `page.load_longest_task`: the longest task (Long Tasks API) that started before that
//      stroke, the task making the stroke included.
// 2. The 100,000-frame file (bench/bigfile-data.mjs) given to the page's file input:
//    `page.bigfile_worker` is the worker's own time (`data-big-worker-ms`), `page.bigfile` the
//    page's from the file's choice to the analysis on screen (`data-big-ms`), and
//    `page.bigfile_longest_task` the longest main-thread task meanwhile.
// Each figure is a median, printed as `RESULT <id> <median> us <runs> 1 <what>`.

import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { bigDlc, DEMO_PATH } from './bigfile-data.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(here, '..', 'tests', 'package.json'));
const { chromium } = require('playwright-core');

const base = process.argv[2];
if (!base) {
  console.error('usage: node bench/page.mjs http://127.0.0.1:PORT/');
  process.exit(2);
}
const LOADS = Number(process.env.GAITWAVE_BENCH_LOADS || 9);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const result = (id, ms, runs, what) => console.log(`RESULT\t${id}\t${(ms * 1000).toFixed(0)}\tus\t${runs}\t1\t${what}`);

// Long tasks from the start of the document, and the first stroke on a canvas.
// A task counts when it started before the stroke: the one that makes the stroke too (its
// entry arrives only once it has ended, after the stroke).
const probe = () => {
  window.__tasks = [];
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__tasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    // no Long Tasks API
  }
  const stroke = CanvasRenderingContext2D.prototype.stroke;
  CanvasRenderingContext2D.prototype.stroke = function (...args) {
    if (window.__firstStroke == null) window.__firstStroke = performance.now();
    return stroke.apply(this, args);
  };
};

// The bare page: served by this script (a route on the page's origin), so that www/ holds
// nothing for the benchmark.
const BARE = `<!doctype html><meta charset="utf-8"><title>bare</title><script type="module">
const t = performance.now();
WebAssembly.compileStreaming(fetch('pkg/gaitwave_bg.wasm')).then(() => { window.__compiled = performance.now(); window.__started = t; });
</script>`;

async function bareLoad() {
  const context = await browser.newContext();
  const page = await context.newPage();
  const url = new URL('__bare_compile.html', base).href;
  await page.route(url, (route) => route.fulfill({ status: 200, contentType: 'text/html; charset=utf-8', body: BARE }));
  await page.goto(url);
  await page.waitForFunction(() => window.__compiled != null, null, { timeout: 60000 });
  const ms = await page.evaluate(() => window.__compiled);
  await context.close();
  return ms;
}

async function pageLoad() {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(probe);
  const page = await context.newPage();
  await page.goto(base);
  await page.waitForFunction(() => window.__firstStroke != null, null, { timeout: 60000 });
  // The task of the stroke has ended once a later task runs; its entry is delivered soon after.
  const { first, longest } = await page.evaluate(
    () =>
      new Promise((ok) =>
        setTimeout(() => {
          const before = window.__tasks.filter(([start]) => start < window.__firstStroke);
          ok({ first: window.__firstStroke, longest: Math.max(0, ...before.map(([, d]) => d)) });
        }, 300),
      ),
  );
  await context.close();
  return { first, longest };
}

const bare = [];
const first = [];
const longest = [];
// One of each first, not counted: Chromium's own start-up (its first context and process).
await bareLoad();
await pageLoad();
for (let i = 0; i < LOADS; i++) {
  bare.push(await bareLoad());
  const p = await pageLoad();
  first.push(p.first);
  longest.push(p.longest);
}
console.log(`INFO\tpage.loads\tbare ${bare.map((x) => x.toFixed(0)).join(' ')}; first chart ${first.map((x) => x.toFixed(0)).join(' ')}; longest task ${longest.map((x) => x.toFixed(0)).join(' ')} ms`);
result('page.bare_compile', median(bare), LOADS, 'cold: WebAssembly.compileStreaming(fetch(wasm)) in an empty page, from navigation start');
result('page.first_chart', median(first), LOADS, 'cold: the page (demo), navigation start to the first stroke on a canvas');
result('page.load_longest_task', median(longest), LOADS, 'cold: the longest task started before that first stroke, its own included (Long Tasks API)');

// The large file in the page's worker.
if (process.env.GAITWAVE_BENCH_NO_BIGFILE !== '1') {
  const dir = mkdtempSync(join(tmpdir(), 'gaitwave-bench-'));
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    await page.goto(new URL('?test', base).href);
    await page.waitForSelector('html[data-ready="true"]', { timeout: 60000 });
    const demo = await page.evaluate((p) => fetch(p).then((r) => r.text()), DEMO_PATH);
    const file = join(dir, 'big-100000-frames.csv');
    writeFileSync(file, bigDlc(demo, 100000));
    const runs = [];
    for (let i = 0; i < 3; i++) {
      await page.evaluate(() => delete document.documentElement.dataset.bigMs);
      await page.setInputFiles('#file-input', file);
      await page.waitForFunction(() => document.documentElement.dataset.bigMs != null, null, { timeout: 300000 });
      runs.push(await page.evaluate(() => ({ ...document.documentElement.dataset })));
    }
    await context.close();
    const of = (key) => runs.map((r) => Number(r[key]));
    console.log(`INFO\tpage.bigfile.runs\tworker ${of('bigWorkerMs').join(' ')}; page ${of('bigMs').join(' ')}; longest task ${of('bigLongestTask').join(' ')} ms`);
    result('page.bigfile_worker', median(of('bigWorkerMs')), runs.length, "100000 frames x 60 columns: the page's worker, reading to result (data-big-worker-ms)");
    result('page.bigfile', median(of('bigMs')), runs.length, 'the same, from the file input to the analysis on screen (data-big-ms)');
    result('page.bigfile_longest_task', median(of('bigLongestTask')), runs.length, 'the longest main-thread task meanwhile');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
await browser.close();
