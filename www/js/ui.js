// What the page shows, in the elements of dom.js: the analysis's facts, messages, the pickers
// and the state of the controls, always as text (never as markup). No events, no wasm.

import { fmt, groupByLeg, legLabel, shortLabel, signalLabel } from './state.js';
import { hooks } from './testhooks.js';

function clear(el) {
  while (el.firstChild) el.removeChild(el.firstChild);
}

/** Shows a message in the alert region (role="alert", so screen readers announce it). */
export function showError(dom, text) {
  dom.errorText.textContent = text;
  dom.error.hidden = false;
}

export function clearError(dom) {
  dom.error.hidden = true;
  dom.errorText.textContent = '';
}

export function setStatus(dom, text) {
  dom.status.textContent = text;
}

/**
 * Before any analysis: the settings and K in their fields, and the thesis's K in stage 5's
 * words (index.html holds none of these numbers: state.js has them).
 */
export function showStart(dom, settings, k, thesisK) {
  showSettings(dom, settings);
  showK(dom, k, thesisK);
  dom.kThesis.textContent = String(thesisK);
}

/** Copies the settings into the form's fields. */
export function showSettings(dom, settings) {
  dom.fps.value = String(settings.fps);
  dom.cutoff.value = String(settings.likelihoodCutoff);
  dom.repeats.value = String(settings.repeats);
  dom.despike.value = String(settings.despikeDeg);
  dom.closeSeam.checked = settings.closeSeam;
  dom.thesisExact.checked = settings.thesisExact;
  for (const input of [dom.fps, dom.cutoff, dom.repeats, dom.despike]) input.removeAttribute('aria-invalid');
}

/** The individual select, shown for multi-animal files only. */
export function showIndividuals(dom, individuals, current) {
  clear(dom.individual);
  for (const name of individuals) {
    const o = document.createElement('option');
    o.value = name;
    o.textContent = name;
    dom.individual.append(o);
  }
  dom.individualField.hidden = individuals.length < 2;
  if (current != null) dom.individual.value = current;
}

const LAYOUTS = {
  deepLabCut: 'DeepLabCut CSV',
  sleap: 'SLEAP analysis CSV',
  positions: 'positions CSV',
  signals: 'signals CSV',
};

const FPS_SOURCES = { given: 'as given', timeColumn: 'from the time column', assumed: 'assumed' };

/** The file's facts: name, layout, frames and rate, stride, side lags. */
export function showSummary(dom, fileName, result) {
  dom.summary.hidden = false;
  dom.sumFile.textContent = fileName;
  const preset = result.preset ? `, joints by the ${result.preset} preset` : ', joints by your joint map';
  dom.sumLayout.textContent = (LAYOUTS[result.layout] || result.layout) + (result.layout === 'signals' ? '' : preset);
  const seconds = result.frames / result.fps;
  dom.sumFrames.textContent = `${result.frames} at ${fmt(result.fps)} fps (${FPS_SOURCES[result.fpsSource] || result.fpsSource}), ${fmt(seconds)} s`;
  const proposed = result.proposedStrideFrames;
  const L = result.strideFrames;
  const which = L === proposed ? 'as proposed' : `proposed ${proposed}`;
  dom.sumStride.textContent = `${L} frames (${fmt(L / result.fps)} s), ${which}; repeats with correlation ${fmt(result.strideCorrelation, 2)}`;
  hooks.set('stride', L, dom.sumStride);
  const R = result.model && result.model.repeats;
  dom.sumRepeat.textContent = R ? `the stride ${R} times (R), series of ${result.model.components} components (K)` : '';
  dom.sumRepeat.parentElement.hidden = !R;
  const lags = result.sideLags || [];
  dom.sumLag.textContent = lags.length
    ? lags
        .map((l) => `${legLabel(l.left).split(' ')[0].toLowerCase()} legs: right lags ${fmt(l.lagFrames)} frames (${fmt(100 * l.lagStrideFraction, 2)} % of the stride)`)
        .join('; ') + `; the thesis assumes half a stride (${result.halfStrideFrames} frames)`
    : 'only one side tracked: the other mirrors it half a stride later';
}

/** The core's warnings as a visible list (or nothing when there are none). */
export function showWarnings(dom, warnings) {
  clear(dom.warnings);
  for (const w of warnings) {
    const li = document.createElement('li');
    li.textContent = w;
    dom.warnings.append(li);
  }
  dom.warningsBox.hidden = warnings.length === 0;
}

