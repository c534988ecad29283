// Compare and blend (docs/blend.md): the model on screen and the files added here, each
// animal in its own colour with a legend naming it: the chosen signal over one stride from the
// same event, the reference foot's strike (compare-align.js: the mean over the animal's cycles
// with a band of ± 1 SD, the legend saying how many cycles and which foot), its stride
// harmonics, and every animal's walk side by side; a slider blends the
// first two (its stride optionally retimed), and "Walk the blend" opens the blend as a model alone on the first animal's
// rig (it walks, shares and exports like any model). Owns the #compare panel.

import { $ } from './dom.js';
import { alignedCurves, alignmentWords } from './compare-align.js';
import { drawSpectrum, drawStride } from './compare-draw.js';
import { colours } from './palette.js';
import { analysisOptions } from './state.js';
import { hooks } from './testhooks.js';

/** What the panel says before a file is added, in place of its (hidden) charts. */
const EMPTY =
  "Add a clip or a model JSON: each animal's chosen signal then appears here over one stride from " +
  "the same event, its reference foot's strike (the left hind's, else the right hind's), as the " +
  'mean over its cycles with a light band of ± 1 SD, beside its stride harmonics and its walk.';

/**
 * Before anything is compared the charts are not laid out (no blank canvas): a sentence says
 * what will appear. Run when this module is evaluated, before the wasm starts.
 */
function emptyState() {
  const chart = document.getElementById('compare-chart');
  if (!chart || document.getElementById('compare-empty')) return;
  const p = document.createElement('p');
  p.className = 'hint';
  p.id = 'compare-empty';
  p.textContent = EMPTY;
  chart.before(p);
  chart.hidden = true;
  document.getElementById('compare-spectrum').hidden = true;
}
emptyState();

/**
 * Each animal's colour, in the order added: the compare panel's own categorical sequence (the
 * palette, palette.js, has one colour per quantity, not per animal).
 */
const COLOURS = ['#1f5fa8', '#c0392b', '#2e8b57', '#8e44ad', '#d68910', '#17a2b8'];

/** A file name as the animal it names: the DLC_Horse clips' second field, else the stem. */
export function animalName(fileName) {
  const stem = fileName.replace(/\.[^.]*$/, '');
  const parts = stem.split('_');
  return parts.length >= 3 && /^\d{8}$/.test(parts[0]) ? parts[1] : stem;
}

/**
 * The panel over `api` (wasm.js; its charts' axes in the colours of `api.palette`). `onScreen()` gives `{ name, model, walker, result }` of what the
 * page shows (or null; `result` the analysis, when the page has its clip), compared with the first files added; `settings()` the page's settings
 * (the added CSVs are read with them); `openModel(name, model, rig)` shows a model alone;
 * `readModel(name, file)` opens a model JSON in the worker, cut to what the page shows;
 * `fail(err)` shows an error.
 */
