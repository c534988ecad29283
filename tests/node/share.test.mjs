// Sharing and exports through the headless API: the link, JSON and CSV round trips on the
// JONES clip, and the rejection of bad links and models. Run by `cargo xtask test` (after
// the package build) as `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";
import { deflateRawSync } from "node:zlib";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkg = await import(join(root, "www", "pkg", "gaitwave.js"));
const { initSync, analyze, synthesize, encodeModel, decodeModel, exportJson, importJson, exportCsv } = pkg;
initSync({ module: readFileSync(join(root, "www", "pkg", "gaitwave_bg.wasm")) });

const horses = join(root, "tests", "fixtures", "data", "niknejad-dlc-horse");
const jones = readFileSync(
  join(horses, readdirSync(horses).find((f) => f.includes("JONES") && f.endsWith(".csv"))),
  "utf8",
);
const a = analyze(jones, { fps: 15 });

/** Max |difference| of two models' walks over one period at 20 times per frame. */
function walkError(m1, m2) {
  const n = m1.repeats * m1.strideFrames * 20;
  const times = Float64Array.from({ length: n }, (_, i) => i / (20 * m1.fps));
  const [w1, w2] = [synthesize(m1, times), synthesize(m2, times)];
  assert.equal(w1.length, w2.length);
  let angle = 0;
  let length = 0;
  w1.forEach((s, j) => {
    assert.equal(s.name, w2[j].name);
    for (let i = 0; i < n; i++) {
      const d = Math.abs(s.values[i] - w2[j].values[i]);
      if (s.kind === "angle") angle = Math.max(angle, d);
      else length = Math.max(length, d);
    }
  });
  return { angle, length };
}

test("the JONES link is at most 2000 characters and its walk within 0.5 degrees", () => {
  const link = encodeModel(a.model);
  assert.match(link, /^[A-Za-z0-9_-]+$/, "URL-safe base64 without padding");
  assert.ok(link.length <= 2000, `${link.length} characters`);
  const m = decodeModel(`#m=${link}`);
  assert.deepEqual(decodeModel(link), m);
  assert.equal(m.signals.length, 22, "4 legs x (3 angles + x + y) and the head's 2 angles");
  assert.deepEqual(
    m.signals.map((s) => [s.name, s.leg, s.joint, s.kind, s.unit, s.startFrame]),
    a.model.signals.map((s) => [s.name, s.leg, s.joint, s.kind, s.unit, s.startFrame]),
  );
  const { angle, length } = walkError(a.model, m);
  assert.ok(angle <= 0.5, `${angle} deg`);
  assert.ok(length <= 0.5, `${length} px`);
  // The decoded model is plain data and encodes again to the same link.
  assert.equal(encodeModel(JSON.parse(JSON.stringify(m))), link);
});

