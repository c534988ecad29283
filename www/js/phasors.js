// The phasors as epicycles (3Blue1Brown's picture of a Fourier series): the selected signal's
// kept harmonics as arms chained tip to tail, each turning h times a stride, and beside them
// the partial sum they trace over the stride, the time axis the series chart's (frame of the
// stride). The arms are drawn turned a quarter so that the value, the chain's real part, is
// the height: a dashed line carries the last tip across to the trace, where the walk's moment
// is marked; the opposite leg's trace (the same joint, its own harmonics) runs beside it, half
// a stride behind. A scale in the signal's unit stands at the trace's axis. The arms' tips at
// the walk's moment are the session's (`Session.studioPhasors`); the traces turn those arms on
// in time, here. The colours are the palette's (`c`: palette.js's `colours`): the signal's
// arms and trace `signal`, the opposite leg's `model`, the moment `accent`.

import { fmt } from './state.js';
import { begin, ticks } from './studio-draw.js';

/** Points of a trace over one stride. */
const POINTS = 160;

/** The arms `[re, im]` of `tips` (cumulative tips, harmonic 0 first: the mean, on the axis). */
function armsOf(tips) {
  return tips.map((tip, h) => (h === 0 ? tip : [tip[0] - tips[h - 1][0], tip[1] - tips[h - 1][1]]));
}

/**
 * The chain's end over one stride from now: `[re, im]` at each of POINTS + 1 frames `x` of
 * `0 ..= L`, the arms turned by `h · 2π (x - u) / L` (`u`: the frame of the stride now).
 */
export function traceOf(arms, u, L) {
  const out = [];
  for (let j = 0; j <= POINTS; j++) {
    const x = (j * L) / POINTS;
    const theta = (2 * Math.PI * (x - u)) / L;
    let re = 0;
    let im = 0;
    arms.forEach(([a, b], h) => {
      const cs = Math.cos(h * theta);
      const sn = Math.sin(h * theta);
      re += a * cs - b * sn;
      im += a * sn + b * cs;
    });
    out.push([x, re, im]);
  }
  return out;
}

/**
 * Draws `pair` (Session.studioPhasors at the walk's moment) on `canvas`: `u` is that moment's
 * frame of the stride (0 to `L`, the stride's frames). Returns `{ caption, uAt(cssX) }`:
 * the sentence for the caption and the frame of the stride under a CSS x of the trace (null
 * beside it), for scrubbing.
 */
