//! The model as a documented, versioned JSON document (`docs/model-json.md`), and back.
//!
//! The document is the model's fields as the JS API spells them (`fps`, `strideFrames`,
//! `repeats`, `components`, `thesisExact`, `signals`, with `format` the schema version), plus
//! `schema: "gaitwave-model"` and two derived, informational fields, `periodS` and `strideS`.
//! [`from_json`] also reads the bare `model` object of an `analyze` result.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::model::{GaitModel, ModelEvents, SignalModel, StrideModel, MODEL_FORMAT};

/// The value of the document's `schema` field.
pub const SCHEMA: &str = "gaitwave-model";

/// The longest document [`from_json`] reads, bytes (a 250-component, 20-signal model is about
/// 250 KB).
pub const MAX_JSON_BYTES: usize = 64 << 20;

/// The document, as written and as read: every field of [`GaitModel`] plus the schema and
/// the derived `periodS` and `strideS` (always written, optional to read).
#[derive(Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Document<'a> {
    #[serde(default)]
    schema: Option<Cow<'a, str>>,
    format: u32,
    fps: f64,
    stride_frames: usize,
    repeats: usize,
    components: usize,
    thesis_exact: bool,
    #[serde(default)]
    stride_model: StrideModel,
    #[serde(default)]
    period_s: Option<f64>,
    #[serde(default)]
    stride_s: Option<f64>,
    /// The studio's note on an edited export (informational, see `Session::studio_json`;
    /// written by the studio, not here).
    #[serde(default, skip_serializing)]
    studio: Option<serde_json::Value>,
    signals: Cow<'a, [SignalModel]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    events: Option<Cow<'a, ModelEvents>>,
}

/// The model as pretty-printed JSON (numbers written so that they read back exactly).
pub fn to_json(model: &GaitModel) -> String {
    let doc = Document {
        schema: Some(Cow::Borrowed(SCHEMA)),
        format: model.format,
        fps: model.fps,
        stride_frames: model.stride_frames,
        repeats: model.repeats,
        components: model.components,
        thesis_exact: model.thesis_exact,
        stride_model: model.stride_model,
        period_s: Some(model.period_s()),
        stride_s: Some(model.stride_s()),
        studio: None,
        signals: Cow::Borrowed(&model.signals),
        events: model.events.as_ref().map(Cow::Borrowed),
    };
    // Serialising plain structs of numbers and strings cannot fail; non-finite numbers become
    // `null`, which `from_json` refuses.
    serde_json::to_string_pretty(&doc).unwrap_or_default()
}

