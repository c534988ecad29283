//! Text to [`Tracks`] or a [`SignalTable`]: layout detection and one reader per layout.
//!
//! Tokenising is the `csv` crate's. Every layout accepts `,` `;` or tab as delimiter, `.` or
//! `,` as decimal mark (the `;` + decimal-comma spreadsheet export), UTF-8 with or without a
//! BOM, CRLF or LF line ends. Empty cells and `nan` / `NA` / `null` are missing values (`NaN`);
//! `inf` or a value too large for `f64` is an error.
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

mod dlc;
mod positions;
mod signals;
mod sleap;

use crate::error::{Error, Result};
use crate::track::{SignalTable, Tracks};

/// The largest text accepted, in bytes (64 MiB).
pub const MAX_TEXT_BYTES: usize = 64 * 1024 * 1024;
/// The most fields accepted in one row.
pub const MAX_COLUMNS: usize = 10_000;
/// The most data rows (frames) accepted.
pub const MAX_ROWS: usize = 2_000_000;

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
    let (quoted, lines) = check_is_text(text)?;
    // The cells of a quote-free file, all rows together: one allocation instead of one per
    // row (100,000 rows: 100,000 fewer allocations, and in wasm hundreds fewer memory grows).
    let mut cells = Vec::new();
    let table = Table::read(text, quoted, lines, &mut cells)?;
    match detect(&table) {
        Layout::DeepLabCut => dlc::read(&table, options),
        Layout::Sleap => sleap::read(&table, options),
        Layout::Positions => positions::read(&table),
        Layout::Signals => signals::read(&table),
    }
}

/// Refuses empty text, binary bytes and UTF-16 (NUL characters), and JSON / XML / HTML; says
/// whether the text has a `"` anywhere (found in the same pass over the bytes) and how many
/// `\n` it has.
fn check_is_text(text: &str) -> Result<(bool, usize)> {
    if text.trim().is_empty() {
        return Err(Error::layout("the file is empty"));
    }
    // Scan bytes, not chars: a control character is an ASCII byte below 0x20 or 0x7F, or
    // U+0080..U+009F, which UTF-8 writes as 0xC2 0x80..0x9F. Only a hit is decoded.
    let bytes = text.as_bytes();
    // Blocks of printable ASCII and line ends (nearly every block of a CSV file) are passed
    // over whole: the flag is a branch-free OR over the block, which the compiler vectorises.
    const BLOCK: usize = 64;
    // Whether a block is clean, and whether it has a quote.
    let scan = |block: &[u8]| {
        block.iter().fold((true, false), |(clean, quote), &b| {
            (
                clean & !((b < 0x20 && b != b'\n' && b != b'\r' && b != b'\t') || b >= 0x7f),
                quote | (b == b'"'),
            )
        })
    };
    let mut quoted = false;
    let mut block = 0;
    let mut hit = None;
    'blocks: while block < bytes.len() {
        let end = (block + BLOCK).min(bytes.len());
        let (clean, quote) = scan(&bytes[block..end]);
        quoted |= quote;
        if end - block < BLOCK || !clean {
            for i in block..end {
                let bad = match bytes[i] {
                    b'\n' | b'\t' | b'\r' => false,
                    b if b < 0x20 || b == 0x7f => true,
                    // U+0085 (next line) is allowed.
                    0xc2 => matches!(bytes.get(i + 1), Some(0x80..=0x84 | 0x86..=0x9f)),
                    _ => false,
                };
                if bad {
                    hit = Some(i);
                    break 'blocks;
                }
            }
        }
        block = end;
    }
    if let Some(i) = hit {
        let line = 1 + bytes[..i].iter().filter(|&&b| b == b'\n').count() as u64;
        let c = text.get(i..).and_then(|t| t.chars().next()).unwrap_or('\0');
        if c == '\0' {
            return Err(Error::parse(
                line,
                None,
                "the file contains NUL characters: it is binary or UTF-16 text, \
                 not a UTF-8 CSV file (save it as CSV UTF-8)",
            ));
        }
        return Err(Error::parse(
            line,
            None,
            format!(
                "the file contains the control character U+{:04X}: it looks binary, \
                 not a CSV text file",
                u32::from(c)
            ),
        ));
    }
    let first = text.trim_start().chars().next();
    if matches!(first, Some('{') | Some('[') | Some('<')) {
        return Err(Error::layout(
            "the file looks like JSON, XML or HTML, not a CSV table",
        ));
    }
    // A pass of its own, which the compiler vectorises (counted in the pass above, the
    // scan was not).
    let lines = bytes.iter().filter(|&&b| b == b'\n').count();
    Ok((quoted, lines))
}