export function comparer(api, { onScreen, settings, openModel, readModel, fail }) {
  const el = {
    input: $('compare-input'),
    signal: $('compare-signal'),
    chart: $('compare-chart'),
    spectrum: $('compare-spectrum'),
    legend: $('compare-legend'),
    walks: $('compare-walks'),
    weight: $('blend-weight'),
    strideScale: $('blend-stride-scale'),
    names: $('blend-names'),
    walk: $('blend-walk'),
    status: $('compare-status'),
    empty: $('compare-empty'),
  };
  /** `{ name, model, walker, colour, aligned, canvas }` per animal, in the order added. */
  const entries = [];
  const c = colours(api.palette);
  let animating = false;

  const option = (key, name) => {
    const o = document.createElement('option');
    o.value = key;
    o.textContent = name;
    return o;
  };

  function drawCharts() {
    const key = el.signal.value;
    const drawn = drawStride(el.chart, entries, key, c);
    drawSpectrum(el.spectrum, entries, key, c);
    if (!drawn) return;
    const name = entries[0].aligned.curves.get(key)?.name ?? key;
    el.chart.setAttribute(
      'aria-label',
      `Compared strides: ${name} (${drawn.unit}, ticks ${drawn.yTicks.join(', ')}) over 0 to 100 % of the stride ` +
        `from each animal's reference foot strike; ${entries.map((e) => e.words).join('; ')}`,
    );
    // The test hook: the curves drawn, each from its reference strike (tests/e2e/compare.spec.mjs).
    hooks.set(
      'aligned',
      JSON.stringify({
        signal: key,
        ...drawn,
        animals: entries
          .filter((e) => e.aligned.curves.has(key))
          .map((e) => {
            const { values, sd } = e.aligned.curves.get(key);
            const { reference, source, cycles, strikes } = e.aligned;
            return { name: e.name, reference, source, cycles, strikes, mean: Array.from(values), sd: sd && Array.from(sd) };
          }),
      }),
      el.chart,
    );
  }

  /** Every walk side by side, in place, at the same time. */
  function animate(now) {
    for (const e of entries) {
      try {
        e.walker.drawSide(e.canvas, now / 1000, false, false, false);
      } catch (err) {
        fail(err);
        return;
      }
    }
    requestAnimationFrame(animate);
  }

  function add(entry) {
    const colour = COLOURS[entries.length % COLOURS.length];
    const canvas = document.createElement('canvas');
    [canvas.width, canvas.height] = [240, 170];
    const caption = document.createElement('figcaption');
    caption.textContent = entry.name;
    caption.style.setProperty('--swatch', colour);
    const figure = document.createElement('figure');
    figure.append(canvas, caption);
    el.walks.append(figure);
    const aligned = alignedCurves(api, entry);
    entries.push({ ...entry, result: undefined, colour, canvas, aligned, words: alignmentWords(entry.name, aligned) });
  }

  function refresh() {
    const curves = entries.length ? entries[0].aligned.curves : new Map();
    const keys = [...curves.keys()].filter((k) => k.endsWith('.angle'));
    const chosen = el.signal.value;
    el.signal.replaceChildren(...keys.map((k) => option(k, curves.get(k).name)));
    if (keys.includes(chosen)) el.signal.value = chosen;
    el.legend.replaceChildren(
      ...entries.map((e) => {
        const li = document.createElement('li');
        li.textContent = e.words;
        li.style.setProperty('--swatch', e.colour);
        return li;
      }),
    );
    const any = entries.length > 0;
    el.chart.hidden = !any;
    el.spectrum.hidden = !any;
    if (el.empty) el.empty.hidden = any;
    if (el.signal.value) drawCharts();
    const two = entries.length >= 2;
    el.weight.disabled = !two;
    el.walk.disabled = !two;
    el.names.textContent = two ? `${entries[0].name} ← → ${entries[1].name}` : 'add a file';
    if (entries.length && !animating) {
      animating = true;
      requestAnimationFrame(animate);
    }
  }

  el.input.addEventListener('change', async () => {
    // The first files are compared with what the page shows then (a blend walked later does
    // not take its place).
    const own = entries.length === 0 ? onScreen() : null;
    if (own) add(own);
    for (const file of el.input.files) {
      try {
        const json = file.name.endsWith('.json');
        // A model file opens in the worker (as the page's own model files do: a hostile one
        // costs the worker, not the page), cut to what the page shows.
        const text = json ? null : await file.text();
        const result = json ? null : api.analysisOf(text, analysisOptions(settings()));
        const model = json ? await readModel(file.name, file) : result.model;
        const walker = json ? api.walkerOf({ model }) : api.walkerOf({ text, options: analysisOptions(settings()) });
        add({ name: animalName(file.name), model, walker, result });
      } catch (err) {
        fail(err);
      }
    }
    el.input.value = '';
    refresh();
  });
  el.signal.addEventListener('change', drawCharts);
  el.walk.addEventListener('click', () => {
    const w = Number(el.weight.value) / 100;
    try {
      // Another stride frequency: the blend's stride lasts that many times as long.
      const scale = Number(el.strideScale.value);
      const blend = api.retimeModel(api.blendModels([entries[0].model, entries[1].model], [1 - w, w]), scale);
      const timed = scale === 1 ? '' : `, its stride ${scale} times as long`;
      const name = `a blend of ${entries[0].name} (${Math.round(100 * (1 - w))} %) and ${entries[1].name} (${Math.round(100 * w)} %)${timed}`;
      el.status.textContent = `Walking ${name} on ${entries[0].name}'s proportions.`;
      openModel(name, blend, entries[0].walker.rig());
    } catch (err) {
      fail(err);
    }
  });
  return { refresh };
}
