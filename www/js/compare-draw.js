// The compare panel's charts (compare.js): every compared animal's signal over one stride from
// the reference foot's strike (the curves of compare-align.js: the mean over its cycles, ± 1 SD)
// and its stride harmonics' amplitudes, each animal in its own colour, on 2-D canvases;
// the axes box and labels in the palette's `muted` and `ink` (`c`: palette.js's `colours`).

import { keyOf, SAMPLES, ticks } from './compare-align.js';

/** Stride harmonics shown in the spectrum overlay. */
const HARMONICS = 15;

/**
 * Draws the curves of `key` of every entry (`{ colour, aligned: { curves } }`, compare-align.js)
 * on the canvas over 0 to 100 % of the stride from the reference strike: each the mean over
 * its cycles in a light band of ± 1 SD, the y axis ticked in the signal's unit and the x axis
 * at 0, 25, 50, 75 and 100 %. Returns what it drew: `{ unit, yTicks, xTicks }` (the labels), or
 * null when no entry has the signal.
 */
export function drawStride(canvas, entries, key, c) {
  const ctx = canvas.getContext('2d');
  const [w, h] = [canvas.width, canvas.height];
  const box = { left: 64, right: 20, top: 28, bottom: 40 };
  frameBox(ctx, w, h, box, c);
  const shown = entries.filter((e) => e.aligned.curves.has(key)).map((e) => ({ colour: e.colour, ...e.aligned.curves.get(key) }));
  if (shown.length === 0) return null;
  const sdOf = (s, i) => (s.sd ? s.sd[i] : 0);
  const all = shown.flatMap((s) => Array.from(s.values, (v, i) => [v - sdOf(s, i), v + sdOf(s, i)]).flat());
  let [lo, hi] = [Math.min(...all), Math.max(...all)];
  if (hi - lo < 1e-9) [lo, hi] = [lo - 1, hi + 1];
  const t = ticks(lo, hi);
  const x = (i) => box.left + ((w - box.left - box.right) * i) / SAMPLES;
  const y = (v) => h - box.bottom - ((v - lo) / (hi - lo)) * (h - box.top - box.bottom);
  const unit = shown[0].unit;
  const yTicks = t.values.map((v) => v.toFixed(t.digits));
  const xTicks = [0, 25, 50, 75, 100].map((p) => `${p} %`);
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'right';
  t.values.forEach((v, i) => {
    ctx.strokeStyle = c.muted;
    ctx.beginPath();
    ctx.moveTo(box.left - 4, y(v));
    ctx.lineTo(box.left, y(v));
    ctx.stroke();
    ctx.fillText(yTicks[i], box.left - 6, y(v));
  });
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  [0, 25, 50, 75, 100].forEach((p, i) => {
    const xp = x((p * SAMPLES) / 100);
    ctx.beginPath();
    ctx.moveTo(xp, h - box.bottom);
    ctx.lineTo(xp, h - box.bottom + 4);
    ctx.stroke();
    ctx.fillText(xTicks[i], xp, h - box.bottom + 6);
  });
  ctx.textAlign = 'left';
  ctx.textBaseline = 'alphabetic';
  ctx.fillText(unit, 8, box.top - 10);
  ctx.textAlign = 'right';
  ctx.fillText("stride, from the reference foot's strike", w - box.right, h - 6);
  ctx.textAlign = 'left';
  for (const s of shown.filter((s) => s.sd)) {
    ctx.fillStyle = s.colour;
    ctx.globalAlpha = 0.15;
    ctx.beginPath();
    s.values.forEach((v, i) => (i === 0 ? ctx.moveTo(x(i), y(v + s.sd[i])) : ctx.lineTo(x(i), y(v + s.sd[i]))));
    for (let i = SAMPLES; i >= 0; i--) ctx.lineTo(x(i), y(s.values[i] - s.sd[i]));
    ctx.closePath();
    ctx.fill();
    ctx.globalAlpha = 1;
  }
  for (const s of shown) {
    ctx.strokeStyle = s.colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    s.values.forEach((v, i) => (i === 0 ? ctx.moveTo(x(i), y(v)) : ctx.lineTo(x(i), y(v))));
    ctx.stroke();
  }
  ctx.lineWidth = 1;
  ctx.fillStyle = c.ink;
  return { unit, yTicks, xTicks };
}

/** Clears a canvas and draws the plot's box (margins `box`), with the text style of the labels. */
function frameBox(ctx, w, h, box, c) {
  ctx.clearRect(0, 0, w, h);
  ctx.strokeStyle = c.muted;
  ctx.lineWidth = 1;
  ctx.strokeRect(box.left, box.top, w - box.left - box.right, h - box.top - box.bottom);
  ctx.fillStyle = c.ink;
  ctx.font = '12px sans-serif';
}

/** Clears a canvas and draws the axes box, with the text style of the labels. */
function frame(ctx, w, h, pad, c) {
  ctx.clearRect(0, 0, w, h);
  ctx.strokeStyle = c.muted;
  ctx.strokeRect(pad, pad, w - 2 * pad, h - 2 * pad);
  ctx.fillStyle = c.ink;
  ctx.font = '12px sans-serif';
}

/** The amplitude of stride harmonics 1 to HARMONICS of signal `key` of every entry. */
export function drawSpectrum(canvas, entries, key, c) {
  const ctx = canvas.getContext('2d');
  const [w, h, pad] = [canvas.width, canvas.height, 40];
  const series = entries
    .map((e) => {
      const s = e.model.signals.find((m) => keyOf(m) === key);
      if (!s) return null;
      const r = Math.max(1, e.model.repeats);
      const amps = Array.from({ length: HARMONICS }, (_, i) => s.amplitude[r * (i + 1)] ?? 0);
      return { colour: e.colour, amps, unit: s.unit };
    })
    .filter(Boolean);
  frame(ctx, w, h, pad, c);
  if (series.length === 0) return;
  const hi = Math.max(1e-9, ...series.flatMap((s) => s.amps));
  const x = (i) => pad + ((w - 2 * pad) * i) / (HARMONICS - 1);
  const y = (v) => h - pad - ((h - 2 * pad) * v) / hi;
  for (let i = 0; i < HARMONICS; i += 2) ctx.fillText(String(i + 1), x(i) - 3, h - pad + 16);
  ctx.fillText(`amplitude, 0 to ${hi.toFixed(1)} ${series[0].unit}`, pad, pad - 6);
  ctx.fillText('stride harmonic', w - pad - 90, h - 4);
  for (const s of series) {
    ctx.strokeStyle = s.colour;
    ctx.fillStyle = s.colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    s.amps.forEach((v, i) => (i === 0 ? ctx.moveTo(x(i), y(v)) : ctx.lineTo(x(i), y(v))));
    ctx.stroke();
    s.amps.forEach((v, i) => ctx.fillRect(x(i) - 2, y(v) - 2, 4, 4));
  }
}
