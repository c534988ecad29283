// The controller, the page's only module with top-level effects but wasm.js's start of the
// module: it waits for wasm, holds the state (`app`), and runs the one load path (`open`: a
// file, a large file, a link or a model JSON) and the one re-analysis path (`reanalyse`), both
// ending in `install`. It starts with a link, else the work kept from the last visit, else the
// demo. What the page shows is view.js's, what each kind of input does sources.js's, the
// controls' events controls.js's, and what each control asks of the controller handlers.js's.

import { analyst } from './analyst.js';
import { buildUp, START_H } from './buildup.js';
import { lesson } from './lesson.js';
import { help } from './help.js';
import { explainHiddenStages } from './stage-why.js';
import { animalName, comparer } from './compare.js';
import { wire } from './controls.js';
import { $, lookup, placeCharts } from './dom.js';
import { historySteps } from './edits.js';
import { exporters } from './exports.js';
import { fetchDemo } from './files.js';
import { handlers } from './handlers.js';
import { footfallView } from './footfall.js';
import * as jointmap from './jointmap.js';
import { gaitPrompts, wantsStride } from './prompts.js';
import { newFile, sources } from './sources.js';
import { componentsOf, DEMO, indexOfSignal, initialSettings, MAX_COMPONENTS, settingsForNewFile } from './state.js';
import { keeper } from './keeper.js';
import { hooks } from './testhooks.js';
import * as ui from './ui.js';
import { history } from './undo.js';
import { nextTask } from './timing.js';
import { readView, sentFigures, writeView } from './url.js';
import { colours, paintStyles } from './palette.js';
import { chartTable } from './registry.js';
import { analysisView } from './view.js';
import { editsOf, SAMPLES } from './studio.js';
import { message, start } from './wasm.js';
import { cutModel, errorPrefix, inBackground, notAnalysed } from './words.js';

