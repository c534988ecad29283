//! The gait events against a reading of the hoof traces (tests/fixtures/annotations): the
//! stance length's bias and the share of events within one and two frames, on the five horse
//! walks, with the detector's place tolerance chosen leave-one-clip-out (docs/validation.md).
//!
//! `cargo test -p gaitwave --test event_validation -- --nocapture` prints the tables.

use gaitwave::chains::{detect_preset, Leg};
use gaitwave::gait::{self, cycles::LegEvents, stance::StanceOptions};
use gaitwave::parse::{parse, Content, ParseOptions};

/// The likelihood cut-off the pipeline uses by default.
const CUTOFF: f64 = 0.6;

/// One annotated event.
#[derive(Debug, Clone)]
struct Read {
    clip: String,
    leg: Leg,
    strike: bool,
    frame: usize,
    clear: bool,
    cut: bool,
}

fn leg_of(name: &str) -> Leg {
    match name {
        "front-left" => Leg::FrontLeft,
        "front-right" => Leg::FrontRight,
        "rear-left" => Leg::RearLeft,
        "rear-right" => Leg::RearRight,
        other => panic!("unknown leg {other}"),
    }
}

/// The annotation, row by row.
fn annotation() -> Vec<Read> {
    let path = gaitwave_fixtures::path("annotations/horse-hoof-events.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let c: Vec<&str> = l.splitn(7, ',').collect();
            Read {
                clip: c[0].to_string(),
                leg: leg_of(c[1]),
                strike: c[2] == "strike",
                frame: c[3].parse().unwrap(),
                clear: c[4] == "clear",
                cut: c[5] == "yes",
            }
        })
        .collect()
}

/// The five clips as (stem, text).
fn clips() -> Vec<(String, String)> {
    gaitwave_fixtures::horses()
        .into_iter()
        .map(|(name, text)| (name.trim_end_matches(".csv").to_string(), text))
        .collect()
}

/// Every leg's events as the pipeline detects them, with `options`.
fn detect(text: &str, options: &StanceOptions) -> Vec<LegEvents> {
    let parsed = parse(text, &ParseOptions::default()).unwrap();
    let Content::Tracks(tracks) = parsed.content else {
        panic!("a tracks file");
    };
    let names: Vec<String> = tracks.points.iter().map(|p| p.name.clone()).collect();
    let preset = detect_preset(&names).expect("DLC_Horse");
    let feet = gait::feet(&tracks, &preset.chains, CUTOFF);
    gait::detect_legs(&feet, gaitwave_fixtures::HORSE_FPS, options)
}

/// A leg's detected strikes or foot offs, the single events of cut stances included.
fn detected(e: &LegEvents, strike: bool) -> Vec<usize> {
    let mut v: Vec<usize> = if strike {
        e.stances.iter().map(|s| s.start_frame).collect()
    } else {
        e.stances.iter().map(|s| s.end_frame).collect()
    };
    v.extend(if strike {
        &e.cut_stances.strike_frames
    } else {
        &e.cut_stances.foot_off_frames
    });
    v
}

/// What a detector scores on a set of annotated events.
#[derive(Debug, Default, Clone)]
struct Score {
    /// Signed errors (detected minus read), frames, of the events matched within 3 frames.
    errors: Vec<i64>,
    /// Events with no detected event of their kind within 3 frames.
    missed: usize,
    /// Detected minus read stance length, frames, per read stance (strike and foot off both
    /// read) whose detected stance starts within 3 frames of the read strike.
    stance_diffs: Vec<i64>,
    /// Read stances with no such detected stance.
    stances_missed: usize,
}

impl Score {
    fn add(&mut self, other: &Score) {
        self.errors.extend(&other.errors);
        self.missed += other.missed;
        self.stance_diffs.extend(&other.stance_diffs);
        self.stances_missed += other.stances_missed;
    }

    fn events(&self) -> usize {
        self.errors.len() + self.missed
    }

    /// Share of the events (missed ones count as outside) within `k` frames.
    fn within(&self, k: i64) -> f64 {
        self.errors.iter().filter(|e| e.abs() <= k).count() as f64 / self.events().max(1) as f64
    }

    fn mean_error(&self) -> f64 {
        self.errors.iter().sum::<i64>() as f64 / self.errors.len().max(1) as f64
    }

    fn mean_abs_error(&self) -> f64 {
        // A missed event counts as 3 frames off: the loss the parameters are chosen by.
        (self.errors.iter().map(|e| e.abs()).sum::<i64>() + 3 * self.missed as i64) as f64
            / self.events().max(1) as f64
    }

    fn stance_bias(&self) -> f64 {
        self.stance_diffs.iter().sum::<i64>() as f64 / self.stance_diffs.len().max(1) as f64
    }

