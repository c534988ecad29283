//! A wide CSV of positions: optional `frame` and `time` / `time_s` columns, then
//! `<point>_x`, `<point>_y` pairs, each optionally with `<point>_likelihood` (or `_p`,
//! `_score`). The separator before the suffix may also be `.` or a space (`LeftKnee x`);
//! suffixes are matched in any case.

use std::collections::HashMap;

use super::columns::{check_row_widths, column, frames_and_times, index_column, named_columns};
use super::message::{col_number, shorten};
use super::number::Numbers;
use super::tokenize::{Fields, Table};
use super::{Content, Layout, Parsed};
use crate::error::{Error, Result};
use crate::track::{PointTrack, Tracks};

/// Which coordinate a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Axis {
    X,
    Y,
    Likelihood,
}

impl Axis {
    fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Likelihood => "likelihood",
        }
    }
}

/// Splits `LeftKnee_x` / `LeftKnee.x` / `LeftKnee x` into the point and the coordinate.
fn split_coord(name: &str) -> Option<(&str, Axis)> {
    let cut = name.rfind(['_', '.', ' '])?;
    let point = name.get(..cut)?.trim_end();
    let suffix = name.get(cut + 1..)?;
    let axis = match suffix.to_ascii_lowercase().as_str() {
        "x" => Axis::X,
        "y" => Axis::Y,
        "likelihood" | "p" | "score" => Axis::Likelihood,
        _ => return None,
    };
    (!point.is_empty()).then_some((point, axis))
}

/// Whether every named column besides frame and time is a coordinate and some point has both
/// x and y (the positions rule of the module doc of `parse`).
pub(crate) fn looks_like_positions(header: &Fields<'_>) -> bool {
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for name in header.iter() {
        if name.is_empty() || index_column(name).is_some() {
            continue;
        }
        match split_coord(name) {
            Some((p, Axis::X)) => xs.push(p),
            Some((p, Axis::Y)) => ys.push(p),
            Some((_, Axis::Likelihood)) => {}
            None => return false,
        }
    }
    xs.iter().any(|p| ys.contains(p))
}

/// A point and the columns of its coordinates.
#[derive(Debug, Default)]
struct Point {
    name: String,
    cols: [Option<usize>; 3],
}

