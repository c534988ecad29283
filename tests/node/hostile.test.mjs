// Hostile inputs to the headless API (issue 15): links and models that froze the page or
// trapped, each opened or refused fast, and a Session still usable after every failure.
// Run by `cargo xtask test` (after the package build) as `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";
import { denseLink } from "../fixtures/hostile/links.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkg = await import(join(root, "www", "pkg", "gaitwave.js"));
const { initSync, Session, analyze, synthesize, importJson, exportJson, exportBvh } = pkg;
initSync({ module: readFileSync(join(root, "www", "pkg", "gaitwave_bg.wasm")) });

const horses = join(root, "tests", "fixtures", "data", "niknejad-dlc-horse");
const jones = readFileSync(
  join(horses, readdirSync(horses).find((f) => f.includes("JONES") && f.endsWith(".csv"))),
  "utf8",
);

const timed = (f) => {
  const start = performance.now();
  const out = f();
  return [out, performance.now() - start];
};

test("the hostile links open fast and show finite charts", () => {
  // 60 signals x 8192 harmonics: 113 s in Node by direct sums; 1024 signals: 4.8 s.
  for (const [signals, harmonics, cap] of [
    [60, 8192, 10000],
    [1024, 50, 5000],
  ]) {
    const link = denseLink(signals, harmonics);
    const s = new Session();
    const [model, ms] = timed(() => s.openLink(link));
    console.log(`openLink: ${signals} x ${harmonics}: ${link.length} chars, ${ms.toFixed(0)} ms`);
    assert.equal(model.signals.length, signals);
    assert.ok(ms < cap, `${signals} x ${harmonics}: ${ms} ms`);
    const [again, loadMs] = timed(() => new Session().loadModel(model));
    console.log(`loadModel: ${signals} x ${harmonics}: ${loadMs.toFixed(0)} ms`);
    assert.equal(again.components, harmonics);
    const e = s.seriesError(signals - 1, Math.max(1, harmonics >> 1));
    assert.ok(Number.isFinite(e.rms) && Number.isFinite(e.max), JSON.stringify(e));
  }
});

test("svg works in Node, and a failed call leaves the Session usable", () => {
  const s = new Session();
  s.load(jones, { fps: 15 });
  for (const chart of ["raw", "extension", "upsampled", "amplitude", "phase", "series"]) {
    const svg = s.svg(chart, 0, 10, 600, 300);
    assert.ok(svg.startsWith("<svg") && svg.includes("</svg>"), chart);
  }
  // Every failure throws an Error, and the next call works (no "recursive use of an object").
  for (const bad of [
    () => s.openLink("#m=AAAA"),
    () => s.svg("nope", 0, 10, 600, 300),
    () => s.svg("series", 99, 10, 600, 300),
    () => s.svg("series", 0, 10, 100000, 300),
    () => s.load("frame,x\n", {}),
    () => s.update({ fps: 5e-324 }),
  ]) {
    assert.throws(bad, Error);
    assert.ok(s.svg("amplitude", 0, undefined, 300, 200).startsWith("<svg"));
    assert.equal(s.summary().signals.length, s.model().signals.length);
  }
  // A model alone too.
  s.openLink(denseLink(3, 40));
  assert.ok(s.svg("series", 2, 5, 600, 300).startsWith("<svg"));
});

test("oversized calls are refused fast with a message", () => {
  const a = analyze(jones, { fps: 15 });
  const refused = (f, part) => {
    const [, ms] = timed(() => assert.throws(f, (e) => e instanceof Error && e.message.includes(part)));
    assert.ok(ms < 3000, `${part}: ${ms} ms`);
    return ms;
  };
  refused(() => synthesize(a.model, new Float64Array(10_000_000)), "more than the 1000000 one call takes");
  const wide = structuredClone(a.model);
  wide.components = 1_000_000;
  for (const s of wide.signals) {
    s.amplitude = new Array(1_000_001).fill(0.5);
    s.phase = new Array(1_000_001).fill(0);
  }
  refused(() => synthesize(wide, new Float64Array(10)), "more than 65537");
  const json = JSON.parse(exportJson(a.model));
  const one = { ...json.signals[0], amplitude: [0.1, 1], phase: [0, 0] };
  json.components = 1;
  json.signals = Array.from({ length: 100_000 }, (_, i) => ({ ...one, name: `s${i}` }));
  refused(() => importJson(JSON.stringify(json)), "has more than 1024 signals");
  const rig = new Session();
  rig.load(jones, { fps: 15 });
  const r = rig.walker().rig();
  r.legs[0].points = Array.from({ length: 100_000 }, (_, i) => `p${i}`);
  r.legs[0].segmentPx = new Array(99_999).fill(1);
  refused(() => exportBvh(a.model, r, {}), "has 100000 points, more than 64");
  refused(() => analyze(jones, { fps: 5e-324 }), "at least 0.001");
});