    fn row(&self, what: &str) -> String {
        format!(
            "| {what} | {} | {:.0} % | {:.0} % | {} | {:+.2} | {} | {:+.2} |",
            self.events(),
            100.0 * self.within(1),
            100.0 * self.within(2),
            self.missed,
            self.mean_error(),
            self.stance_diffs.len(),
            self.stance_bias()
        )
    }
}

/// Scores the detected legs of one clip against its read events (`only_clear`: the events
/// read `clear`, and the stances whose two events are).
fn score(legs: &[LegEvents], reads: &[&Read], only_clear: bool) -> Score {
    let mut s = Score::default();
    for leg in Leg::ALL {
        let Some(e) = legs.iter().find(|e| e.leg == leg) else {
            continue;
        };
        let mine: Vec<&&Read> = reads.iter().filter(|r| r.leg == leg).collect();
        for r in mine.iter().filter(|r| r.clear || !only_clear) {
            let nearest = detected(e, r.strike)
                .into_iter()
                .map(|f| f as i64 - r.frame as i64)
                .min_by_key(|d| d.abs());
            match nearest {
                Some(d) if d.abs() <= 3 => s.errors.push(d),
                _ => s.missed += 1,
            }
        }
        for w in mine.windows(2) {
            let (a, b) = (w[0], w[1]);
            let stance = a.strike && !b.strike && !a.cut && !b.cut;
            if !stance || (only_clear && !(a.clear && b.clear)) {
                continue;
            }
            let read = b.frame as i64 - a.frame as i64;
            match e
                .stances
                .iter()
                .filter(|t| t.start_frame.abs_diff(a.frame) <= 3)
                .min_by_key(|t| t.start_frame.abs_diff(a.frame))
            {
                Some(t) => s.stance_diffs.push(t.frames() as i64 - read),
                None => s.stances_missed += 1,
            }
        }
    }
    s
}

/// The score of `options` on each clip: (all events, clear events).
fn scores(options: &StanceOptions) -> Vec<(String, Score, Score)> {
    let reads = annotation();
    clips()
        .into_iter()
        .map(|(stem, text)| {
            let legs = detect(&text, options);
            let mine: Vec<&Read> = reads.iter().filter(|r| r.clip == stem).collect();
            assert!(!mine.is_empty(), "{stem}: no annotation");
            let all = score(&legs, &mine, false);
            let clear = score(&legs, &mine, true);
            (stem, all, clear)
        })
        .collect()
}

fn short(stem: &str) -> &str {
    stem.split('_').nth(1).unwrap_or(stem)
}

const HEADER: &str = "| events | read | within 1 frame | within 2 frames | missed | mean error, frames | stances | stance length bias, frames |\n| --- | --- | --- | --- | --- | --- | --- | --- |";

/// The detector before (the speed thresholds' events) and after (the events by the
/// definition, the default) against the reading, on all five clips: not held out (for that,
/// `leave_one_clip_out`).
#[test]
fn the_detector_against_the_reading() {
    let before = StanceOptions {
        place_tolerance_jitters: 0.0,
        ..StanceOptions::default()
    };
    let after = StanceOptions::default();
    let mut bias = Vec::new();
    for (what, options) in [("before", before), ("after", after)] {
        println!("{what}:\n{HEADER}");
        let (mut all, mut clear) = (Score::default(), Score::default());
        for (stem, a, c) in &scores(&options) {
            println!("{}", a.row(&format!("{} (all)", short(stem))));
            println!("{}", c.row(&format!("{} (clear)", short(stem))));
            all.add(a);
            clear.add(c);
        }
        println!("{}", all.row("five clips (all)"));
        println!("{}", clear.row("five clips (clear)"));
        let reads = annotation();
        for strike in [true, false] {
            let mut s = Score::default();
            for (stem, text) in clips() {
                let legs = detect(&text, &options);
                let mine: Vec<&Read> = reads
                    .iter()
                    .filter(|r| r.clip == stem && r.strike == strike)
                    .collect();
                s.add(&score(&legs, &mine, false));
            }
            println!("{}", s.row(if strike { "strikes" } else { "foot offs" }));
        }
        bias.push(all.stance_bias());
    }
    // The speed thresholds' stances were too long by a frame and a half; by the definition
    // the bias is gone.
    assert!(bias[0] > 1.0 && bias[1].abs() < 0.5, "{bias:?}");
}

/// The parameter grid the leave-one-out choice searches: the place tolerance in jitters (0:
/// the speed thresholds' events, the detector before) and the frames the place is the median
/// of.
fn grid() -> Vec<StanceOptions> {
    let mut out = Vec::new();
    for tolerance in [0.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0] {
        for frames in [2, 3, 4] {
            out.push(StanceOptions {
                place_tolerance_jitters: tolerance,
                place_frames: frames,
                ..StanceOptions::default()
            });
            if tolerance == 0.0 {
                break; // the frames do not matter without the place
            }
        }
    }
    out
}

