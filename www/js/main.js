// The page's only module with top-level effects: start wasm, read the view from the address,
// restore the kept work (or open a shared link, or load the demo), and wire the controls (ui)
// to the session (wasm), the analysis worker, the charts, storage and the exports.

import { analyst, WORKER_THRESHOLD } from './analyst.js';
import { copyText, saveCanvasPng, saveText } from './downloads.js';
import { start, message } from './wasm.js';
import * as store from './store.js';
import { history } from './undo.js';
import { watch } from './canvas.js';
import { chartView, strideEditing } from './charts.js';
import { timed, untimed } from './timing.js';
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
import { currentLink, readView, writeView } from './url.js';
import { walkView } from './walk.js';

const STAGE_CHARTS = ['raw', 'extension', 'upsampled', 'amplitude', 'phase', 'series'];
/** The charts that need the raw signals (not drawn for a model alone or a large file). */
const RAW_CHARTS = ['raw', 'rawCompact', 'extension', 'upsampled'];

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
  // `mode` is 'file' (a file analysed here), 'big' (a large file analysed in the worker: the
  // session shows its model with the measured rig, no raw-signal stages) or 'model' (a model
  // alone, from a link or a model JSON; `source` names where it came from).
  const app = {
    settings: initialSettings(),
    file: null, // { name, text, description, big }
    pending: null,
    result: null,
    signal: 0,
    k: 250,
    mode: 'file',
    source: null,
    link: null, // the encoded model in the address (a shared or opened link), or null
  };
  const undo = history(app.settings);
  const worker = analyst();
  const root = document.documentElement;

  // The longest main-thread task (PerformanceObserver 'longtask'), for the large-file path.
  let longest = 0;
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) longest = Math.max(longest, e.duration);
      root.dataset.longestTask = longest.toFixed(0);
    }).observe({ type: 'longtask' });
  } catch {
    // no long-task timing in this browser
  }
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
    ui.showWalkNotice(
      dom,
      api.defaultRig()
        ? 'Proportions are default: a link or a model JSON carries the motion, not the animal\'s ' +
            'segment lengths, so each leg is 1.1 body lengths (the body from the roots\' offsets), ' +
            'each segment half the one above it, and the speed is estimated from the hooves.'
        : '',
    );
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
      if (!hasRaw() && RAW_CHARTS.includes(v.chart)) continue; // hidden: no raw signal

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

  /** True when the raw-signal stages (1 to 3) and the small multiples can be drawn. */
  const hasRaw = () => app.mode === 'file';

  function drawStages() {
    for (const c of STAGE_CHARTS) {
      if (c === 'series') continue;
      if (!hasRaw() && RAW_CHARTS.includes(c)) continue;
      views[c].render(app.signal);
    }
    drawSeries();
  }

  /**
   * Stage 5 for app.k. A K change passes `{ time: timed, keepSize: true }`: its compute and
   * draw measured, and its canvas's size not checked again (see chartView's render).
   */
  function drawSeries({ time = untimed, keepSize = false } = {}) {
    const err = time('gaitwave:k-change:compute', () => api.seriesError(app.signal, app.k));
    time('gaitwave:k-change:draw', () => views.series.render(app.signal, app.k, { keepSize }));
    ui.showKError(dom, `${errorText(err, current().unit)} (K = ${app.k})`);
  }

  function buildMultiples() {
    for (const m of multiples) {
      sizes.unobserve(m.canvas);
      byCanvas.delete(m.canvas);
    }
    if (!hasRaw()) {
      multiples = [];
      multiplesLeg = undefined;
      return;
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
    if (app.mode === 'model') ui.showModelSummary(dom, app.source, r.model);
    else ui.showSummary(dom, app.file.name, r);
    ui.showRawStages(dom, hasRaw(), rawNotice());
    ui.setExports(dom, { hasFile: Boolean(app.file), modelOnly: !hasRaw() });
    ui.showWarnings(dom, r.warnings);
    ui.showSignalPicker(dom, r.signals, app.signal);
    ui.setAnalysed(dom, true);
    const max = componentsOf(r.signals[0]);
    app.k = Math.min(app.k, max);
    ui.showK(dom, app.k, max);
    showSignal(true);
    showWalk();
    // A counter tests wait on: it changes whenever a new analysis is on screen.
    root.dataset.analyses = String(Number(root.dataset.analyses || 0) + 1);
    root.dataset.mode = app.mode;
    ui.setStatus(
      dom,
      app.mode === 'model'
        ? `Showing the model from ${app.source}: ${r.signals.length} signals, stride ${r.strideFrames} frames at ${r.fps} fps.`
        : `Analysed ${app.file.name}: ${r.signals.length} signals, ${r.frames} frames at ${r.fps} fps, stride ${r.strideFrames} frames.`,
    );
  }

  /** Why stages 1 to 3 are missing, when they are. */
  function rawNotice() {
    if (app.mode === 'model') {
      return `This is a model alone (${app.source}): it carries each signal's Fourier components, ` +
        'not the raw tracks, so stages 1 to 3 (the raw signal, its extension and upsampling) ' +
        'cannot be shown. The spectrum, the series and the walk are the model\'s own.';
    }
    if (app.mode === 'big') {
      return `${app.file.name} is large (${(app.file.blob.size / 1048576).toFixed(1)} MB): it was ` +
        'read and analysed in the background so that the page stays responsive, and stages 1 to ' +
        '3 (which would draw every frame) are not shown. The stride is the proposed one; the ' +
        'settings above still apply.';
    }
    return '';
  }

  /** The selected signal's stages (and the small multiples when the leg changed or `rebuild`). */
  function showSignal(rebuild) {
    const s = current();
    if (hasRaw()) ui.showSignalFacts(dom, app.result, s);
    if (rebuild || multiplesLeg !== s.leg) buildMultiples();
    else ui.markMultiple(dom, app.signal);
    drawStages();
    writeView({ signal: s.name, k: app.k, m: app.link });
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
  function reanalyse(settings, what, record = true) {
    if (!app.file) return false;
    if (app.file.big) {
      reanalyseBig(settings, what, record);
      return true;
    }
    const name = current() ? current().name : null;
    let result;
    try {
      result = api.update(analysisOptions(settings, signalNames()));
    } catch (err) {
      fail(err, what ? `${what}: ` : '');
      return false;
    }
    ui.clearError(dom);
    applied(settings, what, record);
    app.result = result;
    app.signal = indexOfSignal(result.signals, name, app.signal);
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    return true;
  }

  /** New settings are on screen: remember them for undo and keep the work. */
  let lastRecord = { what: null, at: 0 };
  function applied(settings, what, record) {
    app.settings = settings;
    app.link = null; // the model changed: the link in the address no longer shows it
    ui.showSettings(dom, settings);
    if (record && JSON.stringify(settings) !== JSON.stringify(undo.present)) {
      const now = performance.now();
      // The steps of one stride drag (changes faster than 0.7 s apart) are one undo.
      if (what === 'Stride' && lastRecord.what === 'Stride' && now - lastRecord.at < 700) undo.amend(settings);
      else undo.push(settings);
      lastRecord = { what, at: now };
    }
    ui.showHistory(dom, undo.canUndo, undo.canRedo);
    keepWork();
  }

  /** A large file's new settings, analysed in the worker (the worker keeps its file). */
  async function reanalyseBig(settings, what, record) {
    const name = current() ? current().name : null;
    let res;
    try {
      res = await inWorker(app.file.name, 'update', { options: analysisOptions(settings, signalNames()) });
      api.loadModel(res.result.model, res.rig);
    } catch (err) {
      fail(err, what ? `${what}: ` : '');
      return false;
    }
    ui.clearError(dom);
    applied(settings, what, record);
    app.result = res.result;
    app.signal = indexOfSignal(res.result.signals, name, app.signal);
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    return true;
  }

  /**
   * A request to the analysis worker with the progress line: shown once the work has taken
   * 200 ms, with the stage and the seconds so far. The page stays usable meanwhile.
   */
  async function inWorker(name, op, payload) {
    const started = performance.now();
    let stage = op === 'csv' ? 'writing the CSV of' : 'reading';
    const show = () =>
      ui.showProgress(dom, `${stage[0].toUpperCase()}${stage.slice(1)} ${name}… ${((performance.now() - started) / 1000).toFixed(1)} s`);
    const timer = setInterval(show, 250);
    const first = setTimeout(show, 200);
    root.dataset.busy = 'true';
    try {
      return await worker.request(op, payload, (s) => {
        stage = s === 'writing the CSV' ? 'writing the CSV of' : s;
      });
    } finally {
      clearInterval(timer);
      clearTimeout(first);
      ui.showProgress(dom, null);
      delete root.dataset.busy;
    }
  }

  /** Keeps what is on screen in browser storage (a reload or a crashed tab comes back to it). */
  async function keepWork() {
    let work = null;
    if (app.mode === 'model' && app.result) {
      // A link keeps its rig; a model JSON has none.
      work = { kind: 'model', name: app.source, model: app.result.model, link: app.link, k: app.k };
    } else if (app.file) {
      // A large file is kept as its Blob: no copy of its text on the main thread.
      work = app.file.big
        ? { kind: 'file', name: app.file.name, blob: app.file.blob, settings: app.settings }
        : { kind: 'file', name: app.file.name, text: app.file.text, settings: app.settings };
    }
    if (!work) return;
    const r = await store.keep(work);
    root.dataset.kept = r.kept ? 'true' : 'false';
    if (!r.kept) ui.setStatus(dom, `${dom.status.textContent} Not kept for the next visit: ${r.reason}.`);
  }

  /** A new file: describe it, then analyse it (or open the joint map when no preset fits). */
  function loadText(name, text) {
    if (text.length > WORKER_THRESHOLD) {
      return analyseBig({ name, blob: new Blob([text]), settings: settingsForNewFile(app.settings, null) });
    }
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
    if (file.blob) return analyseBig(file);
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
    app.mode = 'file';
    app.source = null;
    app.link = null;
    app.file = { name: file.name, text: file.text, description: file.description, big: false };
    newSettings(file.settings);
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
    keepWork();
    return true;
  }

  /** A new file or model: its settings start the undo history. */
  function newSettings(settings) {
    app.settings = settings;
    undo.reset(settings);
    lastRecord = { what: null, at: 0 };
    ui.showHistory(dom, false, false);
  }

  /** A large file: described and analysed in the worker, then its model shown here. */
  async function analyseBig(file) {
    longest = 0;
    const started = performance.now();
    let res;
    try {
      res = await inWorker(file.name, 'analyse', {
        blob: file.blob,
        options: analysisOptions(file.settings),
        individual: file.settings.individual,
      });
    } catch (err) {
      fail(err, `${file.name}: `);
      keepStatus(file.name);
      return false;
    }
    const { description, result, rig } = res;
    if (!result) {
      app.pending = { name: file.name, blob: file.blob, description, settings: file.settings };
      ui.showIndividuals(dom, description.individuals, description.individual);
      showJointmap(description, null);
      ui.showJointmapHint(
        dom,
        `The point names of ${file.name} fit no preset. Put the file's points into each leg's chain, ` +
          'root to tip, then press "Apply joint map". The analysis on screen is still the previous one.',
      );
      dom.jointmap.open = true;
      ui.setStatus(dom, `${file.name}: waiting for the joint map.`);
      return false;
    }
    try {
      api.loadModel(result.model, rig);
    } catch (err) {
      fail(err, `${file.name}: `);
      keepStatus(file.name);
      return false;
    }
    ui.clearError(dom);
    app.pending = null;
    app.mode = 'big';
    app.source = null;
    app.link = null;
    app.file = { name: file.name, blob: file.blob, text: null, description, big: true };
    newSettings(file.settings);
    app.result = result;
    app.signal = indexOfSignal(result.signals, readView().signal, 0);
    ui.showSettings(dom, app.settings);
    ui.showIndividuals(dom, description.individuals, result.individual);
    ui.showJointmapHint(dom, '');
    showJointmap(description, result.legs.filter((l) => l.measured && l.points.length > 0));
    dom.jointmap.hidden = result.layout === 'signals';
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    const total = performance.now() - started;
    root.dataset.bigMs = total.toFixed(0);
    root.dataset.bigWorkerMs = res.ms.toFixed(0);
    root.dataset.bigLongestTask = longest.toFixed(0);
    ui.setStatus(dom, `${dom.status.textContent} Read and analysed in the background in ${(res.ms / 1000).toFixed(1)} s.`);
    keepWork();
    return true;
  }

  /**
   * Shows a model alone (`source` says where it came from); `link` is its encoded form when it
   * came from the address. On error the analysis or model on screen stays.
   */
  function showModel(model, source, link = null, loaded = false) {
    let checked = model;
    if (!loaded) {
      try {
        checked = api.loadModel(model);
      } catch (err) {
        fail(err, `${source}: `);
        return false;
      }
    }
    ui.clearError(dom);
    const name = current() ? current().name : readView().signal;
    app.pending = null;
    app.mode = 'model';
    app.source = source;
    app.link = link;
    app.file = null;
    newSettings(app.settings);
    app.result = {
      model: checked,
      signals: checked.signals,
      fps: checked.fps,
      strideFrames: checked.strideFrames,
      warnings: [],
    };
    app.signal = indexOfSignal(checked.signals, name, 0);
    dom.jointmap.hidden = true;
    dom.individualField.hidden = true;
    try {
      showResult();
    } catch (err) {
      fail(err);
    }
    keepWork();
    return true;
  }

  /** Opens the model of a link (`#m=...`); a bad link gets a message and changes nothing. */
  function openLink(m) {
    let model;
    try {
      model = api.openLink(m);
    } catch (err) {
      fail(err, 'This link could not be opened: ');
      return false;
    }
    return showModel(model, 'a shared link', m, true);
  }

  /** After a bad link: the address shows again what is on screen. */
  function restoreAddress() {
    const s = current();
    writeView({ signal: s ? s.name : null, k: app.k, m: app.mode === 'model' ? app.link : null });
  }

  function showJointmap(description, chains) {
    jointmap.render(dom.jmLegs, dom.jmPoints, description.points, editorChains(description, chains));
  }

  async function loadFile(file) {
    if (file.size > WORKER_THRESHOLD) {
      // Large: the worker reads it (a File crosses to the worker without a copy).
      return analyseBig({ name: file.name, blob: file, settings: settingsForNewFile(app.settings, null) });
    }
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
    if (file.blob) {
      // A large file: the worker reads it again with the other animal.
      if (app.pending) analyseBig({ ...app.pending, settings: { ...app.pending.settings, individual } });
      else reanalyse({ ...app.settings, individual, startFrames: {} }, 'Individual');
      return;
    }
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

  // Stage 5: the K slider redraws only the series chart, once per frame at most. User Timing
  // (timing.js) measures the work of one K change, `gaitwave:k-change` (the series and its
  // chart, with `:compute` and `:draw` inside it), and the walk's new model after it
  // (`gaitwave:k-change:walk`; the walk draws it in its own next frame).
  let kFrame = 0;
  dom.kSlider.addEventListener('input', () => {
    app.k = Number(dom.kSlider.value);
    dom.kValue.textContent = String(app.k);
    if (kFrame) return;
    kFrame = requestAnimationFrame(() => {
      kFrame = 0;
      if (!app.result) return;
      try {
        timed('gaitwave:k-change', () => drawSeries({ time: timed, keepSize: true }));
        timed('gaitwave:k-change:walk', () => walk.setComponents(app.k));
      } catch (err) {
        fail(err);
      }
    });
  });
  dom.kSlider.addEventListener('change', () => {
    if (current()) writeView({ signal: current().name, k: app.k, m: app.link });
  });

  // Undo and redo of the settings ----------------------------------------------------------
  function stepHistory(direction) {
    if (!app.file) return;
    const settings = direction === 'undo' ? undo.undo() : undo.redo();
    if (!settings) return;
    const ok = reanalyse(settings, direction === 'undo' ? 'Undo' : 'Redo', false);
    if (!ok) {
      if (direction === 'undo') undo.redo();
      else undo.undo();
    }
    ui.showHistory(dom, undo.canUndo, undo.canRedo);
  }
  dom.undo.addEventListener('click', () => stepHistory('undo'));
  dom.redo.addEventListener('click', () => stepHistory('redo'));
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey || ui.inTextField(e.target)) return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) stepHistory('undo');
    else if ((key === 'z' && e.shiftKey) || key === 'y') stepHistory('redo');
    else return;
    e.preventDefault();
  });

  // Share and exports ------------------------------------------------------------------------
  dom.shareButton.addEventListener('click', async () => {
    let m;
    try {
      m = api.shareLink();
    } catch (err) {
      fail(err, 'Share: ');
      return;
    }
    app.link = m;
    const s = current();
    writeView({ signal: s ? s.name : null, k: app.k, m });
    const link = currentLink();
    root.dataset.linkLength = String(m.length);
    const copied = await copyText(link);
    ui.showShare(
      dom,
      copied
        ? `Link copied to the clipboard: ${link.length} characters (the model ${m.length}). The address shows it too.`
        : `The clipboard is not available here: the link (${link.length} characters) is selected below, copy it with Ctrl+C.`,
      link,
      !copied,
    );
  });

  const exportError = (what) => (err) => fail(err, `${what}: `);
  dom.exportJson.addEventListener('click', () => {
    try {
      const model = api.model();
      if (!model) throw new Error('nothing to export yet');
      saveText('gaitwave-model.json', 'application/json', api.exportJson(model));
    } catch (err) {
      exportError('Model JSON')(err);
    }
  });
  dom.modelInput.addEventListener('change', async () => {
    const file = dom.modelInput.files && dom.modelInput.files[0];
    dom.modelInput.value = '';
    if (!file) return;
    let model;
    try {
      model = api.importJson(await file.text());
    } catch (err) {
      fail(err, `${file.name}: `);
      return;
    }
    showModel(model, file.name);
  });
  dom.exportCsv.addEventListener('click', async () => {
    if (!app.file) return;
    try {
      const options = analysisOptions(app.settings, signalNames());
      const csv = app.file.big
        ? (await inWorker(app.file.name, 'csv', { blob: app.file.blob, options })).csv
        : api.exportCsv(app.file.text, options);
      saveText('gaitwave-signals.csv', 'text/csv', csv);
    } catch (err) {
      exportError('CSV')(err);
    }
  });
  dom.exportBvh.addEventListener('click', () => {
    try {
      const model = api.model();
      if (!model) throw new Error('nothing to export yet');
      const walker = api.walker();
      const rig = walker.rig();
      walker.free();
      // Two strides at 30 frames per second: a loop an animator can cycle.
      const frames = Math.max(2, Math.round((2 * model.strideFrames * 30) / model.fps));
      saveText('gaitwave-walk.bvh', 'text/plain', api.exportBvh(model, rig, { fps: 30, frames }));
    } catch (err) {
      exportError('BVH')(err);
    }
  });
  const exportCanvas = (chart) =>
    chart === 'walk-side' ? dom.walk.side : chart === 'walk-3d' ? dom.walk.persp : dom.charts[chart];
  dom.exportSvg.addEventListener('click', () => {
    const chart = dom.exportChart.value;
    try {
      if (chart.startsWith('walk')) throw new Error('the walk views are exported as PNG only (their SVG is not in the module yet)');
      const canvas = exportCanvas(chart);
      const width = Math.max(600, Math.round(canvas.clientWidth || 600));
      const height = Math.max(300, Math.round(width * ((canvas.clientHeight || 300) / (canvas.clientWidth || 600))));
      const svg = api.svg(chart, app.signal, chart === 'series' ? app.k : undefined, width, height);
      saveText(`gaitwave-${chart}.svg`, 'image/svg+xml', svg);
    } catch (err) {
      exportError('SVG')(err);
    }
  });
  dom.exportPng.addEventListener('click', () => {
    const chart = dom.exportChart.value;
    saveCanvasPng(`gaitwave-${chart}.png`, exportCanvas(chart)).catch(exportError('PNG'));
  });

  // A link pasted into the address bar of the open page.
  window.addEventListener('hashchange', () => {
    const { m } = readView();
    if (m && m !== app.link && !openLink(m)) restoreAddress();
  });

  // Start: a link wins, then the work kept from the last visit, then the demo. -----------------
  const opening = readView();
  let shown = false;
  let linkError = null;
  if (opening.m) {
    shown = openLink(opening.m);
    if (!shown) linkError = dom.errorText.textContent;
  }
  if (!shown) {
    const work = await store.restore();
    if (work && work.kind === 'model') {
      if (work.k) app.k = work.k;
      shown = (work.link && openLink(work.link)) || showModel(work.model, work.name);
    } else if (work && work.kind === 'file') {
      app.settings = { ...app.settings, ...work.settings };
      ui.showSettings(dom, app.settings);
      if (work.blob) {
        shown = await analyseBig({ name: work.name, blob: work.blob, settings: work.settings });
      } else {
        const description = safeDescribe(work.text, work.settings.individual);
        shown = description
          ? analyseNew({ name: work.name, text: work.text, description, settings: work.settings })
          : false;
      }
    }
    if (shown) ui.setStatus(dom, `${dom.status.textContent} Restored from your last visit.`);
  }
  if (!shown) await loadDemo();
  if (linkError) {
    ui.showError(dom, linkError);
    restoreAddress();
  }
  root.dataset.ready = 'true';

  function safeDescribe(text, individual) {
    try {
      return api.describe(text, individual);
    } catch {
      return null;
    }
  }
}

main();
