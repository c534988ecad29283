// The boundary fuzzer (docs/robustness.md, "The boundary contract"): every exported function
// and every member of `Session` and `Walker` called with hostile JS values from a seeded PRNG
// (wrong types, Symbols, BigInts, throwing getters, Proxies whose every trap throws, huge and
// tiny numbers, 1 MB strings, lone surrogates, typed arrays, damaged copies of valid values)
// mixed with valid ones (the JONES clip, its model, rig, edits, model JSON and link), so that
// calls get deep. Each call must return or throw a plain `Error` with a clear message (no
// `WebAssembly.RuntimeError`, no "recursive use of an object detected", no exception of an
// argument unwound through wasm), a returned value must hold only finite numbers, the handle
// must be usable after every call (and unchanged after a failed load), and the module must
// still analyse the JONES clip at the end.
//
// `GAITWAVE_BOUNDARY_CASES=N` (default 3000) and `GAITWAVE_BOUNDARY_SEED=S` choose the run;
// it prints the case count, the time and, on failure, one example of each failure class.
// Run by `cargo xtask test` (after the package build) as part of `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { fileURLToPath, pathToFileURL } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkgDir = join(root, "www", "pkg");
const wasmBytes = readFileSync(join(pkgDir, "gaitwave_bg.wasm"));
const dts = readFileSync(join(pkgDir, "gaitwave.d.ts"), "utf8");
const jones = readFileSync(join(root, "www", "samples", "20210201_JONES_WALK_12_1612185743461.csv"), "utf8");
// The first 80 lines (77 frames, about three strides): a valid clip that loads in a few ms.
const small = jones.split("\n").slice(0, 80).join("\n");

const CASES = Number(process.env.GAITWAVE_BOUNDARY_CASES ?? 3000);
const SEED = Number(process.env.GAITWAVE_BOUNDARY_SEED ?? 20261225);
Error.stackTraceLimit = 64;

// ---------------------------------------------------------------------------------------------
// The table: every entry of the package and the kinds of its arguments.

const FUNCTIONS = {
  analyze: ["text", "options"],
  blendModels: ["models", "weights", "blendOptions"],
  charts: [],
  decodeModel: ["link"],
  decodeWalk: ["link"],
  describe: ["text", "individual"],
  encodeModel: ["model"],
  encodeWalk: ["model", "rig"],
  exportBvh: ["model", "rig", "bvhOptions"],
  exportCsv: ["text", "options"],
  exportJson: ["model"],
  importJson: ["json"],
  palette: [],
  retargetModel: ["model", "rig", "rig"],
  retimeModel: ["model", "strideScale"],
  simdEnabled: [],
  synthesize: ["model", "times"],
  walkerFor: ["model", "rig"],
};
const GETTER = "getter";
const SESSION = {
  load: ["text", "options"],
  loadDescribed: ["text", "options", "raw"],
  loadModel: ["model", "rigOrNone"],
  shareLink: [],
  openLink: ["link"],
  modelOnly: GETTER,
  defaultRig: GETTER,
  svg: ["chart", "signal", "componentsOrNone", "width", "height"],
  update: ["options"],
  summary: [],
  model: [],
  walker: [],
  seriesError: ["signal", "components"],
  draw: ["chart", "canvas", "signal", "componentsOrNone", "minScale"],
  readout: ["chart", "signal", "x", "componentsOrNone"],
  studio: ["signal", "edits", "samples"],
  studioCurves: ["signal", "upTo", "focus", "edits", "samples"],
  studioModel: ["edits", "components"],
  studioText: ["kind", "edits", "components"],
  studioPhasors: ["signal", "t", "upTo", "edits"],
  editWalk: ["walker", "edits"],
};
const WALKER = {
  strideS: GETTER,
  clipS: GETTER,
  canUseTwins: GETTER,
  setUseTwins: ["bool"],
  setSticks: ["bool"],
  drawSide: ["canvas", "t", "bool", "bool", "bool"],
  draw3d: ["canvas", "t"],
  setComponents: ["components"],
  orbit: ["deg", "deg"],
  zoom: ["factor"],
  resetCamera: [],
  camera: [],
  pose: ["t"],
  rig: [],
};
// Members that end the handle, called once at the end instead.
const ENDING = ["free"];
// Calls that change what a Session shows: a failed one must leave it as it was.
const CHANGES = new Set(["load", "loadDescribed", "loadModel", "openLink", "update"]);

