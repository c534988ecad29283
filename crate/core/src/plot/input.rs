//! The small inputs each stage's charts take, so that a chart draws from exactly what it
//! shows and a model shown alone (no file) gives the spectrum and the series without a forged
//! analysis: [`ChartInput`] for one signal, [`ClipInput`] for what only a file has, and each
//! stage's part of them.

use crate::analysis::SignalAnalysis;
use crate::condition::Conditioned;
use crate::error::{Error, Result};
use crate::gait::stride::MeanStride;
use crate::kinematics::{Signal, SignalId};
use crate::spectrum::Spectrum;

/// What the stage 4 charts draw: a signal's spectrum and the repeats R that make bin `R h`
/// its h-th stride harmonic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumInput<'a> {
    /// The signal.
    pub id: &'a SignalId,
    /// Its spectrum.
    pub spectrum: &'a Spectrum,
    /// Repeats R of the periodic extension.
    pub repeats: usize,
}

/// What the stage 1 charts draw: the raw signal, the stride the conditioning took from it and,
/// for a mean-stride model, the cycles' mean.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawInput<'a> {
    /// The raw signal.
    pub signal: &'a Signal,
    /// Its conditioning (the stride's start and length are shaded).
    pub conditioned: &'a Conditioned,
    /// The cycles' mean stride and SD, for a mean-stride model.
    pub mean_stride: Option<&'a MeanStride>,
}

/// What the stage 2 chart draws: the raw signal and its conditioned, repeated stride.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtensionInput<'a> {
    /// The raw signal.
    pub signal: &'a Signal,
    /// Its conditioned stride and periodic extension.
    pub conditioned: &'a Conditioned,
}

/// What the stage 3 chart draws: the conditioned extension and its N upsampled values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpsampledInput<'a> {
    /// The signal (its name and unit).
    pub signal: &'a Signal,
    /// Its conditioned extension.
    pub conditioned: &'a Conditioned,
    /// The extension upsampled to N samples.
    pub upsampled: &'a [f64],
}

/// What the charts of stages 1 to 3 draw from, which only a file gives: the raw signal, its
/// conditioning, the mean stride and the upsampled extension. Each stage takes its part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipInput<'a> {
    /// The raw signal.
    pub signal: &'a Signal,
    /// Its conditioned stride and periodic extension.
    pub conditioned: &'a Conditioned,
    /// The cycles' mean stride, for a mean-stride model.
    pub mean_stride: Option<&'a MeanStride>,
    /// The extension upsampled to N samples.
    pub upsampled: &'a [f64],
}

impl<'a> ClipInput<'a> {
    /// Stage 1's part.
    pub fn raw(self) -> RawInput<'a> {
        let ClipInput {
            signal,
            conditioned,
            mean_stride,
            ..
        } = self;
        RawInput {
            signal,
            conditioned,
            mean_stride,
        }
    }

    /// Stage 2's part.
    pub fn extension(self) -> ExtensionInput<'a> {
        let (signal, conditioned) = (self.signal, self.conditioned);
        ExtensionInput {
            signal,
            conditioned,
        }
    }

    /// Stage 3's part.
    pub fn upsampled(self) -> UpsampledInput<'a> {
        let (signal, conditioned, upsampled) = (self.signal, self.conditioned, self.upsampled);
        UpsampledInput {
            signal,
            conditioned,
            upsampled,
        }
    }
}

/// What one signal's charts draw from: the file's signal, conditioning and upsampling when
/// there is a file (stages 1 to 3 need them), its spectrum and the upsampled signal (or, for a
/// model alone, its full series) on the N-point grid always.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartInput<'a> {
    /// The spectrum the stems draw, with the signal it belongs to.
    pub spectrum: SpectrumInput<'a>,
    /// The signal the series chart compares the K-term series with, over one period.
    pub upsampled: &'a [f64],
    /// What stages 1 to 3 draw, `None` for a model shown alone.
    pub clip: Option<ClipInput<'a>>,
}

/// The one place an analysis becomes the charts' inputs; a model alone builds its own
/// [`ChartInput`] with no clip (the web session's model view).
impl<'a> From<&'a SignalAnalysis> for ChartInput<'a> {
    fn from(sa: &'a SignalAnalysis) -> Self {
        ChartInput {
            spectrum: SpectrumInput {
                id: &sa.signal.id,
                spectrum: &sa.spectrum,
                repeats: sa.conditioned.repeats,
            },
            upsampled: &sa.upsampled,
            clip: Some(sa.into()),
        }
    }
}

impl<'a> From<&'a SignalAnalysis> for ClipInput<'a> {
    fn from(sa: &'a SignalAnalysis) -> Self {
        ClipInput {
            signal: &sa.signal,
            conditioned: &sa.conditioned,
            mean_stride: sa.mean_stride.as_ref(),
            upsampled: &sa.upsampled,
        }
    }
}

/// Each stage's input of an analysis, through [`ClipInput`]: what the chart functions take
/// (`draw_raw(area, &cx, &signal_analysis, fps)`).
macro_rules! stage_input_of_analysis {
    ($($input:ident => $part:ident),*) => {$(
        impl<'a> From<&'a SignalAnalysis> for $input<'a> {
            fn from(sa: &'a SignalAnalysis) -> Self {
                ClipInput::from(sa).$part()
            }
        }
    )*};
}
stage_input_of_analysis!(RawInput => raw, ExtensionInput => extension, UpsampledInput => upsampled);

impl<'a> From<&'a SignalAnalysis> for SpectrumInput<'a> {
    fn from(sa: &'a SignalAnalysis) -> Self {
        ChartInput::from(sa).spectrum
    }
}

impl<'a> ChartInput<'a> {
    /// The signal.
    pub fn id(&self) -> &'a SignalId {
        self.spectrum.id
    }

    /// What stages 1 to 3 draw, or the error that a model alone has none.
    ///
    /// # Errors
    ///
    /// A model shown alone.
    pub fn clip(&self) -> Result<ClipInput<'a>> {
        self.clip.ok_or_else(needs_file)
    }
}

/// The error of a chart of stages 1 to 3 asked of a model shown alone.
pub fn needs_file() -> Error {
    Error::analysis(
        "a model alone (from a link or a model JSON) has no raw signal: stages 1 to 3 need the file",
    )
}
