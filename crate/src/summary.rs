//! The results as the JS API returns them (README, "The headless API"): plain structs whose
//! serde names are the page's and the Node tests' field names.

use serde::Serialize;

use crate::chains::{Chain, Leg};
use crate::kinematics::SignalId;
use crate::model::GaitModel;
use crate::parse::Layout;
use crate::pipeline::Analysis;
use crate::synthesis::SideLag;
use crate::track::FpsSource;

/// One signal as the JS API returns it.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalSummary {
    /// Name, leg, joint, kind and unit.
    pub id: SignalId,
    /// The stride's first frame.
    pub start_frame: usize,
    /// The bias removed.
    pub bias: f64,
    /// The seam jump `|x[s + L] - x[s]|` (`null` when the clip ends at the seam).
    pub seam_jump: Option<f64>,
    /// Amplitudes of bins `0 ..= K`.
    pub amplitude: Vec<f64>,
    /// Phases of bins `0 ..= K`, radians.
    pub phase: Vec<f64>,
    /// RMS error of the K-term series against the upsampled signal.
    pub rms_error: f64,
    /// Max error of the K-term series against the upsampled signal.
    pub max_error: f64,
    /// RMS difference between the model and the raw signal over the whole clip.
    pub clip_rms_error: f64,
    /// Frames filled in by interpolation.
    pub filled_frames: usize,
    /// The raw signal per kept frame, gaps filled.
    pub raw: Vec<f64>,
}

crate::kinematics::serialize_with_id!(
    SignalSummary,
    "SignalSummary",
    start_frame => "startFrame",
    bias => "bias",
    seam_jump => "seamJump",
    amplitude => "amplitude",
    phase => "phase",
    rms_error => "rmsError",
    max_error => "maxError",
    clip_rms_error => "clipRmsError",
    filled_frames => "filledFrames",
    raw => "raw",
);

/// One leg of the rig as the JS API reports it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LegSummary {
    /// Which leg.
    pub leg: Leg,
    /// The chain's points, root to tip (empty for a twin or a signals file).
    pub points: Vec<String>,
    /// True when measured, false when it is the half-stride twin of the opposite leg.
    pub measured: bool,
}

/// The JS API's `analyze` result.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct AnalysisSummary<'a> {
    /// Layout detected.
    pub layout: Layout,
    /// Frames per second used.
    pub fps: f64,
    /// Where the frame rate came from.
    pub fps_source: FpsSource,
    /// Kept frames.
    pub frames: usize,
    /// The file row of the first kept frame.
    pub first_row: usize,
    /// Stride length used, frames.
    pub stride_frames: usize,
    /// Stride proposed from the autocorrelation, frames.
    pub proposed_stride_frames: Option<usize>,
    /// The autocorrelation at the proposed stride.
    pub stride_correlation: Option<f64>,
    /// Preset matched.
    pub preset: Option<&'static str>,
    /// Individuals in the file.
    pub individuals: &'a [String],
    /// Individual analysed.
    pub individual: Option<&'a str>,
    /// Signals.
    pub signals: Vec<SignalSummary>,
    /// Legs of the rig.
    pub legs: Vec<LegSummary>,
    /// Measured left/right lags, with the thesis's half stride beside them.
    pub side_lags: &'a [SideLag],
    /// Half a stride, frames (the lag the thesis assumes).
    pub half_stride_frames: f64,
    /// Warnings.
    pub warnings: &'a [String],
    /// The model.
    pub model: &'a GaitModel,
}

