// The headless API exactly as README.md documents it: the --target web package loaded in
// Node with initSync, then analyze and synthesize on the real horse clips.
// Run by `cargo xtask test` (after the package build) as `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const { initSync, analyze, describe, palette, synthesize, simdEnabled } = await import(
  join(root, "www", "pkg", "gaitwave.js")
);
initSync({ module: readFileSync(join(root, "www", "pkg", "gaitwave_bg.wasm")) });

const horses = join(root, "tests", "fixtures", "data", "niknejad-dlc-horse");
const clip = (stem) =>
  readFileSync(join(horses, readdirSync(horses).find((f) => f.includes(stem) && f.endsWith(".csv"))), "utf8");

test("the package is the simd128 build", () => {
  assert.equal(simdEnabled(), true);
});

test("analyze returns the documented result for every horse clip", () => {
  const expected = { JONES: 24, cojac: 23, bob: 21, rico: 20, tula: 22 };
  for (const [stem, stride] of Object.entries(expected)) {
    const a = analyze(clip(stem), { fps: 15 });
    assert.ok(Math.abs(a.strideFrames - stride) <= 1, `${stem}: stride ${a.strideFrames}`);
    assert.equal(a.fps, 15);
    assert.equal(a.legs.length, 4);
    assert.equal(a.sideLags.length, 2);
    for (const s of a.signals) {
      assert.equal(s.amplitude.length, 251);
      assert.equal(s.phase.length, 251);
      assert.equal(s.raw.length, a.frames);
      assert.ok(["angle", "x", "y"].includes(s.kind));
      if (s.kind === "angle") assert.ok(s.rmsError < 0.5, `${stem} ${s.name}: ${s.rmsError}`);
    }
    // The whole result is plain data: arrays, not typed arrays, and it survives JSON.
    for (const v of [a.signals[0].amplitude, a.signals[0].phase, a.signals[0].raw, a.model.signals[0].amplitude]) {
      assert.ok(Array.isArray(v), `${stem}: plain array`);
    }
    assert.deepEqual(JSON.parse(JSON.stringify(a)), a);
    assert.deepEqual(a.model.signals[0].amplitude, a.signals[0].amplitude);
    const copy = JSON.parse(JSON.stringify(a.model));
    const out = synthesize(copy, new Float64Array([0, 0.5, 1]));
    assert.equal(out.length, a.signals.length);
    assert.ok(out[0].values instanceof Float64Array);
    assert.equal(out[0].values.length, 3);
  }
});

