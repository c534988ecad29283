//! A CSV of ready-made signals: optional `#` comment lines, a header, optional `frame` and
//! `time` / `time_s` columns, and one signal per other column.
//!
//! A column is a translation ([`ColumnKind::Translation`]) when its name (any case) ends in
//! `_x`, `_y`, `_px`, `_mm`, `_cm` or `_m`, or contains `trans` (so `translation` too);
//! otherwise it is an angle in degrees, or in radians when the name ends in `_rad`, which is
//! converted to degrees. Both [`ColumnKind::AngleDeg`].

use super::columns::{check_row_widths, column, frames_and_times, named_columns};
use super::number::Numbers;
use super::tokenize::Table;
use super::{Content, Layout, Parsed};
use crate::error::{Error, Result};
use crate::track::{ColumnKind, SignalColumn, SignalTable};

/// What a signal column's name says it is, and whether it is in radians.
fn kind_of(name: &str) -> (ColumnKind, bool) {
    let n = name.to_ascii_lowercase();
    if n.ends_with("_rad") {
        return (ColumnKind::AngleDeg, true);
    }
    let translation = ["_x", "_y", "_px", "_mm", "_cm", "_m"]
        .iter()
        .any(|s| n.ends_with(s))
        || n.contains("trans");
    if translation {
        (ColumnKind::Translation, false)
    } else {
        (ColumnKind::AngleDeg, false)
    }
}

/// Reads a signals CSV.
pub(crate) fn read(table: &Table) -> Result<Parsed> {
    let mut warnings = Vec::new();
    let header = table.header();
    let data = table.rows.as_slice();
    let numbers = Numbers::of(table);
    let numeric = |c: &str| !c.is_empty() && numbers.value(c).is_ok_and(f64::is_finite);
    if header.fields.iter().all(numeric) {
        return Err(Error::parse(
            header.line,
            None,
            "the first line holds numbers, not column names: the file needs a header line",
        ));
    }
    check_row_widths(data, header.fields.len(), &mut warnings)?;
    let (frame_index, time_s) = frames_and_times(header, data, numbers)?;

    let mut columns = Vec::new();
    for j in named_columns(header, data, &mut warnings)? {
        let name = header.get(j);
        let (kind, radians) = kind_of(name);
        let mut values = column(data, j, name, numbers)?;
        if radians {
            values.iter_mut().for_each(|v| *v = v.to_degrees());
        }
        columns.push(SignalColumn {
            name: name.to_owned(),
            values,
            kind,
        });
    }
    if columns.is_empty() {
        return Err(Error::layout(
            "the file has no signal column (only frame / time columns)",
        ));
    }
    Ok(Parsed {
        layout: Layout::Signals,
        content: Content::Signals(SignalTable {
            frame_index,
            time_s,
            columns,
        }),
        individuals: Vec::new(),
        individual: None,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::super::positions::tests::{err, ok};
    use super::super::{Content, Layout, Parsed};
    use crate::track::{ColumnKind, SignalTable};

    fn table(p: &Parsed) -> &SignalTable {
        match &p.content {
            Content::Signals(s) => s,
            Content::Tracks(_) => panic!("tracks"),
        }
    }

    #[test]
    fn reads_angles_radians_and_translations() {
        let p = ok(
            "# exported by hand\n# fps 30\nframe,time,knee,hip_rad,pelvis_x,trunk_translation\n\
                    0,0.0,10,3.141592653589793,5,1\n1,0.1,,0,6,2\n",
        );
        assert_eq!(p.layout, Layout::Signals);
        let s = table(&p);
        assert_eq!(s.frame_index, vec![0.0, 1.0]);
        assert_eq!(s.time_s, Some(vec![0.0, 0.1]));
        let names: Vec<&str> = s.columns.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(
            names,
            vec!["knee", "hip_rad", "pelvis_x", "trunk_translation"]
        );
        assert_eq!(s.columns[0].kind, ColumnKind::AngleDeg);
        assert!(s.columns[0].values[1].is_nan());
        assert!((s.columns[1].values[0] - 180.0).abs() < 1e-12);
        assert_eq!(s.columns[1].kind, ColumnKind::AngleDeg);
        assert_eq!(s.columns[2].kind, ColumnKind::Translation);
        assert_eq!(s.columns[3].kind, ColumnKind::Translation);
    }

    #[test]
    fn units_decide_translations() {
        let p = ok("a_mm,b_cm,c_m,d_px,e_deg,f_Y\n1,2,3,4,5,6\n");
        let kinds: Vec<ColumnKind> = table(&p).columns.iter().map(|c| c.kind).collect();
        use ColumnKind::{AngleDeg as A, Translation as T};
        assert_eq!(kinds, vec![T, T, T, T, A, T]);
    }

    #[test]
    fn comment_forces_signals() {
        let p = ok("# translations\npelvis_x,pelvis_y\n1,2\n");
        assert_eq!(p.layout, Layout::Signals);
        let p = ok("pelvis_x,pelvis_y\n1,2\n");
        assert_eq!(p.layout, Layout::Positions);
        let p = ok("knee_x,knee_y,hip_deg\n1,2,3\n");
        assert_eq!(p.layout, Layout::Signals);
    }

    #[test]
    fn tab_and_semicolon_with_decimal_comma() {
        let p = ok("frame\tknee\n0\t12,5\n1\t13\n");
        assert_eq!(table(&p).columns[0].values, vec![12.5, 13.0]);
        let p = ok("time_s;knee\r\n0,04;12,5\r\n");
        assert_eq!(table(&p).time_s, Some(vec![0.04]));
        assert_eq!(table(&p).columns[0].values, vec![12.5]);
    }

    #[test]
    fn errors_have_positions() {
        assert_eq!(
            err("# c\nframe,knee\n0,1\n1,abc\n"),
            "line 4, column 2: not a number: \"abc\" (column \"knee\")"
        );
        assert_eq!(
            err("knee;hip\n1;inf\n"),
            "line 2, column 2: not a finite number: \"inf\" (column \"hip\")"
        );
        assert!(err("knee,knee\n1,2\n").contains("\"knee\" appears twice"));
        assert!(err("frame,time\n1,2\n").contains("no signal column"));
        assert!(err("# c\nknee\n").contains("no data rows"));
        assert!(err("1,2\n3,4\n").starts_with("line 1: the first line holds numbers"));
    }

    #[test]
    fn short_rows_warn() {
        let p = ok("frame,knee,hip\n0,1,2\n1,3\n");
        assert!(
            p.warnings.iter().any(|w| w.starts_with("line 3:")),
            "{:?}",
            p.warnings
        );
        assert!(table(&p).columns[1].values[1].is_nan());
    }
}
