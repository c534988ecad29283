//! The npm package around the wasm-bindgen output in `www/pkg/`.
//!
//! `wasm-bindgen --target web` writes an ES module, its `.d.ts` and the `.wasm`, but no
//! `package.json`; these functions add one (name `gaitwave`, the crate's version and licence),
//! a README, and a `node` entry point that loads the module by itself, so that `npm pack
//! www/pkg` makes a package that installs anywhere (tested in `tests/node/package.test.mjs`).
//!
//! wasm-bindgen's `gaitwave.d.ts` types every result `any` and every argument it passes as a
//! `JsValue` required, so its API part is replaced by the hand-written [`TYPES`] (results,
//! options, optional arguments), its init declarations kept. [`typed_declarations`] first
//! compares the two lists of functions, classes, members and parameter counts, and fails the
//! build when they differ: a new, renamed or removed export, or a changed arity, needs its
//! types written (`tsc --strict` on `tests/types/` then checks that they are sound).

use std::collections::BTreeMap;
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
Gaitwave repository's README; `gaitwave.d.ts` types them (`AnalyzeResult`, `Model`,
`AnalyzeOptions`, ...) for TypeScript. Bad input throws an `Error` with a positioned message;
the module keeps working for the next call.
"#;

/// The package's API types, written by hand: what `gaitwave.d.ts` declares before
/// wasm-bindgen's init declarations.
pub const TYPES: &str = "crate/web/types/gaitwave.d.ts";

/// Where wasm-bindgen's init declarations (`InitInput`, `InitOutput`, `initSync`, the default
/// `init`) begin in its `.d.ts`: everything before is the API part that [`TYPES`] replaces.
const INIT_START: &str = "export type InitInput";

/// The first lines of the `.d.ts` the build writes (wasm-bindgen's two lint lines, then what
/// the file is); a `.d.ts` that has them is no longer wasm-bindgen's own.
const TYPED_HEADER: &str = "/* tslint:disable */\n/* eslint-disable */\n\
    // Written by cargo xtask build: the API types of crate/web/types/gaitwave.d.ts (checked\n\
    // against wasm-bindgen's declarations), then wasm-bindgen's init declarations.\n\n";

/// Writes `package.json`, `README.md`, `node.js` and `node.d.ts` into `dir` (the
/// wasm-bindgen output folder), with the version and licence of the `gaitwave` crate, and
/// puts the API types of [`TYPES`] into its `gaitwave.d.ts` ([`typed_declarations`]).
///
/// # Errors
///
/// When `crate/core/Cargo.toml` or the workspace manifest cannot be read or lack the fields, a
/// file cannot be written, or the hand-written types and wasm-bindgen's declarations differ.
pub fn write_package(dir: &Path) -> Result {
    write_types(dir)?;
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

/// Replaces the API part of wasm-bindgen's `dir/gaitwave.d.ts` by [`TYPES`].
fn write_types(dir: &Path) -> Result {
    let path = dir.join("gaitwave.d.ts");
    let read = |p: &Path| {
        std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))
    };
    let generated = read(&path)?;
    let typed = read(Path::new(TYPES))?;
    let merged = typed_declarations(&generated, &typed)
        .map_err(|e| format!("{} and {TYPES}: {e}", path.display()))?;
    std::fs::write(&path, merged).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("    types: {} (API from {TYPES}, checked)", path.display());
    Ok(())
}

/// The package's `.d.ts`: `typed` (the hand-written API types) in place of the API part of
/// `generated` (wasm-bindgen's), whose init declarations are kept, once the two are found to
/// declare the same functions, classes and class members with the same parameter counts
/// ([`exports`]). `typed` may add interfaces and types (the result and option shapes), and
/// make parameters optional, but not add, drop or rename a value.
///
/// # Errors
///
/// A `generated` without wasm-bindgen's init declarations or already merged, a declaration
/// either file has that is not understood, and every difference between the two lists.
pub fn typed_declarations(generated: &str, typed: &str) -> Result<String> {
    if generated.starts_with(TYPED_HEADER) {
        return Err("the .d.ts is already typed: run wasm-bindgen again first".into());
    }
    let at = (generated.find(INIT_START)).ok_or(format!(
        "wasm-bindgen's .d.ts has no `{INIT_START}` (its init part)"
    ))?;
    let (api, init) = generated.split_at(at);
    let (wanted, written) = (exports(api)?, exports(typed)?);
    let mut problems = Vec::new();
    for (name, shape) in &wanted {
        match written.get(name) {
            None => problems.push(format!(
                "wasm-bindgen declares {name}{shape}, {TYPES} does not"
            )),
            Some(s) if s != shape => problems.push(format!(
                "{name}: wasm-bindgen declares {name}{shape}, {TYPES} {name}{s}"
            )),
            Some(_) => {}
        }
    }
    let type_only = |name: &str| name.starts_with("interface ") || name.starts_with("type ");
    for (name, shape) in &written {
        if !wanted.contains_key(name) && !type_only(name) {
            problems.push(format!(
                "{TYPES} declares {name}{shape}, wasm-bindgen does not"
            ));
        }
    }
    if !problems.is_empty() {
        return Err(format!(
            "the hand-written types do not match the wasm API:\n  {}",
            problems.join("\n  ")
        ));
    }
    Ok(format!("{TYPED_HEADER}{}\n{init}", typed.trim_end()))
}

