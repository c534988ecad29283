// Plain state and pure helpers: no DOM, no wasm, so `node --test` can check them.

/**
 * The four legs and the neck-and-head chain, in the rig's order, with the words the page uses
 * for them (the head has no twin and no foot: docs/animals.md).
 */
export const LEGS = ['front-left', 'front-right', 'rear-left', 'rear-right', 'head'];

const LEG_LABELS = {
  'front-left': 'Front left',
  'front-right': 'Front right',
  'rear-left': 'Rear left',
  'rear-right': 'Rear right',
  head: 'Head and neck',
};

/** "Front left" for "front-left"; signals files may have signals of no leg. */
export function legLabel(leg) {
  return LEG_LABELS[leg] || 'No leg';
}

/** The bundled demo: file name under samples/ and the frame rate it was filmed at. */
export const DEMO = {
  file: '20210201_JONES_WALK_12_1612185743461.csv',
  fps: 15,
};

/** The most components the K slider offers (the thesis's K); also K before any is chosen. */
export const MAX_COMPONENTS = 250;

/**
 * The most a model shown alone may hold on the main thread (links, model JSONs): K up to the
 * slider's most (bins past it are never drawn; the worker cuts them), and 256 signals (a
 * 256-signal, 250-bin model loads in about 0.1 s; a larger one is refused with a message).
 */
export const PAGE_LIMITS = { components: MAX_COMPONENTS, signals: 256 };

/** The user's settings before any file is read: the demo's frame rate, the core's defaults. */
export function initialSettings() {
  return {
    fps: DEMO.fps,
    likelihoodCutoff: 0.6,
    individual: null,
    repeats: 5,
    closeSeam: false,
    thesisExact: false,
    despikeDeg: 10,
    strideModel: 'one', // or 'mean': the cycles' mean stride
    chains: null, // null: the preset the core finds
    strideFrames: null, // null: the proposed stride
    startFrames: {}, // signal name -> the start frame the user picked
  };
}

/** Settings for a newly read file: the user's knobs stay, the file's own choices (and harmonic edits) reset. */
export function settingsForNewFile(settings, individual = null) {
  return { ...settings, individual, chains: null, strideFrames: null, startFrames: {}, edits: [] };
}

/** True when two settings snapshots differ in their harmonic edits alone (studio.js). */
export function onlyEditsDiffer(a, b) {
  const rest = (s) => JSON.stringify({ ...s, edits: null });
  return rest(a) === rest(b) && JSON.stringify(a.edits || []) !== JSON.stringify(b.edits || []);
}

/**
 * The options object for `analyze` / `Session.load` / `Session.update`. Only the start frames
 * of signals the file has are sent (the core rejects unknown names); `signalNames` is the list
 * of the current analysis's names, or null to send none.
 */
export function analysisOptions(settings, signalNames = null) {
  const o = {
    fps: settings.fps,
    likelihoodCutoff: settings.likelihoodCutoff,
    repeats: settings.repeats,
    closeSeam: settings.closeSeam,
    thesisExact: settings.thesisExact,
    despikeDeg: settings.despikeDeg,
    strideModel: settings.strideModel || 'one',
  };
  if (settings.individual != null) o.individual = settings.individual;
  if (settings.chains) o.chains = settings.chains;
  if (settings.strideFrames != null) o.strideFrames = settings.strideFrames;
  if (signalNames) {
    const known = new Set(signalNames);
    const starts = {};
    for (const [name, frame] of Object.entries(settings.startFrames)) {
      if (known.has(name)) starts[name] = frame;
    }
    if (Object.keys(starts).length > 0) o.startFrame = starts;
  }
  return o;
}

/** Signals grouped by leg, in rig order: `[{ leg, label, items: [{ index, signal }] }]`. */
export function groupByLeg(signals) {
  const groups = new Map();
  signals.forEach((signal, index) => {
    const leg = signal.leg || '';
    if (!groups.has(leg)) groups.set(leg, []);
    groups.get(leg).push({ index, signal });
  });
  const order = (leg) => (LEGS.includes(leg) ? LEGS.indexOf(leg) : LEGS.length);
  return [...groups.entries()]
    .sort((a, b) => order(a[0]) - order(b[0]))
    .map(([leg, items]) => ({ leg, label: legLabel(leg), items }));
}

/** What a signal is, in words: "LeftKnee angle (deg)", "Withers x offset (px)". */
export function signalLabel(signal) {
  const joint = signal.joint || signal.name;
  if (signal.kind === 'angle') return `${joint} angle (${signal.unit})`;
  if (signal.kind === 'x' || signal.kind === 'y') {
    return `${joint} ${signal.kind} offset from the centre of mass (${signal.unit})`;
  }
  return `${joint} (${signal.unit})`;
}

/** A short label for a small chart: "LeftKnee angle", "Withers x". */
export function shortLabel(signal) {
  const joint = signal.joint || signal.name;
  return signal.kind === 'angle' ? `${joint} angle` : `${joint} ${signal.kind || ''}`.trim();
}

/** The index of the signal named `name` in `signals`, else `fallback` (clamped). */
export function indexOfSignal(signals, name, fallback = 0) {
  const i = signals.findIndex((s) => s.name === name);
  if (i >= 0) return i;
  return Math.max(0, Math.min(fallback, signals.length - 1));
}

