//! Running commands, and one `ensure_*` function per tool that a fresh machine lacks.
//!
//! Each `ensure_*` first checks cheaply whether the tool is already there and installs it only
//! when it is not, so the second run of `cargo xtask test` costs nothing here. Nothing asks for
//! input: CI runs with no stdin.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::{Result, WASM_TARGET};

/// The repository root: the parent of the xtask crate, wherever cargo was started from.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask/ sits inside the repository")
        .to_path_buf()
}

/// Sets up the process before any step runs (and before any thread exists, which is what
/// makes changing the environment sound).
///
/// - The working directory becomes the repository root, so every path below is relative to it.
/// - Cargo's `bin` directory goes first on `PATH`: a tool that `cargo install` just put there
///   must be found even on a machine whose `PATH` lacks it, and must win over an older copy
///   elsewhere.
/// - A set `RUSTFLAGS` is reported, because it silently replaces the wasm `+simd128` flag of
///   `.cargo/config.toml` (docs/build.md, trap 2).
pub fn prepare_environment() {
    std::env::set_current_dir(repo_root()).expect("the repository root is readable");
    let cargo_bin = cargo_home().join("bin");
    let mut path: Vec<PathBuf> = vec![cargo_bin.clone()];
    if let Some(old) = std::env::var_os("PATH") {
        path.extend(std::env::split_paths(&old).filter(|p| *p != cargo_bin));
    }
    let joined: OsString = std::env::join_paths(path).expect("PATH entries hold no ':'");
    std::env::set_var("PATH", joined);
    if std::env::var_os("RUSTFLAGS").is_some() {
        eprintln!(
            "xtask: warning: RUSTFLAGS is set; it replaces the rustflags of .cargo/config.toml \
             and drops +simd128 from the wasm build"
        );
    }
}

/// Cargo's home (`CARGO_HOME`, which rustup sets for the processes it starts, else `~/.cargo`).
fn cargo_home() -> PathBuf {
    if let Some(home) = std::env::var_os("CARGO_HOME") {
        return PathBuf::from(home);
    }
    let home = std::env::var_os("HOME").unwrap_or_else(|| "/root".into());
    PathBuf::from(home).join(".cargo")
}

/// A command line to run, kept printable so the log shows exactly what ran.
pub struct Cmd {
    program: String,
    args: Vec<String>,
    envs: Vec<(String, String)>,
    dir: Option<PathBuf>,
}

impl Cmd {
    /// A command running `program`, found on `PATH`.
    pub fn new(program: &str) -> Self {
        Cmd {
            program: program.to_string(),
            args: Vec::new(),
            envs: Vec::new(),
            dir: None,
        }
    }

    /// Appends arguments.
    pub fn args<I, S>(mut self, args: I) -> Self
    where
        I: IntoIterator<Item = S>,
        S: AsRef<str>,
    {
        self.args
            .extend(args.into_iter().map(|a| a.as_ref().to_string()));
        self
    }

    /// Sets one environment variable for this command only.
    pub fn env(mut self, key: &str, value: &str) -> Self {
        self.envs.push((key.to_string(), value.to_string()));
        self
    }

    /// Runs in `dir` (relative to the repository root) instead of the root itself.
    pub fn current_dir(mut self, dir: impl Into<PathBuf>) -> Self {
        self.dir = Some(dir.into());
        self
    }

    fn command(&self) -> Command {
        let mut command = Command::new(&self.program);
        command.args(&self.args);
        for (key, value) in &self.envs {
            command.env(key, value);
        }
        if let Some(dir) = &self.dir {
            command.current_dir(dir);
        }
        command
    }

    fn display(&self) -> String {
        let mut line = String::new();
        for (key, value) in &self.envs {
            line.push_str(&format!("{key}={value} "));
        }
        line.push_str(&self.program);
        for arg in &self.args {
            line.push(' ');
            line.push_str(arg);
        }
        if let Some(dir) = &self.dir {
            line.push_str(&format!("   (in {})", dir.display()));
        }
        line
    }
}

