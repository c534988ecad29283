//! An analysis as one CSV table: every signal's raw, conditioned, reconstructed and
//! synthesized values on the clip's frames.
//!
//! # Layout
//!
//! Leading `#` lines describe the file. Then one header row and one row per kept frame of the
//! clip. The first column is `time_s`, `f / fps` seconds for frame `f` (counted from the first
//! kept frame, the time base of synthesis). Then four columns per signal, named
//! `<signal>.<stage>_<unit>` (`front-left.LeftKnee.angle.raw_deg`, `...x.raw_px`):
//!
//! | stage | value at frame `f` (stride `L`, the signal's start frame `s`, bias `b`) |
//! | --- | --- |
//! | `raw` | the signal as measured, gaps filled |
//! | `conditioned` | the conditioned stride (bias removed, seam corrected if asked) repeated every `L` frames from `s`: `stride[(f - s) mod L]`, the periodic extension laid over the clip |
//! | `reconstructed` | the K-term series `y((f - s) / fps)`, bias not added: the model against `conditioned` |
//! | `synthesized` | `b + y((f - s) / fps)`: the model's walk against `raw`, as `synthesize` gives it |
//!
//! With a mean-stride model (`strideModel` "mean") each signal has two more columns after its
//! four, `<signal>.stride_mean_<unit>` and `<signal>.stride_sd_<unit>`: the mean stride the
//! model was made from and its SD across the clip's whole cycles, laid over the clip as
//! `conditioned` is (`mean[(f - s) mod L]`); a `#` line says how many whole cycles the SD
//! rests on and how many partial ones the mean averages besides.
//!
//! A neck-and-head chain's signals (`head.<point>.angle`) are columns like the legs'; the head
//! has no twin and no stance column. A leg that was not tracked but gets a half-stride twin of its opposite leg adds one
//! `<twin signal>.synthesized_<unit>` column per signal. Last, each leg whose foot gave gait
//! events (docs/gait-events.md) has a `<leg>.stance` column: 1 while the foot is on the
//! ground (from a foot strike to the foot off), 0 while it swings (from the foot off to the
//! next strike), empty where no event says which (before the first event, across a long gap,
//! after the last). The upsampled signal is not a column:
//! at the frames it equals `conditioned` (the spline passes through the samples).

use crate::analysis::Analysis;
use crate::synthesis::voices;

