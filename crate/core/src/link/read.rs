//! Reading a link: its text to the payload (the prefixes, base64, the format byte, inflating
//! under a cap), and the payload to a model and a rig, every read checked against the bytes
//! left and the caps.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;

use super::{
    default_unit, signal_id, LINK_FORMAT, LINK_FORMAT_WITH_RIG, MAX_BINS, MAX_LINK_CHARS,
    MAX_PAYLOAD_BYTES, MAX_RIG_POINTS, MAX_SIGNALS, MAX_START_FRAME, MAX_STRING_BYTES,
    MAX_TOTAL_BINS, RIG_STEP_PX,
};
use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::kinematics::SignalKind;
use crate::limits::StrideModel;
use crate::model::{GaitModel, SignalModel, MODEL_FORMAT};
use crate::rig::{Rig, RigLeg};

/// A link's format byte and inflated payload, from the link fragment (with or without a
/// leading `#m=`, or a whole URL holding one).
///
/// # Errors
///
/// A link too long, empty, not base64, of an unknown format, or whose compressed data is
/// damaged, truncated, followed by other bytes or inflates past [`MAX_PAYLOAD_BYTES`].
pub(super) fn unpack(link: &str) -> Result<(u8, Vec<u8>)> {
    let bad = |msg: String| Err(Error::setting("link", msg));
    if link.len() > MAX_LINK_CHARS {
        return bad(format!(
            "is {} characters long, more than the {MAX_LINK_CHARS} a model link may have",
            link.len()
        ));
    }
    let mut text = link.trim();
    if let Some(i) = text.rfind("#m=") {
        text = &text[i + 3..];
    } else if let Some(rest) = text.strip_prefix("m=") {
        text = rest;
    }
    if let Some(i) = text.find('&') {
        text = &text[..i];
    }
    // Some mailers and chat apps add padding or keep it: accept it.
    let text = text.trim_end_matches('=');
    if text.is_empty() {
        return bad("is empty: it holds no model".into());
    }
    let bytes = match URL_SAFE_NO_PAD.decode(text) {
        Ok(b) => b,
        Err(e) => {
            return bad(format!(
                "is damaged (not URL-safe base64: {e}); copy the whole link again"
            ))
        }
    };
    let Some((&format, deflated)) = bytes.split_first() else {
        return bad("is empty: it holds no model".into());
    };
    if format != LINK_FORMAT && format != LINK_FORMAT_WITH_RIG {
        return bad(format!(
            "has format {format}, this version of Gaitwave reads formats {LINK_FORMAT} and \
             {LINK_FORMAT_WITH_RIG} (the link may come from a newer version, or be damaged)"
        ));
    }
    let payload = match inflate(deflated, MAX_PAYLOAD_BYTES) {
        Ok((p, used)) if used == deflated.len() => p,
        Ok((_, used)) => {
            return bad(format!(
                "is damaged ({} bytes after the end of its compressed data)",
                deflated.len() - used
            ))
        }
        Err(status) => {
            use miniz_oxide::inflate::TINFLStatus;
            let why = match status {
                TINFLStatus::HasMoreOutput => format!(
                    "expands to more than {MAX_PAYLOAD_BYTES} bytes, more than any model link"
                ),
                TINFLStatus::FailedCannotMakeProgress | TINFLStatus::NeedsMoreInput => {
                    "is truncated (its compressed data ends early); copy the whole link again"
                        .to_string()
                }
                _ => "is damaged (its compressed data is invalid)".to_string(),
            };
            return bad(why);
        }
    };
    Ok((format, payload))
}

/// A payload of `format` read whole: its model and, for format 2, its rig (neither validated).
///
/// # Errors
///
/// A payload that ends early, holds a number or a count past the caps, or has bytes left.
pub(super) fn model_and_rig(format: u8, payload: &[u8]) -> Result<(GaitModel, Option<Rig>)> {
    let mut reader = Reader {
        bytes: payload,
        pos: 0,
    };
    let model = read_payload(&mut reader)?;
    let rig = if format == LINK_FORMAT_WITH_RIG {
        Some(read_rig(&mut reader)?)
    } else {
        None
    };
    if reader.pos != reader.bytes.len() {
        return Err(damaged(format!(
            "{} unexpected bytes after the last {}",
            reader.bytes.len() - reader.pos,
            if rig.is_some() {
                "rig dimension"
            } else {
                "signal"
            }
        )));
    }
    Ok((model, rig))
}

