//! A gait model as a short, URL-safe string for the link fragment `#m=...`.
//!
//! # Format 1
//!
//! The string is base64 (URL-safe alphabet, no padding) of one format byte, [`LINK_FORMAT`],
//! followed by a raw deflate stream. The inflated payload is, with every integer an unsigned
//! LEB128 varint (`u`) or a zigzag-signed one (`s`):
//!
//! ```text
//! fps f64 LE | strideFrames u | repeats u | components u | flags u8 (bit 0 thesisExact, bit 1
//! strideModel "mean"; links written before bit 1 existed read as "one")
//! harmonics H u | signal count u
//! per signal: tag u8 | joint str | [name str] | [unit str] | startFrame u | step f32 LE
//!             bias s | a0 s | kept harmonics h u | h x (re s, im s)
//! ```
//!
//! `str` is a length `u` and that many UTF-8 bytes. The tag packs the leg (bits 0-2: 0 none,
//! 1 to 4 in [`Leg::ALL`] order, 5 the head chain; links written before the head chain never
//! hold 5 and read as before), the kind (bits 3-4), how the name is spelt (bits 5-6: 0
//! `<leg>.<joint>.<kind>`, 1 the joint itself, 2 written out) and whether the unit is the
//! kind's default (bit 7: `deg` for angles, `px` for translations; otherwise written out).
//!
//! # Format 2
//!
//! Format 1's payload followed by the rig's dimensions, so that the walk from a link keeps the
//! animal's proportions (a model alone has no segment lengths):
//!
//! ```text
//! leg count u | per leg: leg code u8 (1 to 5) | point count u | points str...
//!                        | segment lengths, 0.1 px each, u...
//! body length u (0.1 px) | body width u (0.1 px) | speed s (0.1 px/s)
//! ```
//!
//! # What is kept
//!
//! With R repeats only bins `R h` carry the stride's energy (docs/method.md, section 4), so the link
//! keeps the stride harmonics `h = 1 ..= H` (bins `R`, `2R`, ... `RH`) and bin 0, and drops the
//! bins in between (they hold only rounding noise for a model made by the pipeline). Each kept
//! bin is written as its complex coefficient `amplitude * e^(i phase)`, real and imaginary parts
//! rounded to a multiple of the signal's step, so that a harmonic's error is at most
//! `step / sqrt 2` whatever its size, and a small harmonic costs a byte or two. Trailing
//! harmonics that round to zero are not written. The step is [`ANGLE_STEP_DEG`] for angles,
//! [`LENGTH_STEP_PX`] for translations in px, and 1/4096 of the signal's largest coefficient
//! for any other unit. Bias and bin 0 are rounded to the same step.
//!
//! The decoded model has `components = R H` (with `H <= K / R`): the bins it holds.
//!
//! # Decoding is total
//!
//! [`decode`] returns `Ok` or an [`Error`] for any string: bad base64, an unknown format byte,
//! a damaged or truncated deflate stream, a payload inflating past [`MAX_PAYLOAD_BYTES`],
//! counts and lengths past the caps below, trailing bytes, non-finite numbers, and any model
//! that [`GaitModel::validate`] refuses.
//!
//! # The code
//!
//! This file has the formats' constants and codes, the checks before a link is written and the
//! calls; `link/write.rs` writes the payloads (rounding, varints, deflate, base64) and
//! `link/read.rs` reads them back (base64, inflating under a cap, every read checked).

mod read;
mod write;

use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::kinematics::{SignalId, SignalKind};
use crate::model::GaitModel;
use crate::rig::Rig;
use write::{model_payload, pack, walk_payload};

/// The format byte this version writes and reads.
pub const LINK_FORMAT: u8 = 1;
/// The format byte of a link that also carries the rig's dimensions.
pub const LINK_FORMAT_WITH_RIG: u8 = 2;
/// Most legs a rig in a link may have, and most points per leg.
pub const MAX_RIG_POINTS: usize = crate::rig::MAX_LEG_POINTS;
/// The step of the rig's lengths in a link, px.
pub const RIG_STEP_PX: f64 = 0.1;
/// Stride harmonics a link keeps by default: all 50 of a default model (K = 250, R = 5);
/// rounding, not truncation, then decides what a harmonic costs (README, "Sharing and
/// exports", has the trade-off).
pub const DEFAULT_HARMONICS: usize = 50;
/// Rounding step of angle coefficients, degrees.
pub const ANGLE_STEP_DEG: f64 = 0.01;
/// Rounding step of translation coefficients in px, px.
pub const LENGTH_STEP_PX: f64 = 0.02;
/// The longest string [`decode`] reads, characters.
pub const MAX_LINK_CHARS: usize = 1 << 20;
/// The largest payload [`decode`] inflates, bytes: past it the link is refused.
pub const MAX_PAYLOAD_BYTES: usize = 1 << 20;
/// The most signals a link may hold: every model's cap ([`crate::model::MAX_SIGNALS`]).
pub const MAX_SIGNALS: usize = crate::model::MAX_SIGNALS;
/// The most bins (`R H`) per signal a link may expand to ([`crate::model::MAX_BINS`]).
pub const MAX_BINS: usize = crate::model::MAX_BINS;
/// The most bins over all signals a decoded model may hold ([`crate::model::MAX_TOTAL_BINS`]).
pub const MAX_TOTAL_BINS: usize = crate::model::MAX_TOTAL_BINS;
/// The longest name, joint or unit in a link, bytes.
pub const MAX_STRING_BYTES: usize = 256;
/// The largest start frame a link may give.
pub const MAX_START_FRAME: usize = 10_000_000;

