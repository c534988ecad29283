//! The npm package around the wasm-bindgen output in `www/pkg/`.
//!
//! `wasm-bindgen --target web` writes an ES module, its `.d.ts` and the `.wasm`, but no
//! `package.json`; these functions add one (name `gaitwave`, the crate's version and licence),
//! a README, and a `node` entry point that loads the module by itself, so that `npm pack
//! www/pkg` makes a package that installs anywhere (tested in `tests/node/package.test.mjs`).

use std::path::Path;

use crate::Result;

/// The `node` entry point: `import { analyze } from "gaitwave/node"` needs no `initSync`.
const NODE_JS: &str = r#"// Node entry point of the gaitwave package: loads the WebAssembly module synchronously
// from beside this file, then re-exports the whole API, ready to call.
import { readFileSync } from "node:fs";
import { initSync } from "./gaitwave.js";

initSync({ module: readFileSync(new URL("./gaitwave_bg.wasm", import.meta.url)) });

export * from "./gaitwave.js";
"#;

/// Types of the `node` entry point: the same as the main module's.
const NODE_D_TS: &str = r#"export * from "./gaitwave.js";
"#;

/// The package's README, shown by the registry and in `node_modules/gaitwave/`.
const README_MD: &str = r#"# gaitwave

Fourier gait modelling of tracked quadruped joints (DeepLabCut, SLEAP or plain CSV, side
view), compiled to WebAssembly: the headless API of the Gaitwave page. It turns each joint's
motion into a Fourier model and plays the model back as a walk, entirely in-process.

```js
import { readFileSync } from "node:fs";
import { analyze } from "gaitwave/node"; // loads the wasm module by itself

const result = analyze(readFileSync("tracks.csv", "utf8"), { fps: 15 });
console.log(result.strideFrames, result.signals.map((s) => s.name));
```

In a browser or anywhere else, load the module yourself: `import init, { analyze } from
"gaitwave"` then `await init()` (it fetches `gaitwave_bg.wasm` beside the module), or
`initSync({ module: bytes })` with the bytes of `gaitwave/gaitwave_bg.wasm`.

The functions (`analyze`, `synthesize`, `encodeModel`, `decodeModel`, `exportBvh`,
`exportJson`, `importJson`, `exportCsv`, ...) and their options are documented in the
Gaitwave repository's README; `gaitwave.d.ts` lists their signatures. Bad input throws an
`Error` with a positioned message; the module keeps working for the next call.
"#;

/// Writes `package.json`, `README.md`, `node.js` and `node.d.ts` into `dir` (the
/// wasm-bindgen output folder), with the version and licence of the `gaitwave` crate.
///
/// # Errors
///
/// When `crate/core/Cargo.toml` or the workspace manifest cannot be read or lack the fields, or a
/// file cannot be written.
pub fn write_package(dir: &Path) -> Result {
    let read = |p: &str| std::fs::read_to_string(p).map_err(|e| format!("cannot read {p}: {e}"));
    let version = toml_string(&read("crate/core/Cargo.toml")?, "version")
        .ok_or("crate/core/Cargo.toml has no version = \"...\"")?;
    let license = toml_string(&read("Cargo.toml")?, "license")
        .ok_or("Cargo.toml has no workspace license = \"...\"")?;
    let description = toml_string(&read("crate/core/Cargo.toml")?, "description")
        .ok_or("crate/core/Cargo.toml has no description = \"...\"")?;
    let files = [
        (
            "package.json",
            package_json(&version, &license, &description),
        ),
        ("README.md", README_MD.to_owned()),
        ("node.js", NODE_JS.to_owned()),
        ("node.d.ts", NODE_D_TS.to_owned()),
    ];
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    println!("    npm package: {} (gaitwave {version})", dir.display());
    Ok(())
}

/// The manifest: an ES module package whose `.` export needs initialising and whose `./node`
/// export does it; the wasm file is exported so that `import.meta.resolve` can find it.
fn package_json(version: &str, license: &str, description: &str) -> String {
    let quoted = |s: &str| format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""));
    format!(
        r#"{{
  "name": "gaitwave",
  "version": {version},
  "description": {description},
  "license": {license},
  "type": "module",
  "main": "./gaitwave.js",
  "types": "./gaitwave.d.ts",
  "exports": {{
    ".": {{
      "types": "./gaitwave.d.ts",
      "default": "./gaitwave.js"
    }},
    "./node": {{
      "types": "./node.d.ts",
      "default": "./node.js"
    }},
    "./gaitwave_bg.wasm": "./gaitwave_bg.wasm",
    "./package.json": "./package.json"
  }},
  "files": [
    "gaitwave.js",
    "gaitwave.d.ts",
    "gaitwave_bg.wasm",
    "gaitwave_bg.wasm.d.ts",
    "node.js",
    "node.d.ts",
    "snippets/",
    "README.md"
  ],
  "sideEffects": [
    "./node.js"
  ],
  "engines": {{
    "node": ">=18"
  }},
  "keywords": ["gait", "fourier", "deeplabcut", "sleap", "webassembly", "animation"]
}}
"#,
        version = quoted(version),
        description = quoted(description),
        license = quoted(license),
    )
}

/// The first `key = "value"` of a manifest, read line by line (the manifests here keep such
/// keys on one line; a TOML parser would be a build dependency for three strings).
fn toml_string(manifest: &str, key: &str) -> Option<String> {
    manifest.lines().find_map(|line| {
        let rest = line
            .trim()
            .strip_prefix(key)?
            .trim_start()
            .strip_prefix('=')?;
        let value = rest.trim().strip_prefix('"')?;
        Some(value[..value.find('"')?].to_owned())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_one_line_strings() {
        let manifest =
            "[package]\nname = \"gaitwave\"\nversion = \"0.1.0\"\nversion.workspace = true\n";
        assert_eq!(toml_string(manifest, "version").as_deref(), Some("0.1.0"));
        assert_eq!(toml_string(manifest, "license"), None);
    }

    #[test]
    fn manifest_is_json_with_the_exports() {
        let text = package_json("1.2.3", "MIT OR Apache-2.0", "a \"quoted\" text");
        assert!(text.contains(r#""version": "1.2.3""#));
        assert!(text.contains(r#""description": "a \"quoted\" text""#));
        assert!(text.contains(r#""./gaitwave_bg.wasm": "./gaitwave_bg.wasm""#));
        assert!(text.contains(r#""type": "module""#));
    }
}