test("bad input throws an Error and the module keeps working", () => {
  for (const [text, options, part] of [
    ["", undefined, ""],
    ["frame,a_x,a_y\n0,1,abc\n", undefined, "line 2"],
    [clip("JONES"), { fps: 0 }, "fps"],
    [clip("JONES"), { fps: "15" }, "options"],
    [clip("JONES"), { frameRate: 15 }, "frameRate"],
    [clip("JONES"), { chains: [{ leg: "front-middle", points: ["Withers", "LeftKnee"] }] }, "options"],
  ]) {
    assert.throws(
      () => analyze(text, options),
      (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && e.message.includes(part),
    );
  }
  assert.throws(() => synthesize({}, new Float64Array([0])), Error);
  assert.equal(analyze(clip("JONES"), { fps: 15 }).strideFrames, 24);
});

// Sixteen analyses of one clip in one module must give one result: the wasm core keeps no
// state between calls (no cache, no RNG, no growing scratch buffer changing a sum's order)
// that could change a value. The median time is printed for the log only; bench/wasm.mjs is
// where analyze is timed (warmed up, 101 runs, its figure in BENCHMARKS.md).
test("repeated analyze of the JONES clip gives identical results (median time printed)", () => {
  const text = clip("JONES");
  const first = analyze(text, { fps: 15 });
  assert.equal(first.strideFrames, 24);
  const times = [];
  for (let i = 0; i < 15; i++) {
    const t0 = performance.now();
    const again = analyze(text, { fps: 15 });
    times.push(performance.now() - t0);
    assert.deepStrictEqual(again, first, `run ${i + 2} differs from the first`);
  }
  // A clock that did not advance, or ran backwards, would make the printed figure a lie.
  assert.ok(times.every((t) => Number.isFinite(t) && t >= 0), `times ${times}`);
  times.sort((a, b) => a - b);
  assert.ok(times[7] > 0, `median ${times[7]} ms: performance.now() did not advance`);
  console.log(`analyze(JONES, { fps: 15 }) in Node: median ${times[7].toFixed(1)} ms over 15 runs`);
});

test("text reaches the core intact: accents, CJK, emoji, lone surrogates, megabytes", () => {
  const names = ["Épaule", "肩", "Coude🐴", "bad\uD800name"];
  const header = ["frame", ...names.flatMap((n) => [`${n}_x`, `${n}_y`])].join(",");
  const row = (f) => [f, ...names.flatMap((_, i) => [10 * i + f, 5 * i - f])].join(",");
  const small = [header, row(0), row(1), row(2)].join("\n") + "\n";
  const d = describe(small);
  // A lone surrogate has no UTF-8 form: the encoder writes U+FFFD, as TextEncoder does.
  assert.deepEqual(d.points, ["Épaule", "肩", "Coude🐴", "bad\uFFFDname"]);
  assert.equal(d.frames, 3);
  // Over a million UTF-16 units of 3-byte characters, then ASCII: read in several chunks.
  const comment = "# " + "肩".repeat(1_200_000) + "\n";
  const signals = ["frame,Épaule_deg,Coude🐴_deg", ...Array.from({ length: 100 }, (_, f) => `${f},${f % 7},${f % 5}`)];
  const b = describe(comment + signals.join("\n") + "\n");
  assert.deepEqual(b.points, ["Épaule_deg", "Coude🐴_deg"]);
  assert.equal(b.frames, 100);
});

test("gait events: stances, cycles, duty factors, limb phases and the gait's name", () => {
  for (const stem of ["JONES", "cojac", "bob", "rico", "tula"]) {
    const a = analyze(clip(stem), { fps: 15 });
    assert.equal(a.strideSource, "cycles", stem);
    assert.equal(a.strideFromCycles.strideFrames, a.strideFrames, stem);
    assert.ok(a.strideFromCycles.confidence > 0 && a.strideFromCycles.confidence <= 1);
    assert.equal(a.gait.name, "lateral-sequence walk", stem);
    assert.ok(a.gait.hindDutyFactor > 0.5 && a.gait.foreLagFraction > 0.125 && a.gait.foreLagFraction < 0.375);
    assert.ok(["rear-left", "rear-right"].includes(a.limbPhases.reference));
    assert.ok(Math.abs(a.limbPhases.forePair.fraction - 0.5) < 0.1, `${stem}: fore pair`);
    let cycles = 0;
    for (const leg of a.legs) {
      for (const s of leg.stances) {
        // 0-based file frames, the count firstRow uses, strike before foot off.
        assert.ok(Number.isInteger(s.start) && s.start >= a.firstRow && s.start < s.end);
        assert.ok(s.end <= a.firstRow + a.frames);
      }
      for (const c of leg.cycles) assert.ok(c.start < c.end && c.stanceFrames < c.end - c.start);
      cycles += leg.cycles.length;
      if (leg.cycles.length > 0) {
        // A walk's duty factor (0.5 to 0.85: the events of docs/gait-events.md section 1 give
        // 0.58 to 0.82 over the 19 legs with cycles of these clips; the old speed thresholds, which drew stances about two
        // frames long, gave 0.65 to 0.8).
        assert.ok(leg.dutyFactor > 0.5 && leg.dutyFactor < 0.85, `${stem} ${leg.leg}: ${leg.dutyFactor}`);
        assert.ok(Math.abs(leg.cycleMeanS - leg.cycleMeanFrames / 15) < 1e-12);
      }
      if (leg.cycles.length > 1) assert.ok(Math.abs(leg.cycleCv - leg.cycleSdFrames / leg.cycleMeanFrames) < 1e-12);
    }
    assert.ok(cycles >= 2, stem);
    assert.equal(a.model.strideModel, "one");
    assert.deepEqual(a.meanCycles, []);
  }
});

test("strideModel mean: the cycles' mean stride with its SD, recorded in the model", () => {
  const one = analyze(clip("JONES"), { fps: 15 });
  const mean = analyze(clip("JONES"), { fps: 15, strideModel: "mean" });
  assert.equal(mean.model.strideModel, "mean");
  assert.ok(mean.meanCycles.length >= 2);
  assert.equal(one.signals[0].strideSd, null);
  assert.equal(one.signals[0].strideMean, null);
  const angles = (a) => a.signals.filter((s) => s.kind === "angle");
  const avg = (a) => angles(a).reduce((t, s) => t + s.clipRmsError, 0) / angles(a).length;
  assert.ok(avg(mean) < avg(one), `${avg(mean)} vs ${avg(one)}`);
  for (const s of mean.signals) {
    assert.equal(s.strideSd.length, mean.strideFrames);
    assert.equal(s.strideMean.length, mean.strideFrames);
    // The stretches cover the whole clip: the stride starts where the first or the second
    // begins (the first is the part of a stride before the first reference strike).
    const starts = mean.meanCycles.slice(0, 2).map((c) => c.start - mean.firstRow);
    assert.ok(starts.includes(s.startFrame), `${s.startFrame} vs ${starts}`);
  }
  // The mean stride model plays like any other.
  const out = synthesize(mean.model, new Float64Array([0, 0.5]));
  assert.equal(out.length, mean.signals.length);
  assert.throws(() => analyze(clip("JONES"), { fps: 15, strideModel: "median" }), /strideModel/);
});

test("palette() lists every colour once as { name, hex, role }, plain data", () => {
  const swatches = palette();
  assert.ok(Array.isArray(swatches) && swatches.length > 5);
  for (const s of swatches) {
    assert.deepEqual(Object.keys(s), ["name", "hex", "role"]);
    assert.match(s.name, /^[a-z][A-Za-z]*$/, "a camelCase name");
    assert.match(s.hex, /^#[0-9a-f]{6}$/, `${s.name}: a lower-case #rrggbb`);
    assert.ok(s.role.length > 10, `${s.name}: says what it is drawn for`);
  }
  assert.equal(new Set(swatches.map((s) => s.name)).size, swatches.length, "no name twice");
  // The charts' own colours, as the page and a Node caller name them.
  const hex = Object.fromEntries(swatches.map((s) => [s.name, s.hex]));
  assert.equal(hex.background, "#ffffff");
  assert.equal(hex.signal, "#1f77b4");
  assert.equal(hex.model, "#e67300");
  assert.deepEqual(JSON.parse(JSON.stringify(swatches)), swatches);
  assert.deepEqual(palette(), swatches, "the same table every call");
});