test("bad links throw a clear Error and the module keeps working", () => {
  const link = encodeModel(a.model);
  const bytes = Buffer.from(link, "base64url");
  const other = Buffer.from(bytes);
  other[0] = 9;
  // 4 MiB of zeros, raw-deflated: a few kB that inflate past the 1 MiB cap.
  const bomb = Buffer.concat([Buffer.from([1]), deflateRawSync(Buffer.alloc(4 << 20))]);
  for (const [text, part] of [
    ["", "empty"],
    ["#m=", "empty"],
    ["#m=@@@", "base64"],
    [link.slice(0, link.length / 2), ""],
    [other.toString("base64url"), "format 9"],
    [bomb.toString("base64url"), "more than"],
    ["x".repeat(2_000_000), "characters"],
  ]) {
    assert.throws(
      () => decodeModel(text),
      (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && e.message.includes(part) && e.message.includes("link"),
      JSON.stringify(text.slice(0, 40)),
    );
  }
  assert.equal(decodeModel(link).signals.length, 22);
});

test("bad models are refused by encodeModel and exportJson", () => {
  for (const [model, part] of [
    [undefined, "model"],
    [42, "model"],
    [{ ...a.model, fps: 0 }, "fps"],
    [{ ...a.model, signals: "no" }, "model"],
    [{ ...a.model, format: 7 }, "format"],
  ]) {
    for (const f of [encodeModel, exportJson]) {
      assert.throws(() => f(model), (e) => e instanceof Error && e.message.includes(part), `${f.name} ${part}`);
    }
  }
});

test("model JSON round trip is exact and documented fields are there", () => {
  const text = exportJson(a.model);
  const doc = JSON.parse(text);
  assert.equal(doc.schema, "gaitwave-model");
  assert.equal(doc.format, 1);
  assert.equal(doc.periodS, (a.model.repeats * a.model.strideFrames) / a.model.fps);
  assert.deepEqual(importJson(text), a.model);
  assert.deepEqual(importJson(JSON.stringify(a.model)), a.model);
  assert.throws(() => importJson("{"), /line 1/);
  assert.throws(() => importJson(text.replace('"format": 1', '"format": 2')), /newer/);
});

test("CSV has every stage with units, one row per frame", () => {
  const csv = exportCsv(jones, { fps: 15 });
  const lines = csv.trimEnd().split("\n");
  const comments = lines.filter((l) => l.startsWith("#"));
  assert.ok(comments.length >= 5);
  const rows = lines.filter((l) => !l.startsWith("#"));
  const header = rows[0].split(",");
  assert.equal(header[0], "time_s");
  // Four stages per signal (22: the legs' 20 and the head's 2), then the stance flag of each
  // leg whose foot gave events (the head has none).
  assert.equal(header.length, 1 + 4 * 22 + 4);
  assert.ok(header.slice(1, 1 + 4 * 22).every((h) => /_(deg|px)$/.test(h)), "units in every header");
  assert.deepEqual(header.slice(1 + 4 * 22), a.legs.map((l) => `${l.leg}.stance`));
  assert.ok(header.includes("head.Poll.angle.synthesized_deg"));
  const stance = rows.slice(1).map((r) => r.split(",")[header.indexOf("rear-left.stance")]);
  const rl = a.legs.find((l) => l.leg === "rear-left");
  for (const s of rl.stances) for (let f = s.start; f < s.end; f++) assert.equal(stance[f - a.firstRow], "1");
  for (const c of rl.cycles) assert.equal(stance[c.start + c.stanceFrames - a.firstRow], "0");
  assert.ok(header.includes("front-left.LeftKnee.angle.raw_deg"));
  assert.equal(rows.length - 1, a.frames);
  // Raw is the analysis's raw signal, synthesized is synthesize() at the frame times.
  const col = (name) => rows.slice(1).map((r) => Number(r.split(",")[header.indexOf(name)]));
  const s0 = a.signals[0];
  assert.deepEqual(col(`${s0.name}.raw_deg`), s0.raw);
  const times = Float64Array.from({ length: a.frames }, (_, f) => f / a.fps);
  assert.deepEqual(col("time_s"), Array.from(times));
  const synth = synthesize(a.model, times)[0].values;
  col(`${s0.name}.synthesized_deg`).forEach((v, f) => assert.ok(Math.abs(v - synth[f]) < 1e-9));
  assert.throws(() => exportCsv(jones, { fps: -1 }), /fps/);
});

test("a walk link carries the rig, and a walker plays a model without its file", () => {
  const session = new pkg.Session();
  session.load(jones, { fps: 15 });
  const walker = session.walker();
  const rig = walker.rig();
  const link = pkg.encodeWalk(a.model, rig);
  assert.ok(link.length <= 2000, `walk link of ${link.length} characters`);
  const back = pkg.decodeWalk("#m=" + link);
  assert.equal(back.rig.legs.length, 4);
  for (const [i, leg] of rig.legs.entries()) {
    assert.deepEqual(back.rig.legs[i].points, leg.points);
    for (const [j, len] of leg.segmentPx.entries()) {
      assert.ok(Math.abs(back.rig.legs[i].segmentPx[j] - len) <= 0.05 + 1e-9);
    }
  }
  // A format 1 link has no rig; the model is the same.
  assert.equal(pkg.decodeWalk(encodeModel(a.model)).rig, null);
  assert.deepEqual(pkg.decodeWalk(link).model, decodeModel(encodeModel(a.model)));
  // The walker of the decoded link poses every leg like the session's walker.
  const fromLink = pkg.walkerFor(back.model, back.rig);
  const [p1, p2] = [walker.pose(0.8), fromLink.pose(0.8)];
  assert.equal(p2.legs.length, 4);
  let worst = 0;
  for (const [i, leg] of p1.legs.entries()) {
    for (const [j, pt] of leg.points.entries()) {
      worst = Math.max(worst, Math.hypot(pt[0] - p2.legs[i].points[j][0], pt[1] - p2.legs[i].points[j][1]));
    }
  }
  assert.ok(worst < 5, `link walk within ${worst.toFixed(2)} px of the full one`);
  assert.throws(() => pkg.walkerFor(a.model, { legs: [], bodyLengthPx: -1, bodyWidthPx: 0, speedPxPerS: 0 }), /rig\.bodyLengthPx/);
  console.log(`walk link: ${link.length} characters; pose within ${worst.toFixed(3)} px of the full model's`);
  fromLink.free();
  walker.free();
  session.free();
});

test("the link and the model JSON keep the stride model, the JSON the events", () => {
  const mean = analyze(jones, { fps: 15, strideModel: "mean" });
  assert.equal(decodeModel(encodeModel(mean.model)).strideModel, "mean");
  assert.equal(decodeModel(encodeModel(a.model)).strideModel, "one");
  // A link carries what plays the model; the events stay in the JSON.
  assert.equal(decodeModel(encodeModel(mean.model)).events, undefined);
  const doc = JSON.parse(exportJson(mean.model));
  assert.equal(doc.strideModel, "mean");
  assert.equal(doc.events.gait, "lateral-sequence walk");
  assert.deepEqual(doc.events.meanCycles, mean.meanCycles.map((c) => [c.start - mean.firstRow, c.end - mean.firstRow]));
  const rl = mean.legs.find((l) => l.leg === "rear-left");
  assert.deepEqual(
    doc.events.legs.find((l) => l.leg === "rear-left").stances,
    rl.stances.map((s) => [s.start - mean.firstRow, s.end - mean.firstRow]),
  );
  assert.deepEqual(importJson(exportJson(mean.model)), mean.model);
  // A model JSON written before strideModel existed reads as one stride.
  const old = JSON.parse(exportJson(a.model));
  delete old.strideModel;
  delete old.events;
  assert.equal(importJson(JSON.stringify(old)).strideModel, "one");
});
