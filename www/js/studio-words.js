// The studio's sentences, made from plain values (no DOM, no wasm): the one line about the
// data on screen, and what thesis mode changes.

import { fmt } from './state.js';

/** One line about the data on screen: file, frames and rate, stride, repeats. */
export function studioData(app) {
  const r = app.result;
  const m = r.model;
  const clip = app.input.kind === 'model' ? 'a model alone' : `${r.frames} frames at ${fmt(r.fps)} fps`;
  return (
    `${app.input.name} · ${clip} · stride ${m.strideFrames} frames (${fmt(m.strideFrames / m.fps)} s) · ` +
    `R = ${m.repeats} repeats, so harmonic h is FFT bin ${m.repeats}·h · ${m.signals.length} signals`
  );
}

/** What thesis mode changes, said where its numbers are shown (empty when it is off). */
export function thesisNotice(model) {
  if (!model.thesisExact) return '';
  return (
    'Thesis mode: the model keeps the listing\'s unscaled |X[k]| (without the 2/N of the series) and ' +
    'drops bin 0, the mean. Its amplitudes are N/2 times too large to add up to the signal, which is ' +
    'why stage 5 below shows an error of that size. The studio and the walk divide them by N/2 again, ' +
    'so the stems, the partial sums, the error and the walk here are the series\' own; the sum lacks ' +
    'only the mean (a small constant offset). The exports keep the thesis\'s numbers.'
  );
}
