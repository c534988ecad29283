// The only importer of ../pkg/gaitwave.js: starts the module, owns the one Session, and turns
// thrown values into messages. Everything it returns is plain data the rest of the page keeps.

import init, { describe, Session, simdEnabled } from '../pkg/gaitwave.js';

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
  await init();
  let session = new Session();
  return {
    simd: simdEnabled(),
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
    /** Frees the Rust side (the page calls it on pagehide). */
    free: () => {
      if (session) session.free();
      session = null;
    },
  };
}
