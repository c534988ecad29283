//! A link opened and shown as the page shows it, then every export of it: the bytes as link
//! text and as raw payloads of both formats behind a valid deflate stream (as in
//! `link_decoder`); a link that opens must draw its charts (SVG), give finite series errors,
//! read-outs and poses, and export to JSON, a link and BVH that read back. Nothing may panic,
//! hang or allocate without bound (issue 15: a 6.5 KB link froze the page).

use gaitwave::export::{bvh, json};
use gaitwave::link::{self};
use gaitwave::plot::charts::Chart;
use gaitwave_web::Session;
use plotters::prelude::*;

use crate::packed::packed;

fn show(text: &str, k: usize) {
    let mut session = Session::new();
    let Ok(model) = session.open_link(text) else {
        return;
    };
    let model = model.clone();
    let signals = model.signals.len();
    let k = 1 + k % model.components.max(1);
    for signal in [0, signals.saturating_sub(1)] {
        for chart in ["amplitude", "phase", "series"] {
            let chart = Chart::from_name(chart).expect("a chart of a model alone");
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (300, 200)).into_drawing_area();
                // The SVG export's context (`DrawContext::new()`, the default).
                let cx = Default::default();
                if let Ok(info) = session.draw(&root, &cx, chart, signal, Some(k)) {
                    let _ = info;
                }
            }
            if let Ok(r) = session.readout(chart, signal, 1.5, Some(k)) {
                assert!(!r.contains("NaN"), "{r}");
            }
        }
        if let Ok(e) = session.series_error(signal, k) {
            assert!(e.rms.is_finite() && e.max.is_finite(), "{e:?}");
        }
    }
    if let Ok(walker) = session.walker() {
        let pose = walker.pose(0.37);
        for leg in &pose.legs {
            assert!(leg.points.iter().flatten().all(|v| v.is_finite()));
        }
        let rig = walker.walk().rig.clone();
        let options = bvh::BvhOptions {
            frames: Some(4),
            ..Default::default()
        };
        if let Ok(text) = bvh::to_bvh(&model, &rig, &options) {
            assert!(!text.contains("NaN") && !text.contains("inf"));
        }
    }
    let again = json::from_json(&json::to_json(&model)).expect("an opened model's JSON reads back");
    assert_eq!(again.signals.len(), signals);
    let shared = session.share_link().expect("an opened model shares");
    assert!(link::decode_walk(&shared).is_ok());
}

/// Checks `data`; every byte string is an input of this target, so it returns `true`.
pub fn run(data: &[u8]) -> bool {
    check(data);
    true
}

/// The target's body: the bytes as link text, then as a payload of either format.
///
/// # Panics
///
/// When an opened link shows a number that is not finite, or its exports do not read back.
pub fn check(data: &[u8]) {
    let k = data.first().copied().unwrap_or(0) as usize;
    show(&String::from_utf8_lossy(data), k);
    if let Some((&which, payload)) = data.split_first() {
        show(&packed(which & 1 == 1, payload), k);
    }
}
