// The compare panel's charts (compare.js): every compared animal's signal over one normalised
// stride and its stride harmonics' amplitudes, each animal in its own colour, on 2-D canvases;
// the axes box and labels in the palette's `muted` and `ink` (`c`: palette.js's `colours`).

export const SAMPLES = 200;
/** Stride harmonics shown in the spectrum overlay. */
const HARMONICS = 15;

/** A signal's key across animals: leg, joint and kind (names may differ). */
export const keyOf = (s) => `${s.leg ?? ''}.${s.joint}.${s.kind}`;

/** One stride of every signal of `model`, from each signal's own stride start. */
export function strideCurves(api, model) {
  const strideS = model.strideFrames / model.fps;
  const curves = new Map();
  for (const own of model.signals) {
    const start = own.startFrame / model.fps;
    const t = Float64Array.from({ length: SAMPLES + 1 }, (_, i) => start + (i * strideS) / SAMPLES);
    const values = api.synthesize({ ...model, signals: [own] }, t)[0].values;
    curves.set(keyOf(own), { name: own.name, unit: own.unit, values });
  }
  return curves;
}

/** Draws the curves of `key` of every entry on the canvas, 0 to 100 % of the stride. */
export function drawStride(canvas, entries, key, c) {
  const ctx = canvas.getContext('2d');
  const [w, h, pad] = [canvas.width, canvas.height, 40];
  frame(ctx, w, h, pad, c);
  const shown = entries.filter((e) => e.curves.has(key));
  const all = shown.flatMap((e) => Array.from(e.curves.get(key).values));
  if (all.length === 0) return;
  let [lo, hi] = [Math.min(...all), Math.max(...all)];
  if (hi - lo < 1e-9) [lo, hi] = [lo - 1, hi + 1];
  const x = (i) => pad + ((w - 2 * pad) * i) / SAMPLES;
  const y = (v) => h - pad + ((v - lo) / (hi - lo)) * (2 * pad - h);
  for (const p of [0, 25, 50, 75, 100]) ctx.fillText(`${p} %`, x((p * SAMPLES) / 100) - 10, h - pad + 16);
  const unit = shown[0].curves.get(key).unit;
  ctx.fillText(`from ${lo.toFixed(1)} to ${hi.toFixed(1)} ${unit}`, pad, pad - 6);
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
