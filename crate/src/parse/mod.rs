//! Text to [`Tracks`] or a [`SignalTable`]: layout detection and one reader per layout.
//!
//! Tokenising is the `csv` crate's. Every layout accepts `,` `;` or tab as delimiter, `.` or
//! `,` as decimal mark (the `;` + decimal-comma spreadsheet export), UTF-8 with or without a
//! BOM, CRLF or LF line ends. Empty cells and `nan` are missing values (`NaN`).

use crate::error::Result;
use crate::track::{SignalTable, Tracks};

/// The layouts Gaitwave reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Layout {
    /// DeepLabCut CSV: `scorer` / (`individuals`) / `bodyparts` / `coords` header rows.
    DeepLabCut,
    /// SLEAP analysis CSV: `track,frame_idx,instance.score,<node>.x,<node>.y,<node>.score`.
    Sleap,
    /// A wide CSV of positions: optional `frame` / `time` / `time_s`, then `<point>_x`, `<point>_y`.
    Positions,
    /// A CSV whose columns are already signals (angles in degrees unless `_rad`, or translations).
    Signals,
}

/// What a file holds once read.
#[derive(Debug, Clone, PartialEq)]
pub enum Content {
    /// Point positions, to go through kinematics.
    Tracks(Tracks),
    /// Ready-made signals, which skip kinematics.
    Signals(SignalTable),
}

/// Options that change how a file is read.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParseOptions {
    /// For multi-animal files: the individual (DLC) or track (SLEAP) to take; default the first.
    pub individual: Option<String>,
}

/// A parsed file.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// The layout that was detected.
    pub layout: Layout,
    /// The data.
    pub content: Content,
    /// Every individual (or SLEAP track) the file names, in file order; empty for single-animal files.
    pub individuals: Vec<String>,
    /// The individual that was taken, when the file names any.
    pub individual: Option<String>,
    /// Things the student should know (rows skipped, layout guesses, ...).
    pub warnings: Vec<String>,
}

/// Reads a file's text, detecting its layout.
pub fn parse(text: &str, options: &ParseOptions) -> Result<Parsed> {
    let _ = (text, options);
    Err(crate::error::Error::layout("parser not written yet"))
}