/// Which layout a tokenised table is (see the module doc).
fn detect(table: &Table) -> Layout {
    let header = &table.header().fields;
    if header
        .get(0)
        .is_some_and(|s| s.eq_ignore_ascii_case("scorer"))
    {
        return Layout::DeepLabCut;
    }
    let has = |name: &str| header.iter().any(|h| h.eq_ignore_ascii_case(name));
    if has("track") && has("frame_idx") {
        return Layout::Sleap;
    }
    if table.comment_lines == 0 && positions::looks_like_positions(header) {
        Layout::Positions
    } else {
        Layout::Signals
    }
}

/// One tokenised row of the file, with the line it starts on.
#[derive(Debug, Clone)]
pub(crate) struct Row<'a> {
    /// 1-based line of the file the row starts on.
    pub line: u64,
    /// The fields, trimmed of surrounding whitespace.
    pub fields: Fields<'a>,
}

impl Row<'_> {
    /// The field at a 0-based index, or `""` past the end (a ragged row's missing field).
    pub fn get(&self, i: usize) -> &str {
        self.fields.get(i).unwrap_or("")
    }
}

/// The fields of one row: slices of the text itself when the file has no quotes (nearly every
/// file: nothing to unescape, so nothing to copy), the `csv` crate's record otherwise.
#[derive(Debug, Clone)]
pub(crate) enum Fields<'a> {
    /// Cells of a file without quotes, pointing into its text (the row's run of the cells of
    /// every row, which lie together in one vector).
    Slices(&'a [&'a str]),
    /// A record tokenised by the `csv` crate (one allocation for the whole row).
    Record(csv::StringRecord),
}

impl Fields<'_> {
    /// How many fields the row has.
    pub fn len(&self) -> usize {
        match self {
            Fields::Slices(cells) => cells.len(),
            Fields::Record(record) => record.len(),
        }
    }

    /// The field at a 0-based index.
    pub fn get(&self, i: usize) -> Option<&str> {
        match self {
            Fields::Slices(cells) => cells.get(i).copied(),
            Fields::Record(record) => record.get(i),
        }
    }

    /// The fields in order.
    pub fn iter(&self) -> impl Iterator<Item = &str> + '_ {
        (0..self.len()).map(|i| self.get(i).unwrap_or(""))
    }
}

/// A tokenised file: rows from the header on, and what was learnt while tokenising.
#[derive(Debug, Clone)]
pub(crate) struct Table<'a> {
    /// The first non-comment line.
    pub header: Row<'a>,
    /// Every row after the header.
    pub rows: Vec<Row<'a>>,
    /// The delimiter that was sniffed.
    pub delimiter: u8,
    /// How many `#` comment lines came before the header.
    pub comment_lines: usize,
}

impl<'a> Table<'a> {
    /// Skips leading `#` comment and blank lines, sniffs the delimiter, tokenises the rest;
    /// `quoted` says whether the text has a `"` anywhere, `lines` how many `\n` it has (for
    /// the capacities); a quote-free text's cells go into `cells`, which the rows borrow.
    fn read(
        text: &'a str,
        quoted: bool,
        lines: usize,
        cells: &'a mut Vec<&'a str>,
    ) -> Result<Table<'a>> {
        let mut start = 0usize;
        let mut comment_lines = 0usize;
        for line in text.split_inclusive('\n') {
            let t = line.trim();
            if t.starts_with('#') {
                comment_lines += 1;
            } else if !t.is_empty() {
                break;
            }
            start += line.len();
        }
        let body = text.get(start..).unwrap_or("");
        if body.trim().is_empty() {
            return Err(Error::layout(
                "the file has no header line (only comments or blank lines)",
            ));
        }
        let first_line = body.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
        let delimiter = sniff_delimiter(first_line);

        let mut rows = if quoted {
            read_quoted(body, start, delimiter, LineCounter::new(text))?
        } else {
            let skipped = text.as_bytes().get(..start).unwrap_or(&[]);
            let feeds = skipped.iter().filter(|&&b| b == b'\n').count();
            let first_line = 1 + u64::try_from(feeds).unwrap_or(u64::MAX - 1);
            read_plain(body, first_line, delimiter, lines, cells)?
        };
        if rows.is_empty() {
            return Err(Error::layout("the file has no rows"));
        }
        let header = rows.remove(0);
        Ok(Table {
            header,
            rows,
            delimiter,
            comment_lines,
        })
    }

    /// The first row (the header for one-header-row layouts).
    pub fn header(&self) -> &Row<'a> {
        &self.header
    }

    /// The number reader for this table's delimiter.
    pub fn numbers(&self) -> Numbers {
        Numbers {
            decimal_comma: self.delimiter != b',',
        }
    }
}