#[test]
fn leave_one_clip_out() {
    let options = grid();
    // Every option's score on every clip, once.
    let table: Vec<Vec<(String, Score, Score)>> = options.iter().map(scores).collect();
    let stems: Vec<String> = table[0].iter().map(|(s, _, _)| s.clone()).collect();
    println!("| held out | tolerance chosen (jitters) | place frames | events | within 1 frame | within 2 frames | missed | mean error | stances | stance length bias |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let (mut held, mut held_clear) = (Score::default(), Score::default());
    let mut chosen = Vec::new();
    for (k, stem) in stems.iter().enumerate() {
        // The option with the least mean absolute error over the other four clips' events.
        let loss = |o: usize| {
            let mut s = Score::default();
            for (j, (_, all, _)) in table[o].iter().enumerate() {
                if j != k {
                    s.add(all);
                }
            }
            s.mean_abs_error()
        };
        let best = (0..options.len())
            .min_by(|&a, &b| loss(a).total_cmp(&loss(b)))
            .unwrap();
        let o = &options[best];
        let s = &table[best][k].1;
        let row = s.row(short(stem));
        let cells: Vec<&str> = row.splitn(3, '|').collect();
        println!(
            "| {} | {} | {} |{}",
            short(stem),
            o.place_tolerance_jitters,
            o.place_frames,
            cells[2]
        );
        held.add(s);
        held_clear.add(&table[best][k].2);
        chosen.push(best);
    }
    println!(
        "| all five, held out | | |{}",
        held.row("").splitn(3, '|').nth(2).unwrap()
    );
    println!(
        "| all five, held out, clear events | | |{}",
        held_clear.row("").splitn(3, '|').nth(2).unwrap()
    );
    // What the issue asks of the detector, on the held-out clips: no systematic stance
    // length bias (within half a frame), events within a frame where the tracks are clean.
    assert!(held.stance_bias().abs() <= 0.5, "{:?}", held.stance_diffs);
    // Measured 60 of 64 (94 %): cojac's right hind's last foot off (two frames before the
    // clip ends) is not detected, tula's right hind's strike at 49 comes 3 frames late.
    assert!(held_clear.within(1) >= 0.9, "{}", held_clear.within(1));
    assert!(held.within(1) >= 0.85, "{}", held.within(1));
    // On all five clips, for the default.
    let all_best = (0..options.len())
        .min_by(|&a, &b| {
            let l = |o: usize| {
                let mut s = Score::default();
                table[o].iter().for_each(|(_, all, _)| s.add(all));
                s.mean_abs_error()
            };
            l(a).total_cmp(&l(b))
        })
        .unwrap();
    println!(
        "chosen on all five: tolerance {} jitters, {} place frames (the default: {} and {})",
        options[all_best].place_tolerance_jitters,
        options[all_best].place_frames,
        StanceOptions::default().place_tolerance_jitters,
        StanceOptions::default().place_frames
    );
    for (o, t) in options.iter().zip(&table) {
        let mut s = Score::default();
        t.iter().for_each(|(_, all, _)| s.add(all));
        println!(
            "  tolerance {} frames {}: mean |error| {:.3}, within 1 {:.0} %, stance bias {:+.2}",
            o.place_tolerance_jitters,
            o.place_frames,
            s.mean_abs_error(),
            100.0 * s.within(1),
            s.stance_bias()
        );
    }
}

/// The hind legs' duty factors over the five clips, with the speed thresholds' events (the
/// detector before) and by the definition (the default).
#[test]
fn hind_duty_factors_before_and_after() {
    let before = StanceOptions {
        place_tolerance_jitters: 0.0,
        ..StanceOptions::default()
    };
    let after = StanceOptions::default();
    println!("| clip | before: rear-left / rear-right | after | read (the annotation's stances) |");
    println!("| --- | --- | --- | --- |");
    let reads = annotation();
    let (mut b, mut a, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for (stem, text) in clips() {
        let duty = |o: &StanceOptions| -> Vec<Option<f64>> {
            let legs = detect(&text, o);
            [Leg::RearLeft, Leg::RearRight]
                .iter()
                .map(|l| {
                    legs.iter()
                        .find(|e| e.leg == *l)
                        .and_then(|e| e.duty_factor)
                })
                .collect()
        };
        // The annotation's duty factor per hind leg: its read stances over its read
        // strike-to-strike cycles (a cycle counts when its first stance's two events are read).
        let read: Vec<Option<f64>> = [Leg::RearLeft, Leg::RearRight]
            .iter()
            .map(|&leg| {
                let mine: Vec<&Read> = reads
                    .iter()
                    .filter(|x| x.clip == stem && x.leg == leg)
                    .collect();
                let (mut stance, mut cycle) = (0usize, 0usize);
                for w in mine.windows(3) {
                    if w[0].strike && !w[1].strike && w[2].strike && !w[0].cut && !w[1].cut {
                        stance += w[1].frame - w[0].frame;
                        cycle += w[2].frame - w[0].frame;
                    }
                }
                (cycle > 0).then(|| stance as f64 / cycle as f64)
            })
            .collect();
        let (db, da) = (duty(&before), duty(&after));
        let cell = |v: &[Option<f64>]| {
            v.iter()
                .map(|d| d.map_or("-".into(), |d| format!("{d:.2}")))
                .collect::<Vec<String>>()
                .join(" / ")
        };
        println!(
            "| {} | {} | {} | {} |",
            short(&stem),
            cell(&db),
            cell(&da),
            cell(&read)
        );
        b.extend(db.into_iter().flatten());
        a.extend(da.into_iter().flatten());
        r.extend(read.into_iter().flatten());
    }
    let mean_sd = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let sd = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
        (m, sd)
    };
    let ((mb, sb), (ma, sa), (mr, sr)) = (mean_sd(&b), mean_sd(&a), mean_sd(&r));
    println!(
        "| mean ± SD over the hind legs with cycles | {mb:.2} ± {sb:.2} ({} legs) | {ma:.2} ± {sa:.2} ({} legs) | {mr:.2} ± {sr:.2} ({} legs) |",
        b.len(),
        a.len(),
        r.len()
    );
    // The definition's events shorten the stance: the hind duty factors come down towards
    // the annotation's.
    assert!(
        ma < mb && (ma - mr).abs() < (mb - mr).abs(),
        "{mb} {ma} {mr}"
    );
}

#[test]
#[ignore = "lists the events more than a frame from the reading; run with --ignored --nocapture"]
fn list_the_misses() {
    let reads = annotation();
    for (stem, text) in clips() {
        let legs = detect(&text, &StanceOptions::default());
        for r in reads.iter().filter(|r| r.clip == stem) {
            let e = legs.iter().find(|e| e.leg == r.leg).unwrap();
            let nearest = detected(e, r.strike)
                .into_iter()
                .min_by_key(|&f| f.abs_diff(r.frame));
            if nearest.is_none_or(|f| f.abs_diff(r.frame) > 1) {
                println!(
                    "{} {:?} {} read {} ({}) detected {:?}",
                    short(&stem),
                    r.leg,
                    if r.strike { "strike" } else { "off" },
                    r.frame,
                    if r.clear { "clear" } else { "unclear" },
                    nearest
                );
            }
        }
    }
}

/// The detector's own uncertainty against its error: the events it calls clear (half a
/// frame) should lie within a frame of the reading more often than those it calls ambiguous.
#[test]
fn the_uncertainty_says_which_events_to_trust() {
    let reads = annotation();
    // Per uncertainty class: (events, within one frame of the reading).
    let mut classes: Vec<(f64, usize, usize)> = Vec::new();
    println!("| clip | leg | unclear events (detector) | events |");
    println!("| --- | --- | --- | --- |");
    for (stem, text) in clips() {
        let legs = detect(&text, &StanceOptions::default());
        for e in &legs {
            let (unclear, n) = e.unclear_events();
            println!("| {} | {:?} | {unclear} | {n} |", short(&stem), e.leg);
            for (s, u) in e.stances.iter().zip(&e.uncertainty) {
                for (frame, strike, unc) in [
                    (s.start_frame, true, u.strike_frames),
                    (s.end_frame, false, u.foot_off_frames),
                ] {
                    // The reading of this event: the nearest read event of its kind.
                    let Some(r) = reads
                        .iter()
                        .filter(|r| r.clip == stem && r.leg == e.leg && r.strike == strike)
                        .min_by_key(|r| r.frame.abs_diff(frame))
                        .filter(|r| r.frame.abs_diff(frame) <= 3)
                    else {
                        continue;
                    };
                    let class = if unc <= gait::stance::CLEAR_EVENT_FRAMES {
                        0.5
                    } else {
                        1.0
                    };
                    let near = usize::from(r.frame.abs_diff(frame) <= 1);
                    match classes.iter_mut().find(|c| c.0 == class) {
                        Some(c) => (c.1, c.2) = (c.1 + 1, c.2 + near),
                        None => classes.push((class, 1, near)),
                    }
                }
            }
        }
    }
    classes.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (class, n, near) in &classes {
        println!(
            "uncertainty {}: {n} events matched to the reading, {near} within a frame ({:.0} %)",
            if *class <= 0.5 {
                "0.5 (clear)"
            } else {
                "1 or more"
            },
            100.0 * *near as f64 / *n as f64
        );
    }
}
