//! Writing a link: a model's payload (format 1) and a rig's (format 2), each coefficient
//! rounded to its signal's step, as varints and length-prefixed strings, then deflate and
//! base64.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;

use super::{default_unit, kind_code, leg_code, LinkOptions, MAX_STRING_BYTES, RIG_STEP_PX};
use crate::limits::StrideModel;
use crate::model::{GaitModel, SignalModel};
use crate::rig::{Rig, RigLeg};

/// The payload of format 1: the model alone.
pub(super) fn model_payload(model: &GaitModel, options: &LinkOptions) -> Vec<u8> {
    let r = model.repeats.max(1);
    let h_max = (model.components / r).min(options.harmonics);
    let mut w = Vec::new();
    w.extend_from_slice(&model.fps.to_le_bytes());
    put_u(&mut w, model.stride_frames as u64);
    put_u(&mut w, model.repeats as u64);
    put_u(&mut w, model.components as u64);
    w.push(u8::from(model.thesis_exact) | u8::from(model.stride_model == StrideModel::Mean) << 1);
    put_u(&mut w, h_max as u64);
    put_u(&mut w, model.signals.len() as u64);
    for s in &model.signals {
        let leg_code = s.id.leg.map_or(0, leg_code);
        let kind_code = kind_code(s.id.kind);
        let standard =
            s.id.leg
                .is_some_and(|l| s.id.name == format!("{l}.{}.{}", s.id.joint, s.id.kind.name()));
        let name_mode: u8 = if standard {
            0
        } else if s.id.name == s.id.joint {
            1
        } else {
            2
        };
        let unit_default = s.id.unit == default_unit(s.id.kind);
        w.push(leg_code | (kind_code << 3) | (name_mode << 5) | (u8::from(unit_default) << 7));
        put_str(&mut w, &s.id.joint);
        if name_mode == 2 {
            put_str(&mut w, &s.id.name);
        }
        if !unit_default {
            put_str(&mut w, &s.id.unit);
        }
        put_u(&mut w, s.start_frame as u64);
        let step = step_for(s, r, h_max, options);
        w.extend_from_slice(&(step as f32).to_le_bytes());
        // Round with the step as stored, so that the decoder multiplies by the same number.
        let step = f64::from(step as f32);
        let q = |v: f64| (v / step).round() as i64;
        put_s(&mut w, q(s.bias));
        let a0 = coefficient(s, 0).0;
        put_s(&mut w, q(a0));
        let pairs: Vec<(i64, i64)> = (1..=h_max)
            .map(|h| {
                let (re, im) = coefficient(s, r * h);
                (q(re), q(im))
            })
            .collect();
        let kept = pairs
            .iter()
            .rposition(|&p| p != (0, 0))
            .map_or(0, |i| i + 1);
        put_u(&mut w, kept as u64);
        for &(re, im) in &pairs[..kept] {
            put_s(&mut w, re);
            put_s(&mut w, im);
        }
    }
    w
}

/// The payload of format 2: the model, then the rig.
pub(super) fn walk_payload(model: &GaitModel, rig: &Rig) -> Vec<u8> {
    let mut w = model_payload(model, &LinkOptions::default());
    let q = |v: f64| (v.max(0.0) / RIG_STEP_PX).round() as u64;
    // The head chain is one more entry of the legs' list, with its own code (5): a link
    // without it reads as before.
    let chains: Vec<&RigLeg> = rig.legs.iter().chain(&rig.head).collect();
    put_u(&mut w, chains.len() as u64);
    for l in chains {
        w.push(leg_code(l.leg));
        put_u(&mut w, l.points.len() as u64);
        for p in &l.points {
            put_str(&mut w, p);
        }
        for &len in &l.segment_px {
            put_u(&mut w, q(len));
        }
    }
    put_u(&mut w, q(rig.body_length_px));
    put_u(&mut w, q(rig.body_width_px));
    put_s(&mut w, (rig.speed_px_per_s / RIG_STEP_PX).round() as i64);
    w
}

/// Format byte, deflate, base64.
pub(super) fn pack(format: u8, payload: &[u8]) -> String {
    let mut bytes = vec![format];
    bytes.extend(miniz_oxide::deflate::compress_to_vec(payload, 10));
    URL_SAFE_NO_PAD.encode(bytes)
}

/// Bin `k`'s complex coefficient `amplitude e^(i phase)`, zero past the model's bins.
fn coefficient(s: &SignalModel, k: usize) -> (f64, f64) {
    match (s.amplitude.get(k), s.phase.get(k)) {
        (Some(&a), Some(&p)) => (a * p.cos(), a * p.sin()),
        _ => (0.0, 0.0),
    }
}

/// The rounding step of one signal, in its unit.
pub(super) fn step_for(s: &SignalModel, r: usize, h_max: usize, options: &LinkOptions) -> f64 {
    let step = match s.id.unit.as_str() {
        "deg" => options.angle_step_deg,
        "px" => options.length_step_px,
        _ => {
            let largest = (0..=h_max)
                .map(|h| {
                    let (re, im) = coefficient(s, r * h);
                    re.abs().max(im.abs())
                })
                .fold(0.0f64, f64::max);
            largest / 4096.0
        }
    };
    // A step that f32 cannot hold, or that would overflow i64 for the bias, falls back.
    let bias_ok = |st: f64| (s.bias.abs() / st) < 1e15;
    if step.is_finite() && step as f32 > 0.0 && (step as f32).is_finite() && bias_ok(step) {
        step
    } else {
        let fallback = (s.bias.abs() / 1e12).max(1e-6);
        if (fallback as f32).is_finite() {
            fallback
        } else {
            1.0
        }
    }
}

/// Appends an unsigned LEB128 varint.
pub(super) fn put_u(w: &mut Vec<u8>, mut v: u64) {
    loop {
        let byte = (v & 0x7f) as u8;
        v >>= 7;
        if v == 0 {
            w.push(byte);
            return;
        }
        w.push(byte | 0x80);
    }
}

/// Appends a zigzag-signed varint.
pub(super) fn put_s(w: &mut Vec<u8>, v: i64) {
    put_u(w, ((v << 1) ^ (v >> 63)) as u64);
}

/// Appends a length-prefixed UTF-8 string, cut (at a character boundary) to the cap.
pub(super) fn put_str(w: &mut Vec<u8>, s: &str) {
    let mut end = s.len().min(MAX_STRING_BYTES);
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    put_u(w, end as u64);
    w.extend_from_slice(&s.as_bytes()[..end]);
}
