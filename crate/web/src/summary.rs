//! The results as the JS API returns them (README, "The headless API"): plain structs whose
//! serde names are the page's and the Node tests' field names.

use serde::Serialize;

use gaitwave::analysis::Analysis;
use gaitwave::chains::{detect_preset, Chain, Leg};
use gaitwave::condition::StrideSource;
use gaitwave::gait::{
    cycles::{Gait, LegEvents, LimbPhases, Phase},
    stance::AMBIGUOUS_EVENT_FRAMES,
    stride::StrideProposal,
};
use gaitwave::kinematics::SignalId;
use gaitwave::model::{GaitModel, SignalModel};
use gaitwave::parse::{parse, Content, Layout, ParseOptions, Parsed};
use gaitwave::synthesis::SideLag;
use gaitwave::track::FpsSource;

/// One signal as the JS API returns it. Its number arrays borrow the analysis's (the
/// coefficients are its model's own, so [`crate::wire`] sends them once).
#[derive(Debug, Clone, PartialEq)]
pub struct SignalSummary<'a> {
    /// Name, leg, joint, kind and unit.
    pub id: SignalId,
    /// The stride's first frame.
    pub start_frame: usize,
    /// The bias removed.
    pub bias: f64,
    /// The seam jump `|x[s + L] - x[s]|` (`null` when the clip ends at the seam).
    pub seam_jump: Option<f64>,
    /// Amplitudes of bins `0 ..= K`.
    pub amplitude: &'a [f64],
    /// Phases of bins `0 ..= K`, radians.
    pub phase: &'a [f64],
    /// RMS error of the K-term series against the upsampled signal.
    pub rms_error: f64,
    /// Max error of the K-term series against the upsampled signal.
    pub max_error: f64,
    /// RMS difference between the model and the raw signal over the whole clip.
    pub clip_rms_error: f64,
    /// Frames filled in by interpolation.
    pub filled_frames: usize,
    /// The raw signal per kept frame, gaps filled.
    pub raw: &'a [f64],
    /// With `strideModel` "mean": the cycles' mean stride, one value per stride frame (the
    /// raw values the model was made from; `null` for the one-stride model).
    pub stride_mean: Option<Vec<f64>>,
    /// With `strideModel` "mean": the SD across the whole cycles at each stride frame (the
    /// partial cycles at the clip's ends left out of it; `null` for the one-stride model).
    pub stride_sd: Option<Vec<f64>>,
    /// With `strideModel` "mean": how many whole cycles the mean and the SD rest on (`null`
    /// for the one-stride model).
    pub stride_cycles: Option<usize>,
    /// With `strideModel` "mean": how many parts of cycles at the clip's ends the mean
    /// averages besides (left out of the SD; `null` for the one-stride model).
    pub stride_partial_cycles: Option<usize>,
}

/// A stance: foot strike to foot off, 0-based file frames (the count `firstRow` uses).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StanceSummary {
    /// The foot strike: the first frame with the foot on the ground.
    pub start: usize,
    /// The foot off: the first frame off the ground again.
    pub end: usize,
}

/// A leg's stance in the JS result: its two events, 0-based file frames, and how well each
/// is known, frames (`{ start, end, startUncertaintyFrames, endUncertaintyFrames }`;
/// docs/gait-events.md, section 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LegStanceSummary {
    /// The foot strike: the first frame with the foot on the ground.
    pub start: usize,
    /// The foot off: the first frame off the ground again.
    pub end: usize,
    /// The strike's uncertainty, frames: 0.5 when the frame is decided, 1 when a frame either
    /// way could be argued, more across a bridged gap.
    pub start_uncertainty_frames: f64,
    /// The foot off's uncertainty, frames (the same scale).
    pub end_uncertainty_frames: f64,
}

/// One limb phase: when a foot strike follows another, as a fraction of the cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PhaseSummary {
    /// The lag as a fraction of the cycle, in [0, 1).
    pub fraction: f64,
    /// Cycles it was measured over.
    pub cycles: usize,
    /// 1 when every cycle gave the same lag, towards 0 as they scatter.
    pub consistency: f64,
}

impl From<Phase> for PhaseSummary {
    fn from(p: Phase) -> Self {
        PhaseSummary {
            fraction: p.fraction,
            cycles: p.cycles,
            consistency: p.consistency,
        }
    }
}

