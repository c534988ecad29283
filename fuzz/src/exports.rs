//! Every export of a model decoded from the fuzz bytes (a link, or a raw payload behind a valid
//! deflate stream) or analysed from a fuzz CSV (generated as in `analyze`, or the raw text),
//! with harmonic edits and a K from the bytes too: the model JSON and the studio's JSON (both
//! read back), the CSV of every stage and the studio's (every cell a finite number or empty,
//! every header cell neutralised against formula injection, every row as wide as the header),
//! the BVH of the walk (every frame line as many finite numbers as the hierarchy has
//! channels), and the studio's link (decoded again). Nothing may panic, hang or allocate
//! without bound (issue 15: the BVH export of a long rig leg took 3.9 GB and trapped).

use arbitrary::{Arbitrary, Result, Unstructured};
use gaitwave::export::{bvh, json};
use gaitwave::harmonics::HarmonicEdit;
use gaitwave::link;
use gaitwave::settings::Settings;
use gaitwave_web::Session;

use crate::generate;
use crate::packed::packed;

/// Where the model comes from.
#[derive(Debug)]
enum Source {
    /// The bytes as link text.
    Link(String),
    /// The bytes as the payload of a link of either format.
    Payload(bool, Vec<u8>),
    /// A file to analyse (generated, or the raw text).
    File(Box<generate::Input>),
}

/// An edit of the model's signal `signal % signals`, as the studio sends it.
#[derive(Debug, Arbitrary)]
struct Edit {
    signal: u8,
    harmonic: u16,
    off: bool,
    /// Tenths: 0 to 25.5 (over `MAX_GAIN`, refused).
    gain_tenths: u8,
    shift_rad: f32,
}

/// The target's input: a model's source, edits, a K and the BVH options.
#[derive(Debug)]
pub struct Input {
    source: Source,
    edits: Vec<Edit>,
    k: u16,
    bvh: bvh::BvhOptions,
}

impl<'a> Arbitrary<'a> for Input {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let edits = (0..u.int_in_range(0..=3)?)
            .map(|_| u.arbitrary())
            .collect::<Result<_>>()?;
        let k = u.arbitrary()?;
        let bvh = bvh::BvhOptions {
            fps: match u.int_in_range(0u8..=7)? {
                0 => Some(0.0),
                1 => Some(f64::NAN),
                2 => Some(5e-324),
                3 => Some(f64::from(u.int_in_range(1u16..=2000)?)),
                _ => None,
            },
            // At most 8 frames (fast); sometimes none, or too many.
            frames: match u.int_in_range(0u8..=15)? {
                0 => Some(0),
                1 => Some(bvh::MAX_FRAMES + 1),
                n => Some(usize::from(n % 8) + 1),
            },
            in_place: u.arbitrary()?,
            scale: match u.int_in_range(0u8..=7)? {
                0 => Some(-1.0),
                1 => Some(f64::INFINITY),
                2 => Some(1e-300),
                3 => Some(f64::from(u.arbitrary::<u8>()?) / 16.0),
                _ => None,
            },
        };
        let source = match u.int_in_range(0u8..=3)? {
            0 => Source::Link(String::from_utf8_lossy(u.bytes(u.len())?).into_owned()),
            1 => Source::Payload(u.arbitrary()?, u.bytes(u.len())?.to_vec()),
            _ => Source::File(Box::new(u.arbitrary()?)),
        };
        Ok(Input {
            source,
            edits,
            k,
            bvh,
        })
    }
}

