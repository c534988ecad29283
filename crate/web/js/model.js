// Arguments read in JS before Rust sees them (crate/web/src/wasm/args.rs and share.rs;
// docs/robustness.md, "The boundary contract"): a caller's value copied into plain data, or
// refused with an Error naming where it failed, and what the model caps
// (crate/core/src/export/json.rs, check_model_lengths) need of a model object, read before it
// is copied so that a hostile model's huge lists are refused first. Every getter, Proxy trap,
// conversion or iterator a value may run runs here, inside `try`, so no exception of an
// argument ever unwinds through wasm (which would skip Rust's destructors: a handle's borrow
// left set, the shadow stack not restored). Rust calls `plain`, `numbers` and `items` through
// `catch` imports (a throw arrives as an `Err`); `kind_of` and `model_lengths` never throw.

/** The deepest nesting a plain copy follows. */
const MAX_DEPTH = 64;

/** What a value is, for a message: `a number`, `a BigInt`, `an array`, `a Map`, `undefined`, ...
 * Never throws (a value that cannot be inspected is `an object`). */
export function kind_of(value) {
  try {
    if (value === null) return 'null';
    switch (typeof value) {
      case 'undefined':
        return 'undefined';
      case 'number':
        return Number.isNaN(value) ? 'NaN' : 'a number';
      case 'bigint':
        return 'a BigInt';
      case 'symbol':
        return 'a Symbol';
      case 'string':
        return 'a string';
      case 'boolean':
        return 'a boolean';
      case 'function':
        return 'a function';
    }
    if (Array.isArray(value)) return 'an array';
    const tag = Object.prototype.toString.call(value).slice(8, -1);
    return tag === 'Object' ? 'an object' : `a ${tag}`;
  } catch {
    return 'an object';
  }
}

/** Objects that are not data: refused by name rather than read as empty objects. */
const NOT_DATA = new Set(['Map', 'Set', 'WeakMap', 'WeakSet', 'WeakRef', 'Date', 'RegExp', 'Promise', 'Error',
  'ArrayBuffer', 'SharedArrayBuffer', 'DataView', 'Symbol', 'BigInt', 'Function', 'AsyncFunction', 'GeneratorFunction',
  'Generator', 'Window', 'Worker']);

/** The message of a caught exception, briefly. */
function why(e) {
  let m;
  try {
    m = e instanceof Error ? e.message : String(e);
  } catch {
    m = 'an exception';
  }
  return m.length > 200 ? `${m.slice(0, 200)}...` : m;
}

/** What this module throws: an Error of `path` saying `message`. */
class Refused extends Error {}
const refuse = (path, message) => new Refused(`${path}: ${message}`);
/** The Error that leaves this module: its own refusal, or `path` unreadable (a getter, a trap
 * or a conversion threw). */
const leaving = (e, path) => new Error(e instanceof Refused ? e.message : `${path}: could not be read (${why(e)})`);

/** A deep copy of `value` made only of plain data: `null`, booleans, numbers, strings, BigInts,
 * `undefined` (as given), arrays and objects of their own enumerable string keys, a numeric
 * typed array as an array. Throws an Error naming the path (`model.signals[3].bias`) at a
 * value that is no data (a Symbol, a function, a Map), that cannot be read (a throwing getter
 * or Proxy trap), that contains itself or nests deeper than 64 levels, or when the copy would
 * hold more than `budget` values. */
