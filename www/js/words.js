// The sentences the page says about its work (status lines, notices, hints), made from plain
// values: no DOM, no wasm. ui.js puts them on the page as text.

import { fmt } from './state.js';

/** The status line for the analysis on screen (`input.kind` is 'file', 'big' or 'model'). */
export function analysedStatus(input, r) {
  return input.kind === 'model'
    ? `Showing the model from ${input.name}: ${r.signals.length} signals, stride ${fmt(r.strideFrames)} frames at ${fmt(r.fps)} fps.`
    : `Analysed ${input.name}: ${r.signals.length} signals, ${r.frames} frames at ${fmt(r.fps)} fps, stride ${fmt(r.strideFrames)} frames.`;
}

/** After a file that could not be analysed: the file still on screen (`shown`: its input), if any. */
export function notAnalysed(name, shown) {
  return shown && shown.kind !== 'model'
    ? `${name} was not analysed (see the message above); still showing ${shown.name}.`
    : `${name} was not analysed (see the message above).`;
}

/** A model alone cut to what the page shows (a link or JSON of more bins than the K slider reaches). */
export function cutModel(own, shown) {
  return `The model has ${own} components; the page shows and walks its first ${shown} (the most K it draws), and its exports and links carry those.`;
}

/** What an input's error message starts with. */
export function errorPrefix(input) {
  return input.link ? 'This link could not be opened: ' : `${input.name}: `;
}

/** Why stages 1 to 3 are missing, or '' when they are drawn. */
export function rawNotice(input) {
  if (input.kind === 'model') {
    return `This is a model alone (${input.name}): it carries each signal's Fourier components, ` +
      'not the raw tracks, so stages 1 to 3 (the raw signal, its extension and upsampling) ' +
      'cannot be shown. The spectrum, the series and the walk are the model\'s own.';
  }
  if (input.kind === 'big') {
    return `${input.name} is large (${(input.blob.size / 1048576).toFixed(1)} MB): it was ` +
      'read and analysed in the background so that the page stays responsive, and stages 1 to ' +
      '3 (which would draw every frame) are not shown. The stride is the proposed one; the ' +
      'settings above still apply.';
  }
  return '';
}

/** The joint map's hint for a file whose point names fit no preset. */
export function noPresetHint(name) {
  return `The point names of ${name} fit no preset (DLC_Horse, Horse-10, the thesis's names). ` +
    'Put the file\'s points into each leg\'s chain, root to tip, then press "Apply joint map". ' +
    'The analysis on screen is still the previous one.';
}

/** The walk's note for a rig of default proportions. */
export const DEFAULT_RIG_NOTICE =
  'Proportions are default: a link or a model JSON carries the motion, not the animal\'s ' +
  'segment lengths, so each leg is 1.1 body lengths (the body from the roots\' offsets), ' +
  'each segment half the one above it, and the speed is estimated from the hooves.';

/** The rig's dimensions (`Walker.rig()`) in words. */
export function rigText(rig) {
  const legs = rig.legs.map((l) => `${l.leg} ${l.segmentPx.map((v) => v.toFixed(0)).join(' + ')} px`);
  return `Rig: ${legs.join('; ')}; body ${rig.bodyLengthPx.toFixed(0)} px long, ` +
    `${rig.bodyWidthPx.toFixed(0)} px wide (a side view cannot measure the width: a fifth of the length); ` +
    `speed ${rig.speedPxPerS.toFixed(0)} px/s.`;
}

/** The progress line of a worker request: `stage` is what it does ('reading', 'analysing'...). */
export function progressText(stage, name, seconds) {
  return `${stage[0].toUpperCase()}${stage.slice(1)} ${name}… ${seconds.toFixed(1)} s`;
}

/** The status line's addition after a large file's analysis in the worker. */
export function inBackground(workerMs) {
  return `Read and analysed in the background in ${(workerMs / 1000).toFixed(1)} s.`;
}

/** The share line: the link copied, or to be copied by hand. */
export function shareText(copied, link, model) {
  return copied
    ? `Link copied to the clipboard: ${link.length} characters (the model ${model.length}). The address shows it too.`
    : `The clipboard is not available here: the link (${link.length} characters) is selected below, copy it with Ctrl+C.`;
}