/// A leg's phase after the reference leg: `{ leg, fraction, cycles, consistency }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LegPhaseSummary {
    /// Which leg.
    pub leg: Leg,
    /// The lag as a fraction of the reference's cycle, in [0, 1).
    pub fraction: f64,
    /// Cycles it was measured over.
    pub cycles: usize,
    /// 1 when every cycle gave the same lag, towards 0 as they scatter.
    pub consistency: f64,
}

/// The limb phases from the events, with the pairs the thesis assumes at one half.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LimbPhasesSummary {
    /// The leg every phase is measured from (the left hind, else the right hind).
    pub reference: Leg,
    /// Each leg's phase after the reference.
    pub legs: Vec<LegPhaseSummary>,
    /// Right hind after left hind (the thesis assumes 0.5).
    pub hind_pair: Option<PhaseSummary>,
    /// Right fore after left fore (the thesis assumes 0.5).
    pub fore_pair: Option<PhaseSummary>,
    /// Left fore after left hind.
    pub left_lateral: Option<PhaseSummary>,
    /// Right fore after right hind.
    pub right_lateral: Option<PhaseSummary>,
    /// Hildebrand's lag of the fore footfall behind the hind of the same side.
    pub fore_lag: Option<PhaseSummary>,
}

impl From<&LimbPhases> for LimbPhasesSummary {
    fn from(p: &LimbPhases) -> Self {
        LimbPhasesSummary {
            reference: p.reference,
            legs: p
                .legs
                .iter()
                .map(|&(leg, p)| LegPhaseSummary {
                    leg,
                    fraction: p.fraction,
                    cycles: p.cycles,
                    consistency: p.consistency,
                })
                .collect(),
            hind_pair: p.hind_pair.map(Into::into),
            fore_pair: p.fore_pair.map(Into::into),
            left_lateral: p.left_lateral.map(Into::into),
            right_lateral: p.right_lateral.map(Into::into),
            fore_lag: p.fore_lag.map(Into::into),
        }
    }
}

/// The gait named by Hildebrand's two numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GaitSummary {
    /// "lateral-sequence walk", "running trot", ...
    pub name: &'static str,
    /// The hind legs' mean duty factor (over one half: a walk).
    pub hind_duty_factor: f64,
    /// The fore footfall's lag behind the hind of the same side, fraction of the cycle.
    pub fore_lag_fraction: f64,
}

impl From<Gait> for GaitSummary {
    fn from(g: Gait) -> Self {
        GaitSummary {
            name: g.name.name(),
            hind_duty_factor: g.hind_duty_factor,
            fore_lag_fraction: g.fore_lag_fraction,
        }
    }
}

impl Serialize for SignalSummary<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use crate::wire::{Numbers, OptionalNumbers};
        use serde::ser::SerializeStruct;
        let mut out = serializer.serialize_struct("SignalSummary", 20)?;
        self.id.serialize_fields(&mut out)?;
        out.serialize_field("startFrame", &self.start_frame)?;
        out.serialize_field("bias", &self.bias)?;
        out.serialize_field("seamJump", &self.seam_jump)?;
        out.serialize_field("amplitude", &Numbers(self.amplitude))?;
        out.serialize_field("phase", &Numbers(self.phase))?;
        out.serialize_field("rmsError", &self.rms_error)?;
        out.serialize_field("maxError", &self.max_error)?;
        out.serialize_field("clipRmsError", &self.clip_rms_error)?;
        out.serialize_field("filledFrames", &self.filled_frames)?;
        out.serialize_field("raw", &Numbers(self.raw))?;
        out.serialize_field("strideMean", &OptionalNumbers(&self.stride_mean))?;
        out.serialize_field("strideSd", &OptionalNumbers(&self.stride_sd))?;
        out.serialize_field("strideCycles", &self.stride_cycles)?;
        out.serialize_field("stridePartialCycles", &self.stride_partial_cycles)?;
        out.end()
    }
}

/// One leg of the rig as the JS API reports it: `leg`, `points`, `measured`, then its events'
/// fields in one flat object.
#[derive(Debug, Clone, PartialEq)]
pub struct LegSummary {
    /// Which leg.
    pub leg: Leg,
    /// The chain's points, root to tip (empty for a twin or a signals file).
    pub points: Vec<String>,
    /// True when measured, false when it is the half-stride twin of the opposite leg.
    pub measured: bool,
    /// Its events: `stances` `[{ start, end, startUncertaintyFrames, endUncertaintyFrames }]`,
    /// `unclearEvents` (how many of them are known only to a frame or more),
    /// `cycles` `[{ start, end, stanceFrames }]`, `dutyFactor`, `cycleMeanFrames`,
    /// `cycleSdFrames`, `cycleCv`, `cycleMeanS`, `cycleSdS` (empty lists and nulls without a
    /// tracked foot; see [`LegEvents`]).
    pub events: LegEvents,
}