/// The analysis as CSV text (see the module docs for the layout).
pub fn to_csv(analysis: &Analysis) -> String {
    let model = &analysis.model;
    let fps = model.fps;
    let frames = analysis.kinematics.frames();
    let period_s = model.period_s();
    let mut out = String::new();
    let settings = &analysis.settings;
    for line in [
        format!(
            "# Gaitwave CSV export: {frames} frames at {fps} fps; stride {} frames; {} repeats; \
             {} components{}{}",
            model.stride_frames,
            model.repeats,
            model.components,
            if settings.close_seam { "; seam closed" } else { "" },
            if model.thesis_exact { "; thesis-exact amplitudes" } else { "" },
        ),
        "# time_s: f / fps seconds for kept frame f (0 = the first kept frame)".into(),
        "# <signal>.raw_<unit>: the signal as measured, gaps filled".into(),
        "# <signal>.conditioned_<unit>: the conditioned stride (bias removed) repeated every stride from the signal's start frame s: stride[(f - s) mod L]".into(),
        "# <signal>.reconstructed_<unit>: the K-term Fourier series y((f - s) / fps), bias not added".into(),
        "# <signal>.synthesized_<unit>: bias + y((f - s) / fps), the synthesized walk".into(),
        "# <leg>.stance: 1 with the foot on the ground, 0 in swing, empty where the gait events do not say".into(),
        "# units: _deg degrees, _px pixels of the video (y up, forward +x), _s seconds".into(),
    ] {
        out.push_str(&line);
        out.push('\n');
    }
    // A mean stride's spread: what its columns rest on, said once (every signal's counts are
    // the clip's strides, the same for all).
    if let Some(ms) = analysis
        .signals
        .iter()
        .find_map(|sa| sa.mean_stride.as_ref())
    {
        out.push_str(&format!(
            "# <signal>.stride_mean_<unit>, <signal>.stride_sd_<unit>: the mean stride the model was made from and its SD across the {} whole cycles (the mean also averages {} partial cycles at the clip's ends, left out of the SD), laid over the clip as conditioned is: mean[(f - s) mod L]\n",
            ms.cycles, ms.partial_cycles
        ));
    }

    let mut header = vec!["time_s".to_string()];
    let mut columns: Vec<Vec<f64>> = Vec::new();
    for (sa, sm) in analysis.signals.iter().zip(&model.signals) {
        let unit = unit_suffix(&sm.id.unit);
        let l = sa.conditioned.stride.len().max(1);
        let s = sm.start_frame as i64;
        let local = |f: usize| (f as i64 - s) as f64 / fps;
        header.extend(
            ["raw", "conditioned", "reconstructed", "synthesized"]
                .iter()
                .map(|stage| format!("{}.{stage}_{unit}", sm.id.name)),
        );
        columns.push(sa.signal.values.clone());
        columns.push(
            (0..frames)
                .map(|f| {
                    let i = (f as i64 - s).rem_euclid(l as i64) as usize;
                    sa.conditioned.stride.get(i).copied().unwrap_or(f64::NAN)
                })
                .collect(),
        );
        columns.push((0..frames).map(|f| sm.series(period_s, local(f))).collect());
        columns.push(
            (0..frames)
                .map(|f| model.value(sm, f as f64 / fps, 0.0))
                .collect(),
        );
        if let Some(ms) = &sa.mean_stride {
            header.extend(
                ["stride_mean", "stride_sd"]
                    .iter()
                    .map(|stage| format!("{}.{stage}_{unit}", sm.id.name)),
            );
            for v in [&ms.mean, &ms.sd] {
                let n = v.len().max(1) as i64;
                columns.push(
                    (0..frames)
                        .map(|f| {
                            let i = (f as i64 - s).rem_euclid(n) as usize;
                            v.get(i).copied().unwrap_or(f64::NAN)
                        })
                        .collect(),
                );
            }
        }
    }
    for v in voices(model).into_iter().filter(|v| v.delay_s != 0.0) {
        header.push(format!(
            "{}.synthesized_{}",
            v.name,
            unit_suffix(&v.source.id.unit)
        ));
        columns.push(
            (0..frames)
                .map(|f| model.value(v.source, f as f64 / fps, v.delay_s))
                .collect(),
        );
    }
    for (leg, column) in stance_columns(analysis) {
        header.push(format!("{}.stance", leg.name()));
        columns.push(column);
    }

    let cells: Vec<String> = header.iter().map(|h| text_cell(h)).collect();
    out.push_str(&cells.join(","));
    out.push('\n');
    let mut w = ::csv::WriterBuilder::new()
        .terminator(::csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    // Writing to a Vec cannot fail.
    let mut row = Vec::with_capacity(header.len());
    for f in 0..frames {
        row.clear();
        row.push(number(f as f64 / fps));
        row.extend(
            columns
                .iter()
                .map(|c| c.get(f).map_or(String::new(), |&v| number(v))),
        );
        let _ = w.write_record(&row);
    }
    let body = w.into_inner().unwrap_or_default();
    out.push_str(&String::from_utf8_lossy(&body));
    out
}

/// Per leg with at least one stance, its stance flag per kept frame: 1 in stance, 0 in a
/// swing between two events, `NaN` (an empty cell) where no event says.
fn stance_columns(analysis: &Analysis) -> Vec<(crate::chains::Leg, Vec<f64>)> {
    let first = analysis.kinematics.first_row;
    let frames = analysis.kinematics.frames();
    analysis
        .gait
        .legs
        .iter()
        .filter(|e| !e.stances.is_empty())
        .map(|e| {
            let mut column = vec![f64::NAN; frames];
            let mut mark = |from: usize, to: usize, v: f64| {
                for f in from.max(first)..to.min(first + frames) {
                    column[f - first] = v;
                }
            };
            for s in &e.stances {
                mark(s.start_frame, s.end_frame, 1.0);
                if let Some(next) = s.next_strike_frame {
                    mark(s.end_frame, next, 0.0);
                }
            }
            (e.leg, column)
        })
        .collect()
}

/// A unit as a header suffix: letters, digits and `_` only (`deg`, `px`, `mm`, ...).
fn unit_suffix(unit: &str) -> String {
    let s: String = unit
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if s.is_empty() {
        "units".into()
    } else {
        s
    }
}

/// A text cell (a name from the file, in the header) as one CSV field, neutralised as OWASP
/// recommends against formula injection: a cell a spreadsheet would read as a formula (one
/// starting with `=`, `+`, `-`, `@`, a tab or a carriage return) gets a leading `'` and is
/// quoted; any cell holding a comma, quote or line break is quoted, its quotes doubled.
/// Numbers never pass through here, so they stay numbers (docs/exports.md).
fn text_cell(text: &str) -> String {
    let formula = text.starts_with(['=', '+', '-', '@', '\t', '\r']);
    let special = text.contains([',', '"', '\n', '\r']);
    if !formula && !special {
        return text.to_string();
    }
    let quote = if formula { "'" } else { "" };
    format!("\"{quote}{}\"", text.replace('"', "\"\""))
}

/// A number as the shortest text that reads back to the same f64; empty for a non-finite one.
fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}
