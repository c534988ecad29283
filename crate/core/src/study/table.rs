//! The study's clips as CSV: one row per clip, units in the column names (`_s`, `_deg`,
//! `_fraction`; `fps` is frames per second, a duty factor a fraction of the cycle), written by
//! the csv crate (quotes where a name or a warning needs them). An empty cell is a figure the
//! clip does not have.

use super::clip::{ClipRow, PerLeg};
use crate::chains::Leg;

/// The legs in the table's order, with their column suffixes.
const LEGS: [(Leg, &str); 4] = [
    (Leg::FrontLeft, "front_left"),
    (Leg::FrontRight, "front_right"),
    (Leg::RearLeft, "rear_left"),
    (Leg::RearRight, "rear_right"),
];

/// A measure of a row for the scalar tests: its column name and how to read it.
pub type Measure = (&'static str, fn(&ClipRow) -> Option<f64>);

/// The measures the scalar tests compare: the stride (the model's, whole frames, and the
/// events' mean cycle) and each leg's duty factor, named as the table's columns.
pub fn scalar_measures() -> Vec<Measure> {
    vec![
        ("stride_s", |r| r.stride_s),
        ("cycle_mean_s", |r| r.cycle_mean_s),
        ("duty_factor_front_left", |r| r.duty_factor.front_left),
        ("duty_factor_front_right", |r| r.duty_factor.front_right),
        ("duty_factor_rear_left", |r| r.duty_factor.rear_left),
        ("duty_factor_rear_right", |r| r.duty_factor.rear_right),
    ]
}

/// The table's header.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = [
        "name",
        "group",
        "error",
        "fps",
        "frames",
        "stride_frames",
        "stride_s",
        "cycle_mean_s",
        "reference_leg",
        "reference_cycles",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    h.extend(LEGS.iter().map(|(_, l)| format!("duty_factor_{l}")));
    h.extend(
        [
            "gait",
            "hind_duty_factor",
            "fore_lag_fraction",
            "limb_phase_reference",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    h.extend(LEGS.iter().map(|(_, l)| format!("limb_phase_{l}_fraction")));
    h.extend(
        [
            "harmonics_for_1deg",
            "rms_error_deg",
            "series_rms_error_deg",
            "warnings",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    h
}

fn cell<T: ToString>(v: Option<T>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

fn legs(values: &PerLeg<Option<f64>>) -> impl Iterator<Item = String> + '_ {
    LEGS.iter().map(|(leg, _)| cell(values.get(*leg).flatten()))
}

/// One row's cells, in [`header`]'s order.
pub fn cells(r: &ClipRow) -> Vec<String> {
    let mut c = vec![
        r.name.clone(),
        r.group.clone().unwrap_or_default(),
        r.error.clone().unwrap_or_default(),
        cell(r.fps),
        cell(r.frames),
        cell(r.stride_frames),
        cell(r.stride_s),
        cell(r.cycle_mean_s),
        cell(r.reference_leg.map(Leg::name)),
        if r.error.is_some() {
            String::new()
        } else {
            r.cycles.to_string()
        },
    ];
    c.extend(legs(&r.duty_factor));
    c.push(r.gait.clone().unwrap_or_default());
    c.push(cell(r.hind_duty_factor));
    c.push(cell(r.fore_lag_fraction));
    c.push(cell(r.limb_phase_reference.map(Leg::name)));
    c.extend(legs(&r.limb_phase));
    c.push(cell(r.harmonics_for_1deg));
    c.push(cell(r.rms_error_deg));
    c.push(cell(r.series_rms_error_deg));
    c.push(r.warnings.join("; "));
    c
}

/// The rows as CSV text with [`header`] first, numbers in Rust's shortest round-trip form.
pub fn csv(rows: &[ClipRow]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to a Vec cannot fail, and every row has the header's length.
    let _ = w.write_record(header());
    for r in rows {
        let _ = w.write_record(cells(r));
    }
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_have_the_header_s_length_and_quote_what_needs_it() {
        let ok = ClipRow {
            name: "a, b.csv".into(),
            group: Some("x".into()),
            stride_s: Some(1.25),
            duty_factor: PerLeg {
                rear_left: Some(0.7),
                ..Default::default()
            },
            warnings: vec!["one".into(), "two \"quoted\"".into()],
            ..Default::default()
        };
        let bad = ClipRow {
            name: "b.csv".into(),
            error: Some("parse error".into()),
            ..Default::default()
        };
        assert_eq!(cells(&ok).len(), header().len());
        let text = csv(&[ok, bad]);
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let h = r.headers().unwrap().clone();
        let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
        let col = |name: &str| h.iter().position(|x| x == name).unwrap();
        assert_eq!(&rows[0][col("name")], "a, b.csv");
        assert_eq!(&rows[0][col("stride_s")], "1.25");
        assert_eq!(&rows[0][col("duty_factor_rear_left")], "0.7");
        assert_eq!(&rows[0][col("duty_factor_front_left")], "");
        assert_eq!(&rows[0][col("warnings")], "one; two \"quoted\"");
        assert_eq!(&rows[1][col("error")], "parse error");
        assert_eq!(&rows[1][col("reference_cycles")], "");
        for (m, _) in scalar_measures() {
            assert!(h.iter().any(|x| x == m), "{m} is a column");
        }
    }
}
