// The phasors: the selected signal's harmonics as rotating arms (epicycles) turning with the
// walk, and beside them the same joint of the opposite leg, whose first arm is half a turn
// behind (the half-stride lag as a phase). The arms' tips are the session's
// (`Session.studioPhasors`); this module draws them and the value the last tip stands for, in
// the palette's colours (`c`: palette.js's `colours`): the signal's arms `signal`, the
// opposite leg's `model`.

import { fmt } from './state.js';
import { begin } from './studio-draw.js';

/** One set of arms in a circle of radius `r` px centred at (`cx`, `cy`), `scale` px per unit. */
function wheel(ctx, p, { cx, cy, scale, colour, label }, c) {
  ctx.strokeStyle = c.rule;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(cx - scale * 1.05 * p.reach, cy);
  ctx.lineTo(cx + scale * 1.05 * p.reach, cy);
  ctx.stroke();
  let from = [0, 0];
  p.tips.forEach((tip, h) => {
    const [x0, y0] = [cx + from[0] * scale, cy - from[1] * scale];
    const [x1, y1] = [cx + tip[0] * scale, cy - tip[1] * scale];
    if (h > 0) {
      ctx.strokeStyle = c.quiet;
      ctx.lineWidth = 0.8;
      ctx.beginPath();
      ctx.arc(x0, y0, Math.hypot(x1 - x0, y1 - y0), 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.strokeStyle = colour;
    ctx.lineWidth = h === 1 ? 3 : 1.8;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    from = tip;
  });
  // The value: the last tip's real part, dropped onto the axis.
  const [tx, ty] = [cx + from[0] * scale, cy - from[1] * scale];
  ctx.setLineDash([3, 3]);
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(tx, ty);
  ctx.lineTo(tx, cy);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = colour;
  ctx.beginPath();
  ctx.arc(tx, cy, 4, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = c.ink;
  ctx.textAlign = 'center';
  ctx.fillText(label, cx, 14);
}

/**
 * Draws `pair` (Session.studioPhasors) on `canvas`: the selected signal left, the opposite
 * leg right, on one scale. Returns the sentence for the caption.
 */
export function drawPhasors(canvas, pair, unit, c) {
  const { ctx, w, h } = begin(canvas, c);
  const half = pair.opposite ? w / 2 : w;
  const scale = Math.max(1e-9, Math.min(half / 2 - 12, h / 2 - 24) / Math.max(pair.reach, 1e-12));
  const cy = h / 2 + 8;
  wheel(ctx, pair.this, { cx: half / 2, cy, scale, colour: c.signal, label: pair.this.name }, c);
  if (!pair.opposite) return `${pair.this.name}: its harmonics as arms turning h times a stride; the tip's height over the axis is the partial sum (${unit}).`;
  const twin = pair.twin ? ' (not tracked: the half-stride twin the walk plays)' : '';
  wheel(ctx, pair.opposite, { cx: half + half / 2, cy, scale, colour: c.model, label: pair.opposite.name + (pair.twin ? ' (twin)' : '') }, c);
  return (
    `Arm h turns h times a stride; the dot on the axis is the partial sum (${unit}). The opposite leg${twin} ` +
    `turns the same wheels ${fmt(pair.lagStride, 2)} of a stride later: its first arm lags by ${fmt(360 * pair.lagStride, 3)}°.`
  );
}