export function plain(value, what, budget) {
  let left = budget;
  const path = [];
  const ancestors = new Set();
  const where = () => what + (path.length > 8 ? `${path.slice(0, 4).join('')}...${path.slice(-2).join('')}` : path.join(''));
  const copy = (v) => {
    if (v === null || v === undefined) return v;
    const type = typeof v;
    if (type === 'number' || type === 'string' || type === 'boolean' || type === 'bigint') return v;
    if (type !== 'object') throw refuse(where(), `must be plain data (numbers, strings, arrays, objects), got ${kind_of(v)}`);
    if (--left < 0) throw refuse(what, `holds more than ${budget} values`);
    if (path.length >= MAX_DEPTH) throw refuse(where(), `nests deeper than ${MAX_DEPTH} levels`);
    if (ancestors.has(v)) throw refuse(where(), 'contains itself');
    if (ArrayBuffer.isView(v)) {
      // A real typed array (a Proxy is none): its numbers, as a plain array.
      if (v instanceof DataView) throw refuse(where(), 'must be plain data, got a DataView');
      if (v.length > left) throw refuse(what, `holds more than ${budget} values`);
      left -= v.length;
      return Array.from(v);
    }
    let out;
    ancestors.add(v);
    try {
      if (Array.isArray(v)) {
        const n = v.length;
        if (!(n <= left)) throw refuse(what, `holds more than ${budget} values`);
        out = new Array(n);
        for (let i = 0; i < n; i++) {
          path.push(`[${i}]`);
          out[i] = copy(v[i]);
          path.pop();
        }
      } else {
        const tag = kind_of(v);
        if (NOT_DATA.has(tag.slice(2))) throw refuse(where(), `must be plain data, got ${tag}`);
        out = {};
        for (const key of Object.keys(v)) {
          path.push(`.${key}`);
          const x = copy(v[key]);
          if (key === '__proto__') Object.defineProperty(out, key, { value: x, enumerable: true, writable: true, configurable: true });
          else out[key] = x;
          path.pop();
        }
      }
    } finally {
      ancestors.delete(v);
    }
    return out;
  };
  try {
    return copy(value);
  } catch (e) {
    throw leaving(e, where());
  }
}

/** The numbers of `value` (an array of numbers or a numeric typed array) as a new
 * `Float64Array`; throws an Error naming `what` (`timesS[3]: must be a number, got a string`)
 * for anything else, or `what: has N <tooMany>` for more than `max` of them. */
export function numbers(value, what, max, tooMany) {
  try {
    if (ArrayBuffer.isView(value) && !(value instanceof DataView) && !(value instanceof BigInt64Array) && !(value instanceof BigUint64Array)) {
      if (value.length > max) throw refuse(what, `has ${value.length} ${tooMany}`);
      return new Float64Array(value);
    }
    if (!Array.isArray(value)) throw refuse(what, `must be an array of numbers or a Float64Array, got ${kind_of(value)}`);
    const n = value.length;
    if (n > max) throw refuse(what, `has ${n} ${tooMany}`);
    const out = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      const x = value[i];
      if (typeof x !== 'number') throw refuse(`${what}[${i}]`, `must be a number, got ${kind_of(x)}`);
      out[i] = x;
    }
    return out;
  } catch (e) {
    throw leaving(e, what);
  }
}

/** The items of the array `value` (a shallow copy: each item as it is, to be read on its
 * own); throws an Error naming `what` for anything else (`what: must be an array of <noun>,
 * got a number`), or `what: has N <tooMany>` for more than `max` items. */
export function items(value, what, noun, max, tooMany) {
  try {
    if (!Array.isArray(value)) throw refuse(what, `must be an array of ${noun}, got ${kind_of(value)}`);
    const n = value.length;
    if (n > max) throw refuse(what, `has ${n} ${tooMany}`);
    const out = new Array(n);
    for (let i = 0; i < n; i++) out[i] = value[i];
    return out;
  } catch (e) {
    throw leaving(e, what);
  }
}

/** `[amplitude.length, phase.length]` per signal of a model-shaped object, flat in one
 * `Float64Array`; `undefined` when its `signals` is no array (or holds more than 2^20 items,
 * which the copy's own budget refuses). A getter or trap that throws reads as absent; a list
 * that is neither an array nor a typed array counts as empty. Never throws: Rust calls it
 * before the model is copied (crate/web/js/model.js), with no `catch` of its own. */
export function model_lengths(model) {
  const get = (o, key) => { try { return o?.[key]; } catch { return undefined; } };
  const length = (v) => {
    try {
      return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView)) ? v.length : 0;
    } catch {
      return 0;
    }
  };
  try {
    const signals = get(model, 'signals');
    if (!Array.isArray(signals) || signals.length > 2 ** 20) return undefined;
    const out = new Float64Array(2 * signals.length);
    for (let i = 0; i < signals.length; i++) {
      const signal = get(signals, i);
      out[2 * i] = length(get(signal, 'amplitude'));
      out[2 * i + 1] = length(get(signal, 'phase'));
    }
    return out;
  } catch {
    return undefined;
  }
}
