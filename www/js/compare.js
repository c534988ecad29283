// Compare and blend (docs/blend.md): the model on screen and the files added here, each
// signal over one normalised stride in its own colour with a legend naming the animals, and
// a slider that blends the first two; "Walk the blend" opens the blend as a model alone
// (it walks, shares and exports like any model). Owns the #compare panel.

import { $ } from './dom.js';
import { analysisOptions } from './state.js';

const COLOURS = ['#1f5fa8', '#c0392b', '#2e8b57', '#8e44ad', '#d68910', '#17a2b8'];
const SAMPLES = 200;

/** A file name as the animal it names: the DLC_Horse clips' second field, else the stem. */
export function animalName(fileName) {
  const stem = fileName.replace(/\.[^.]*$/, '');
  const parts = stem.split('_');
  return parts.length >= 3 && /^\d{8}$/.test(parts[0]) ? parts[1] : stem;
}

/** A signal's key across animals: leg, joint and kind (names may differ). */
const keyOf = (s) => `${s.leg ?? ''}.${s.joint}.${s.kind}`;

/** One stride of every signal of `model`, from each signal's own stride start. */
function strideCurves(api, model) {
  const strideS = model.strideFrames / model.fps;
  const curves = new Map();
  const synth = api.synthesize(model, Float64Array.from({ length: SAMPLES + 1 }, (_, i) => (i * strideS) / SAMPLES));
  for (const s of synth) {
    const own = model.signals.find((m) => m.name === s.name);
    if (!own) continue; // a twin
    const start = own.startFrame / model.fps;
    const t = Float64Array.from({ length: SAMPLES + 1 }, (_, i) => start + (i * strideS) / SAMPLES);
    const values = api.synthesize({ ...model, signals: [own] }, t)[0].values;
    curves.set(keyOf(own), { name: own.name, unit: own.unit, values });
  }
  return curves;
}

/** Draws the curves of `key` of every entry on the canvas, 0 to 100 % of the stride. */
function draw(canvas, entries, key) {
  const ctx = canvas.getContext('2d');
  const [w, h, pad] = [canvas.width, canvas.height, 40];
  ctx.clearRect(0, 0, w, h);
  const shown = entries.filter((e) => e.curves.has(key));
  const all = shown.flatMap((e) => Array.from(e.curves.get(key).values));
  if (all.length === 0) return;
  let [lo, hi] = [Math.min(...all), Math.max(...all)];
  if (hi - lo < 1e-9) [lo, hi] = [lo - 1, hi + 1];
  const x = (i) => pad + ((w - 2 * pad) * i) / SAMPLES;
  const y = (v) => h - pad + ((v - lo) / (hi - lo)) * (2 * pad - h);
  ctx.strokeStyle = '#888';
  ctx.strokeRect(pad, pad, w - 2 * pad, h - 2 * pad);
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  for (const p of [0, 25, 50, 75, 100]) ctx.fillText(`${p} %`, x((p * SAMPLES) / 100) - 10, h - pad + 16);
  const unit = shown[0].curves.get(key).unit;
  ctx.fillText(`${hi.toFixed(1)} ${unit}`, 2, pad - 6);
  ctx.fillText(`${lo.toFixed(1)} ${unit}`, 2, h - pad + 28);
  ctx.fillText('stride', w - pad - 34, h - 4);
  for (const e of shown) {
    const values = e.curves.get(key).values;
    ctx.strokeStyle = e.colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    values.forEach((v, i) => (i === 0 ? ctx.moveTo(x(i), y(v)) : ctx.lineTo(x(i), y(v))));
    ctx.stroke();
  }
}

/**
 * The panel over `api` (wasm.js). `onScreen()` gives `{ name, model }` of what the page shows
 * (or null), compared with the first files added; `settings()` the page's settings (the added CSVs are read with them);
 * `openModel(name, model)` shows a model alone; `fail(err)` shows an error.
 */
export function comparer(api, { onScreen, settings, openModel, fail }) {
  const el = {
    input: $('compare-input'),
    signal: $('compare-signal'),
    chart: $('compare-chart'),
    legend: $('compare-legend'),
    weight: $('blend-weight'),
    names: $('blend-names'),
    walk: $('blend-walk'),
    status: $('compare-status'),
  };
  const added = [];
  let entries = [];

  function refresh() {
    entries = added.map((m, i) => ({ ...m, colour: COLOURS[i % COLOURS.length], curves: strideCurves(api, m.model) }));
    const keys = entries.length ? [...entries[0].curves.keys()].filter((k) => k.endsWith('.angle')) : [];
    const chosen = el.signal.value;
    el.signal.replaceChildren(
      ...keys.map((k) => {
        const o = document.createElement('option');
        o.value = k;
        o.textContent = entries[0].curves.get(k).name;
        return o;
      }),
    );
    if (keys.includes(chosen)) el.signal.value = chosen;
    el.legend.replaceChildren(
      ...entries.map((e) => {
        const li = document.createElement('li');
        li.textContent = e.name;
        li.style.setProperty('--swatch', e.colour);
        return li;
      }),
    );
    if (el.signal.value) draw(el.chart, entries, el.signal.value);
    const two = entries.length >= 2;
    el.weight.disabled = !two;
    el.walk.disabled = !two;
    el.names.textContent = two ? `${entries[0].name} ← → ${entries[1].name}` : 'add a file';
  }

  el.input.addEventListener('change', async () => {
    // The first files are compared with what the page shows then (a blend walked later does
    // not take its place).
    const own = added.length === 0 ? onScreen() : null;
    if (own) added.push(own);
    for (const file of el.input.files) {
      try {
        const text = await file.text();
        const model = file.name.endsWith('.json') ? api.importJson(text) : api.modelOf(text, analysisOptions(settings()));
        added.push({ name: animalName(file.name), model });
      } catch (err) {
        fail(err);
      }
    }
    el.input.value = '';
    refresh();
  });
  el.signal.addEventListener('change', () => draw(el.chart, entries, el.signal.value));
  el.walk.addEventListener('click', () => {
    const w = Number(el.weight.value) / 100;
    try {
      const blend = api.blendModels([entries[0].model, entries[1].model], [1 - w, w]);
      const name = `a blend of ${entries[0].name} (${Math.round(100 * (1 - w))} %) and ${entries[1].name} (${Math.round(100 * w)} %)`;
      el.status.textContent = `Walking ${name}.`;
      openModel(name, blend);
    } catch (err) {
      fail(err);
    }
  });
  return { refresh, entries: () => entries.map((e) => e.name) };
}