/** The signal picker: one optgroup per leg. */
export function showSignalPicker(dom, signals, selected) {
  clear(dom.signal);
  for (const group of groupByLeg(signals)) {
    const g = document.createElement('optgroup');
    g.label = group.label;
    for (const { index, signal } of group.items) {
      const o = document.createElement('option');
      o.value = String(index);
      o.textContent = `${signalLabel(signal)}`;
      g.append(o);
    }
    dom.signal.append(g);
  }
  dom.signal.value = String(selected);
}

/**
 * The small multiples of one leg: a button per signal holding a canvas and its name (a click
 * on one is controls.js's). Returns the canvases with their signal index, for view.js to draw.
 */
export function showMultiples(dom, signals, selected) {
  clear(dom.multiples);
  const leg = signals[selected] ? signals[selected].leg : null;
  const group = groupByLeg(signals).find((g) => g.leg === (leg || ''));
  dom.multiplesCaption.textContent = group
    ? `${group.label}${group.leg === 'head' ? '' : ' leg'}: all ${group.items.length} signals. Choose one to walk it through the stages.`
    : '';
  const made = [];
  for (const { index, signal } of group ? group.items : []) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'multiple';
    button.dataset.signal = String(index);
    button.setAttribute('aria-pressed', String(index === selected));
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-hidden', 'true');
    const label = document.createElement('span');
    label.className = 'multiple-label';
    label.textContent = shortLabel(signal);
    button.append(canvas, label);
    button.setAttribute('aria-label', `${signalLabel(signal)}: show its stages`);
    dom.multiples.append(button);
    made.push({ canvas, index });
  }
  return made;
}

/** Marks the selected small multiple. */
export function markMultiple(dom, selected) {
  for (const b of dom.multiples.querySelectorAll('.multiple')) {
    b.setAttribute('aria-pressed', String(Number(b.dataset.signal) === selected));
  }
}

/** Stage 1's number fields and hint, stage 2's and 3's facts, for one signal. */
export function showSignalFacts(dom, result, signal) {
  dom.strideFrames.value = String(result.strideFrames);
  dom.strideFrames.max = String(Math.max(4, result.frames - 1));
  dom.strideStart.value = String(signal.startFrame);
  dom.strideStart.max = String(Math.max(0, result.frames - 1 - result.strideFrames));
  dom.strideStart.removeAttribute('aria-invalid');
  dom.strideFrames.removeAttribute('aria-invalid');
  dom.strideHint.textContent =
    `Frames ${signal.startFrame} to ${signal.startFrame + result.strideFrames} of ${result.frames} ` +
    `(${fmt(signal.startFrame / result.fps)} s to ${fmt((signal.startFrame + result.strideFrames) / result.fps)} s). ` +
    `The start is this signal's own; the length is the same for every signal.`;
  dom.seamFact.textContent = `Seam jump of ${signal.name}: ${fmt(signal.seamJump)} ${signal.unit}.`;
  dom.biasFact.textContent = `Bias (subtracted): ${fmt(signal.bias)} ${signal.unit}.`;
}

/** Stage 5's slider range and value. */
export function showK(dom, k, max) {
  dom.kSlider.max = String(max);
  dom.kSlider.value = String(k);
  showKValue(dom, k);
}

/** The K beside the slider. */
export function showKValue(dom, k) {
  dom.kValue.textContent = String(k);
}

/** Stage 5's error line. */
export function showKError(dom, text) {
  dom.kError.textContent = text;
}

/** Number of a number field, or null when it does not hold one. */
export function numberOf(input) {
  if (input.value.trim() === '') return null;
  const v = Number(input.value);
  return Number.isFinite(v) ? v : null;
}

/** Marks a field as holding a value the core refused (or clears the mark). */
export function markInvalid(input, invalid) {
  if (invalid) input.setAttribute('aria-invalid', 'true');
  else input.removeAttribute('aria-invalid');
}

/** The readout under a chart. */
export function showReadout(canvas, text) {
  const out = document.getElementById(canvas.getAttribute('aria-describedby'));
  if (out) out.textContent = text;
}

/** The thin vertical line following the pointer over a chart (css px from the canvas's left; null hides it). */
export function showCrosshair(canvas, cssX) {
  const line = canvas.parentElement.querySelector('.crosshair');
  if (!line) return;
  if (cssX == null) {
    line.style.display = 'none';
  } else {
    line.style.display = 'block';
    line.style.transform = `translateX(${cssX}px)`;
  }
}

