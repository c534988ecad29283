//! The session natively: a file's charts, a model alone, links, errors that leave the
//! session as it was.

use plotters::prelude::*;

use super::*;
use gaitwave::rig::defaults::default_rig;
use gaitwave::settings::Options;
use gaitwave::testing::four_leg_model;

const JONES: &str = gaitwave_fixtures::JONES;

/// The settings the page runs with: 15 fps, lean (grids made per chart).
fn page_settings() -> Settings {
    let o = Options {
        fps: Some(15.0),
        ..Default::default()
    };
    Settings {
        keep_grids: false,
        ..Settings::from_options(&o).unwrap()
    }
}

/// A chart as the page's 600 x 300 SVG export.
fn svg(session: &mut Session, chart: Chart, signal: usize, k: Option<usize>) -> Result<String> {
    session.svg::<SVGBackend>(chart, signal, k, 600, 300, SvgText::Font)
}

fn message<T: std::fmt::Debug>(r: Result<T>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn an_empty_session_says_nothing_is_loaded() {
    let mut s = Session::new();
    assert_eq!(
        message(svg(&mut s, Chart::Amplitude, 0, None)),
        "no file is loaded yet"
    );
    assert_eq!(message(s.update(&page_settings())), "no file is loaded yet");
    assert_eq!(message(s.walker()), "no file is loaded yet");
    assert_eq!(message(s.series_error(0, 5)), "no file is loaded yet");
    assert!(message(s.share_link()).starts_with("nothing to share yet"));
    assert!(s.model().is_none() && !s.model_only() && !s.is_default_rig());
}

#[test]
fn a_file_draws_every_chart_and_its_series_matches_the_pipeline() {
    let mut s = Session::new();
    let settings = page_settings();
    let signals = s.load(JONES, &settings).unwrap().signals.len();
    assert!(signals > 1);
    for chart in Chart::ALL {
        let out = svg(&mut s, chart, 1, Some(40)).unwrap();
        assert!(out.contains("<svg"), "{}", chart.name());
        let text = s.readout(chart, 1, 3.0, Some(40)).unwrap();
        assert!(!text.is_empty(), "{}", chart.name());
    }
    let error = s.series_error(1, 40).unwrap();
    let mut pipeline = Pipeline::new();
    let mut a = pipeline.analyze(JONES, &settings).unwrap();
    pipeline.complete(&mut a, 1).unwrap();
    assert_eq!(pipeline.plot_series(&a, 1, 40).unwrap().1, error);
    assert!(error.rms > 0.0);
    // Errors name what is wrong and keep the analysis.
    let e = message(svg(&mut s, Chart::Raw, signals, None));
    assert!(e.contains(&format!("no signal {signals}")), "{e}");
    assert_eq!(
        message(s.readout(Chart::Raw, 0, f64::NAN, None)),
        "readout: x must be finite"
    );
    assert!(s.analysis().is_some());
    let walker = s.walker().unwrap();
    assert!(walker.clip_s() > 0.0 && walker.can_use_twins());
    // Another K: the series is computed again, at that K.
    assert!(s.series_error(1, 10).unwrap().rms > error.rms);
    // The same file with a stride set by hand: conditioning onwards only.
    let o = Options {
        fps: Some(15.0),
        stride_frames: Some(20.0),
        ..Default::default()
    };
    let again = s.update(&Settings::from_options(&o).unwrap()).unwrap();
    assert_eq!(again.stride_frames, 20);
}

#[test]
fn a_shared_file_opens_as_a_model_alone_with_its_rig() {
    let mut s = Session::new();
    s.load(JONES, &page_settings()).unwrap();
    let link = s.share_link().unwrap();
    let k = s.model().unwrap().components;
    let mut other = Session::new();
    other.open_link(&link).unwrap();
    assert!(other.model_only() && !other.is_default_rig());
    assert_eq!(other.model().unwrap().components, k);
    assert_eq!(
        message(svg(&mut other, Chart::Extension, 0, None)),
        "a model alone (from a link or a model JSON) has no raw signal: stages 1 to 3 need the file"
    );
    for chart in [Chart::Amplitude, Chart::Phase, Chart::Series] {
        svg(&mut other, chart, 0, Some(30)).unwrap();
    }
    assert_eq!(
        message(other.update(&page_settings())),
        "no file is loaded yet"
    );
    // Its link carries the rig again; a damaged link leaves the model shown.
    let (_, rig) = gaitwave::link::decode_walk(&other.share_link().unwrap()).unwrap();
    assert!(rig.is_some());
    assert!(other.open_link("#m=AAAA").is_err());
    assert!(other.model_only());
}

#[test]
fn a_model_alone_walks_on_a_default_rig_and_shares_without_it() {
    let mut s = Session::new();
    s.show_model(four_leg_model(), None).unwrap();
    assert!(s.model_only() && s.is_default_rig());
    let (_, rig) = gaitwave::link::decode_walk(&s.share_link().unwrap()).unwrap();
    assert!(rig.is_none(), "default proportions are not shared");
    let walker = s.walker().unwrap();
    assert_eq!(walker.clip_s(), 0.0);
    assert_eq!(walker.rig(), &default_rig(&four_leg_model()).unwrap());
    // The series of a model alone: the full K reproduces it, a smaller one does not.
    assert!(s.series_error(0, 20).unwrap().max < 1e-12);
    assert!(s.series_error(0, 9).unwrap().max > 2.9);
    let text = s.readout(Chart::Amplitude, 0, 5.0, None).unwrap();
    assert!(
        text.starts_with("bin 5 (stride harmonic 1): amplitude 12 deg"),
        "{text}"
    );
}

#[test]
fn a_bad_model_or_rig_leaves_what_was_shown() {
    let mut s = Session::new();
    s.show_model(four_leg_model(), None).unwrap();
    let mut rig = default_rig(&four_leg_model()).unwrap();
    rig.legs[0].segment_px[0] = f64::INFINITY;
    assert!(message(s.show_model(four_leg_model(), Some(rig))).contains("rig.legs"));
    let mut bad = four_leg_model();
    bad.fps = -1.0;
    assert!(message(s.show_model(bad, None)).contains("fps"));
    assert!(s.is_default_rig());
    assert!(check_svg_size(16, 8192).is_ok());
    assert_eq!(
        message(check_svg_size(8, 300)),
        "svg: width and height must be 16 to 8192 pixels, got 8 x 300"
    );
}

/// The worker's one call reads the file once and gives what `describe` then `load` give; a
/// tracks file no preset fits gives its description and no analysis, and what was shown stays.
#[test]
fn load_described_is_describe_then_load() {
    let settings = page_settings();
    let mut once = Session::new();
    let (description, analysis) = once.load_described(JONES, &settings).unwrap();
    assert_eq!(description, crate::summary::describe(JONES, None).unwrap());
    let mut twice = Session::new();
    assert_eq!(analysis, Some(twice.load(JONES, &settings).unwrap()));
    assert_eq!(once.analysis(), twice.analysis());
    // Points named so that no preset fits: described, not analysed, the horse still shown.
    let renamed: String = JONES
        .lines()
        .map(|l| {
            if l.starts_with("bodyparts") {
                l.split(',')
                    .enumerate()
                    .map(|(i, c)| {
                        if i == 0 {
                            c.to_string()
                        } else {
                            format!("p{c}")
                        }
                    })
                    .collect::<Vec<_>>()
                    .join(",")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let (description, analysis) = once.load_described(&renamed, &settings).unwrap();
    assert!(description.chains.is_empty(), "{description:?}");
    assert_eq!(
        description,
        crate::summary::describe(&renamed, None).unwrap()
    );
    assert!(analysis.is_none());
    assert_eq!(once.analysis(), twice.analysis());
    // A file that does not read: the same error as `load`, and the horse stays.
    let bad = "not,a\nfile";
    assert_eq!(
        message(once.load_described(bad, &settings)),
        message(twice.load(bad, &settings))
    );
    assert_eq!(once.analysis(), twice.analysis());
}

/// A value's wire text with its numbers' bits, so that two states compare exactly.
fn wired<T: serde::Serialize + ?Sized>(value: &T) -> String {
    let w = crate::wire::to_wire(value).unwrap();
    let bits: Vec<u64> = w.numbers.iter().map(|v| v.to_bits()).collect();
    format!("{} {bits:?}", w.json)
}

/// What a failed call must leave as it was: the analysis's result as `summary()` gives it, the
/// model, the view's flags, the link, a series' error and a pose of the walk.
fn shown(s: &mut Session) -> String {
    let summary = s.analysis().map(|a| wired(&crate::summary::summary(a)));
    let model = s.model().map(gaitwave::export::json::to_json);
    let flags = (s.model_only(), s.is_default_rig());
    let link = s.share_link().map_err(|e| e.to_string());
    let series = s.series_error(0, 1).map(|e| wired(&e));
    let pose = s.walker().map(|w| wired(&w.pose(0.25)));
    format!(
        "{summary:?}\n{model:?}\n{flags:?}\n{link:?}\n{:?}\n{:?}",
        series.map_err(|e| e.to_string()),
        pose.map_err(|e| e.to_string())
    )
}

/// A call on a session, its outcome as a message.
type Call = Box<dyn Fn(&mut Session) -> std::result::Result<(), String>>;

/// `f`'s result with its value dropped, its error as text.
fn outcome<T>(r: Result<T>) -> std::result::Result<(), String> {
    r.map(drop).map_err(|e| e.to_string())
}

/// Every failure class the boundary fuzzer (tests/node/boundary.test.mjs) found that reaches
/// the session once the shell has read the arguments (the shell refuses the others before it
/// borrows the session: wrong types, throwing getters, out-of-range numbers): each call fails
/// with a message and leaves a session showing a file, one showing a model alone and an empty
/// one exactly as they were (the same summary, model, flags, link, series and pose).
#[test]
fn a_session_survives_every_failure_class_unchanged() {
    let settings = page_settings();
    let mut file = Session::new();
    file.load(JONES, &settings).unwrap();
    let mut alone = Session::new();
    alone
        .open_link(&gaitwave::link::encode(&four_leg_model()).unwrap())
        .unwrap();
    let edit = |gain: f64, shift_rad: f64| gaitwave::harmonics::HarmonicEdit {
        signal: "front-left.LeftKnee.angle".into(),
        harmonic: 1,
        off: false,
        gain,
        shift_rad,
    };
    let mut huge = four_leg_model();
    huge.signals[0].amplitude[1] = 1e300;
    let mut nan = four_leg_model();
    nan.signals[1].phase[1] = f64::NAN;
    let mut rig = default_rig(&four_leg_model()).unwrap();
    rig.legs[0].segment_px = vec![1e-9; rig.legs[0].segment_px.len()];
    let svg = |chart, signal, k, width| {
        move |s: &mut Session| {
            outcome(s.svg::<SVGBackend>(chart, signal, k, width, 300, SvgText::FixedAdvance))
        }
    };
    let calls: Vec<(&str, Call)> = vec![
        (
            "a text that does not read",
            Box::new(|s| outcome(s.load("not,a\nfile", &page_settings()))),
        ),
        (
            "an empty text",
            Box::new(|s| outcome(s.load("", &page_settings()))),
        ),
        (
            "lone surrogates (as U+FFFD)",
            Box::new(|s| outcome(s.load("\u{FFFD}\u{FFFE}", &page_settings()))),
        ),
        (
            "a stride longer than the clip",
            Box::new(|s| {
                let o = Options {
                    fps: Some(15.0),
                    stride_frames: Some(100_000.0),
                    ..Default::default()
                };
                outcome(s.update(&Settings::from_options(&o).unwrap()))
            }),
        ),
        (
            "a described text that does not read",
            Box::new(|s| outcome(s.load_described("x", &page_settings()))),
        ),
        (
            "an amplitude of 1e300",
            Box::new(move |s| outcome(s.show_model(huge.clone(), None))),
        ),
        (
            "a NaN phase",
            Box::new(move |s| outcome(s.show_model(nan.clone(), None))),
        ),
        (
            "a rig of vanishing legs",
            Box::new(move |s| outcome(s.show_model(four_leg_model(), Some(rig.clone())))),
        ),
        (
            "a damaged link",
            Box::new(|s| outcome(s.open_link("#m=AAAA"))),
        ),
        (
            "a 2 MB link",
            Box::new(|s| outcome(s.open_link(&"A".repeat(1 << 21)))),
        ),
        (
            "signal 4294967295",
            Box::new(svg(Chart::Series, 4_294_967_295, Some(5), 600)),
        ),
        (
            "an SVG 100000 px wide",
            Box::new(svg(Chart::Amplitude, 0, None, 100_000)),
        ),
        ("K 0", Box::new(|s| outcome(s.series_error(0, 0)))),
        (
            "K 4294967295",
            Box::new(|s| outcome(s.series_error(0, 4_294_967_295))),
        ),
        (
            "a read-out of no signal",
            Box::new(|s| outcome(s.readout(Chart::Raw, 99_999, 3.0, None))),
        ),
        (
            "a read-out at NaN",
            Box::new(|s| outcome(s.readout(Chart::Amplitude, 0, f64::NAN, None))),
        ),
        (
            "4097 studio samples",
            Box::new(|s| outcome(s.studio(0, &[], 4097))),
        ),
        (
            "a gain of 1e308",
            Box::new(move |s| outcome(s.studio_model(&[edit(1e308, 0.0)], 10))),
        ),
        (
            "a shift of 1e300 rad",
            Box::new(move |s| outcome(s.walk_model(&[edit(1.0, 1e300)]))),
        ),
        (
            "a text kind pdf",
            Box::new(|s| outcome(s.studio_text("pdf", &[], 10))),
        ),
        (
            "phasors at NaN s",
            Box::new(|s| outcome(s.studio_phasors(0, f64::NAN, 3, &[]))),
        ),
    ];
    for (kind, session) in [
        ("file", &mut file),
        ("model", &mut alone),
        ("empty", &mut Session::new()),
    ] {
        // Drawing a series completes its signal's grids (the analysis then says a little more
        // precisely what it is): once first, so that `shown` reads a settled state.
        shown(session);
        for (what, call) in &calls {
            let before = shown(session);
            let Err(message) = call(session) else {
                panic!("{kind}: {what}: succeeded");
            };
            assert!(!message.is_empty(), "{kind}: {what}: an empty message");
            let after = shown(session);
            let changed = (before.lines().zip(after.lines())).position(|(b, a)| b != a);
            assert!(
                changed.is_none() && before == after,
                "{kind}: {what} ({message}) changed the session, in line {changed:?} of \
                 (summary, model (its lines), flags, link, series, pose)"
            );
        }
    }
}
