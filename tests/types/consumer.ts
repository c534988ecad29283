// A TypeScript consumer of the built package (`cargo xtask build` writes www/pkg): the calls of
// README.md and docs/js-api.md, typed by www/pkg/gaitwave.d.ts (crate/web/types/gaitwave.d.ts
// merged into wasm-bindgen's declarations). Never run: `tsc -p tests/types` only checks it
// (strict, declarations included). Each `@ts-expect-error` marks a mistake the types must
// refuse: tsc fails when that line compiles.

import init, { initSync, analyze, synthesize, Session, Walker, charts, describe } from "../../www/pkg/gaitwave.js";
import { encodeModel, decodeModel, encodeWalk, decodeWalk, walkerFor } from "../../www/pkg/gaitwave.js";
import { exportCsv, exportBvh, exportJson, importJson, blendModels, retimeModel, retargetModel } from "../../www/pkg/gaitwave.js";
import type { AnalyzeResult, AnalyzeOptions, Model, Signal, Leg, SynthSignal, Rig, ChartName } from "../../www/pkg/gaitwave.js";
import type { FileDescription, ModelSignal, BvhOptions, BlendOptions, ChartListing } from "../../www/pkg/gaitwave.js";
import * as node from "../../www/pkg/node.js";

declare const text: string;
declare const wasm: ArrayBuffer;
declare const canvas: HTMLCanvasElement;

// Loading the module: wasm-bindgen's own init declarations, kept.
initSync({ module: wasm });
await init();
await init({ module_or_path: new URL("https://example.org/gaitwave_bg.wasm") });

// README, "Use it from Node".
const a: AnalyzeResult = analyze(text, { fps: 15 });
const knee: Signal | undefined = a.signals.find((s) => s.name === "front-left.LeftKnee.angle");
console.log(`${a.signals.length} signals, stride ${a.strideFrames} frames at ${a.fps} fps`);
if (knee) console.log(`${knee.name}: bias ${knee.bias.toFixed(1)} deg, series error ${knee.rmsError.toFixed(4)} deg RMS`);
const walk: SynthSignal[] = synthesize(a.model, new Float64Array([0, 0.5, 1]));
const played: Float64Array | undefined = walk.find((v) => v.name === knee?.name)?.values;
console.log(Array.from(played ?? [], (v) => v.toFixed(1)).join(", "));

// `options` is optional, and every option too; the result's fields are typed.
const plain = analyze(text);
const options: AnalyzeOptions = {
  strideFrames: 24,
  startFrame: { "front-left.LeftKnee.angle": 3 },
  chains: [{ leg: "front-left", points: ["LeftElbow", "LeftKnee", "LeftFrontFetlock"] }],
  strideModel: "mean",
  despikeDeg: 0,
};
const mean = analyze(text, options);
const legs: Leg[] = mean.legs;
const duty: number | null = legs[0]?.dutyFactor ?? null;
const gait: string | undefined = mean.gait?.name;
const source: "given" | "timeColumn" | "assumed" = plain.fpsSource;
const strideMean: number[] | null = mean.signals[0]?.strideMean ?? null;
const lag: number | undefined = mean.sideLags[0]?.lagStrideFraction;
console.log(duty, gait, source, strideMean, lag, mean.limbPhases?.hindPair?.fraction, mean.strideFromCycles?.startLeg);
const model: Model = a.model;
const first: ModelSignal | undefined = model.signals[0];
console.log(first?.amplitude.length, model.events?.legs[0]?.stances);

// A misspelt field of the result, and of the options, does not compile.
// @ts-expect-error: `strideFrame` is no field of AnalyzeResult (`strideFrames` is).
console.log(a.strideFrame);
// @ts-expect-error: `fsp` is no option (`fps` is).
analyze(text, { fsp: 15 });
// @ts-expect-error: an option of the wrong type.
analyze(text, { strideModel: "median" });
// @ts-expect-error: `text` is the file's text, not its bytes.
analyze(wasm);

// The description of a file, the charts.
const description: FileDescription = describe(text);
console.log(description.layout, description.chains.map((c) => c.leg));
const listing: ChartListing[] = charts();
const names: ChartName[] = listing.map((c) => c.name);
console.log(names);

// Sharing and exports (README, "Sharing and exports").
const link: string = encodeModel(a.model);
const back: Model = decodeModel(link);
const json: string = exportJson(back);
console.log(importJson(json).strideFrames);
const csv: string = exportCsv(text);
console.log(csv.length, exportCsv(text, { fps: 15 }).length);

// The Session and its Walker.
const session = new Session();
const loaded: AnalyzeResult = session.load(text, { fps: 15 });
const again: AnalyzeResult = session.update({ fps: 15, components: 40 });
console.log(loaded.frames, again.strideSource, session.summary()?.fps, session.model()?.fps);
const described = session.loadDescribed(text, { fps: 15 }, false);
console.log(described.description.points, described.result?.signals.length);
const walker: Walker = session.walker();
const rig: Rig = walker.rig();
console.log(walker.strideS, walker.canUseTwins, walker.camera().target[1], walker.pose(0.5).legs[0]?.points[0]);
walker.setComponents(10);
walker.drawSide(canvas, 0.5, true, false, false);
walker.draw3d(canvas, 0.5);
const info = session.draw("series", canvas, 0, 10, 1.5);
console.log(info.xRange[0], info.plot.left, session.readout("series", 0, 3.2), session.svg("amplitude", 0, null, 600, 300));
console.log(session.seriesError(0, 10).rms, session.shareLink(), session.modelOnly);
// @ts-expect-error: no such chart.
session.svg("seris", 0, null, 600, 300);
const studio = session.studio(0, [{ signal: "front-left.LeftKnee.angle", harmonic: 2, gain: 0.5 }], 256);
console.log(studio.curve.energyPct, session.studioCurves(0, 3, null, null, 256).partial);
console.log(session.studioText("json", undefined, 40), session.studioPhasors(0, 0.25, 3, []).opposite?.tips);
session.editWalk(walker, null);
const alone = new Session();
alone.loadModel(back);
alone.loadModel(back, rig);
console.log(alone.openLink(link).signals.length, alone.defaultRig);

// The walk's rig, BVH, blends.
const bvh: string = exportBvh(a.model, rig);
const bvhOptions: BvhOptions = { fps: 30, frames: 48, inPlace: true, scale: 0.01 };
console.log(bvh.length, exportBvh(a.model, rig, bvhOptions).length);
// @ts-expect-error: `inplace` is no BVH option (`inPlace` is).
exportBvh(a.model, rig, { inplace: true });
const blended: Model = blendModels([a.model, back], [0.5, 0.5]);
const aligned: BlendOptions = { align: "none" };
console.log(blended.fps, blendModels([a.model, back], new Float64Array([1, 0]), aligned).fps);
const shared = decodeWalk(encodeWalk(a.model, rig));
console.log(shared.rig?.bodyLengthPx, walkerFor(shared.model, shared.rig ?? rig).strideS);
console.log(retimeModel(a.model, 1.2).fps, retargetModel(a.model, rig, rig).rig.speedPxPerS);
// @ts-expect-error: a Walker is made by Session.walker() or walkerFor, not `new`.
new Walker();

// The `gaitwave/node` entry re-exports the same API.
const viaNode: AnalyzeResult = node.analyze(text, { fps: 15 });
console.log(viaNode.model.strideModel, node.simdEnabled());