/// Reads a model JSON document (or an `analyze` result's `model`), checking it.
///
/// # Errors
///
/// Bad JSON (with its line and column), a newer format, or a model that does not validate.
pub fn from_json(text: &str) -> Result<GaitModel> {
    if text.len() > MAX_JSON_BYTES {
        return Err(Error::layout(format!(
            "the model JSON is {} bytes, more than the {MAX_JSON_BYTES} read",
            text.len()
        )));
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let json_error = |e: serde_json::Error| {
        let msg = format!("model JSON: {}", strip_position(&e.to_string()));
        if e.line() > 0 {
            Error::parse(e.line() as u64, Some(e.column() as u64), msg)
        } else {
            Error::layout(msg)
        }
    };
    // Counted first, stopping at the first count past a cap: a document of 100,000 signals is
    // refused after reading 1,025 of them, not after parsing all (5 s in wasm).
    if let Err(e) = serde_json::from_str::<Counts>(text) {
        let msg = e.to_string();
        if let Some(cap) = msg.strip_prefix(CAP) {
            let (field, why) = cap.split_once(": ").unwrap_or(("model.signals", cap));
            return Err(Error::setting(field, strip_position(why)));
        }
    }
    // Read the header first, so that a newer format says so instead of failing on a field.
    let value: serde_json::Value = serde_json::from_str(text).map_err(json_error)?;
    let Some(obj) = value.as_object() else {
        return Err(Error::layout(
            "model JSON: the document must be an object with fps, strideFrames, signals, ...",
        ));
    };
    if let Some(schema) = obj.get("schema") {
        if schema.as_str() != Some(SCHEMA) {
            return Err(Error::setting(
                "model.schema",
                format!("must be \"{SCHEMA}\", got {}", clip_json(schema)),
            ));
        }
    }
    match obj.get("format").map(|f| f.as_u64()) {
        None => {
            return Err(Error::setting(
                "model.format",
                format!("is missing: a Gaitwave model JSON has \"format\": {MODEL_FORMAT}"),
            ))
        }
        Some(Some(f)) if f == u64::from(MODEL_FORMAT) => {}
        Some(Some(f)) if f > u64::from(MODEL_FORMAT) => {
            return Err(Error::setting(
                "model.format",
                format!("is {f}, newer than this Gaitwave reads ({MODEL_FORMAT}): update Gaitwave"),
            ))
        }
        Some(_) => {
            return Err(Error::setting(
                "model.format",
                format!(
                    "is {}, this Gaitwave reads format {MODEL_FORMAT}",
                    clip_json(&obj["format"])
                ),
            ))
        }
    }
    let doc: Document = serde_json::from_str(text).map_err(json_error)?;
    let _ = (doc.schema, doc.studio);
    let model = GaitModel {
        format: doc.format,
        fps: doc.fps,
        stride_frames: doc.stride_frames,
        repeats: doc.repeats,
        components: doc.components,
        thesis_exact: doc.thesis_exact,
        stride_model: doc.stride_model,
        signals: doc.signals.into_owned(),
        events: doc.events.map(Cow::into_owned),
    };
    model.validate()?;
    check_consistency(&model)?;
    for (field, given, derived) in [
        ("periodS", doc.period_s, model.period_s()),
        ("strideS", doc.stride_s, model.stride_s()),
    ] {
        if let Some(g) = given {
            if !(g - derived).abs().le(&(1e-9 * derived.abs().max(1.0))) {
                return Err(Error::setting(
                    format!("model.{field}"),
                    format!("is {g}, but fps, strideFrames and repeats give {derived}"),
                ));
            }
        }
    }
    Ok(model)
}

/// The start of a counting error's message: `<CAP><field>: <why>`.
const CAP: &str = "cap ";

/// A model document read for its counts alone (every other field skipped), which fails with a
/// [`CAP`] error as soon as one passes its cap.
#[derive(Deserialize)]
struct Counts {
    #[serde(default)]
    #[allow(dead_code)]
    signals: SignalCounts,
}

/// The signals' count and bins, checked as they are read.
#[derive(Default)]
struct SignalCounts;

/// Implements `Deserialize` for a type read from a sequence alone: `$body` reads `$seq` (an
/// `A: SeqAccess`) and returns the value or an `A::Error`.
macro_rules! from_seq {
    ($ty:ident, $expecting:literal, |$seq:ident| $body:block) => {
        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D>(d: D) -> std::result::Result<Self, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct Visit;
                impl<'de> serde::de::Visitor<'de> for Visit {
                    type Value = $ty;
                    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                        f.write_str($expecting)
                    }
                    fn visit_seq<A: serde::de::SeqAccess<'de>>(
                        self,
                        mut $seq: A,
                    ) -> std::result::Result<$ty, A::Error> {
                        use serde::de::Error as _;
                        $body
                    }
                }
                d.deserialize_any(Visit)
            }
        }
    };
}

from_seq!(SignalCounts, "a list of signals", |seq| {
    use crate::model::{MAX_SIGNALS, MAX_TOTAL_BINS};
    let (mut count, mut total) = (0usize, 0usize);
    while let Some(s) = seq.next_element::<SignalCount>()? {
        count += 1;
        total += s.amplitude.0;
        if count > MAX_SIGNALS {
            return Err(A::Error::custom(format!(
                "{CAP}model.signals: has more than {MAX_SIGNALS} signals"
            )));
        }
        if total > MAX_TOTAL_BINS {
            return Err(A::Error::custom(format!(
                "{CAP}model.signals: hold more than {MAX_TOTAL_BINS} bins in all"
            )));
        }
    }
    Ok(SignalCounts)
});

/// One signal's list lengths.
#[derive(Deserialize)]
struct SignalCount {
    #[serde(default)]
    amplitude: ListLength,
    #[serde(default)]
    #[allow(dead_code)]
    phase: ListLength,
}

/// A list's length, refused past [`crate::model::MAX_BINS`] + 1 as it is read.
#[derive(Default)]
struct ListLength(usize);

