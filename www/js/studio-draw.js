// The studio's three charts drawn on canvas: the spectrum of stride harmonics (kept stems lit,
// the cut-off at H dashed, turned-off stems hollow), the partial sum against the signal over
// one stride (with a focused harmonic's cosine and the running sum up to it), and the error
// and energy against H (the error on a log axis, 1 and 0.1 of the unit marked). Every number comes from the session (`Session.studio`,
// `Session.studioCurves`); this module only scales and strokes them. Legends sit in a strip
// above each plot, so they never cover data. The colours are the palette's (`c`: palette.js's
// `colours`), named as there.

import { fit, ratioOf } from './canvas.js';
import { faded } from './palette.js';
import { fmt } from './state.js';

/** Plot margins in CSS px: the legend strip on top, axes left and below (and right when asked). */
const MARGIN = { top: 28, left: 54, bottom: 34, right: 16 };

/**
 * The canvas ready to draw in CSS px, on the palette's background `c.background`; returns `{
 * ctx, w, h, plot }` (plot: `{ x, y, w, h }`).
 */
export function begin(canvas, c, right = MARGIN.right) {
  fit(canvas);
  const ratio = ratioOf(canvas);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  const w = canvas.width / ratio;
  const h = canvas.height / ratio;
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = c.background;
  ctx.fillRect(0, 0, w, h);
  ctx.font = '12px system-ui, sans-serif';
  ctx.lineJoin = 'round';
  const plot = { x: MARGIN.left, y: MARGIN.top, w: Math.max(10, w - MARGIN.left - right), h: Math.max(10, h - MARGIN.top - MARGIN.bottom) };
  return { ctx, w, h, plot };
}

