// A file's text into wasm memory by the browser's own encoder (crate/web/src/wasm/text.rs), and
// whether there is a page to lay text out in.

const encoder = new TextEncoder();

/** `encodeInto` of `text` from UTF-16 unit `start` into `capacity` bytes of `memory` at `ptr`;
 * writes the units read and the bytes written to the two u32 at `progress`. */
export function encode_utf8(text, start, memory, ptr, capacity, progress) {
  const r = encoder.encodeInto(start ? text.slice(start) : text, new Uint8Array(memory.buffer, ptr, capacity));
  const out = new Uint32Array(memory.buffer, progress, 2);
  out[0] = r.read;
  out[1] = r.written;
}

/** True where plotters can size text in the page: a global `document` with a `body` (not in
 * Node or a worker). */
export function has_dom() {
  return typeof document !== 'undefined' && document !== null && document.body != null;
}