from_seq!(ListLength, "a list of numbers", |seq| {
    use crate::model::MAX_BINS;
    let mut n = 0usize;
    while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
        n += 1;
        if n > MAX_BINS + 1 {
            return Err(A::Error::custom(format!(
                "{CAP}model.signals: a signal has more than {} bins (bins 0 ..= {MAX_BINS})",
                MAX_BINS + 1
            )));
        }
    }
    Ok(ListLength(n))
});

/// The model caps ([`crate::model::MAX_SIGNALS`], `MAX_BINS`, `MAX_TOTAL_BINS`) on the list
/// lengths of a model not yet read, `[amplitude, phase]` per signal: a caller holding the
/// model in another form (a JS object) checks them before converting it, as converting a
/// million-bin model took longer than anything done with it, only for
/// [`GaitModel::validate`] to refuse it then.
///
/// # Errors
///
/// A setting error naming the first cap passed: the signals' count, a list's bins, the bins
/// in all.
pub fn check_model_lengths(lengths: &[[usize; 2]]) -> Result<()> {
    use crate::model::{MAX_BINS, MAX_SIGNALS, MAX_TOTAL_BINS};
    let count = lengths.len();
    if count > MAX_SIGNALS {
        return Err(Error::setting(
            "model.signals",
            format!("has {count} signals, more than {MAX_SIGNALS}"),
        ));
    }
    let mut total = 0usize;
    for (i, pair) in lengths.iter().enumerate() {
        for (list, &len) in ["amplitude", "phase"].into_iter().zip(pair) {
            if len > MAX_BINS + 1 {
                return Err(Error::setting(
                    format!("model.signals[{i}].{list}"),
                    format!(
                        "has {len} bins, more than {} (bins 0 ..= {MAX_BINS})",
                        MAX_BINS + 1
                    ),
                ));
            }
        }
        total += pair[0];
    }
    if total > MAX_TOTAL_BINS {
        return Err(Error::setting(
            "model.signals",
            format!("hold {total} bins in all, more than {MAX_TOTAL_BINS}"),
        ));
    }
    Ok(())
}

/// What [`GaitModel::validate`] leaves to the reader of a file: the list lengths against
/// `components`, and unique names.
fn check_consistency(model: &GaitModel) -> Result<()> {
    let mut names = std::collections::BTreeSet::new();
    for s in &model.signals {
        let name = crate::chains::clip(&s.id.name);
        if s.amplitude.len() != model.components + 1 {
            return Err(Error::track(
                name,
                format!(
                    "has {} amplitudes, the model's components ({}) need {}",
                    s.amplitude.len(),
                    model.components,
                    model.components + 1
                ),
            ));
        }
        if !names.insert(s.id.name.as_str()) {
            return Err(Error::track(
                name,
                "appears twice: signal names must be unique",
            ));
        }
    }
    Ok(())
}

/// serde_json's message without its trailing " at line L column C" (the error carries both).
fn strip_position(msg: &str) -> &str {
    msg.rfind(" at line ").map_or(msg, |i| &msg[..i])
}

