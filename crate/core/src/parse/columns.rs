//! What the layouts' readers share: a row's width against the header, the frame and time
//! columns, the named columns, one column's values, the individual to take, and the column
//! numbers and shortened names of messages.

use super::message::{col_number, shorten};
use super::number::Numbers;
use super::tokenize::Row;
use super::MAX_ROWS;
use crate::error::{Error, Result};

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

    #[test]
    fn shorten_counts_characters() {
        assert_eq!(shorten("äöü", 2), "äö…");
        assert_eq!(shorten("äöü", 3), "äöü");
    }
}
