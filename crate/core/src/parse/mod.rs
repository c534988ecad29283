//! Text to [`Tracks`] or a [`SignalTable`]: layout detection and one reader per layout.
//!
//! Every layout accepts `,` `;` or tab as delimiter, `.` or `,` as decimal mark (the `;` +
//! decimal-comma spreadsheet export), UTF-8 with or without a BOM, CRLF or LF line ends. Empty
//! cells and `nan` / `NA` / `null` are missing values (`NaN`); `inf` or a value too large for
//! `f64` is an error.
//!
//! # How a text is read
//!
//! 1. `detect::check_is_text` refuses what is no CSV text (empty, binary, UTF-16, JSON, XML
//!    or HTML) and notes, in the same pass over the bytes, whether the text has a `"` anywhere.
//! 2. `tokenize` splits the text into rows of fields, after the `#` comment lines, with the
//!    delimiter it sniffs from the header. A text without a `"` (nearly every tracking file)
//!    is split by the crate's own reader, whose fields are slices of the text: nothing to
//!    unescape, so nothing copied. Only a text with a quote somewhere goes to the `csv` crate,
//!    which unescapes quoted fields (a quoted field may hold a delimiter or a line end). For
//!    a quote-free text the two give the same rows and lines (a test compares them).
//! 3. `detect` names the layout from the header (below); the layout's reader (`dlc`, `sleap`,
//!    `positions`, `signals`) turns the rows into tracks or signals, reading cells as numbers
//!    with `number` and sharing the column helpers of `columns`.
//!
//! # Which layout a file is
//!
//! The first non-comment line (the header) decides:
//!
//! 1. first cell `scorer` (any case): **DeepLabCut** ([`Layout::DeepLabCut`]);
//! 2. columns `track` and `frame_idx`: **SLEAP** analysis CSV ([`Layout::Sleap`]);
//! 3. otherwise, leaving aside the `frame` and `time` / `time_s` columns (any case), when the
//!    file has no `#` comment lines, every other column is named like a coordinate
//!    (`<point>_x`, `<point>_y`, `<point>_likelihood` / `_p` / `_score`, with `_`, `.` or a
//!    space before the suffix) and at least one point has both x and y: **positions**
//!    ([`Layout::Positions`]); a coordinate column that then pairs with nothing is an error;
//! 4. anything else (`#` comment lines before the header, or any column not named like a
//!    coordinate): **signals** ([`Layout::Signals`]).
//!
//! So a signals file made only of translations named `_x` / `_y` needs a `#` comment line to
//! be read as signals.
//!
//! # Limits
//!
//! Text over [`MAX_TEXT_BYTES`], more than [`MAX_COLUMNS`] fields in a row or more than
//! [`MAX_ROWS`] data rows is refused with an error before any work that would grow with it.

mod columns;
mod detect;
mod dlc;
mod message;
mod number;
mod positions;
mod signals;
mod sleap;
mod tokenize;

use crate::error::{Error, Result};
use crate::track::{SignalTable, Tracks};
use tokenize::Table;

