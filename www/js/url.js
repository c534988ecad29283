// The address's fragment, the only module touching location.hash: the view (the selected
// signal and K) and, once shared, the model itself (`#m=<encodeModel>&signal=...&k=...`),
// kept by history.replaceState so that neither a slider nor a share adds history entries.
// The fragment never reaches a server.

/** Reads `#m=<model>&signal=<name>&k=<K>`: `{ m: string|null, signal: string|null, k: number|null }`. */
export function readView(hash = location.hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const k = Number(params.get('k'));
  return {
    m: params.get('m') || null,
    signal: params.get('signal'),
    k: Number.isInteger(k) && k > 0 ? k : null,
  };
}

/**
 * The fragment for a view: the model first (it is the link's substance), then the signal and
 * K. `m` is the encoded model (URL-safe base64: needs no escaping) or null.
 */
export function viewHash({ m = null, signal = null, k = null }) {
  const params = new URLSearchParams();
  if (signal) params.set('signal', signal);
  if (k) params.set('k', String(k));
  const rest = params.toString();
  const parts = [];
  if (m) parts.push(`m=${m}`);
  if (rest) parts.push(rest);
  return parts.length ? '#' + parts.join('&') : '';
}

/**
 * Writes the view into the address without a new history entry. `m` undefined keeps the
 * model already in the address; null removes it (what is on screen is no longer the link's).
 */
export function writeView({ signal, k, m }) {
  const model = m === undefined ? readView().m : m;
  const hash = viewHash({ m: model, signal, k });
  if (hash !== location.hash) history.replaceState(null, '', hash || location.pathname + location.search);
}

/** The whole address as it is now (what the Share button copies). */
export function currentLink() {
  return location.href;
}