/// Reads a positions CSV.
pub(crate) fn read(table: &Table) -> Result<Parsed> {
    let mut warnings = Vec::new();
    let header = table.header();
    let data = table.rows.as_slice();
    check_row_widths(data, header.fields.len(), &mut warnings)?;
    let numbers = Numbers::of(table);
    let (frame_index, time_s) = frames_and_times(header, data, numbers)?;

    let mut points: Vec<Point> = Vec::new();
    let mut lookup: HashMap<&str, usize> = HashMap::new();
    for j in named_columns(header, data, &mut warnings)? {
        let name = header.get(j);
        let Some((point, axis)) = split_coord(name) else {
            return Err(Error::parse(
                header.line,
                Some(col_number(j)),
                format!(
                    "column \"{}\" is not a <point>_x / <point>_y / <point>_likelihood column",
                    shorten(name, 200)
                ),
            ));
        };
        let next = points.len();
        let i = *lookup.entry(point).or_insert(next);
        if i == next {
            points.push(Point {
                name: point.to_owned(),
                ..Point::default()
            });
        }
        let Some(slot) = points.get_mut(i).map(|p| &mut p.cols[axis as usize]) else {
            continue;
        };
        if slot.is_some() {
            return Err(Error::parse(
                header.line,
                Some(col_number(j)),
                format!(
                    "point \"{}\" has a second {} column (\"{}\")",
                    shorten(point, 200),
                    axis.name(),
                    shorten(name, 200)
                ),
            ));
        }
        *slot = Some(j);
    }

    let mut tracks = Vec::with_capacity(points.len());
    for p in &points {
        let [x, y, lik] = p.cols;
        let (Some(x), Some(y)) = (x, y) else {
            // Name the first column of the point, which pairs with nothing.
            let (lone, lacks) = match (x, y, lik) {
                (Some(c), None, _) => (c, "y"),
                (None, Some(c), _) => (c, "x"),
                (None, None, Some(c)) => (c, "x and y"),
                _ => continue,
            };
            return Err(Error::parse(
                header.line,
                Some(col_number(lone)),
                format!(
                    "column \"{}\" pairs with no {lacks} column of point \"{}\"",
                    shorten(header.get(lone), 200),
                    shorten(&p.name, 200)
                ),
            ));
        };
        tracks.push(PointTrack {
            name: p.name.clone(),
            x_px: column(data, x, header.get(x), numbers)?,
            y_px: column(data, y, header.get(y), numbers)?,
            likelihood: match lik {
                Some(c) => Some(column(data, c, header.get(c), numbers)?),
                None => None,
            },
        });
    }
    if tracks.is_empty() {
        return Err(Error::layout(
            "the file has no <point>_x / <point>_y columns",
        ));
    }
    Ok(Parsed {
        layout: Layout::Positions,
        content: Content::Tracks(Tracks::new(frame_index, time_s, tracks)?),
        individuals: Vec::new(),
        individual: None,
        warnings,
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::super::{parse, Content, Layout, ParseOptions, Parsed};
    use super::{split_coord, Axis};

    /// The parse of a text that must parse (the format tests of `parse/` share it).
    pub(in crate::parse) fn ok(text: &str) -> Parsed {
        parse(text, &ParseOptions::default()).unwrap()
    }

    /// The message of a text that must not parse.
    pub(in crate::parse) fn err(text: &str) -> String {
        parse(text, &ParseOptions::default())
            .unwrap_err()
            .to_string()
    }

    fn tracks(p: &Parsed) -> &crate::track::Tracks {
        match &p.content {
            Content::Tracks(t) => t,
            Content::Signals(_) => panic!("signals"),
        }
    }

    #[test]
    fn splits_names() {
        assert_eq!(split_coord("LeftKnee_x"), Some(("LeftKnee", Axis::X)));
        assert_eq!(split_coord("Left Knee.Y"), Some(("Left Knee", Axis::Y)));
        assert_eq!(split_coord("LeftKnee x"), Some(("LeftKnee", Axis::X)));
        assert_eq!(split_coord("hip_p"), Some(("hip", Axis::Likelihood)));
        assert_eq!(split_coord("_x"), None);
        assert_eq!(split_coord("knee_deg"), None);
    }

    #[test]
    fn reads_positions_with_frame_and_time() {
        let p = ok("Frame,Time_s,knee_x,knee_y,knee_likelihood,hip x,hip y\n\
                    10,0.5,1,2,0.9,3,4\n11,0.6,,nan,0.1,5,6\n");
        assert_eq!(p.layout, Layout::Positions);
        let t = tracks(&p);
        assert_eq!(t.frame_index, vec![10.0, 11.0]);
        assert_eq!(t.time_s, Some(vec![0.5, 0.6]));
        let knee = t.point("knee").unwrap();
        assert!(knee.x_px[1].is_nan() && knee.y_px[1].is_nan());
        assert_eq!(knee.likelihood, Some(vec![0.9, 0.1]));
        assert_eq!(t.point("hip").unwrap().y_px, vec![4.0, 6.0]);
        assert!(t.point("hip").unwrap().likelihood.is_none());
    }

    #[test]
    fn frames_default_to_row_numbers() {
        let p = ok("a.x\ta.y\n1\t2\n3\t4\n");
        assert_eq!(tracks(&p).frame_index, vec![0.0, 1.0]);
        assert!(tracks(&p).time_s.is_none());
    }

    #[test]
    fn semicolon_decimal_comma_bom_crlf() {
        let p = ok("\u{feff}frame;a_x;a_y\r\n0;1,25;-2,5\r\n1;3;4\r\n");
        let a = tracks(&p).point("a").unwrap();
        assert_eq!(a.x_px, vec![1.25, 3.0]);
        assert_eq!(a.y_px, vec![-2.5, 4.0]);
    }

    #[test]
    fn unpaired_column_is_named() {
        let e = err("frame,knee_x,knee_y,hip_x\n0,1,2,3\n");
        assert_eq!(
            e,
            "line 1, column 4: column \"hip_x\" pairs with no y column of point \"hip\""
        );
        let e = err("frame,knee_x,knee_y,hip_p\n0,1,2,3\n");
        assert!(e.starts_with("line 1, column 4: column \"hip_p\""), "{e}");
    }

    #[test]
    fn duplicates_are_errors() {
        assert!(err("a_x,a_y,a_x\n1,2,3\n").contains("\"a_x\" appears twice"));
        assert!(err("a_x,a_y,a.x\n1,2,3\n").contains("second x column"));
        assert!(err("frame,frame,a_x,a_y\n1,2,3,4\n").contains("second \"frame\""));
    }

    #[test]
    fn cell_errors_have_positions() {
        assert_eq!(
            err("frame,LeftKnee x,LeftKnee y\n0,1,2\n1,abc,2\n"),
            "line 3, column 2: not a number: \"abc\" (column \"LeftKnee x\")"
        );
        assert_eq!(
            err("frame,a_x,a_y\n0,1,1e309\n"),
            "line 2, column 3: not a finite number: \"1e309\" (column \"a_y\")"
        );
        assert!(err("frame,a_x,a_y\n,1,2\n").starts_with("line 2, column 1: the frame number"));
        assert!(err("frame,a_x,a_y\n0,1,2,3\n").starts_with("line 2: the row has 4 fields"));
    }

    #[test]
    fn trailing_delimiter_column_is_ignored() {
        let p = ok("a_x,a_y,\n1,2,\n3,4,\n");
        assert_eq!(tracks(&p).frames(), 2);
        assert!(p.warnings.iter().any(|w| w.contains("column 3")));
        assert!(err("a_x,a_y,\n1,2,5\n").starts_with("line 2, column 3"));
    }
}