/// Turns byte offsets, visited in increasing order, into 1-based line numbers.
struct LineCounter<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: u64,
}

impl<'a> LineCounter<'a> {
    fn new(text: &'a str) -> Self {
        LineCounter {
            bytes: text.as_bytes(),
            pos: 0,
            line: 1,
        }
    }

    /// The line of the first byte at or after `offset` that is not a line end (csv reports a
    /// record as starting before the line ends that precede it).
    fn line_at(&mut self, offset: usize) -> u64 {
        let mut at = offset.min(self.bytes.len());
        while matches!(self.bytes.get(at), Some(b'\n' | b'\r')) {
            at += 1;
        }
        if at < self.pos {
            // Offsets only grow; recount from the start if one ever does not.
            self.pos = 0;
            self.line = 1;
        }
        let newlines = self
            .bytes
            .get(self.pos..at)
            .map(|s| s.iter().filter(|&&b| b == b'\n').count())
            .unwrap_or(0);
        self.line = self
            .line
            .saturating_add(u64::try_from(newlines).unwrap_or(u64::MAX));
        self.pos = at;
        self.line
    }
}

/// The size checks every row passes (`fields` counted before any cut), in file order.
fn check_row(line: u64, fields: usize, rows_before: usize) -> Result<()> {
    if fields > MAX_COLUMNS {
        return Err(Error::parse(
            line,
            None,
            format!("the row has {fields} fields; at most {MAX_COLUMNS} columns are accepted"),
        ));
    }
    // Up to three more DLC header rows come before the data.
    if rows_before > MAX_ROWS.saturating_add(3) {
        return Err(Error::parse(
            line,
            None,
            format!("the file has more data rows than the limit of {MAX_ROWS}"),
        ));
    }
    Ok(())
}

/// Tokenises text with no `"` in it, as the `csv` crate does: `\r`, `\n` and `\r\n` end a
/// record, blank lines are skipped, the delimiter splits fields, nothing is unescaped; each
/// field is a trimmed slice of the text, pushed onto `cells`, which the rows then borrow.
/// `first_line` is the line `body` begins on in the file; `line_feeds` (about its `\n`
/// count) sizes the vectors. A record holds no line end, so the line feeds between records
/// count the lines: no second pass over the text.
fn read_plain<'a>(
    body: &'a str,
    first_line: u64,
    delimiter: u8,
    line_feeds: usize,
    cells: &'a mut Vec<&'a str>,
) -> Result<Vec<Row<'a>>> {
    let bytes = body.as_bytes();
    let cell = |from: usize, to: usize| trimmed(body.get(from..to).unwrap_or(""));
    // Each row's line and the end of its run in `cells`.
    let mut ends: Vec<(u64, usize)> = Vec::with_capacity(line_feeds.saturating_add(1));
    let mut pos = 0usize;
    let mut line = first_line;
    while let Some(&b) = bytes.get(pos) {
        if matches!(b, b'\n' | b'\r') {
            line = line.saturating_add(u64::from(b == b'\n'));
            pos += 1;
            continue;
        }
        let mut count = 0usize;
        let mut from = pos;
        loop {
            pos = next_special(bytes, pos, delimiter);
            if bytes.get(pos) != Some(&delimiter) {
                break;
            }
            // Past the limit the row is only counted, for the message.
            if count < MAX_COLUMNS {
                cells.push(cell(from, pos));
            }
            count += 1;
            pos += 1;
            from = pos;
        }
        if count < MAX_COLUMNS {
            cells.push(cell(from, pos));
        }
        count += 1;
        check_row(line, count, ends.len())?;
        if ends.is_empty() {
            // Every row about as wide as the first: room for all the cells at once, but no
            // more than one per two bytes and a row (past that the vector grows as usual).
            let rows = line_feeds.saturating_add(1);
            let most = (bytes.len() / 2).saturating_add(rows);
            let wanted = rows.saturating_mul(cells.len()).min(most);
            cells.reserve(wanted.saturating_sub(cells.len()));
        }
        ends.push((line, cells.len()));
    }
    let cells: &'a [&'a str] = cells;
    let mut from = 0;
    Ok(ends
        .into_iter()
        .map(|(line, to)| {
            let row = Row {
                line,
                fields: Fields::Slices(cells.get(from..to).unwrap_or(&[])),
            };
            from = to;
            row
        })
        .collect())
}

