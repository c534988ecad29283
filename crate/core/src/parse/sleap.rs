//! SLEAP analysis CSV: `track,frame_idx,instance.score,<node>.x,<node>.y,<node>.score,...`.
//!
//! Rows are grouped by `track` (an empty name is a track too, shown as "(unnamed)"); the
//! chosen track (default the first seen) is laid out over the dense frame range
//! `min..=max` of its `frame_idx`, with `NaN` on frames it has no row for.
//! [`Parsed::individuals`] lists every track in file order, even a single unnamed one.
//! `<node>.score` is the likelihood; an empty score (a user-labelled instance) counts as 1
//! where the point has x and y.

use super::columns::{check_row_widths, choose_individual};
use super::message::{col_number, shorten};
use super::number::Numbers;
use super::tokenize::{Row, Table};
use super::{Content, Layout, ParseOptions, Parsed, MAX_ROWS};
use crate::error::{Error, Result};
use crate::track::{PointTrack, Tracks};

/// How messages show the empty track name.
fn display(name: &str) -> String {
    if name.is_empty() {
        "(unnamed)".to_owned()
    } else {
        name.to_owned()
    }
}

/// A node and the columns of its coordinates.
#[derive(Debug)]
struct Node {
    name: String,
    x: Option<usize>,
    y: Option<usize>,
    score: Option<usize>,
}