/** The number of components the analysis kept (the K slider's maximum). */
export function componentsOf(signal) {
  const n = signal && signal.amplitude ? signal.amplitude.length - 1 : MAX_COMPONENTS;
  return Math.max(1, Math.min(MAX_COMPONENTS, n));
}

/** An integer in lo..hi, or null when `value` is not a number. */
export function clampInt(value, lo, hi) {
  const v = Number(value);
  if (!Number.isFinite(v)) return null;
  return Math.min(hi, Math.max(lo, Math.round(v)));
}

/**
 * Canvas geometry. ChartInfo's `plot` is in the canvas's backing-store pixels; the mouse is
 * in CSS pixels. `ratio` is backing pixels per CSS pixel (canvas.width / its CSS width).
 */
export function cssToData(info, cssX, ratio) {
  const px = cssX * ratio;
  const { left, right } = info.plot;
  if (!(right > left) || px < left || px > right) return null;
  const [a, b] = info.xRange;
  return a + ((px - left) / (right - left)) * (b - a);
}

/** The CSS pixel column of data x on a chart (not clamped). */
export function dataToCss(info, x, ratio) {
  const { left, right } = info.plot;
  const [a, b] = info.xRange;
  return (left + ((x - a) / (b - a)) * (right - left)) / ratio;
}

/** Data x under a CSS pixel column, clamped to the axis (for drags that leave the plot). */
export function cssToDataClamped(info, cssX, ratio) {
  const { left, right } = info.plot;
  const px = Math.min(right, Math.max(left, cssX * ratio));
  const [a, b] = info.xRange;
  return a + ((px - left) / (right - left || 1)) * (b - a);
}

/** The smallest stride the page lets a drag make. */
export const MIN_STRIDE = 4;

/**
 * What a press on the raw chart grabs: 'edge' (the shaded stride's right edge: its length),
 * 'body' (inside the stride: its start), or 'outside'. `slackCss` is how near the edge counts.
 */
export function strideHit(info, ratio, cssX, stride, slackCss = 6) {
  const end = dataToCss(info, stride.start + stride.length, ratio);
  if (Math.abs(cssX - end) <= slackCss) return 'edge';
  const startCss = dataToCss(info, stride.start, ratio);
  if (cssX >= startCss && cssX <= end) return 'body';
  return 'outside';
}

/**
 * The stride after a drag of `deltaFrames` from `grabbed` (the stride when the drag began):
 * 'body' moves the start, 'edge' changes the length; both stay inside the clip's `frames`.
 * The stride needs L + 1 frames (the sample after the last is the seam's).
 */
export function dragStride(mode, grabbed, deltaFrames, frames) {
  const d = Math.round(deltaFrames);
  if (mode === 'edge') {
    const maxLength = Math.max(MIN_STRIDE, frames - 1 - grabbed.start);
    return { start: grabbed.start, length: Math.min(maxLength, Math.max(MIN_STRIDE, grabbed.length + d)) };
  }
  const maxStart = Math.max(0, frames - 1 - grabbed.length);
  return { start: Math.min(maxStart, Math.max(0, grabbed.start + d)), length: grabbed.length };
}

/** The median of a list of numbers (NaN for none). */
export function median(values) {
  if (values.length === 0) return NaN;
  const v = [...values].sort((a, b) => a - b);
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

/** A number for the page: `digits` significant figures at most, no exponent for ordinary sizes. */
export function fmt(value, digits = 3) {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const a = Math.abs(value);
  if (a >= 1e-3 && a < 1e6) {
    const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(a)));
    const text = value.toFixed(Math.min(decimals, 6));
    return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
  }
  return value.toExponential(digits - 1);
}

/** "RMS error 0.412 deg, max error 1.37 deg" for the series stage. */
export function errorText(err, unit) {
  return `RMS error ${fmt(err.rms)} ${unit}, max error ${fmt(err.max)} ${unit}`;
}

/** The chains the joint map shows for a file: the preset's, or one empty chain per leg. */
export function editorChains(description, current = null) {
  const chains = current || (description && description.chains) || [];
  return LEGS.map((leg) => {
    const found = chains.find((c) => c.leg === leg);
    return { leg, points: found ? [...found.points] : [] };
  });
}

/**
 * The joint map as the `chains` option: legs with no point are left out, empty selections
 * dropped. Returns `{ chains, problems }`; `problems` lists what the core would refuse.
 */
export function chainsFromEditor(rows) {
  const problems = [];
  const chains = [];
  for (const { leg, points } of rows) {
    const kept = points.filter((p) => p);
    if (kept.length === 0) continue;
    if (kept.length < 2) {
      problems.push(`${legLabel(leg)}: a chain needs at least two points (root and tip)`);
    }
    const seen = new Set();
    for (const p of kept) {
      if (seen.has(p)) problems.push(`${legLabel(leg)}: "${p}" is in the chain twice`);
      seen.add(p);
    }
    chains.push({ leg, points: kept });
  }
  if (chains.length === 0) problems.push('map at least one leg: its points from root (shoulder or hip) to tip (hoof)');
  return { chains, problems };
}
