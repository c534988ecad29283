//! What a run of the pipeline gives: every stage's output per signal ([`SignalAnalysis`]) and
//! the whole analysis with its model ([`Analysis`]), kept so that the page can plot any stage
//! and a later change (K, the stride) need not start from the text again.

use crate::condition::{Conditioned, StrideEstimate, StrideSource};
use crate::error::{Error, Result};
use crate::gait::{
    stride::{MeanStride, StrideProposal},
    GaitEvents,
};
use crate::kinematics::{Kinematics, Signal};
use crate::model::estimate::Grids;
use crate::model::{GaitModel, SeriesError};
use crate::parse::Layout;
use crate::rig::Rig;
use crate::settings::Settings;
use crate::spectrum::Spectrum;
use crate::synthesis::SideLag;
use crate::track::FpsSource;
use crate::validation::Validation;

/// One signal through every stage.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalAnalysis {
    /// The raw signal (kinematics' output).
    pub signal: Signal,
    /// Its conditioned stride and periodic extension.
    pub conditioned: Conditioned,
    /// The extension upsampled to N samples.
    pub upsampled: Vec<f64>,
    /// The spectrum of the upsampled signal.
    pub spectrum: Spectrum,
    /// The K-term series on the N-point grid.
    pub reconstructed: Vec<f64>,
    /// The series against the upsampled signal.
    pub error: SeriesError,
    /// The model (bias and time shift added) against the raw signal over every kept frame.
    pub clip_error: SeriesError,
    /// With `strideModel` "mean": the cycles' mean stride and its SD per frame, which the
    /// conditioned stride was made from.
    pub mean_stride: Option<MeanStride>,
}

/// A whole analysis: every stage's output and the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The detected file layout.
    pub layout: Layout,
    /// The individuals of a multi-animal file.
    pub individuals: Vec<String>,
    /// The individual analysed.
    pub individual: Option<String>,
    /// The preset whose point names matched, when the caller gave no chains.
    pub preset: Option<&'static str>,
    /// Frames per second used.
    pub fps: f64,
    /// Where the frame rate came from.
    pub fps_source: FpsSource,
    /// Tracks to signals.
    pub kinematics: Kinematics,
    /// The stride estimate from the autocorrelation (also when the caller set the stride).
    pub stride_estimate: Option<StrideEstimate>,
    /// The stride length used, frames.
    pub stride_frames: usize,
    /// Where the stride length came from.
    pub stride_source: StrideSource,
    /// The gait events: stances, cycles, limb phases, the gait's name (empty for a signals
    /// file).
    pub gait: GaitEvents,
    /// The stride the cycles propose, when they give at least two.
    pub stride_proposal: Option<StrideProposal>,
    /// The cycles averaged by the mean-stride model, as kept-frame bounds `[start, end)`
    /// (empty for the one-stride model).
    pub mean_cycles: Vec<(usize, usize)>,
    /// Every signal through every stage.
    pub signals: Vec<SignalAnalysis>,
    /// The model.
    pub model: GaitModel,
    /// Measured left/right lags where both sides were tracked.
    pub side_lags: Vec<SideLag>,
    /// The model's error on strides left out of it, one at a time; `None` below two whole
    /// strides or without an angle signal.
    pub validation: Option<Validation>,
    /// Everything the student should know, from every stage.
    pub warnings: Vec<String>,
    /// The rig's dimensions, when the signals came from tracked chains.
    pub rig: Option<Rig>,
    /// The settings this analysis ran with.
    pub settings: Settings,
    /// Warnings of parsing and kinematics, kept so that a rerun from the signals repeats them.
    pub early_warnings: Vec<String>,
}

impl SignalAnalysis {
    /// Keeps the N-point grids of the signal and the series' error measured on them.
    pub(crate) fn set_grids(&mut self, grids: Grids) {
        self.upsampled = grids.upsampled;
        self.spectrum = grids.spectrum;
        self.reconstructed = grids.reconstructed;
        self.error = grids.error;
    }
}

impl Analysis {
    /// The signal whose K-term series is asked for, with K checked against N.
    ///
    /// # Errors
    ///
    /// No signal `signal`, or K not from 1 to N/2 - 1.
    pub fn series_signal(&self, signal: usize, components: usize) -> Result<&SignalAnalysis> {
        let count = self.signals.len();
        let sa = self.signals.get(signal).ok_or_else(|| {
            Error::setting(
                "signal",
                format!("no signal {signal}: the analysis has {count}"),
            )
        })?;
        let samples = self.settings.samples;
        if components == 0 || components >= samples / 2 {
            return Err(Error::setting(
                "components",
                format!(
                    "must be a whole number from 1 to {}, got {components}",
                    (samples / 2).saturating_sub(1)
                ),
            ));
        }
        Ok(sa)
    }
}