/// What a `.d.ts` (one declaration per line, as wasm-bindgen writes them) exports: `function
/// f`, `class C`, `interface I`, `type T`, ... and each class member `C.m`, with its shape: `(n
/// parameters)` for a function or method, ` (property)` for a property or accessor, nothing
/// for the rest. Comment lines and the lines inside an interface or a multi-line type are
/// passed over.
///
/// # Errors
///
/// An `export` or a class member line that is not understood.
pub fn exports(dts: &str) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    let mut class: Option<String> = None;
    for line in dts.lines() {
        let t = line.trim();
        if t.is_empty() || t.starts_with("//") || t.starts_with("/*") || t.starts_with('*') {
            continue;
        }
        if let Some(c) = &class {
            if t == "}" {
                class = None;
                continue;
            }
            let (name, shape) = member(t).ok_or(format!("class {c}: not understood: {t}"))?;
            // A getter and its setter are one property; an overload is refused.
            match out.insert(format!("{c}.{name}"), shape.clone()) {
                Some(before) if before != shape => {
                    return Err(format!("class {c}: {name} declared twice, differently"));
                }
                _ => {}
            }
            continue;
        }
        let Some(rest) = t.strip_prefix("export ") else {
            continue;
        };
        let rest = rest.strip_prefix("declare ").unwrap_or(rest);
        let (kind, rest) = rest.split_once(' ').ok_or(format!("not understood: {t}"))?;
        let name = identifier(rest).ok_or(format!("not understood: {t}"))?;
        let shape = match kind {
            "function" => arity(rest).ok_or(format!("not understood: {t}"))?,
            "class" if t.ends_with('{') => {
                class = Some(name.to_string());
                String::new()
            }
            "interface" | "type" | "enum" | "const" | "let" | "var" => String::new(),
            _ => return Err(format!("not understood: {t}")),
        };
        if out.insert(format!("{kind} {name}"), shape).is_some() {
            return Err(format!("{kind} {name} declared twice"));
        }
    }
    match class {
        Some(c) => Err(format!("class {c} is not closed by a line `}}`")),
        None => Ok(out),
    }
}

/// A class member line's name and shape (see [`exports`]), its modifiers dropped; `None` for
/// a line that is no member.
fn member(line: &str) -> Option<(String, String)> {
    let mut rest = line;
    for modifier in ["private ", "protected ", "public ", "static ", "readonly "] {
        rest = rest.strip_prefix(modifier).unwrap_or(rest);
    }
    let accessor = ["get ", "set "].iter().find_map(|a| rest.strip_prefix(a));
    let rest = accessor.unwrap_or(rest);
    let name = match rest.strip_prefix('[') {
        Some(computed) => format!("[{}]", &computed[..computed.find(']')?]),
        None => identifier(rest)?.to_string(),
    };
    let after = rest[name.len()..].trim_start_matches('?');
    match (after.chars().next()?, accessor) {
        ('(', None) => Some((name, arity(after)?)),
        ('(', Some(_)) | (':', _) => Some((name, " (property)".into())),
        _ => None,
    }
}

/// The identifier `text` starts with.
fn identifier(text: &str) -> Option<&str> {
    let end = (text.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '$')))
        .unwrap_or(text.len());
    (end > 0).then(|| &text[..end])
}

