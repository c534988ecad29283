// The 100,000-frame, 60-column file (bench/bigfile-data.mjs) through the API in Node: the
// figure the page's worker is compared with (bench/page.mjs). Part of `cargo xtask bench`.
//
//   node bench/bigfile.mjs
//
// Prints `RESULT` lines (BENCHMARKS.md): `api.bigfile` is `analyze(text, options)` with the
// page's options; `api.bigfile.open` is the one call the worker makes
// (`Session.loadDescribed(text, options, false)`: read once, described and analysed, no `raw`
// arrays); `api.bigfile.describe` and `api.bigfile.load` the two it made before, timed apart.

import { readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bigDlc, DEMO_PATH, PAGE_OPTIONS } from './bigfile-data.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const mod = await import(join(root, 'www', 'pkg', 'gaitwave.js'));
mod.initSync({ module: readFileSync(join(root, 'www', 'pkg', 'gaitwave_bg.wasm')) });
const text = bigDlc(readFileSync(join(root, 'www', DEMO_PATH), 'utf8'), 100000);
console.log(`INFO\tbigfile\t100000 frames, 60 data columns, ${(text.length / 1e6).toFixed(1)} MB`);

/** The median of `runs` timings of `f` in us (a large file: few runs, one warm-up). */
function median(runs, f) {
  f();
  const t = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    f();
    t.push((performance.now() - t0) * 1000);
  }
  t.sort((a, b) => a - b);
  return t[runs >> 1];
}
const RUNS = 5;
const report = (id, what, us) => console.log(`RESULT\t${id}\t${us.toFixed(0)}\tus\t${RUNS}\t1\t${what}`);

const result = mod.analyze(text, PAGE_OPTIONS);
if (result.signals.length !== 22) throw new Error(`expected 22 signals, got ${result.signals.length}`);
report('api.bigfile', 'analyze(text, page options) of 100000 frames x 60 columns, Node', median(RUNS, () => mod.analyze(text, PAGE_OPTIONS)));
report('api.bigfile.describe', 'describe(text), the same file', median(RUNS, () => mod.describe(text)));
const session = new mod.Session();
report('api.bigfile.load', 'Session.load(text, page options), the same file', median(RUNS, () => session.load(text, PAGE_OPTIONS)));
report('api.bigfile.open', "Session.loadDescribed(text, page options, false), the worker's one call", median(RUNS, () => session.loadDescribed(text, PAGE_OPTIONS, false)));
session.free();