/// Inflates raw deflate data into at most `limit` bytes, with how many input bytes the stream
/// took (miniz_oxide's `decompress_to_vec_with_limit` does not say, so bytes after the stream
/// would pass unseen); the same loop as that function's.
fn inflate(
    deflated: &[u8],
    limit: usize,
) -> std::result::Result<(Vec<u8>, usize), miniz_oxide::inflate::TINFLStatus> {
    use miniz_oxide::inflate::core::{decompress, inflate_flags, DecompressorOxide};
    use miniz_oxide::inflate::TINFLStatus;
    let flags = inflate_flags::TINFL_FLAG_USING_NON_WRAPPING_OUTPUT_BUF;
    let mut out = vec![0; deflated.len().saturating_mul(2).clamp(64, limit.max(64))];
    let mut state = Box::<DecompressorOxide>::default();
    let (mut used, mut out_pos) = (0, 0);
    loop {
        let (status, read, written) =
            decompress(&mut state, &deflated[used..], &mut out, out_pos, flags);
        used = (used + read).min(deflated.len());
        out_pos += written;
        match status {
            TINFLStatus::Done => {
                out.truncate(out_pos);
                return Ok((out, used));
            }
            TINFLStatus::HasMoreOutput if out.len() < limit => {
                let grown = out.len().saturating_mul(2).min(limit);
                out.resize(grown, 0);
            }
            other => return Err(other),
        }
    }
}

/// Reads the rig block of a format 2 payload.
fn read_rig(r: &mut Reader) -> Result<Rig> {
    let len = |v: u64| v as f64 * RIG_STEP_PX;
    let n_legs = r.count("the rig's leg count", Leg::WITH_HEAD.len())?;
    let mut legs: Vec<RigLeg> = Vec::with_capacity(n_legs);
    for i in 0..n_legs {
        let leg = match r.u8("a rig leg's code")? {
            c @ 1..=5 => Leg::WITH_HEAD[usize::from(c) - 1],
            c => return Err(damaged(format!("rig leg {} has leg code {c}", i + 1))),
        };
        if legs.iter().any(|l| l.leg == leg) {
            return Err(damaged(format!("the rig has leg {leg} twice")));
        }
        let n_points = r.count("a rig leg's point count", MAX_RIG_POINTS)?;
        if n_points < 2 {
            return Err(damaged(format!(
                "rig leg {leg} has {n_points} points, fewer than 2"
            )));
        }
        let points = (0..n_points)
            .map(|_| r.str("a rig point's name"))
            .collect::<Result<Vec<_>>>()?;
        let segment_px = (1..n_points)
            .map(|_| r.u("a segment length").map(len))
            .collect::<Result<Vec<_>>>()?;
        legs.push(RigLeg {
            leg,
            points,
            segment_px,
        });
    }
    let body_length_px = len(r.u("the body length")?);
    let body_width_px = len(r.u("the body width")?);
    let speed_px_per_s = r.s("the speed")? as f64 * RIG_STEP_PX;
    Ok(Rig::from_chains(
        legs,
        body_length_px,
        body_width_px,
        speed_px_per_s,
    ))
}

/// A cursor over the inflated payload; every read checks the length.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

/// An error about the payload's contents.
fn damaged(what: impl std::fmt::Display) -> Error {
    Error::setting("link", format!("is damaged: {what}"))
}