/// How much of a model a link keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkOptions {
    /// Stride harmonics H kept (bins `R`, `2R`, ... `RH`); bin 0 is always kept.
    pub harmonics: usize,
    /// Rounding step of angle coefficients and biases, degrees.
    pub angle_step_deg: f64,
    /// Rounding step of px translation coefficients and biases, px.
    pub length_step_px: f64,
}

impl Default for LinkOptions {
    fn default() -> Self {
        LinkOptions {
            harmonics: DEFAULT_HARMONICS,
            angle_step_deg: ANGLE_STEP_DEG,
            length_step_px: LENGTH_STEP_PX,
        }
    }
}

/// Encodes a model for the link fragment with the default precision (the caller adds `#m=`).
///
/// # Errors
///
/// A model [`decode`] would refuse ([`check_encodable`]).
pub fn encode(model: &GaitModel) -> Result<String> {
    encode_with(model, &LinkOptions::default())
}

/// Encodes a model keeping what `options` says.
///
/// # Errors
///
/// A model [`decode`] would refuse ([`check_encodable`]).
pub fn encode_with(model: &GaitModel, options: &LinkOptions) -> Result<String> {
    check_encodable(model)?;
    let w = model_payload(model, options);
    opens(pack(LINK_FORMAT, &w))
}

/// Refuses a model whose link [`decode`] would refuse, before it is written: what
/// `GaitModel::validate` refuses (non-finite numbers, fps, counts past the caps the decoder
/// reads with), names, joints and units over [`MAX_STRING_BYTES`] (the writer would cut them,
/// and two long names with the same start would come back as one name twice), duplicate
/// names and start frames past [`MAX_START_FRAME`].
///
/// # Errors
///
/// A setting error naming the model's field, or a track error naming the signal.
pub fn check_encodable(model: &GaitModel) -> Result<()> {
    model.validate()?;
    let mut names = std::collections::HashSet::new();
    for s in &model.signals {
        let clip = crate::chains::clip(&s.id.name);
        for (what, text) in [
            ("name", &s.id.name),
            ("joint", &s.id.joint),
            ("unit", &s.id.unit),
        ] {
            if text.len() > MAX_STRING_BYTES {
                return Err(Error::track(
                    clip,
                    format!(
                        "its {what} is {} bytes long, more than the {MAX_STRING_BYTES} a link holds",
                        text.len()
                    ),
                ));
            }
        }
        if s.start_frame > MAX_START_FRAME {
            return Err(Error::track(
                clip,
                format!(
                    "starts at frame {}, past the {MAX_START_FRAME} a link holds",
                    s.start_frame
                ),
            ));
        }
        if !names.insert(s.id.name.as_str()) {
            return Err(Error::track(
                clip,
                "is the name of two signals: a link needs one",
            ));
        }
    }
    Ok(())
}

/// The link written, once the decoder has read it back: whatever check above misses, a link
/// that would not open is never handed out (the encoder and the decoder share one set of
/// limits by construction).
fn opens(link: String) -> Result<String> {
    match decode_walk(&link) {
        Ok(_) => Ok(link),
        Err(e) => Err(Error::setting(
            "link",
            format!("this model cannot be shared as a link, which would not open: {e}"),
        )),
    }
}

/// Encodes a model and the rig it walks on (format 2), with the default precision.
///
/// # Errors
///
/// A model [`decode`] would refuse ([`check_encodable`]), or a rig `Rig::validate` refuses
/// (70-point legs, a 1e300 px segment).
pub fn encode_walk(model: &GaitModel, rig: &Rig) -> Result<String> {
    check_encodable(model)?;
    rig.validate()?;
    for l in rig.legs.iter().chain(&rig.head) {
        if let Some(p) = l.points.iter().find(|p| p.len() > MAX_STRING_BYTES) {
            return Err(Error::setting(
                "rig.legs",
                format!(
                    "{}: the point \"{}\" is {} bytes long, more than the {MAX_STRING_BYTES} a link holds",
                    l.leg,
                    crate::chains::clip(p),
                    p.len()
                ),
            ));
        }
    }
    opens(pack(LINK_FORMAT_WITH_RIG, &walk_payload(model, rig)))
}

/// Decodes a link fragment (with or without a leading `#m=`, or a whole URL holding one).
///
/// # Errors
///
/// A damaged, truncated, unknown-version or oversized link, or a model that does not validate.
pub fn decode(link: &str) -> Result<GaitModel> {
    decode_walk(link).map(|(model, _)| model)
}