/// The largest text accepted, in bytes (64 MiB).
pub const MAX_TEXT_BYTES: usize = 64 * 1024 * 1024;
/// The most fields accepted in one row.
pub const MAX_COLUMNS: usize = 10_000;
/// The most data rows (frames) accepted.
pub const MAX_ROWS: usize = 2_000_000;
/// The largest number a cell may hold, in size: far beyond any coordinate, angle, time or
/// rate, and small enough that the squares and sums of the later stages stay finite (at 1e153
/// and beyond they overflowed to NaN biases and amplitudes).
pub const MAX_CELL_MAGNITUDE: f64 = 1e100;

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
///
/// # Errors
///
/// Text of no layout Gaitwave reads, or a cell or row that cannot be read (with its line and column).
pub fn parse(text: &str, options: &ParseOptions) -> Result<Parsed> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(Error::layout(format!(
            "the file is {} bytes; the limit is {} bytes (64 MiB)",
            text.len(),
            MAX_TEXT_BYTES
        )));
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let (quoted, lines) = detect::check_is_text(text)?;
    // The cells of a quote-free file, all rows together: one allocation instead of one per
    // row (100,000 rows: 100,000 fewer allocations, and in wasm hundreds fewer memory grows).
    let mut cells = Vec::new();
    let table = Table::read(text, quoted, lines, &mut cells)?;
    match detect::layout(&table) {
        Layout::DeepLabCut => dlc::read(&table, options),
        Layout::Sleap => sleap::read(&table, options),
        Layout::Positions => positions::read(&table),
        Layout::Signals => signals::read(&table),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> ParseOptions {
        ParseOptions::default()
    }

    fn err(text: &str) -> String {
        parse(text, &opts()).unwrap_err().to_string()
    }

    #[test]
    fn empty_and_blank_texts_are_errors() {
        assert!(err("").contains("empty"));
        assert!(err("  \n\r\n\t ").contains("empty"));
        assert!(err("# only a comment\n").contains("no header"));
    }

    #[test]
    fn header_without_data_is_an_error() {
        assert!(
            err("frame,a_x,a_y\n").contains("no data rows"),
            "{}",
            err("frame,a_x,a_y\n")
        );
        assert!(err("knee_deg\n").contains("no data rows"));
    }

    #[test]
    fn binary_and_utf16_are_errors() {
        let utf16: String = "frame,a_x\n".chars().flat_map(|c| [c, '\0']).collect();
        assert!(err(&utf16).contains("NUL"), "{}", err(&utf16));
        assert!(err("ab\u{1}\u{2}cd\n1\n").contains("control character"));
        assert!(err("line1\nx\0y").starts_with("line 2: "));
        // C1 controls (U+0080..U+009F, 0xC2 0x80..0x9F in UTF-8) are refused, U+0085 is not,
        // and neither are other characters whose UTF-8 has such a continuation byte.
        let e = err("frame,a_x,a_y\n0,1,2\n1\u{9b},2,3\n");
        assert!(e.starts_with("line 3: ") && e.contains("U+009B"), "{e}");
        assert!(err("frame,a_x,a_y\n0,1,2\n\u{7f}\n").contains("U+007F"));
        let ok = "frame,\u{100}\u{85}_x,\u{100}\u{85}_y\n0,1,2\n1,2,3\n2,3,4\n";
        assert!(parse(ok, &opts()).is_ok(), "{:?}", parse(ok, &opts()).err());
    }

    #[test]
    fn json_and_html_are_errors() {
        assert!(err("{\"a\": 1}").contains("JSON"));
        assert!(err("<html><body>hi</body></html>").contains("HTML"));
    }

    #[test]
    fn prose_is_an_error() {
        let e = err("Dear student,\nhere is your file.\n");
        assert!(e.contains("not a number"), "{e}");
    }

    #[test]
    fn too_large_text_is_refused() {
        let big = "a".repeat(MAX_TEXT_BYTES + 1);
        let e = err(&big);
        assert!(e.contains("64 MiB") && e.contains("limit"), "{e}");
    }

    #[test]
    fn too_many_columns_is_refused() {
        let header: Vec<String> = (0..=MAX_COLUMNS).map(|i| format!("s{i}")).collect();
        let text = format!("{}\n", header.join(","));
        let e = err(&text);
        assert!(e.contains("at most 10000 columns"), "{e}");
    }

    #[test]
    fn too_many_rows_is_refused() {
        let text = format!("knee\n{}", "1\n".repeat(MAX_ROWS + 1));
        let e = err(&text);
        assert!(
            e.contains("data rows") && e.contains("limit") && e.contains("2000000"),
            "{e}"
        );
    }

    #[test]
    fn bom_is_stripped() {
        let p = parse("\u{feff}frame,a_x,a_y\n0,1,2\n", &opts()).unwrap();
        assert_eq!(p.layout, Layout::Positions);
    }

    #[test]
    fn lines_are_counted_with_blank_lines_and_crlf() {
        let e = err("frame,a_x,a_y\r\n\r\n0,1,2\r\n\r\n1,x,2\r\n");
        assert!(
            e.starts_with("line 5, column 2: not a number: \"x\""),
            "{e}"
        );
        let e = err("# c\n\n# c\nknee_deg\n1\n\n\"multi\nline\"\nzz\n");
        assert!(e.starts_with("line 7, column 1: not a number"), "{e}");
        let e = err("knee_deg\n1\n\"multi\nline\"\nzz\n");
        assert!(e.starts_with("line 3, column 1"), "{e}");
        let e = err("knee_deg\n1\n\"2\"\nzz\n");
        assert!(e.starts_with("line 4, column 1"), "{e}");
    }

    #[test]
    fn long_cells_and_names_are_shortened() {
        let cell = "y".repeat(100);
        let e = err(&format!("knee_deg\n{cell}\n"));
        assert!(e.contains(&format!("\"{}…\"", "y".repeat(40))), "{e}");
        assert!(!e.contains(&"y".repeat(41)), "{e}");
        let name = "n".repeat(300);
        let e = err(&format!("{name},{name}\n1,2\n"));
        assert!(e.contains(&format!("{}…", "n".repeat(200))), "{e}");
        assert!(!e.contains(&"n".repeat(201)), "{e}");
    }

    #[test]
    fn no_panic_on_odd_inputs() {
        let odd = [
            "\"",
            "\"\"\"",
            ",",
            ";;;\n;;;",
            "scorer",
            "scorer\nbodyparts\ncoords\n",
            "scorer,a\nbodyparts\ncoords,x\n1,2,3\n",
            "scorer,,\nbodyparts,,\ncoords,,\n,,\n",
            "scorer,s,s\nindividuals,i,i\nbodyparts,a,a\ncoords,x,y\nimg.png,1,2\n",
            "track,frame_idx\n",
            "track,frame_idx\n,1e300\n",
            "track,frame_idx,a.x,a.y\nt,-1,1,2\n",
            "track,frame_idx,a.x,a.y\nt,0.5,1,2\n",
            "track,frame_idx,a.x,a.y\nt,0,1,2\nt,1999999999,1,2\n",
            "frame,a_x,a_y\n1e300,1,2\n",
            "\u{feff}",
            "\u{feff}\u{feff}a\n1\n",
            "#\n#\n",
            "\t\t\n\t\t\n",
            "é,ü\n1,2\n",
            "a_x,a_y,a_x\n1,2,3\n",
        ];
        for text in odd {
            let _ = parse(text, &opts());
            let _ = parse(
                text,
                &ParseOptions {
                    individual: Some("nobody".into()),
                },
            );
        }
    }
}
