// The typed API of the npm package `gaitwave`, written by hand (wasm-bindgen declares every
// result `any` and every `options` required). `cargo xtask build` puts this file in place of
// the API part of wasm-bindgen's `www/pkg/gaitwave.d.ts`, keeping its init declarations
// (`initSync`, the default `init`, `InitInput`, `InitOutput`), and fails when the two list
// different functions, classes, members or parameter counts (xtask/src/npm.rs). The shapes
// are the serde shapes of crate/web/src/summary.rs and the core's types; docs/js-api.md says
// what each call does. `tsc --strict` checks this file through tests/types/consumer.ts.

// ---------------------------------------------------------------------------------------------
// Names

/** A chain of the rig: a leg, or `head` (the neck and head, which has no twin and no foot). */
export type LegName = "front-left" | "front-right" | "rear-left" | "rear-right" | "head";
/** What a signal measures: a joint angle (deg) or the root's translation (x forward, y up). */
export type SignalKind = "angle" | "x" | "y";
/** The file layouts `analyze` detects. */
export type Layout = "deepLabCut" | "sleap" | "positions" | "signals";
/** Where the frame rate came from. */
export type FpsSource = "given" | "timeColumn" | "assumed";
/** Where the stride length L came from. */
export type StrideSource = "given" | "cycles" | "autocorrelation";
/** Which stride the model is made from: one stride of the clip (the thesis), or the mean of its cycles. */
export type StrideModel = "one" | "mean";
/** How `blendModels` aligns the models before blending them. */
export type Align = "correlation" | "none";
/** The charts `Session.draw`, `Session.svg` and `Session.readout` take (`charts()` lists them). */
export type ChartName =
  | "raw"
  | "rawCompact"
  | "extension"
  | "upsampled"
  | "amplitude"
  | "phase"
  | "series"
  | "footfall";
/** What `Session.studioText` writes. */
export type StudioTextKind = "link" | "json" | "csv" | "note";
/** A point of a pose, px: x forward, y up, z across. */
export type Point3 = [number, number, number];

// ---------------------------------------------------------------------------------------------
// Options

/** One chain of a file's points, root to tip (at least two), as the file names them. */
export interface Chain {
  leg: LegName;
  points: string[];
}

/** `analyze`'s options (README, "`analyze(text, options?)`"); every one optional, an unknown name throws. */
export interface AnalyzeOptions {
  /** Frames per second (default: the file's time column, else 24 with a warning). */
  fps?: number | null;
  /** Stride length L, frames (default: proposed). */
  strideFrames?: number | null;
  /** The stride's first frame: one for all signals, or per signal name (default: proposed per signal). */
  startFrame?: number | Record<string, number> | null;
  /** Repeats R of the periodic extension (default 5). */
  repeats?: number | null;
  /** Upsampled samples N, even, at least 2 R L (default 32768). */
  samples?: number | null;
  /** Fourier components K kept (default 250). */
  components?: number | null;
  /** Points below this likelihood are missing (default 0.6). */
  likelihoodCutoff?: number | null;
  /** The chains; the presets apply when absent. */
  chains?: Chain[] | null;
  /** The animal of a multi-animal file (default: the first). */
  individual?: string | null;
  /** Drop bin 0 and use the thesis listing's unscaled amplitudes (default false). */
  thesisExact?: boolean | null;
  /** Spread each stride's seam jump as a linear correction (default false). */
  closeSeam?: boolean | null;
  /** Angle glitches larger than this many degrees are replaced; 0 turns it off (default 10). */
  despikeDeg?: number | null;
  /** One stride of the clip (default) or the mean of its gait cycles. */
  strideModel?: StrideModel | null;
}

/** `exportBvh`'s options. */
export interface BvhOptions {
  /** Frames per second of the file (default: the model's fps). */
  fps?: number | null;
  /** How many frames (default: one stride at that rate, at least 2). */
  frames?: number | null;
  /** Walk on the spot instead of moving forward at the rig's speed (default false). */
  inPlace?: boolean;
  /** Units of the file per px of the rig (default 1: the file is in px). */
  scale?: number | null;
}

/** `blendModels`'s options. */
export interface BlendOptions {
  /** Phase-align the models first (`"correlation"`, the default) or take them as they come. */
  align?: Align;
}