/// The first delimiter or line end (`\n`, `\r`) at or after `pos`, or the length: eight
/// bytes at a time, where a cell of a tracking file is about as long.
fn next_special(bytes: &[u8], mut pos: usize, delimiter: u8) -> usize {
    const ONES: u64 = 0x0101_0101_0101_0101;
    const HIGHS: u64 = 0x8080_8080_8080_8080;
    // A high bit in each byte of `x` that is zero; wrongly also in some bytes above a zero
    // byte (the borrow), never below the first one, which is all that is read.
    let zero_bytes = |x: u64| x.wrapping_sub(ONES) & !x & HIGHS;
    let (d, n, r) = (ONES * u64::from(delimiter), ONES * 0x0a, ONES * 0x0d);
    while let Some(chunk) = bytes.get(pos..).and_then(|rest| rest.first_chunk::<8>()) {
        let word = u64::from_le_bytes(*chunk);
        let hits = zero_bytes(word ^ d) | zero_bytes(word ^ n) | zero_bytes(word ^ r);
        if hits != 0 {
            return pos + (hits.trailing_zeros() / 8) as usize;
        }
        pos += 8;
    }
    while let Some(&b) = bytes.get(pos) {
        if b == delimiter || b == b'\n' || b == b'\r' {
            break;
        }
        pos += 1;
    }
    pos
}

/// Tokenises text with quotes by the `csv` crate; `start` is where `body` begins in the file.
fn read_quoted(
    body: &str,
    start: usize,
    delimiter: u8,
    mut lines: LineCounter<'_>,
) -> Result<Vec<Row<'static>>> {
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .has_headers(false)
        .flexible(true)
        .from_reader(body.as_bytes());
    let mut rows = Vec::new();
    for record in reader.records() {
        let mut record = record.map_err(|e| {
            let line = e
                .position()
                .and_then(|p| usize::try_from(p.byte()).ok())
                .map(|b| lines.line_at(start.saturating_add(b)))
                .unwrap_or(1);
            Error::parse(line, None, format!("cannot read the row as CSV: {e}"))
        })?;
        let offset = record
            .position()
            .and_then(|p| usize::try_from(p.byte()).ok())
            .unwrap_or(0);
        let line = lines.line_at(start.saturating_add(offset));
        check_row(line, record.len(), rows.len())?;
        // Trimming rebuilds the record; most rows have nothing to trim.
        let padded = |f: &str| trimmed(f).len() != f.len();
        if record.iter().any(padded) {
            record.trim();
        }
        rows.push(Row {
            line,
            fields: Fields::Record(record),
        });
    }
    Ok(rows)
}

/// The delimiter among `,` `;` tab that occurs most often outside quotes (`,` on a tie).
fn sniff_delimiter(line: &str) -> u8 {
    let (mut comma, mut semi, mut tab) = (0usize, 0usize, 0usize);
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => comma += 1,
            ';' if !quoted => semi += 1,
            '\t' if !quoted => tab += 1,
            _ => {}
        }
    }
    if tab > comma && tab >= semi {
        b'\t'
    } else if semi > comma {
        b';'
    } else {
        b','
    }
}

/// Reads cells as numbers, with the positions and names errors need.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Numbers {
    /// Whether `,` is a decimal mark (the delimiter is `;` or tab).
    pub decimal_comma: bool,
}

/// The largest number a cell may hold, in size: far beyond any coordinate, angle, time or
/// rate, and small enough that the squares and sums of the later stages stay finite (at 1e153
/// and beyond they overflowed to NaN biases and amplitudes).
pub const MAX_CELL_MAGNITUDE: f64 = 1e100;

/// The problem named for a cell beyond [`MAX_CELL_MAGNITUDE`].
const OUT_OF_RANGE: &str = "a number too large (at most 1e100 in size)";

impl Numbers {
    /// A cell's value: `NaN` when missing, an error naming line, column and header otherwise.
    ///
    /// `col` is 0-based; messages give it 1-based.
    pub fn cell(&self, row: &Row, col: usize, column_name: &str) -> Result<f64> {
        let cell = row.get(col);
        self.value(cell).map_err(|what| {
            Error::parse(
                row.line,
                Some(col_number(col)),
                format!(
                    "{what}: \"{}\" (column \"{}\")",
                    shorten(cell, 40),
                    shorten(column_name, 200)
                ),
            )
        })
    }