// Written by hand rather than with `#[serde(flatten)]`, whose buffered map costs the wasm
// module kilobytes (as the core's own types are written).
impl Serialize for LegSummary {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let e = &self.events;
        let mut out = serializer.serialize_struct("LegSummary", 12)?;
        out.serialize_field("leg", &self.leg)?;
        out.serialize_field("points", &self.points)?;
        out.serialize_field("measured", &self.measured)?;
        let stances: Vec<LegStanceSummary> = e
            .stances
            .iter()
            .enumerate()
            .map(|(i, s)| {
                // Events without a measured uncertainty (none is set) count as ambiguous.
                let u = e.uncertainty.get(i);
                let (a, b) = u.map_or((AMBIGUOUS_EVENT_FRAMES, AMBIGUOUS_EVENT_FRAMES), |u| {
                    (u.strike_frames, u.foot_off_frames)
                });
                LegStanceSummary {
                    start: s.start_frame,
                    end: s.end_frame,
                    start_uncertainty_frames: a,
                    end_uncertainty_frames: b,
                }
            })
            .collect();
        out.serialize_field("stances", &stances)?;
        out.serialize_field("unclearEvents", &e.unclear_events().0)?;
        out.serialize_field("cycles", &e.cycles)?;
        out.serialize_field("dutyFactor", &e.duty_factor)?;
        out.serialize_field("cycleMeanFrames", &e.cycle_mean_frames)?;
        out.serialize_field("cycleSdFrames", &e.cycle_sd_frames)?;
        out.serialize_field("cycleCv", &e.cycle_cv)?;
        out.serialize_field("cycleMeanS", &e.cycle_mean_s)?;
        out.serialize_field("cycleSdS", &e.cycle_sd_s)?;
        out.end()
    }
}

impl LegSummary {
    /// A leg with its chain's points and, when its foot was tracked, its events.
    fn new(leg: Leg, points: Vec<String>, measured: bool, events: Option<&LegEvents>) -> Self {
        LegSummary {
            leg,
            points,
            measured,
            events: events
                .cloned()
                .unwrap_or_else(|| LegEvents::new(leg, Vec::new(), f64::NAN)),
        }
    }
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
    /// Whether the file has a time column (without one, seconds and speeds rest on `fps`).
    pub has_time_column: bool,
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
    /// Where the stride used came from: "given", "cycles" or "autocorrelation".
    pub stride_source: StrideSource,
    /// The stride the gait events' cycles propose (`null` below two cycles).
    pub stride_from_cycles: Option<StrideProposal>,
    /// The limb phases from the events (`null` when no hind foot gives a cycle).
    pub limb_phases: Option<LimbPhasesSummary>,
    /// The gait's name and Hildebrand's two numbers (`null` when they cannot be measured).
    pub gait: Option<GaitSummary>,
    /// The cycles the mean-stride model averaged, 0-based file frames (empty for one stride).
    pub mean_cycles: Vec<StanceSummary>,
    /// Preset matched.
    pub preset: Option<&'static str>,
    /// Individuals in the file.
    pub individuals: &'a [String],
    /// Individual analysed.
    pub individual: Option<&'a str>,
    /// Signals.
    pub signals: Vec<SignalSummary<'a>>,
    /// Legs of the rig.
    pub legs: Vec<LegSummary>,
    /// Measured left/right lags, with the thesis's half stride beside them.
    pub side_lags: &'a [SideLag],
    /// Half a stride, frames (the lag the thesis assumes).
    pub half_stride_frames: f64,
    /// The model's error on strides left out of it, one at a time (`null` below two whole
    /// strides): `{ heldOutRmsErrorDeg, strides, method }`.
    pub validation: Option<&'a gaitwave::validation::Validation>,
    /// Warnings.
    pub warnings: &'a [String],
    /// The model.
    #[serde(serialize_with = "model_shape")]
    pub model: &'a GaitModel,
}

/// A signal of a model as the JS API returns it: [`SignalModel`]'s fields, its coefficients
/// apart from the text ([`crate::wire`]).
struct SignalModelShape<'a>(&'a SignalModel);

impl Serialize for SignalModelShape<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let (s, id) = (self.0, &self.0.id);
        let mut out = serializer.serialize_struct("SignalModel", 9)?;
        id.serialize_fields(&mut out)?;
        out.serialize_field("bias", &s.bias)?;
        out.serialize_field("startFrame", &s.start_frame)?;
        out.serialize_field("amplitude", &crate::wire::Numbers(&s.amplitude))?;
        out.serialize_field("phase", &crate::wire::Numbers(&s.phase))?;
        out.end()
    }
}

