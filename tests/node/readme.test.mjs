// The README's first JavaScript snippet runs verbatim from the repository root (after the
// package build), as `node --input-type=module -e "<snippet>"`, and prints what the README
// says it prints.

import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");

test("the README's first js snippet runs verbatim and prints the documented line", () => {
  const readme = readFileSync(join(root, "README.md"), "utf8");
  const block = readme.match(/```js\n([\s\S]*?)```/);
  assert.ok(block, "README.md has a ```js block");
  const out = execFileSync(process.execPath, ["--input-type=module", "-e", block[1]], {
    cwd: root,
    encoding: "utf8",
  });
  // The README shows the output right after the snippet, in a ```text block.
  const shown = readme.slice(block.index + block[0].length).match(/^[^`]*```text\n([\s\S]*?)```/);
  assert.ok(shown, "the snippet is followed by a ```text block with its output");
  assert.equal(out.trim(), shown[1].trim());
});