/// Decodes a link into its model and, for a format 2 link, the rig's dimensions.
///
/// # Errors
///
/// As [`decode`], and a rig that does not validate ([`Rig::validate`]).
pub fn decode_walk(link: &str) -> Result<(GaitModel, Option<Rig>)> {
    let (format, payload) = read::unpack(link)?;
    let (model, rig) = read::model_and_rig(format, &payload)?;
    model.validate()?;
    if let Some(r) = &rig {
        r.validate()?;
    }
    Ok((model, rig))
}

/// A leg's code in a link: 1 to 4 in [`Leg::ALL`] order, 5 the head chain.
fn leg_code(leg: Leg) -> u8 {
    Leg::WITH_HEAD
        .iter()
        .position(|&x| x == leg)
        .map_or(0, |i| i as u8 + 1)
}

/// The kind's code in the tag.
fn kind_code(kind: SignalKind) -> u8 {
    match kind {
        SignalKind::Angle => 0,
        SignalKind::X => 1,
        SignalKind::Y => 2,
    }
}

/// The unit a kind has unless it says otherwise.
fn default_unit(kind: SignalKind) -> &'static str {
    match kind {
        SignalKind::Angle => "deg",
        SignalKind::X | SignalKind::Y => "px",
    }
}

/// A signal's identity from its decoded fields (the encoder's inverse, also of the tests'
/// random models).
fn signal_id(
    name: String,
    leg: Option<Leg>,
    joint: String,
    kind: SignalKind,
    unit: String,
) -> SignalId {
    SignalId {
        name,
        leg,
        joint,
        kind,
        unit,
    }
}

#[cfg(test)]
mod tests {
    use base64::engine::general_purpose::URL_SAFE_NO_PAD;
    use base64::Engine;

    use super::write::{put_s, put_str, put_u, step_for};
    use super::*;
    use crate::limits::StrideModel;
    use crate::model::{SignalModel, MODEL_FORMAT};
    use crate::rig::RigLeg;

