// The JS side of the wire (crate/web/src/wire.rs): a result arrives as one JSON text and one view
// of its number arrays; each marker `{"\0": [offset, length]}` in the JSON stands for the
// numbers `numbers[offset .. offset + length]`.

/** The value of a wire: its JSON parsed, each marker replaced by a plain array of its numbers
 * (one array per place, so two markers of one place give the same array; filled by a loop, as
 * `Array.from` of a typed array takes V8's slow iterator path). */
export function from_wire(json, numbers) {
  const arrays = new Map();
  const fix = (v) => {
    if (typeof v !== 'object' || v === null) return v;
    if (Array.isArray(v)) {
      for (let i = 0; i < v.length; i++) v[i] = fix(v[i]);
      return v;
    }
    const at = v['\0'];
    if (at === undefined) {
      for (const key in v) v[key] = fix(v[key]);
      return v;
    }
    let out = arrays.get(at[0]);
    if (out === undefined || out.length !== at[1]) {
      out = new Array(at[1]);
      for (let i = 0; i < at[1]; i++) out[i] = numbers[at[0] + i];
      arrays.set(at[0], out);
    }
    return out;
  };
  return fix(JSON.parse(json));
}
