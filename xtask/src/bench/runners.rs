//! What the peers' runners need (fft.js, NumPy and SciPy), and running a runner.

use std::path::Path;
use std::process::{Command, Stdio};

use super::BENCH_DIR;
use crate::tools::{run, Cmd};
use crate::Result;

/// `bench/node_modules` (fft.js) from `bench/package-lock.json`.
pub(super) fn ensure_bench_node_modules() -> Result {
    if Path::new("bench/node_modules/fft.js/package.json").exists() {
        println!("    bench/node_modules: present");
        return Ok(());
    }
    run(Cmd::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir("bench"))
}

/// A Python that imports NumPy and SciPy: `python3` if it does, else a venv under
/// `target/bench/venv` with both installed by pip.
pub(super) fn ensure_numpy_scipy() -> Result<String> {
    let imports = |python: &str| {
        Command::new(python)
            .args(["-c", "import numpy, scipy.interpolate"])
            .stdin(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    };
    if imports("python3") {
        println!("    python3 imports numpy and scipy");
        return Ok("python3".into());
    }
    let venv = Path::new(BENCH_DIR).join("venv");
    let python = venv.join("bin").join("python");
    let python = python.to_str().expect("the path is ASCII").to_string();
    if !imports(&python) {
        run(Cmd::new("python3").args(["-m", "venv", venv.to_str().expect("ASCII")]))?;
        run(Cmd::new(&python).args(["-m", "pip", "install", "--quiet", "numpy", "scipy"]))?;
    }
    Ok(python)
}

/// Runs `program args` with stderr on the terminal, echoing and returning its stdout lines.
pub(super) fn capture(program: &str, args: &[&str]) -> Result<Vec<String>> {
    println!("    $ {program} {}", args.join(" "));
    let out = Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("could not start `{program}`: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    for line in text.lines() {
        println!("    {line}");
    }
    if !out.status.success() {
        return Err(format!(
            "`{program} {}` exited with {}",
            args.join(" "),
            out.status
        ));
    }
    Ok(text.lines().map(str::to_string).collect())
}
