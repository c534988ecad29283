// What the model caps (crate/core/src/export/json.rs, check_model_lengths) need of a JS model
// object, read before it is converted (crate/web/src/wasm/share.rs), so that a hostile model's
// huge lists are refused before they are copied.

/** `[amplitude.length, phase.length]` per signal of a model-shaped object, flat in one
 * `Float64Array`; `undefined` when its `signals` is no array. A getter that throws reads as
 * absent; a list that is neither an array nor a `Float64Array` counts as empty. */
export function model_lengths(model) {
  const get = (o, key) => { try { return o?.[key]; } catch { return undefined; } };
  const signals = get(model, 'signals');
  if (!Array.isArray(signals)) return undefined;
  const length = (v) => (Array.isArray(v) || v instanceof Float64Array ? v.length : 0);
  const out = new Float64Array(2 * signals.length);
  for (let i = 0; i < signals.length; i++) {
    out[2 * i] = length(get(signals[i], 'amplitude'));
    out[2 * i + 1] = length(get(signals[i], 'phase'));
  }
  return out;
}