async function main() {
  const dom = lookup();
  // `input` is what the analysis on screen came from (sources.js: kind 'file', 'big' or
  // 'model'); `pending` a file waiting for its joint map; `link` the model's value in the
  // address (a shared or opened link), or null; `failed` the input whose opening failed last
  // (settings touched then apply to it, not to the analysis still on screen); `upload` the
  // name of the file the user gave last (its frame rate is asked for).
  const app = { settings: initialSettings(), input: null, pending: null, failed: null, upload: null, result: null, signal: 0, k: readView().k || MAX_COMPONENTS, link: null, sent: null };
  ui.showStart(dom, app.settings, app.k, MAX_COMPONENTS);
  ui.setAnalysed(dom, false);
  const undo = history(app.settings);
  // The tab's store (its id, its lock, its database) opens while the wasm module starts.
  const keeperReady = keeper(dom, app, undo);
  let api;
  try {
    api = await start();
  } catch (err) {
    ui.setStatus(dom, 'The analysis module did not start.');
    ui.showError(dom, `WebAssembly did not start: ${message(err)}`);
    return;
  }
  dom.buildInfo.textContent = api.simd ? 'WebAssembly build with SIMD.' : 'WebAssembly build without SIMD.';
  // The charts, from the one registry (registry.js): the canvases named, the export menu; the
  // stylesheet's colours from the one palette (palette.js).
  paintStyles(colours(api.palette));
  const charts = chartTable(api.charts);
  Object.assign(dom, placeCharts(charts));
  ui.showChartMenu(dom, charts.menu);

  const keeping = await keeperReady;
  const fail = (err, prefix = '') => ui.showError(dom, prefix + message(err));
  /** Runs `work`, a drawing step: a failure is shown, the state stays. */
  const drawing = (work) => { try { work(); } catch (err) { fail(err); } }; // prettier-ignore
  const view = analysisView(dom, api, charts, fail, (edits, record) => steps.edited(edits, record));
  const footfall = footfallView(api, charts, fail);
  const prompts = gaitPrompts(dom, {
    setting: (key, value, what) => setting(key, value, what),
    fps: (fps) => setting('fps', fps, 'Frame rate (fps)'),
  });
  const kinds = sources(api, analyst(), (text) => ui.showProgress(dom, text));
  const current = () => (app.result ? app.result.signals[app.signal] : null);
  const canReanalyse = () => Boolean(app.input && kinds[app.input.kind].update);
  /**
   * The figures a link carries (url.js): the sender's while the view is still the one a link
   * sent, else this screen's own (the error and energy at H, as the studio shows them).
   */
  const figuresNow = () => {
    if (!app.result) return null;
    const edits = editsOf(app);
    const sent = sentFigures(app.sent, { signal: current()?.name, k: app.k, edits });
    if (sent) return sent;
    try {
      const st = api.studio(app.signal, edits, SAMPLES);
      const h = Math.min(st.maxHarmonic, Math.floor(app.k / Math.max(1, st.repeats)));
      return [st.curve.rms[h], st.curve.max[h], st.curve.energyPct[h]];
    } catch {
      return null;
    }
  };
  // The view in the address: the signal, K and, beside a shared model, the studio's edits and
  // figures.
  const writeAddress = (m = app.link) =>
    writeView({ signal: current()?.name ?? null, k: app.k, m, edits: editsOf(app), figures: m ? figuresNow() : null });

  // Each open takes a ticket: only the newest may change the session and the screen, so the
  // last input chosen is the one shown (a file picked while a large one is in the worker wins).
  let tickets = 0;

  /** The one load path: `input` (sources.js) becomes the analysis on screen; false if it did not. */
  async function open(input, { again = false } = {}) {
    const ticket = ++tickets;
    const latest = () => ticket === tickets;
    let outcome;
    try {
      outcome = await kinds[input.kind].open(input, latest);
      if (!latest()) return false;
    } catch (err) {
      if (!latest()) return false;
      fail(err, errorPrefix(input));
      if (input.kind !== 'model') ui.setStatus(dom, notAnalysed(input.name, app.input));
      // A file read but given no stride takes the next settings (and the stride control).
      const text = dom.errorText.textContent;
      const readable = input.kind !== 'model' && wantsStride(text);
      if (readable) app.failed = input;
      else if (app.failed && app.failed.name !== input.name) app.failed = null;
      prompts.failed(text, readable && ((L) => open({ ...input, settings: { ...input.settings, strideFrames: L } })));
      return false;
    }
    if (!outcome.pending) {
      await nextTask(); // the analysis and the drawing in tasks of their own
      return latest() && install(outcome, { fresh: true });
    }
    // A file whose points fit no preset (`again`: the same one, another individual).
    app.pending = outcome.pending;
    ui.showIndividuals(dom, app.pending.description.individuals, app.pending.description.individual);
    jointmap.ask(dom, app.pending, again);
    return false;
  }

  /** The one re-analysis path: the open input with `settings`; on error the analysis stays. */
  async function reanalyse(settings, what = '', record = true) {
    if (!canReanalyse()) return false;
    // An input opened meanwhile wins; this takes no ticket, so an open under way still lands.
    const ticket = tickets;
    const latest = () => ticket === tickets;
    let outcome;
    try {
      outcome = await kinds[app.input.kind].update(app.input, settings, app.result.signals.map((s) => s.name), latest);
      if (!latest()) return false;
    } catch (err) {
      if (!latest()) return false;
      fail(err, what ? `${what}: ` : '');
      prompts.failed(dom.errorText.textContent, (L) => reanalyse({ ...settings, strideFrames: L }, 'Stride'));
      return false;
    }
    return install(outcome, { what, record });
  }

  /** Puts an outcome on screen: a new input (`fresh`: a new undo history) or new settings (a pending file waits on). */
  async function install(outcome, { fresh = false, what = null, record = true }) {
    ui.clearError(dom);
    prompts.cleared();
    const upload = fresh && outcome.input.name === app.upload;
    // Whatever is shown now is what the next settings apply to.
    app.failed = null;
    if (fresh) app.upload = null;
    // A link's figures are the sender's only while its model is on screen.
    if (fresh && !outcome.link) app.sent = null;
    const wanted = fresh ? readView().signal ?? current()?.name : current()?.name;
    const settings = outcome.settings || app.settings;
    const described = app.input && outcome.input.description !== app.input.description;
    if (fresh) undo.reset(settings);
    else if (record) undo.record(settings, what);
    Object.assign(app, { input: outcome.input, pending: fresh ? null : app.pending, settings, link: outcome.link ?? null, result: outcome.result });
    app.signal = indexOfSignal(app.result.signals, wanted, fresh ? 0 : app.signal);
    app.k = Math.min(app.k, componentsOf(app.result.signals[0]));
    ui.showSettings(dom, settings);
    ui.showHistory(dom, undo.canUndo, undo.canRedo);
    if (fresh) ui.showInputControls(dom, app.input.description, app.result);
    // A new input is drawn in steps, the first screen first, each its own task (view.js).
    try {
      await view.show(app, { stepped: fresh });
      writeAddress();
    } catch (err) {
      fail(err);
    }
    // The joint map's editor (closed at first) after the charts: its many menus take a while.
    if ((fresh || described) && app.input.description) {
      jointmap.show(dom, app.input.description, fresh ? app.result.legs.filter((l) => l.measured && l.points.length > 0) : settings.chains);
    }
    // The diagram is drawn by the session that holds the file: not a model alone, nor a big
    // file (its analysis lives in the worker).
    drawing(() => footfall.show(app.input.kind === 'file' ? app.result : null));
    prompts.installed(app.result, { fresh, upload, settings });
    if (outcome.worker) {
      hooks.analysedInWorker(outcome.worker.startedAt, outcome.worker.ms);
      ui.addStatus(dom, inBackground(outcome.worker.ms));
    }
    if (outcome.cut) ui.addStatus(dom, cutModel(outcome.cut, app.result.model.components));
    keeping.keep();
    return true;
  }

  /** A new file (a File, or the demo's text) with the settings the user chose. */
  function openNew(name, { blob = null, text = null }) {
    const input = newFile(name, { blob, text }, settingsForNewFile(app.settings, null));
    if (input.kind === 'file' && !text) ui.setStatus(dom, `Reading ${name}…`);
    return open(input);
  }

  const openLink = (m) => open({ kind: 'model', name: 'a shared link', link: m });
  /** After a bad link: the address shows again what is on screen. */
  const restoreAddress = () => writeAddress(app.input?.kind === 'model' ? app.link : null);

  async function loadDemo() {
    ui.setStatus(dom, 'Loading the demo horse…');
    try {
      const { name, text } = await fetchDemo();
      app.settings = { ...app.settings, fps: DEMO.fps };
      await openNew(name, { text });
    } catch (err) {
      fail(err);
    }
  }

  /** A setting's new value: analysed when the input can be, else kept for the next file. */
  async function setting(key, value, what = '') {
    // A file that failed to open, or waits for its joint map, takes the setting.
    if (app.failed) return open({ ...app.failed, settings: { ...app.failed.settings, [key]: value } });
    if (app.pending) {
      app.pending = { ...app.pending, settings: { ...app.pending.settings, [key]: value } };
      return true;
    }
    const next = { ...app.settings, [key]: value };
    if (canReanalyse()) return reanalyse(next, what);
    app.settings = next;
    return true;
  }

  // Undo and redo of the settings and the studio's harmonic edits (edits.js).
  const steps = historySteps(app, undo, {
    reanalyse,
    canReanalyse,
    show: () => drawing(() => (view.editsChanged(app), exports.relink())), // a shared link follows too
    showHistory: () => ui.showHistory(dom, undo.canUndo, undo.canRedo),
    keep: keeping.keep,
  });

  const exports = exporters(dom, api, {
    app,
    csvOf: (options) => kinds[app.input.kind].csv(app.input, options),
    shared: (m) => {
      app.link = m;
      writeAddress();
    },
    fail,
  });
  wire(dom, view.stride, {
    ...exports,
    ...handlers({ app, dom, view, drawing, writeAddress, current, open, openNew, openLink, restoreAddress, loadDemo, reanalyse, setting, steps, keeping }),
  });

  comparer(api, {
    onScreen: () => (app.result && app.input ? { name: animalName(app.input.name), model: app.result.model, walker: api.walker(), result: app.result } : null),
    settings: () => app.settings,
    openModel: (name, model, rig) => open({ kind: 'model', name, model, rig }),
    readModel: async (name, file) => (await kinds.model.cut({ name, file })).model,
    fail,
  });

  // Start: a link wins, then the work kept from the last visit, then the demo. -----------------
  const opening = readView();
  let shown = false;
  let notice = null; // why the link or the kept work is not on screen, said after the demo
  if (opening.m) {
    // A link is the sender's view: the whole model, its K and the stems the sender edited.
    if (opening.edits) app.settings = { ...app.settings, edits: opening.edits };
    app.sent = { signal: opening.signal, k: opening.k, edits: opening.edits || [], figures: opening.figures };
    shown = await openLink(opening.m);
    if (!shown) notice = dom.errorText.textContent;
  }
  if (!shown) ({ shown, notice = notice } = await keeping.restore(open));
  // The demo at a first start builds the series up before the student touches anything
  // (buildup.js: H from 1, a harmonic a second); a view in the address (its K) or the work
  // kept from the last visit is shown as it was.
  help($('help'));
  explainHiddenStages();
  const building = buildUp({ slider: dom.studio.hSlider, button: $('buildup-play'), line: $('buildup-line') });
  const teaching = lesson({
    button: $('lesson-button'),
    card: $('lesson'),
    counter: $('lesson-counter'),
    title: $('lesson-title'),
    body: $('lesson-body'),
    task: $('lesson-task'),
    check: $('lesson-check'),
    back: $('lesson-back'),
    next: $('lesson-next'),
    close: $('lesson-close'),
  });
  if (!shown) {
    // A lesson's step in the address is a teacher's link: the page opens still at H = 1, at
    // that step.
    const fresh = opening.k == null;
    if (fresh) app.k = app.settings.repeats * START_H;
    await loadDemo();
    if (fresh && app.result) {
      if (opening.lesson) building.showFirst();
      else building.play();
    }
  }
  if (notice) {
    ui.showError(dom, notice);
    restoreAddress();
  }
  teaching.fromAddress();
  hooks.set('ready', 'true');
}

main();