/// Reads a SLEAP analysis CSV.
pub(crate) fn read(table: &Table, options: &ParseOptions) -> Result<Parsed> {
    let mut warnings = Vec::new();
    let header = table.header();
    let width = header.fields.len();
    let find = |name: &str| {
        header
            .fields
            .iter()
            .position(|h| h.eq_ignore_ascii_case(name))
    };
    let (Some(track_col), Some(frame_col)) = (find("track"), find("frame_idx")) else {
        return Err(Error::layout(
            "a SLEAP file needs track and frame_idx columns",
        ));
    };

    let mut nodes: Vec<Node> = Vec::new();
    let mut ignored = Vec::new();
    for (j, h) in header.fields.iter().enumerate() {
        if j == track_col || j == frame_col || h.eq_ignore_ascii_case("instance.score") {
            continue;
        }
        let Some((name, suffix)) = h.rsplit_once('.') else {
            ignored.push(h);
            continue;
        };
        let i = match nodes.iter().position(|n| n.name == name) {
            Some(i) => i,
            None => {
                nodes.push(Node {
                    name: name.to_owned(),
                    x: None,
                    y: None,
                    score: None,
                });
                nodes.len() - 1
            }
        };
        let Some(node) = nodes.get_mut(i) else {
            continue;
        };
        let slot = match suffix.to_ascii_lowercase().as_str() {
            "x" => &mut node.x,
            "y" => &mut node.y,
            "score" => &mut node.score,
            _ => {
                ignored.push(h);
                continue;
            }
        };
        if slot.is_some() {
            return Err(Error::parse(
                header.line,
                Some(col_number(j)),
                format!("a second column \"{}\"", shorten(h, 200)),
            ));
        }
        *slot = Some(j);
    }
    if !ignored.is_empty() {
        let list: Vec<String> = ignored
            .iter()
            .take(5)
            .map(|h| format!("\"{}\"", shorten(h, 200)))
            .collect();
        warnings.push(format!(
            "{} columns that are not <node>.x / .y / .score were ignored: {}",
            ignored.len(),
            list.join(", ")
        ));
    }
    nodes.retain(|n| n.x.is_some() || n.y.is_some() || n.score.is_some());
    for n in &nodes {
        if n.x.is_none() || n.y.is_none() {
            let lacks = if n.x.is_none() { "x" } else { "y" };
            return Err(Error::track(
                shorten(&n.name, 200),
                format!("has no .{lacks} column"),
            ));
        }
    }
    if nodes.is_empty() {
        return Err(Error::layout(
            "the SLEAP file has no <node>.x / <node>.y columns",
        ));
    }

    let data = table.rows.as_slice();
    check_row_widths(data, width, &mut warnings)?;

    let mut tracks: Vec<String> = Vec::new();
    for row in data {
        let t = row.get(track_col);
        if !tracks.iter().any(|n| n == t) {
            tracks.push(t.to_owned());
        }
    }
    let chosen = choose_individual(&tracks, options.individual.as_deref(), display)?;
    let chosen_name = tracks.get(chosen).cloned().unwrap_or_default();

    // The chosen track's rows and their frame numbers.
    let numbers = Numbers::of(table);
    let frame_name = header.get(frame_col);
    let mut rows: Vec<(u64, &Row)> = Vec::new();
    for row in data.iter().filter(|r| r.get(track_col) == chosen_name) {
        rows.push((frame_number(row, frame_col, frame_name, numbers)?, row));
    }
    let (Some(first), Some(last)) = (
        rows.iter().map(|r| r.0).min(),
        rows.iter().map(|r| r.0).max(),
    ) else {
        return Err(Error::layout("the chosen track has no rows"));
    };
    let span = last - first;
    if span >= MAX_ROWS as u64 {
        return Err(Error::layout(format!(
            "track \"{}\" spans frames {first} to {last}, more than the {MAX_ROWS} frames allowed",
            shorten(&display(&chosen_name), 200)
        )));
    }
    let n = usize::try_from(span).unwrap_or(MAX_ROWS).saturating_add(1);

    let mut points: Vec<PointTrack> = nodes
        .iter()
        .map(|node| PointTrack {
            name: node.name.clone(),
            x_px: vec![f64::NAN; n],
            y_px: vec![f64::NAN; n],
            likelihood: Some(vec![f64::NAN; n]),
        })
        .collect();
    let mut seen = vec![false; n];
    let mut repeated = 0usize;
    for (frame, row) in rows {
        let Some(slot) = usize::try_from(frame - first).ok().filter(|&i| i < n) else {
            continue;
        };
        if seen.get(slot).copied().unwrap_or(true) {
            repeated += 1;
            continue;
        }
        if let Some(s) = seen.get_mut(slot) {
            *s = true;
        }
        for (node, point) in nodes.iter().zip(points.iter_mut()) {
            let (Some(xc), Some(yc)) = (node.x, node.y) else {
                continue;
            };
            let x = numbers.cell(row, xc, header.get(xc))?;
            let y = numbers.cell(row, yc, header.get(yc))?;
            let score = match node.score {
                Some(c) => numbers.cell(row, c, header.get(c))?,
                None => f64::NAN,
            };
            let lik = if score.is_nan() && x.is_finite() && y.is_finite() {
                1.0
            } else {
                score
            };
            if let (Some(px), Some(py), Some(pl)) = (
                point.x_px.get_mut(slot),
                point.y_px.get_mut(slot),
                point.likelihood.as_mut().and_then(|l| l.get_mut(slot)),
            ) {
                *px = x;
                *py = y;
                *pl = lik;
            }
        }
    }
    if repeated > 0 {
        warnings.push(format!(
            "{repeated} rows repeat a frame of track \"{}\"; the first row of each frame was kept",
            shorten(&display(&chosen_name), 200)
        ));
    }
    let missing = seen.iter().filter(|s| !**s).count();
    if missing > 0 {
        warnings.push(format!(
            "track \"{}\" has no row for {missing} of the frames {first}..={last}; \
             they are missing values",
            shorten(&display(&chosen_name), 200)
        ));
    }
    let frame_index: Vec<f64> = (0..n).map(|i| (first as f64) + i as f64).collect();
    let tracks_out = Tracks::new(frame_index, None, points)?;
    Ok(Parsed {
        layout: Layout::Sleap,
        content: Content::Tracks(tracks_out),
        individuals: tracks,
        individual: Some(chosen_name),
        warnings,
    })
}

/// A row's `frame_idx` as a whole number of at most 2^53.
fn frame_number(row: &Row, col: usize, name: &str, numbers: Numbers) -> Result<u64> {
    let v = numbers.cell(row, col, name)?;
    let bad = |msg: &str| Error::parse(row.line, Some(col_number(col)), msg.to_owned());
    if v.is_nan() {
        return Err(bad("frame_idx is missing"));
    }
    if v < 0.0 || v.fract() != 0.0 || v > 9_007_199_254_740_992.0 {
        return Err(bad("frame_idx must be a whole number >= 0"));
    }
    // Checked above: whole, non-negative and exactly representable.
    Ok(v as u64)
}

