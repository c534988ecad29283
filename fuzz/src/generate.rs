//! The analysis inputs the fuzz targets share (`analyze`, `exports`): the input bytes drive a
//! small generator of CSV files in every layout (signals, positions, DeepLabCut with
//! likelihoods, SLEAP), mostly periodic so that the later stages run, with corrupt cells,
//! ragged rows and odd options; or, for one input in eight, the bytes are the file's text
//! itself (so the seed corpus's real files reach the pipeline too). `samples` stays at most
//! 1024 to keep executions fast.

use std::fmt::Write as _;

use arbitrary::{Arbitrary, Result, Unstructured};
use gaitwave::chains::{Chain, Leg};
use gaitwave::settings::{Options, StartOption};

/// The DLC_Horse preset's points, tip last per leg.
const POINTS: [&str; 16] = [
    "Withers",
    "LeftKnee",
    "LeftFrontFetlock",
    "LeftFrontHoof",
    "Withers2",
    "RightKnee",
    "RightFrontFetlock",
    "RightFrontHoof",
    "Hip",
    "LeftHock",
    "LeftHindFetlock",
    "LeftHindHoof",
    "Hip2",
    "RightHock",
    "RightHindFetlock",
    "RightHindHoof",
];

/// A cell that replaces a generated number.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Corrupt {
    Empty,
    Nan,
    Inf,
    Huge,
    Text,
    Quote,
    ExtraField,
    DropRow,
}

/// How the generated file is laid out.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Shape {
    Signals,
    Positions,
    Dlc,
    Sleap,
}

#[derive(Debug)]
struct Generated {
    shape: Shape,
    /// Frames in the clip.
    rows: usize,
    /// Period of the motion, frames.
    period: u8,
    /// How many points (or signal columns).
    points: usize,
    /// Amplitude of the motion.
    amplitude: u8,
    /// Per-frame noise bytes, cycled.
    noise: Vec<u8>,
    /// `;` with decimal commas instead of `,`.
    semicolon: bool,
    /// A time column (fps from it).
    time: Option<u8>,
    /// Likelihoods (DLC and SLEAP scores) of every point; cycled per frame.
    likelihoods: Vec<u8>,
    /// Cells replaced by something odd: (row, column, what).
    corrupt: Vec<(u16, u8, Corrupt)>,
    /// A signals file's names start with this (a formula a spreadsheet would run, or none).
    prefix: usize,
}

/// What a signals file's names may start with: nothing, or what a spreadsheet reads as a
/// formula (the CSV export must neutralise it, docs/exports.md).
const PREFIXES: [&str; 7] = ["", "", "=1+2*", "+cmd|", "-2+", "@SUM(1)", "\tx"];

impl<'a> Arbitrary<'a> for Generated {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        Ok(Generated {
            shape: u.arbitrary()?,
            rows: u.int_in_range(0..=240)?,
            period: u.int_in_range(2..=80)?,
            points: u.int_in_range(1..=16)?,
            amplitude: u.arbitrary()?,
            noise: (0..u.int_in_range(0..=16)?)
                .map(|_| u.arbitrary())
                .collect::<Result<_>>()?,
            semicolon: u.arbitrary()?,
            time: u.arbitrary()?,
            likelihoods: (0..u.int_in_range(0..=8)?)
                .map(|_| u.arbitrary())
                .collect::<Result<_>>()?,
            corrupt: (0..u.int_in_range(0..=6)?)
                .map(|_| u.arbitrary())
                .collect::<Result<_>>()?,
            prefix: u.int_in_range(0..=PREFIXES.len() - 1)?,
        })
    }
}