/** One edit of the studio: a stride harmonic of a signal turned off, scaled or shifted. */
export interface HarmonicEdit {
  /** The signal's name (`front-left.LeftKnee.angle`). */
  signal: string;
  /** The stride harmonic h (bin R h), 1 or more. */
  harmonic: number;
  /** True to turn it off (default false). */
  off?: boolean;
  /** Its amplitude's factor (default 1). */
  gain?: number;
  /** Added to its phase, radians (default 0). */
  shiftRad?: number;
}

/** The studio's edits: an array, or `null` / `undefined` for none. */
export type HarmonicEdits = HarmonicEdit[] | null | undefined;

// ---------------------------------------------------------------------------------------------
// The model (docs/model-json.md)

/** What a signal is: every per-signal result starts with these fields. */
export interface SignalIdentity {
  /** `<leg>.<point>.<kind>` for a tracked chain, the column's name for a signals file. */
  name: string;
  /** Its chain, when known. */
  leg: LegName | null;
  /** The joint (point) it is measured at. */
  joint: string;
  kind: SignalKind;
  /** `deg`, `px`, or the unit a signals file names. */
  unit: string;
}

/** One signal of a model. */
export interface ModelSignal extends SignalIdentity {
  /** The bias removed in conditioning, added back in synthesis. */
  bias: number;
  /** The stride's first frame: the signal plays `startFrame / fps` seconds late. */
  startFrame: number;
  /** Cosine amplitudes of bins 0 ..= K (bin 0 the mean), in the signal's unit. */
  amplitude: number[];
  /** Phases of bins 0 ..= K, radians. */
  phase: number[];
}

/** One leg's gait events in a model, frames from the clip's first kept frame. */
export interface ModelLegEvents {
  leg: LegName;
  dutyFactor: number | null;
  /** `[foot strike, foot off)`. */
  stances: [number, number][];
  /** `[foot strike, next foot strike)`. */
  cycles: [number, number][];
}

/** The gait events of the clip a model was made from (a link does not carry them). */
export interface ModelEvents {
  gait: string | null;
  hindDutyFactor: number | null;
  foreLagFraction: number | null;
  legs: ModelLegEvents[];
  /** The cycles the mean stride averaged, `[start, end)` (empty for one stride). */
  meanCycles: [number, number][];
  /** With a mean stride, each signal's mean stride and its spread (absent for one stride and in older documents). */
  spread?: ModelSignalSpread[];
}

/** One signal's mean stride and its SD across the clip's whole cycles, as a model records them. */
export interface ModelSignalSpread {
  /** The model signal's name. */
  signal: string;
  /** The mean stride, one value per stride frame from the model's start. */
  mean: number[];
  /** The SD across the whole cycles at each stride frame. */
  sd: number[];
  /** The whole cycles the SD rests on. */
  cycles: number;
  /** The parts of cycles at the clip's ends the mean averages besides (not in the SD). */
  partialCycles: number;
}

/** A model as the calls take it: what `Model` holds, the fields a reader defaults optional. */
export interface ModelInput {
  /** The model format (1). */
  format: number;
  /** Frame rate of the source clip. */
  fps: number;
  /** Stride length L, frames. */
  strideFrames: number;
  /** Repeats R: bin R h is stride harmonic h. */
  repeats: number;
  /** Components K kept (bins 1 ..= K). */
  components: number;
  /** True when the model reproduces the thesis listing (bin 0 dropped, amplitudes unscaled). */
  thesisExact: boolean;
  /** Default `"one"`. */
  strideModel?: StrideModel;
  signals: ModelSignal[];
  events?: ModelEvents;
}

/** A whole animal's gait model: what synthesis needs (`JSON.stringify` keeps it). */
export interface Model extends ModelInput {
  strideModel: StrideModel;
}

// ---------------------------------------------------------------------------------------------
// The rig and the walk

/** One chain of the rig: its points and the lengths between them. */
export interface RigLeg {
  leg: LegName;
  /** The chain's points, root to tip. */
  points: string[];
  /** Each segment's length (point i to i + 1), px. */
  segmentPx: number[];
}

/** A rig as the calls take it (`head` may be left out). */
export interface RigInput {
  /** The legs as tracked (two to four). */
  legs: RigLeg[];
  /** The neck-and-head chain, when the clip tracks one. */
  head?: RigLeg | null;
  /** Front root to rear root, px. */
  bodyLengthPx: number;
  /** Across the body, px. */
  bodyWidthPx: number;
  /** Forward speed of the centre of mass, px per second. */
  speedPxPerS: number;
}

/** The rig's dimensions, as `Walker.rig()` returns them. */
export interface Rig extends RigInput {
  head: RigLeg | null;
}