/// Runs a command with the terminal's stdout and stderr; a non-zero exit is an error.
pub fn run(cmd: Cmd) -> Result {
    println!("    $ {}", cmd.display());
    let status = cmd
        .command()
        .stdin(Stdio::null())
        .status()
        .map_err(|e| format!("could not start `{}`: {e}", cmd.display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{}` exited with {status}", cmd.display()))
    }
}

/// Runs a command quietly and returns its stdout, or `None` if it cannot start or fails.
/// Used for the "is it there already?" checks.
fn output_of(cmd: Cmd) -> Option<String> {
    let out = cmd
        .command()
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Ensures a rustup component (`rustfmt`, `clippy`) whose cargo subcommand is missing.
pub fn ensure_rustup_component(component: &str) -> Result {
    let subcommand = if component == "rustfmt" {
        "fmt"
    } else {
        component
    };
    if output_of(Cmd::new("cargo").args([subcommand, "--version"])).is_some() {
        return Ok(());
    }
    run(Cmd::new("rustup").args(["component", "add", component]))
}

/// Ensures the `wasm32-unknown-unknown` standard library (`rustup target add`).
pub fn ensure_wasm_target() -> Result {
    let installed = output_of(Cmd::new("rustup").args(["target", "list", "--installed"]))
        .ok_or("`rustup target list --installed` failed; is the toolchain from rustup?")?;
    if installed.lines().any(|line| line.trim() == WASM_TARGET) {
        return Ok(());
    }
    run(Cmd::new("rustup").args(["target", "add", WASM_TARGET]))
}

/// Ensures `wasm-bindgen` and `wasm-bindgen-test-runner` at exactly the version of the
/// `wasm-bindgen` crate in `Cargo.lock`: the CLI refuses modules made by any other version.
///
/// Installed without `--locked`: the CLI's own lock file names a crate version the registry
/// no longer has (docs/build.md, trap 1). Takes about 2.5 minutes, once per machine.
pub fn ensure_wasm_bindgen() -> Result {
    let lock = std::fs::read_to_string("Cargo.lock")
        .map_err(|e| format!("cannot read Cargo.lock: {e}"))?;
    let wanted = locked_version(&lock, "wasm-bindgen")
        .ok_or("Cargo.lock has no `wasm-bindgen` package; is the crate's dependency gone?")?;
    let have_cli = tool_version("wasm-bindgen");
    let have_runner = tool_version("wasm-bindgen-test-runner");
    if have_cli.as_deref() == Some(wanted.as_str()) && have_runner.as_deref() == Some(&wanted) {
        return Ok(());
    }
    println!(
        "    wasm-bindgen CLI {} (runner {}), Cargo.lock wants {wanted}: installing",
        have_cli.as_deref().unwrap_or("missing"),
        have_runner.as_deref().unwrap_or("missing"),
    );
    run(Cmd::new("cargo").args(["install", "wasm-bindgen-cli", "--version", &wanted]))
}

/// The version a `wasm-bindgen`-style tool prints (`wasm-bindgen 0.2.130` -> `0.2.130`).
fn tool_version(program: &str) -> Option<String> {
    let out = output_of(Cmd::new(program).args(["--version"]))?;
    parse_tool_version(&out)
}

/// The second word of the first line of a `--version` output.
fn parse_tool_version(output: &str) -> Option<String> {
    output
        .lines()
        .next()?
        .split_whitespace()
        .nth(1)
        .map(str::to_string)
}

/// The version of package `name` in a `Cargo.lock` (its `version` line follows its `name`).
///
/// Returns the first match; a lock file with two versions of the crate would be a broken
/// set-up anyway, since only one CLI version can match.
pub fn locked_version(lock: &str, name: &str) -> Option<String> {
    let wanted_name = format!("name = \"{name}\"");
    let mut lines = lock.lines().map(str::trim);
    while let Some(line) = lines.next() {
        if line == wanted_name {
            let version = lines.next()?;
            return version
                .strip_prefix("version = \"")?
                .strip_suffix('"')
                .map(str::to_string);
        }
    }
    None
}

/// Debian's Chromium, where its package puts it.
const CHROMIUM: &str = "/usr/bin/chromium";
/// Debian's ChromeDriver (used by wasm-bindgen-test-runner for browser wasm tests).
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Whether both Chromium and ChromeDriver are installed.
pub fn browser_present() -> bool {
    Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists()
}

/// Ensures Debian's `chromium` and `chromium-driver` (about 20 s when missing).
///
/// Playwright's own browser download is not an option: it reaches outside the registries.
pub fn ensure_chromium() -> Result {
    if browser_present() {
        return Ok(());
    }
    apt_install(&["--no-install-recommends", "chromium", "chromium-driver"])?;
    if browser_present() {
        Ok(())
    } else {
        Err(format!(
            "chromium installed, but {CHROMIUM} or {CHROMEDRIVER} is missing"
        ))
    }
}

/// Whether `blender` runs (`blender --version`).
pub fn blender_present() -> bool {
    output_of(Cmd::new("blender").args(["--version"])).is_some()
}

/// Ensures Debian's `blender` for the BVH import test (about 50 s and 400 MB when missing).
/// The test itself installs nothing; it fails when `GAITWAVE_REQUIRE_BLENDER` is set and
/// blender is missing, which is how `cargo xtask test` runs it.
pub fn ensure_blender() -> Result {
    if blender_present() {
        return Ok(());
    }
    apt_install(&["blender"])?;
    if blender_present() {
        Ok(())
    } else {
        Err("blender installed, but `blender --version` fails".into())
    }
}

/// Whether `python3` imports numpy.
pub fn numpy_present() -> bool {
    output_of(Cmd::new("python3").args(["-c", "import numpy"])).is_some()
}

/// Ensures numpy for the `python3` on `PATH` (`python3 -m pip install numpy`, from PyPI,
/// about 10 s when missing), for the test that evaluates the model JSON with the NumPy
/// snippet of docs/model-json.md. The test itself installs nothing; it fails when
/// `GAITWAVE_REQUIRE_NUMPY` is set and numpy is missing, which is how `cargo xtask test` runs
/// it.
///
/// pip rather than Debian's `python3-numpy`: the `python3` first on `PATH` may not be
/// Debian's (a pyenv one here), and only its own pip installs where it looks.
pub fn ensure_numpy() -> Result {
    if numpy_present() {
        return Ok(());
    }
    run(Cmd::new("python3").args([
        "-m",
        "pip",
        "install",
        "--disable-pip-version-check",
        "--no-input",
        "numpy",
    ]))?;
    if numpy_present() {
        Ok(())
    } else {
        Err("numpy installed, but `python3 -c \"import numpy\"` fails".into())
    }
}

