// The wasm half of `cargo xtask bench` (BENCHMARKS.md): the shipped package (www/pkg, simd128),
// its scalar twin, the bench-only FFT modules of bench/wasm-fft and fft.js, timed in one Node
// process with performance.now(). Each figure is one line
//   RESULT <id> <median> <unit> <runs> <batch> <what>
// (the median over `runs` timings, each the mean of `batch` back-to-back calls).
//
//   node bench/wasm.mjs SIGNALS_CSV HORSE_CSV BENCH_DIR
//
// BENCH_DIR (target/bench) holds pkg-scalar/ and fft-{simd,scalar,feature-only}/, all built
// by `cargo xtask bench`; the inputs are the seeded files it writes there.

import { readFileSync, statSync } from "node:fs";
import { gzipSync } from "node:zlib";
import { join, dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { createRequire } from "node:module";
import { execFileSync } from "node:child_process";
import { medianTime } from "./timing.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..");
const [signalsPath, horsePath, benchArg] = process.argv.slice(2);
if (!benchArg) {
  console.error("usage: node bench/wasm.mjs SIGNALS_CSV HORSE_CSV BENCH_DIR");
  process.exit(2);
}
const benchDir = resolve(benchArg);
const signals = readFileSync(signalsPath, "utf8");
const horse = readFileSync(horsePath, "utf8");

// The analysis options, the same in every runner (BENCHMARKS.md, "Inputs", lists them).
const options = { fps: 24, strideFrames: 30, startFrame: 10, repeats: 5, samples: 32768, components: 250 };
/** Times `f` ([`medianTime`]) and prints the median per call in us. */
function measure(id, what, runs, batch, f) {
  const m = medianTime(runs, batch, f);
  console.log(`RESULT\t${id}\t${m.toFixed(3)}\tus\t${runs}\t${batch}\t${what}`);
  return m;
}

async function loadPackage(dir, name) {
  const mod = await import(join(dir, `${name}.js`));
  mod.initSync({ module: readFileSync(join(dir, `${name}_bg.wasm`)) });
  return mod;
}

// 2. One 32768-point forward real FFT: bench/wasm-fft in three builds, and fft.js. Each FFT
// is timed in PROCESSES fresh Node processes (bench/fft1.mjs) and its figure is the lowest of
// their medians, the same rule for every FFT: V8 compiles fft.js differently from one process
// to the next (340 us in most, 610 us in some), which a single in-process figure cannot show.
// They run first, before this process loads any wasm: V8 compiles a loaded module on
// background threads, which took a core from the FFT processes (a 135 us FFT read 245-353 us).
const PROCESSES = 5;
function inProcesses(id, what, args) {
  const medians = [];
  for (let p = 0; p < PROCESSES; p++) {
    const out = execFileSync(process.execPath, [join(here, "fft1.mjs"), ...args], { encoding: "utf8" });
    const m = /^MEDIAN\t(\S+)$/m.exec(out);
    if (!m) throw new Error(`${id}: bench/fft1.mjs printed ${out}`);
    medians.push(Number(m[1]));
    const flags = /^FLAGS\t(.*)$/m.exec(out);
    if (flags && p === 0) console.log(`INFO\t${id}\t${flags[1]}`);
  }
  console.log(`INFO\t${id}.processes\t${medians.map((m) => m.toFixed(1)).join(" ")}`);
  console.log(`RESULT\t${id}\t${Math.min(...medians).toFixed(3)}\tus\t101\t20\t${what}; lowest median of ${PROCESSES} processes`);
}
// gaitwave's FFT (crate/core/src/fft.rs) in each build, and realfft, which it replaced, in the
// simd128 build as the reference.
const fftBuilds = [
  ["wasm.fft", "fft-simd", "gaitwave::fft 32768, +simd128 and rustfft wasm_simd"],
  ["wasm_scalar.fft", "fft-scalar", "gaitwave::fft 32768, scalar (no simd128, no wasm_simd)"],
  ["wasm_feature_only.fft", "fft-feature-only", "gaitwave::fft 32768, rustfft wasm_simd without simd128"],
];
for (const [id, dir, what] of fftBuilds) {
  inProcesses(id, `${what} (one copy of the input into its buffer)`, ["wasm", join(benchDir, dir), "fft"]);
  if (dir === "fft-simd") {
    inProcesses("wasm.realfft", "realfft 32768, +simd128 and rustfft wasm_simd (copy in + transform)", ["wasm", join(benchDir, dir), "realfft"]);
  }
}