    /// Parses one cell; `Err` holds the kind of problem ("not a number", ...).
    pub fn value(&self, cell: &str) -> std::result::Result<f64, &'static str> {
        // Nearly every cell of a tracking file, before anything else (a cell with spaces, a
        // decimal comma or anything but a plain decimal falls through to the rules below).
        if let Some(v) = plain_decimal(cell.as_bytes()) {
            return Ok(v);
        }
        let cell = trimmed(cell);
        // The usual cell, a plain decimal number: a digit or a point first (after a sign)
        // rules out the missing spellings and "inf" / "nan", so it goes straight to the float
        // parser (which then refuses anything else in it).
        let bytes = cell.as_bytes();
        let lead = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
        if bytes
            .get(lead)
            .is_some_and(|b| b.is_ascii_digit() || *b == b'.')
            && !(self.decimal_comma && bytes.contains(&b','))
        {
            // The standard parser (Eisel-Lemire, like fast-float2): fast-float2 took 9.5 % off
            // the instructions of reading a large file natively (callgrind) but made the
            // module 18 KB bigger gzipped (BENCHMARKS.md, issue 16).
            return finite(cell.parse::<f64>());
        }
        if is_missing(cell) {
            return Ok(f64::NAN);
        }
        let replaced;
        let text = if self.decimal_comma && cell.contains(',') {
            if cell.contains('.') || cell.matches(',').count() > 1 {
                return Err("not a number");
            }
            replaced = cell.replace(',', ".");
            replaced.as_str()
        } else {
            cell
        };
        // Rust also reads "inf", "infinity" and "nan" spellings: sort them out first.
        let unsigned = text.trim_start_matches(['+', '-']).as_bytes();
        let starts = |word: &[u8]| {
            unsigned.len() >= word.len() && unsigned[..word.len()].eq_ignore_ascii_case(word)
        };
        if starts(b"inf") {
            return Err("not a finite number");
        }
        if starts(b"nan") {
            return Err("not a number");
        }
        finite(text.parse::<f64>())
    }
}

/// Powers of ten that `f64` holds exactly.
const EXACT_POWERS_OF_TEN: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The value of a plain decimal `[+-]digits[.digits]` (no exponent) whose digits, the point
/// left out, make an integer `m` of at most 2^53 with at most 22 of them after the point; `None`
/// for anything else, which the standard parser then reads.
///
/// `m` and `10^k` are then both exact in `f64`, so the one division is the correctly rounded
/// value of the decimal: the very number the standard parser gives (its own first path), at a
/// fraction of its cost, for the cells of a tracking file ("1234.567").
fn plain_decimal(bytes: &[u8]) -> Option<f64> {
    let (negative, digits) = match bytes.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, bytes),
    };
    // Past 19 digits `m` may wrap; such a cell is then left to the standard parser.
    let digit = |b: u8| b.wrapping_sub(b'0');
    let mut m = 0u64;
    let mut i = 0;
    while let Some(&d) = digits.get(i).filter(|&&b| digit(b) < 10) {
        m = m.wrapping_mul(10).wrapping_add(u64::from(digit(d)));
        i += 1;
    }
    let whole = i;
    let mut after = 0;
    if digits.get(i) == Some(&b'.') {
        i += 1;
        while let Some(&d) = digits.get(i).filter(|&&b| digit(b) < 10) {
            m = m.wrapping_mul(10).wrapping_add(u64::from(digit(d)));
            i += 1;
            after += 1;
        }
    }
    let count = whole + after;
    if i != digits.len() || count == 0 || count > 19 || m > 1 << 53 {
        return None;
    }
    let value = (m as f64) / EXACT_POWERS_OF_TEN.get(after)?;
    Some(if negative { -value } else { value })
}

/// A parsed cell within [`MAX_CELL_MAGNITUDE`], or the problem with it.
fn finite(
    parsed: std::result::Result<f64, std::num::ParseFloatError>,
) -> std::result::Result<f64, &'static str> {
    match parsed {
        Ok(v) if v.is_finite() && v.abs() <= MAX_CELL_MAGNITUDE => Ok(v),
        Ok(v) if v.is_finite() => Err(OUT_OF_RANGE),
        Ok(_) => Err("not a finite number"),
        Err(_) => Err("not a number"),
    }
}

/// The columns `cols` of `rows` as numbers, read row by row, in the order of `cols`; `None` at
/// the first cell that is no number (the caller then reads column by column, whose error
/// names that cell).
pub(crate) fn read_columns(
    rows: &[&Row],
    cols: &[usize],
    numbers: Numbers,
) -> Option<std::vec::IntoIter<Vec<f64>>> {
    let mut out: Vec<Vec<f64>> = cols
        .iter()
        .map(|_| Vec::with_capacity(rows.len()))
        .collect();
    for row in rows {
        for (column, &c) in out.iter_mut().zip(cols) {
            column.push(numbers.value(row.get(c)).ok()?);
        }
    }
    Some(out.into_iter())
}

