//! The model as a documented, versioned JSON document (`docs/model-json.md`), and back.
//!
//! The document is the model's fields as the JS API spells them (`fps`, `strideFrames`,
//! `repeats`, `components`, `thesisExact`, `signals`, with `format` the schema version), plus
//! `schema: "gaitwave-model"` and two derived, informational fields, `periodS` and `strideS`.
//! [`from_json`] also reads the bare `model` object of an `analyze` result.
//!
//! The document is built as a `value` tree (`json/value.rs`, internal to the crate) and
//! written by serde_json's serializer, the one the web package's wire already ships. It is read
//! by `value`'s own reader, which gives serde_json's messages and positions without serde_json's
//! deserializer in the wasm module.

pub(crate) mod value;

use value::reader::Reader;
use value::typed::Fields;
use value::{array, num, object, string, uint, write, JResult, Json, Node};

use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::harmonics::HarmonicEdit;
use crate::kinematics::{SignalId, SignalKind};
use crate::limits::StrideModel;
use crate::model::{
    GaitModel, ModelEvents, ModelLegEvents, SignalModel, SignalSpread, MODEL_FORMAT,
};

/// The value of the document's `schema` field.
pub const SCHEMA: &str = "gaitwave-model";

/// The longest document [`from_json`] reads, bytes (a 250-component, 20-signal model is about
/// 250 KB).
pub const MAX_JSON_BYTES: usize = 64 << 20;

/// A signal's fields as the JSON (and JS) objects spell them, flat: its id's, then its own.
pub(crate) fn signal_node(s: &SignalModel) -> Node<'_> {
    let list = |v: &[f64]| array(v.iter().map(|&x| num(x)).collect());
    object(vec![
        ("name", string(&s.id.name)),
        (
            "leg",
            s.id.leg.map_or(Node::new(Json::Null), |l| string(l.name())),
        ),
        ("joint", string(&s.id.joint)),
        ("kind", string(s.id.kind.name())),
        ("unit", string(&s.id.unit)),
        ("bias", num(s.bias)),
        ("startFrame", uint(s.start_frame)),
        ("amplitude", list(&s.amplitude)),
        ("phase", list(&s.phase)),
    ])
}

fn pairs(v: &[[usize; 2]]) -> Node<'static> {
    array(
        v.iter()
            .map(|p| array(vec![uint(p[0]), uint(p[1])]))
            .collect(),
    )
}

fn opt_num(x: Option<f64>) -> Node<'static> {
    x.map_or(Node::new(Json::Null), num)
}

fn events_node(e: &ModelEvents) -> Node<'_> {
    let legs = e.legs.iter().map(|l| {
        object(vec![
            ("leg", string(l.leg.name())),
            ("dutyFactor", opt_num(l.duty_factor)),
            ("stances", pairs(&l.stances)),
            ("cycles", pairs(&l.cycles)),
        ])
    });
    let mut members = vec![
        (
            "gait",
            e.gait.as_deref().map_or(Node::new(Json::Null), string),
        ),
        ("hindDutyFactor", opt_num(e.hind_duty_factor)),
        ("foreLagFraction", opt_num(e.fore_lag_fraction)),
        ("legs", array(legs.collect())),
        ("meanCycles", pairs(&e.mean_cycles)),
    ];
    // Written only with a mean stride: documents without it read as before.
    if !e.spread.is_empty() {
        let list = |v: &[f64]| array(v.iter().map(|&x| num(x)).collect());
        let spread = e.spread.iter().map(|sp| {
            object(vec![
                ("signal", string(&sp.signal)),
                ("mean", list(&sp.mean)),
                ("sd", list(&sp.sd)),
                ("cycles", uint(sp.cycles)),
                ("partialCycles", uint(sp.partial_cycles)),
            ])
        });
        members.push(("spread", array(spread.collect())));
    }
    object(members)
}

/// The model as pretty-printed JSON (numbers written so that they read back exactly;
/// non-finite numbers become `null`, which `from_json` refuses).
pub fn to_json(model: &GaitModel) -> String {
    let mut members = vec![
        ("schema", string(SCHEMA)),
        ("format", uint(model.format as usize)),
        ("fps", num(model.fps)),
        ("strideFrames", uint(model.stride_frames)),
        ("repeats", uint(model.repeats)),
        ("components", uint(model.components)),
        ("thesisExact", Node::new(Json::Bool(model.thesis_exact))),
        ("strideModel", string(model.stride_model.name())),
        ("periodS", num(model.period_s())),
        ("strideS", num(model.stride_s())),
        (
            "signals",
            array(model.signals.iter().map(signal_node).collect()),
        ),
    ];
    if let Some(e) = &model.events {
        members.push(("events", events_node(e)));
    }
    value::write(&object(members), true)
}

