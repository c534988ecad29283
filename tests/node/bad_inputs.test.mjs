// The bad-input catalogue through the built package (www/pkg, --target web, initSync), as a
// script or notebook would call it: each case throws a JS Error (never a
// WebAssembly.RuntimeError) whose message contains the part listed in
// tests/fixtures/bad/README.md, and the next valid call works. Run after `cargo xtask build`
// as `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const { initSync, analyze, describe } = await import(join(root, "www", "pkg", "gaitwave.js"));
const exports = initSync({ module: readFileSync(join(root, "www", "pkg", "gaitwave_bg.wasm")) });

const bad = join(root, "tests", "fixtures", "bad");
const horses = join(root, "tests", "fixtures", "data", "niknejad-dlc-horse");
const jones = readFileSync(join(horses, readdirSync(horses).find((f) => f.includes("JONES") && f.endsWith(".csv"))), "utf8");

// file -> expected part, from the README's table (the native test checks the table itself).
const catalogue = readFileSync(join(bad, "README.md"), "utf8")
  .split("\n")
  .map((l) => l.match(/^\| `([^`]+)` \| .* \| `(.*)` \|$/))
  .filter(Boolean)
  .map((m) => [m[1], m[2]]);

function throwsError(fn, part, what) {
  assert.throws(fn, (e) => {
    assert.ok(e instanceof Error, `${what}: not an Error: ${e}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: a wasm trap: ${e.message}`);
    assert.ok(e.message.includes(part), `${what}: "${e.message}" lacks "${part}"`);
    assert.ok(e.message.length < 700, `${what}: message of ${e.message.length} characters`);
    return true;
  });
}

function stillWorks() {
  assert.equal(analyze(jones, { fps: 15 }).strideFrames, 24);
}

test("every catalogue file throws its message", () => {
  assert.ok(catalogue.length >= 30, `${catalogue.length} README entries`);
  for (const [file, part] of catalogue) {
    // As a browser's readAsText gives it: invalid UTF-8 replaced.
    const text = readFileSync(join(bad, file), "utf8");
    throwsError(() => analyze(text), part, file);
    stillWorks();
  }
});

test("bad options and options of the wrong type name the option", () => {
  const cases = [
    [{ fps: 0 }, "setting fps: must be a frame rate of at least 0.001"],
    [{ fps: -15 }, "setting fps:"],
    [{ fps: 1e9 }, "at most 10000 frames per second"],
    [{ fps: NaN }, "setting fps:"],
    [{ fps: Infinity }, "setting fps:"],
    [{ fps: "15" }, 'options: fps: invalid type: string "15"'],
    [{ fps: true }, "options: fps: invalid type: boolean"],
    [{ fps: {} }, "options: fps: invalid type"],
    [{ samples: 1001 }, "setting samples: must be even"],
    [{ samples: "many" }, "options: samples: invalid type"],
    [{ strideFrames: 2.5 }, "setting strideFrames:"],
    [{ likelihoodCutoff: 2 }, "setting likelihoodCutoff: must be from 0 to 1"],
    [{ chains: "Withers" }, "options: chains: must be an array"],
    [{ chains: [{ leg: "front-middle", points: ["Withers", "LeftKnee"] }] }, "options: chains: unknown variant `front-middle`"],
    [{ chains: [{ leg: "front-left", points: ["Withers", "LeftElbow"] }] }, 'track "LeftElbow": is named in the chain of leg front-left but the file has no such point'],
    [{ thesisExact: "yes" }, "options: thesisExact: invalid type"],
    [{ frameRate: 15 }, 'options: unknown option "frameRate"'],
    [42, "options: must be an object"],
    ["fps", "options: must be an object"],
    [[15], "options: must be an object"],
  ];
  for (const [options, part] of cases) {
    throwsError(() => analyze(jones, options), part, JSON.stringify(options));
    stillWorks();
  }
});

test("a text that is no string is refused by type", () => {
  for (const [text, kind] of [[42, "number"], [null, "null"], [undefined, "undefined"], [{ text: "a" }, "object"], [new Uint8Array(4), "object"]]) {
    throwsError(() => analyze(text), `text: must be the file's text as a string, got ${kind}`, kind);
    throwsError(() => describe(text), "text: must be", kind);
    stillWorks();
  }
});

test("a 200 MB text is refused up front, quickly, without parsing", () => {
  const big = "frame,Withers_x,Withers_y\n" + "12,1500.5,480.25\n".repeat(Math.ceil((200 * 1024 * 1024) / 17));
  const t0 = performance.now();
  throwsError(() => analyze(big), "the limit is 67108864 bytes (64 MiB)", "200 MB");
  const ms = performance.now() - t0;
  assert.ok(ms < 200, `refused in ${ms.toFixed(1)} ms`);
  // Nothing was copied in: the module's memory stayed well below the text's size.
  const mb = exports.memory.buffer.byteLength / 2 ** 20;
  assert.ok(mb < 150, `wasm memory grew to ${mb.toFixed(0)} MB`);
  stillWorks();
});
