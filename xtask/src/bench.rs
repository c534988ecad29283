//! `cargo xtask bench`: every figure of issue 7 in one command, printed as medians.
//!
//! 1. Writes the seeded inputs into `target/bench/` ([`write_inputs`]): `signals16.csv`, a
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

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use crate::tools::{run, Cmd};
use crate::{Result, WASM_TARGET};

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

/// A small seeded generator (SplitMix64), so the inputs need no crate and never change.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Standard normal (Box-Muller).
    fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// Frames in each input, and the stride they repeat at.
const FRAMES: usize = 150;
const STRIDE: usize = 30;

/// A bias plus four stride harmonics with seeded amplitudes and phases.
struct Harmonics {
    bias: f64,
    terms: Vec<(f64, f64)>,
}

impl Harmonics {
    fn new(rng: &mut Rng, bias: f64, first: f64) -> Self {
        let terms = (1..=4)
            .map(|h| {
                let a = first * rng.range(0.6, 1.0) / (h * h) as f64;
                (a, rng.range(-std::f64::consts::PI, std::f64::consts::PI))
            })
            .collect();
        Harmonics { bias, terms }
    }

    /// The value at `frame` (fractional frames allowed).
    fn at(&self, frame: f64) -> f64 {
        let w = std::f64::consts::TAU * frame / STRIDE as f64;
        self.bias
            + self
                .terms
                .iter()
                .enumerate()
                .map(|(i, (a, p))| a * ((i + 1) as f64 * w + p).cos())
                .sum::<f64>()
    }
}

/// Writes both inputs and returns their paths (relative to the repository root).
fn write_inputs(dir: &Path) -> Result<(String, String)> {
    let mut rng = Rng(SEED);
    let signals = signals_csv(&mut rng);
    let horse = horse_csv(&mut rng);
    let write = |name: &str, text: &str| -> Result<String> {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("    wrote {} ({} bytes)", path.display(), text.len());
        Ok(path.to_str().expect("the path is ASCII").to_string())
    };
    Ok((
        write("signals16.csv", &signals)?,
        write("horse4.csv", &horse)?,
    ))
}

/// The 16-signal animal: 12 angles (degrees) and 4 root translations (`_px`), 150 frames.
fn signals_csv(rng: &mut Rng) -> String {
    let mut names = Vec::new();
    let mut series = Vec::new();
    for leg in ["fl", "fr", "rl", "rr"] {
        for joint in ["root", "mid", "low"] {
            names.push(format!("{leg}_{joint}_angle"));
            let bias = rng.range(90.0, 200.0);
            let first = rng.range(8.0, 30.0);
            series.push((Harmonics::new(rng, bias, first), 0.3));
        }
    }
    for root in ["front", "rear"] {
        for axis in ["dx", "dy"] {
            names.push(format!("{root}_root_{axis}_px"));
            let bias = rng.range(-200.0, 200.0);
            let first = rng.range(3.0, 12.0);
            series.push((Harmonics::new(rng, bias, first), 0.5));
        }
    }
    let mut out = String::from(
        "# gaitwave benchmark input: 16 signals, 150 frames, stride 30 (cargo xtask bench)\n",
    );
    out.push_str("frame,");
    out.push_str(&names.join(","));
    out.push('\n');
    for f in 0..FRAMES {
        let _ = write!(out, "{f}");
        for (h, noise) in &series {
            let _ = write!(out, ",{:.6}", h.at(f as f64) + noise * rng.normal());
        }
        out.push('\n');
    }
    out
}

