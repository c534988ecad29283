// The page's only module with top-level effects: start wasm, read the view from the address,
// load the demo, and wire the controls (ui) to the session (wasm) and the charts.

import { start, message } from './wasm.js';
import { watch } from './canvas.js';
import { chartView, strideEditing } from './charts.js';
import { fetchDemo, readFile, wireDrop, wirePicker } from './files.js';
import * as jointmap from './jointmap.js';
import {
  analysisOptions,
  chainsFromEditor,
  clampInt,
  componentsOf,
  editorChains,
  errorText,
  indexOfSignal,
  initialSettings,
  settingsForNewFile,
} from './state.js';
import * as ui from './ui.js';
import { readView, writeView } from './url.js';
import { walkView } from './walk.js';

const STAGE_CHARTS = ['raw', 'extension', 'upsampled', 'amplitude', 'phase', 'series'];

async function main() {
  const dom = ui.lookup();
  ui.setAnalysed(dom, false);
  let api;
  try {
    api = await start();
  } catch (err) {
    ui.setStatus(dom, 'The analysis module did not start.');
    ui.showError(dom, `WebAssembly did not start: ${message(err)}`);
    return;
  }
  dom.buildInfo.textContent = api.simd ? 'WebAssembly build with SIMD.' : 'WebAssembly build without SIMD.';

  // What the page shows: one loaded file and its analysis. `pending` is a file whose names
  // fit no preset, waiting for the joint map.
  const app = {
    settings: initialSettings(),
    file: null, // { name, text, description }
    pending: null,
    result: null,
    signal: 0,
    k: 250,
  };
  const initialView = readView();
  if (initialView.k) app.k = initialView.k;

  const fail = (err, context = '') => {
    ui.showError(dom, context + message(err));
  };
  /** After a file that could not be analysed: say what is still on screen. */
  const keepStatus = (name) => {
    ui.setStatus(
      dom,
      app.file
        ? `${name} was not analysed (see the message above); still showing ${app.file.name}.`
        : `${name} was not analysed (see the message above).`,
    );
  };

  const walk = walkView(dom.walk, { onError: (err) => fail(err, 'Walk: ') });

  /** A new walker for the analysis on screen (none for a signals file: no segment lengths). */
  function showWalk() {
    let walker = null;
    try {
      walker = api.walker();
    } catch (err) {
      walk.setWalker(null);
      ui.setStatus(dom, `${dom.status.textContent} ${message(err)}`);
      return;
    }
    const rig = walker.rig();
    const legs = rig.legs.map((l) => `${l.leg} ${l.segmentPx.map((v) => v.toFixed(0)).join(' + ')} px`);
    walk.setWalker(
      walker,
      `Rig: ${legs.join('; ')}; body ${rig.bodyLengthPx.toFixed(0)} px long, ` +
        `${rig.bodyWidthPx.toFixed(0)} px wide (a side view cannot measure the width: a fifth of the length); ` +
        `speed ${rig.speedPxPerS.toFixed(0)} px/s.`,
    );
    walk.setComponents(app.k);
  }

  // Charts ------------------------------------------------------------------------------
  const bindings = {
    draw: (chart, canvas, signal, k) => api.draw(chart, canvas, signal, k),
    readout: (chart, signal, x, k) => api.readout(chart, signal, x, k),
    onError: (err) => fail(err),
  };
  const views = Object.fromEntries(
    STAGE_CHARTS.map((c) => [c, chartView(dom.charts[c], c, bindings)]),
  );
  let multiples = [];
  let multiplesLeg; // the leg the small multiples show
  const byCanvas = new Map(Object.values(views).map((v) => [v.canvas, v]));
  const sizes = watch((canvases) => {
    for (const c of canvases) {
      const v = byCanvas.get(c);
      if (!v) continue;
      try {
        v.redraw();
      } catch (err) {
        fail(err);
      }
    }
  });
  for (const v of Object.values(views)) sizes.observe(v.canvas);

  const current = () => (app.result ? app.result.signals[app.signal] : null);
  const signalNames = () => (app.result ? app.result.signals.map((s) => s.name) : null);

  function drawStages() {
    for (const c of STAGE_CHARTS) {
      if (c === 'series') continue;
      views[c].render(app.signal);
    }
    drawSeries();
  }

  function drawSeries() {
    const err = api.seriesError(app.signal, app.k);
    views.series.render(app.signal, app.k);
    ui.showKError(dom, `${errorText(err, current().unit)} (K = ${app.k})`);
  }

  function buildMultiples() {
    for (const m of multiples) {
      sizes.unobserve(m.canvas);
      byCanvas.delete(m.canvas);
    }
    const made = ui.showMultiples(dom, app.result.signals, app.signal, (index) => selectSignal(index, true));
    multiples = made.map(({ canvas, index }) => {
      const v = chartView(canvas, 'rawCompact', { ...bindings, readout: null });
      v.signal = index;
      byCanvas.set(canvas, v);
      sizes.observe(canvas);
      return v;
    });
    multiplesLeg = current() ? current().leg : null;
    for (const v of multiples) v.render(v.signal);
  }

  /** Everything that shows the analysis, after a load or an update. */
  function showResult() {
    const r = app.result;
    ui.showSummary(dom, app.file.name, r);
    ui.showWarnings(dom, r.warnings);
    ui.showSignalPicker(dom, r.signals, app.signal);
    ui.setAnalysed(dom, true);
    const max = componentsOf(r.signals[0]);
    app.k = Math.min(app.k, max);
    ui.showK(dom, app.k, max);
    showSignal(true);
    showWalk();
    // A counter tests wait on: it changes whenever a new analysis is on screen.
    const root = document.documentElement;
    root.dataset.analyses = String(Number(root.dataset.analyses || 0) + 1);
    ui.setStatus(
      dom,
      `Analysed ${app.file.name}: ${r.signals.length} signals, ${r.frames} frames at ${r.fps} fps, stride ${r.strideFrames} frames.`,
    );
  }

  /** The selected signal's stages (and the small multiples when the leg changed or `rebuild`). */
  function showSignal(rebuild) {
    const s = current();
    ui.showSignalFacts(dom, app.result, s);
    if (rebuild || multiplesLeg !== s.leg) buildMultiples();
    else ui.markMultiple(dom, app.signal);
    drawStages();
    writeView({ signal: s.name, k: app.k });
  }

  function selectSignal(index, fromMultiple = false) {
    if (!app.result || index === app.signal) return;
    app.signal = index;
    dom.signal.value = String(index);
    try {
      showSignal(false);
    } catch (err) {
      fail(err);
    }
    if (fromMultiple) ui.markMultiple(dom, index);
  }

  // Analysis ----------------------------------------------------------------------------
  /** Re-analyses the loaded file with `settings`; on error the previous analysis stays. */
  function reanalyse(settings, what) {
    if (!app.file) return false;
    const name = current() ? current().name : null;
    let result;
    try {
      result = api.update(analysisOptions(settings, signalNames()));
    } catch (err) {
      fail(err, what ? `${what}: ` : '');
      return false;
    }
    ui.clearError(dom);
    app.settings = settings;
    app.result = result;
    app.signal = indexOfSignal(result.signals, name, app.signal);
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    return true;
  }

  /** A new file: describe it, then analyse it (or open the joint map when no preset fits). */
  function loadText(name, text) {
    let description;
    try {
      description = api.describe(text, null);
    } catch (err) {
      fail(err, `${name}: `);
      keepStatus(name);
      return false;
    }
    const settings = settingsForNewFile(app.settings, description.individual);
    const tracks = description.layout !== 'signals';
    if (tracks && description.chains.length === 0) {
      app.pending = { name, text, description, settings };
      ui.showIndividuals(dom, description.individuals, description.individual);
      showJointmap(description, null);
      ui.showJointmapHint(
        dom,
        `The point names of ${name} fit no preset (DLC_Horse, Horse-10, the thesis's names). ` +
          'Put the file\'s points into each leg\'s chain, root to tip, then press "Apply joint map". ' +
          'The analysis on screen is still the previous file\'s.',
      );
      dom.jointmap.open = true;
      ui.setStatus(dom, `${name}: waiting for the joint map.`);
      dom.jointmap.scrollIntoView({ block: 'start' });
      dom.jmLegs.querySelector('select')?.focus();
      return false;
    }
    return analyseNew({ name, text, description, settings });
  }

  /** Loads a described file with its settings into the session. */
  function analyseNew(file) {
    let result;
    try {
      result = api.load(file.text, analysisOptions(file.settings));
    } catch (err) {
      fail(err, `${file.name}: `);
      keepStatus(file.name);
      return false;
    }
    ui.clearError(dom);
    app.pending = null;
    app.file = { name: file.name, text: file.text, description: file.description };
    app.settings = file.settings;
    app.result = result;
    const wanted = readView().signal;
    app.signal = indexOfSignal(result.signals, wanted, 0);
    ui.showSettings(dom, app.settings);
    ui.showIndividuals(dom, file.description.individuals, result.individual);
    ui.showJointmapHint(dom, '');
    showJointmap(file.description, result.legs.filter((l) => l.measured && l.points.length > 0));
    dom.jointmap.hidden = result.layout === 'signals';
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    return true;
  }

  function showJointmap(description, chains) {
    jointmap.render(dom.jmLegs, dom.jmPoints, description.points, editorChains(description, chains));
  }

  async function loadFile(file) {
    ui.setStatus(dom, `Reading ${file.name}…`);
    try {
      const { name, text } = await readFile(file);
      loadText(name, text);
    } catch (err) {
      fail(err, `${file.name}: `);
      keepStatus(file.name);
    }
  }

  async function loadDemo() {
    ui.setStatus(dom, 'Loading the demo horse…');
    try {
      const { name, text } = await fetchDemo();
      app.settings = { ...app.settings, fps: 15 };
      loadText(name, text);
    } catch (err) {
      fail(err);
    }
  }

  // Controls ----------------------------------------------------------------------------
  wirePicker(dom.fileInput, loadFile);
  wireDrop(dom.drop, loadFile);
  dom.demoButton.addEventListener('click', loadDemo);
  dom.errorDismiss.addEventListener('click', () => ui.clearError(dom));
  dom.settings.addEventListener('submit', (e) => e.preventDefault());

  const numberSetting = (input, key, label) => {
    input.addEventListener('change', () => {
      const v = ui.numberOf(input);
      if (v == null) {
        ui.markInvalid(input, true);
        ui.showError(dom, `${label}: enter a number`);
        return;
      }
      const next = { ...app.settings, [key]: v };
      if (!app.file) {
        app.settings = next;
        return;
      }
      ui.markInvalid(input, !reanalyse(next, label));
    });
  };
  numberSetting(dom.fps, 'fps', 'Frame rate (fps)');
  numberSetting(dom.cutoff, 'likelihoodCutoff', 'Likelihood cut-off');
  numberSetting(dom.repeats, 'repeats', 'Repeats');
  numberSetting(dom.despike, 'despikeDeg', 'Glitch threshold');
  for (const [input, key] of [
    [dom.closeSeam, 'closeSeam'],
    [dom.thesisExact, 'thesisExact'],
  ]) {
    input.addEventListener('change', () => {
      const next = { ...app.settings, [key]: input.checked };
      if (!app.file) app.settings = next;
      else if (!reanalyse(next)) input.checked = !input.checked;
    });
  }

  dom.individual.addEventListener('change', () => {
    const individual = dom.individual.value;
    const file = app.pending || app.file;
    if (!file) return;
    let description;
    try {
      description = api.describe(file.text, individual);
    } catch (err) {
      fail(err);
      return;
    }
    if (app.pending) {
      // A file still waiting for its joint map: show that animal's points.
      app.pending = { ...app.pending, description, settings: { ...app.pending.settings, individual } };
      showJointmap(description, jointmap.read(dom.jmLegs));
      return;
    }
    const next = { ...app.settings, individual, startFrames: {} };
    if (reanalyse(next, 'Individual')) {
      app.file.description = description;
      showJointmap(description, app.settings.chains);
    } else {
      dom.individual.value = app.result.individual ?? '';
    }
  });

  dom.jmApply.addEventListener('click', () => {
    const { chains, problems } = chainsFromEditor(jointmap.read(dom.jmLegs));
    if (problems.length > 0) {
      ui.showError(dom, `Joint map: ${problems.join('; ')}.`);
      return;
    }
    if (app.pending) {
      const p = app.pending;
      analyseNew({ ...p, settings: { ...p.settings, chains } });
    } else if (app.file) {
      reanalyse({ ...app.settings, chains, startFrames: {} }, 'Joint map');
    }
  });
  dom.jmReset.addEventListener('click', () => {
    const file = app.pending || app.file;
    if (!file) return;
    showJointmap(file.description, null);
  });

  dom.signal.addEventListener('change', () => selectSignal(Number(dom.signal.value)));

  // Stage 1: the stride, from the number fields and from the raw chart. Changes arriving
  // faster than frames (a drag) are coalesced: only the latest is analysed.
  let strideWanted = null;
  let strideFrame = 0;
  const setStride = ({ start, length }) => {
    strideWanted = { start, length };
    if (!strideFrame) {
      strideFrame = requestAnimationFrame(() => {
        strideFrame = 0;
        const w = strideWanted;
        const s = current();
        if (!w || !s) return;
        if (w.start === s.startFrame && w.length === app.result.strideFrames) return;
        reanalyse(
          {
            ...app.settings,
            strideFrames: w.length,
            startFrames: { ...app.settings.startFrames, [s.name]: w.start },
          },
          'Stride',
        );
      });
    }
  };
  const getStride = () =>
    current() && { start: current().startFrame, length: app.result.strideFrames, frames: app.result.frames };
  strideEditing(views.raw, { getStride, onStride: setStride });
  dom.strideStart.addEventListener('change', () => {
    const s = getStride();
    const v = clampInt(ui.numberOf(dom.strideStart), 0, Number.MAX_SAFE_INTEGER);
    if (!s || v == null) return ui.markInvalid(dom.strideStart, true);
    setStride({ start: v, length: s.length });
  });
  dom.strideFrames.addEventListener('change', () => {
    const s = getStride();
    const v = clampInt(ui.numberOf(dom.strideFrames), 1, Number.MAX_SAFE_INTEGER);
    if (!s || v == null) return ui.markInvalid(dom.strideFrames, true);
    setStride({ start: s.start, length: v });
  });
  dom.strideReset.addEventListener('click', () => {
    reanalyse({ ...app.settings, strideFrames: null, startFrames: {} }, 'Stride');
  });

  // Stage 5: the K slider redraws only the series chart, once per frame at most.
  let kFrame = 0;
  dom.kSlider.addEventListener('input', () => {
    app.k = Number(dom.kSlider.value);
    dom.kValue.textContent = String(app.k);
    if (kFrame) return;
    kFrame = requestAnimationFrame(() => {
      kFrame = 0;
      if (!app.result) return;
      try {
        drawSeries();
        walk.setComponents(app.k);
      } catch (err) {
        fail(err);
      }
    });
  });
  dom.kSlider.addEventListener('change', () => {
    if (current()) writeView({ signal: current().name, k: app.k });
  });

  await loadDemo();
  document.documentElement.dataset.ready = 'true';
}

main();
