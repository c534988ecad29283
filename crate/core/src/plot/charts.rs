//! The charts a caller can ask for by name: one table of their names, titles and the stage
//! whose output each draws, and [`Chart::draw`], which draws one from its stage's input
//! ([`crate::plot::input`]).

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::plot::context::DrawContext;
use crate::plot::extension::draw_extension;
use crate::plot::input::ChartInput;
use crate::plot::layout::ChartInfo;
use crate::plot::raw::{draw_raw, draw_raw_compact};
use crate::plot::stems::{draw_stems, StemMode};
use crate::plot::upsampled::draw_upsampled;

/// One chart of one signal, as the JS API names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Chart {
    /// `raw`: the raw signal over the clip, the stride shaded (stage 1).
    Raw,
    /// `rawCompact`: the raw chart as a small multiple.
    RawCompact,
    /// `extension`: the periodic extension over the raw signal (stage 2).
    Extension,
    /// `upsampled`: the conditioned extension upsampled to N samples (stage 3).
    Upsampled,
    /// `amplitude`: amplitude stems of the first 100 bins (stage 4).
    Amplitude,
    /// `phase`: phase stems of the first 100 bins (stage 4).
    Phase,
    /// `series`: the upsampled signal against the K-term series (stage 5).
    Series,
    /// `footfall`: the footfall (Hildebrand) diagram of the clip's gait events, every foot
    /// at once (the signal index is not used).
    Footfall,
}

/// The stage whose output a chart draws (docs/method.md, sections 1 to 5), and so the input
/// it takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Stage {
    /// 1: the raw signal of the clip.
    Signal,
    /// 2: the conditioned stride and its periodic extension.
    Extension,
    /// 3: the extension upsampled to N samples.
    Upsampled,
    /// 4: the spectrum ([`SpectrumInput`](crate::plot::input::SpectrumInput)).
    Spectrum,
    /// 5: the K-term series against the upsampled signal.
    Series,
}

impl Stage {
    /// The stage's number in docs/method.md.
    pub fn number(self) -> u8 {
        match self {
            Stage::Signal => 1,
            Stage::Extension => 2,
            Stage::Upsampled => 3,
            Stage::Spectrum => 4,
            Stage::Series => 5,
        }
    }

    /// True for stages 1 to 3, which need the file's raw signal (a model alone has none).
    pub fn needs_clip(self) -> bool {
        self.number() <= 3
    }
}

/// One row of the chart table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChartSpec {
    /// The chart.
    pub chart: Chart,
    /// Its API name.
    pub name: &'static str,
    /// A title for a menu or a tab.
    pub title: &'static str,
    /// The stage whose output it draws.
    pub stage: Stage,
}

/// Every chart, in the order the API lists them: the one place a chart is named.
pub const CHARTS: [ChartSpec; 8] = [
    spec(Chart::Raw, "raw", "Raw signal", Stage::Signal),
    spec(
        Chart::RawCompact,
        "rawCompact",
        "Raw signal, small multiple",
        Stage::Signal,
    ),
    spec(
        Chart::Extension,
        "extension",
        "Periodic extension",
        Stage::Extension,
    ),
    spec(
        Chart::Upsampled,
        "upsampled",
        "Upsampled signal",
        Stage::Upsampled,
    ),
    spec(
        Chart::Amplitude,
        "amplitude",
        "Amplitude spectrum",
        Stage::Spectrum,
    ),
    spec(Chart::Phase, "phase", "Phase spectrum", Stage::Spectrum),
    spec(Chart::Series, "series", "Fourier series", Stage::Series),
    spec(
        Chart::Footfall,
        "footfall",
        "Footfall diagram",
        Stage::Signal,
    ),
];

/// A row of [`CHARTS`].
const fn spec(chart: Chart, name: &'static str, title: &'static str, stage: Stage) -> ChartSpec {
    ChartSpec {
        chart,
        name,
        title,
        stage,
    }
}

/// A chart as the JS API lists it (`charts()`): `{ name, title, stage, needsFile }`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ChartListing {
    /// The name `draw`, `svg` and `readout` take.
    pub name: &'static str,
    /// A title for a menu or a tab.
    pub title: &'static str,
    /// The stage's number in docs/method.md (1 to 5).
    pub stage: u8,
    /// True when a model shown alone cannot draw it (stages 1 to 3).
    pub needs_file: bool,
}

/// The chart table as the JS API lists it.
pub fn listing() -> Vec<ChartListing> {
    CHARTS
        .iter()
        .map(|c| ChartListing {
            name: c.name,
            title: c.title,
            stage: c.stage.number(),
            needs_file: c.stage.needs_clip(),
        })
        .collect()
}