/// A JSON value, shortened for a message.
fn clip_json(v: &serde_json::Value) -> String {
    crate::chains::clip(&v.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::Leg;
    use crate::kinematics::{SignalId, SignalKind};

    fn model() -> GaitModel {
        GaitModel {
            format: MODEL_FORMAT,
            fps: 15.0,
            stride_frames: 24,
            repeats: 5,
            components: 5,
            thesis_exact: false,
            stride_model: StrideModel::One,
            signals: vec![SignalModel {
                id: SignalId {
                    name: "front-left.LeftKnee.angle".into(),
                    leg: Some(Leg::FrontLeft),
                    joint: "LeftKnee".into(),
                    kind: SignalKind::Angle,
                    unit: "deg".into(),
                },
                bias: 171.25,
                start_frame: 3,
                amplitude: vec![0.1, 0.0, 0.0, 0.0, 0.0, 12.5],
                phase: vec![0.0, 0.0, 0.0, 0.0, 0.0, -1.25],
            }],
            events: None,
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let m = model();
        let text = to_json(&m);
        assert!(text.contains("\"schema\": \"gaitwave-model\""));
        assert!(text.contains("\"periodS\": 8.0"));
        assert_eq!(from_json(&text).unwrap(), m);
    }

    #[test]
    fn the_bare_api_model_reads_too() {
        let m = model();
        let bare = serde_json::to_string(&m).unwrap();
        assert_eq!(from_json(&bare).unwrap(), m);
    }

    #[test]
    fn rejections_say_what() {
        let good = to_json(&model());
        let cases: Vec<(String, &str)> = vec![
            ("".into(), "line 1"),
            ("[1, 2]".into(), "must be an object"),
            ("{\"fps\": 15}".into(), "format"),
            (good.replace("\"format\": 1", "\"format\": 2"), "newer"),
            (good.replace("\"format\": 1", "\"format\": \"1\""), "format"),
            (good.replace("gaitwave-model", "other"), "schema"),
            (good.replace("\"fps\": 15.0", "\"fps\": -1.0"), "fps"),
            (good.replace("\"fps\": 15.0", "\"fpz\": 15.0"), "fpz"),
            (
                good.replace("\"periodS\": 8.0", "\"periodS\": 9.0"),
                "periodS",
            ),
            (good.replace("\"bias\": 171.25", "\"bias\": null"), "null"),
            (
                good.replace("\"components\": 5", "\"components\": 4"),
                "amplitudes",
            ),
            (good.replace("\"kind\": \"angle\"", "\"kind\": \"z\""), "z"),
            (good[..good.len() / 2].to_string(), "EOF"),
        ];
        for (text, part) in cases {
            let e = from_json(&text).unwrap_err().to_string();
            assert!(e.contains(part), "{part:?} not in {e:?}");
        }
    }

    #[test]
    fn huge_models_are_refused_fast() {
        // Issue 15, case 4: a million components, or 100,000 signals (7.4 s before). Speed is
        // not asserted here (benchmarks measure time); the caps are checked while reading, so
        // the refusals below come before any model is built.
        let mut big = model();
        big.components = 1_000_000;
        for s in &mut big.signals {
            s.amplitude = vec![0.5; 1_000_001];
            s.phase = vec![0.0; 1_000_001];
        }
        let text = to_json(&big);
        let e = from_json(&text).unwrap_err().to_string();
        assert_eq!(
            e,
            "setting model.signals: a signal has more than 65537 bins (bins 0 ..= 65536)"
        );
        let mut many = model();
        let one = many.signals[0].clone();
        many.signals = (0..100_000)
            .map(|i| {
                let mut s = one.clone();
                s.id.name = format!("s{i}");
                s
            })
            .collect();
        let e = from_json(&to_json(&many)).unwrap_err().to_string();
        assert_eq!(e, "setting model.signals: has more than 1024 signals");
        let mut wide = model();
        let one = wide.signals[0].clone();
        wide.components = 4096;
        wide.signals = (0..520)
            .map(|i| {
                let mut s = one.clone();
                s.id.name = format!("s{i}");
                s.amplitude = vec![0.1; 4097];
                s.phase = vec![0.0; 4097];
                s
            })
            .collect();
        let e = from_json(&to_json(&wide)).unwrap_err().to_string();
        assert_eq!(
            e,
            "setting model.signals: hold more than 2097152 bins in all"
        );
    }

    #[test]
    fn model_lengths_are_capped_before_a_model_is_read() {
        use crate::model::{MAX_BINS, MAX_SIGNALS, MAX_TOTAL_BINS};
        assert!(check_model_lengths(&[[5, 5], [MAX_BINS + 1, 0]]).is_ok());
        let e = |l: &[[usize; 2]]| check_model_lengths(l).unwrap_err().to_string();
        assert_eq!(
            e(&vec![[1, 1]; MAX_SIGNALS + 1]),
            "setting model.signals: has 1025 signals, more than 1024"
        );
        assert_eq!(
            e(&[[3, 3], [3, 1_000_001]]),
            "setting model.signals[1].phase: has 1000001 bins, more than 65537 (bins 0 ..= 65536)"
        );
        let many = vec![[MAX_BINS + 1, 0]; MAX_TOTAL_BINS / (MAX_BINS + 1) + 1];
        assert!(many.len() <= MAX_SIGNALS);
        assert!(e(&many).contains(&format!("bins in all, more than {MAX_TOTAL_BINS}")));
    }
}
