// The compare panel's curves (compare.js), every animal from the same event: the reference
// foot's strike (the left hind's, else the right hind's, else the first leg with cycles). A
// clip's signal is cut at that foot's strikes (its `legs[].cycles`, file frames), each cycle
// resampled to 0–100 % of the stride (linearly between frames), and given as the mean over
// its cycles with the sample SD across them. A model without its clip (a model JSON, a large
// file shown from its model) has no per-frame signal: its series is played over one stride
// from the reference strike its events name (no band), else from its own stride start.

/** Samples over one stride (0 to 100 % is SAMPLES + 1 values). */
export const SAMPLES = 200;

/** A signal's key across animals: leg, joint and kind (names may differ). */
export const keyOf = (s) => `${s.leg ?? ''}.${s.joint}.${s.kind}`;

/** The page's words for a leg. */
const LEG_WORDS = {
  'rear-left': 'left hind',
  'rear-right': 'right hind',
  'front-left': 'left fore',
  'front-right': 'right fore',
};
export const legWords = (leg) => LEG_WORDS[leg] ?? leg;

/** The reference leg among `legs` (`{ leg, cycles }`, cycles non-empty), or null. */
export function referenceLeg(legs) {
  const withCycles = (legs ?? []).filter((l) => l.cycles && l.cycles.length > 0);
  return (
    withCycles.find((l) => l.leg === 'rear-left') ??
    withCycles.find((l) => l.leg === 'rear-right') ??
    withCycles[0] ??
    null
  );
}

/** `values` (per kept frame) over kept frames `[s, e]`, resampled to SAMPLES + 1 values. */
function resample(values, s, e) {
  const out = new Float64Array(SAMPLES + 1);
  for (let i = 0; i <= SAMPLES; i++) {
    const pos = s + ((e - s) * i) / SAMPLES;
    const j = Math.min(Math.floor(pos), e - 1);
    const f = pos - j;
    out[i] = values[j] * (1 - f) + values[j + 1] * f;
  }
  return out;
}

/** The mean and sample SD (null below two) over `rows` (equal-length arrays). */
function meanSd(rows) {
  const n = rows.length;
  const mean = new Float64Array(SAMPLES + 1);
  for (const r of rows) r.forEach((v, i) => (mean[i] += v / n));
  if (n < 2) return { mean, sd: null };
  const sd = new Float64Array(SAMPLES + 1);
  for (const r of rows) r.forEach((v, i) => (sd[i] += (v - mean[i]) ** 2 / (n - 1)));
  return { mean, sd: sd.map(Math.sqrt) };
}

/**
 * One stride of every signal of an analysis `result` (`analyze`'s, with `legs`, `firstRow`
 * and each signal's `raw`), from the reference foot's strikes: `{ reference, source, cycles,
 * strikes, curves }`, `curves` a Map of keyOf to `{ name, unit, values, sd }` (`sd` null below
 * two cycles), `strikes` the file frames of the cycles' strikes used, `source` `'clip'`. Null
 * when the clip has no reference foot, no whole cycle inside its kept frames or no raw signal.
 */
export function clipCurves(result) {
  const ref = referenceLeg(result?.legs);
  const signals = result?.signals ?? [];
  const frames = signals.length ? signals[0].raw?.length ?? 0 : 0;
  if (!ref || frames === 0) return null;
  const first = result.firstRow ?? 0;
  // A whole cycle: its strike and the next strike both kept frames (the 100 % is the next strike).
  const cycles = ref.cycles
    .map((c) => [c.start - first, c.end - first])
    .filter(([s, e]) => s >= 0 && e > s && e <= frames - 1);
  if (cycles.length === 0) return null;
  const curves = new Map();
  for (const sig of signals) {
    if (!sig.raw || sig.raw.length !== frames) continue;
    const { mean, sd } = meanSd(cycles.map(([s, e]) => resample(sig.raw, s, e)));
    curves.set(keyOf(sig), { name: sig.name, unit: sig.unit, values: mean, sd });
  }
  return { reference: ref.leg, source: 'clip', cycles: cycles.length, strikes: cycles.map(([s]) => s + first), curves };
}

/**
 * One stride of every signal of `model` played by `api.synthesize`, from the reference
 * strike of its `events` (`source` `'model'`) or else each signal's own stride start
 * (`source` `'own'`, `reference` null); `cycles` 0, no SD.
 */
export function modelCurves(api, model) {
  const ref = referenceLeg(
    (model.events?.legs ?? []).map((l) => ({ leg: l.leg, cycles: (l.cycles ?? []).map(([start, end]) => ({ start, end })) })),
  );
  const strideS = model.strideFrames / model.fps;
  const curves = new Map();
  for (const own of model.signals) {
    const start = (ref ? ref.cycles[0].start : own.startFrame) / model.fps;
    const t = Float64Array.from({ length: SAMPLES + 1 }, (_, i) => start + (i * strideS) / SAMPLES);
    const values = api.synthesize({ ...model, signals: [own] }, t)[0].values;
    curves.set(keyOf(own), { name: own.name, unit: own.unit, values, sd: null });
  }
  return { reference: ref ? ref.leg : null, source: ref ? 'model' : 'own', cycles: 0, strikes: ref ? [ref.cycles[0].start] : [], curves };
}

/** An animal's curves: from its clip when `result` carries one, else from its model. */
export function alignedCurves(api, { result, model }) {
  return clipCurves(result) ?? modelCurves(api, model);
}

/** What the legend says of an animal's curves ("JONES, 2 cycles from the left hind's strike"). */
export function alignmentWords(name, a) {
  if (a.source === 'clip') {
    const n = `${a.cycles} cycle${a.cycles === 1 ? '' : 's'}`;
    return `${name}, ${n} from the ${legWords(a.reference)}'s strike${a.cycles < 2 ? ' (no SD band)' : ''}`;
  }
  if (a.source === 'model') return `${name}, its model from the ${legWords(a.reference)}'s strike (no clip: no cycles, no band)`;
  return `${name}, its model from its own stride start (no gait events)`;
}

/** Labelled ticks over `[lo, hi]`: a 1, 2 or 5 step giving 4 to 10 ticks, `{ values, digits }`. */
export function ticks(lo, hi) {
  const span = hi - lo;
  const raw = span / 5;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => span / s <= 7) ?? 10 * p;
  const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  const values = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * span; v += step) values.push(Number(v.toFixed(digits)));
  return { values, digits };
}