/// A model as the JS API returns it: [`GaitModel`]'s serde fields in their order, each signal's
/// coefficients apart from the text ([`crate::wire`]); what `JSON.stringify` gives back is the
/// model's own serialization.
pub struct ModelShape<'a>(pub &'a GaitModel);

impl Serialize for ModelShape<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let m = self.0;
        let signals: Vec<SignalModelShape<'_>> = m.signals.iter().map(SignalModelShape).collect();
        let mut out = serializer.serialize_struct("GaitModel", 10)?;
        out.serialize_field("format", &m.format)?;
        out.serialize_field("fps", &m.fps)?;
        out.serialize_field("strideFrames", &m.stride_frames)?;
        out.serialize_field("repeats", &m.repeats)?;
        out.serialize_field("components", &m.components)?;
        out.serialize_field("thesisExact", &m.thesis_exact)?;
        out.serialize_field("strideModel", &m.stride_model)?;
        out.serialize_field("signals", &signals)?;
        if let Some(events) = &m.events {
            out.serialize_field("events", events)?;
        }
        out.end()
    }
}

/// `#[serde(serialize_with)]` of a model field: [`ModelShape`].
fn model_shape<S: serde::Serializer>(model: &&GaitModel, serializer: S) -> Result<S::Ok, S::Error> {
    ModelShape(model).serialize(serializer)
}

/// The result as the JS API returns it.
pub fn summary(analysis: &Analysis) -> AnalysisSummary<'_> {
    let signals = analysis
        .signals
        .iter()
        .zip(&analysis.model.signals)
        .map(|(sa, sm)| SignalSummary {
            id: sa.signal.id.clone(),
            start_frame: sa.conditioned.start_frame,
            bias: sa.conditioned.bias,
            seam_jump: sa
                .conditioned
                .seam_jump
                .is_finite()
                .then_some(sa.conditioned.seam_jump),
            amplitude: &sm.amplitude,
            phase: &sm.phase,
            rms_error: sa.error.rms,
            max_error: sa.error.max,
            clip_rms_error: sa.clip_error.rms,
            filled_frames: sa.signal.filled_frames,
            raw: &sa.signal.values,
            stride_mean: sa.mean_stride.as_ref().map(|m| m.mean.clone()),
            stride_sd: sa.mean_stride.as_ref().map(|m| m.sd.clone()),
            stride_cycles: sa.mean_stride.as_ref().map(|m| m.cycles),
            stride_partial_cycles: sa.mean_stride.as_ref().map(|m| m.partial_cycles),
        })
        .collect();
    let measured: Vec<Leg> = analysis
        .model
        .signals
        .iter()
        .filter_map(|s| s.id.leg)
        .collect();
    let legs = Leg::ALL
        .into_iter()
        .filter_map(|leg| {
            let chain = analysis.kinematics.chains.iter().find(|c| c.leg == leg);
            let events = analysis.gait.legs.iter().find(|e| e.leg == leg);
            if measured.contains(&leg) {
                Some(LegSummary::new(
                    leg,
                    chain.map(|c| c.points.clone()).unwrap_or_default(),
                    true,
                    events,
                ))
            } else if measured.contains(&leg.opposite()) {
                Some(LegSummary::new(leg, Vec::new(), false, None))
            } else {
                None
            }
        })
        .collect();
    AnalysisSummary {
        layout: analysis.layout,
        fps: analysis.fps,
        fps_source: analysis.fps_source,
        has_time_column: analysis.kinematics.time_s.is_some(),
        frames: analysis.kinematics.frames(),
        first_row: analysis.kinematics.first_row,
        stride_frames: analysis.stride_frames,
        proposed_stride_frames: analysis.stride_estimate.map(|e| e.stride_frames),
        stride_correlation: analysis.stride_estimate.map(|e| e.correlation),
        stride_source: analysis.stride_source,
        stride_from_cycles: analysis.stride_proposal,
        limb_phases: analysis.gait.phases.as_ref().map(Into::into),
        gait: analysis.gait.gait.map(Into::into),
        mean_cycles: analysis
            .mean_cycles
            .iter()
            .map(|&(a, b)| StanceSummary {
                start: a + analysis.kinematics.first_row,
                end: b + analysis.kinematics.first_row,
            })
            .collect(),
        preset: analysis.preset,
        individuals: &analysis.individuals,
        individual: analysis.individual.as_deref(),
        signals,
        legs,
        side_lags: &analysis.side_lags,
        half_stride_frames: analysis.stride_frames as f64 / 2.0,
        validation: analysis.validation.as_ref(),
        warnings: &analysis.warnings,
        model: &analysis.model,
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

/// What `Session.loadDescribed` returns: the file's description and, when it could be
/// analysed, the result `analyze` gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Described<'a> {
    /// What the file holds.
    pub description: FileDescription,
    /// Its analysis, `None` when its points fit no preset and no chains were given.
    pub result: Option<AnalysisSummary<'a>>,
}

