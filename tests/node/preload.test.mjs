// index.html preloads the page's whole module graph (docs/build.md, "Page load"): the list of
// `<link rel="modulepreload">` must be exactly the modules main.js imports, at any depth, so
// that a new module is not fetched late and a removed one not fetched for nothing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';

const www = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'www');

/** Every module reachable from js/main.js by static imports, as paths under www/. */
function graph() {
  const seen = new Set();
  const queue = ['js/main.js'];
  while (queue.length) {
    const m = queue.shift();
    if (seen.has(m)) continue;
    seen.add(m);
    // The package (www/pkg, built) is followed too: its snippets' folder has a fixed name.
    const src = readFileSync(join(www, m), 'utf8');
    for (const [, dep] of src.matchAll(/from ['"](\.{1,2}\/[\w/.-]+\.js)['"]/g)) queue.push(normalize(join(dirname(m), dep)));
  }
  return seen;
}

test('index.html modulepreloads exactly the import graph of main.js', () => {
  const html = readFileSync(join(www, 'index.html'), 'utf8');
  const preloaded = [...html.matchAll(/<link rel="modulepreload" href="([^"]+)">/g)].map((m) => m[1]);
  assert.equal(new Set(preloaded).size, preloaded.length, 'no module is listed twice');
  assert.deepEqual(new Set(preloaded), graph());
});

test('index.html starts the wasm module and the demo clip with the page', () => {
  const html = readFileSync(join(www, 'index.html'), 'utf8');
  const state = readFileSync(join(www, 'js', 'state.js'), 'utf8');
  const demo = /file: '([^']+)'/.exec(state)[1];
  assert.match(html, /<link rel="preload" href="pkg\/gaitwave_bg\.wasm" as="fetch" type="application\/wasm" crossorigin>/);
  assert.ok(html.includes(`<link rel="preload" href="samples/${demo}" as="fetch" crossorigin>`), `the demo ${demo} is preloaded`);
});