/** The legend: `[label, colour, dash?]` items in the strip above the plot, in `ink`. */
function legend(ctx, plot, items, ink) {
  let x = plot.x;
  const width = items.reduce((w, [label]) => w + 39 + ctx.measureText(label).width, 0);
  if (width > plot.w + 40) ctx.font = `${Math.max(8, Math.floor((12 * (plot.w + 40)) / width))}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  for (const [label, colour, dash] of items) {
    ctx.strokeStyle = colour;
    ctx.lineWidth = 2.5;
    ctx.setLineDash(dash || []);
    ctx.beginPath();
    ctx.moveTo(x, 12);
    ctx.lineTo(x + 18, 12);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = ink;
    ctx.fillText(label, x + 23, 12);
    x += 23 + ctx.measureText(label).width + 16;
  }
  ctx.font = '12px system-ui, sans-serif';
}

/** Nice tick values from lo to hi, about `n` of them. */
export function ticks(lo, hi, n = 5) {
  const span = hi - lo || 1;
  const raw = span / n;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

/** Axes, grid and labels for data ranges `xr`, `yr`; returns the data-to-CSS maps. */
function axes(ctx, plot, xr, yr, { xLabel, yLabel, xTicks }, c) {
  const X = (v) => plot.x + ((v - xr[0]) / (xr[1] - xr[0] || 1)) * plot.w;
  const Y = (v) => plot.y + plot.h - ((v - yr[0]) / (yr[1] - yr[0] || 1)) * plot.h;
  ctx.lineWidth = 1;
  ctx.strokeStyle = c.rule;
  ctx.fillStyle = c.inkSoft;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const v of ticks(yr[0], yr[1])) {
    ctx.beginPath();
    ctx.moveTo(plot.x, Y(v));
    ctx.lineTo(plot.x + plot.w, Y(v));
    ctx.stroke();
    ctx.fillText(fmt(v), plot.x - 5, Y(v));
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const v of xTicks || ticks(xr[0], xr[1], 8)) ctx.fillText(fmt(v), X(v), plot.y + plot.h + 4);
  ctx.fillText(xLabel, plot.x + plot.w / 2, plot.y + plot.h + 18);
  ctx.save();
  ctx.translate(12, plot.y + plot.h / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(yLabel, 0, -6);
  ctx.restore();
  ctx.strokeStyle = c.inkSoft;
  ctx.strokeRect(plot.x, plot.y, plot.w, plot.h);
  return { X, Y };
}

/** A polyline of `ys` at `xs`. */
function line(ctx, X, Y, xs, ys, colour, width, dash) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.setLineDash(dash || []);
  ctx.beginPath();
  ys.forEach((v, i) => (i ? ctx.lineTo(X(xs[i]), Y(v)) : ctx.moveTo(X(xs[i]), Y(v))));
  ctx.stroke();
  ctx.setLineDash([]);
}

/** The range of several arrays, widened by a margin. */
function rangeOf(arrays) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const a of arrays) for (const v of a || []) if (Number.isFinite(v)) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
  if (!Number.isFinite(lo)) return [0, 1];
  const pad = (hi - lo) * 0.06 || 1;
  return [lo - pad, hi + pad];
}

/** Which edits say of harmonic h: `{ off, gain, shiftRad }`. */
export function editOf(edits, name, h) {
  const e = edits.find((x) => x.signal === name && x.harmonic === h);
  return { off: Boolean(e && e.off), gain: e ? e.gain ?? 1 : 1, shiftRad: e ? e.shiftRad ?? 0 : 0 };
}

/**
 * The spectrum of `st` (Session.studio) with H kept and `focus` marked. Returns the geometry
 * pointer and keyboard code needs: `{ hAt(cssX), ampAt(cssY) }`.
 */
export function drawSpectrum(canvas, st, H, focus, edits, c) {
  const { ctx, plot } = begin(canvas, c);
  const hMax = Math.max(1, st.maxHarmonic);
  const top = Math.max(...st.fullAmplitude.slice(1), ...st.amplitude.slice(1), 1e-12) * 1.08;
  const { X, Y } = axes(ctx, plot, [0.5, hMax + 0.5], [0, top], {
    xLabel: `stride harmonic h (bin ${st.repeats}·h)`,
    yLabel: `amplitude (${st.unit})`,
    xTicks: [1, ...ticks(0, hMax, 10).filter((v) => v >= 5 && Number.isInteger(v))],
  }, c);
  const band = plot.w / hMax;
  if (focus != null && focus >= 1 && focus <= hMax) {
    ctx.fillStyle = faded(c.model, 0.12);
    ctx.fillRect(X(focus) - band / 2, plot.y, band, plot.h);
  }
  const width = Math.max(1.5, Math.min(6, band * 0.45));
  for (let h = 1; h <= hMax; h++) {
    const { off, gain } = editOf(edits, st.name, h);
    const kept = h <= H && !off;
    const colour = off ? c.accent : kept ? c.signal : c.pale;
    if (gain !== 1 && !off) {
      ctx.strokeStyle = c.pale;
      ctx.lineWidth = 1;
      ctx.setLineDash([3, 3]);
      ctx.strokeRect(X(h) - width / 2, Y(st.fullAmplitude[h]), width, Y(0) - Y(st.fullAmplitude[h]));
      ctx.setLineDash([]);
    }
    const a = off ? st.fullAmplitude[h] : st.amplitude[h];
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.globalAlpha = off ? 0.35 : 1;
    ctx.beginPath();
    ctx.moveTo(X(h), Y(0));
    ctx.lineTo(X(h), Y(a));
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.beginPath();
    ctx.arc(X(h), Y(a), Math.max(2.5, width * 0.6), 0, 2 * Math.PI);
    if (off) {
      ctx.fillStyle = c.background;
      ctx.fill();
      ctx.lineWidth = 1.5;
      ctx.stroke();
    } else {
      ctx.fillStyle = colour;
      ctx.fill();
    }
    if (h === focus) {
      ctx.strokeStyle = c.model;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(X(h), Y(a), Math.max(6, width), 0, 2 * Math.PI);
      ctx.stroke();
    }
  }
  // The cut-off, between harmonic H and H + 1.
  const cx = plot.x + H * band;
  ctx.strokeStyle = c.accent;
  ctx.lineWidth = 1.5;
  ctx.setLineDash([6, 4]);
  ctx.beginPath();
  ctx.moveTo(cx, plot.y);
  ctx.lineTo(cx, plot.y + plot.h);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = c.accent;
  ctx.textBaseline = 'top';
  ctx.textAlign = cx > plot.x + plot.w - 150 ? 'right' : 'left';
  ctx.fillText(`cut-off: H = ${H} (bin ${st.repeats * H})`, cx + (ctx.textAlign === 'left' ? 5 : -5), plot.y + 4);
  legend(ctx, plot, [
    ['kept', c.signal],
    ['above the cut-off', c.pale],
    ['turned off', c.accent, [2, 2]],
  ], c.ink);
  return {
    hAt: (x) => {
      const h = Math.round(0.5 + (x - plot.x) / band);
      return x < plot.x - band || x > plot.x + plot.w + band ? null : Math.min(hMax, Math.max(1, h));
    },
    ampAt: (y) => Math.max(0, ((plot.y + plot.h - y) / plot.h) * top),
  };
}

/** The partial sum up to H (`curves`: Session.studioCurves) against the signal over one stride. */
export function drawSeries(canvas, st, curves, H, focus, c) {
  const { ctx, plot } = begin(canvas, c);
  const mean = st.amplitude[0] * Math.cos(st.phase[0]);
  const lone = curves.cosine && curves.cosine.map((v) => v + mean);
  const yr = rangeOf([st.reference, curves.partial, lone, curves.upToFocus]);
  const { X, Y } = axes(ctx, plot, [0, st.strideFrames], yr, {
    xLabel: 'frame of the stride',
    yLabel: `${st.unit}, bias removed`,
  }, c);
  line(ctx, X, Y, st.frames, st.reference, c.quiet, 3);
  if (curves.upToFocus && focus !== H) line(ctx, X, Y, st.frames, curves.upToFocus, c.sum, 1.8, [6, 4]);
  if (lone) line(ctx, X, Y, st.frames, lone, c.model, 1.5);
  line(ctx, X, Y, st.frames, curves.partial, c.signal, 2.2);
  const items = [
    ['signal', c.quiet],
    [`sum to H = ${H}`, c.signal],
  ];
  if (lone) items.push([`harmonic ${focus} alone`, c.model]);
  if (curves.upToFocus && focus !== H) items.push([`sum to ${focus}`, c.sum, [6, 4]]);
  legend(ctx, plot, items, c.ink);
  return { X, plot };
}

/** The smallest H whose value in `errors` (indexed by H) is at most `limit`, or null. */
export function firstUnder(errors, limit) {
  const h = errors.findIndex((v) => v <= limit);
  return h < 0 ? null : h;
}

/** The error thresholds the error chart marks and its caption reads out, in the signal's unit. */
export const THRESHOLDS = [1, 0.1];

/**
 * RMS and max error against H on a log axis (left; the thresholds of THRESHOLDS dashed) and the
 * energy share on a linear one (right), H marked.
 */
export function drawErrorCurve(canvas, st, H, c) {
  const { ctx, plot } = begin(canvas, c, 48);
  const hs = st.curve.rms.map((_, i) => i);
  const positive = [...st.curve.max, ...st.curve.rms].filter((v) => v > 0 && Number.isFinite(v));
  const hiLog = Math.ceil(Math.log10(Math.max(...positive, 1e-12)));
  const loLog = Math.min(hiLog - 1, Math.floor(Math.log10(Math.min(...positive, 10 ** hiLog))), -1);
  const X = (v) => plot.x + (v / (st.maxHarmonic || 1)) * plot.w;
  const Y = (v) => plot.y + plot.h - ((Math.log10(Math.max(v, 10 ** loLog)) - loLog) / (hiLog - loLog)) * plot.h;
  ctx.lineWidth = 1;
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  // A label every decade, or every other when they would crowd.
  const every = (hiLog - loLog) * 14 > plot.h ? 2 : 1;
  for (let e = loLog; e <= hiLog; e++) {
    ctx.strokeStyle = c.rule;
    ctx.beginPath();
    ctx.moveTo(plot.x, Y(10 ** e));
    ctx.lineTo(plot.x + plot.w, Y(10 ** e));
    ctx.stroke();
    ctx.fillStyle = c.inkSoft;
    if ((hiLog - e) % every === 0) ctx.fillText(e >= -3 ? fmt(10 ** e) : `1e${e}`, plot.x - 5, Y(10 ** e));
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const v of ticks(0, st.maxHarmonic || 1, 8)) ctx.fillText(fmt(v), X(v), plot.y + plot.h + 4);
  ctx.fillText('number of harmonics H', plot.x + plot.w / 2, plot.y + plot.h + 18);
  ctx.save();
  ctx.translate(12, plot.y + plot.h / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(`error (${st.unit}, log)`, 0, -6);
  ctx.restore();
  ctx.strokeStyle = c.inkSoft;
  ctx.strokeRect(plot.x, plot.y, plot.w, plot.h);
  // The thresholds, and where the RMS first reaches them.
  ctx.setLineDash([4, 3]);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  for (const limit of THRESHOLDS) {
    if (limit < 10 ** loLog || limit > 10 ** hiLog) continue;
    ctx.strokeStyle = c.inkSoft;
    ctx.beginPath();
    ctx.moveTo(plot.x, Y(limit));
    ctx.lineTo(plot.x + plot.w, Y(limit));
    ctx.stroke();
    const at = firstUnder(st.curve.rms, limit);
    ctx.fillStyle = c.inkSoft;
    ctx.fillText(`${fmt(limit)} ${st.unit}${at == null ? '' : `: H = ${at}`}`, plot.x + 4 + (at == null ? 0 : Math.min(X(at), plot.x + plot.w - 90) - plot.x), Y(limit) - 1);
  }
  ctx.setLineDash([]);
  const E = (v) => plot.y + plot.h - (v / 100) * plot.h;
  ctx.fillStyle = c.inkSoft;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  for (const v of [0, 25, 50, 75, 100]) ctx.fillText(`${v} %`, plot.x + plot.w + 5, E(v));
  line(ctx, X, Y, hs, st.curve.max, c.signal, 1.5, [5, 3]);
  line(ctx, X, Y, hs, st.curve.rms, c.signal, 2.2);
  line(ctx, X, E, hs, st.curve.energyPct, c.model, 2.2);
  ctx.strokeStyle = c.accent;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(X(H), plot.y);
  ctx.lineTo(X(H), plot.y + plot.h);
  ctx.stroke();
  for (const [y, colour] of [[Y(st.curve.rms[H]), c.signal], [E(st.curve.energyPct[H]), c.model]]) {
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(X(H), y, 4, 0, 2 * Math.PI);
    ctx.fill();
  }
  legend(ctx, plot, [
    ['RMS error', c.signal],
    ['max', c.signal, [5, 3]],
    ['energy (%)', c.model],
    [`H = ${H}`, c.accent],
  ], c.ink);
}