/// Four legs with the DLC_Horse point names: withers and hip roots, three segments each, in
/// image coordinates (y down), walking towards +x; right legs half a stride behind the left.
fn horse_csv(rng: &mut Rng) -> String {
    let legs: [(&str, [&str; 3], bool, bool); 4] = [
        (
            "Withers",
            ["LeftKnee", "LeftFrontFetlock", "LeftFrontHoof"],
            true,
            true,
        ),
        (
            "Withers",
            ["RightKnee", "RightFrontFetlock", "RightFrontHoof"],
            true,
            false,
        ),
        (
            "Hip",
            ["LeftHock", "LeftHindFetlock", "LeftHindHoof"],
            false,
            true,
        ),
        (
            "Hip",
            ["RightHock", "RightHindFetlock", "RightHindHoof"],
            false,
            false,
        ),
    ];
    let segment_px = [[160.0, 110.0, 60.0], [170.0, 120.0, 55.0]];
    // Swing of each segment from the vertical (degrees), per front/rear and segment.
    let swing: Vec<Vec<Harmonics>> = (0..2)
        .map(|_| {
            (0..3)
                .map(|s| {
                    let first = rng.range(10.0, 25.0);
                    Harmonics::new(rng, [8.0, -4.0, 12.0][s], first)
                })
                .collect()
        })
        .collect();
    let mut header = vec!["frame".to_string()];
    for p in ["Withers", "Hip"]
        .into_iter()
        .chain(legs.iter().flat_map(|l| l.1))
    {
        header.push(format!("{p}_x"));
        header.push(format!("{p}_y"));
    }
    let mut out = header.join(",");
    out.push('\n');
    let speed_px_per_frame = 6.0;
    for f in 0..FRAMES {
        let body_x = 200.0 + speed_px_per_frame * f as f64;
        let bob = 4.0 * (std::f64::consts::TAU * 2.0 * f as f64 / STRIDE as f64).cos();
        let withers = [body_x + 450.0, 300.0 + bob];
        let hip = [body_x, 310.0 + bob];
        let mut row = vec![f as f64, withers[0], withers[1], hip[0], hip[1]];
        for (_, points, front, left) in &legs {
            let i = usize::from(!*front);
            let mut p = if *front { withers } else { hip };
            let lag = if *left { 0.0 } else { STRIDE as f64 / 2.0 };
            let mut angle = 0.0f64;
            for s in 0..points.len() {
                angle += swing[i][s].at(f as f64 - lag).to_radians();
                p = [
                    p[0] + segment_px[i][s] * angle.sin(),
                    p[1] + segment_px[i][s] * angle.cos(),
                ];
                row.push(p[0]);
                row.push(p[1]);
            }
        }
        let cells: Vec<String> = row
            .iter()
            .enumerate()
            .map(|(j, v)| {
                if j == 0 {
                    format!("{v}")
                } else {
                    format!("{:.3}", v + 0.4 * rng.normal())
                }
            })
            .collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// The scalar twin of the package: the same crate without simd128, bindings in
/// `target/bench/pkg-scalar`.
fn build_scalar_package() -> Result {
    run(Cmd::new("cargo").args([
        "build",
        "--release",
        "--target",
        WASM_TARGET,
        "-p",
        "gaitwave-web",
        "--target-dir",
        SCALAR_TARGET_DIR,
        "--config",
        NO_SIMD,
    ]))?;
    bindgen(
        &Path::new(SCALAR_TARGET_DIR)
            .join(WASM_TARGET)
            .join("release")
            .join("gaitwave_web.wasm"),
        "pkg-scalar",
        "gaitwave",
    )?;
    // The same wasm-opt as the shipped package, so that the two compare like for like; SIMD
    // stays disabled for it (binaryen must not bring any in).
    let args: Vec<&str> = crate::WASM_OPT_ARGS
        .iter()
        .copied()
        .filter(|a| *a != "--enable-simd")
        .collect();
    crate::optimise_wasm(
        crate::wasm_opt_or_warn()?.as_ref(),
        &args,
        &Path::new(BENCH_DIR)
            .join("pkg-scalar")
            .join("gaitwave_bg.wasm"),
        Path::new("target/wasm-opt/gaitwave-scalar"),
    )
}

/// `bench/wasm-fft` as simd128 + rustfft `wasm_simd`, scalar, and `wasm_simd` alone.
fn build_fft_modules() -> Result {
    let builds: [(&str, bool, bool); 3] = [
        ("fft-simd", true, true),
        ("fft-scalar", false, false),
        ("fft-feature-only", false, true),
    ];
    for (out, simd128, feature) in builds {
        let mut cmd = Cmd::new("cargo").args([
            "build",
            "--release",
            "--target",
            WASM_TARGET,
            "-p",
            "wasm-fft",
        ]);
        if feature {
            cmd = cmd.args(["--features", "simd"]);
        }
        let target_dir = if simd128 { "target" } else { SCALAR_TARGET_DIR };
        if !simd128 {
            cmd = cmd.args(["--target-dir", SCALAR_TARGET_DIR, "--config", NO_SIMD]);
        }
        run(cmd)?;
        bindgen(
            &Path::new(target_dir)
                .join(WASM_TARGET)
                .join("release")
                .join("wasm_fft.wasm"),
            out,
            "wasm_fft",
        )?;
    }
    Ok(())
}

/// `wasm-bindgen --target web` of `wasm` into `target/bench/<out>/<name>.js`.
fn bindgen(wasm: &Path, out: &str, name: &str) -> Result {
    let out_dir = Path::new(BENCH_DIR).join(out);
    run(Cmd::new("wasm-bindgen").args([
        "--target",
        "web",
        "--out-dir",
        out_dir.to_str().expect("the path is ASCII"),
        "--out-name",
        name,
        wasm.to_str().expect("the path is ASCII"),
    ]))
}

/// `bench/node_modules` (fft.js) from `bench/package-lock.json`.
fn ensure_bench_node_modules() -> Result {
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
fn ensure_numpy_scipy() -> Result<String> {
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
fn capture(program: &str, args: &[&str]) -> Result<Vec<String>> {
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

/// One figure a runner printed.
#[derive(Debug, Clone)]
struct Figure {
    value: f64,
    unit: String,
    runs: usize,
    batch: usize,
    what: String,
}

/// Every `RESULT` line, by id, and the other lines (`CHECK`, `INFO`).
#[derive(Debug, Default)]
struct Results {
    figures: Vec<(String, Figure)>,
    checks: Vec<String>,
    infos: Vec<String>,
}

impl Results {
    fn parse(lines: &[String]) -> Results {
        let mut r = Results::default();
        for line in lines {
            let cells: Vec<&str> = line.split('\t').collect();
            match cells.as_slice() {
                ["RESULT", id, value, unit, runs, batch, what] => {
                    if let (Ok(value), Ok(runs), Ok(batch)) =
                        (value.parse(), runs.parse(), batch.parse())
                    {
                        r.figures.push((
                            id.to_string(),
                            Figure {
                                value,
                                unit: unit.to_string(),
                                runs,
                                batch,
                                what: what.to_string(),
                            },
                        ));
                    }
                }
                ["CHECK", ..] => r.checks.push(cells[1..].join(" ")),
                ["INFO", ..] => r.infos.push(cells[1..].join(" ")),
                _ => {}
            }
        }
        r
    }

    fn get(&self, id: &str) -> Option<&Figure> {
        self.figures.iter().find(|(i, _)| i == id).map(|(_, f)| f)
    }

    fn value(&self, id: &str) -> Option<f64> {
        self.get(id).map(|f| f.value)
    }
}

/// A time in microseconds, in the unit that reads best.
fn time(us: f64) -> String {
    if us >= 1000.0 {
        format!("{:.2} ms", us / 1000.0)
    } else {
        format!("{us:.1} us")
    }
}

/// The markdown report: the figures, the ratios and the targets of issue 7.
fn report(r: &Results, seconds: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Figures (medians)\n");
    let _ = writeln!(s, "| id | median | runs x batch | what |");
    let _ = writeln!(s, "| --- | ---: | ---: | --- |");
    for (id, f) in &r.figures {
        let shown = match f.unit.as_str() {
            "us" => time(f.value),
            "bytes" => format!("{:.1} KB", f.value / 1000.0),
            other => format!("{} {other}", f.value),
        };
        let _ = writeln!(
            s,
            "| `{id}` | {shown} | {} x {} | {} |",
            f.runs, f.batch, f.what
        );
    }
    let ratio = |a: &str, b: &str| match (r.value(a), r.value(b)) {
        (Some(x), Some(y)) if y > 0.0 => Some(x / y),
        _ => None,
    };
    let show = |x: Option<f64>| x.map_or("n/a".to_string(), |v| format!("{v:.2}x"));
    let _ = writeln!(s, "\n## Ratios\n");
    let ratios = [
        (
            "analyze: SciPy / wasm simd128",
            "scipy.analyze",
            "wasm.analyze",
        ),
        (
            "analyze: SciPy closed form / wasm simd128",
            "scipy_closed.analyze",
            "wasm.analyze",
        ),
        (
            "first chart / bare fetch and compile (Chromium, cold)",
            "page.first_chart",
            "page.bare_compile",
        ),
        (
            "100,000 frames: page worker / API in Node",
            "page.bigfile_worker",
            "api.bigfile",
        ),
        (
            "analyze: wasm simd128 / native",
            "wasm.analyze",
            "native.analyze",
        ),
        (
            "analyze: wasm scalar / wasm simd128",
            "wasm_scalar.analyze",
            "wasm.analyze",
        ),
        ("FFT: fft.js / wasm simd128", "fftjs.fft", "wasm.fft"),
        ("FFT: wasm simd128 / native", "wasm.fft", "native.fft"),
        (
            "FFT: realfft / gaitwave::fft, wasm simd128",
            "wasm.realfft",
            "wasm.fft",
        ),
        (
            "FFT: realfft / gaitwave::fft, native",
            "native.realfft",
            "native.fft",
        ),
        (
            "FFT: wasm scalar / wasm simd128",
            "wasm_scalar.fft",
            "wasm.fft",
        ),
        (
            "FFT: wasm_simd without simd128 / scalar",
            "wasm_feature_only.fft",
            "wasm_scalar.fft",
        ),
        (
            "FFT: numpy.fft.rfft / wasm simd128",
            "numpy.fft",
            "wasm.fft",
        ),
        ("pose: wasm / native Walk::pose", "wasm.pose", "native.pose"),
    ];
    for (label, a, b) in ratios {
        let _ = writeln!(s, "- {label}: {}", show(ratio(a, b)));
    }
    let _ = writeln!(s, "\n## Targets of issue 7 (wasm in Node)\n");
    let verdict = |ok: Option<bool>| match ok {
        Some(true) => "met",
        Some(false) => "MISSED",
        None => "not measured",
    };
    let analyze = r.value("wasm.analyze");
    let speedup = ratio("scipy.analyze", "wasm.analyze");
    let _ = writeln!(
        s,
        "- analyze <= 3 ms: {} ({})",
        verdict(analyze.map(|v| v <= 3000.0)),
        analyze.map_or("n/a".into(), time)
    );
    let _ = writeln!(
        s,
        "- analyze >= 7x faster than SciPy: {} ({})",
        verdict(speedup.map(|v| v >= 7.0)),
        show(speedup)
    );
    let vs_fftjs = ratio("fftjs.fft", "wasm.fft");
    let vs_native = ratio("wasm.fft", "native.fft");
    let _ = writeln!(
        s,
        "- FFT simd128 >= 3.5x faster than fft.js: {} ({})",
        verdict(vs_fftjs.map(|v| v >= 3.5)),
        show(vs_fftjs)
    );
    let _ = writeln!(
        s,
        "- FFT simd128 within 1.5x of native: {} ({})",
        verdict(vs_native.map(|v| v <= 1.5)),
        show(vs_native)
    );
    let k = r.value("wasm.k_change");
    let _ = writeln!(
        s,
        "- one K change <= 2 ms including the redraw: {} without the redraw ({}; the canvas redraw is not measured in Node)",
        verdict(k.map(|v| v <= 2000.0)),
        k.map_or("n/a".into(), time)
    );
    let gz = r.value("size.wasm.gzip");
    let _ = writeln!(
        s,
        "- wasm <= 300 KB gzipped: {} ({})",
        verdict(gz.map(|v| v <= 300_000.0)),
        gz.map_or("n/a".into(), |v| format!("{:.1} KB", v / 1000.0))
    );
    let _ = writeln!(s, "\n## Targets of issue 16\n");
    let closed = ratio("scipy_closed.analyze", "wasm.analyze");
    let _ = writeln!(
        s,
        "- analyze >= 3x faster than SciPy's same closed-form work: {} ({}; against the full SciPy pipeline {})",
        verdict(closed.map(|v| v >= 3.0)),
        show(closed),
        show(speedup)
    );
    let load = ratio("page.first_chart", "page.bare_compile");
    let longest = r.value("page.load_longest_task");
    let _ = writeln!(
        s,
        "- first chart <= 1.3x the bare fetch and compile: {} ({}: {} against {}); no task over 50 ms during load: {} (longest {})",
        verdict(load.map(|v| v <= 1.3)),
        show(load),
        r.value("page.first_chart").map_or("n/a".into(), time),
        r.value("page.bare_compile").map_or("n/a".into(), time),
        verdict(longest.map(|v| v <= 50_000.0)),
        longest.map_or("n/a".into(), time)
    );
    let _ = writeln!(
        s,
        "- wasm <= 300 KB gzipped: {} ({})",
        verdict(gz.map(|v| v <= 300_000.0)),
        gz.map_or("n/a".into(), |v| format!("{:.1} KB", v / 1000.0))
    );
    let big = ratio("page.bigfile_worker", "api.bigfile");
    let api = r.value("api.bigfile");
    let big_task = r.value("page.bigfile_longest_task");
    let _ = writeln!(
        s,
        "- 100,000 frames in the page's worker within 1.2x of the API in Node: {} ({}); the API <= 0.5 s: {} ({}); no main-thread task over 50 ms: {} (longest {})",
        verdict(big.map(|v| v <= 1.2)),
        show(big),
        verdict(api.map(|v| v <= 500_000.0)),
        api.map_or("n/a".into(), time),
        verdict(big_task.map(|v| v <= 50_000.0)),
        big_task.map_or("n/a".into(), time)
    );
    let _ = writeln!(s, "\n## Checks and versions\n");
    for c in &r.checks {
        let _ = writeln!(s, "- {c}");
    }
    for i in &r.infos {
        let _ = writeln!(s, "- {i}");
    }
    let _ = writeln!(s, "\n`cargo xtask bench` took {seconds:.0} s.");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_are_seeded_and_shaped() {
        let a = signals_csv(&mut Rng(SEED));
        let b = signals_csv(&mut Rng(SEED));
        assert_eq!(a, b);
        let rows: Vec<&str> = a.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(rows.len(), 1 + FRAMES);
        assert_eq!(rows[0].split(',').count(), 17);
        let h = horse_csv(&mut Rng(SEED));
        let header = h.lines().next().unwrap();
        assert_eq!(header.split(',').count(), 1 + 2 * 14);
    }

    #[test]
    fn results_parse_and_ratio() {
        let lines: Vec<String> = [
            "RESULT\twasm.analyze\t2500.0\tus\t31\t1\tx",
            "RESULT\tscipy.analyze\t25000.0\tus\t21\t1\ty",
            "CHECK\ta\t1",
            "noise",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let r = Results::parse(&lines);
        assert_eq!(r.value("wasm.analyze"), Some(2500.0));
        assert_eq!(r.checks.len(), 1);
        let text = report(&r, 1.0);
        assert!(text.contains("analyze >= 7x faster than SciPy: met (10.00x)"));
        assert!(text.contains("analyze <= 3 ms: met (2.50 ms)"));
        assert!(text.contains(
            "analyze >= 3x faster than SciPy's same closed-form work: not measured (n/a; against the full SciPy pipeline 10.00x)"
        ));
    }
}