/// A read error as the crate's error: its line and column, serde_json's words.
fn located(text: &str, e: value::JsonError) -> Error {
    let (line, column) = value::line_column(text, e.at);
    Error::parse(line, Some(column), format!("model JSON: {}", e.msg))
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
    // Counted first, stopping at the first count past a cap: a document of 100,000 signals is
    // refused after reading 1,025 of them, not after parsing all (5 s in wasm).
    if let Some((field, why)) = count_caps(text) {
        return Err(Error::setting(field, why));
    }
    // Read the header first, so that a newer format says so instead of failing on a field.
    let doc = value::parse(text).map_err(|e| located(text, e))?;
    let Json::Obj(members) = &doc.v else {
        return Err(Error::layout(
            "model JSON: the document must be an object with fps, strideFrames, signals, ...",
        ));
    };
    // A repeated key counts as its last value here (the typed read below refuses it).
    let get = |name: &str| members.iter().rev().find(|m| m.0 == name).map(|m| &m.2);
    if let Some(schema) = get("schema") {
        if schema.v != Json::Str(SCHEMA.into()) {
            return Err(Error::setting(
                "model.schema",
                format!("must be \"{SCHEMA}\", got {}", clip_json(schema)),
            ));
        }
    }
    let format = get("format").map(|f| match f.v {
        Json::Num(value::Number::U(u)) => Some(u),
        _ => None,
    });
    match format {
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
                    clip_json(get("format").expect("matched above"))
                ),
            ))
        }
    }
    let (model, period_s, stride_s) = read_model(&doc).map_err(|e| located(text, e))?;
    model.validate()?;
    check_consistency(&model)?;
    for (field, given, derived) in [
        ("periodS", period_s, model.period_s()),
        ("strideS", stride_s, model.stride_s()),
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

/// The document's fields, as read (the derived, informational ones included).
const FIELDS: &[&str] = &[
    "schema",
    "format",
    "fps",
    "strideFrames",
    "repeats",
    "components",
    "thesisExact",
    "strideModel",
    "periodS",
    "strideS",
    "studio",
    "signals",
    "events",
];

/// The document as a model, with its `periodS` and `strideS` if given. Unknown fields are
/// refused; `studio` (the studio's note on an edited export, see `Session::studio_json`) is
/// informational and skipped.
fn read_model(doc: &Node) -> JResult<(GaitModel, Option<f64>, Option<f64>)> {
    let f = doc.fields("struct Incoming", FIELDS, true)?;
    f.opt("schema", |v| v.str().map(drop))?;
    let stride_model = f.or("strideModel", StrideModel::One, |v| {
        let i = v.variant(&["one", "mean"])?;
        Ok([StrideModel::One, StrideModel::Mean][i])
    })?;
    let model = GaitModel {
        format: f.get("format")?.uint(u64::from(u32::MAX), "u32")? as u32,
        fps: f.get("fps")?.f64()?,
        stride_frames: f.get("strideFrames")?.usize()?,
        repeats: f.get("repeats")?.usize()?,
        components: f.get("components")?.usize()?,
        thesis_exact: f.get("thesisExact")?.bool()?,
        stride_model,
        signals: f.get("signals")?.list(read_signal)?,
        events: f.opt("events", read_events)?,
    };
    Ok((
        model,
        f.opt("periodS", Node::f64)?,
        f.opt("strideS", Node::f64)?,
    ))
}

/// A signal's fields (flat: its id's, then its own), in the order they are written.
pub const SIGNAL_FIELDS: &[&str] = &[
    "name",
    "leg",
    "joint",
    "kind",
    "unit",
    "bias",
    "startFrame",
    "amplitude",
    "phase",
];

/// The gait events' fields.
const EVENTS_FIELDS: &[&str] = &[
    "gait",
    "hindDutyFactor",
    "foreLagFraction",
    "legs",
    "meanCycles",
    "spread",
];

/// One signal's spread's fields.
const SPREAD_FIELDS: &[&str] = &["signal", "mean", "sd", "cycles", "partialCycles"];

/// One leg's events' fields.
const LEG_EVENTS_FIELDS: &[&str] = &["leg", "dutyFactor", "stances", "cycles"];

/// A leg by its API name.
fn read_leg(v: &Node) -> JResult<Leg> {
    let names = Leg::WITH_HEAD.map(Leg::name);
    Ok(Leg::WITH_HEAD[v.variant(&names)?])
}

/// One signal of the document (unknown fields skipped, as they always were).
fn read_signal(v: &Node) -> JResult<SignalModel> {
    let f = v.fields("struct FlatSignalModel", SIGNAL_FIELDS, false)?;
    let text = |name: &str| -> JResult<String> { f.get(name)?.str().map(str::to_string) };
    let kinds = [SignalKind::Angle, SignalKind::X, SignalKind::Y];
    let kind = f.get("kind")?.variant(&kinds.map(SignalKind::name))?;
    Ok(SignalModel {
        id: SignalId {
            name: text("name")?,
            leg: f.opt("leg", read_leg)?,
            joint: text("joint")?,
            kind: kinds[kind],
            unit: text("unit")?,
        },
        bias: f.get("bias")?.f64()?,
        start_frame: f.get("startFrame")?.usize()?,
        amplitude: f.get("amplitude")?.list(Node::f64)?,
        phase: f.get("phase")?.list(Node::f64)?,
    })
}

/// One signal's spread in the document's events.
fn spread(v: &Node) -> JResult<SignalSpread> {
    let f: Fields = v.fields("struct SignalSpread", SPREAD_FIELDS, true)?;
    Ok(SignalSpread {
        signal: f.get("signal")?.str()?.to_string(),
        mean: f.get("mean")?.list(Node::f64)?,
        sd: f.get("sd")?.list(Node::f64)?,
        cycles: f.get("cycles")?.usize()?,
        partial_cycles: f.get("partialCycles")?.usize()?,
    })
}

/// The gait events of the document.
fn read_events(v: &Node) -> JResult<ModelEvents> {
    let f = v.fields("struct ModelEvents", EVENTS_FIELDS, true)?;
    let leg = |v: &Node| -> JResult<ModelLegEvents> {
        let f: Fields = v.fields("struct ModelLegEvents", LEG_EVENTS_FIELDS, true)?;
        Ok(ModelLegEvents {
            leg: read_leg(f.get("leg")?)?,
            duty_factor: f.opt("dutyFactor", Node::f64)?,
            stances: f.get("stances")?.list(Node::pair)?,
            cycles: f.get("cycles")?.list(Node::pair)?,
        })
    };
    Ok(ModelEvents {
        gait: f.opt("gait", |v| v.str().map(str::to_string))?,
        hind_duty_factor: f.opt("hindDutyFactor", Node::f64)?,
        fore_lag_fraction: f.opt("foreLagFraction", Node::f64)?,
        legs: f.get("legs")?.list(leg)?,
        mean_cycles: f.get("meanCycles")?.list(Node::pair)?,
        spread: f.opt("spread", |v| v.list(spread))?.unwrap_or_default(),
    })
}

/// The first cap ([`crate::model::MAX_SIGNALS`], `MAX_BINS`, `MAX_TOTAL_BINS`) the document's
/// `signals` pass, as a setting's name and message, read without building anything and
/// stopping there. Anything else wrong (the syntax, a field of the wrong type) ends the count
/// without a verdict: the full read says what.
fn count_caps(text: &str) -> Option<(&'static str, String)> {
    use crate::model::{MAX_BINS, MAX_SIGNALS, MAX_TOTAL_BINS};
    let mut r = Reader::new(text);
    r.expect(b'{', "", "").ok()?;
    let mut first = true;
    let mut seen_signals = false;
    while let Some((key, _)) = r.next_key(first).ok()? {
        first = false;
        if key != "signals" {
            r.skip(1).ok()?;
        } else if seen_signals {
            return None;
        } else {
            seen_signals = true;
            r.expect(b'[', "", "").ok()?;
            let (mut count, mut total) = (0usize, 0usize);
            let mut first_signal = true;
            while r.more_elements(first_signal).ok()? {
                first_signal = false;
                r.expect(b'{', "", "").ok()?;
                let mut first_field = true;
                while let Some((field, _)) = r.next_key(first_field).ok()? {
                    first_field = false;
                    if field == "amplitude" || field == "phase" {
                        r.expect(b'[', "", "").ok()?;
                        let mut n = 0usize;
                        let mut first_bin = true;
                        while r.more_elements(first_bin).ok()? {
                            first_bin = false;
                            r.skip(3).ok()?;
                            n += 1;
                            if n > MAX_BINS + 1 {
                                return Some((
                                    "model.signals",
                                    format!(
                                        "a signal has more than {} bins (bins 0 ..= {MAX_BINS})",
                                        MAX_BINS + 1
                                    ),
                                ));
                            }
                            if !r.element_end().ok()? {
                                break;
                            }
                        }
                        if field == "amplitude" {
                            total += n;
                        }
                    } else {
                        r.skip(2).ok()?;
                    }
                    if !r.member_end().ok()? {
                        break;
                    }
                }
                count += 1;
                if count > MAX_SIGNALS {
                    return Some((
                        "model.signals",
                        format!("has more than {MAX_SIGNALS} signals"),
                    ));
                }
                if total > MAX_TOTAL_BINS {
                    return Some((
                        "model.signals",
                        format!("hold more than {MAX_TOTAL_BINS} bins in all"),
                    ));
                }
                if !r.element_end().ok()? {
                    break;
                }
            }
        }
        if !r.member_end().ok()? {
            break;
        }
    }
    None
}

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

/// A JSON value, shortened for a message.
fn clip_json(v: &Node) -> String {
    crate::chains::clip(&value::write(v, false))
}

/// The model JSON of a model the studio edited ([`to_json`]), with a `studio` object first
/// saying so: `components`, the `edits` made, the `harmonics` kept and the `note` a reader sees
/// before the numbers.
pub fn to_studio_json(model: &GaitModel, edits: &[HarmonicEdit], note: &str) -> String {
    // Keys in alphabetical order, as a serde_json value wrote them before.
    let edits = edits.iter().map(|e| {
        object(vec![
            ("gain", num(e.gain)),
            ("harmonic", uint(e.harmonic)),
            ("off", Node::new(Json::Bool(e.off))),
            ("shiftRad", num(e.shift_rad)),
            ("signal", string(&e.signal)),
        ])
    });
    let studio = write(
        &object(vec![
            ("components", uint(model.components)),
            ("edits", array(edits.collect())),
            ("harmonics", uint(model.components / model.repeats.max(1))),
            ("note", string(note)),
        ]),
        false,
    );
    let json = to_json(model);
    // The note first, so that a reader sees it before the numbers.
    match json.strip_prefix("{\n") {
        Some(rest) => format!("{{\n  \"studio\": {studio},\n{rest}"),
        None => json,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    /// The document as serde_json wrote it before [`value`] replaced it.
    #[derive(serde::Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Document<'a> {
        schema: &'static str,
        format: u32,
        fps: f64,
        stride_frames: usize,
        repeats: usize,
        components: usize,
        thesis_exact: bool,
        stride_model: StrideModel,
        period_s: f64,
        stride_s: f64,
        signals: &'a [SignalModel],
        #[serde(skip_serializing_if = "Option::is_none")]
        events: Option<&'a ModelEvents>,
    }

    #[test]
    fn the_text_is_serde_json_s() {
        let mut m = model();
        let plain = m.clone();
        m.fps = 29.97;
        m.signals[0].bias = -1.0e-7;
        m.signals[0].amplitude[2] = f64::NAN;
        m.signals[0].phase[3] = 1.0e21;
        m.signals[0].id.name = "a \"quoted\"\tname\u{1} é".into();
        m.signals[0].id.leg = None;
        m.stride_model = StrideModel::Mean;
        m.events = Some(ModelEvents {
            gait: Some("trot".into()),
            hind_duty_factor: None,
            fore_lag_fraction: Some(0.25),
            legs: vec![ModelLegEvents {
                leg: Leg::RearLeft,
                duty_factor: Some(0.6),
                stances: vec![[1, 5], [25, 29]],
                cycles: vec![],
            }],
            mean_cycles: vec![[0, 24]],
            spread: vec![SignalSpread {
                signal: "x".into(),
                mean: vec![1.5, -2.0e-9],
                sd: vec![0.25, 0.0],
                cycles: 3,
                partial_cycles: 2,
            }],
        });
        for m in [plain, m] {
            let doc = Document {
                schema: SCHEMA,
                format: m.format,
                fps: m.fps,
                stride_frames: m.stride_frames,
                repeats: m.repeats,
                components: m.components,
                thesis_exact: m.thesis_exact,
                stride_model: m.stride_model,
                period_s: m.period_s(),
                stride_s: m.stride_s(),
                signals: &m.signals,
                events: m.events.as_ref(),
            };
            assert_eq!(to_json(&m), serde_json::to_string_pretty(&doc).unwrap());
        }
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
