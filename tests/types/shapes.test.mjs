// The result interfaces of the package's declarations (www/pkg/gaitwave.d.ts, from
// crate/web/types/gaitwave.d.ts) against what the built module returns: every object a call
// gives has the fields its interface declares (optional ones may be absent) and no others, and
// the chart names are `ChartName`'s. tsc (tests/types/consumer.ts) checks that the declarations
// are sound TypeScript; this checks that they say what the module does, so that a field added,
// renamed or dropped in Rust fails here until the declaration follows.
// Run by `cargo xtask test` (the Node step, after tsc) as `node --test tests/types/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkg = join(root, "www", "pkg");
const g = await import(join(pkg, "gaitwave.js"));
g.initSync({ module: readFileSync(join(pkg, "gaitwave_bg.wasm")) });
const text = readFileSync(join(root, "www", "samples", "20210201_JONES_WALK_12_1612185743461.csv"), "utf8");
const dts = readFileSync(join(pkg, "gaitwave.d.ts"), "utf8");

/** Every `export interface` of the declarations: its fields, `true` for an optional one. */
function interfaces(source) {
  const own = new Map();
  const header = /^export interface (\w+)(?:<[^{]*>)?\s*(?:extends ([^{]+))?\{\n([\s\S]*?)^\}/gm;
  for (const [, name, parents, body] of source.matchAll(header)) {
    const fields = new Map();
    for (const [, field, optional] of body.matchAll(/^ {2}(\w+)(\?)?:/gm)) fields.set(field, optional === "?");
    own.set(name, { parents: (parents ?? "").split(",").map((p) => p.trim()).filter(Boolean), fields });
  }
  const resolved = new Map();
  const resolve = (name) => {
    if (resolved.has(name)) return resolved.get(name);
    const entry = own.get(name);
    assert.ok(entry, `no interface ${name} in gaitwave.d.ts`);
    const fields = new Map();
    for (const parent of entry.parents) for (const [f, o] of resolve(parent.replace(/<.*/, ""))) fields.set(f, o);
    for (const [f, o] of entry.fields) fields.set(f, o);
    resolved.set(name, fields);
    return fields;
  };
  return new Map([...own.keys()].map((name) => [name, resolve(name)]));
}

const declared = interfaces(dts);

/** The string literals of `export type Name = "a" | "b" ...`. */
function literals(name) {
  const at = dts.match(new RegExp(`^export type ${name} =([^;]*);`, "m"));
  assert.ok(at, `no type ${name} in gaitwave.d.ts`);
  return [...at[1].matchAll(/"([^"]*)"/g)].map((m) => m[1]);
}

const checked = new Set();

/** `value` has exactly the fields of interface `name` (optional ones may be absent). */
function shaped(name, value) {
  checked.add(name);
  const fields = declared.get(name);
  assert.ok(fields, `no interface ${name} in gaitwave.d.ts`);
  assert.equal(typeof value, "object", `${name}: ${value}`);
  assert.notEqual(value, null, `${name}: null`);
  const keys = Object.keys(value);
  const undeclared = keys.filter((k) => !fields.has(k));
  const missing = [...fields].filter(([f, optional]) => !optional && !keys.includes(f)).map(([f]) => f);
  assert.deepEqual(undeclared, [], `${name}: fields the module returns that gaitwave.d.ts does not declare`);
  assert.deepEqual(missing, [], `${name}: fields gaitwave.d.ts declares that the module does not return`);
}

test("every result has the fields its interface declares, and no others", () => {
  const a = g.analyze(text, { fps: 15, strideModel: "mean" });
  shaped("AnalyzeResult", a);
  shaped("Signal", a.signals[0]);
  shaped("Leg", a.legs[0]);
  shaped("LegStance", a.legs[0].stances[0]);
  shaped("Stance", a.meanCycles[0]);
  shaped("Cycle", a.legs[0].cycles[0]);
  shaped("StrideProposal", a.strideFromCycles);
  shaped("Validation", a.validation);
  shaped("LimbPhases", a.limbPhases);
  shaped("LegPhase", a.limbPhases.legs[0]);
  shaped("Phase", a.limbPhases.hindPair);
  shaped("Gait", a.gait);
  shaped("SideLag", a.sideLags[0]);
  shaped("Model", a.model);
  shaped("ModelSignal", a.model.signals[0]);
  shaped("SignalIdentity", Object.fromEntries(["name", "leg", "joint", "kind", "unit"].map((k) => [k, a.signals[0][k]])));
  shaped("ModelEvents", a.model.events);
  shaped("ModelLegEvents", a.model.events.legs[0]);
  shaped("ModelSignalSpread", a.model.events.spread[0]);

  const description = g.describe(text);
  shaped("FileDescription", description);
  shaped("Chain", description.chains[0]);
  shaped("ChartListing", g.charts()[0]);
  shaped("SynthSignal", g.synthesize(a.model, new Float64Array([0, 0.5]))[0]);

  const session = new g.Session();
  session.load(text, { fps: 15 });
  const walker = session.walker();
  const rig = walker.rig();
  shaped("Rig", rig);
  shaped("RigLeg", rig.legs[0]);
  shaped("RigLeg", rig.head);
  shaped("Camera", walker.camera());
  shaped("Pose", walker.pose(0.25));
  shaped("LegPose", walker.pose(0.25).legs[0]);
  shaped("SeriesError", session.seriesError(0, 10));
  const studio = session.studio(0, [{ signal: a.signals[0].name, harmonic: 1, gain: 0.5 }], 64);
  shaped("StudioSignal", studio);
  shaped("ErrorCurve", studio.curve);
  shaped("StudioCurves", session.studioCurves(0, 3, 2, null, 64));
  const phasors = session.studioPhasors(0, 0.25, 3, null);
  shaped("PhasorPair", phasors);
  shaped("Phasor", phasors.this);
  shaped("Described", session.loadDescribed(text, { fps: 15 }, false));
  shaped("ModelAndRig", g.decodeWalk(g.encodeWalk(a.model, rig)));
  shaped("ModelAndRig", g.retargetModel(a.model, rig, rig));
  shaped("Model", g.decodeModel(g.encodeModel(a.model)));
  shaped("Model", g.importJson(g.exportJson(a.model)));
  shaped("Model", g.blendModels([a.model, a.model], [0.5, 0.5]));
  shaped("Model", session.studioModel(null, 40));

  // The interfaces of arguments, and those of a canvas call (Node has none), are checked by tsc
  // only, as is wasm-bindgen's own InitOutput; every other interface is checked above, so a new
  // one needs a line here.
  const argumentsOnly = ["AnalyzeOptions", "BvhOptions", "BlendOptions", "HarmonicEdit", "ModelInput", "RigInput"];
  const canvasOnly = ["ChartInfo", "PixelRect"];
  const unchecked = [...declared.keys()].filter((n) => !checked.has(n)).sort();
  assert.deepEqual(unchecked, [...argumentsOnly, ...canvasOnly, "InitOutput"].sort());
});

test("the string unions hold what the module returns", () => {
  assert.deepEqual(literals("ChartName"), g.charts().map((c) => c.name));
  const a = g.analyze(text, { fps: 15 });
  assert.ok(literals("Layout").includes(a.layout));
  assert.ok(literals("FpsSource").includes(a.fpsSource));
  assert.ok(literals("StrideSource").includes(a.strideSource));
  assert.ok(literals("StrideModel").includes(a.model.strideModel));
  for (const s of a.signals) {
    assert.ok(literals("SignalKind").includes(s.kind), s.kind);
    assert.ok(literals("LegName").includes(s.leg), s.leg);
  }
});