const require = createRequire(join(here, "package.json"));
const fftjsVersion = JSON.parse(readFileSync(require.resolve("fft.js/package.json"), "utf8")).version;
inProcesses("fftjs.fft", `fft.js ${fftjsVersion} realTransform, 32768 (half spectrum, like realfft)`, ["fftjs"]);

const simd = await loadPackage(join(root, "www", "pkg"), "gaitwave");
const scalar = await loadPackage(join(benchDir, "pkg-scalar"), "gaitwave");
if (!simd.simdEnabled() || scalar.simdEnabled()) {
  throw new Error(`wrong builds: www/pkg simd128=${simd.simdEnabled()}, pkg-scalar simd128=${scalar.simdEnabled()}`);
}

// 1. analyze of the 16-signal animal, result serialised to JS objects (what the page gets).
const first = simd.analyze(signals, options);
if (first.signals.length !== 16) throw new Error(`expected 16 signals, got ${first.signals.length}`);
console.log(`CHECK\tsignal0.rmsError\t${first.signals[0].rmsError.toExponential(12)}\tsignal0.amplitude5\t${first.signals[0].amplitude[5].toExponential(12)}`);
measure("wasm.analyze", "analyze(text, options), 16 signals, simd128 package (www/pkg)", 101, 1, () => simd.analyze(signals, options));
measure("wasm_scalar.analyze", "analyze(text, options), 16 signals, scalar package", 101, 1, () => scalar.analyze(signals, options));

// 3. One K change on one signal: Session.seriesError with alternating K (the session caches
// the last (signal, K), so alternating forces a new series: 4096 points over the period, what
// the page draws, and its error on the stride grid).
const session = new simd.Session();
session.load(signals, options);
let k = 249;
measure("wasm.k_change", "Session.seriesError(0, k), k alternating 249/250 (series at chart resolution, 4096 points, and its stride-grid error; no redraw)", 101, 10, () => {
  k = k === 249 ? 250 : 249;
  return session.seriesError(0, k);
});

// 4. One rig pose for four legs (Walker.pose plays the compiled walk and serialises the pose).
const horseSession = new simd.Session();
const horseResult = horseSession.load(horse, { fps: 24, strideFrames: 30 });
const walker = horseSession.walker();
const legs = walker.pose(0).legs.length;
if (legs !== 4) throw new Error(`expected a four-leg rig, got ${legs} legs (${horseResult.signals.length} signals)`);
let t = 0;
measure("wasm.pose", "Session.walker().pose(t), four legs, to a JS object", 101, 50, () => {
  t += 0.013;
  return walker.pose(t);
});

// Sizes of the shipped package's wasm (and of the scalar twin).
for (const [id, file] of [
  ["size.wasm", join(root, "www", "pkg", "gaitwave_bg.wasm")],
  ["size_scalar.wasm", join(benchDir, "pkg-scalar", "gaitwave_bg.wasm")],
]) {
  const bytes = readFileSync(file);
  console.log(`RESULT\t${id}.raw\t${statSync(file).size}\tbytes\t1\t1\t${file.slice(root.length + 1)} raw`);
  console.log(`RESULT\t${id}.gzip\t${gzipSync(bytes, { level: 9 }).length}\tbytes\t1\t1\t${file.slice(root.length + 1)} gzip -9`);
}