/// `(n parameters)` of the first parenthesised list in `text` (commas inside brackets, braces,
/// angle brackets or nested parentheses do not count; an arrow's `=>` is no bracket).
fn arity(text: &str) -> Option<String> {
    let open = text.find('(')?;
    let (mut depth, mut commas, mut empty) = (0usize, 0usize, true);
    let mut chars = text[open..].chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '=' if chars.peek() == Some(&'>') => {
                chars.next();
            }
            '(' | '[' | '{' | '<' => depth += 1,
            ')' | ']' | '}' | '>' => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    let n = if empty { 0 } else { commas + 1 };
                    let s = if n == 1 { "" } else { "s" };
                    return Some(format!("({n} parameter{s})"));
                }
            }
            ',' if depth == 1 => commas += 1,
            c if depth >= 1 && !c.is_whitespace() => empty = false,
            _ => {}
        }
    }
    None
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

    /// A wasm-bindgen `.d.ts` in small: API part, then the init part.
    const GENERATED: &str = "/* tslint:disable */
/* eslint-disable */

/**
 * A doc line with a call(a, b) in it.
 */
export class Session {
    free(): void;
    [Symbol.dispose](): void;
    load(text: any, options: any): any;
    constructor();
    readonly modelOnly: boolean;
}

export function analyze(text: any, options: any): any;

export function blend(models: any, weights: Float64Array | number[], options: any): any;

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;
";

    /// The hand-written types that match [`GENERATED`].
    const TYPED: &str = "export interface Options {
  fps?: number;
  chains?: { leg: string; points: string[] }[];
}
export type Cb = (a: number, b: number) => void;
export class Session {
  free(): void;
  [Symbol.dispose](): void;
  constructor();
  load(text: string, options?: Options | null): Result;
  get modelOnly(): boolean;
}
export function analyze(text: string, options?: Options | null): Result;
export function blend(models: Map<string, [number, number]>[], weights: number[], options?: { a: 1, b: 2 }): Result;
";

    #[test]
    fn matching_types_replace_the_api_part() {
        let merged = typed_declarations(GENERATED, TYPED).unwrap();
        assert!(merged.starts_with(TYPED_HEADER));
        assert!(merged.contains("load(text: string, options?: Options | null): Result;"));
        assert!(!merged.contains("any"), "{merged}");
        assert!(merged.ends_with(&GENERATED[GENERATED.find(INIT_START).unwrap()..]));
        assert_eq!(
            exports(GENERATED)
                .unwrap()
                .get("Session.load")
                .map(String::as_str),
            Some("(2 parameters)")
        );
        assert_eq!(
            exports(TYPED)
                .unwrap()
                .get("function blend")
                .map(String::as_str),
            Some("(3 parameters)")
        );
        let again = typed_declarations(&merged, TYPED).unwrap_err();
        assert!(again.contains("already typed"), "{again}");
    }

    #[test]
    fn any_difference_fails() {
        let fails = |generated: &str, typed: &str, says: &str| {
            let e = typed_declarations(generated, typed).unwrap_err();
            assert!(e.contains(says), "{e}");
        };
        let new_function = GENERATED.replace(
            "export type InitInput",
            "export function palette(): any;\n\nexport type InitInput",
        );
        fails(
            &new_function,
            TYPED,
            "wasm-bindgen declares function palette(0 parameters)",
        );
        let new_method = GENERATED.replace(
            "    constructor();",
            "    constructor();\n    walker(): any;",
        );
        fails(
            &new_method,
            TYPED,
            "wasm-bindgen declares Session.walker(0 parameters)",
        );
        let gone = TYPED.replace("  get modelOnly(): boolean;\n", "");
        fails(
            GENERATED,
            &gone,
            "wasm-bindgen declares Session.modelOnly (property)",
        );
        let extra = format!("{TYPED}export function analyse(text: string): Result;\n");
        fails(
            GENERATED,
            &extra,
            "declares function analyse(1 parameter), wasm-bindgen does not",
        );
        let arity = TYPED.replace("load(text: string, options?", "load(options?");
        fails(
            GENERATED,
            &arity,
            "Session.load(2 parameters), crate/web/types/gaitwave.d.ts Session.load(1 parameter)",
        );
        fails(
            GENERATED,
            "export default function init(): void;\n",
            "not understood",
        );
        fails(
            GENERATED,
            "export class C {\n  f(): void;\n",
            "class C is not closed",
        );
        let overload = TYPED.replace(
            "  constructor();",
            "  constructor();\n  load(text: string): Result;",
        );
        fails(GENERATED, &overload, "load declared twice, differently");
        fails(
            &GENERATED.replace(INIT_START, "export type Init"),
            TYPED,
            "init part",
        );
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
