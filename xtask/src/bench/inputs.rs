//! The seeded inputs of the benchmark: a 16-signal CSV and a horse-shaped positions CSV.

use std::fmt::Write as _;
use std::path::Path;

use super::SEED;
use crate::Result;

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
pub(super) fn write_inputs(dir: &Path) -> Result<(String, String)> {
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
}