/** A model and its rig (`decodeWalk`: `rig` null for a link of format 1). */
export interface ModelAndRig<R extends Rig | null = Rig | null> {
  model: Model;
  rig: R;
}

/** The 3-D view's camera. */
export interface Camera {
  /** Rotation about the vertical, degrees; 0 looks at the animal's left side. */
  yawDeg: number;
  /** Elevation above the ground, degrees. */
  pitchDeg: number;
  /** Distance from the target, px. */
  distancePx: number;
  /** Focal length, a multiple of the view's half height. */
  focal: number;
  /** The point looked at. */
  target: Point3;
}

/** One leg's points in a pose. */
export interface LegPose {
  leg: LegName;
  /** True when the leg plays the half-stride twin of its opposite. */
  twin: boolean;
  /** Root to tip, px, relative to the centre-of-mass locator. */
  points: Point3[];
}

/** Every chain's points at one instant. */
export interface Pose {
  legs: LegPose[];
  /** The neck and head, withers to nose (empty without a head chain). */
  head: Point3[];
}

// ---------------------------------------------------------------------------------------------
// `analyze`'s result (README, "`analyze(text, options?)`")

/** One signal of an analysis. */
export interface Signal extends SignalIdentity {
  /** The stride's first frame. */
  startFrame: number;
  /** The bias removed. */
  bias: number;
  /** `|x[s + L] - x[s]|`, null when the clip ends at the seam. */
  seamJump: number | null;
  /** Amplitudes of bins 0 ..= K. */
  amplitude: number[];
  /** Phases of bins 0 ..= K, radians. */
  phase: number[];
  /** RMS error of the K-term series against the upsampled stride. */
  rmsError: number;
  /** Max error of the K-term series against the upsampled stride. */
  maxError: number;
  /** RMS difference between the model and the raw signal over the clip. */
  clipRmsError: number;
  /** Frames filled in by interpolation. */
  filledFrames: number;
  /** The signal per kept frame, gaps filled (empty from `loadDescribed(..., false)`). */
  raw: number[];
  /** With `strideModel: "mean"`, the mean stride per frame; else null. */
  strideMean: number[] | null;
  /** With `strideModel: "mean"`, the SD across the whole cycles per frame (the partial cycles at the clip's ends left out); else null. */
  strideSd: number[] | null;
  /** With `strideModel: "mean"`, the whole cycles the mean and the SD rest on; else null. */
  strideCycles: number | null;
  /** With `strideModel: "mean"`, the parts of cycles at the clip's ends the mean averages besides (not in the SD); else null. */
  stridePartialCycles: number | null;
}

/** A stance (foot strike to foot off), or a cycle a mean stride averaged: 0-based file frames. */
export interface Stance {
  start: number;
  end: number;
}

/** A leg's stance: its foot strike and foot off, 0-based file frames, and how well each is known. */
export interface LegStance extends Stance {
  /** Frames either way the strike could lie: 0.5 when decided, 1 when a frame either way could be argued, more across a gap. */
  startUncertaintyFrames: number;
  /** The same for the foot off. */
  endUncertaintyFrames: number;
}

/** How the returned model fits strides it was not made from (docs/gait-events.md, section 6). */
export interface Validation {
  /** The mean over the angle signals and held-out strides of the RMS error on the held-out stride, degrees. */
  heldOutRmsErrorDeg: number;
  /** How many strides were held out, one at a time. */
  strides: number;
  /** How it was measured, in words. */
  method: string;
}

/** A gait cycle: foot strike to the next, 0-based file frames. */
export interface Cycle {
  start: number;
  end: number;
  /** How long the foot was on the ground in it. */
  stanceFrames: number;
}

/** One leg of the rig with its gait events (nulls and empty lists without a tracked foot). */
export interface Leg {
  leg: LegName;
  /** The chain's points, root to tip (empty for a twin or a signals file). */
  points: string[];
  /** False for the half-stride twin of the opposite leg. */
  measured: boolean;
  stances: LegStance[];
  /** How many of its stances' events are known only to a frame or more either way. */
  unclearEvents: number;
  cycles: Cycle[];
  dutyFactor: number | null;
  cycleMeanFrames: number | null;
  cycleSdFrames: number | null;
  cycleCv: number | null;
  cycleMeanS: number | null;
  cycleSdS: number | null;
}

/** The stride the gait cycles propose. */
export interface StrideProposal {
  strideFrames: number;
  meanCycleFrames: number;
  /** A foot strike of `startLeg`, file frames. */
  startFrame: number;
  startLeg: LegName;
  cycles: number;
  cycleCv: number;
  /** How far to trust it, 0 to 1. */
  confidence: number;
}

