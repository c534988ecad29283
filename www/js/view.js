// The analysis on screen: its summary, warnings and signal picker, the studio (studio.js),
// the stages' charts (the registry's pipeline, registry.js) and the small multiples, K, and
// the walk. It reads the controller's state (`app`: input, result, signal, k) and never
// writes it; a chart whose canvas is resized is drawn again.

import { watch } from './canvas.js';
import { chartView } from './charts.js';
import { OWN_VIEWS } from './registry.js';
import { componentsOf, errorText } from './state.js';
import { hooks } from './testhooks.js';
import { studioView } from './studio.js';
import { laidOut, nextTask, timed } from './timing.js';
import * as ui from './ui.js';
import { message } from './wasm.js';
import { walkView } from './walk.js';
import { analysedStatus, DEFAULT_RIG_NOTICE, rawNotice, rigText } from './words.js';

/**
 * The view over `dom` (dom.js, its canvases placed) drawing with the session `api` the
 * charts of `table` (registry.js's chartTable: each pipeline chart on `dom.charts[name]`);
 * `onError(err, prefix)` shows a message, `onEdits(edits, record)` takes the studio's harmonic
 * edits. Returns `{ show, showSignal, kChanged, editsChanged, stride }` (`stride`: the first
 * stage's chart, the raw signal, whose stride controls.js lets the user drag).
 */
