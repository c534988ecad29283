// The timing rule of every figure bench/wasm.mjs and bench/fft1.mjs take.

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** The median over `runs` timings of `batch` back-to-back calls of `f`, in us per call. */
export function medianTime(runs, batch, f) {
  // Warm up for at least 20 calls and 0.5 s: V8 compiles wasm with its baseline compiler
  // first and tiers hot functions up to the optimising one only after a while, so a short
  // warm-up times a mix of both (a 3-call warm-up gave 7.0 ms for an analyze that takes
  // 1.5 to 2 ms once tiered up).
  const warmEnd = performance.now() + 500;
  for (let i = 0; i < Math.max(20, 2 * batch) || performance.now() < warmEnd; i++) f();
  const times = [];
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i++) f();
    times.push(((performance.now() - t0) * 1000) / batch);
  }
  return median(times);
}
