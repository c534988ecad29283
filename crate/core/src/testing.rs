//! A small model for unit tests (this crate's, and the web package's by the feature `testing`): four legs of two joint angles and a root
//! translation each, R = 5, K = 20, so that it needs no data file.

use crate::chains::Leg;
use crate::kinematics::{SignalId, SignalKind};
use crate::model::{GaitModel, SignalModel, MODEL_FORMAT};

/// One signal: bins 0, 5 and 10 (the stride's mean and first two harmonics) carry energy.
fn signal(
    leg: Leg,
    joint: &str,
    kind: SignalKind,
    bias: f64,
    first: f64,
    shift: f64,
) -> SignalModel {
    let mut amplitude = vec![0.0; 21];
    let mut phase = vec![0.0; 21];
    amplitude[5] = first;
    phase[5] = shift;
    amplitude[10] = 3.0;
    phase[10] = 0.4 + shift;
    SignalModel {
        id: SignalId {
            name: format!("{leg}.{joint}.{}", kind.name()),
            leg: Some(leg),
            joint: joint.to_string(),
            kind,
            unit: if kind == SignalKind::Angle {
                "deg"
            } else {
                "px"
            }
            .to_string(),
        },
        bias,
        start_frame: 2,
        amplitude,
        phase,
    }
}

/// The model: 20 fps, strides of 20 frames; front roots at x = 150, rear ones at -90.
pub fn four_leg_model() -> GaitModel {
    let mut signals = Vec::new();
    for (i, leg) in Leg::ALL.into_iter().enumerate() {
        let shift = 0.7 * i as f64;
        let root_x = if leg.is_front() { 150.0 } else { -90.0 };
        signals.push(signal(
            leg,
            "shoulder",
            SignalKind::Angle,
            95.0,
            12.0,
            shift,
        ));
        signals.push(signal(
            leg,
            "knee",
            SignalKind::Angle,
            175.0,
            20.0,
            shift + 1.0,
        ));
        signals.push(signal(leg, "shoulder", SignalKind::X, root_x, 4.0, shift));
    }
    let model = GaitModel {
        format: MODEL_FORMAT,
        fps: 20.0,
        stride_frames: 20,
        repeats: 5,
        components: 20,
        thesis_exact: false,
        stride_model: crate::limits::StrideModel::One,
        signals,
        events: None,
    };
    debug_assert!(model.validate().is_ok());
    model
}