export function analysisView(dom, api, table, onError, onEdits) {
  let app = null; // the state shown last
  const bindings = {
    draw: (chart, canvas, signal, k) => api.draw(chart, canvas, signal, k),
    readout: (chart, signal, x, k) => api.readout(chart, signal, x, k),
    onError,
  };
  const views = table.pipeline.map((c) =>
    Object.assign(chartView(dom.charts[c.name], c.name, bindings), { stage: c.stage, needsFile: c.needsFile, takesK: c.stage === table.kStage }),
  );
  const byCanvas = new Map(views.map((v) => [v.canvas, v]));
  let multiples = [];
  let multiplesLeg; // the leg the small multiples show
  let shows = 0; // how many shows have started (a newer one supersedes an older one's steps)
  const walk = walkView(dom.walk, { onError: (err) => onError(err, 'Walk: '), onFrame: (t) => studio.frame(t) });
  // The studio marks the walk's moment on the first stage's chart too.
  const studio = studioView(dom, api, { walk, onEdits, onError: (err) => onError(err, 'Studio: '), raw: () => views.find((v) => v.stage === table.stages[0]) });

  /** True when the raw-signal stages (1 to 3) and the small multiples can be drawn. */
  const hasRaw = () => Boolean(app) && app.input.kind === 'file';
  const shown = (v) => hasRaw() || !v.needsFile;
  const current = () => app.result.signals[app.signal];

  const sizes = watch((canvases) => {
    for (const c of canvases) {
      const v = byCanvas.get(c);
      if (!v || !shown(v)) continue;
      try {
        v.redraw();
      } catch (err) {
        onError(err);
      }
    }
  });
  for (const v of views) sizes.observe(v.canvas);

  // The K stage for app.k: its error and its chart. A K change keeps the canvas's size (see
  // chartView's render: checking it would cost a layout of the whole page).
  const seriesError = () => api.seriesError(app.signal, app.k);
  const drawSeries = (keepSize) => {
    for (const v of views) if (v.takesK) v.render(app.signal, app.k, { keepSize });
  };
  const showSeriesError = (err) => ui.showKError(dom, `${errorText(err, current().unit)} (K = ${app.k})`);

  function drawStages() {
    for (const v of views) if (!v.takesK && shown(v)) v.render(app.signal);
    drawSeries(false);
    showSeriesError(seriesError());
  }

  function buildMultiples() {
    for (const m of multiples) {
      sizes.unobserve(m.canvas);
      byCanvas.delete(m.canvas);
    }
    multiples = [];
    multiplesLeg = undefined;
    if (!hasRaw()) return;
    multiples = ui.showMultiples(dom, app.result.signals, app.signal).map(({ canvas, index }) => {
      const v = chartView(canvas, OWN_VIEWS.multiples, { ...bindings, readout: null });
      v.signal = index;
      byCanvas.set(canvas, v);
      sizes.observe(canvas);
      return v;
    });
    multiplesLeg = current().leg;
    for (const v of multiples) v.render(v.signal);
  }

  /** A new walker for the analysis on screen (none for a signals file: no segment lengths). */
  function showWalk() {
    let walker;
    try {
      walker = api.walker();
    } catch (err) {
      walk.setWalker(null);
      ui.addStatus(dom, `No walk (${message(err)}).`);
      return;
    }
    ui.showWalkNotice(dom, api.defaultRig() ? DEFAULT_RIG_NOTICE : '');
    walk.setWalker(walker, rigText(walker.rig()));
    walk.setComponents(app.k);
    studio.walkerChanged();
  }

  /**
   * The steps that show the selected signal: its studio first (the first screen), then the
   * small multiples (built again when its leg changed or `rebuild`), then the stages below.
   */
  function signalSteps(state, rebuild) {
    app = state;
    // Each step reads the signal selected when it runs: a pick between two steps of a load
    // is then drawn by the steps still to come, not overdrawn by the one picked before.
    return [
      () => {
        if (hasRaw()) ui.showSignalFacts(dom, app.result, current());
        dom.signal.value = String(app.signal);
        studio.show(app);
      },
      () => {
        if (rebuild || multiplesLeg !== current().leg) buildMultiples();
        else ui.markMultiple(dom, app.signal);
      },
      drawStages,
    ];
  }

  /** The selected signal's studio, small multiples and stages, at once. */
  function showSignal(state, rebuild = false) {
    for (const step of signalSteps(state, rebuild)) step();
  }

  return {
    stride: views.find((v) => v.stage === table.stages[0]),
    /**
     * Everything that shows an analysis, after a load or new settings, in steps (the first
     * screen first). `stepped` (a new input) runs each step in a task of its own, the first
     * once the page with the new words is laid out (so that no task is long); without it every
     * step runs before show returns.
     */
    async show(state, { stepped = false } = {}) {
      // A newer show while this one waits between its steps supersedes it: its remaining
      // steps (drawn from the older state) are dropped.
      const mine = ++shows;
      app = state;
      const { input, result: r } = app;
      if (input.kind === 'model') ui.showModelSummary(dom, input.name, r.model);
      else ui.showSummary(dom, input.name, r);
      ui.showRawStages(dom, hasRaw(), rawNotice(input));
      ui.setExports(dom, { hasFile: input.kind !== 'model', modelOnly: !hasRaw() });
      ui.showWarnings(dom, r.warnings);
      ui.showSignalPicker(dom, r.signals, app.signal);
      ui.setAnalysed(dom, true);
      ui.showK(dom, app.k, componentsOf(r.signals[0]));
      const steps = [
        ...signalSteps(app, true),
        () => {
          hooks.count('analyses');
          hooks.set('mode', input.kind);
          ui.setStatus(dom, analysedStatus(input, r));
          showWalk();
        },
      ];
      for (const [i, step] of steps.entries()) {
        if (stepped) await (i === 0 ? laidOut() : nextTask());
        if (mine !== shows) return;
        step();
      }
    },
    showSignal,
    /** The studio, the walk and stage 5 for a new K, measured (User Timing, timing.js). */
    kChanged(state) {
      app = state;
      // The first screen first: the studio's series, then the walk; stage 5 below.
      timed('gaitwave:h-step', () => studio.kChanged(app));
      timed('gaitwave:k-change:walk', () => walk.setComponents(app.k));
      dom.kSlider.value = String(app.k);
      timed('gaitwave:k-change', () => {
        const err = timed('gaitwave:k-change:compute', seriesError);
        timed('gaitwave:k-change:draw', () => drawSeries(true));
        showSeriesError(err);
      });
    },
    /** The studio's harmonic edits changed (a stem, undo or redo): it and the walk follow. */
    editsChanged(state) {
      app = state;
      studio.editsChanged(app);
    },
  };
}
