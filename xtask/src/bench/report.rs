//! The runners' `RESULT` lines read back, and the markdown report of them.

use std::fmt::Write as _;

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
pub(super) struct Results {
    figures: Vec<(String, Figure)>,
    checks: Vec<String>,
    infos: Vec<String>,
}

impl Results {
    /// The figures and other lines of the runners' stdout.
    pub(super) fn parse(lines: &[String]) -> Results {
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

    /// The figure `id`, if a runner printed it.
    fn get(&self, id: &str) -> Option<&Figure> {
        self.figures.iter().find(|(i, _)| i == id).map(|(_, f)| f)
    }

    /// The value of figure `id`.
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
pub(super) fn report(r: &Results, seconds: f64) -> String {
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