/// `text.trim()`, with the usual case (an ASCII character that is not a space at either end,
/// which no Unicode white space is) answered without decoding a character.
fn trimmed(text: &str) -> &str {
    let kept = |b: Option<&u8>| b.is_some_and(|b| b.is_ascii() && !b.is_ascii_whitespace());
    let bytes = text.as_bytes();
    if kept(bytes.first()) && kept(bytes.last()) {
        text
    } else {
        text.trim()
    }
}

/// Whether a cell is a missing value: empty, `nan`, `NA`, `null` (any case).
pub(crate) fn is_missing(cell: &str) -> bool {
    let c = cell.trim();
    c.is_empty()
        || c.eq_ignore_ascii_case("nan")
        || c.eq_ignore_ascii_case("na")
        || c.eq_ignore_ascii_case("null")
}

/// A 0-based column index as the 1-based column number of messages.
pub(crate) fn col_number(col: usize) -> u64 {
    u64::try_from(col).unwrap_or(u64::MAX).saturating_add(1)
}

/// Text cut to at most `max` characters (an ellipsis marks the cut), for messages.
pub(crate) fn shorten(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_owned()
    } else {
        let mut s: String = text.chars().take(max).collect();
        s.push('…');
        s
    }
}

/// Checks data rows against the header width: a longer row is an error, a shorter one is read
/// with missing trailing values and reported in `warnings`.
pub(crate) fn check_row_widths(
    rows: &[Row],
    width: usize,
    warnings: &mut Vec<String>,
) -> Result<()> {
    if rows.is_empty() {
        return Err(Error::layout("the file has a header but no data rows"));
    }
    if rows.len() > MAX_ROWS {
        return Err(Error::layout(format!(
            "the file has {} data rows; the limit is {MAX_ROWS}",
            rows.len()
        )));
    }
    let mut short = 0usize;
    for row in rows {
        let n = row.fields.len();
        if n > width {
            return Err(Error::parse(
                row.line,
                None,
                format!("the row has {n} fields but the header has {width}"),
            ));
        }
        if n < width {
            short += 1;
            if short <= 10 {
                warnings.push(format!(
                    "line {}: the row has {n} fields but the header has {width}; \
                     the missing fields are read as missing values",
                    row.line
                ));
            }
        }
    }
    if short > 10 {
        warnings.push(format!(
            "{} more short rows were read with missing values",
            short - 10
        ));
    }
    Ok(())
}

/// What a plain column header names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum IndexColumn {
    /// `frame` (also `frame_idx`, `frame_index`).
    Frame,
    /// `time` or `time_s`, seconds.
    Time,
}

/// Whether a header names the frame or the time column of a positions or signals file.
pub(crate) fn index_column(name: &str) -> Option<IndexColumn> {
    let n = name.trim().to_ascii_lowercase();
    match n.as_str() {
        "frame" | "frame_idx" | "frame_index" => Some(IndexColumn::Frame),
        "time" | "time_s" => Some(IndexColumn::Time),
        _ => None,
    }
}

/// The frame and time columns of a one-header-row table, read from its data rows.
///
/// Without a frame column frames are numbered 0, 1, 2, ...; a missing frame number is an error.
pub(crate) fn frames_and_times(
    header: &Row,
    data: &[Row],
    numbers: Numbers,
) -> Result<(Vec<f64>, Option<Vec<f64>>)> {
    let mut frame_col = None;
    let mut time_col = None;
    for (i, name) in header.fields.iter().enumerate() {
        let slot = match index_column(name) {
            Some(IndexColumn::Frame) => &mut frame_col,
            Some(IndexColumn::Time) => &mut time_col,
            None => continue,
        };
        if slot.is_some() {
            return Err(Error::parse(
                header.line,
                Some(col_number(i)),
                format!("a second \"{}\" column", shorten(name, 200)),
            ));
        }
        *slot = Some(i);
    }
    let frames = match frame_col {
        Some(c) => {
            let name = header.get(c);
            let mut v = Vec::with_capacity(data.len());
            for row in data {
                let f = numbers.cell(row, c, name)?;
                if f.is_nan() {
                    return Err(Error::parse(
                        row.line,
                        Some(col_number(c)),
                        "the frame number is missing",
                    ));
                }
                v.push(f);
            }
            v
        }
        None => (0..data.len()).map(|i| i as f64).collect(),
    };
    let times = match time_col {
        Some(c) => Some(column(data, c, header.get(c), numbers)?),
        None => None,
    };
    Ok((frames, times))
}