    /// A small deterministic generator (xorshift64*), so that the property test needs no crate.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
    }

    fn random_model(rng: &mut Rng) -> GaitModel {
        let repeats = 1 + rng.below(8);
        // At most the 50 harmonics a default link keeps, so that only rounding differs.
        let components = rng.below(120.min(50 * repeats + 1));
        let n = rng.below(9);
        let mut signals = Vec::new();
        for i in 0..n {
            let leg = match rng.below(6) {
                0 => None,
                l => Some(Leg::WITH_HEAD[l - 1]),
            };
            let kind = [SignalKind::Angle, SignalKind::X, SignalKind::Y][rng.below(3)];
            let joint = ["Withers", "LeftKnee", "hock", "Fessel ü", "a,b"][rng.below(5)];
            let name = match (rng.below(3), leg) {
                (0, Some(l)) => format!("{l}.{joint}{i}.{}", kind.name()),
                (1, _) => format!("{joint}{i}"),
                _ => format!("signal {i} of {joint}"),
            };
            let joint = if name.starts_with(joint) && !name.contains(' ') {
                name.clone()
            } else {
                format!("{joint}{i}")
            };
            let unit = match (kind, rng.below(4)) {
                (_, 0) => "mm".to_string(),
                (SignalKind::Angle, _) => "deg".into(),
                _ => "px".into(),
            };
            let scale = [0.01, 1.0, 30.0, 400.0][rng.below(4)];
            let mut amplitude = vec![0.0; components + 1];
            let mut phase = vec![0.0; components + 1];
            for k in 0..=components {
                if k % repeats == 0 {
                    amplitude[k] = scale * rng.unit() / (1 + k / repeats) as f64;
                    phase[k] = if k == 0 {
                        [0.0, std::f64::consts::PI][rng.below(2)]
                    } else {
                        (rng.unit() - 0.5) * std::f64::consts::TAU
                    };
                }
            }
            signals.push(SignalModel {
                id: super::signal_id(name, leg, joint, kind, unit),
                bias: (rng.unit() - 0.5) * 720.0,
                start_frame: rng.below(500),
                amplitude,
                phase,
            });
        }
        GaitModel {
            format: MODEL_FORMAT,
            fps: [15.0, 24.0, 29.97, 120.0, 0.5][rng.below(5)],
            stride_frames: 2 + rng.below(100),
            repeats,
            components,
            thesis_exact: rng.below(2) == 1,
            stride_model: if rng.below(2) == 1 {
                StrideModel::Mean
            } else {
                StrideModel::One
            },
            signals,
            events: None,
        }
    }

    /// The largest error the link's rounding allows at any time for one signal.
    fn bound(step: f64, harmonics: usize) -> f64 {
        step * (1.0 + harmonics as f64 * std::f64::consts::FRAC_1_SQRT_2) + step / 2.0 + 1e-9
    }

    #[test]
    fn round_trip_over_many_models() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for case in 0..300 {
            let m = random_model(&mut rng);
            let link = encode(&m).unwrap();
            let d = decode(&link).unwrap_or_else(|e| panic!("case {case}: {e}"));
            d.validate().unwrap();
            assert_eq!(d.fps, m.fps);
            assert_eq!(
                (d.stride_frames, d.repeats, d.thesis_exact, d.signals.len()),
                (m.stride_frames, m.repeats, m.thesis_exact, m.signals.len())
            );
            assert_eq!(d.stride_model, m.stride_model, "case {case}");
            let h = (m.components / m.repeats).min(DEFAULT_HARMONICS);
            assert_eq!(d.components, h * m.repeats, "case {case}");
            for (a, b) in m.signals.iter().zip(&d.signals) {
                assert_eq!(
                    (
                        &a.id.name,
                        a.id.leg,
                        &a.id.joint,
                        a.id.kind,
                        &a.id.unit,
                        a.start_frame
                    ),
                    (
                        &b.id.name,
                        b.id.leg,
                        &b.id.joint,
                        b.id.kind,
                        &b.id.unit,
                        b.start_frame
                    ),
                    "case {case}"
                );
                let step = f64::from(step_for(a, m.repeats, h, &LinkOptions::default()) as f32);
                assert!((a.bias - b.bias).abs() <= step / 2.0 + 1e-9, "case {case}");
                for i in 0..40 {
                    let t = i as f64 * 0.173;
                    let e = (m.value(a, t, 0.0) - d.value(b, t, 0.0)).abs();
                    assert!(e <= bound(step, h), "case {case} {}: {e}", a.id.name);
                }
            }
            // The decoded model survives another trip: its links carry the same model.
            let again = decode(&encode(&d).unwrap()).unwrap();
            assert_eq!(again.signals.len(), d.signals.len());
            for (a, b) in d.signals.iter().zip(&again.signals) {
                let step = f64::from(step_for(a, d.repeats, h, &LinkOptions::default()) as f32);
                for i in 0..10 {
                    let t = i as f64 * 0.31;
                    let e = (d.value(a, t, 0.0) - again.value(b, t, 0.0)).abs();
                    assert!(e <= bound(step, h), "case {case} again: {e}");
                }
            }
        }
    }

    fn small_model() -> GaitModel {
        let mut rng = Rng(7);
        loop {
            let m = random_model(&mut rng);
            if m.signals.len() >= 2 && m.components >= m.repeats {
                return m;
            }
        }
    }

    /// A link of format 1 around any payload.
    fn wrap(payload: &[u8]) -> String {
        let mut b = vec![LINK_FORMAT];
        b.extend(miniz_oxide::deflate::compress_to_vec(payload, 6));
        URL_SAFE_NO_PAD.encode(b)
    }

    /// The payload header: fps, L, R, K, flags, H, signal count.
    fn header(fps: f64, l: u64, r: u64, k: u64, flags: u8, h: u64, n: u64) -> Vec<u8> {
        let mut w = fps.to_le_bytes().to_vec();
        put_u(&mut w, l);
        put_u(&mut w, r);
        put_u(&mut w, k);
        w.push(flags);
        put_u(&mut w, h);
        put_u(&mut w, n);
        w
    }

    /// One standard angle signal of `h` harmonics all equal to (re, im).
    fn signal(w: &mut Vec<u8>, joint: &str, step: f32, h: u64, re: i64) {
        // Leg front-left, kind angle, standard name, default unit.
        w.push(1 | (1 << 7));
        put_str(w, joint);
        put_u(w, 0);
        w.extend_from_slice(&step.to_le_bytes());
        put_s(w, 100);
        put_s(w, 0);
        put_u(w, h);
        for _ in 0..h {
            put_s(w, re);
            put_s(w, 0);
        }
    }

    fn err(link: &str) -> String {
        match decode(link) {
            Ok(_) => panic!("{link:?} decoded"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn prefixes_and_urls_are_accepted() {
        let m = small_model();
        let s = encode(&m).unwrap();
        let d = decode(&s).unwrap();
        for variant in [
            format!("#m={s}"),
            format!("m={s}"),
            format!("https://example.org/gaitwave/#m={s}"),
            format!("  #m={s}\n"),
            format!("#m={s}&other=1"),
        ] {
            assert_eq!(decode(&variant).unwrap(), d, "{variant}");
        }
    }

    #[test]
    fn the_builder_is_a_valid_link() {
        let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
        signal(&mut w, "knee", 0.01, 2, 100);
        let m = decode(&wrap(&w)).unwrap();
        assert_eq!(m.signals[0].id.name, "front-left.knee.angle");
        assert!((m.signals[0].amplitude[5] - 1.0).abs() < 1e-6);
        assert_eq!(m.components, 10);
    }

    #[test]
    fn links_before_the_stride_model_read_as_one_stride() {
        // Flags 0 and 1 are what every link written before `strideModel` holds.
        for (flags, thesis, model) in [
            (0, false, StrideModel::One),
            (1, true, StrideModel::One),
            (2, false, StrideModel::Mean),
            (3, true, StrideModel::Mean),
        ] {
            let mut w = header(15.0, 24, 5, 10, flags, 2, 1);
            signal(&mut w, "knee", 0.01, 2, 100);
            let m = decode(&wrap(&w)).unwrap();
            assert_eq!(
                (m.thesis_exact, m.stride_model),
                (thesis, model),
                "flags {flags}"
            );
            assert_eq!(decode(&encode(&m).unwrap()).unwrap().stride_model, model);
        }
        let mut w = header(15.0, 24, 5, 10, 4, 2, 1);
        signal(&mut w, "knee", 0.01, 2, 100);
        assert!(err(&wrap(&w)).contains("unknown flags 0x4"));
    }

    #[test]
    fn damaged_text_is_refused() {
        assert!(err("").contains("empty"));
        assert!(err("#m=").contains("empty"));
        assert!(err("#m=ab$cd").contains("base64"));
        assert!(err("a").contains("base64"));
        assert!(err("#m=A").contains("base64"));
        let long = "A".repeat(MAX_LINK_CHARS + 1);
        assert!(err(&long).contains("characters"));
    }

    #[test]
    fn a_walk_link_carries_the_rig() {
        let (m, rig) = (small_model(), crate::rig::one_leg_rig());
        let s = encode_walk(&m, &rig).unwrap();
        assert_eq!(URL_SAFE_NO_PAD.decode(&s).unwrap()[0], LINK_FORMAT_WITH_RIG);
        let (back, back_rig) = decode_walk(&s).unwrap();
        assert_eq!(
            back,
            decode(&encode(&m).unwrap()).unwrap(),
            "the same model as format 1"
        );
        let r = back_rig.expect("a rig");
        assert_eq!(r.legs[0].points, rig.legs[0].points);
        for (a, b) in r.legs[0].segment_px.iter().zip(&rig.legs[0].segment_px) {
            assert!((a - b).abs() <= RIG_STEP_PX / 2.0 + 1e-12);
        }
        assert!((r.speed_px_per_s - rig.speed_px_per_s).abs() <= RIG_STEP_PX / 2.0 + 1e-12);
        // A format 1 link has no rig; every cut of a format 2 link is refused.
        assert!(decode_walk(&encode(&m).unwrap()).unwrap().1.is_none());
        for cut in 0..s.len() {
            let _ = decode_walk(&s[..cut]);
        }
    }

    #[test]
    fn a_walk_link_carries_the_head_chain() {
        let mut m = small_model();
        let mut head_angle = m.signals[0].clone();
        head_angle.id.leg = Some(Leg::Head);
        head_angle.id.joint = "Poll".into();
        head_angle.id.name = "head.Poll.angle".into();
        m.signals.push(head_angle);
        let mut rig = crate::rig::one_leg_rig();
        rig.head = Some(RigLeg {
            leg: Leg::Head,
            points: vec!["Withers".into(), "Poll".into(), "Nostril".into()],
            segment_px: vec![180.25, 61.5],
        });
        let s = encode_walk(&m, &rig).unwrap();
        let (back, r) = decode_walk(&s).unwrap();
        let h = back.signals.last().unwrap();
        assert_eq!(
            (h.id.leg, h.id.name.as_str()),
            (Some(Leg::Head), "head.Poll.angle")
        );
        let r = r.unwrap();
        assert_eq!(r.legs.len(), 1, "the head is not a leg");
        let head = r.head.unwrap();
        assert_eq!(head.points, rig.head.as_ref().unwrap().points);
        assert!((head.segment_px[0] - 180.25).abs() <= RIG_STEP_PX / 2.0 + 1e-12);
        // A rig without a head writes the bytes it always did: the head adds one entry.
        let plain = encode_walk(&m, &crate::rig::one_leg_rig()).unwrap();
        assert!(plain.len() < s.len());
        assert!(decode_walk(&plain).unwrap().1.unwrap().head.is_none());
        // A head given twice is refused.
        let mut twice = rig.clone();
        twice.legs.push(twice.head.clone().unwrap());
        assert!(encode_walk(&m, &twice).is_err());
        let unchecked = pack(LINK_FORMAT_WITH_RIG, &walk_payload(&m, &twice));
        assert!(decode_walk(&unchecked)
            .unwrap_err()
            .to_string()
            .contains("twice"));
    }

    #[test]
    fn damaged_rigs_are_refused() {
        let m = small_model();
        let mut twice = crate::rig::one_leg_rig();
        twice.legs.push(twice.legs[0].clone());
        // The decoder refuses them in a link written past the encoder's checks...
        let unchecked = |rig: &Rig| pack(LINK_FORMAT_WITH_RIG, &walk_payload(&m, rig));
        assert!(decode_walk(&unchecked(&twice))
            .unwrap_err()
            .to_string()
            .contains("twice"));
        // ... and the encoder refuses to write them.
        assert!(encode_walk(&m, &twice)
            .unwrap_err()
            .to_string()
            .contains("twice"));
        let mut one_point = crate::rig::one_leg_rig();
        one_point.legs[0].points.truncate(1);
        one_point.legs[0].segment_px.clear();
        assert!(decode_walk(&unchecked(&one_point))
            .unwrap_err()
            .to_string()
            .contains("fewer than 2"));
        assert!(encode_walk(&m, &one_point).is_err());
    }

    #[test]
    fn unknown_formats_are_refused() {
        let s = encode(&small_model()).unwrap();
        let mut b = URL_SAFE_NO_PAD.decode(&s).unwrap();
        for f in [0u8, 3, 255] {
            b[0] = f;
            let e = err(&URL_SAFE_NO_PAD.encode(&b));
            assert!(e.contains(&format!("format {f}")), "{e}");
        }
    }

    #[test]
    fn truncated_and_corrupt_links_are_refused() {
        let s = encode(&small_model()).unwrap();
        // Every cut of the text gives an error, never a panic.
        for cut in 0..s.len() {
            let _ = decode(&s[..cut]).map(|_| panic!("cut at {cut} decoded"));
        }
        let e = err(&s[..s.len() / 2]);
        assert!(e.contains("truncated") || e.contains("damaged"), "{e}");
        // Flipping any single byte gives Ok or Err, never a panic (deflate has no checksum,
        // so a flip inside a literal may decode to another valid model).
        let b = URL_SAFE_NO_PAD.decode(&s).unwrap();
        for i in 1..b.len() {
            for bit in [0x01u8, 0x10, 0x80] {
                let mut c = b.clone();
                c[i] ^= bit;
                let _ = decode(&URL_SAFE_NO_PAD.encode(&c));
            }
        }
        // Not deflate at all.
        let mut junk = vec![LINK_FORMAT];
        junk.extend_from_slice(&[0xff; 40]);
        assert!(err(&URL_SAFE_NO_PAD.encode(&junk)).contains("damaged"));
    }

    #[test]
    fn a_decompression_bomb_is_capped() {
        // 8 MiB of zeros deflate to a few kB: the inflater stops at the cap.
        let zeros = vec![0u8; 8 << 20];
        let link = wrap(&zeros);
        assert!(link.len() < 20_000);
        assert!(err(&link).contains("more than"));
    }

    #[test]
    fn absurd_counts_are_refused() {
        let cases: Vec<(Vec<u8>, &str)> = vec![
            (header(15.0, 24, 5, 250, 0, 50, 1_000_000), "signal count"),
            (header(15.0, 24, 5, 250, 0, 1 << 40, 1), "harmonic count"),
            (header(15.0, 24, 0, 250, 0, 5, 1), "repeats is 0"),
            (header(15.0, 24, 99, 250, 0, 5, 1), "repeats"),
            (header(15.0, 1 << 50, 5, 250, 0, 5, 1), "strideFrames"),
            (header(15.0, 24, 64, 1 << 19, 0, 2000, 1), "bins"),
            (header(15.0, 24, 5, 10, 0, 5, 1), "components"),
            (header(15.0, 24, 5, 1 << 19, 0, 10_000, 1000), "in all"),
            (header(15.0, 24, 5, 250, 7, 5, 1), "flags"),
            (header(15.0, 24, 5, 250, 0, 5, 3), "ends inside"),
        ];
        for (payload, part) in cases {
            let e = err(&wrap(&payload));
            assert!(e.contains(part), "{part:?} not in {e:?}");
        }
        // A varint of more than 64 bits.
        let mut w = 15.0f64.to_le_bytes().to_vec();
        w.extend_from_slice(&[0xff; 11]);
        assert!(err(&wrap(&w)).contains("not a valid number"));
        // A string longer than the cap.
        let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
        w.push(1 | (1 << 7));
        put_u(&mut w, 10_000);
        assert!(err(&wrap(&w)).contains("length of signal 1's joint"));
    }

    #[test]
    fn bad_numbers_and_fields_are_refused() {
        let one = |fps: f64, step: f32, re: i64| {
            let mut w = header(fps, 24, 5, 10, 0, 2, 1);
            signal(&mut w, "knee", step, 2, re);
            wrap(&w)
        };
        assert!(err(&one(f64::NAN, 0.01, 1)).contains("fps"));
        assert!(err(&one(f64::INFINITY, 0.01, 1)).contains("fps"));
        assert!(err(&one(-15.0, 0.01, 1)).contains("fps"));
        assert!(err(&one(15.0, f32::NAN, 1)).contains("step"));
        assert!(err(&one(15.0, 0.0, 1)).contains("step"));
        assert!(err(&one(15.0, -1.0, 1)).contains("step"));
        // The largest parts stay finite (f32 step times i64 is below 1e58), but far outside the
        // model's number envelope: a clear error, not a panic and not a clamped value.
        let e = err(&one(15.0, f32::MAX, i64::MAX / 2));
        assert!(e.contains("outside the model's range"), "{e}");
        // Bad tags.
        for (tag, part) in [
            (6u8 | (1 << 7), "leg code 6"),
            (1 | (3 << 3) | (1 << 7), "kind code 3"),
            (1 | (3 << 5) | (1 << 7), "name code 3"),
            (1 << 7, "name code 0"),
        ] {
            let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
            w.push(tag);
            put_str(&mut w, "knee");
            assert!(err(&wrap(&w)).contains(part), "{part}");
        }
        // Not UTF-8.
        let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
        w.push(1 | (1 << 7));
        put_u(&mut w, 2);
        w.extend_from_slice(&[0xc3, 0x28]);
        assert!(err(&wrap(&w)).contains("UTF-8"));
        // Two signals of one name.
        let mut w = header(15.0, 24, 5, 10, 0, 2, 2);
        signal(&mut w, "knee", 0.01, 2, 1);
        signal(&mut w, "knee", 0.01, 2, 1);
        assert!(err(&wrap(&w)).contains("two signals"));
        // More harmonics than the header allows.
        let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
        signal(&mut w, "knee", 0.01, 3, 1);
        assert!(err(&wrap(&w)).contains("harmonic count"));
        // Trailing bytes.
        let mut w = header(15.0, 24, 5, 10, 0, 2, 1);
        signal(&mut w, "knee", 0.01, 2, 1);
        w.push(0);
        assert!(err(&wrap(&w)).contains("unexpected bytes"));
    }

    #[test]
    fn encoding_never_panics_on_odd_models() {
        let mut m = small_model();
        m.signals[0].amplitude[0] = f64::NAN;
        m.signals[0].bias = f64::INFINITY;
        m.signals[1].id.unit = "m".into();
        m.signals[1].amplitude.iter_mut().for_each(|a| *a = 0.0);
        m.signals[1].id.name = "x".repeat(1000);
        // A non-finite model is refused, not written with NaN as 0 (issue 15, case 2).
        let e = encode(&m).unwrap_err().to_string();
        assert!(e.contains("non-finite"), "{e}");
        m.signals[0].amplitude[0] = 0.0;
        m.signals[0].bias = 0.0;
        // Whatever payload the writer makes of an odd model reads back as Ok or a clear Err.
        let _ = decode(&pack(
            LINK_FORMAT,
            &model_payload(&m, &LinkOptions::default()),
        ));
        m.repeats = 0;
        m.components = 0;
        assert!(encode(&m).is_err());
        let _ = decode(&pack(
            LINK_FORMAT,
            &model_payload(&m, &LinkOptions::default()),
        ));
    }

    /// A string of exactly `bytes` bytes (two-byte letters and one ASCII digit run), unique by
    /// `i`, and long names of one start differ only at their end.
    fn long_text(i: usize, bytes: usize, rng: &mut Rng) -> String {
        let tail = format!("#{i}");
        let mut t = String::new();
        while t.len() + 2 + tail.len() <= bytes {
            t.push(['é', 'ü', 'ß'][rng.below(3)]);
        }
        while t.len() + tail.len() < bytes {
            t.push('a');
        }
        t + &tail
    }

    /// A model and a rig at the limits the decoder reads: `signals` signals with names and
    /// joints of 256 bytes, start frames up to 10^7, K up to the total-bin cap, legs of 64
    /// points and segments up to the rig's size cap.
    fn model_at_limits(rng: &mut Rng, signals: usize) -> (GaitModel, Rig) {
        let repeats = 1 + rng.below(64);
        let per_signal = (MAX_TOTAL_BINS / signals).min(MAX_BINS + 1) - 1;
        let components = (per_signal / repeats) * repeats;
        let mut model = small_model();
        model.repeats = repeats;
        model.components = components;
        model.fps = [crate::limits::MIN_FPS, crate::limits::MAX_FPS, 29.97][rng.below(3)];
        model.signals = (0..signals)
            .map(|i| {
                let mut s = small_model().signals[0].clone();
                s.id.leg = None;
                s.id.name = long_text(i, MAX_STRING_BYTES, rng);
                s.id.joint = long_text(i + 1, MAX_STRING_BYTES - rng.below(2), rng);
                s.id.unit = long_text(0, MAX_STRING_BYTES, rng);
                s.start_frame = MAX_START_FRAME - rng.below(2);
                s.amplitude = vec![0.0; components + 1];
                s.phase = vec![0.0; components + 1];
                // A few harmonics, so that the payload stays far below its 1 MiB cap.
                for h in [1, 2, 1 + rng.below(DEFAULT_HARMONICS)] {
                    if h * repeats <= components {
                        s.amplitude[h * repeats] = 1.0 + rng.unit() * 90.0;
                        s.phase[h * repeats] = rng.unit() * 3.0;
                    }
                }
                s
            })
            .collect();
        let leg = |l: Leg, rng: &mut Rng| RigLeg {
            leg: l,
            points: (0..crate::rig::MAX_LEG_POINTS)
                .map(|p| long_text(p, 1 + rng.below(MAX_STRING_BYTES), rng))
                .collect(),
            segment_px: (1..crate::rig::MAX_LEG_POINTS)
                .map(|_| 1.0 + rng.unit() * (crate::rig::MAX_RIG_PX - 1.0))
                .collect(),
        };
        let rig = Rig {
            legs: Leg::ALL.iter().map(|&l| leg(l, rng)).collect(),
            head: Some(leg(Leg::Head, rng)),
            body_length_px: crate::rig::MAX_RIG_PX,
            body_width_px: rng.unit() * 100.0,
            speed_px_per_s: -crate::rig::MAX_RIG_PX,
        };
        (model, rig)
    }

    #[test]
    fn models_at_the_limits_round_trip() {
        let mut rng = Rng(0x5eed_0f11_75aa);
        for (case, signals) in [1, 7, 300, MAX_SIGNALS].into_iter().enumerate() {
            let (m, rig) = model_at_limits(&mut rng, signals);
            let link = encode_walk(&m, &rig).unwrap_or_else(|e| panic!("case {case}: {e}"));
            let (d, r) = decode_walk(&link).unwrap();
            assert_eq!(d.signals.len(), signals);
            assert_eq!(d.repeats, m.repeats);
            for (a, b) in m.signals.iter().zip(&d.signals) {
                assert_eq!(a.id, b.id, "case {case}");
                assert_eq!(a.start_frame, b.start_frame);
                for k in 0..=d.components {
                    let e = (a.amplitude[k] - b.amplitude[k]).abs();
                    assert!(e < 0.02, "case {case} bin {k}: {e}");
                }
            }
            let r = r.unwrap();
            assert_eq!(r.legs.len(), rig.legs.len());
            assert_eq!(r.head.is_some(), rig.head.is_some());
            for (a, b) in rig
                .legs
                .iter()
                .chain(&rig.head)
                .zip(r.legs.iter().chain(&r.head))
            {
                assert_eq!((a.leg, &a.points), (b.leg, &b.points));
                for (x, y) in a.segment_px.iter().zip(&b.segment_px) {
                    assert!((x - y).abs() <= RIG_STEP_PX / 2.0 + 1e-6 * x, "{x} {y}");
                }
            }
            assert!((r.body_length_px - rig.body_length_px).abs() <= RIG_STEP_PX / 2.0);
            assert!((r.speed_px_per_s - rig.speed_px_per_s).abs() <= RIG_STEP_PX / 2.0);
        }
    }

    #[test]
    fn the_encoder_refuses_what_the_decoder_would() {
        // Issue 15, case 5: each of these was written, and the link never opened (or, for
        // the segment, opened as 1.8e18 px).
        let mut rng = Rng(7);
        let (m, rig) = model_at_limits(&mut rng, 3);
        let refused = |m: &GaitModel, rig: &Rig| encode_walk(m, rig).unwrap_err().to_string();
        let (mut many, _) = model_at_limits(&mut rng, MAX_SIGNALS);
        many.signals.push(many.signals[0].clone());
        many.signals[MAX_SIGNALS].id.name = "one more".into();
        many.signals
            .iter_mut()
            .for_each(|s| s.amplitude.truncate(2));
        many.signals.iter_mut().for_each(|s| s.phase.truncate(2));
        many.components = 1;
        let e = encode(&many).unwrap_err().to_string();
        assert_eq!(e, "setting model.signals: has 1025 signals, more than 1024");
        // Two names over 256 bytes with the same start.
        let mut long = m.clone();
        let start = "x".repeat(MAX_STRING_BYTES);
        long.signals[0].id.name = format!("{start}a");
        long.signals[1].id.name = format!("{start}b");
        let e = refused(&long, &rig);
        assert!(
            e.contains("its name is 257 bytes long, more than the 256 a link holds"),
            "{e}"
        );
        let mut joint = m.clone();
        joint.signals[2].id.joint = "j".repeat(300);
        assert!(refused(&joint, &rig).contains("its joint is 300 bytes"));
        let mut late = m.clone();
        late.signals[0].start_frame = MAX_START_FRAME + 1;
        assert!(refused(&late, &rig).contains("past the 10000000 a link holds"));
        let mut twice = m.clone();
        twice.signals[1].id.name = twice.signals[0].id.name.clone();
        assert!(refused(&twice, &rig).contains("is the name of two signals"));
        // A rig leg of 70 points, a segment of 1e300 px.
        let mut points = rig.clone();
        points.legs[0].points = (0..70).map(|i| format!("p{i}")).collect();
        points.legs[0].segment_px = vec![10.0; 69];
        let e = refused(&m, &points);
        assert!(e.contains("has 70 points, more than 64"), "{e}");
        let mut huge = rig.clone();
        huge.legs[1].segment_px[0] = 1e300;
        let e = refused(&m, &huge);
        assert!(
            e.contains("rig.legs: front-right: segment lengths must be positive"),
            "{e}"
        );
        assert!(e.ends_with("got 1e300"), "{e}");
        let mut named = rig.clone();
        named.legs[2].points[3] = "p".repeat(MAX_STRING_BYTES + 1);
        assert!(refused(&m, &named).contains("is 257 bytes long"));
        // A NaN model is refused, not written as 0.
        let mut nan = m.clone();
        nan.signals[0].amplitude[1] = f64::NAN;
        assert!(refused(&nan, &rig).contains("non-finite"));
        // And the model at the limits itself is written.
        assert!(encode_walk(&m, &rig).is_ok());
    }

    #[test]
    fn bytes_after_the_deflate_stream_are_refused() {
        let s = encode(&small_model()).unwrap();
        let mut b = URL_SAFE_NO_PAD.decode(&s).unwrap();
        assert!(decode(&URL_SAFE_NO_PAD.encode(&b)).is_ok());
        for extra in [&[0u8][..], &[1, 2, 3], &[0xff; 40]] {
            let mut c = b.clone();
            c.extend_from_slice(extra);
            assert_eq!(
                err(&URL_SAFE_NO_PAD.encode(&c)),
                format!(
                    "setting link: is damaged ({} bytes after the end of its compressed data)",
                    extra.len()
                )
            );
        }
        // A walk link too.
        b = URL_SAFE_NO_PAD
            .decode(encode_walk(&small_model(), &crate::rig::one_leg_rig()).unwrap())
            .unwrap();
        b.push(0);
        assert!(err(&URL_SAFE_NO_PAD.encode(&b)).contains("1 bytes after the end"));
    }
}