impl<'a> Described<'a> {
    /// The description and the summary of `analysis`; with `raw` false the signals' raw
    /// values are left out (the worker then sends the page only what it draws).
    pub fn new(description: FileDescription, analysis: Option<&'a Analysis>, raw: bool) -> Self {
        let mut result = analysis.map(summary);
        if !raw {
            let signals = result.iter_mut().flat_map(|r| r.signals.iter_mut());
            signals.for_each(|s| s.raw = &[]);
        }
        Described {
            description,
            result,
        }
    }
}

/// A model and its rig, as `decodeWalk` and `retargetModel` return them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelAndRig<'a> {
    /// The model.
    #[serde(serialize_with = "model_shape")]
    pub model: &'a GaitModel,
    /// Its rig, `null` when there is none.
    pub rig: Option<&'a gaitwave::rig::Rig>,
}

/// Reads a file and says what it holds, without analysing it.
///
/// # Errors
///
/// What the parser refuses ([`parse`]).
pub fn describe(text: &str, individual: Option<String>) -> gaitwave::Result<FileDescription> {
    Ok(describe_parsed(&parse(text, &ParseOptions { individual })?))
}

/// What a file read by [`parse`] holds ([`describe`] without the reading).
pub fn describe_parsed(parsed: &Parsed) -> FileDescription {
    let (points, frames, is_tracks) = match &parsed.content {
        Content::Tracks(t) => (
            t.points.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
            t.frames(),
            true,
        ),
        Content::Signals(t) => (
            t.columns.iter().map(|c| c.name.clone()).collect(),
            t.frames(),
            false,
        ),
    };
    let preset = is_tracks.then(|| detect_preset(&points)).flatten();
    FileDescription {
        layout: parsed.layout,
        frames,
        individuals: parsed.individuals.clone(),
        individual: parsed.individual.clone(),
        preset: preset.as_ref().map(|p| p.name),
        chains: preset.map(|p| p.all_chains()).unwrap_or_default(),
        points,
        warnings: parsed.warnings.clone(),
    }
}

#[cfg(test)]
mod tests {
    use gaitwave::settings::Settings;

    const JONES: &str = gaitwave_fixtures::JONES;

    #[test]
    fn a_signal_keeps_its_field_names_and_order() {
        let settings = Settings {
            keep_grids: false,
            ..Settings::default()
        };
        let a = gaitwave::pipeline::analyze(JONES, &settings).unwrap();
        let summary = super::summary(&a);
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
                "raw",
                "strideMean",
                "strideSd",
                "strideCycles",
                "stridePartialCycles"
            ]
        );
        // A model's signal has the model JSON's fields, in its order.
        assert_eq!(
            keys(serde_json::to_string(&summary.model.signals[0]).unwrap()),
            gaitwave::export::json::SIGNAL_FIELDS
        );
        let json = serde_json::to_value(&summary).unwrap();
        assert_eq!(json["signals"][0]["leg"], "front-left");
        assert_eq!(json["signals"][0]["kind"], "angle");
    }

    #[test]
    fn a_description_without_raw_values_keeps_everything_else() {
        let a = gaitwave::pipeline::analyze(JONES, &Settings::default()).unwrap();
        let description = super::describe(JONES, None).unwrap();
        let with = super::Described::new(description.clone(), Some(&a), true);
        let without = super::Described::new(description.clone(), Some(&a), false);
        let (with, without) = (with.result.unwrap(), without.result.unwrap());
        assert!(with.signals.iter().all(|s| !s.raw.is_empty()));
        assert!(without.signals.iter().all(|s| s.raw.is_empty()));
        let mut restored = without.clone();
        for (s, w) in restored.signals.iter_mut().zip(&with.signals) {
            s.raw = w.raw;
        }
        assert_eq!(restored, with);
        assert_eq!(super::Described::new(description, None, false).result, None);
    }
}
