// The studio, the page's first screen: the harmonics slider (H stride harmonics, bin R·H), the
// spectrum of stride harmonics, the partial sum against the signal over one stride, the error
// and energy against H, beside the walk. Hovering, tapping or focusing a stem draws its cosine
// and the running sum up to it; a click, Enter or Space turns it off or on; a vertical drag or
// Page Up / Page Down scales it; a sideways drag with Shift, or [ and ], turns its phase. Edits go to the controller (`onEdits`), which records them
// for undo and hands them back through `edits(app)`; the maths is the session's
// (`Session.studio`, `studioCurves`, `editWalk`, `studioPhasors`: the arms turn with each walk
// frame, phasors.js). It reads the controller's state, never
// writes it.

import { watch } from './canvas.js';
import { drawPhasors } from './phasors.js';
import { colours } from './palette.js';
import { editOf, drawErrorCurve, drawSeries, drawSpectrum, firstUnder, THRESHOLDS } from './studio-draw.js';
import { dataToCss } from './state.js';
import { ratioOf } from './canvas.js';
import { fmt } from './state.js';
import { hooks } from './testhooks.js';
import { timed } from './timing.js';
import { studioData, thesisNotice } from './studio-words.js';
import { sentFigures } from './url.js';

/** Points per stride of the studio's curves. */
export const SAMPLES = 256;
/** A pointer moved this far (CSS px) vertically on a stem drags its amplitude. */
const DRAG_PX = 4;

/** What the blue partial sum holds, in words: the mean alone, harmonic 1, or harmonics 1 to H. */
export const sumWords = (h) => (h === 0 ? 'the mean alone (H = 0, no harmonic yet)' : `the mean plus the first H harmonics (H = ${h})`);

/** The share of the energy in words: a sum of stems scaled up can hold more than the signal. */
export const energyWords = (pct) =>
  pct > 100.05 ? `more energy than the signal (${fmt(pct)} %: a stem scaled up)` : `${fmt(pct)} % of the energy`;

/** The stride harmonics H that K bins of an R-repeat model hold. */
export const harmonicsOf = (k, repeats) => Math.floor(k / Math.max(1, repeats));

/** The edits of `app` that name a signal of its analysis (a new joint map may rename them). */
export function editsOf(app) {
  const names = new Set(app.result ? app.result.signals.map((s) => s.name) : []);
  return (app.settings.edits || []).filter((e) => names.has(e.signal));
}

/**
 * `edits` with harmonic `h` of signal `name` changed by `change` (`{ off }`, `{ gain }` or
 * `{ shiftRad }`); an
 * edit back to the plain harmonic is dropped, so the list only holds what differs.
 */
export function withEdit(edits, name, h, change) {
  const now = editOf(edits, name, h);
  const next = { signal: name, harmonic: h, ...now, ...change };
  const rest = edits.filter((e) => !(e.signal === name && e.harmonic === h));
  return next.off || Math.abs(next.gain - 1) > 1e-9 || Math.abs(next.shiftRad) > 1e-9 ? [...rest, next] : rest;
}

/**
 * The studio over `dom` (dom.js's `studio` and the K slider) with the session `api` (its
 * charts in the colours of `api.palette`). `walk`
 * is walk.js's view (its `edit(fn)` reaches the walker); `onEdits(edits, record)` hands a new
 * edit list to the controller; `onError(err)` shows a message. Returns `{ show, kChanged,
 * editsChanged, walkerChanged }`.
 */