/** A limb phase: when one foot strike follows another, a fraction of the cycle. */
export interface Phase {
  /** In [0, 1). */
  fraction: number;
  cycles: number;
  /** 1 when every cycle gave the same lag. */
  consistency: number;
}

/** A leg's phase after the reference leg. */
export interface LegPhase extends Phase {
  leg: LegName;
}

/** The limb phases from the gait events (the thesis assumes 0.5 between sides). */
export interface LimbPhases {
  reference: LegName;
  legs: LegPhase[];
  hindPair: Phase | null;
  forePair: Phase | null;
  leftLateral: Phase | null;
  rightLateral: Phase | null;
  foreLag: Phase | null;
}

/** Hildebrand's gait. */
export interface Gait {
  /** "lateral-sequence walk", "running trot", ... */
  name: string;
  hindDutyFactor: number;
  foreLagFraction: number;
}

/** The measured lag of a right leg behind its left leg. */
export interface SideLag {
  left: LegName;
  right: LegName;
  /** Frames, in [0, L). */
  lagFrames: number;
  /** A fraction of the stride, in [0, 1); the thesis assumes 0.5. */
  lagStrideFraction: number;
  /** Joint angles averaged over. */
  joints: number;
  /** 0 (scattered) to 1 (all joints agree). */
  agreement: number;
}

/** What `analyze` (and `Session.load`, `update`, `summary`) returns. */
export interface AnalyzeResult {
  layout: Layout;
  /** The frame rate used. */
  fps: number;
  fpsSource: FpsSource;
  /** Whether seconds come from the file (else from `fps`). */
  hasTimeColumn: boolean;
  /** Kept frames. */
  frames: number;
  /** The file row of the first kept frame. */
  firstRow: number;
  /** Stride length L used, frames. */
  strideFrames: number;
  /** L proposed from the autocorrelation. */
  proposedStrideFrames: number | null;
  /** How clearly the signals repeat at it, -1 to 1. */
  strideCorrelation: number | null;
  strideSource: StrideSource;
  strideFromCycles: StrideProposal | null;
  limbPhases: LimbPhases | null;
  gait: Gait | null;
  /** The cycles a mean stride averaged, file frames (empty for one stride). */
  meanCycles: Stance[];
  /** The preset matched. */
  preset: string | null;
  individuals: string[];
  individual: string | null;
  signals: Signal[];
  legs: Leg[];
  sideLags: SideLag[];
  /** Half a stride, frames (the lag the thesis assumes). */
  halfStrideFrames: number;
  /** The model's error on strides left out of it, one at a time; null below two whole strides. */
  validation: Validation | null;
  warnings: string[];
  model: Model;
}

/** What a file holds, before any analysis (`describe`). */
export interface FileDescription {
  layout: Layout;
  /** Point names (tracks) or signal columns (signals), in file order. */
  points: string[];
  /** Kept frames. */
  frames: number;
  individuals: string[];
  individual: string | null;
  /** The preset whose names fit. */
  preset: string | null;
  /** The preset's chains (empty when none fits). */
  chains: Chain[];
  warnings: string[];
}

/** What `Session.loadDescribed` returns. */
export interface Described {
  description: FileDescription;
  /** Null for a tracks file whose points fit no preset when the options name no chains. */
  result: AnalyzeResult | null;
}

/** One signal of `synthesize`. */
export interface SynthSignal extends SignalIdentity {
  /** True for a half-stride twin of the opposite leg. */
  twin: boolean;
  /** One value per requested time. */
  values: Float64Array;
}

// ---------------------------------------------------------------------------------------------
// Charts and the studio

/** One chart as `charts()` lists it. */
export interface ChartListing {
  name: ChartName;
  /** A title for a menu or a tab. */
  title: string;
  /** The stage of docs/method.md, 1 to 5. */
  stage: 1 | 2 | 3 | 4 | 5;
  /** True when a model shown alone cannot draw it. */
  needsFile: boolean;
}

