// The address's fragment, the only module touching location.hash: the view (the selected
// signal, K, and with a shared model its harmonic edits) and, once shared, the model itself
// (`#m=<encodeModel>&signal=...&k=...&edits=...`), and the lesson's step (`lesson=4`), kept by
// history.replaceState so that neither a slider nor a share adds history entries. The
// fragment never reaches a server.
//
// A shared link is the sender's view: `m` is the whole model (every harmonic, no edit), `k`
// the sender's K = R·H, `edits` the stems the sender turned off, scaled or turned, and
// `figures` the error and energy the sender read there (measured against the tracks, which
// the link does not carry): the receiver shows them while its view is the one sent
// (docs/studio.md, "What a link carries").

/** The most edits a link's `edits` may hold (more are not read). */
export const MAX_LINK_EDITS = 4096;

/**
 * A link's `edits` value as the studio's edit list (`[{ signal, harmonic, off, gain,
 * shiftRad }]`); entries that are not well formed are left out, a value that is not a list
 * gives `[]`.
 */
export function parseEdits(text) {
  if (!text) return [];
  let list;
  try {
    list = JSON.parse(text);
  } catch {
    return [];
  }
  if (!Array.isArray(list)) return [];
  const out = [];
  for (const e of list.slice(0, MAX_LINK_EDITS)) {
    if (!Array.isArray(e) || e.length !== 5) continue;
    const [signal, harmonic, off, gain, shiftRad] = e;
    if (typeof signal !== 'string' || !Number.isInteger(harmonic) || harmonic < 1) continue;
    if (!Number.isFinite(gain) || gain < 0 || gain > 10 || !Number.isFinite(shiftRad)) continue;
    out.push({ signal, harmonic, off: off === 1, gain, shiftRad });
  }
  return out;
}

/** A link's `figures` value (`rms_max_energy`, the sender's numbers) as three numbers, or null. */
export function parseFigures(text) {
  if (!text) return null;
  const v = text.split('_').map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : null;
}

/** Three numbers as a link's `figures` value (six significant digits: the page shows three). */
export const figuresText = (figures) => (figures ? figures.map((v) => Number(v.toPrecision(6))).join('_') : '');

/**
 * The sender's figures (`sent`: `{ signal, k, edits, figures }` from a link) when `view` (`{
 * signal, k, edits }`, what is on screen) is still the view sent, else null.
 */
export function sentFigures(sent, view) {
  if (!sent || !sent.figures) return null;
  const same = sent.signal === view.signal && sent.k === view.k && editsText(sent.edits) === editsText(view.edits);
  return same ? sent.figures : null;
}

/** The studio's edit list as a link's `edits` value ('' for none). */
export function editsText(edits) {
  if (!edits || edits.length === 0) return '';
  return JSON.stringify(edits.map((e) => [e.signal, e.harmonic, e.off ? 1 : 0, e.gain ?? 1, e.shiftRad ?? 0]));
}

/**
 * Reads `#m=<model>&signal=<name>&k=<K>&edits=<list>&lesson=<step>`: `{ m, signal, k, edits,
 * lesson }` (`edits` null when the address has none, `lesson` a step from 1, or null).
 */
export function readView(hash = location.hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const k = Number(params.get('k'));
  const lesson = Number(params.get('lesson'));
  return {
    m: params.get('m') || null,
    signal: params.get('signal'),
    k: Number.isInteger(k) && k > 0 ? k : null,
    edits: params.has('edits') ? parseEdits(params.get('edits')) : null,
    lesson: Number.isInteger(lesson) && lesson > 0 ? lesson : null,
    figures: parseFigures(params.get('figures')),
  };
}

/**
 * The fragment for a view: the model first (it is the link's substance), then the signal,
 * K, the edits and the lesson's step. `m` is the encoded model (URL-safe base64: needs no
 * escaping) or null.
 */
export function viewHash({ m = null, signal = null, k = null, edits = null, figures = null, lesson = null }) {
  const params = new URLSearchParams();
  if (signal) params.set('signal', signal);
  if (k) params.set('k', String(k));
  const e = editsText(edits);
  if (e) params.set('edits', e);
  const f = figuresText(figures);
  if (f) params.set('figures', f);
  if (lesson) params.set('lesson', String(lesson));
  const rest = params.toString();
  const parts = [];
  if (m) parts.push(`m=${m}`);
  if (rest) parts.push(rest);
  return parts.length ? '#' + parts.join('&') : '';
}

/**
 * Writes the view into the address without a new history entry. `m` undefined keeps the
 * model already in the address; null removes it (what is on screen is no longer the link's).
 * `edits`, `figures` and `lesson` undefined keep the address's; the edits and the figures go
 * only with a model.
 */
export function writeView({ signal, k, m, edits, figures, lesson }) {
  const now = readView();
  const model = m === undefined ? now.m : m;
  const hash = viewHash({
    m: model,
    signal,
    k,
    edits: model ? (edits === undefined ? now.edits : edits) : null,
    figures: model ? (figures === undefined ? now.figures : figures) : null,
    lesson: lesson === undefined ? now.lesson : lesson,
  });
  if (hash !== location.hash) history.replaceState(null, '', hash || location.pathname + location.search);
}

/** The lesson's step into the address (null: none), the rest of the view kept. */
export function writeLesson(step) {
  const now = readView();
  writeView({ ...now, lesson: step });
}

/** The whole address as it is now (what the Share button copies). */
export function currentLink() {
  return location.href;
}