impl Generated {
    /// The file's text.
    fn text(&self) -> String {
        let d = if self.semicolon { ';' } else { ',' };
        let num = |v: f64| {
            let s = format!("{v:.3}");
            if self.semicolon {
                s.replace('.', ",")
            } else {
                s
            }
        };
        let names: Vec<String> = match self.shape {
            Shape::Signals => (0..self.points)
                .map(|i| format!("{}joint{i}_deg", PREFIXES[self.prefix]))
                .collect(),
            _ => POINTS[..self.points]
                .iter()
                .map(|s| s.to_string())
                .collect(),
        };
        let mut out = String::new();
        let mut header: Vec<String> = Vec::new();
        match self.shape {
            Shape::Signals | Shape::Positions => {
                if matches!(self.shape, Shape::Signals) {
                    out.push_str("# generated\n");
                }
                header.push("frame".into());
                if self.time.is_some() {
                    header.push("time_s".into());
                }
                for n in &names {
                    if matches!(self.shape, Shape::Signals) {
                        header.push(n.clone());
                    } else {
                        header.push(format!("{n}_x"));
                        header.push(format!("{n}_y"));
                    }
                }
            }
            Shape::Dlc => {
                let mut rows = [
                    vec!["scorer".to_string()],
                    vec!["bodyparts".to_string()],
                    vec!["coords".to_string()],
                ];
                for n in &names {
                    for c in ["x", "y", "likelihood"] {
                        rows[0].push("DLC_fuzz".into());
                        rows[1].push(n.clone());
                        rows[2].push(c.into());
                    }
                }
                for r in &rows[..2] {
                    let _ = writeln!(out, "{}", r.join(&d.to_string()));
                }
                header = rows[2].clone();
            }
            Shape::Sleap => {
                header = vec!["track".into(), "frame_idx".into(), "instance.score".into()];
                for n in &names {
                    for c in ["x", "y", "score"] {
                        header.push(format!("{n}.{c}"));
                    }
                }
            }
        }
        let _ = writeln!(out, "{}", header.join(&d.to_string()));
        let period = f64::from(self.period);
        let amp = f64::from(self.amplitude) / 4.0;
        for f in 0..self.rows {
            let mut cells: Vec<String> = Vec::new();
            match self.shape {
                Shape::Signals | Shape::Positions => {
                    cells.push(f.to_string());
                    if let Some(t) = self.time {
                        cells.push(num(f as f64 / f64::from(t.max(1))));
                    }
                }
                Shape::Dlc => cells.push(f.to_string()),
                Shape::Sleap => {
                    cells.push("track_0".into());
                    cells.push(f.to_string());
                    cells.push("0.9".into());
                }
            }
            let noise = if self.noise.is_empty() {
                0.0
            } else {
                f64::from(self.noise[f % self.noise.len()]) / 64.0 - 2.0
            };
            let phase = std::f64::consts::TAU * f as f64 / period;
            for (i, _) in names.iter().enumerate() {
                let leg = (i / 4) as f64;
                let joint = (i % 4) as f64;
                let shift = if i >= 8 { 0.5 } else { 0.0 } + leg * 0.25;
                let p = phase + shift * std::f64::consts::TAU;
                match self.shape {
                    Shape::Signals => cells.push(num(90.0 + amp * (p + joint).sin() + noise)),
                    _ => {
                        // A walk to +x: the root high, each joint lower, swinging.
                        let x = 3.0 * f as f64 + 100.0 * leg + amp * (p + joint).sin() * joint;
                        let y = 100.0 + 40.0 * joint + 0.2 * amp * (p + joint).cos() + noise;
                        cells.push(num(x));
                        cells.push(num(y));
                        if !matches!(self.shape, Shape::Positions) {
                            let l = if self.likelihoods.is_empty() {
                                0.99
                            } else {
                                f64::from(self.likelihoods[(f + i) % self.likelihoods.len()])
                                    / 255.0
                            };
                            cells.push(num(l));
                        }
                    }
                }
            }
            let mut drop = false;
            for &(r, c, what) in &self.corrupt {
                if usize::from(r) % self.rows.max(1) != f {
                    continue;
                }
                let c = usize::from(c) % cells.len().max(1);
                let cell = &mut cells[c];
                match what {
                    Corrupt::Empty => cell.clear(),
                    Corrupt::Nan => *cell = "nan".into(),
                    Corrupt::Inf => *cell = "-inf".into(),
                    Corrupt::Huge => *cell = "1e309".into(),
                    Corrupt::Text => *cell = "abc".into(),
                    Corrupt::Quote => *cell = "\"1".into(),
                    Corrupt::ExtraField => cells.push("7".into()),
                    Corrupt::DropRow => drop = true,
                }
            }
            if !drop {
                let _ = writeln!(out, "{}", cells.join(&d.to_string()));
            }
        }
        out
    }
}

/// A file and the options to analyse it with.
#[derive(Debug)]
pub struct Input {
    /// The file: generated, or the raw bytes as text.
    pub text: String,
    /// The analysis options.
    pub options: Options,
}

/// A small non-negative number, sometimes odd (fractions, negatives).
fn number(u: &mut Unstructured<'_>, hi: u16) -> Result<f64> {
    Ok(match u.int_in_range(0u8..=15)? {
        0 => -1.0,
        1 => 0.5 + f64::from(u.int_in_range(0..=hi)?),
        2 => f64::NAN,
        _ => f64::from(u.int_in_range(0..=hi)?),
    })
}

impl<'a> Arbitrary<'a> for Input {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let raw = u.ratio(1u8, 8u8)?;
        let mut o = Options::default();
        if u.arbitrary()? {
            o.fps = Some(match u.int_in_range(0u8..=7)? {
                0 => 0.0,
                1 => -5.0,
                2 => 1e9,
                _ => f64::from(u.int_in_range(1u16..=240)?),
            });
        }
        if u.ratio(1u8, 4u8)? {
            o.stride_frames = Some(number(u, 100)?);
        }
        if u.ratio(1u8, 4u8)? {
            o.start_frame = Some(StartOption::All(number(u, 100)?));
        }
        if u.ratio(1u8, 4u8)? {
            o.repeats = Some(number(u, 8)?);
        }
        // At most 1024 samples: fast executions.
        o.samples = Some(if u.ratio(1u8, 16u8)? {
            number(u, 1024)?
        } else {
            2.0 * f64::from(u.int_in_range(8u16..=512)?)
        });
        if u.ratio(1u8, 4u8)? {
            o.components = Some(number(u, 600)?);
        }
        if u.ratio(1u8, 4u8)? {
            o.likelihood_cutoff = Some(f64::from(u.arbitrary::<u8>()?) / 200.0);
        }
        if u.ratio(1u8, 8u8)? {
            o.despike_deg = Some(number(u, 90)?);
        }
        o.thesis_exact = u.arbitrary()?;
        o.close_seam = u.arbitrary()?;
        if u.ratio(1u8, 6u8)? {
            let mut chains = Vec::new();
            for _ in 0..u.int_in_range(0..=4)? {
                let leg = Leg::ALL[u.int_in_range(0..=3)?];
                let points = (0..u.int_in_range(0..=4)?)
                    .map(|_| {
                        Ok(if u.ratio(1u8, 8u8)? {
                            "Nope".to_string()
                        } else {
                            POINTS[u.int_in_range(0..=15)?].to_string()
                        })
                    })
                    .collect::<Result<_>>()?;
                chains.push(Chain { leg, points });
            }
            o.chains = Some(chains);
        }
        if u.ratio(1u8, 8u8)? {
            o.individual = Some(if u.arbitrary()? { "track_0" } else { "x" }.into());
        }
        let text = if raw {
            String::from_utf8_lossy(u.bytes(u.len())?).into_owned()
        } else {
            Generated::arbitrary(u)?.text()
        };
        Ok(Input { text, options: o })
    }
}