/// The columns of a one-header-row table that have a name, leaving aside the frame and time
/// columns. A nameless column is skipped (with a warning) when it is empty on every row, as a
/// trailing delimiter makes it, and is an error otherwise.
pub(crate) fn named_columns(
    header: &Row,
    data: &[Row],
    warnings: &mut Vec<String>,
) -> Result<Vec<usize>> {
    let mut out = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (j, name) in header.fields.iter().enumerate() {
        if index_column(name).is_some() {
            continue;
        }
        if name.is_empty() {
            if let Some(row) = data.iter().find(|r| !r.get(j).is_empty()) {
                return Err(Error::parse(
                    row.line,
                    Some(col_number(j)),
                    "a value under a column with no name in the header",
                ));
            }
            warnings.push(format!(
                "column {} has no name and no values; it was ignored",
                col_number(j)
            ));
            continue;
        }
        if !seen.insert(name) {
            return Err(Error::parse(
                header.line,
                Some(col_number(j)),
                format!("the column name \"{}\" appears twice", shorten(name, 200)),
            ));
        }
        out.push(j);
    }
    Ok(out)
}

/// One column's values over the data rows.
pub(crate) fn column(data: &[Row], col: usize, name: &str, numbers: Numbers) -> Result<Vec<f64>> {
    data.iter()
        .map(|row| numbers.cell(row, col, name))
        .collect()
}

/// Picks the individual `wanted` (default the first) among `names`, or says which exist.
///
/// `display` turns a name into its form in messages (SLEAP's empty track name).
pub(crate) fn choose_individual(
    names: &[String],
    wanted: Option<&str>,
    display: fn(&str) -> String,
) -> Result<usize> {
    match wanted {
        None => {
            if names.is_empty() {
                Err(Error::layout("the file names no individual"))
            } else {
                Ok(0)
            }
        }
        Some(w) => names
            .iter()
            .position(|n| n == w || display(n) == w)
            .ok_or_else(|| {
                let list: Vec<String> = names
                    .iter()
                    .map(|n| format!("\"{}\"", shorten(&display(n), 200)))
                    .collect();
                Error::setting(
                    "individual",
                    format!(
                        "the file has no individual \"{}\"; it has {}",
                        shorten(w, 200),
                        list.join(", ")
                    ),
                )
            }),
    }
}

