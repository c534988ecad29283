//! Cells as numbers: plain decimals read fast, a decimal comma where the delimiter allows it,
//! the missing spellings (`NaN`), and errors that name the cell's line, column and header.

use super::message::{col_number, shorten};
use super::tokenize::{trimmed, Row, Table};
use super::MAX_CELL_MAGNITUDE;
use crate::error::{Error, Result};

/// Reads cells as numbers, with the positions and names errors need.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Numbers {
    /// Whether `,` is a decimal mark (the delimiter is `;` or tab).
    pub decimal_comma: bool,
}

/// The problem named for a cell beyond [`MAX_CELL_MAGNITUDE`].
const OUT_OF_RANGE: &str = "a number too large (at most 1e100 in size)";

impl Numbers {
    /// The number reader for a table's delimiter: a decimal comma unless the delimiter is `,`.
    pub fn of(table: &Table<'_>) -> Numbers {
        Numbers {
            decimal_comma: table.delimiter != b',',
        }
    }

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

/// Whether a cell is a missing value: empty, `nan`, `NA`, `null` (any case).
pub(crate) fn is_missing(cell: &str) -> bool {
    let c = cell.trim();
    c.is_empty()
        || c.eq_ignore_ascii_case("nan")
        || c.eq_ignore_ascii_case("na")
        || c.eq_ignore_ascii_case("null")
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
