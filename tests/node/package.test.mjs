// The headless API as an npm package: `npm pack www/pkg`, installed into an empty folder
// outside the repository, then used exactly as a user would (the README's npm snippet), on
// the JONES clip. The temporary folder is removed whatever the outcome.
// Run by `cargo xtask test` (after the package build) as part of `node --test tests/node/`.

import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const pkgDir = join(root, "www", "pkg");
const jones = join(
  root, "tests", "fixtures", "data", "niknejad-dlc-horse",
  "20210201_JONES_WALK_12_1612185743461.csv",
);

const npm = (args, cwd) =>
  execFileSync("npm", [...args, "--no-audit", "--no-fund", "--loglevel=error"], {
    cwd,
    encoding: "utf8",
  });

test("npm pack of www/pkg installs into an empty folder and analyses the JONES clip", (t) => {
  const dir = mkdtempSync(join(tmpdir(), "gaitwave-npm-"));
  t.after(() => rmSync(dir, { recursive: true, force: true }));

  const manifest = JSON.parse(readFileSync(join(pkgDir, "package.json"), "utf8"));
  const crateVersion = readFileSync(join(root, "crate", "core", "Cargo.toml"), "utf8").match(
    /^version = "([^"]+)"/m,
  )[1];
  assert.equal(manifest.name, "gaitwave");
  assert.equal(manifest.version, crateVersion);
  assert.equal(manifest.type, "module");
  assert.equal(manifest.license, "MIT OR Apache-2.0");
  assert.equal(manifest.types, "./gaitwave.d.ts");
  assert.deepEqual(Object.keys(manifest.exports).sort(), [
    ".", "./gaitwave_bg.wasm", "./node", "./package.json",
  ]);

  const packed = JSON.parse(npm(["pack", "--json", "--pack-destination", dir, pkgDir], root));
  const files = packed[0].files.map((f) => f.path).sort();
  for (const f of ["README.md", "gaitwave.d.ts", "gaitwave.js", "gaitwave_bg.wasm", "node.js", "package.json"]) {
    assert.ok(files.includes(f), `the tarball lacks ${f}: ${files.join(", ")}`);
  }

  const app = join(dir, "app");
  mkdirSync(app);
  writeFileSync(join(app, "package.json"), JSON.stringify({ name: "app", private: true, type: "module" }));
  npm(["install", "--offline", join(dir, packed[0].filename)], app);

  // Exactly the import the README documents for the package.
  writeFileSync(
    join(app, "init.mjs"),
    [
      'import { readFileSync } from "node:fs";',
      'import { fileURLToPath } from "node:url";',
      'import { initSync, analyze } from "gaitwave";',
      'initSync({ module: readFileSync(fileURLToPath(import.meta.resolve("gaitwave/gaitwave_bg.wasm"))) });',
      'const a = analyze(readFileSync(process.argv[2], "utf8"), { fps: 15 });',
      "console.log(JSON.stringify({ stride: a.strideFrames, signals: a.signals.length, fps: a.fps }));",
    ].join("\n"),
  );
  // The convenience entry point that loads the module by itself.
  writeFileSync(
    join(app, "auto.mjs"),
    [
      'import { readFileSync } from "node:fs";',
      'import { analyze, synthesize } from "gaitwave/node";',
      'const a = analyze(readFileSync(process.argv[2], "utf8"), { fps: 15 });',
      "const walk = synthesize(a.model, new Float64Array([0, 0.5]));",
      "console.log(JSON.stringify({ stride: a.strideFrames, signals: a.signals.length, fps: a.fps, voices: walk.length }));",
    ].join("\n"),
  );
  for (const script of ["init.mjs", "auto.mjs"]) {
    const out = JSON.parse(execFileSync(process.execPath, [script, jones], { cwd: app, encoding: "utf8" }));
    assert.equal(out.stride, 24, `${script}: ${JSON.stringify(out)}`);
    assert.equal(out.signals, 22, `${script}: 4 legs x (3 angles + x + y) and the head's 2 angles`);
    assert.equal(out.fps, 15, script);
    if (script === "auto.mjs") assert.ok(out.voices >= 22, `${out.voices} voices`);
  }
});