/** The package's functions and the members of a class, as its declarations list them. */
function declared() {
  const functions = [...dts.matchAll(/^export function (\w+)\s*\(/gm)].map((m) => m[1]);
  const members = (name) => {
    const body = dts.match(new RegExp(`^export class ${name} \\{\\n([\\s\\S]*?)^\\}`, "m"))[1];
    return [...body.matchAll(/^ {2}(?:readonly\s+)?(\w+)\s*[(:?]/gm)]
      .map((m) => m[1])
      .filter((m) => m !== "constructor" && !ENDING.includes(m));
  };
  return { functions: functions.filter((f) => f !== "initSync"), session: members("Session"), walker: members("Walker") };
}

// ---------------------------------------------------------------------------------------------
// A seeded PRNG and the hostile values.

function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
let rng = mulberry32(SEED);
const chance = (p) => rng() < p;
const pick = (list) => list[Math.floor(rng() * list.length)];
const int = (lo, hi) => lo + Math.floor(rng() * (hi - lo + 1));

/** What an argument's getter, trap or conversion throws; `stack` tells where it was thrown. */
class Hostile extends Error {
  constructor(where) {
    super(`hostile ${where}`);
    this.name = "Hostile";
  }
}
const thrower = (where) => () => {
  throw new Hostile(where);
};
const TRAPS = ["get", "set", "has", "deleteProperty", "ownKeys", "getOwnPropertyDescriptor", "defineProperty",
  "getPrototypeOf", "setPrototypeOf", "isExtensible", "preventExtensions", "apply", "construct"];
const throwingProxy = (target) =>
  new Proxy(target, Object.fromEntries(TRAPS.map((t) => [t, thrower(`proxy ${t}`)])));
const getterProxy = (target) => new Proxy(target, { get: thrower("proxy get") });
const revoked = () => {
  const p = Proxy.revocable({}, {});
  p.revoke();
  return p.proxy;
};
const withThrowingGetter = (object, key) => {
  try {
    Object.defineProperty(object, key, { get: thrower(`getter ${String(key)}`), enumerable: true, configurable: true });
  } catch {
    // An array's length cannot be redefined: left as it is.
  }
  return object;
};

const MB = 1 << 20;
const longAscii = "a,b,c\n1,2,3\n".repeat(MB / 12);
const longSurrogates = "\uD800\uFFFE".repeat(MB / 2);
const deep = (n) => {
  let v = [];
  for (let i = 0; i < n; i++) v = [v];
  return v;
};
const cyclic = () => {
  const o = { signals: [], legs: [] };
  o.signals.push(o);
  o.legs.push(o);
  o.self = o;
  return o;
};

/** The hostile values, each `[label, make]` (made fresh, as some are mutated or consumed). */
const HOSTILE = [
  ["undefined", () => undefined],
  ["null", () => null],
  ["true", () => true],
  ["false", () => false],
  ["0", () => 0],
  ["-0", () => -0],
  ["-1", () => -1],
  ["1.5", () => 1.5],
  ["4294967295", () => 4294967295],
  ["4294967296", () => 4294967296],
  ["2**31", () => 2 ** 31],
  ["2**53", () => 2 ** 53],
  ["1e308", () => 1e308],
  ["-1e308", () => -1e308],
  ["5e-324", () => 5e-324],
  ["NaN", () => NaN],
  ["Infinity", () => Infinity],
  ["-Infinity", () => -Infinity],
  ["Symbol", () => Symbol("hostile")],
  ["BigInt 10n", () => 10n],
  ["BigInt -1n", () => -1n],
  ["BigInt 2n**70n", () => 2n ** 70n],
  ["''", () => ""],
  ["'x'", () => "x"],
  ["'15'", () => "15"],
  ["'\\uFFFE'", () => "\uFFFE"],
  ["lone surrogate", () => "a\uD800b\uDC00"],
  ["1 MB text", () => longAscii],
  ["1 MB surrogates", () => longSurrogates],
  ["{}", () => ({})],
  ["[]", () => []],
  ["[1, 2, 3]", () => [1, 2, 3]],
  ["[null, undefined]", () => [null, undefined]],
  ["[{}]", () => [{}]],
  ["[[]]", () => [[]]],
  ["sparse array", () => new Array(7)],
  ["array of NaN", () => new Array(300).fill(NaN)],
  ["array of wrong things", () => [Symbol("s"), 1n, {}, "x", null, () => 1]],
  ["nested 5000 deep", () => deep(5000)],
  ["cyclic", cyclic],
  ["Object.create(null)", () => Object.create(null)],
  ["frozen", () => Object.freeze({ signals: Object.freeze([]) })],
  ["throwing getters", () => withThrowingGetter(withThrowingGetter(withThrowingGetter({}, "signals"), "legs"), "fps")],
  ["throwing length", () => new Proxy([1, 2], { get: (t, k) => (k === "length" ? thrower("length")() : t[k]) })],
  ["throwing index", () => withThrowingGetter([1, 2], "0")],
  ["proxy: every trap throws", () => throwingProxy({})],
  ["array proxy: every trap throws", () => throwingProxy([1, 2, 3])],
  ["function proxy: every trap throws", () => throwingProxy(function () {})],
  ["proxy: get throws", () => getterProxy({ signals: [] })],
  ["revoked proxy", revoked],
  ["toString 'raw'", () => ({ toString: () => "raw" })],
  ["valueOf 3", () => ({ valueOf: () => 3 })],
  ["toString/valueOf throw", () => ({ toString: thrower("toString"), valueOf: thrower("valueOf") })],
  ["toPrimitive throws", () => ({ [Symbol.toPrimitive]: thrower("toPrimitive") })],
  ["String object", () => new String("raw")],
  ["Number object", () => new Number(1)],
  ["Float64Array [NaN, Inf]", () => new Float64Array([NaN, Infinity, -Infinity, 1e308])],
  ["Float32Array", () => new Float32Array(4)],
  ["Uint8Array", () => new Uint8Array([1, 2, 3])],
  ["BigInt64Array", () => new BigInt64Array(2)],
  ["ArrayBuffer", () => new ArrayBuffer(16)],
  ["DataView", () => new DataView(new ArrayBuffer(8))],
  ["function", () => () => 1],
  ["class", () => class {}],
  ["Date(NaN)", () => new Date(NaN)],
  ["RegExp", () => /x/g],
  ["Map", () => new Map([["fps", 15]])],
  ["Set", () => new Set([1])],
  ["Promise", () => Promise.resolve(1)],
  ["Error", () => new Error("an error as an argument")],
  ["WeakMap", () => new WeakMap()],
];

function hostile() {
  const [label, make] = pick(HOSTILE);
  return [make(), label];
}

/** A copy of a valid value, damaged somewhere (a field replaced, deleted, made a throwing
 * getter, a node made a throwing Proxy, an unknown field added, a list made sparse). */
function damage(value, label) {
  if (typeof value === "string") {
    const at = int(0, value.length);
    const cut = pick([
      () => [value.slice(0, at), "cut"],
      () => [value.slice(0, at) + pick(["\uD800", "\uFFFE", "\0", "\uDC00\uD800", "é", ",", "\n", "~"]) + value.slice(at), "odd character"],
      () => [value.slice(0, at) + value.slice(at + 1), "one character less"],
      () => [value + value, "doubled"],
      () => [value.replace(/[0-9]/g, (d) => (rng() < 0.05 ? pick(["9", "e999", "-", "NaN"]) : d)), "digits changed"],
    ]);
    const [v, how] = cut();
    return [v, `${label}, ${how}`];
  }
  if (typeof value !== "object" || value === null || ArrayBuffer.isView(value)) return hostile();
  let copy;
  try {
    copy = structuredClone(value);
  } catch {
    return hostile(); // a canvas or a handle
  }
  let node = copy;
  let path = "";
  for (let d = int(0, 4); d > 0; d--) {
    const keys = Object.keys(node).filter((k) => typeof node[k] === "object" && node[k] !== null);
    if (keys.length === 0) break;
    const k = pick(keys);
    path += `.${k}`;
    node = node[k];
  }
  const keys = Object.keys(node);
  const key = keys.length && chance(0.9) ? pick(keys) : pick(["unknown", "length", "0"]);
  const how = int(0, 6);
  let what = "unchanged";
  try {
    // (Setting an array's length to a hostile value runs its conversion, which may throw.)
    if (how <= 2) {
      const [h, hl] = hostile();
      what = `= ${hl}`;
      node[key] = h;
    } else if (how === 3) {
      delete node[key];
      what = "deleted";
    } else if (how === 4) {
      withThrowingGetter(node, key);
      what = "a throwing getter";
    } else if (how === 5 && Array.isArray(node)) {
      node.length = int(node.length + 1, node.length + 100000);
      what = "made sparse";
    } else {
      const [h, hl] = hostile();
      const inner = node[key];
      what = typeof inner === "object" && inner !== null && chance(0.5) ? "a throwing Proxy" : `= ${hl}`;
      node[key] = what === "a throwing Proxy" ? throwingProxy(inner) : h;
    }
  } catch {
    what = "unchanged";
  }
  return [copy, `${label} with ${path}.${key} ${what}`];
}

// ---------------------------------------------------------------------------------------------
// A fake canvas whose 2-D context takes every call, so that draws get deep in Node (the module
// takes instances of HTMLCanvasElement only; Node has none, so these stand in).

globalThis.CanvasRenderingContext2D ??= class CanvasRenderingContext2D {
  constructor() {
    return new Proxy(this, {
      get(target, key) {
        if (key in target || typeof key === "symbol") return target[key];
        if (key === "measureText") return (t) => ({ width: 7 * String(t).length });
        if (key === "canvas") return undefined;
        return () => undefined;
      },
    });
  }
};
globalThis.HTMLCanvasElement ??= class HTMLCanvasElement {
  constructor(width, height, getContext) {
    this.width = width;
    this.height = height;
    if (getContext) this.getContext = getContext;
  }
  getContext(kind) {
    return kind === "2d" ? new globalThis.CanvasRenderingContext2D() : null;
  }
};
const fakeCanvas = (w = 400, h = 300, getContext) => new globalThis.HTMLCanvasElement(w, h, getContext);
const CANVASES = [
  ["a canvas", () => fakeCanvas()],
  ["a 1x1 canvas", () => fakeCanvas(1, 1)],
  ["a 0x0 canvas", () => fakeCanvas(0, 0)],
  ["a canvas of 1e9 px", () => fakeCanvas(1e9, 1e9)],
  ["a canvas of NaN px", () => fakeCanvas(NaN, -5)],
  ["a canvas with no context", () => fakeCanvas(10, 10, () => null)],
  ["a canvas whose getContext throws", () => fakeCanvas(10, 10, thrower("getContext"))],
  ["a canvas with a plain-object context", () => fakeCanvas(10, 10, () => ({}))],
  ["a canvas whose context is a throwing Proxy", () => fakeCanvas(99, 99, () => throwingProxy(new globalThis.CanvasRenderingContext2D()))],
  ["a canvas whose width getter throws", () => Object.defineProperty(fakeCanvas(), "width", { get: thrower("width") })],
  ["a canvas-like object", () => ({ width: 10, height: 10, getContext: () => new globalThis.CanvasRenderingContext2D() })],
  ["a throwing Proxy of a canvas", () => throwingProxy(fakeCanvas())],
];

// ---------------------------------------------------------------------------------------------
// The world: the module, its valid values and the handles under test (rebuilt when a trap
// leaves the module unusable, so that one run finds every class).

let world;
let boots = 0;

async function boot() {
  const url = pathToFileURL(join(pkgDir, "gaitwave.js")).href + (boots ? `?boot=${boots}` : "");
  boots += 1;
  const pkg = await import(url);
  pkg.initSync({ module: wasmBytes });
  const a = pkg.analyze(jones, { fps: 15 });
  const full = new pkg.Session();
  full.load(jones, { fps: 15 });
  const rig = full.walker().rig();
  const model = a.model;
  const smallModel = full.studioModel(null, 12);
  const link = pkg.encodeModel(model);
  const walkLink = pkg.encodeWalk(smallModel, rig);
  const json = pkg.exportJson(model);
  const names = model.signals.map((s) => s.name);
  const alone = new pkg.Session();
  alone.openLink(link);
  const sessions = [
    { s: full, kind: "file", calls: 0 },
    { s: alone, kind: "model", calls: 0 },
    { s: new pkg.Session(), kind: "empty", calls: 0 },
  ];
  const walkers = [full.walker(), alone.walker(), pkg.walkerFor(smallModel, rig)];
  const freed = pkg.walkerFor(smallModel, rig);
  freed.free();
  world = { pkg, model, smallModel, rig, link, walkLink, json, names, sessions, walkers, freed };
}

/** A valid value of an argument kind (or one that is valid in some state). */
function valid(kind) {
  const w = world;
  const signal = () => int(0, w.names.length - 1);
  const edits = () =>
    pick([
      null,
      undefined,
      [],
      [{ signal: pick(w.names), harmonic: 1, gain: 2, off: false, shiftRad: 0.5 }],
      [{ signal: pick(w.names), harmonic: int(1, 12), off: true }, { signal: pick(w.names), harmonic: int(1, 5), gain: rng() * 3 }],
    ]);
  switch (kind) {
    case "text":
      return chance(0.04) ? [jones, "JONES"] : pick([[small, "JONES cropped"], [small, "JONES cropped"], ["frame,a,b\n0,1,2\n1,2,3\n", "a tiny signals file"]]);
    case "options":
      return pick([[undefined, "no options"], [null, "null"], [{}, "{}"], [{ fps: 15 }, "{ fps: 15 }"],
        [{ fps: 15, strideFrames: 24 }, "{ fps: 15, strideFrames: 24 }"], [{ fps: 15, components: 20, repeats: 3 }, "{ fps, components, repeats }"],
        [{ fps: 15, strideModel: "mean", samples: 2048 }, "{ mean stride }"], [{ startFrame: { a: 1 }, individual: "x" }, "{ startFrame, individual }"]]);
    case "raw":
    case "bool":
      return pick([[true, "true"], [false, "false"], [undefined, "undefined"]]);
    case "model":
      return chance(0.5) ? [w.smallModel, "a K = 12 model"] : [w.model, "the JONES model"];
    case "models":
      return [[w.smallModel, w.smallModel], "[model, model]"];
    case "weights":
      return pick([[[0.5, 0.5], "[0.5, 0.5]"], [new Float64Array([1, 3]), "Float64Array [1, 3]"]]);
    case "blendOptions":
      return pick([[undefined, "undefined"], [{ align: "none" }, "{ align: none }"], [{ align: "correlation" }, "{ align: correlation }"]]);
    case "bvhOptions":
      return pick([[undefined, "undefined"], [{ fps: 30, frames: 12 }, "{ fps: 30, frames: 12 }"], [{ inPlace: true, frames: 4, scale: 0.01 }, "{ inPlace, scale }"]]);
    case "rig":
      return [w.rig, "the JONES rig"];
    case "rigOrNone":
      return pick([[w.rig, "the JONES rig"], [undefined, "undefined"], [null, "null"]]);
    case "link":
      return pick([[w.link, "a link"], [w.walkLink, "a walk link"], [`#m=${w.link}`, "#m= link"], [`https://x.example/#m=${w.walkLink}`, "a URL"]]);
    case "json":
      return pick([[w.json, "exportJson's text"], [JSON.stringify(w.smallModel), "JSON.stringify(model)"]]);
    case "individual":
      return pick([[undefined, "undefined"], [null, "null"], ["ind1", "'ind1'"]]);
    case "times":
      return pick([[new Float64Array([0, 0.1, 0.5, 2]), "Float64Array of times"], [[0, 1, 2, -3.5], "[0, 1, 2, -3.5]"], [[], "[]"]]);
    case "strideScale":
      return [0.25 + rng() * 2, "a stride scale"];
    case "chart":
      return [pick(["raw", "rawCompact", "extension", "upsampled", "amplitude", "phase", "series", "footfall"]), "a chart"];
    case "signal":
      return [signal(), "a signal"];
    case "components":
      return [int(0, 260), "a K"];
    case "componentsOrNone":
      return chance(0.3) ? [undefined, "undefined"] : [int(0, 260), "a K"];
    case "width":
    case "height":
      return [int(40, 900), "a size"];
    case "x":
      return [rng() * 130 - 2, "an x"];
    case "minScale":
      return pick([[undefined, "undefined"], [0.5, "0.5"], [2, "2"]]);
    case "samples":
      return [chance(0.9) ? int(8, 256) : int(8, 4096), "samples"];
    case "upTo":
      return [int(0, 30), "upTo"];
    case "focus":
      return chance(0.3) ? [undefined, "undefined"] : [int(0, 30), "focus"];
    case "edits":
      return [edits(), "edits"];
    case "kind":
      return [pick(["link", "json", "csv", "note"]), "a text kind"];
    case "t":
      return [rng() * 20 - 5, "a time"];
    case "deg":
      return [rng() * 720 - 360, "degrees"];
    case "factor":
      return [0.25 + rng() * 3, "a factor"];
    case "canvas": {
      const [label, make] = chance(0.6) ? CANVASES[0] : pick(CANVASES);
      return [make(), label];
    }
    case "walker":
      return chance(0.9) ? [pick(w.walkers), "a walker"] : pick([[w.freed, "a freed walker"], [w.sessions[0].s, "a session"]]);
    default:
      throw new Error(`the fuzzer has no kind ${kind}`);
  }
}

/** One argument: valid, a damaged copy of a valid one, or hostile. */
function argument(kind) {
  const r = rng();
  if (r < 0.55) return valid(kind);
  if (r < 0.75) {
    const [v, label] = valid(kind);
    return damage(v, label);
  }
  return hostile();
}

/** A call's arguments: a quarter of the calls all valid (to reach the work and change the
 * handles' states), a third with one argument damaged or hostile and the rest valid (to reach
 * each argument's check), the rest each argument drawn alone. */
function argumentsFor(kinds) {
  const mode = rng();
  let args;
  if (mode < 0.25) args = kinds.map(valid);
  else if (mode < 0.6) {
    const bad = int(0, kinds.length - 1);
    args = kinds.map((k, i) => (i !== bad ? valid(k) : chance(0.5) ? damage(...valid(k)) : hostile()));
  } else args = kinds.map(argument);
  if (args.length && chance(0.04)) args.length = int(0, args.length - 1);
  else if (chance(0.04)) args.push(hostile());
  return args;
}

// ---------------------------------------------------------------------------------------------
// The checks.

const POISON = /recursive use of an object|already (mutably )?borrowed|unreachable|memory access out of bounds|null function|panicked|RuntimeError/;

/** Where the first non-finite number of a result is, or null. */
function nonFinite(v, path = "result", depth = 0, budget = { n: 2_000_000 }) {
  if (typeof v === "number") return Number.isFinite(v) ? null : `${path} = ${v}`;
  if (typeof v !== "object" || v === null || depth > 12) return null;
  if (ArrayBuffer.isView(v)) {
    if (v instanceof DataView) return null;
    for (let i = 0; i < v.length && budget.n-- > 0; i++) {
      if (typeof v[i] === "number" && !Number.isFinite(v[i])) return `${path}[${i}] = ${v[i]}`;
    }
    return null;
  }
  for (const key of Object.keys(v)) {
    if (budget.n-- <= 0) return null;
    const found = nonFinite(v[key], `${path}.${key}`, depth + 1, budget);
    if (found) return found;
  }
  return null;
}

/** What is wrong with a thrown value, or null for a clear Error: `[class, detail]`. */
function badThrow(e) {
  if (e instanceof WebAssembly.RuntimeError) return [`a wasm trap (${e.message})`, e.message];
  if (!(e instanceof Error)) return ["a thrown value that is no Error", `${typeof e} ${String(e).slice(0, 60)}`];
  // An exception that unwound through wasm frames skipped every destructor on the way (borrow
  // flags, the shadow stack): the argument's own (a getter, a trap) or the engine's.
  const throughWasm = /wasm:\/\/|wasm-function/.test(e.stack ?? "");
  if (e instanceof Hostile) {
    // Harmless when the glue ran it before entering wasm.
    return throughWasm ? ["an argument's exception unwound through wasm", e.message] : null;
  }
  if (!e.message) return ["an Error with no message", ""];
  if (POISON.test(e.message)) return ["a poisoned handle or module", e.message];
  // wasm-bindgen's class check of a handle argument (`editWalk(walker)`) runs in the glue
  // before the call starts, so nothing is touched: its `instanceof` of a revoked Proxy throws
  // the engine's TypeError there. The one raw error the glue may give.
  if (e instanceof TypeError && !throughWasm && /at _assertClass /.test(e.stack ?? "")) return null;
  if (e.constructor !== Error) {
    const what = throughWasm ? "unwound through wasm" : "from the glue";
    return [`a ${e.constructor.name} ${what} (not the shell's Error)`, e.message];
  }
  if (e.message.length > 2000) return ["a message over 2,000 characters", `${e.message.length} characters: ${e.message.slice(0, 80)}`];
  return null;
}

const describeValue = (v) => {
  try {
    if (typeof v === "string") return v.length > 40 ? `string of ${v.length}` : JSON.stringify(v);
    if (typeof v === "bigint") return `${v}n`;
    return String(v).slice(0, 40);
  } catch {
    return typeof v;
  }
};

/** The state a failed call must leave as it was. */
function fingerprint(s) {
  return JSON.stringify([s.modelOnly, s.defaultRig, s.summary()?.strideFrames, s.model()]);
}

/** What is wrong with a handle after a call, or null. */
function probeSession(entry, n) {
  const s = entry.s;
  try {
    s.modelOnly;
    s.summary();
    s.model();
  } catch (e) {
    return `unusable after the call: ${e?.message}`;
  }
  for (const probe of [() => s.seriesError(0, 1), () => s.studio(0, null, 8)]) {
    try {
      probe();
    } catch (e) {
      if (!(e instanceof Error) || POISON.test(e.message)) return `unusable after the call: ${e?.message}`;
    }
  }
  if (n % 40 === 39) {
    // A small valid clip must still load, then the session goes back to what it showed.
    try {
      assert.ok(s.load(small, {}).signals.length > 0);
      if (entry.kind === "file") s.load(jones, { fps: 15 });
      else if (entry.kind === "model") s.openLink(world.link);
      else entry.s = new world.pkg.Session();
    } catch (e) {
      return `a valid load failed after the call: ${e?.message}`;
    }
  }
  return null;
}

function probeWalker(w) {
  try {
    w.strideS;
    w.pose(0.25);
    w.resetCamera();
    w.camera();
    return null;
  } catch (e) {
    return `unusable after the call: ${e?.message}`;
  }
}

// ---------------------------------------------------------------------------------------------
// The run.

test("the fuzzer's table lists every entry of the package", () => {
  const d = declared();
  const missing = [
    ...d.functions.filter((f) => !(f in FUNCTIONS)),
    ...d.session.filter((m) => !(m in SESSION)).map((m) => `Session.${m}`),
    ...d.walker.filter((m) => !(m in WALKER)).map((m) => `Walker.${m}`),
  ];
  assert.deepEqual(missing, [], "declared but not fuzzed (add them to the tables)");
});

test(`every entry survives ${CASES} hostile calls (seed ${SEED})`, async () => {
  await boot();
  const pkg0 = world.pkg;
  const runtime = Object.keys(pkg0).filter((k) => typeof pkg0[k] === "function" && !["initSync", "default", "Session", "Walker"].includes(k));
  const unknown = runtime.filter((f) => !(f in FUNCTIONS));
  assert.deepEqual(unknown, [], "exported but not fuzzed");
  const members = (cls) =>
    Object.getOwnPropertyNames(cls.prototype).filter((m) => m !== "constructor" && !m.startsWith("__") && !ENDING.includes(m));
  assert.deepEqual(members(pkg0.Session).filter((m) => !(m in SESSION)), [], "Session members not fuzzed");
  assert.deepEqual(members(pkg0.Walker).filter((m) => !(m in WALKER)), [], "Walker members not fuzzed");
  const functions = Object.keys(FUNCTIONS).filter((f) => f in pkg0);

  const failures = new Map();
  const counts = { functions: 0, session: 0, walker: 0, threw: 0 };
  const slowest = [];
  // family -> { ok, threw }: how deep the run got (an entry that never returned was only refused).
  const outcomes = new Map();
  // class -> { count, by entry: example }
  const fail = (cls, family, example) => {
    const f = failures.get(cls) ?? { count: 0, entries: new Map() };
    f.count += 1;
    if (!f.entries.has(family)) f.entries.set(family, example);
    failures.set(cls, f);
  };
  const start = performance.now();
  for (let n = 0; n < CASES; n++) {
    const r = rng();
    let target, name, call, after, entry, before, family;
    if (r < 0.35) {
      name = pick(functions);
      target = name;
      family = name;
      const args = argumentsFor(FUNCTIONS[name]);
      call = () => world.pkg[name](...args.map((a) => a[0]));
      target += `(${args.map((a) => a[1]).join(", ")})`;
      counts.functions += 1;
    } else if (r < 0.75) {
      entry = pick(world.sessions);
      name = pick(Object.keys(SESSION));
      const s = entry.s;
      family = `Session.${name}`;
      if (SESSION[name] === GETTER) {
        call = () => s[name];
        target = `Session(${entry.kind}).${name}`;
      } else {
        const args = argumentsFor(SESSION[name]);
        call = () => s[name](...args.map((a) => a[0]));
        target = `Session(${entry.kind}).${name}(${args.map((a) => a[1]).join(", ")})`;
      }
      if (CHANGES.has(name)) before = fingerprint(s);
      after = () => {
        entry.calls += 1;
        return probeSession(entry, entry.calls);
      };
      counts.session += 1;
    } else {
      const i = int(0, world.walkers.length - 1);
      const w = world.walkers[i];
      name = pick(Object.keys(WALKER));
      family = `Walker.${name}`;
      if (WALKER[name] === GETTER) {
        call = () => w[name];
        target = `Walker.${name}`;
      } else {
        const args = argumentsFor(WALKER[name]);
        call = () => w[name](...args.map((a) => a[0]));
        target = `Walker.${name}(${args.map((a) => a[1]).join(", ")})`;
      }
      after = () => probeWalker(w);
      counts.walker += 1;
    }
    const t0 = performance.now();
    let out;
    let threw = false;
    try {
      out = call();
    } catch (e) {
      threw = true;
      counts.threw += 1;
      const bad = badThrow(e);
      if (bad) fail(bad[0], family, `case ${n}: ${target}: ${bad[1]}`);
    }
    const ms = performance.now() - t0;
    const tally = outcomes.get(family) ?? { ok: 0, threw: 0 };
    tally[threw ? "threw" : "ok"] += 1;
    outcomes.set(family, tally);
    slowest.push([ms, target]);
    slowest.sort((x, y) => y[0] - x[0]);
    slowest.length = Math.min(slowest.length, 3);
    if (!threw) {
      if (out instanceof world.pkg.Walker) {
        world.walkers[int(0, world.walkers.length - 1)] = out;
        const stride = out.strideS;
        if (!Number.isFinite(stride)) fail("a walker with a non-finite stride", family, `case ${n}: ${target}`);
      } else {
        const where = nonFinite(out);
        if (where) fail("a non-finite number in a result", family, `case ${n}: ${target}: ${where}`);
      }
    } else if (before !== undefined) {
      let now;
      try {
        now = fingerprint(entry.s);
      } catch (e) {
        now = `unreadable: ${e?.message}`;
      }
      if (now !== before) fail("a failed call changed the session", family, `case ${n}: ${target}`);
    }
    const broken = after?.();
    if (broken) fail(`a handle ${broken.split(":")[0]}`, family, `case ${n}: ${target}: ${broken}`);
    // A trap can leave the module unusable: start a fresh one (counted as a failure above).
    let alive = true;
    try {
      world.pkg.charts();
      new world.pkg.Session().free();
    } catch (e) {
      alive = false;
      fail("the module unusable after the call", family, `case ${n}: ${target}: ${e?.message}`);
    }
    if (!alive || (broken && /unusable|valid load/.test(broken))) await boot();
  }
  const seconds = (performance.now() - start) / 1000;

  // The module itself still works at the end.
  const end = world.pkg.analyze(jones, { fps: 15 });
  assert.equal(end.strideFrames, 24);
  const fresh = new world.pkg.Session();
  assert.equal(fresh.load(jones, { fps: 15 }).strideFrames, 24);
  for (const m of ENDING) fresh[m]();
  assert.throws(() => fresh.summary(), Error, "a freed session throws");

  console.log(
    `boundary fuzzer: ${CASES} cases (seed ${SEED}) in ${seconds.toFixed(1)} s: ` +
      `${counts.functions} function calls, ${counts.session} Session calls, ${counts.walker} Walker calls, ` +
      `${counts.threw} threw; module started ${boots} time(s); slowest: ` +
      slowest.map(([ms, t]) => `${ms.toFixed(0)} ms ${t.slice(0, 80)}`).join("; "),
  );
  const never = [...outcomes].filter(([, t]) => t.ok === 0).map(([f]) => f);
  console.log(
    `boundary fuzzer: returned / threw per entry: ${[...outcomes].sort().map(([f, t]) => `${f} ${t.ok}/${t.threw}`).join(", ")}` +
      (never.length ? `; never returned: ${never.join(", ")}` : ""),
  );
  if (failures.size) {
    const lines = [...failures]
      .sort((a, b) => b[1].count - a[1].count)
      .map(([cls, f]) => {
        const entries = [...f.entries].map(([family, example]) => `    ${family}: ${example.slice(0, 300)}`);
        return `  ${f.count} x ${cls}, in ${f.entries.size} entries:\n${entries.join("\n")}`;
      });
    console.log(`boundary fuzzer: ${failures.size} failure classes:\n${lines.join("\n")}`);
  }
  assert.equal(failures.size, 0, `${failures.size} failure classes (printed above)`);
});