export function drawPhasors(canvas, pair, unit, c, { u, L }) {
  const { ctx, w, h } = begin(canvas, c);
  const arms = armsOf(pair.this.tips);
  const other = pair.opposite ? armsOf(pair.opposite.tips) : null;
  // One scale for both: the longest chain (the arms' lengths add up to the most any tip reaches).
  const reach = Math.max(
    1e-12,
    ...[arms, other].filter(Boolean).map((a) => a.reduce((sum, [x, y]) => sum + Math.hypot(x, y), 0)),
  );
  const top = 22;
  const bottom = 22;
  const wheelW = Math.max(60, Math.min(w * 0.4, h - top - bottom + 20));
  const scale = Math.min(wheelW / 2 - 6, (h - top - bottom) / 2) / reach;
  const cx = wheelW / 2;
  const cy = top + (h - top - bottom) / 2;
  // The value v at height cy - v scale; the arm [re, im] turned a quarter: (−im, re).
  const P = ([re, im]) => [cx - im * scale, cy - re * scale];
  const Y = (v) => cy - v * scale;
  const gx0 = wheelW + 34;
  const gx1 = w - 10;
  const X = (x) => gx0 + (x / L) * (gx1 - gx0);

  // The trace axis: zero, the scale's ticks in the unit, the stride's frames.
  const span = reach;
  ctx.lineWidth = 1;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const v of ticks(-span, span, 4)) {
    ctx.strokeStyle = v === 0 ? c.inkSoft : c.rule;
    ctx.beginPath();
    ctx.moveTo(gx0, Y(v));
    ctx.lineTo(gx1, Y(v));
    ctx.stroke();
    ctx.fillStyle = c.inkSoft;
    ctx.fillText(fmt(v), gx0 - 4, Y(v));
  }
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillStyle = c.inkSoft;
  ctx.fillText(unit, gx0 - 30, 4);
  ctx.textAlign = 'center';
  for (const v of ticks(0, L, 6)) ctx.fillText(fmt(v), X(v), h - bottom + 4);
  ctx.textAlign = 'right';
  ctx.fillText('frame of the stride', gx1, 4);

  // The scale bar under the wheel: one tick of the trace's axis, labelled.
  const step = ticks(0, span, 2)[1] || span;
  const barPx = step * scale;
  ctx.strokeStyle = c.ink;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(6, h - 8);
  ctx.lineTo(6 + barPx, h - 8);
  ctx.moveTo(6, h - 12);
  ctx.lineTo(6, h - 4);
  ctx.moveTo(6 + barPx, h - 12);
  ctx.lineTo(6 + barPx, h - 4);
  ctx.stroke();
  ctx.fillStyle = c.ink;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText(`${fmt(step)} ${unit}`, 10 + barPx, h - 2);

  // The traces: the opposite leg's first (under), then the signal's; the closed path the chain's
  // end draws around the wheel, faint.
  const mine = traceOf(arms, u, L);
  const theirs = other && traceOf(other, u, L);
  const path = (points, colour, width, dash) => {
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.setLineDash(dash || []);
    ctx.beginPath();
    points.forEach(([x, re], i) => (i ? ctx.lineTo(X(x), Y(re)) : ctx.moveTo(X(x), Y(re))));
    ctx.stroke();
    ctx.setLineDash([]);
  };
  if (theirs) path(theirs, c.model, 1.5, [5, 3]);
  path(mine, c.signal, 2.2);
  ctx.strokeStyle = c.quiet;
  ctx.lineWidth = 1;
  ctx.beginPath();
  mine.forEach(([, re, im], i) => {
    const [x, y] = P([re, im]);
    if (i) ctx.lineTo(x, y);
    else ctx.moveTo(x, y);
  });
  ctx.stroke();

  // The arms, tip to tail, each on its circle.
  let from = [0, 0];
  arms.forEach((arm, k) => {
    const to = [from[0] + arm[0], from[1] + arm[1]];
    const [x0, y0] = P(from);
    const [x1, y1] = P(to);
    if (k > 0) {
      ctx.strokeStyle = c.quiet;
      ctx.lineWidth = 0.8;
      ctx.beginPath();
      ctx.arc(x0, y0, Math.hypot(x1 - x0, y1 - y0), 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.strokeStyle = c.signal;
    ctx.lineWidth = k === 1 ? 3 : 1.8;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    from = to;
  });

  // The moment: the chain's end carried across to the trace, the cursor at u.
  const [tx, ty] = P(from);
  const value = from[0];
  ctx.setLineDash([3, 3]);
  ctx.strokeStyle = c.signal;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(tx, ty);
  ctx.lineTo(X(u), Y(value));
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = c.accent;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(X(u), top - 6);
  ctx.lineTo(X(u), h - bottom);
  ctx.stroke();
  for (const [v, colour] of [[value, c.signal], ...(pair.opposite ? [[pair.opposite.tips.at(-1)[0], c.model]] : [])]) {
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(X(u), Y(v), 4, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.fillStyle = c.signal;
  ctx.beginPath();
  ctx.arc(tx, ty, 3.5, 0, 2 * Math.PI);
  ctx.fill();

  const n = arms.length - 1;
  const held = n === 0 ? 'the mean alone (no arm turns yet)' : n === 1 ? 'the mean and one arm' : `the mean and ${n} arms`;
  const lead =
    `${pair.this.name}: ${held}, arm h turning h times a stride, tip to tail; carried across, the chain's end ` +
    `draws the partial sum over the stride (${unit}). The red line is the walk's moment: drag it.`;
  const twin = pair.twin ? ' (not tracked: the half-stride twin the walk plays)' : '';
  const caption = !pair.opposite
    ? lead
    : `${lead} Dashed orange, the opposite leg${twin}: it turns the same wheels ${fmt(pair.lagStride, 2)} of a stride ` +
      `later: its first arm lags by ${fmt(360 * pair.lagStride, 3)}°.`;
  return {
    caption,
    uAt: (cssX) => (cssX < gx0 - 10 || cssX > gx1 + 10 ? null : Math.min(L, Math.max(0, ((cssX - gx0) / (gx1 - gx0)) * L))),
  };
}
