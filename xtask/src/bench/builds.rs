//! The builds only the benchmark needs: the scalar twin of the package and `bench/wasm-fft`
//! three ways.

use std::path::Path;

use super::{BENCH_DIR, NO_SIMD, SCALAR_TARGET_DIR};
use crate::tools::{run, Cmd};
use crate::{Result, WASM_TARGET};

/// The scalar twin of the package: the same crate without simd128, bindings in
/// `target/bench/pkg-scalar`.
pub(super) fn build_scalar_package() -> Result {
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
pub(super) fn build_fft_modules() -> Result {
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