/** Enables or disables the controls that need an analysis. */
export function setAnalysed(dom, yes) {
  for (const e of [dom.signal, dom.strideFrames, dom.strideStart, dom.strideReset, dom.kSlider]) {
    e.disabled = !yes;
  }
}

/** The joint map's hint (a file whose names fit no preset), or none. */
export function showJointmapHint(dom, text) {
  dom.jointmapHint.textContent = text || '';
  dom.jointmapHint.hidden = !text;
}

/** The file's own controls: its individuals and the joint map (neither for a model alone). */
export function showInputControls(dom, description, result) {
  if (!description) {
    dom.individualField.hidden = true;
    dom.jointmap.hidden = true;
    return;
  }
  showIndividuals(dom, description.individuals, result.individual);
  showJointmapHint(dom, '');
  dom.jointmap.hidden = result.layout === 'signals';
}

/** The summary of a model shown without its file (from a link or a model JSON). */
export function showModelSummary(dom, sourceName, model) {
  dom.summary.hidden = false;
  dom.sumFile.textContent = sourceName;
  dom.sumLayout.textContent = 'a gait model (no tracks: the stages that need the raw signals are not shown)';
  dom.sumFrames.textContent = `model of a clip at ${fmt(model.fps)} fps`;
  dom.sumStride.textContent = `${model.strideFrames} frames (${fmt(model.strideFrames / model.fps)} s)`;
  hooks.set('stride', model.strideFrames, dom.sumStride);
  dom.sumRepeat.textContent = `the stride ${model.repeats} times (R), series of ${model.components} components (K)`;
  dom.sumRepeat.parentElement.hidden = false;
  dom.sumLag.textContent = `${model.signals.length} signals`;
}

/** Shows or hides the stages that need the raw signals (1 to 3) and says why. */
export function showRawStages(dom, shown, notice = '') {
  for (const e of dom.fileStages) e.hidden = !shown;
  dom.modelNotice.textContent = notice;
  dom.modelNotice.hidden = !notice;
  dom.multiples.hidden = !shown;
  dom.multiplesCaption.hidden = !shown;
}

/** A note under the walk (e.g. default proportions), or none. */
export function showWalkNotice(dom, text) {
  dom.walk.notice.textContent = text || '';
  dom.walk.notice.hidden = !text;
}

/** The progress line of a long analysis; `text` null hides it. */
export function showProgress(dom, text) {
  dom.progress.hidden = text == null;
  dom.progressText.textContent = text || '';
}

/** Enables the undo and redo buttons as the history allows. */
export function showHistory(dom, canUndo, canRedo) {
  dom.undo.disabled = !canUndo;
  dom.redo.disabled = !canRedo;
}

/** Appends a sentence to the status line. */
export function addStatus(dom, text) {
  dom.status.textContent = `${dom.status.textContent} ${text}`;
}

/** The share line: what happened, and the link in a read-only field (selected when `select`). */
export function showShare(dom, text, link, select) {
  dom.shareStatus.textContent = text;
  dom.shareLink.hidden = false;
  dom.shareLink.value = link;
  if (select) {
    dom.shareLink.focus();
    dom.shareLink.select();
  }
}

/**
 * The export menu's charts (registry.js's `menu`): an option per chart, named by its title,
 * marked when it needs the file or exports as PNG only, the first chosen one selected.
 */
export function showChartMenu(dom, menu) {
  dom.exportChart.replaceChildren(
    ...menu.map(({ chart, label, pngOnly, chosen }) => {
      const o = new Option(label, chart.name, chosen, chosen);
      if (chart.needsFile) o.dataset.needsFile = 'true';
      if (pngOnly) o.dataset.pngOnly = 'true';
      return o;
    }),
  );
}

/** Enables the exports that need a file (CSV) or a chart that is drawn. */
export function setExports(dom, { hasFile, modelOnly }) {
  dom.exportCsv.disabled = !hasFile;
  for (const o of dom.exportChart.options) {
    o.disabled = modelOnly && o.dataset.needsFile === 'true';
  }
  if (dom.exportChart.selectedOptions[0]?.disabled) {
    dom.exportChart.value = [...dom.exportChart.options].find((o) => o.defaultSelected)?.value ?? '';
  }
}

/** True when a key press is typing into a text field (undo there is the field's own). */
export function inTextField(target) {
  if (!target || !target.tagName) return false;
  if (target.isContentEditable) return true;
  if (target.tagName === 'TEXTAREA') return true;
  if (target.tagName !== 'INPUT') return false;
  return !['checkbox', 'radio', 'range', 'button', 'submit', 'reset', 'file', 'color'].includes(target.type);
}
