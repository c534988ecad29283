// The only importer of ../pkg/gaitwave.js: starts the module, owns the one Session, and turns
// thrown values into messages. Everything it returns is plain data the rest of the page keeps.

import init, {
  analyze,
  blendModels,
  charts,
  decodeModel,
  describe,
  encodeModel,
  exportBvh,
  exportCsv,
  exportJson,
  importJson,
  palette,
  retimeModel,
  Session,
  simdEnabled,
  synthesize,
} from '../pkg/gaitwave.js';

// The module is fetched, compiled and instantiated from the moment this module is evaluated,
// before the modules that import it and main.js (docs/build.md, "Page load"). `start` awaits
// the same promise; a failure is reported there (the catch only stops it counting as unhandled).
const loading = init();
loading.catch(() => {});

/** A thrown value as the sentence the page shows (the core's Error says what and where). */
export function message(err) {
  if (err instanceof Error) return err.message;
  if (typeof err === 'string') return err;
  return 'unexpected error: ' + String(err);
}

/**
 * Loads the wasm module (gaitwave_bg.wasm beside gaitwave.js) and returns the page's handle:
 * every call throws an Error with the core's message on bad input, and the session keeps its
 * previous analysis then.
 */
export async function start() {
  await loading;
  let session = new Session();
  return {
    simd: simdEnabled(),
    /** The charts the session draws, read once: `[{ name, title, stage, needsFile }]`. */
    charts: charts(),
    /** The palette, read once: `[{ name, hex, role }]` (palette.js). */
    palette: palette(),
    /** `{ layout, points, frames, individuals, individual, preset, chains, warnings }`. */
    describe: (text, individual) => describe(text, individual == null ? undefined : individual),
    /** A new file: the analysis result, as `analyze` returns it. */
    load: (text, options) => session.load(text, options),
    /** The loaded file again with a whole new options object. */
    update: (options) => session.update(options),
    /** `{ rms, max }` of the K-term series of one signal. */
    seriesError: (signal, k) => session.seriesError(signal, k),
    /**
     * Draws chart on canvas; returns ChartInfo `{ xRange, yRange, plot, series }`. Text never
     * gets smaller than 90 % of the charts' design size in CSS pixels, however narrow the canvas.
     */
    draw: (chart, canvas, signal, k) =>
      session.draw(chart, canvas, signal, k, 0.9 * (window.devicePixelRatio || 1)),
    /** The value under data x, as text. */
    readout: (chart, signal, x, k) => session.readout(chart, signal, x, k),
    /** The walking rig of the current analysis (a `Walker`; the caller frees the old one). */
    walker: () => session.walker(),
    /** Shows a model alone (a link, a model JSON, or a large file's model with its `rig`). */
    loadModel: (model, rig) => session.loadModel(model, rig == null ? undefined : rig),
    /** The link fragment's value for what is on screen (the model, and the rig when known). */
    shareLink: () => session.shareLink(),
    /** Shows a link's model (with its rig, if it carries one); throws a clear Error for a bad link. */
    openLink: (text) => session.openLink(text),
    /** True when a model is shown without its file. */
    modelOnly: () => session.modelOnly,
    /** True when that model walks on a rig of default proportions. */
    defaultRig: () => session.defaultRig,
    /** The model on screen (file or alone), or null. */
    model: () => session.model(),
    /** A chart as an SVG document (the crate's SVG backend, same drawing code). */
    svg: (chart, signal, k, width, height) => session.svg(chart, signal, k, width, height),
    /** The link fragment's value for a model (README, "The link"). */
    encodeModel: (model) => encodeModel(model),
    /** A model from a link (with or without `#m=`); throws a clear Error for a bad link. */
    decodeModel: (text) => decodeModel(text),
    /** The model JSON (docs/model-json.md). */
    exportJson: (model) => exportJson(model),
    /** A model from its JSON. */
    importJson: (text) => importJson(text),
    /** The CSV of every stage, for the file analysed with `options`. */
    exportCsv: (text, options) => exportCsv(text, options),
    /** The synthesized walk as BVH (`rig` from `Walker.rig()`; options `{ fps, frames }`). */
    exportBvh: (model, rig, options) => exportBvh(model, rig, options),
    /** The studio (studio.js): one signal's stride harmonics, `edits` applied (Session.studio). */
    studio: (signal, edits, samples) => session.studio(signal, edits, samples),
    /** The partial sum up to H over one stride, and a focused harmonic's cosine and running sum. */
    studioCurves: (signal, upTo, focus, edits, samples) => session.studioCurves(signal, upTo, focus, edits, samples),
    /** The model on screen, edits applied, cut to K bins (what exports and the link carry). */
    studioModel: (edits, k) => session.studioModel(edits, k),
    /** Texts of that model: the link fragment's value, its model JSON (with a `studio` object
     * saying what it holds), the CSV of every stage with it (a file only), and that sentence. */
    studioLink: (edits, k) => session.studioText('link', edits, k),
    studioJson: (edits, k) => session.studioText('json', edits, k),
    studioCsv: (edits, k) => session.studioText('csv', edits, k),
    studioNote: (edits, k) => session.studioText('note', edits, k),
    /** The signal and its opposite leg's as rotating arms at `t` s of the walk. */
    studioPhasors: (signal, t, upTo, edits) => session.studioPhasors(signal, t, upTo, edits),
    /** Plays the edited model on a Walker. */
    editWalk: (walker, edits) => session.editWalk(walker, edits),
    /** A file's analysis outside the session (compare.js, which cuts its signals at its strikes): what `analyze` returns. */
    analysisOf: (text, options) => analyze(text, options),
    /** Every signal of `model` at `times` (a Float64Array of seconds). */
    synthesize: (model, times) => synthesize(model, times),
    /** A Walker outside the page's session: of a file (`text` analysed with `options`) or of a
     * model alone (default proportions). The caller frees it. */
    walkerOf: ({ text, options, model }) => {
      const own = new Session();
      try {
        if (model) own.loadModel(model);
        else own.load(text, options);
        return own.walker();
      } finally {
        own.free();
      }
    },
    /** The phase-aligned blend of `models` with `weights` (docs/blend.md). */
    blendModels: (models, weights) => blendModels(models, weights),
    /** The model at another stride frequency: its stride `strideScale` times as long. */
    retimeModel: (model, strideScale) => retimeModel(model, strideScale),
    /** Frees the Rust side (the page calls it on pagehide). */
    free: () => {
      if (session) session.free();
      session = null;
    },
  };
}

