//! The charts a caller can ask for by name: the one list of their names, what each needs, and
//! which read-out it gives.

use crate::error::{Error, Result};
use crate::plot::readout::ChartKind;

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
}

impl Chart {
    /// Every chart, in the order the API lists them.
    pub const ALL: [Chart; 7] = [
        Chart::Raw,
        Chart::RawCompact,
        Chart::Extension,
        Chart::Upsampled,
        Chart::Amplitude,
        Chart::Phase,
        Chart::Series,
    ];

    /// The chart's API name.
    pub fn name(self) -> &'static str {
        match self {
            Chart::Raw => "raw",
            Chart::RawCompact => "rawCompact",
            Chart::Extension => "extension",
            Chart::Upsampled => "upsampled",
            Chart::Amplitude => "amplitude",
            Chart::Phase => "phase",
            Chart::Series => "series",
        }
    }

    /// The chart of an API name.
    ///
    /// # Errors
    ///
    /// An unknown name, with the list of known ones.
    pub fn from_name(name: &str) -> Result<Chart> {
        Chart::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .ok_or_else(|| {
                let known: Vec<&str> = Chart::ALL.iter().map(|c| c.name()).collect();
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
        matches!(
            self,
            Chart::Raw | Chart::RawCompact | Chart::Extension | Chart::Upsampled
        )
    }

    /// The read-out the chart gives under the cursor.
    pub fn readout_kind(self) -> ChartKind {
        match self {
            Chart::Raw | Chart::RawCompact => ChartKind::Raw,
            Chart::Extension => ChartKind::Extension,
            Chart::Upsampled => ChartKind::Upsampled,
            Chart::Amplitude => ChartKind::Amplitude,
            Chart::Phase => ChartKind::Phase,
            Chart::Series => ChartKind::Series,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_an_unknown_one_lists_them() {
        for c in Chart::ALL {
            assert_eq!(Chart::from_name(c.name()).unwrap(), c);
        }
        assert_eq!(
            Chart::from_name("pie").unwrap_err().to_string(),
            "chart: unknown chart \"pie\" (raw, rawCompact, extension, upsampled, amplitude, phase, series)"
        );
    }
}
