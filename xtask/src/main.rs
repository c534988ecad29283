//! Gaitwave's build, serve and test driver, run as `cargo xtask <command>`.
//!
//! Everything a fresh machine needs is installed from here (one `ensure_*` function per
//! tool, in [`tools`]), so that CI (`.ci/run`) and a developer run the very same steps.
//!
//! Commands:
//!
//! - `cargo xtask build`: the wasm package in `www/pkg/`.
//! - `cargo xtask serve [--port N]`: build, then serve `www/` on `127.0.0.1:N` (default 8000).
//! - `cargo xtask serve-only [--port N]`: serve `www/` as it is, without building (the browser
//!   tests start it; `--port 0` picks a free port and prints it).
//! - `cargo xtask test`: every check, in order, stopping at the first failure.
//! - `cargo xtask bench`: the benchmarks of BENCHMARKS.md, printed as medians (never a test).

mod bench;
// The layering check of the core and the web package: a test only (`cargo test -p xtask`).
#[cfg(test)]
mod layers;
mod npm;
mod server;
mod tools;

use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use tools::{repo_root, run, Cmd};

/// The default port of `cargo xtask serve`.
const DEFAULT_PORT: u16 = 8000;

/// The Rust target of the browser build.
pub const WASM_TARGET: &str = "wasm32-unknown-unknown";

/// A failure that ends the command with a message and a non-zero exit.
pub type Result<T = ()> = std::result::Result<T, String>;

const USAGE: &str = "\
usage: cargo xtask <command>