/**
 * The module without a page, for the analysis worker (worker.js): its own instance, one
 * Session, no canvases. `open` and `update` return the analysis without the per-frame `raw`
 * arrays (the page does not draw them for a large file) and the rig's dimensions.
 */
export async function startHeadless() {
  await init();
  const session = new Session();
  const rigOf = () => {
    try {
      const walker = session.walker();
      const rig = walker.rig();
      walker.free();
      return rig;
    } catch {
      return null; // a signals file: no segment lengths
    }
  };
  const withRig = (result) => {
    const rig = rigOf();
    for (const s of result.signals) delete s.raw;
    return { result, rig };
  };
  return {
    /** A new file read once: `{ description, result, rig }`, `result` and `rig` null when the
     * file needs a joint map first (Session.loadDescribed), `raw` arrays left out. */
    open: (text, options) => {
      const { description, result } = session.loadDescribed(text, options, false);
      return { description, ...(result ? withRig(result) : { result: null, rig: null }) };
    },
    update: (options) => withRig(session.update(options)),
    exportCsv: (text, options) => exportCsv(text, options),
    /** A link, or a model (or its JSON's text) with its rig, opened: the model cut to `k`
     * bins at most, its own count of bins, and the rig it walks on when known (null: default
     * proportions). */
    openModel: ({ link, json, model, rig }, k) => {
      const full = link ? session.openLink(link) : session.loadModel(model ?? importJson(json), rig == null ? undefined : rig);
      return { model: session.studioModel([], k), components: full.components, rig: session.defaultRig ? null : rigOf() };
    },
  };
}