/** Where a chart's plotting area is, in the canvas's pixels. */
export interface PixelRect {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** What `Session.draw` returns, for hover read-outs. */
export interface ChartInfo {
  /** The x axis's first and last value. */
  xRange: [number, number];
  /** The y axis's lowest and highest value. */
  yRange: [number, number];
  plot: PixelRect;
  /** The series drawn, in legend order. */
  series: string[];
}

/** How well a K-term series reproduces the upsampled signal, in the signal's unit. */
export interface SeriesError {
  rms: number;
  max: number;
}

/** Error and energy of the partial sums, indexed by H. */
export interface ErrorCurve {
  rms: number[];
  max: number[];
  /** Share of the energy harmonics 0 ..= H hold, percent. */
  energyPct: number[];
}

/** One signal's stride harmonics in the studio, edits applied. */
export interface StudioSignal {
  name: string;
  unit: string;
  repeats: number;
  strideFrames: number;
  /** The highest harmonic the model holds (K / R). */
  maxHarmonic: number;
  amplitude: number[];
  /** Before any edit. */
  fullAmplitude: number[];
  /** Radians. */
  phase: number[];
  /** The frames of one stride the curves are sampled at. */
  frames: number[];
  /** The signal over one stride, bias removed. */
  reference: number[];
  curve: ErrorCurve;
  /** 2 / N for a thesis-exact model, else 1. */
  amplitudeScale: number;
  thesisExact: boolean;
}

/** The partial sums of one moment of the studio, over one stride. */
export interface StudioCurves {
  partial: number[];
  /** The focused harmonic's cosine (null without a focus). */
  cosine: number[] | null;
  /** The running sum up to the focus (null without a focus). */
  upToFocus: number[] | null;
}

/** One signal's harmonics as rotating arms. */
export interface Phasor {
  name: string;
  /** The arms' tips `[re, im]`, harmonics 0 ..= H. */
  tips: [number, number][];
  /** Harmonic 1's angle at time 0, radians. */
  phaseAtZeroRad: number;
}

/** A signal and the same joint of the opposite leg as phasors. */
export interface PhasorPair {
  this: Phasor;
  opposite: Phasor | null;
  /** True when the opposite leg is the half-stride twin. */
  twin: boolean;
  /** The opposite leg's lag, a fraction of the stride. */
  lagStride: number;
  /** The largest reach of either set of arms. */
  reach: number;
}

// ---------------------------------------------------------------------------------------------
// Classes

/**
 * One file's analysis (or a model alone) kept between calls, so that moving a slider recomputes
 * only what changed. A failed call throws and leaves what was shown in place.
 */
export class Session {
  free(): void;
  [Symbol.dispose](): void;
  /** An empty session. */
  constructor();
  /** Analyses a file and keeps it; returns what `analyze` returns. */
  load(text: string, options?: AnalyzeOptions | null): AnalyzeResult;
  /** A new file read once, described and analysed (`raw: false` leaves the signals' `raw` empty). */
  loadDescribed(text: string, options?: AnalyzeOptions | null, raw?: boolean | null): Described;
  /** Shows a model alone (from `decodeModel` or `importJson`), on `rig` or a default one. */
  loadModel(model: ModelInput, rig?: RigInput | null): Model;
  /** The link fragment's value for what is shown. */
  shareLink(): string;
  /** Shows the model of a link (`#m=...`, with or without the prefix, or a whole URL). */
  openLink(text: string): Model;
  /** True when the session shows a model alone (no file). */
  readonly modelOnly: boolean;
  /** True when the model alone walks on a rig of default proportions. */
  readonly defaultRig: boolean;
  /** A chart as an SVG document. */
  svg(chart: ChartName, signal: number, components: number | null | undefined, width: number, height: number): string;
  /** The loaded file analysed again with new options (the whole options object). */
  update(options?: AnalyzeOptions | null): AnalyzeResult;
  /** The current analysis's result, or null. */
  summary(): AnalyzeResult | null;
  /** The current model, or null. */
  model(): Model | null;
  /** The walk of what is shown. */
  walker(): Walker;
  /** The error of one signal's K-term series. */
  seriesError(signal: number, components: number): SeriesError;
  /** Draws a chart of one signal on a canvas (`components` for `series`; text no smaller than `minScale`). */
  draw(chart: ChartName, canvas: HTMLCanvasElement, signal: number, components?: number | null, minScale?: number | null): ChartInfo;
  /** A read-out of the chart's data at data x, e.g. `"frame 52 (3.47 s): 163.2 deg"`. */
  readout(chart: ChartName, signal: number, x: number, components?: number | null): string;
  /** One signal's stride harmonics for the studio, sampled at `samples` points (8 to 4096). */
  studio(signal: number, edits: HarmonicEdits, samples: number): StudioSignal;
  /** The partial sum up to harmonic `upTo` and, with `focus`, that harmonic and the sum up to it. */
  studioCurves(signal: number, upTo: number, focus: number | null | undefined, edits: HarmonicEdits, samples: number): StudioCurves;
  /** The model with `edits` applied, cut to `components` bins. */
  studioModel(edits: HarmonicEdits, components: number): Model;
  /** A text of the edited model cut to `components` bins. */
  studioText(kind: StudioTextKind, edits: HarmonicEdits, components: number): string;
  /** The signal and the opposite leg's as rotating arms at `t` seconds. */
  studioPhasors(signal: number, t: number, upTo: number, edits: HarmonicEdits): PhasorPair;
  /** Plays the edited model on `walker`. */
  editWalk(walker: Walker, edits: HarmonicEdits): void;
}

/** The model walking on its rig, made by `Session.walker()` or `walkerFor`. */
export class Walker {
  private constructor();
  free(): void;
  [Symbol.dispose](): void;
  /** One stride, seconds. */
  readonly strideS: number;
  /** How long the clip's measured frames last, seconds (0 without a clip). */
  readonly clipS: number;
  /** True when both sides were tracked, so the half-stride twins are a choice. */
  readonly canUseTwins: boolean;
  /** The right legs as half-stride twins of the left, or as measured. */
  setUseTwins(on: boolean): void;
  /** Sticks (the model's own angles) instead of solids (feet planted). */
  setSticks(on: boolean): void;
  /** The side view at `t` seconds. */
  drawSide(canvas: HTMLCanvasElement, t: number, moving: boolean, trails: boolean, measured: boolean): void;
  /** The perspective view at `t` seconds. */
  draw3d(canvas: HTMLCanvasElement, t: number): void;
  /** Plays bins 0 ..= `components` only. */
  setComponents(components: number): void;
  /** Turns the camera (pitch kept in 0..85). */
  orbit(yawDeg: number, pitchDeg: number): void;
  /** The camera nearer (factor < 1) or further. */
  zoom(factor: number): void;
  /** The camera back where it started. */
  resetCamera(): void;
  camera(): Camera;
  /** The pose at `t` seconds. */
  pose(t: number): Pose;
  /** The rig's dimensions. */
  rig(): Rig;
}

// ---------------------------------------------------------------------------------------------
// Functions

/** Analyses a tracks or signals CSV (the whole file's text). */
export function analyze(text: string, options?: AnalyzeOptions | null): AnalyzeResult;

/** A weighted blend of two or more models, phase-aligned first unless `{ align: "none" }`. */
export function blendModels(models: ModelInput[], weights: Float64Array | number[], options?: BlendOptions | null): Model;

/** The charts `Session.draw`, `svg` and `readout` take, in menu order. */
export function charts(): ChartListing[];

/** The model of a link (the fragment value with or without `#m=`, or a whole URL). */
export function decodeModel(text: string): Model;

/** A link's model and rig (`rig` null for a link of format 1). */
export function decodeWalk(text: string): ModelAndRig;

/** Reads a file without analysing it: what the joint map shows. */
export function describe(text: string, individual?: string | null): FileDescription;

/** The model as the link fragment's value (the page writes `#m=` before it). */
export function encodeModel(model: ModelInput): string;

/** The model and its rig as the link fragment's value (format 2). */
export function encodeWalk(model: ModelInput, rig: RigInput): string;

/** The synthesized walk as BVH. */
export function exportBvh(model: ModelInput, rig: RigInput, options?: BvhOptions | null): string;

/** The CSV of every stage of `analyze(text, options)`. */
export function exportCsv(text: string, options?: AnalyzeOptions | null): string;

/** The model JSON of docs/model-json.md. */
export function exportJson(model: ModelInput): string;

/** The model of a model JSON. */
export function importJson(text: string): Model;

/** Every colour the charts, the rig and the page's own canvases are drawn in, once. */
export function palette(): { name: string; hex: `#${string}`; role: string }[];

/** A model made on rig `from` played on rig `to`. */
export function retargetModel(model: ModelInput, from: RigInput, to: RigInput): ModelAndRig<Rig>;

/** The model with its stride `strideScale` times as long. */
export function retimeModel(model: ModelInput, strideScale: number): Model;

/** True when this module was built with WebAssembly SIMD. */
export function simdEnabled(): boolean;

/** Every leg's signals at the given times, seconds from the first kept frame. */
export function synthesize(model: ModelInput, timesS: Float64Array | number[]): SynthSignal[];

/** A walker for a model alone, on `rig` (`Walker.rig()`'s shape). */
export function walkerFor(model: ModelInput, rig: RigInput): Walker;
