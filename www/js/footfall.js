// The footfall (Hildebrand) diagram of an analysis: one row of stance bars per leg over the
// clip, drawn on a canvas from the result's events, with the duty factors, the limb phases
// against the thesis's assumed half cycle, and the gait named by Hildebrand's two numbers.
// Its elements are the `#footfall` section's (index.html); it reads a result and never
// writes the controller's state.

import { fit } from './canvas.js';
import { $ } from './dom.js';
import { legLabel } from './state.js';

/** Hildebrand's row order: the left hind, the left fore, the right fore, the right hind. */
const ROWS = ['rear-left', 'front-left', 'front-right', 'rear-right'];

const fmt = (v, digits = 2) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(digits));

/** The section's elements, looked up once (a missing one is an error at start). */
function elements() {
  return {
    section: $('footfall'),
    canvas: $('footfall-chart'),
    caption: $('footfall-caption'),
    numbers: $('footfall-numbers'),
  };
}

/** A phase in words: "0.54 of the cycle (thesis 0.50)". */
function phaseText(p, thesis = null) {
  if (!p) return 'not measured (too few cycles)';
  const t = thesis == null ? '' : `, the thesis assumes ${thesis.toFixed(2)}`;
  return `${fmt(p.fraction)} of the cycle over ${p.cycles} cycle${p.cycles === 1 ? '' : 's'}${t}`;
}

/** The lines under the diagram: `[term, description]`. */
export function footfallLines(result) {
  const legs = ROWS.map((leg) => result.legs.find((l) => l.leg === leg)).filter(Boolean);
  const lines = [];
  const g = result.gait;
  lines.push([
    'Gait',
    g
      ? `${g.name}: hind duty factor ${fmt(g.hindDutyFactor)} (${g.hindDutyFactor > 0.5 ? 'over' : 'under'} one half: a ${g.hindDutyFactor > 0.5 ? 'walk' : 'run'}), fore footfall ${fmt(g.foreLagFraction)} of the cycle after the hind of its side (Hildebrand's two numbers)`
      : 'not named: the feet give too few cycles',
  ]);
  lines.push([
    'Duty factors',
    legs.map((l) => `${legLabel(l.leg).toLowerCase()} ${fmt(l.dutyFactor)}`).join(', ') || 'no tracked feet',
  ]);
  const p = result.limbPhases;
  lines.push(['Left and right', p ? `hind ${phaseText(p.hindPair, 0.5)}; fore ${phaseText(p.forePair, 0.5)}` : 'not measured']);
  lines.push(['Fore after hind', p ? `left ${phaseText(p.leftLateral)}; right ${phaseText(p.rightLateral)}` : 'not measured']);
  const secs = result.hasTimeColumn ? '' : ' at the frame rate set';
  lines.push([
    'Cycles',
    legs
      .map((l) => `${legLabel(l.leg).toLowerCase()} ${l.cycles.length}` + (l.cycleMeanFrames == null ? '' : ` (mean ${fmt(l.cycleMeanFrames, 1)} frames, ${fmt(l.cycleMeanS)} s${secs}${l.cycleCv == null ? '' : `, CV ${fmt(100 * l.cycleCv, 0)} %`})`))
      .join('; '),
  ]);
  const c = result.strideFromCycles;
  const source = { cycles: 'from the cycles', autocorrelation: 'from the autocorrelation', given: 'set by you' }[result.strideSource] || '';
  lines.push([
    'Stride',
    `${result.strideFrames} frames ${source}` +
      (c ? `; the cycles propose ${c.strideFrames} (mean ${fmt(c.meanCycleFrames, 1)}, confidence ${fmt(c.confidence)})` : '; the cycles propose none') +
      (result.proposedStrideFrames != null ? `, the autocorrelation ${result.proposedStrideFrames}` : ''),
  ]);
  const mean = result.model && result.model.strideModel === 'mean';
  lines.push([
    'Model',
    mean
      ? `the mean of ${result.meanCycles.length} cycles (shaded), each stretched to the stride`
      : 'one stride of the clip, as in the thesis',
  ]);
  return lines;
}