/// Bins the stem charts show.
const STEM_BINS: usize = 100;

impl Chart {
    /// Every chart, in the order the API lists them.
    pub const ALL: [Chart; 8] = [
        Chart::Raw,
        Chart::RawCompact,
        Chart::Extension,
        Chart::Upsampled,
        Chart::Amplitude,
        Chart::Phase,
        Chart::Series,
        Chart::Footfall,
    ];

    /// The chart's row of [`CHARTS`].
    pub fn spec(self) -> &'static ChartSpec {
        // The table lists the charts in `ALL` order (tested).
        &CHARTS[self as usize]
    }

    /// The chart's API name.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// The chart of an API name.
    ///
    /// # Errors
    ///
    /// An unknown name, with the list of known ones.
    pub fn from_name(name: &str) -> Result<Chart> {
        CHARTS
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.chart)
            .ok_or_else(|| {
                let known: Vec<&str> = CHARTS.iter().map(|c| c.name).collect();
                Error::analysis(format!(
                    "chart: unknown chart \"{}\" ({})",
                    crate::chains::clip(name),
                    known.join(", ")
                ))
            })
    }

    /// True for the charts of stages 1 to 3, which need the file's raw signal (a model shown
    /// alone has none).
    pub fn needs_clip(self) -> bool {
        self.spec().stage.needs_clip()
    }

    /// Draws the chart of stages 1 to 4 from its input; the series chart (stage 5), which
    /// keeps a memo between draws, is drawn by [`crate::plot::series::draw_series_kept`], and
    /// the footfall diagram, which draws the events and not a signal, by
    /// [`crate::plot::footfall::draw_footfall`].
    ///
    /// # Errors
    ///
    /// A chart of stages 1 to 3 without the file, the series chart or the footfall diagram,
    /// or the chart's own errors (no finite value, the backend's errors).
    pub fn draw<DB: DrawingBackend>(
        self,
        area: &DrawingArea<DB, Shift>,
        cx: &DrawContext,
        input: &ChartInput<'_>,
        fps: f64,
    ) -> Result<ChartInfo> {
        match self {
            Chart::Raw => draw_raw(area, cx, input.clip()?.raw(), fps),
            Chart::RawCompact => draw_raw_compact(area, cx, input.clip()?.raw()),
            Chart::Extension => draw_extension(area, cx, input.clip()?.extension(), fps),
            Chart::Upsampled => draw_upsampled(area, cx, input.clip()?.upsampled(), fps),
            Chart::Amplitude => {
                draw_stems(area, cx, input.spectrum, STEM_BINS, StemMode::Amplitude)
            }
            Chart::Phase => draw_stems(area, cx, input.spectrum, STEM_BINS, StemMode::Phase),
            Chart::Series => Err(Error::analysis(
                "internal: the series chart is drawn with its memo",
            )),
            Chart::Footfall => Err(Error::analysis(
                "internal: the footfall diagram is drawn from the events",
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_an_unknown_one_lists_them() {
        for c in Chart::ALL {
            assert_eq!(c.spec().chart, c);
            assert_eq!(Chart::from_name(c.name()).unwrap(), c);
        }
        assert_eq!(
            Chart::from_name("pie").unwrap_err().to_string(),
            "chart: unknown chart \"pie\" (raw, rawCompact, extension, upsampled, amplitude, phase, series, footfall)"
        );
    }

    #[test]
    fn the_listing_says_which_charts_need_the_file() {
        let list = listing();
        assert_eq!(list.len(), CHARTS.len());
        let alone: Vec<&str> = list
            .iter()
            .filter(|c| !c.needs_file)
            .map(|c| c.name)
            .collect();
        assert_eq!(alone, ["amplitude", "phase", "series"]);
        assert_eq!(list[2].stage, 2);
        let json = serde_json::to_string(&list[0]).unwrap();
        assert_eq!(
            json,
            r#"{"name":"raw","title":"Raw signal","stage":1,"needsFile":true}"#
        );
    }

    #[test]
    fn a_chart_of_the_file_without_one_says_so() {
        use crate::plot::fixture::CX;
        let sa = crate::plot::fixture::analysis();
        let input = ChartInput {
            clip: None,
            ..ChartInput::from(&sa)
        };
        let (_, r) = crate::plot::fixture::svg(|a| Chart::Raw.draw(a, &CX, &input, 15.0));
        assert!(r.unwrap_err().to_string().starts_with("a model alone"));
        let (svg, r) = crate::plot::fixture::svg(|a| Chart::Amplitude.draw(a, &CX, &input, 15.0));
        assert!(r.is_ok() && svg.contains("amplitude of bins 0 .. 99"));
    }
}