impl Reader<'_> {
    fn take(&mut self, n: usize, what: &str) -> Result<&[u8]> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| damaged(format!("it ends inside {what}")))?;
        let out = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(out)
    }

    fn u8(&mut self, what: &str) -> Result<u8> {
        Ok(self.take(1, what)?[0])
    }

    fn u(&mut self, what: &str) -> Result<u64> {
        let mut v = 0u64;
        for i in 0..10 {
            let b = self.u8(what)?;
            let bits = u64::from(b & 0x7f);
            if i == 9 && bits > 1 {
                break;
            }
            v |= bits << (7 * i);
            if b & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err(damaged(format!("{what} is not a valid number")))
    }

    fn count(&mut self, what: &str, max: usize) -> Result<usize> {
        let v = self.u(what)?;
        if v > max as u64 {
            return Err(damaged(format!("{what} is {v}, more than {max}")));
        }
        Ok(v as usize)
    }

    fn s(&mut self, what: &str) -> Result<i64> {
        let v = self.u(what)?;
        Ok((v >> 1) as i64 ^ -((v & 1) as i64))
    }

    fn f64(&mut self, what: &str) -> Result<f64> {
        let b = self.take(8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(f64::from_le_bytes(a))
    }

    fn f32(&mut self, what: &str) -> Result<f32> {
        let b = self.take(4, what)?;
        let mut a = [0u8; 4];
        a.copy_from_slice(b);
        Ok(f32::from_le_bytes(a))
    }

    fn str(&mut self, what: &str) -> Result<String> {
        let n = self.count(&format!("the length of {what}"), MAX_STRING_BYTES)?;
        let b = self.take(n, what)?;
        String::from_utf8(b.to_vec()).map_err(|_| damaged(format!("{what} is not UTF-8 text")))
    }
}

/// Reads a whole payload into a model (not yet validated).
fn read_payload(r: &mut Reader) -> Result<GaitModel> {
    let fps = r.f64("fps")?;
    let stride_frames = r.count("strideFrames", 100_000)?;
    let repeats = r.count("repeats", 64)?;
    let components = r.count("components", crate::settings::MAX_SAMPLES)?;
    let flags = r.u8("the flags")?;
    if flags > 3 {
        return Err(damaged(format!("unknown flags {flags:#x}")));
    }
    let harmonics = r.count("the harmonic count", MAX_BINS)?;
    if repeats == 0 {
        return Err(damaged("repeats is 0"));
    }
    let bins = repeats * harmonics;
    if bins > MAX_BINS {
        return Err(damaged(format!(
            "{harmonics} harmonics of {repeats} repeats make {bins} bins, more than {MAX_BINS}"
        )));
    }
    if bins > components {
        return Err(damaged(format!(
            "{harmonics} harmonics of {repeats} repeats make {bins} bins, more than the model's {components} components"
        )));
    }
    let n_signals = r.count("the signal count", MAX_SIGNALS)?;
    if n_signals.saturating_mul(bins + 1) > MAX_TOTAL_BINS {
        return Err(damaged(format!(
            "{n_signals} signals of {} bins are more than {MAX_TOTAL_BINS} bins in all",
            bins + 1
        )));
    }
    let mut signals: Vec<SignalModel> = Vec::with_capacity(n_signals);
    for i in 0..n_signals {
        let at = |what: &str| format!("signal {}'s {what}", i + 1);
        let tag = r.u8(&at("tag"))?;
        let leg = match tag & 7 {
            0 => None,
            c @ 1..=5 => Some(Leg::WITH_HEAD[usize::from(c) - 1]),
            c => return Err(damaged(format!("{} has leg code {c}", at("tag")))),
        };
        let kind = match (tag >> 3) & 3 {
            0 => SignalKind::Angle,
            1 => SignalKind::X,
            2 => SignalKind::Y,
            c => return Err(damaged(format!("{} has kind code {c}", at("tag")))),
        };
        let joint = r.str(&at("joint"))?;
        let name = match ((tag >> 5) & 3, leg) {
            (0, Some(l)) => format!("{l}.{joint}.{}", kind.name()),
            (1, _) => joint.clone(),
            (2, _) => r.str(&at("name"))?,
            (c, _) => {
                return Err(damaged(format!(
                    "{} has name code {c} (without a leg)",
                    at("tag")
                )))
            }
        };
        if signals.iter().any(|s| s.id.name == name) {
            return Err(damaged(format!(
                "two signals are named \"{}\"",
                crate::chains::clip(&name)
            )));
        }
        let unit = if tag >> 7 == 1 {
            default_unit(kind).to_string()
        } else {
            r.str(&at("unit"))?
        };
        let start_frame = r.count(&at("startFrame"), MAX_START_FRAME)?;
        let step = f64::from(r.f32(&at("step"))?);
        if !(step.is_finite() && step > 0.0) {
            return Err(damaged(format!("{} is {step}", at("step"))));
        }
        let bias = r.s(&at("bias"))? as f64 * step;
        let a0 = r.s(&at("bin 0"))? as f64 * step;
        let kept = r.count(&at("harmonic count"), harmonics)?;
        let mut amplitude = vec![0.0; bins + 1];
        let mut phase = vec![0.0; bins + 1];
        amplitude[0] = a0.abs();
        phase[0] = if a0 < 0.0 { std::f64::consts::PI } else { 0.0 };
        for h in 1..=kept {
            let re = r.s(&at("harmonics"))? as f64 * step;
            let im = r.s(&at("harmonics"))? as f64 * step;
            amplitude[repeats * h] = re.hypot(im);
            phase[repeats * h] = im.atan2(re);
        }
        signals.push(SignalModel {
            id: signal_id(name, leg, joint, kind, unit),
            bias,
            start_frame,
            amplitude,
            phase,
        });
    }
    Ok(GaitModel {
        format: MODEL_FORMAT,
        fps,
        stride_frames,
        repeats,
        components: bins,
        thesis_exact: flags & 1 == 1,
        stride_model: if flags & 2 == 2 {
            StrideModel::Mean
        } else {
            StrideModel::One
        },
        signals,
        // A link carries what plays the model; the events stay in the model JSON.
        events: None,
    })
}