/// A name as messages show it (no change; SLEAP has its own for the empty track).
pub(crate) fn plain_name(name: &str) -> String {
    name.to_owned()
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
    fn sniffs_delimiters() {
        assert_eq!(sniff_delimiter("a,b,c"), b',');
        assert_eq!(sniff_delimiter("a;b;c"), b';');
        assert_eq!(sniff_delimiter("a\tb\tc"), b'\t');
        assert_eq!(sniff_delimiter("\"a;b\",c"), b',');
        assert_eq!(sniff_delimiter("abc"), b',');
    }

    #[test]
    fn numbers_and_missing_values() {
        let dot = Numbers {
            decimal_comma: false,
        };
        let comma = Numbers {
            decimal_comma: true,
        };
        assert_eq!(dot.value("12.5"), Ok(12.5));
        assert_eq!(dot.value(" -3e2 "), Ok(-300.0));
        assert_eq!(comma.value("12,5"), Ok(12.5));
        assert_eq!(comma.value("12.5"), Ok(12.5));
        assert_eq!(dot.value("12,5"), Err("not a number"));
        assert_eq!(comma.value("1,2,3"), Err("not a number"));
        for m in ["", "nan", "NaN", "NA", "null", "NULL"] {
            assert!(dot.value(m).unwrap().is_nan(), "{m}");
        }
        for bad in ["inf", "-inf", "Infinity", "1e309", "-1e309"] {
            assert_eq!(dot.value(bad), Err("not a finite number"), "{bad}");
        }
        // Issue 15, case 2: coordinates of 1e153 and more gave NaN models.
        assert_eq!(dot.value("1e100"), Ok(1e100));
        assert_eq!(dot.value("-1e100"), Ok(-1e100));
        for huge in ["1.1e100", "-1e153", "3e200", "1e308"] {
            assert_eq!(dot.value(huge), Err(OUT_OF_RANGE), "{huge}");
        }
        assert_eq!(dot.value("abc"), Err("not a number"));
        assert_eq!(dot.value("-nan"), Err("not a number"));
    }

    #[test]
    fn plain_decimals_are_the_standard_parsers_numbers() {
        let mut cells: Vec<String> = [
            "0",
            "-0",
            "+0",
            "0.",
            ".0",
            "-.5",
            "+.5",
            "1.",
            "00012.50",
            "9007199254740992",
            "9007199254740993",
            "900719925474099.3",
            "0.1",
            "0.3",
            "1234.567",
            "-1234.567",
            "0.0000000000000000000001",
            "0.00000000000000000000001",
            "1234567890123456789",
            "12345678901234567890",
            "1.2.3",
            ".",
            "-",
            "+",
            "",
            "1e5",
            "1,5",
            "--1",
            "1-",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        // Seeded cells of every length and point position, as a tracking file has them.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let digits = (state % 20 + 1) as usize;
            let mut cell: String = (0..digits)
                .map(|i| char::from(b'0' + ((state >> (i * 3)) % 10) as u8))
                .collect();
            let point = (state >> 60) as usize % (digits + 1);
            if (state >> 59) & 1 == 1 {
                cell.insert(point, '.');
            }
            if (state >> 58) & 1 == 1 {
                cell.insert(0, '-');
            }
            cells.push(cell);
        }
        for cell in &cells {
            let standard = cell.parse::<f64>().ok();
            if let Some(v) = plain_decimal(cell.as_bytes()) {
                let s = standard.unwrap_or(f64::NAN);
                assert_eq!(v.to_bits(), s.to_bits(), "{cell}: {v} against {s}");
            }
        }
        assert_eq!(plain_decimal(b"1234.567"), Some(1234.567));
        assert_eq!(plain_decimal(b"1e5"), None);
        assert_eq!(plain_decimal(b"9007199254740993"), None);
    }

    #[test]
    fn quote_free_text_is_tokenised_as_the_csv_crate_does() {
        let texts = [
            "a,b,c\n1,2,3\n",
            "a,b\r\n\r\n1, 2 \r\n\n\n3,4,\n,\n",
            "a;b\r1;2\r\r3\n\u{a0}x\u{a0};\u{2003}y\n",
            "a\tb\t\n\t\n  \n x \t y z \n1\t2",
            "k\u{e9}y,\u{1f40e}\n\u{feff}1,2\n\n",
            "",
            "\n\r\n",
            "abcdefghijklmnopqrstuvwxyz,0123456789012345678901234567890\n,,,,,,,,,,,,,,,,,,\n",
        ];
        let fields = |rows: &[Row]| -> Vec<(u64, Vec<String>)> {
            rows.iter()
                .map(|r| (r.line, r.fields.iter().map(str::to_owned).collect()))
                .collect()
        };
        for text in texts {
            for delimiter in [b',', b';', b'\t'] {
                let feeds = text.matches('\n').count();
                let mut cells = Vec::new();
                let plain = read_plain(text, 1, delimiter, feeds, &mut cells).unwrap();
                let quoted = read_quoted(text, 0, delimiter, LineCounter::new(text)).unwrap();
                assert_eq!(fields(&plain), fields(&quoted), "{text:?}");
            }
        }
    }

    #[test]
    fn quotes_and_line_feeds_are_counted_in_the_text_check() {
        let text = "a,\"b\"\n1,2\r\n\n\t3,4\u{e9}\n".repeat(9);
        for from in 0..20 {
            for to in (from..text.len()).step_by(7) {
                let Some(part) = text.get(from..to) else {
                    continue;
                };
                if part.trim().is_empty() {
                    continue;
                }
                let expected = (part.contains('"'), part.matches('\n').count());
                assert_eq!(check_is_text(part).unwrap(), expected, "{part:?}");
            }
        }
    }

    #[test]
    fn special_bytes_are_found_eight_at_a_time() {
        let text = "ab,cdefghij\rk;lmnopqrstuvwxyz\u{e9}\u{2028}\n0123456789";
        let bytes = text.as_bytes();
        for delimiter in [b',', b';', b'\t'] {
            for start in 0..=bytes.len() {
                let expected = (start..bytes.len())
                    .find(|&i| matches!(bytes[i], b'\n' | b'\r') || bytes[i] == delimiter)
                    .unwrap_or(bytes.len());
                assert_eq!(next_special(bytes, start, delimiter), expected, "{start}");
            }
        }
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
    fn shorten_counts_characters() {
        assert_eq!(shorten("äöü", 2), "äö…");
        assert_eq!(shorten("äöü", 3), "äöü");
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
