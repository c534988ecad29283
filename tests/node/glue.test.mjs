// The module's JS glue (crate/web/js/), tested on its own: what the wasm shell relies on when it
// reads a result back, sizes a model before converting it, and copies a file's text in.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { from_wire } from '../../crate/web/js/wire.js';
import { model_lengths } from '../../crate/web/js/model.js';
import { encode_utf8, has_dom } from '../../crate/web/js/text.js';

test('from_wire puts each marked array back, one array per place', () => {
  const numbers = new Float64Array([1, 2, 3, 4, 5]);
  const json = '{"a":{"\\u0000":[0,2]},"b":[{"\\u0000":[2,3]},{"\\u0000":[0,2]}],"c":"\\u0000","d":null,"e":[1,"x",true]}';
  const v = from_wire(json, numbers);
  assert.deepEqual(v.a, [1, 2]);
  assert.ok(Array.isArray(v.a) && !(v.a instanceof Float64Array), 'a plain array');
  assert.deepEqual(v.b[0], [3, 4, 5]);
  assert.equal(v.b[1], v.a, 'the same place gives the same array');
  assert.equal(v.c, '\0');
  assert.equal(v.d, null);
  assert.deepEqual(v.e, [1, 'x', true]);
  // Same start, other length: a different array.
  const w = from_wire('[{"\\u0000":[0,2]},{"\\u0000":[0,3]}]', numbers);
  assert.deepEqual(w, [[1, 2], [1, 2, 3]]);
  assert.deepEqual(JSON.parse(JSON.stringify(v)), v, 'the result round-trips through JSON');
});

test('model_lengths reads list lengths without converting, and tolerates anything', () => {
  const f = (v) => (v === undefined ? undefined : [...v]);
  assert.equal(model_lengths(undefined), undefined);
  assert.equal(model_lengths(42), undefined);
  assert.equal(model_lengths({ signals: 'many' }), undefined);
  const model = {
    signals: [
      { amplitude: [1, 2, 3], phase: new Float64Array(2) },
      { amplitude: 'long', phase: { length: 1e9 } },
      null,
    ],
  };
  assert.deepEqual(f(model_lengths(model)), [3, 2, 0, 0, 0, 0]);
  const hostile = { get signals() { throw new Error('no'); } };
  assert.equal(model_lengths(hostile), undefined, 'a throwing getter reads as absent');
  const sig = { get amplitude() { throw new Error('no'); }, phase: [0] };
  assert.deepEqual(f(model_lengths({ signals: [sig] })), [0, 1]);
});

test('encode_utf8 writes what fits and says how much it read and wrote', () => {
  const memory = { buffer: new ArrayBuffer(64) };
  const bytes = new Uint8Array(memory.buffer);
  const progress = 56;
  const result = () => [...new Uint32Array(memory.buffer, progress, 2)];
  encode_utf8('héllo', 0, memory, 0, 16, progress);
  assert.deepEqual(result(), [5, 6]);
  assert.equal(new TextDecoder().decode(bytes.subarray(0, 6)), 'héllo');
  // Two bytes of room: 'h' fits, 'é' (two bytes) does not fit after it.
  encode_utf8('héllo', 0, memory, 8, 2, progress);
  assert.deepEqual(result(), [1, 1]);
  // From unit 2 on.
  encode_utf8('héllo', 2, memory, 16, 16, progress);
  assert.deepEqual(result(), [3, 3]);
  assert.equal(new TextDecoder().decode(bytes.subarray(16, 19)), 'llo');
  assert.equal(has_dom(), false, 'Node has no page');
});
