// The analysis worker (a module Worker with its own wasm instance): reads and analyses large
// files, and opens every link and model, off the main thread, so that the page stays
// responsive and shows progress, and a hostile link never freezes it. Messages in: `{ id, op:
// 'analyse' | 'update' | 'csv', blob? (the file), options, individual? }` or `{ id, op:
// 'model', link? | blob? (a model JSON) | model?, rig?, limits }`; out: `{ id, stage }` as it
// goes, then `{ id, done, ... }` or `{ id, error }`.

import { message, startHeadless } from './wasm.js';

const ready = startHeadless();

self.addEventListener('message', async (e) => {
  const { id, op, blob, options, individual } = e.data;
  const post = (m) => self.postMessage({ id, ...m });
  const t0 = performance.now();
  try {
    const api = await ready;
    if (op === 'model') {
      post({ stage: 'opening' });
      post({ done: true, ...openModel(api, e.data), ms: performance.now() - t0 });
      return;
    }
    // The file crosses as a Blob (a File): read here, off the main thread.
    const text = op === 'update' ? null : e.data.text ?? (await blob.text());
    if (op === 'csv') {
      post({ stage: 'writing the CSV' });
      post({ done: true, csv: api.exportCsv(text, options), ms: performance.now() - t0 });
      return;
    }
    if (op === 'update') {
      post({ stage: 'analysing' });
      post({ done: true, ...api.update(options), ms: performance.now() - t0 });
      return;
    }
    // One call reads the file once, describes it and analyses it: no analysis (`result`
    // null) for a tracks file whose points fit no preset and no chains given (the joint map
    // comes first).
    post({ stage: 'reading' });
    const { description, result, rig } = api.open(text, { ...options, ...(individual != null ? { individual } : {}) });
    post({ done: true, description, result, rig, ms: performance.now() - t0 });
  } catch (err) {
    post({ error: message(err) });
  }
});

/**
 * A link or model opened here (decoded, validated, its grids built: what the page would do),
 * then cut to what the page can show (`limits`: `{ components, signals }`), so that the main
 * thread only ever loads a model it shows at once. Throws the core's message, or says why the
 * page cannot show it.
 */
function openModel(api, { link, blob, model, rig, limits }) {
  const source = link ? { link } : blob ? { json: new FileReaderSync().readAsText(blob) } : { model, rig };
  const opened = api.openModel(source, limits.components);
  const n = opened.model.signals.length;
  if (n > limits.signals) {
    throw new Error(`model: has ${n} signals, more than the ${limits.signals} this page shows at once (the JS API opens it, a page cannot show it)`);
  }
  return opened;
}
