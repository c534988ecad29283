//! Text to rows of fields: the `#` comment lines skipped, the delimiter sniffed, then the
//! crate's own reader for a text without quotes (fields are slices of the text) or the `csv`
//! crate's for a text with them (quoted fields unescaped), with each row's line in the file and
//! the size limits checked row by row.

use super::{MAX_COLUMNS, MAX_ROWS};
use crate::error::{Error, Result};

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
    pub(super) fn read(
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

/// `text.trim()`, with the usual case (an ASCII character that is not a space at either end,
/// which no Unicode white space is) answered without decoding a character.
pub(super) fn trimmed(text: &str) -> &str {
    let kept = |b: Option<&u8>| b.is_some_and(|b| b.is_ascii() && !b.is_ascii_whitespace());
    let bytes = text.as_bytes();
    if kept(bytes.first()) && kept(bytes.last()) {
        text
    } else {
        text.trim()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sniffs_delimiters() {
        assert_eq!(sniff_delimiter("a,b,c"), b',');
        assert_eq!(sniff_delimiter("a;b;c"), b';');
        assert_eq!(sniff_delimiter("a\tb\tc"), b'\t');
        assert_eq!(sniff_delimiter("\"a;b\",c"), b',');
        assert_eq!(sniff_delimiter("abc"), b',');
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
}