export function studioView(dom, api, { walk, onEdits, onError, raw = () => null }) {
  const s = dom.studio;
  const c = colours(api.palette);
  // The walk's moment, marked on the series, on stage 1's chart and on the phasors; scrubbing
  // the series or the phasors moves the walk (walk.seek).
  const cursor = (canvas) => {
    const line = document.createElement('div');
    line.className = 'time-cursor';
    line.setAttribute('aria-hidden', 'true');
    line.hidden = true;
    canvas.parentElement.append(line);
    return line;
  };
  const seriesCursor = cursor(s.series);
  const kHarmonics = document.getElementById('k-harmonics');
  let rawCursor = null;
  let seriesMap = null; // drawSeries' { X, plot }
  let phasorMap = null; // drawPhasors' { uAt }
  let moment = { t: 0, u: 0 }; // the walk's time (s) and its frame of the stride
  let boxes = null; // the canvases' offsets in their figures, read after a layout change
  let app = null;
  let st = null; // Session.studio of the signal shown, edits applied
  let geometry = null; // the spectrum's drawSpectrum result
  let focus = null; // the harmonic pointed at or focused
  let drag = null;
  let phasorsFailed = false;
  const hint = s.readout.textContent; // the page's own words for the spectrum

  const H = () => Math.min(st.maxHarmonic, harmonicsOf(app.k, st.repeats));
  const edits = () => editsOf(app);

  function drawCurves() {
    const curves = timed('gaitwave:h-step:compute', () => api.studioCurves(app.signal, H(), focus ?? undefined, edits(), SAMPLES));
    timed('gaitwave:h-step:draw', () => (seriesMap = drawSeries(s.series, st, curves, H(), focus, c)));
    boxes = null;
    placeCursors();
    hooks.set('drawnAt', performance.now(), s.series);
  }

  function drawSpectrumNow() {
    geometry = drawSpectrum(s.spectrum, st, H(), focus, edits(), c);
    hooks.set('drawnAt', performance.now(), s.spectrum);
  }

  /** The words beside the slider and under the charts, for H now. */
  function showNumbers() {
    const h = H();
    const c = st.curve;
    s.hValue.textContent = String(h);
    s.hSlider.value = String(h);
    s.hBin.textContent = `bin R·H = ${st.repeats}·${h} = ${st.repeats * h} of the FFT (K = ${app.k})`;
    // A link's view as it was sent shows the sender's figures (measured against the tracks,
    // which the link does not carry); any other view of a model alone is measured against the
    // model's own whole series.
    const sent = sentFigures(app.sent, { signal: st.name, k: app.k, edits: edits() });
    const [rms, max, pct] = sent || [c.rms[h], c.max[h], c.energyPct[h]];
    const against = sent
      ? ' (the sender\'s figures, measured against the tracks)'
      : app.input.kind === 'model' ? ' (against the model\'s own whole series: a link carries no tracks)' : '';
    s.hError.textContent = `RMS ${fmt(rms)} ${st.unit} · max ${fmt(max)} ${st.unit} · ${energyWords(pct)}`;
    s.errorCaption.textContent =
      `With H = ${h} harmonics the series misses the signal by ${fmt(rms)} ${st.unit} RMS and holds ` +
      `${energyWords(pct).replace(/the energy$/, 'its energy')}${against}; H = ${st.maxHarmonic} holds ${fmt(c.energyPct[st.maxHarmonic])} %. ` +
      `The RMS error (log axis) ${THRESHOLDS.map((limit) => {
        const at = firstUnder(c.rms, limit);
        return at == null ? `never falls to ${fmt(limit)} ${st.unit}` : `first falls to ${fmt(limit)} ${st.unit} at H = ${at}`;
      }).join(' and ')}.`;
    s.seriesCaption.textContent =
      `Grey: ${st.name} over one stride of ${st.strideFrames} frames; blue: ${sumWords(h)}` +
      `; orange, a focused harmonic alone (on the mean); green dashed, the sum up to it.`;
    // Stage 5's slider steps harmonics too: R bins a step.
    dom.kSlider.step = String(st.repeats);
    dom.kSlider.min = '0';
    kHarmonics.textContent = app.k <= 1 && h === 0 ? '(the mean alone: H = 0)' : `= R·H = ${st.repeats}·${harmonicsOf(app.k, st.repeats)} (${harmonicsOf(app.k, st.repeats)} stride harmonic${harmonicsOf(app.k, st.repeats) === 1 ? '' : 's'})`;
    hooks.set('harmonics', h, s.hSlider);
  }

  function showReadout() {
    if (focus == null) {
      s.readout.textContent = hint;
      return;
    }
    const e = editOf(edits(), st.name, focus);
    const share = st.curve.energyPct[focus] - st.curve.energyPct[focus - 1];
    const state = e.off ? 'turned off' : focus > H() ? 'above the cut-off' : 'kept';
    const scaled =
      (e.gain !== 1 && !e.off ? ` (×${fmt(e.gain)} of ${fmt(st.fullAmplitude[focus])})` : '') +
      (e.shiftRad ? ` (phase turned ${fmt(e.shiftRad)} rad)` : '');
    s.readout.textContent =
      `Harmonic ${focus} (bin ${st.repeats * focus}, ${fmt(st.strideFrames / focus)} frames a cycle): ` +
      `amplitude ${fmt(st.amplitude[focus])} ${st.unit}${scaled}, phase ${fmt(st.phase[focus])} rad, ` +
      `${fmt(share)} % of the energy; ${state}.`;
  }

  /** The model's fps and the shown signal's start frame: the walk's t to a frame of the stride. */
  function clock() {
    const m = app.result.model;
    const sm = m.signals.find((x) => x.name === st.name);
    return { fps: m.fps, start: sm ? sm.startFrame : 0, L: st.strideFrames };
  }
  const frameOfStride = (t) => {
    const { fps, start, L } = clock();
    return (((t * fps - start) % L) + L) % L;
  };

  /** The cursors where the walk is now (their offsets read once per layout change). */
  function placeCursors() {
    if (!st || !seriesMap) return;
    const v = raw();
    if (!boxes || (!boxes.raw && v && v.info && v.canvas.getClientRects().length > 0)) {
      if (v && v.canvas && !rawCursor) rawCursor = cursor(v.canvas);
      boxes = {
        series: { left: s.series.offsetLeft, top: s.series.offsetTop },
        raw: v && v.canvas && v.info && v.canvas.getClientRects().length > 0 ? { left: v.canvas.offsetLeft, top: v.canvas.offsetTop, view: v, ratio: ratioOf(v.canvas) } : null,
      };
      const p = seriesMap.plot;
      seriesCursor.style.top = `${boxes.series.top + p.y}px`;
      seriesCursor.style.height = `${p.h}px`;
      if (boxes.raw) {
        const { top, bottom } = boxes.raw.view.info.plot;
        rawCursor.style.top = `${boxes.raw.top + top / boxes.raw.ratio}px`;
        rawCursor.style.height = `${(bottom - top) / boxes.raw.ratio}px`;
      }
    }
    seriesCursor.hidden = false;
    seriesCursor.style.transform = `translateX(${boxes.series.left + seriesMap.X(moment.u)}px)`;
    if (rawCursor) {
      const info = boxes.raw && boxes.raw.view.info;
      const frame = moment.t * clock().fps;
      const inside = info && frame >= info.xRange[0] && frame <= info.xRange[1];
      rawCursor.hidden = !inside;
      if (inside) rawCursor.style.transform = `translateX(${boxes.raw.left + dataToCss(info, frame, boxes.raw.ratio)}px)`;
    }
  }

  /** Moves the walk to frame `u` of the stride, in the stride it is in now. */
  function seekFrame(u) {
    if (u == null || !st) return;
    const { fps, start, L } = clock();
    const n = Math.floor((moment.t * fps - start) / L);
    let t = (n * L + u + start) / fps;
    if (t < 0) t += L / fps;
    walk.seek(t);
  }

  /** A drag (or a tap) on `canvas` scrubs the walk through `frameAt(offsetX)`. */
  function scrubbing(canvas, frameAt) {
    canvas.classList.add('scrub');
    let id = null;
    canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || !st) return;
      id = e.pointerId;
      if (e.pointerType === 'mouse') canvas.setPointerCapture(id);
      seekFrame(frameAt(e.offsetX));
    });
    canvas.addEventListener('pointermove', (e) => {
      if (id === e.pointerId && e.buttons) seekFrame(frameAt(e.offsetX));
    });
    const end = (e) => {
      if (e.pointerId === id) id = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    canvas.addEventListener('keydown', (e) => {
      if (!st || (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight')) return;
      e.preventDefault();
      const L = st.strideFrames;
      seekFrame((moment.u + (e.key === 'ArrowRight' ? 0.5 : L - 0.5)) % L);
    });
  }
  scrubbing(s.series, (x) => {
    if (!seriesMap) return null;
    const p = seriesMap.plot;
    return Math.min(1, Math.max(0, (x - p.x) / p.w)) * st.strideFrames;
  });
  scrubbing(s.phasors, (x) => (phasorMap ? phasorMap.uAt(x) : null));
  s.phasors.tabIndex = 0;

  function drawAll() {
    showNumbers();
    drawSpectrumNow();
    drawCurves();
    drawErrorCurve(s.error, st, H(), c);
    showReadout();
  }

  /** Reads the signal's harmonics again (a new analysis, signal or edit list). */
  function refresh() {
    st = api.studio(app.signal, edits(), SAMPLES);
    s.hSlider.max = String(st.maxHarmonic);
    if (focus != null && focus > st.maxHarmonic) focus = null;
    drawAll();
  }

  const guarded = (work) => {
    try {
      work();
    } catch (err) {
      onError(err);
    }
  };

  /** A new focus: the spectrum, the series and the read-out follow. */
  function setFocus(h) {
    if (!st || h === focus) return;
    focus = h;
    guarded(() => {
      drawSpectrumNow();
      drawCurves();
      showReadout();
    });
  }

  const edit = (h, change, record = true) => onEdits(withEdit(edits(), st.name, h, change), record);
  const toggle = (h) => edit(h, { off: !editOf(edits(), st.name, h).off });
  const scale = (h, gain, record) => edit(h, { off: false, gain: Math.min(10, Math.max(0, gain)) }, record);

  // The spectrum: pointer, touch and keyboard.
  const hAt = (e) => geometry && geometry.hAt(e.offsetX);
  s.spectrum.addEventListener('pointermove', (e) => {
    if (drag && e.pointerId === drag.id) {
      const dx = e.offsetX - drag.x0;
      if (Math.max(Math.abs(e.offsetY - drag.y0), Math.abs(dx)) < DRAG_PX && !drag.moved) return;
      drag.moved = true;
      const full = st.fullAmplitude[drag.h];
      // With Shift, a sideways drag turns the harmonic's phase (a full turn over 240 px).
      if (e.shiftKey) edit(drag.h, { shiftRad: drag.shift0 + (dx / 240) * 2 * Math.PI }, false);
      else if (full > 0) scale(drag.h, geometry.ampAt(e.offsetY) / full, false);
      return;
    }
    if (e.pointerType === 'mouse') setFocus(hAt(e));
  });
  s.spectrum.addEventListener('pointerleave', (e) => {
    if (e.pointerType === 'mouse' && !drag && document.activeElement !== s.spectrum) setFocus(null);
  });
  s.spectrum.addEventListener('pointerdown', (e) => {
    const h = hAt(e);
    if (h == null || !st) return;
    // A finger's first tap picks the stem (nothing is reachable by hover alone); the next toggles.
    if (e.pointerType !== 'mouse' && h !== focus) {
      setFocus(h);
      return;
    }
    setFocus(h);
    drag = { id: e.pointerId, h, x0: e.offsetX, y0: e.offsetY, shift0: editOf(edits(), st.name, h).shiftRad, moved: false };
    if (e.pointerType === 'mouse') s.spectrum.setPointerCapture(e.pointerId);
  });
  const endDrag = (e, cancelled) => {
    if (!drag || e.pointerId !== drag.id) return;
    const d = drag;
    drag = null;
    if (cancelled) return;
    if (d.moved) edit(d.h, {}, true); // the drag's last step, recorded
    else toggle(d.h);
  };
  s.spectrum.addEventListener('pointerup', (e) => endDrag(e, false));
  s.spectrum.addEventListener('pointercancel', (e) => endDrag(e, true));
  s.spectrum.addEventListener('focus', () => setFocus(focus ?? 1));
  s.spectrum.addEventListener('blur', () => setFocus(null));
  s.spectrum.addEventListener('keydown', (e) => {
    if (!st) return;
    const h = focus ?? 1;
    const moves = { ArrowLeft: h - 1, ArrowRight: h + 1, Home: 1, End: st.maxHarmonic };
    if (e.key in moves) setFocus(Math.min(st.maxHarmonic, Math.max(1, moves[e.key])));
    else if (e.key === 'Enter' || e.key === ' ') toggle(h);
    else if (e.key === '[' || e.key === ']') {
      edit(h, { shiftRad: editOf(edits(), st.name, h).shiftRad + ((e.key === ']' ? 1 : -1) * Math.PI) / 12 });
    } else if (e.key === 'PageUp' || e.key === 'PageDown') {
      scale(h, editOf(edits(), st.name, h).gain * (e.key === 'PageUp' ? 1.25 : 0.8), true);
    } else return;
    e.preventDefault();
  });

  const sizes = watch(() => st && guarded(drawAll));
  for (const c of [s.spectrum, s.series, s.error]) sizes.observe(c);

  return {
    /** A new analysis or signal on screen (`state`: the controller's app). */
    show(state) {
      app = state;
      focus = null;
      boxes = null;
      s.data.textContent = studioData(app);
      s.thesis.textContent = thesisNotice(app.result.model);
      s.thesis.hidden = !app.result.model.thesisExact;
      refresh();
    },
    /** H (or K) moved: the series, the spectrum's cut-off and the numbers follow. */
    kChanged(state) {
      app = state;
      if (!st) return;
      showNumbers();
      drawCurves();
      drawSpectrumNow();
      drawErrorCurve(s.error, st, H(), c);
      showReadout();
    },
    /** The edit list changed (a stem, undo or redo): the charts and the walk follow. */
    editsChanged(state) {
      app = state;
      timed('gaitwave:edit', refresh);
      walk.edit((walker) => api.editWalk(walker, edits()));
    },
    /** The walk drew instant `t`: the phasors turn with it (a failure stops them, once said). */
    frame(t) {
      if (!st) return;
      moment = { t, u: frameOfStride(t) };
      placeCursors();
      if (phasorsFailed) return;
      try {
        const pair = api.studioPhasors(app.signal, t, H(), edits());
        const drawn = drawPhasors(s.phasors, pair, st.unit, c, { u: moment.u, L: st.strideFrames });
        phasorMap = drawn;
        if (s.phasorsCaption.textContent !== drawn.caption) s.phasorsCaption.textContent = drawn.caption;
      } catch (err) {
        phasorsFailed = true;
        onError(err);
      }
    },
    /** The walk has a new walker: it plays the edits too (and a thesis model scaled back). */
    walkerChanged() {
      if (app && (edits().length > 0 || app.result.model.thesisExact)) walk.edit((walker) => api.editWalk(walker, edits()));
    },
  };
}