/// The cells of one CSV line (quotes honoured), each as written (quotes kept).
fn fields(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut start, mut quoted) = (0, false);
    for (i, c) in line.char_indices() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => {
                out.push(&line[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&line[start..]);
    out
}

/// A CSV export: `#` lines, a header of neutralised text cells, rows of numbers.
fn check_csv(text: &str) {
    let mut lines = text.lines().skip_while(|l| l.starts_with('#'));
    let header = fields(lines.next().expect("a header row"));
    for cell in &header {
        assert!(
            !cell.starts_with(['=', '+', '-', '@', '\t', '\r']),
            "a header cell a spreadsheet runs: {cell:?}"
        );
        if let Some(inner) = cell.strip_prefix('"') {
            let first = inner.chars().next();
            assert!(
                !matches!(first, Some('=' | '+' | '-' | '@' | '\t' | '\r')),
                "a quoted formula: {cell:?}"
            );
        }
    }
    for line in lines {
        let row = fields(line);
        assert_eq!(row.len(), header.len(), "{line}");
        for cell in row {
            assert!(
                cell.is_empty() || cell.parse::<f64>().is_ok_and(f64::is_finite),
                "not a finite number: {cell:?}"
            );
        }
    }
}

/// A BVH export: one line of finite numbers per frame, as many as the hierarchy's channels.
fn check_bvh(text: &str, options: &bvh::BvhOptions) {
    let (hierarchy, motion) = text.split_once("MOTION").expect("a MOTION section");
    let channels: usize = hierarchy
        .lines()
        .filter_map(|l| l.trim().strip_prefix("CHANNELS "))
        .map(|l| {
            l.split_whitespace()
                .next()
                .and_then(|n| n.parse::<usize>().ok())
                .expect("a channel count")
        })
        .sum();
    let mut lines = motion.lines().filter(|l| !l.trim().is_empty());
    let frames: usize = lines
        .next()
        .and_then(|l| l.strip_prefix("Frames:"))
        .and_then(|n| n.trim().parse().ok())
        .expect("a frame count");
    if let Some(f) = options.frames {
        assert_eq!(frames, f);
    }
    assert!(lines.next().is_some_and(|l| l.starts_with("Frame Time:")));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), frames);
    for row in rows {
        let values: Vec<f64> = row
            .split_whitespace()
            .map(|v| v.parse().expect("a number"))
            .collect();
        assert_eq!(values.len(), channels);
        assert!(values.iter().all(|v| v.is_finite()), "{row}");
    }
}

/// Decodes `data` as the `exports` target's input and checks it; `false` when the bytes are
/// not an input (libFuzzer's reject).
pub fn run(data: &[u8]) -> bool {
    crate::decode(data).map(check).is_some()
}

/// The target's body: every export of the model `input` opens, checked.
///
/// # Panics
///
/// When an export is malformed or does not read back (what the fuzzer reports).
pub fn check(input: Input) {
    let mut session = Session::new();
    let opened = match &input.source {
        Source::Link(text) => session.open_link(text).is_ok(),
        Source::Payload(rig, payload) => session.open_link(&packed(*rig, payload)).is_ok(),
        Source::File(file) => Settings::from_options(&file.options)
            .is_ok_and(|settings| session.load(&file.text, &settings).is_ok()),
    };
    if !opened {
        return;
    }
    let model = session.model().expect("a model on screen").clone();
    let names: Vec<String> = model.signals.iter().map(|s| s.id.name.clone()).collect();
    let edits: Vec<HarmonicEdit> = input
        .edits
        .iter()
        .map(|e| HarmonicEdit {
            signal: names[usize::from(e.signal) % names.len()].clone(),
            harmonic: usize::from(e.harmonic) % (model.components / model.repeats.max(1) + 2),
            off: e.off,
            gain: f64::from(e.gain_tenths) / 10.0,
            shift_rad: f64::from(e.shift_rad),
        })
        .collect();
    let k = usize::from(input.k) % (model.components + 2);

    // The model JSON reads back as the same model.
    let again = json::from_json(&json::to_json(&model)).expect("a model's JSON reads back");
    assert_eq!(again.signals.len(), model.signals.len());
    assert_eq!(json::to_json(&again), json::to_json(&model));

    // The studio's exports: refused (a bad edit or K) or valid.
    if let Ok(text) = session.studio_json(&edits, k) {
        let edited = json::from_json(&text).expect("the studio's JSON reads back");
        assert!(edited.validate().is_ok());
        assert!(edited.components <= model.components);
    }
    if let Ok(text) = session.studio_link(&edits, k) {
        assert!(link::decode_walk(&text).is_ok(), "the studio's link opens");
    }
    if let Some(analysis) = session.analysis() {
        check_csv(&gaitwave::export::csv::to_csv(analysis));
        if let Ok(text) = session.studio_csv(&edits, k) {
            check_csv(&text);
        }
    } else {
        assert!(
            session.studio_csv(&edits, k).is_err(),
            "a model alone has no stages"
        );
    }

    // The walk as BVH, on the rig the page would use.
    if let Ok(walker) = session.walker() {
        let rig = walker.rig().clone();
        if let Ok(text) = bvh::to_bvh(&model, &rig, &input.bvh) {
            check_bvh(&text, &input.bvh);
        }
    }
}
