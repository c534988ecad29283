// One FFT timed in a fresh Node process, for bench/wasm.mjs: V8 compiles a JavaScript FFT
// differently from one process to the next (fft.js took 340 us in most processes and 610 us in
// some, for the same code and input), so each FFT figure is taken in several processes.
//
//   node bench/fft1.mjs fftjs
//   node bench/fft1.mjs wasm DIR fft|realfft
//
// prints `MEDIAN <us>` (and for wasm `FLAGS`, the module's simd128 and wasm_simd): the median
// of 101 timings of 20 back-to-back transforms of 32768 points (bench/timing.mjs).

import { readFileSync } from "node:fs";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { createRequire } from "node:module";
import { medianTime } from "./timing.mjs";

const N = 32768;
const [kind, dir, which] = process.argv.slice(2);

let run;
if (kind === "fftjs") {
  const require = createRequire(join(dirname(fileURLToPath(import.meta.url)), "package.json"));
  const FFT = require("fft.js");
  const fftjs = new FFT(N);
  const input = new Float64Array(N);
  for (let i = 0; i < N; i++) {
    const x = (i / N) * 2 * Math.PI;
    input[i] = 10 * Math.cos(5 * x) + 3 * Math.sin(10 * x + 0.3) + 0.1 * Math.sin(i * 12.9898);
  }
  const out = fftjs.createComplexArray();
  run = () => fftjs.realTransform(out, input);
  run();
  // fft.js computes the same transform: bin 5 of 10 cos(5 x) is 10 N / 2.
  const bin5 = Math.hypot(out[10], out[11]);
  if (Math.abs(bin5 - (10 * N) / 2) > 1) throw new Error(`fft.js bin 5 is ${bin5}`);
} else if (kind === "wasm" && (which === "fft" || which === "realfft")) {
  const mod = await import(join(dir, "wasm_fft.js"));
  mod.initSync({ module: readFileSync(join(dir, "wasm_fft_bg.wasm")) });
  console.log(`FLAGS\tsimd128=${mod.simd128()}\twasm_simd=${mod.rustfftWasmSimd()}`);
  mod[`${which}Plan`](N);
  const go = mod[`${which}Run`];
  run = () => go(1);
} else {
  console.error("usage: node bench/fft1.mjs fftjs | wasm DIR fft|realfft");
  process.exit(2);
}

console.log(`MEDIAN\t${medianTime(101, 20, run)}`);