/// `apt-get install -y <args>` (package names, and options such as
/// `--no-install-recommends`), as root or through password-less
/// `sudo`. `apt-get update` runs only when the install fails without it: a fresh image's
/// package lists may be stale, but refreshing them costs time on every machine where they
/// are not.
fn apt_install(args: &[&str]) -> Result {
    let apt = |args: &[&str]| {
        let base = if is_root() {
            Cmd::new("apt-get")
        } else {
            Cmd::new("sudo").args(["-n", "apt-get"])
        };
        base.args(args).env("DEBIAN_FRONTEND", "noninteractive")
    };
    let mut install = vec!["install", "-y"];
    install.extend_from_slice(args);
    if run(apt(&install)).is_err() {
        println!("    install failed; refreshing the package lists and trying again");
        run(apt(&["update"]))?;
        run(apt(&install))?;
    }
    Ok(())
}

/// Whether this process runs as root (then `apt-get` needs no `sudo`).
fn is_root() -> bool {
    output_of(Cmd::new("id").args(["-u"])).is_some_and(|uid| uid.trim() == "0")
}

/// Ensures `tests/node_modules` (@playwright/test, from the npm registry only) at the version
/// `tests/package-lock.json` locks; `npm ci` installs exactly what the lock file records.
///
/// `PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1`: the tests drive Debian's Chromium, and Playwright's
/// own browser download reaches outside the registries. Node.js and npm come with the machine.
pub fn ensure_e2e_node_modules() -> Result {
    let lock = std::fs::read_to_string("tests/package-lock.json")
        .map_err(|e| format!("cannot read tests/package-lock.json: {e}"))?;
    let wanted = npm_locked_version(&lock, "@playwright/test")
        .ok_or("tests/package-lock.json does not lock `@playwright/test`")?;
    let installed = || {
        std::fs::read_to_string("tests/node_modules/@playwright/test/package.json")
            .ok()
            .and_then(|json| json_string_field(&json, "version"))
    };
    if installed().as_deref() == Some(wanted.as_str()) {
        return Ok(());
    }
    if output_of(Cmd::new("node").args(["--version"])).is_none() {
        return Err("Node.js (`node`) is not on PATH; the browser tests need Node 20".into());
    }
    run(Cmd::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1")
        .current_dir("tests"))?;
    if installed().as_deref() == Some(wanted.as_str()) {
        Ok(())
    } else {
        Err(format!(
            "`npm ci` in tests/ did not install @playwright/test {wanted}"
        ))
    }
}

/// Where `wasm-opt` comes from: the npm package `binaryen`, pinned by this folder's
/// `package-lock.json` (Debian's binaryen 108 makes modules that fail to instantiate,
/// docs/build.md trap 3).
pub const BINARYEN_DIR: &str = "xtask/binaryen";

/// Whether this run is CI's (`CI` set to anything but `false` or `0`): there a missing tool
/// that a developer may do without is an error.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0")
}

/// binaryen's `wasm-opt`, as installed under [`BINARYEN_DIR`].
pub struct WasmOpt {
    /// The `bin/wasm-opt` script of the npm package (run as `node <script>`).
    pub script: PathBuf,
    /// The installed `binaryen` version (`132.0.0`).
    pub version: String,
}

impl WasmOpt {
    /// A command running this wasm-opt.
    pub fn cmd(&self) -> Cmd {
        Cmd::new("node").args([self.script.to_str().expect("the path is ASCII")])
    }
}