/** Draws the stance bars of `result` on `canvas` (its CSS size times devicePixelRatio). */
function draw(canvas, result) {
  fit(canvas);
  const ctx = canvas.getContext('2d');
  const dpr = canvas.width / Math.max(1, canvas.clientWidth);
  const W = canvas.clientWidth;
  const H = canvas.clientHeight;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, W, H);
  const style = getComputedStyle(canvas);
  const ink = style.color || '#222';
  const left = 150;
  const right = 12;
  const top = 8;
  const axis = 30;
  const rowH = (H - top - axis) / ROWS.length;
  const first = result.firstRow;
  const last = result.firstRow + result.frames;
  const x = (f) => left + ((f - first) / Math.max(1, last - first)) * (W - left - right);
  ctx.font = '12px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  // The cycles the mean stride averaged, shaded behind the bars.
  ctx.fillStyle = 'rgba(120, 120, 200, 0.12)';
  for (const c of result.meanCycles || []) ctx.fillRect(x(c.start), top, x(c.end) - x(c.start), rowH * ROWS.length);
  ROWS.forEach((leg, i) => {
    const y = top + i * rowH;
    const l = result.legs.find((r) => r.leg === leg);
    ctx.fillStyle = ink;
    ctx.fillText(`${legLabel(leg)}${l && l.dutyFactor != null ? ` ${fmt(l.dutyFactor)}` : ''}`, 4, y + rowH / 2);
    ctx.strokeStyle = 'rgba(128, 128, 128, 0.5)';
    ctx.beginPath();
    ctx.moveTo(left, y + rowH / 2);
    ctx.lineTo(W - right, y + rowH / 2);
    ctx.stroke();
    ctx.fillStyle = leg.startsWith('rear') ? '#2f6db5' : '#c2571a';
    for (const s of l ? l.stances : []) ctx.fillRect(x(s.start), y + rowH * 0.2, Math.max(1, x(s.end) - x(s.start)), rowH * 0.6);
  });
  // The frame axis: file frames, as firstRow counts them.
  ctx.fillStyle = ink;
  ctx.strokeStyle = ink;
  const yAxis = top + rowH * ROWS.length + 4;
  ctx.beginPath();
  ctx.moveTo(left, yAxis);
  ctx.lineTo(W - right, yAxis);
  ctx.stroke();
  const step = Math.max(1, Math.pow(10, Math.floor(Math.log10(Math.max(1, last - first) / 2))));
  ctx.textAlign = 'center';
  for (let f = Math.ceil(first / step) * step; f <= last; f += step) {
    ctx.fillRect(x(f), yAxis, 1, 4);
    ctx.fillText(String(f), x(f), yAxis + 14);
  }
  ctx.textAlign = 'left';
  ctx.fillText('frame', 4, yAxis + 14);
}

/**
 * The footfall view: `show(result)` draws the diagram and its numbers for a file's analysis
 * (hidden for a model alone, which has no events); `redraw()` after a resize.
 */
export function footfallView() {
  const el = elements();
  let shown = null;
  const observer = new ResizeObserver(() => shown && draw(el.canvas, shown));
  observer.observe(el.canvas);
  return {
    show(result) {
      const legs = (result && result.legs) || [];
      const has = legs.some((l) => l.stances && l.stances.length > 0);
      el.section.hidden = !has;
      shown = has ? result : null;
      if (!has) return;
      const g = result.gait;
      el.canvas.setAttribute(
        'aria-label',
        `Hildebrand footfall diagram: stance bars per leg over frames ${result.firstRow} to ${result.firstRow + result.frames}` +
          (g ? `; ${g.name}, hind duty factor ${fmt(g.hindDutyFactor)}, fore lag ${fmt(g.foreLagFraction)}` : ''),
      );
      el.caption.textContent =
        'Each row is one foot: a bar while it is on the ground (stance), a gap while it swings, so reading down a column shows which feet carry the animal at that frame.';
      el.numbers.replaceChildren(
        ...footfallLines(result).map(([term, text]) => {
          const div = document.createElement('div');
          const dt = document.createElement('dt');
          const dd = document.createElement('dd');
          dt.textContent = term;
          dd.textContent = text;
          div.append(dt, dd);
          return div;
        }),
      );
      draw(el.canvas, result);
    },
  };
}