impl Analysis {
    /// The result as the JS API returns it.
    pub fn summary(&self) -> AnalysisSummary<'_> {
        let signals = self
            .signals
            .iter()
            .zip(&self.model.signals)
            .map(|(sa, sm)| SignalSummary {
                id: sa.signal.id.clone(),
                start_frame: sa.conditioned.start_frame,
                bias: sa.conditioned.bias,
                seam_jump: sa
                    .conditioned
                    .seam_jump
                    .is_finite()
                    .then_some(sa.conditioned.seam_jump),
                amplitude: sm.amplitude.clone(),
                phase: sm.phase.clone(),
                rms_error: sa.error.rms,
                max_error: sa.error.max,
                clip_rms_error: sa.clip_error.rms,
                filled_frames: sa.signal.filled_frames,
                raw: sa.signal.values.clone(),
            })
            .collect();
        let measured: Vec<Leg> = self.model.signals.iter().filter_map(|s| s.id.leg).collect();
        let legs = Leg::ALL
            .into_iter()
            .filter_map(|leg| {
                let chain = self.kinematics.chains.iter().find(|c| c.leg == leg);
                if measured.contains(&leg) {
                    Some(LegSummary {
                        leg,
                        points: chain.map(|c| c.points.clone()).unwrap_or_default(),
                        measured: true,
                    })
                } else if measured.contains(&leg.opposite()) {
                    Some(LegSummary {
                        leg,
                        points: Vec::new(),
                        measured: false,
                    })
                } else {
                    None
                }
            })
            .collect();
        AnalysisSummary {
            layout: self.layout,
            fps: self.fps,
            fps_source: self.fps_source,
            frames: self.kinematics.frames(),
            first_row: self.kinematics.first_row,
            stride_frames: self.stride_frames,
            proposed_stride_frames: self.stride_estimate.map(|e| e.stride_frames),
            stride_correlation: self.stride_estimate.map(|e| e.correlation),
            preset: self.preset,
            individuals: &self.individuals,
            individual: self.individual.as_deref(),
            signals,
            legs,
            side_lags: &self.side_lags,
            half_stride_frames: self.stride_frames as f64 / 2.0,
            warnings: &self.warnings,
            model: &self.model,
        }
    }
}

/// What a file holds, before any analysis: what the page's joint map needs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FileDescription {
    /// The detected layout.
    pub layout: Layout,
    /// Point names (tracks files) or signal columns (signals files), in file order.
    pub points: Vec<String>,
    /// Kept frames in the file.
    pub frames: usize,
    /// Individuals of a multi-animal file.
    pub individuals: Vec<String>,
    /// The individual read.
    pub individual: Option<String>,
    /// The preset whose names fit, if any.
    pub preset: Option<&'static str>,
    /// The preset's chains (empty when none fits or for signals files).
    pub chains: Vec<Chain>,
    /// Warnings of reading.
    pub warnings: Vec<String>,
}

#[cfg(test)]
mod tests {
    use crate::settings::Settings;

    const JONES: &str = include_str!(
        "../../tests/fixtures/data/niknejad-dlc-horse/20210201_JONES_WALK_12_1612185743461.csv"
    );

    #[test]
    fn a_signal_keeps_its_field_names_and_order() {
        let settings = Settings {
            keep_grids: false,
            ..Settings::default()
        };
        let a = crate::pipeline::analyze(JONES, &settings).unwrap();
        let summary = a.summary();
        // The keys in the order they are written (the page and the Node tests read them).
        let keys = |json: String| -> Vec<String> {
            let v: serde_json::Value = serde_json::from_str(&json).unwrap();
            let mut keys: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
            keys.sort_by_key(|k| json.find(&format!("\"{k}\":")).unwrap());
            keys
        };
        assert_eq!(
            keys(serde_json::to_string(&summary.signals[0]).unwrap()),
            [
                "name",
                "leg",
                "joint",
                "kind",
                "unit",
                "startFrame",
                "bias",
                "seamJump",
                "amplitude",
                "phase",
                "rmsError",
                "maxError",
                "clipRmsError",
                "filledFrames",
                "raw"
            ]
        );
        assert_eq!(
            keys(serde_json::to_string(&summary.model.signals[0]).unwrap()),
            [
                "name",
                "leg",
                "joint",
                "kind",
                "unit",
                "bias",
                "startFrame",
                "amplitude",
                "phase"
            ]
        );
        let json = serde_json::to_value(&summary).unwrap();
        assert_eq!(json["signals"][0]["leg"], "front-left");
        assert_eq!(json["signals"][0]["kind"], "angle");
    }
}