/// Ensures `xtask/binaryen/node_modules` (`npm ci` from its lock file, about 3 s and 100 MB;
/// skipped when the installed `binaryen` has the locked version) and returns its `wasm-opt`,
/// or why it cannot be had.
///
/// `Err` means that wasm-opt is unavailable; the caller decides whether that is fatal.
pub fn ensure_wasm_opt() -> Result<WasmOpt> {
    let lock_path = Path::new(BINARYEN_DIR).join("package-lock.json");
    let lock = std::fs::read_to_string(&lock_path)
        .map_err(|e| format!("cannot read {}: {e}", lock_path.display()))?;
    let wanted = npm_locked_version(&lock, "binaryen")
        .ok_or_else(|| format!("{} does not lock `binaryen`", lock_path.display()))?;
    let package = Path::new(BINARYEN_DIR).join("node_modules/binaryen");
    let installed = || {
        std::fs::read_to_string(package.join("package.json"))
            .ok()
            .and_then(|json| json_string_field(&json, "version"))
    };
    if output_of(Cmd::new("node").args(["--version"])).is_none() {
        return Err("Node.js (`node`) is not on PATH; wasm-opt (npm `binaryen`) runs in it".into());
    }
    if installed().as_deref() != Some(wanted.as_str()) {
        println!(
            "    binaryen (wasm-opt) {}, {} wants {wanted}: installing",
            installed().as_deref().unwrap_or("missing"),
            lock_path.display()
        );
        run(Cmd::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(BINARYEN_DIR))?;
        if installed().as_deref() != Some(wanted.as_str()) {
            return Err(format!(
                "`npm ci` in {BINARYEN_DIR} did not install binaryen {wanted}"
            ));
        }
    }
    Ok(WasmOpt {
        script: package.join("bin/wasm-opt"),
        version: wanted,
    })
}

/// The version of `name` in an npm `package-lock.json` (lockfile version 2 or 3): the
/// `"version"` that follows the `"node_modules/<name>"` key.
fn npm_locked_version(lock: &str, name: &str) -> Option<String> {
    let key = format!("\"node_modules/{name}\"");
    let at = lock.find(&key)? + key.len();
    json_string_field(&lock[at..], "version")
}

/// The first `"field": "value"` string in `json` (enough for npm's flat version fields).
fn json_string_field(json: &str, field: &str) -> Option<String> {
    let key = format!("\"{field}\"");
    let rest = &json[json.find(&key)? + key.len()..];
    let rest = rest.trim_start().strip_prefix(':')?.trim_start();
    let rest = rest.strip_prefix('"')?;
    Some(rest[..rest.find('"')?].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    const LOCK: &str = r#"
[[package]]
name = "wasm-bindgen-backend"
version = "0.2.999"

[[package]]
name = "wasm-bindgen"
version = "0.2.130"
source = "registry+https://github.com/rust-lang/crates.io-index"
"#;

    #[test]
    fn finds_the_exact_package_not_a_prefix() {
        assert_eq!(
            locked_version(LOCK, "wasm-bindgen").as_deref(),
            Some("0.2.130")
        );
        assert_eq!(
            locked_version(LOCK, "wasm-bindgen-backend").as_deref(),
            Some("0.2.999")
        );
        assert_eq!(locked_version(LOCK, "js-sys"), None);
    }

    #[test]
    fn the_workspace_lock_names_wasm_bindgen() {
        let lock = std::fs::read_to_string(repo_root().join("Cargo.lock")).unwrap();
        assert!(locked_version(&lock, "wasm-bindgen").is_some());
    }

    #[test]
    fn reads_cli_versions() {
        assert_eq!(
            parse_tool_version("wasm-bindgen 0.2.130\n").as_deref(),
            Some("0.2.130")
        );
        assert_eq!(
            parse_tool_version("wasm-bindgen-test-runner 0.2.130").as_deref(),
            Some("0.2.130")
        );
        assert_eq!(parse_tool_version(""), None);
    }

    #[test]
    fn reads_npm_lock_versions() {
        let lock = r#"{ "packages": { "": { "devDependencies": { "binaryen": "132.0.0" } },
            "node_modules/binaryen": { "version": "132.0.0", "dev": true } } }"#;
        assert_eq!(
            npm_locked_version(lock, "binaryen").as_deref(),
            Some("132.0.0")
        );
        assert_eq!(npm_locked_version(lock, "playwright-core"), None);
    }

    #[test]
    fn the_e2e_lock_pins_playwright_test() {
        let lock = std::fs::read_to_string(repo_root().join("tests/package-lock.json")).unwrap();
        let version = npm_locked_version(&lock, "@playwright/test").unwrap();
        assert!(version.starts_with("1."), "{version}");
    }

    #[test]
    fn the_binaryen_lock_pins_binaryen() {
        let path = repo_root().join(BINARYEN_DIR).join("package-lock.json");
        let lock = std::fs::read_to_string(path).unwrap();
        let version = npm_locked_version(&lock, "binaryen").unwrap();
        assert!(version.starts_with("132."), "{version}");
    }
}
