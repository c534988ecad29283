//! `cargo xtask bench`: every figure of issue 7 in one command, printed as medians.
//!
//! 1. Writes the seeded inputs into `target/bench/` ([`inputs::write_inputs`]): `signals16.csv`, a
//!    signals CSV of 16 columns over 150 frames (12 joint angles and 4 root translations, each
//!    a bias plus four harmonics of a 30-frame stride plus Gaussian noise), and `horse4.csv`, a
//!    wide positions CSV with the DLC_Horse point names (four legs of four points, by forward
//!    kinematics of harmonic segment angles), for the rig. Same seed, same bytes, every run.
//! 2. Builds the wasm package (`www/pkg`, simd128, as `cargo xtask build`), its scalar twin
//!    (`target/bench/pkg-scalar`: `-C target-feature=-simd128` appended by `--config`, then
//!    the same wasm-opt as `www/pkg` without `--enable-simd`; the crate still enables
//!    rustfft's `wasm_simd` feature, which no cargo flag can remove), and
//!    `bench/wasm-fft` three ways (simd128 + `wasm_simd`; scalar; `wasm_simd` without simd128).
//! 3. Installs what the runners lack: `bench/node_modules` (`npm ci`: fft.js) and NumPy/SciPy
//!    (into a venv under `target/bench/venv` when `python3` cannot import them).
//! 4. Runs the native example (`crate/web/examples/bench.rs`), `bench/wasm.mjs` in Node,
//!    `bench/scipy_pipeline.py` (the thesis pipeline) and `bench/scipy_closed_form.py` (the
//!    same closed-form work as `analyze`, batched), `bench/bigfile.mjs` (the 100,000-frame
//!    file through the API in Node) and `bench/page.mjs` (headless Chromium against this
//!    xtask's own server: cold first chart against the bare fetch and compile, and the same
//!    large file in the page's worker), one after the other, and prints the table with the
//!    ratios and the targets; the same table goes to `target/bench/results.md`.
//!
//! Nothing here asserts a time: figures are reported, never tested.

//!
//! The parts: [`inputs`] (the seeded files), [`builds`] (the scalar twin, `bench/wasm-fft`),
//! [`runners`] (the peers' dependencies, running a runner), [`report`](mod@report) (the table).

mod builds;
mod inputs;
mod report;
mod runners;

use std::path::PathBuf;
use std::time::Instant;

use builds::{build_fft_modules, build_scalar_package};
use inputs::write_inputs;
use report::{report, Results};
use runners::{capture, ensure_bench_node_modules, ensure_numpy_scipy};

use crate::Result;

/// Where the inputs, builds and results of the benchmark go.
const BENCH_DIR: &str = "target/bench";
/// The target directory of the builds without simd128 (kept apart so that neither build
/// invalidates the other's cache).
const SCALAR_TARGET_DIR: &str = "target/bench/scalar-target";
/// Appended to `.cargo/config.toml`'s wasm rustflags (arrays join): the last flag wins.
const NO_SIMD: &str =
    "target.wasm32-unknown-unknown.rustflags=[\"-C\",\"target-feature=-simd128\"]";
/// The seed of the generated inputs.
const SEED: u64 = 20131;

/// `cargo xtask bench`.
pub fn bench() -> Result {
    let started = Instant::now();
    let dir = PathBuf::from(BENCH_DIR);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {BENCH_DIR}: {e}"))?;
    println!("\n==> inputs (seed {SEED})");
    let (signals, horse) = write_inputs(&dir)?;

    println!("\n==> builds");
    crate::build_wasm_package()?;
    build_scalar_package()?;
    build_fft_modules()?;

    println!("\n==> runners' dependencies");
    ensure_bench_node_modules()?;
    let python = ensure_numpy_scipy()?;
    crate::tools::ensure_chromium()?;
    crate::tools::ensure_e2e_node_modules()?;

    let mut lines = Vec::new();
    println!("\n==> native (crate/web/examples/bench.rs)");
    lines.extend(capture(
        "cargo",
        &[
            "run",
            "--release",
            "-q",
            "-p",
            "gaitwave-web",
            "--example",
            "bench",
            "--",
            &signals,
            &horse,
        ],
    )?);
    println!("\n==> wasm in Node (bench/wasm.mjs)");
    lines.extend(capture(
        "node",
        &["bench/wasm.mjs", &signals, &horse, BENCH_DIR],
    )?);
    println!("\n==> NumPy/SciPy (bench/scipy_pipeline.py)");
    lines.extend(capture(&python, &["bench/scipy_pipeline.py", &signals])?);
    println!("\n==> NumPy/SciPy, the closed form (bench/scipy_closed_form.py)");
    lines.extend(capture(&python, &["bench/scipy_closed_form.py", &signals])?);
    println!("\n==> the 100,000-frame file through the API in Node (bench/bigfile.mjs)");
    lines.extend(capture("node", &["bench/bigfile.mjs"])?);
    println!("\n==> the page in headless Chromium (bench/page.mjs)");
    let listener = std::net::TcpListener::bind("127.0.0.1:0")
        .map_err(|e| format!("cannot listen on 127.0.0.1: {e}"))?;
    let url = format!(
        "http://{}/",
        listener.local_addr().map_err(|e| e.to_string())?
    );
    let www = crate::tools::repo_root().join("www");
    // The page's server, as `cargo xtask serve` runs it (precompressed copies included),
    // without a line per request; it ends with this process.
    std::thread::spawn(move || crate::server::serve_on(listener, www, false));
    lines.extend(capture("node", &["bench/page.mjs", &url])?);

    let results = Results::parse(&lines);
    let report = report(&results, started.elapsed().as_secs_f64());
    println!("\n{report}");
    let path = dir.join("results.md");
    std::fs::write(&path, &report).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("(also in {})", path.display());
    Ok(())
}