commands:
  build               build the wasm package into www/pkg/
  serve [--port N]    build, then serve www/ on http://127.0.0.1:N/ (default 8000)
  serve-only [--port N]  serve www/ without building (the browser tests' server; 0 = free port)
  test                fmt, clippy, native tests, wasm tests, wasm build, browser tests
  bench               benchmarks: wasm (Node), native, NumPy/SciPy and fft.js (BENCHMARKS.md)
";

fn main() -> ExitCode {
    tools::prepare_environment();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = match args.first().map(String::as_str) {
        Some("build") if args.len() == 1 => build_wasm_package(),
        Some("serve") => parse_port(&args[1..]).and_then(serve),
        Some("serve-only") => parse_port(&args[1..]).and_then(serve_only),
        Some("test") if args.len() == 1 => test_all(),
        Some("bench") if args.len() == 1 => bench::bench(),
        Some("help" | "-h" | "--help") => {
            print!("{USAGE}");
            Ok(())
        }
        _ => Err(format!("unknown or malformed command: {args:?}\n\n{USAGE}")),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Reads `--port N` (or `--port=N`) from the arguments after `serve`.
fn parse_port(args: &[String]) -> Result<u16> {
    let value = match args {
        [] => return Ok(DEFAULT_PORT),
        [flag, value] if flag == "--port" => value.as_str(),
        [flag] if flag.starts_with("--port=") => &flag["--port=".len()..],
        _ => return Err(format!("serve takes only --port N, got {args:?}")),
    };
    value
        .parse()
        .map_err(|_| format!("--port wants a number from 0 to 65535, got {value:?}"))
}

/// `cargo xtask serve`: build the package, then serve `www/` until interrupted.
fn serve(port: u16) -> Result {
    build_wasm_package()?;
    server::serve(&repo_root().join("www"), port)
}

/// `cargo xtask serve-only`: serve `www/` as it is until interrupted. The browser tests'
/// `webServer` (tests/playwright.config.mjs) runs it with `--port 0` and reads the port from
/// the line it prints; a missing `www/pkg` is reported here rather than as 404s in the page.
fn serve_only(port: u16) -> Result {
    let www = repo_root().join("www");
    if !www.join("pkg").join("gaitwave.js").is_file() {
        return Err(
            "www/pkg/gaitwave.js is missing: build it first with `cargo xtask build`".into(),
        );
    }
    server::serve(&www, port)
}

/// Builds the release wasm, generates its JavaScript bindings in `www/pkg/`, shrinks the
/// module with wasm-opt and makes the folder an npm package (`package.json`, see [`npm`]).
///
/// The page imports `./pkg/gaitwave.js`; `--target web` makes that an ES module that
/// fetches `gaitwave_bg.wasm` itself, so no bundler is needed. The name section (function
/// names, 11 % of the module) is left out of the shipped module; the one cargo writes for the
/// web package, `target/wasm32-unknown-unknown/release/gaitwave_web.wasm`, keeps it for
/// `twiggy`.
fn build_wasm_package() -> Result {
    tools::ensure_wasm_target()?;
    tools::ensure_wasm_bindgen()?;
    // Before the build, so that CI without wasm-opt fails in seconds, not minutes.
    let wasm_opt = wasm_opt_or_warn()?;
    run(Cmd::new("cargo").args([
        "build",
        "--release",
        "--target",
        WASM_TARGET,
        "-p",
        "gaitwave-web",
    ]))?;
    let wasm = Path::new("target")
        .join(WASM_TARGET)
        .join("release")
        .join("gaitwave_web.wasm");
    run(Cmd::new("wasm-bindgen").args([
        "--target",
        "web",
        "--remove-name-section",
        "--remove-producers-section",
        "--out-dir",
        "www/pkg",
        "--out-name",
        "gaitwave",
        wasm.to_str().expect("the wasm path is ASCII"),
    ]))?;
    stable_snippets(Path::new("www/pkg"))?;
    optimise_wasm(
        wasm_opt.as_ref(),
        WASM_OPT_ARGS,
        Path::new("www/pkg/gaitwave_bg.wasm"),
        Path::new("target/wasm-opt/gaitwave"),
    )?;
    npm::write_package(Path::new("www/pkg"))?;
    precompress(Path::new("www"))
}

/// The folder of the package's JS snippets (the shell's glue, `crate/web/js/`) under a name that
/// does not depend on the build: wasm-bindgen names it `snippets/gaitwave-web-<hash>` after a hash
/// it derives from the compiled crate (the same in two clones on one toolchain, not promised
/// across toolchains or versions), so `www/index.html` could not preload the snippets and the
/// browser found them only once it had parsed the package (docs/build.md, "Page load"). The
/// package's `import` lines are rewritten to the new folder; a folder left by an earlier build
/// is replaced.
fn stable_snippets(pkg: &Path) -> Result {
    let js_path = pkg.join("gaitwave.js");
    let js = std::fs::read_to_string(&js_path)
        .map_err(|e| format!("cannot read {}: {e}", js_path.display()))?;
    let Some(start) = js.find("./snippets/gaitwave-web-") else {
        return Ok(());
    };
    let name_at = start + "./snippets/".len();
    let name_len = js[name_at..]
        .find('/')
        .ok_or("a snippet import without a file")?;
    let hashed = &js[name_at..name_at + name_len];
    let (from, to) = (
        pkg.join("snippets").join(hashed),
        pkg.join("snippets/gaitwave"),
    );
    if to.exists() {
        std::fs::remove_dir_all(&to).map_err(|e| format!("cannot remove {}: {e}", to.display()))?;
    }
    std::fs::rename(&from, &to).map_err(|e| format!("cannot rename {}: {e}", from.display()))?;
    // Only the `import` lines: the import object's keys are the module names the wasm file
    // itself asks for, which stay as they are.
    let (old, new) = (format!("./snippets/{hashed}/"), "./snippets/gaitwave/");
    let js: String = (js.split_inclusive('\n'))
        .map(|line| match line.starts_with("import ") {
            true => line.replace(&old, new),
            false => line.to_string(),
        })
        .collect();
    std::fs::write(&js_path, js).map_err(|e| format!("cannot write {}: {e}", js_path.display()))
}

/// The extensions of the files under `www/` that get precompressed copies: what the page
/// loads as text, and the wasm module.
const PRECOMPRESSED: &[&str] = &["wasm", "js", "css", "html", "csv", "svg", "json"];

/// Writes `<file>.gz` (gzip -9) and `<file>.br` (brotli 11) beside every such file under
/// `root` (`xtask/precompress.mjs`, Node's zlib), for the server to send when the browser
/// accepts the encoding ([`server`]; docs/build.md says how other hosts do it). The module
/// goes out at about a third of its size. Without Node the page is served uncompressed, so
/// that is a warning, not an error.
fn precompress(root: &Path) -> Result {
    let mut files = Vec::new();
    let mut dirs = vec![root.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        let entries =
            std::fs::read_dir(&dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                dirs.push(path);
            } else if path
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| PRECOMPRESSED.contains(&e))
            {
                files.push(path.to_str().expect("the path is ASCII").to_string());
            }
        }
    }
    files.sort();
    let outcome = run(Cmd::new("node")
        .args(["xtask/precompress.mjs"])
        .args(&files));
    if let Err(why) = outcome {
        eprintln!("xtask: WARNING: no precompressed copies (gzip, brotli) of www/: {why}");
    }
    Ok(())
}

/// What wasm-opt does to the shipped module (issue 7: `-O3`, `-Os` and `-Oz` came within
/// 2 KB gzipped of each other; `-O3` made `analyze` 2 to 10 % faster than no wasm-opt, `-Oz`
/// not at all).
pub const WASM_OPT_ARGS: &[&str] = &[
    "-O3",
    // The features of the module's `target_features` section (rustc 1.95, wasm32 with
    // +simd128). wasm-opt reads that section too; naming them keeps it working without it.
    "--enable-simd",
    "--enable-bulk-memory",
    "--enable-bulk-memory-opt",
    "--enable-call-indirect-overlong",
    "--enable-multivalue",
    "--enable-mutable-globals",
    "--enable-nontrapping-float-to-int",
    "--enable-reference-types",
    "--enable-sign-ext",
    "--strip-debug",
    "--strip-producers",
    "--strip-target-features",
];

/// binaryen's wasm-opt (installed when missing), or `None` after a loud warning. In CI a
/// missing wasm-opt is an error: the shipped module must be the optimised one.
pub fn wasm_opt_or_warn() -> Result<Option<tools::WasmOpt>> {
    match tools::ensure_wasm_opt() {
        Ok(wasm_opt) => Ok(Some(wasm_opt)),
        Err(why) if tools::in_ci() => Err(format!(
            "wasm-opt is required in CI (CI is set) and is unavailable: {why}"
        )),
        Err(why) => {
            eprintln!("xtask: WARNING: ********************************************************");
            eprintln!("xtask: WARNING: wasm-opt (npm package binaryen) is unavailable: {why}");
            eprintln!("xtask: WARNING: the wasm package is built WITHOUT wasm-opt: about 15 KB");
            eprintln!("xtask: WARNING: bigger gzipped and analyze up to 10 % slower than shipped.");
            eprintln!("xtask: WARNING: (In CI this is an error.)");
            eprintln!("xtask: WARNING: ********************************************************");
            Ok(None)
        }
    }
}

/// Runs wasm-opt with `args` (the shipped module's are [`WASM_OPT_ARGS`]) on `wasm` in place.
/// `cache` keeps the last input and output: an unchanged input (same bytes, same wasm-opt
/// version and arguments) reuses the output instead of spending wasm-opt's 20 to 30 seconds
/// again.
pub fn optimise_wasm(
    wasm_opt: Option<&tools::WasmOpt>,
    args: &[&str],
    wasm: &Path,
    cache: &Path,
) -> Result {
    let Some(wasm_opt) = wasm_opt else {
        eprintln!(
            "xtask: WARNING: {} is NOT optimised (no wasm-opt, see above)",
            wasm.display()
        );
        return Ok(());
    };
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    let write = |p: &Path, bytes: &[u8]| {
        std::fs::write(p, bytes).map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    let input = read(wasm)?;
    let stamp = format!("binaryen {}\n{}\n", wasm_opt.version, args.join(" "));
    let (cached_input, cached_output, cached_stamp) = (
        cache.join("input.wasm"),
        cache.join("output.wasm"),
        cache.join("stamp"),
    );
    let unchanged = std::fs::read(&cached_input).is_ok_and(|b| b == input)
        && std::fs::read_to_string(&cached_stamp).is_ok_and(|s| s == stamp)
        && cached_output.exists();
    if unchanged {
        println!("    wasm-opt: module unchanged since the last build, reusing its output");
    } else {
        std::fs::create_dir_all(cache)
            .map_err(|e| format!("cannot create {}: {e}", cache.display()))?;
        // A stale stamp must not survive an interrupted run.
        let _ = std::fs::remove_file(&cached_stamp);
        run(wasm_opt.cmd().args(args).args([
            wasm.to_str().expect("the wasm path is ASCII"),
            "-o",
            cached_output.to_str().expect("the cache path is ASCII"),
        ]))?;
        write(&cached_input, &input)?;
        write(&cached_stamp, stamp.as_bytes())?;
    }
    let output = read(&cached_output)?;
    write(wasm, &output)?;
    println!(
        "    wasm-opt {}: {} bytes -> {} bytes ({})",
        wasm_opt.version,
        input.len(),
        output.len(),
        wasm.display()
    );
    Ok(())
}

/// One step of `cargo xtask test`.
struct Step {
    /// What the header line calls it.
    name: &'static str,
    /// Runs it; an `Err` stops the whole test command.
    run: fn() -> Result,
}

/// The steps of `cargo xtask test`, cheapest first so that a typo fails in seconds.
const STEPS: &[Step] = &[
    Step {
        name: "format (cargo fmt --check)",
        run: step_format,
    },
    Step {
        name: "lint (clippy and rustdoc, native and wasm32)",
        run: step_clippy,
    },
    Step {
        name: "native tests (cargo test --workspace)",
        run: step_native_tests,
    },
    Step {
        name: "wasm tests (wasm-bindgen-test-runner)",
        run: step_wasm_tests,
    },
    Step {
        name: "wasm package (www/pkg)",
        run: build_wasm_package,
    },
    Step {
        name: "package types (tsc --strict, tests/types) and headless API in Node (tests/node)",
        run: step_node_api,
    },
    Step {
        name: "browser end-to-end (tests/e2e, Chromium)",
        run: step_browser_e2e,
    },
];

/// `cargo xtask test`: every step in order, stopping at the first failure.
fn test_all() -> Result {
    let started = Instant::now();
    for (index, step) in STEPS.iter().enumerate() {
        println!("\n==> [{}/{}] {}", index + 1, STEPS.len(), step.name);
        let step_started = Instant::now();
        let outcome = (step.run)();
        let seconds = step_started.elapsed().as_secs_f64();
        match outcome {
            Ok(()) => println!("<== [{}/{}] ok in {seconds:.1} s", index + 1, STEPS.len()),
            Err(message) => {
                println!(
                    "<== [{}/{}] FAILED after {seconds:.1} s",
                    index + 1,
                    STEPS.len()
                );
                return Err(format!("step \"{}\" failed: {message}", step.name));
            }
        }
    }
    println!(
        "\nall {} steps passed in {:.1} s",
        STEPS.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Step 1: the whole workspace is `rustfmt`-clean.
fn step_format() -> Result {
    tools::ensure_rustup_component("rustfmt")?;
    run(Cmd::new("cargo").args(["fmt", "--all", "--check"]))
}

/// Step 2: clippy with warnings as errors, natively and for the wasm build, whose
/// `cfg(target_arch = "wasm32")` code native clippy never sees; then the crate's API docs,
/// both ways too, with rustdoc's warnings (a broken, private or ambiguous link) as errors.
fn step_clippy() -> Result {
    tools::ensure_rustup_component("clippy")?;
    run(Cmd::new("cargo").args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]))?;
    tools::ensure_wasm_target()?;
    run(Cmd::new("cargo").args([
        "clippy",
        "-p",
        "gaitwave",
        "-p",
        "gaitwave-web",
        "-p",
        "gaitwave-fixtures",
        "--target",
        WASM_TARGET,
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]))?;
    for target in [None, Some(WASM_TARGET)] {
        let mut args = vec!["doc", "-p", "gaitwave", "-p", "gaitwave-web", "--no-deps"];
        args.extend(target.iter().flat_map(|t| ["--target", t]));
        run(Cmd::new("cargo")
            .args(args)
            .env("RUSTDOCFLAGS", "-D warnings"))?;
    }
    Ok(())
}

/// Step 3: the native unit, integration and doc tests of every workspace member.
///
/// Tests install nothing themselves; the two that need a tool beyond Rust (the BVH import
/// into Blender, the NumPy evaluation of the model JSON) get it here, and
/// `GAITWAVE_REQUIRE_BLENDER` and `GAITWAVE_REQUIRE_NUMPY` turn their "skipped: ... is
/// missing" into a failure.
///
/// Then the fuzz corpora replayed through their targets (`fuzz/tests/replay.rs`, 30 to 50 s):
/// the fuzz crate is outside the workspace (cargo-fuzz keeps its own), so `--workspace` does
/// not reach it; `--no-default-features` leaves libFuzzer out, which needs no nightly.
fn step_native_tests() -> Result {
    tools::ensure_blender()?;
    tools::ensure_numpy()?;
    run(Cmd::new("cargo")
        .args(["test", "--workspace"])
        .env("GAITWAVE_REQUIRE_BLENDER", "1")
        .env("GAITWAVE_REQUIRE_NUMPY", "1"))?;
    run(Cmd::new("cargo").args([
        "test",
        "--manifest-path",
        "fuzz/Cargo.toml",
        "--no-default-features",
        "--test",
        "replay",
    ]))
}

/// Step 4: the core's and the web package's tests compiled to wasm32 and run by
/// `wasm-bindgen-test-runner`.
///
/// Chromium is installed first so that suites configured with `run_in_browser` really run in
/// headless Chromium (through chromedriver). Should it still be missing,
/// `WASM_BINDGEN_TEST_ONLY_NODE=1` makes the runner *skip* browser-only suites (it says so in
/// the log) instead of aborting the whole run for want of a chromedriver.
fn step_wasm_tests() -> Result {
    tools::ensure_wasm_target()?;
    tools::ensure_wasm_bindgen()?;
    tools::ensure_chromium()?;
    // No `-q`: the runner rejects `--quiet` (docs/build.md, trap 5).
    // Chromium, started by chromedriver for the browser suites, leaves its profile folders
    // in the temporary directory; this one is inside target/, so nothing stays outside the
    // repository.
    let tmp = repo_root().join("target").join("tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut cmd = Cmd::new("cargo")
        .args([
            "test",
            "--target",
            WASM_TARGET,
            "-p",
            "gaitwave",
            "-p",
            "gaitwave-web",
        ])
        .env(
            "TMPDIR",
            tmp.to_str().expect("the repository path is UTF-8"),
        );
    if !tools::browser_present() {
        println!("    chromium/chromedriver missing: browser-only wasm suites are skipped");
        cmd = cmd.env("WASM_BINDGEN_TEST_ONLY_NODE", "1");
    }
    run(cmd)
}

/// Step 6: the package's declarations under `tsc --strict` (`tests/types/consumer.ts`, the
/// README's calls, a misspelt field refused) and against what the module returns
/// (`tests/types/shapes.test.mjs`), then the built package through its documented headless
/// API, in Node.
fn step_node_api() -> Result {
    ensure_typescript()?;
    run(Cmd::new("node").args(["tests/node_modules/typescript/bin/tsc", "-p", "tests/types"]))?;
    run(Cmd::new("node").args(["--test", "tests/types/"]))?;
    run(Cmd::new("node").args(["--test", "tests/node/"]))
}

/// `tests/node_modules` with the TypeScript that `tests/package-lock.json` locks:
/// [`tools::ensure_e2e_node_modules`] looks at @playwright/test's version only, so a folder
/// installed before (or with another) typescript gets `npm ci` once more.
fn ensure_typescript() -> Result {
    tools::ensure_e2e_node_modules()?;
    let version = |path: &str, key: &str| -> Option<String> {
        let text = std::fs::read_to_string(path).ok()?;
        let rest = &text[text.find(key)?..];
        let rest = rest[rest.find("\"version\"")? + "\"version\"".len()..].trim_start();
        let rest = rest.strip_prefix(':')?.trim_start().strip_prefix('"')?;
        Some(rest[..rest.find('"')?].to_string())
    };
    let wanted = version("tests/package-lock.json", "\"node_modules/typescript\"")
        .ok_or("tests/package-lock.json does not lock `typescript`")?;
    let installed = || version("tests/node_modules/typescript/package.json", "{");
    if installed().as_deref() != Some(wanted.as_str()) {
        run(Cmd::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1")
            .current_dir("tests"))?;
    }
    match installed() {
        Some(v) if v == wanted => Ok(()),
        _ => Err(format!(
            "`npm ci` in tests/ did not install typescript {wanted}"
        )),
    }
}

/// Step 7: the page in headless Chromium: `tests/e2e/*.spec.mjs` run by @playwright/test
/// (`tests/playwright.config.mjs`, whose `webServer` is `cargo xtask serve-only`). Its last
/// line is `N passed, N failed`; a failure exits non-zero.
fn step_browser_e2e() -> Result {
    tools::ensure_chromium()?;
    tools::ensure_e2e_node_modules()?;
    // Playwright's transform cache would otherwise sit in /tmp; node_modules is git-ignored.
    let cache = repo_root().join("tests/node_modules/.cache/playwright-transform");
    run(Cmd::new("node")
        .args(["node_modules/@playwright/test/cli.js", "test"])
        .env(
            "PLAYWRIGHT_TRANSFORM_CACHE_DIR",
            cache.to_str().expect("the repository path is UTF-8"),
        )
        .current_dir("tests"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(args: &[&str]) -> Vec<String> {
        args.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn port_defaults_to_8000() {
        assert_eq!(parse_port(&[]), Ok(8000));
    }

    #[test]
    fn port_in_both_spellings() {
        assert_eq!(parse_port(&strings(&["--port", "9001"])), Ok(9001));
        assert_eq!(parse_port(&strings(&["--port=9002"])), Ok(9002));
    }

    #[test]
    fn bad_port_is_an_error() {
        assert!(parse_port(&strings(&["--port", "http"])).is_err());
        assert!(parse_port(&strings(&["--port", "70000"])).is_err());
        assert!(parse_port(&strings(&["--verbose"])).is_err());
    }
}