#[cfg(test)]
mod tests {
    use super::super::{parse, Content, Layout, ParseOptions, Parsed};

    fn tracks(p: &Parsed) -> &crate::track::Tracks {
        match &p.content {
            Content::Tracks(t) => t,
            Content::Signals(_) => panic!("signals"),
        }
    }

    const TWO: &str = "track,frame_idx,instance.score,A.x,A.y,A.score,B.x,B.y,B.score\n\
        t1,3,0.9,1,2,0.5,3,4,\n\
        t2,3,0.9,10,20,0.5,30,40,0.6\n\
        t1,5,0.9,5,6,0.7,,,\n";

    #[test]
    fn reads_tracks_and_fills_gaps() {
        let p = parse(TWO, &ParseOptions::default()).unwrap();
        assert_eq!(p.layout, Layout::Sleap);
        assert_eq!(p.individuals, vec!["t1", "t2"]);
        assert_eq!(p.individual.as_deref(), Some("t1"));
        let t = tracks(&p);
        assert_eq!(t.frame_index, vec![3.0, 4.0, 5.0]);
        let a = t.point("A").unwrap();
        assert_eq!(a.x_px[0], 1.0);
        assert!(a.x_px[1].is_nan());
        assert_eq!(a.x_px[2], 5.0);
        let b = t.point("B").unwrap();
        let lik = b.likelihood.as_ref().unwrap();
        assert_eq!(lik[0], 1.0, "empty score on a present point counts as 1");
        assert!(lik[2].is_nan());
        assert!(p.warnings.iter().any(|w| w.contains("no row for 1")));
    }

    #[test]
    fn chooses_a_track() {
        let p = parse(
            TWO,
            &ParseOptions {
                individual: Some("t2".into()),
            },
        )
        .unwrap();
        assert_eq!(tracks(&p).frame_index, vec![3.0]);
        assert_eq!(tracks(&p).point("B").unwrap().likelihood, Some(vec![0.6]));
        let e = parse(
            TWO,
            &ParseOptions {
                individual: Some("t3".into()),
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("\"t1\", \"t2\""), "{e}");
    }

    #[test]
    fn unnamed_track() {
        let text = "track,frame_idx,instance.score,A.x,A.y,A.score\n,0,nan,1,2,\n";
        let p = parse(text, &ParseOptions::default()).unwrap();
        assert_eq!(p.individuals, vec![""]);
        let e = parse(
            text,
            &ParseOptions {
                individual: Some("x".into()),
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("(unnamed)"), "{e}");
        let by_label = ParseOptions {
            individual: Some("(unnamed)".into()),
        };
        assert!(parse(text, &by_label).is_ok());
    }

    #[test]
    fn semicolons_and_decimal_commas() {
        let text = "track;frame_idx;A.x;A.y\nt;0;1,5;2,5\n";
        let p = parse(text, &ParseOptions::default()).unwrap();
        assert_eq!(tracks(&p).point("A").unwrap().x_px, vec![1.5]);
    }

    #[test]
    fn bad_frames_are_errors() {
        let e = |t: &str| parse(t, &ParseOptions::default()).unwrap_err().to_string();
        assert!(e("track,frame_idx,A.x,A.y\nt,1.5,1,2\n").starts_with("line 2, column 2"));
        assert!(e("track,frame_idx,A.x,A.y\nt,,1,2\n").contains("missing"));
        assert!(e("track,frame_idx,A.x,A.y\nt,0,1,2\nt,5000000,1,2\n").contains("frames allowed"));
        assert!(e("track,frame_idx,A.x\nt,0,1\n").contains("no .y column"));
        assert!(e("track,frame_idx,A.x,A.y\nt,0,1,q\n")
            .starts_with("line 2, column 4: not a number: \"q\" (column \"A.y\")"));
    }
}
