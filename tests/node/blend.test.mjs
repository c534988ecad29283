// New gaits through the headless API (docs/blend.md): blendModels, retimeModel and
// retargetModel on the JONES and cojac clips, and their refusals. Run by `cargo xtask test`
// (after the package build) as `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkg = await import(join(root, "www", "pkg", "gaitwave.js"));
const { initSync, analyze, synthesize, blendModels, retimeModel, retargetModel } = pkg;
initSync({ module: readFileSync(join(root, "www", "pkg", "gaitwave_bg.wasm")) });

const horses = join(root, "tests", "fixtures", "data", "niknejad-dlc-horse");
const clip = (name) =>
  readFileSync(join(horses, readdirSync(horses).find((f) => f.includes(name) && f.endsWith(".csv"))), "utf8");
const [jonesText, cojacText] = [clip("JONES"), clip("cojac")];
const jones = analyze(jonesText, { fps: 15 }).model;
const cojac = analyze(cojacText, { fps: 15 }).model;
const strideS = (m) => m.strideFrames / m.fps;

/** Each signal's peak-to-peak over one stride of `model`, by name. */
function peakToPeak(model) {
  const times = Float64Array.from({ length: 400 }, (_, i) => (i * strideS(model)) / 400);
  return new Map(
    synthesize(model, times).map((s) => [s.name, Math.max(...s.values) - Math.min(...s.values)]),
  );
}

test("weights [1, 0] give the first model back; a blend of two horses strides between them", () => {
  const same = blendModels([jones, cojac], [1, 0]);
  assert.equal(same.strideFrames, jones.strideFrames);
  assert.ok(Math.abs(same.fps - jones.fps) < 1e-12);
  const times = Float64Array.from({ length: 50 }, (_, i) => i * 0.037);
  const [w1, w2] = [synthesize(jones, times), synthesize(same, times)];
  w1.forEach((s, j) => s.values.forEach((v, i) => assert.ok(Math.abs(v - w2[j].values[i]) < 1e-9)));

  const mixed = blendModels([jones, cojac], [0.5, 0.5]);
  const [lo, hi] = [strideS(jones), strideS(cojac)].sort((x, y) => x - y);
  assert.ok(lo < strideS(mixed) && strideS(mixed) < hi);
  // It shares and exports like any other model.
  const back = pkg.decodeModel(pkg.encodeModel(mixed));
  assert.equal(back.signals.length, mixed.signals.length);
  assert.deepEqual(pkg.importJson(pkg.exportJson(mixed)), mixed);
  const session = new pkg.Session();
  session.load(jonesText, { fps: 15 });
  const walker = session.walker();
  const rig = walker.rig();
  assert.match(pkg.exportBvh(mixed, rig), /^HIERARCHY/);
  const walk = pkg.walkerFor(mixed, rig);
  assert.equal(walk.pose(0.5).legs.length, 4);

  // JONES on cojac's rig: retargeted, it walks and exports.
  const other = new pkg.Session();
  other.load(cojacText, { fps: 15 });
  const cojacWalker = other.walker();
  const moved = retargetModel(jones, rig, cojacWalker.rig());
  assert.ok(moved.rig.speedPxPerS > 0);
  assert.match(pkg.exportBvh(moved.model, moved.rig), /^HIERARCHY/);
  assert.throws(() => retargetModel(jones, rig, { legs: [] }), /rig/);
  for (const h of [walk, walker, cojacWalker, session, other]) h.free();
});

test("a walk blended with itself half a stride later keeps its motion only when aligned", () => {
  // Half a stride later: every signal's start frame moved by half the stride (an even stride
  // or not, the correlation finds the shift between).
  const later = structuredClone(jones);
  const half = Math.round(jones.strideFrames / 2);
  for (const s of later.signals) s.startFrame += half;
  const own = peakToPeak(jones);
  const aligned = peakToPeak(blendModels([jones, later], [0.5, 0.5]));
  const raw = peakToPeak(blendModels([jones, later], [0.5, 0.5], { align: "none" }));
  let lost = 0;
  let n = 0;
  for (const s of jones.signals.filter((s) => s.kind === "angle")) {
    const kept = aligned.get(s.name) / own.get(s.name);
    assert.ok(Math.abs(kept - 1) <= 0.05, `${s.name}: ${kept}`);
    lost += raw.get(s.name) / own.get(s.name);
    n += 1;
  }
  assert.ok(lost / n < 0.6, `without alignment ${lost / n}`);
  console.log(`retention without alignment: ${((100 * lost) / n).toFixed(1)} % on average`);
});

test("retimeModel plays another stride frequency; bad calls throw", () => {
  const slow = retimeModel(jones, 2);
  assert.ok(Math.abs(strideS(slow) - 2 * strideS(jones)) < 1e-12);
  assert.equal(slow.strideFrames, jones.strideFrames);
  assert.throws(() => retimeModel(jones, -1), /strideScale/);
  assert.throws(() => blendModels(jones, [1]), /array of model/);
  assert.throws(() => blendModels([jones, cojac], [0.7, 0.7]), /sum to 1/);
  assert.throws(() => blendModels([jones, {}], [0.5, 0.5]), /model/);
  assert.throws(() => blendModels([jones], [1], { align: "peak" }), /align/);
  assert.throws(() => blendModels([], []), /at least one model/);
});
