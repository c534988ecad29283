// The view in location.hash (the selected signal and K), kept by history.replaceState so that
// a reload or a copied address shows the same stage, without adding history entries.

/** Reads `#signal=<name>&k=<K>`: `{ signal: string|null, k: number|null }`. */
export function readView(hash = location.hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const k = Number(params.get('k'));
  return {
    signal: params.get('signal'),
    k: Number.isInteger(k) && k > 0 ? k : null,
  };
}

/** Writes the view into the address without a new history entry. */
export function writeView({ signal, k }) {
  const params = new URLSearchParams();
  if (signal) params.set('signal', signal);
  if (k) params.set('k', String(k));
  const hash = '#' + params.toString();
  if (hash !== location.hash) history.replaceState(null, '', hash);
}
