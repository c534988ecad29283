// The footfall (Hildebrand) diagram of an analysis: the crate's `footfall` chart (one row of
// stance bars per leg over the clip, the duty factors, the limb phases against the thesis's
// assumed half cycle, the gait named by Hildebrand's two numbers), drawn and read out through
// the same chart registry as the stage charts, and the numbers under it. Its elements are the
// `#footfall` section's (index.html); it reads a result and never writes the controller's
// state.

import { chartView } from './charts.js';
import { $ } from './dom.js';
import { OWN_VIEWS } from './registry.js';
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
      ? `the mean of ${result.meanCycles.length} cycles (shaded), each stretched to the stride piece by piece at every foot strike and foot off`
      : 'one stride of the clip, as in the thesis',
  ]);
  return lines;
}

/**
 * The footfall view drawing with the session `api` (its `draw` and `readout`, as for the
 * stage charts) the registry's footfall chart (`table`: registry.js's chartTable);
 * `onError(err)` shows a failure. `show(result)` draws the diagram and its numbers for a
 * file's analysis (hidden for a model alone, which has no events); a resize draws it again.
 */
export function footfallView(api, table, onError) {
  const el = elements();
  const { name, title } = table.byName.get(OWN_VIEWS.footfall);
  const named = `Hildebrand ${title.toLowerCase()}`;
  el.canvas.setAttribute('aria-label', named);
  const chart = chartView(el.canvas, name, {
    draw: (name, canvas, signal, k) => api.draw(name, canvas, signal, k),
    readout: (name, signal, x, k) => api.readout(name, signal, x, k),
    onError,
  });
  let shown = false;
  const observer = new ResizeObserver(() => {
    if (!shown) return;
    try {
      chart.redraw();
    } catch (err) {
      onError(err);
    }
  });
  observer.observe(el.canvas);
  return {
    show(result) {
      const legs = (result && result.legs) || [];
      const has = legs.some((l) => l.stances && l.stances.length > 0);
      el.section.hidden = !has;
      shown = has;
      if (!has) return;
      const g = result.gait;
      el.canvas.setAttribute(
        'aria-label',
        `${named}: stance bars per leg over frames ${result.firstRow} to ${result.firstRow + result.frames}` +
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
      // Every foot at once: the chart takes no signal, the registry's draw still asks one.
      chart.render(0);
    },
  };
}
