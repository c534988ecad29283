//! A whole study at once (crate/core/src/study, docs/study.md): the permutation test against
//! SciPy, the cluster test on curves with a planted difference, and the five horse walks in
//! two groups by recording date, end to end.

use std::collections::BTreeMap;
use std::time::Instant;

use gaitwave::settings::Options;
use gaitwave::study::cluster::cluster_test;
use gaitwave::study::stats::{mean_difference_test, SplitMix64};
use gaitwave::study::{run, Study, StudyOptions, StudyReport};

/// The 7 + 7 values of the SciPy check.
const A: [f64; 7] = [1.0, 2.5, 3.0, 4.1, 2.2, 3.3, 0.5];
const B: [f64; 7] = [3.9, 4.4, 2.8, 5.1, 4.0, 3.7, 6.0];

#[test]
fn the_difference_of_means_agrees_with_scipy() {
    // C(14, 7) = 3432 labelings, enumerated. SciPy 1.17.1 gives the same p:
    //
    //   from scipy import stats; import numpy as np
    //   stats.permutation_test((A, B), lambda x, y, axis: np.mean(x, axis=axis)
    //       - np.mean(y, axis=axis), permutation_type='independent',
    //       alternative='two-sided', n_resamples=100000).pvalue
    //   -> 0.009324009324009324 (= 32 / 3432; null_distribution.size 3432)
    //
    // and 0.1 (of 20) for [1, 2, 3] against [4, 5, 6]. With equal groups the null of the
    // difference is symmetric, so SciPy's two-sided p (twice the smaller tail) is the share
    // of |difference| at least the observed, which this crate counts.
    let t = mean_difference_test(&A, &B, 10_000, 0).unwrap();
    assert!(t.labelings.exact && t.labelings.count == 3432);
    assert_eq!(t.p, 32.0 / 3432.0);
    let small = mean_difference_test(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], 10_000, 0).unwrap();
    assert_eq!(small.p, 0.1);
    // The live check, when python3 with SciPy is there.
    let script = format!(
        "from scipy import stats; import numpy as np\n\
         r = stats.permutation_test(({A:?}, {B:?}), lambda x, y, axis: np.mean(x, axis=axis) \
         - np.mean(y, axis=axis), permutation_type='independent', alternative='two-sided', \
         n_resamples=100000)\nprint(repr(float(r.pvalue)))"
    );
    match std::process::Command::new("python3")
        .args(["-c", &script])
        .output()
    {
        Ok(out) if out.status.success() => {
            let p: f64 = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap();
            assert!((p - t.p).abs() < 1e-12, "SciPy {p}, here {}", t.p);
            println!("SciPy agrees: p = {p}");
        }
        _ => println!("python3 with scipy not found: the SciPy check is skipped"),
    }
}

/// A standard normal draw (Box-Muller).
fn normal(rng: &mut SplitMix64) -> f64 {
    let u1 = ((rng.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
    let u2 = ((rng.next_u64() >> 11) as f64) / (1u64 << 53) as f64;
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// `n` clip curves of 101 points: a knee-like swing, a per-clip offset (SD 0.5 deg: a
/// larger one shifts whole curves, and the null's largest clusters then span the stride),
/// smooth noise (SD 1 deg, a moving average of white noise, as strides are smooth), plus `bump_deg` in 30-50 % of the
/// cycle (a raised cosine, zero outside).
fn curves(n: usize, bump_deg: f64, rng: &mut SplitMix64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            let offset = 0.5 * normal(rng);
            let white: Vec<f64> = (0..111).map(|_| normal(rng)).collect();
            (0..101)
                .map(|j| {
                    let x = j as f64 / 100.0;
                    let smooth = white[j..j + 11].iter().sum::<f64>() / 11f64.sqrt();
                    let bump = if (0.3..=0.5).contains(&x) {
                        0.5 - 0.5 * (std::f64::consts::TAU * (x - 0.3) / 0.2).cos()
                    } else {
                        0.0
                    };
                    160.0
                        + 30.0 * (std::f64::consts::TAU * x).sin()
                        + offset
                        + smooth
                        + bump_deg * bump
                })
                .collect()
        })
        .collect()
}

#[test]
fn the_cluster_test_finds_a_planted_difference_where_it_is() {
    let mut rng = SplitMix64::new(2024);
    let a = curves(10, 0.0, &mut rng);
    let b = curves(10, 8.0, &mut rng);
    let ar: Vec<&[f64]> = a.iter().map(Vec::as_slice).collect();
    let br: Vec<&[f64]> = b.iter().map(Vec::as_slice).collect();
    let test = cluster_test(&ar, &br, 0.05, 2000, 7).unwrap();
    assert!(!test.labelings.exact && test.labelings.count == 2000);
    let significant: Vec<_> = test.clusters.iter().filter(|c| c.p <= 0.05).collect();
    for c in &test.clusters {
        println!(
            "cluster {:.0}-{:.0} %, mass {:.1}, p {:.4}",
            c.start_pct, c.end_pct, c.mass, c.p
        );
    }
    assert_eq!(significant.len(), 1, "{:?}", test.clusters);
    let c = significant[0];
    // B is raised: A below B, within the planted 30-50 % (the bump's flanks are small).
    assert!(!c.a_above_b);
    assert!(c.start_pct >= 28.0 && c.end_pct <= 52.0, "{c:?}");
    assert!(c.start_pct <= 38.0 && c.end_pct >= 42.0, "{c:?}");
    assert!(c.p < 0.01, "{c:?}");
    // No difference planted: nothing significant, with the same noise model.
    let a = curves(10, 0.0, &mut rng);
    let b = curves(10, 0.0, &mut rng);
    let ar: Vec<&[f64]> = a.iter().map(Vec::as_slice).collect();
    let br: Vec<&[f64]> = b.iter().map(Vec::as_slice).collect();
    let null = cluster_test(&ar, &br, 0.05, 2000, 8).unwrap();
    assert!(
        null.clusters.iter().all(|c| c.p > 0.05),
        "{:?}",
        null.clusters
    );
    // Deterministic: the same seed, the same p-values.
    let again = cluster_test(&ar, &br, 0.05, 2000, 8).unwrap();
    assert_eq!(null, again);
}

/// The five walks grouped by recording date, read one at a time as the study asks.
fn horse_study(options: &StudyOptions) -> StudyReport {
    let dir = std::path::Path::new(gaitwave_fixtures::HORSES);
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".csv"))
        .collect();
    names.sort();
    let files = names.into_iter().map(|n| {
        let text = std::fs::read_to_string(dir.join(&n)).unwrap();
        (n, text)
    });
    run(files, options).unwrap()
}

fn by_date() -> StudyOptions {
    StudyOptions {
        analysis: Options {
            fps: Some(gaitwave_fixtures::HORSE_FPS),
            ..Default::default()
        },
        group_pattern: Some(r"^(\d{8})_".into()),
        ..Default::default()
    }
}

#[test]
fn five_horses_in_two_groups_by_date() {
    let started = Instant::now();
    let report = horse_study(&by_date());
    let elapsed = started.elapsed().as_secs_f64();
    println!(
        "5 clips in {elapsed:.3} s ({:.1} clips/s, this build's profile)",
        5.0 / elapsed
    );
    assert_eq!(report.clips.len(), 5);
    println!("clip                                      group     stride_s cycle_mean_s cycles DF(RL) DF(RR) H(1deg) rms_deg gait");
    for r in &report.clips {
        assert!(r.error.is_none(), "{}: {:?}", r.name, r.error);
        assert_eq!(r.group.as_deref(), Some(&r.name[..8]));
        assert!(r.cycles >= 1, "{}", r.name);
        println!(
            "{:42} {:9} {:.3}    {:>7}      {}      {:>6} {:>6} {:>3}     {:.2}    {}",
            r.name,
            r.group.as_deref().unwrap_or("-"),
            r.stride_s.unwrap(),
            r.cycle_mean_s.map_or("-".into(), |v| format!("{v:.3}")),
            r.cycles,
            r.duty_factor
                .rear_left
                .map_or("-".into(), |v| format!("{v:.2}")),
            r.duty_factor
                .rear_right
                .map_or("-".into(), |v| format!("{v:.2}")),
            r.harmonics_for_1deg.map_or("-".into(), |v| v.to_string()),
            r.rms_error_deg.unwrap(),
            r.gait.as_deref().unwrap_or("-"),
        );
        assert!(r.harmonics_for_1deg.is_some(), "{}", r.name);
        // The left hind, but tula's left hind has no whole cycle: the right hind's cut hers.
        let hind = if r.name.contains("tula") {
            gaitwave::Leg::RearRight
        } else {
            gaitwave::Leg::RearLeft
        };
        assert_eq!(r.reference_leg, Some(hind), "{}", r.name);
    }
    // Groups: 20210201 has three clips, 20210315 two.
    let names: Vec<&str> = report.groups.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["20210201", "20210315"]);
    assert_eq!(report.groups[0].clips.len(), 3);
    assert_eq!(report.groups[1].clips.len(), 2);
    for g in &report.groups {
        assert_eq!(g.signals.len(), 14, "14 angle signals");
        let cycles = g.signals[0].cycles;
        println!(
            "group {}: {} clips, {} cycles strike to strike",
            g.name,
            g.clips.len(),
            cycles
        );
        for s in &g.signals {
            assert_eq!(s.mean_deg.len(), 101);
            assert_eq!(s.cycles, cycles, "every signal cut at the same strikes");
            assert!(s.sd_deg.iter().all(|v| v.is_finite() && *v >= 0.0));
        }
        let knee = g
            .signals
            .iter()
            .find(|s| s.name.contains("rear-left") && s.name.contains("Hock"))
            .or_else(|| g.signals.iter().find(|s| s.name.contains("rear-left")))
            .unwrap();
        let (lo, hi) = knee
            .mean_deg
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        println!(
            "  {}: mean {lo:.1} .. {hi:.1} deg, SD at 0/50 % {:.1} / {:.1} deg",
            knee.name, knee.sd_deg[0], knee.sd_deg[50]
        );
    }
    // The PCA: 5 clips give at most 4 components.
    let pca = report.pca.as_ref().expect("a PCA");
    assert_eq!(pca.signals.len(), 14);
    assert_eq!(pca.scores.len(), 5);
    assert!(!pca.variance.is_empty() && pca.variance.len() <= 4);
    let total: f64 = pca.explained.iter().sum();
    assert!((total - 1.0).abs() < 1e-9, "{total}");
    println!(
        "PCA: {} features ({} constant), explained {:?}",
        pca.features.len(),
        pca.constant_features.len(),
        pca.explained
            .iter()
            .map(|e| format!("{:.1} %", 100.0 * e))
            .collect::<Vec<_>>()
    );
    for s in &pca.scores {
        println!(
            "  {:42} {:9} PC1 {:+.2} PC2 {:+.2}",
            s.clip,
            s.group.as_deref().unwrap_or("-"),
            s.scores[0],
            s.scores.get(1).copied().unwrap_or(0.0)
        );
    }
    // The tests: one pair, 10 labelings of 3 + 2 clips, so no p below 0.1.
    assert_eq!(report.tests.len(), 1);
    let t = &report.tests[0];
    assert_eq!(
        (t.group_a.as_str(), t.group_b.as_str()),
        ("20210201", "20210315")
    );
    assert_eq!(t.curves.len(), 14);
    assert_eq!(t.amplitudes.len(), 14 * 5);
    assert_eq!(t.scalars.len(), 6, "{:?}", t.skipped);
    let mut clusters = 0;
    for c in &t.curves {
        assert_eq!(c.test.labelings.count, 10);
        assert!(c.test.labelings.exact);
        assert!((c.test.threshold_t - 3.182_446_305_283_708).abs() < 1e-9);
        for (k, cl) in c.test.clusters.iter().enumerate() {
            assert!(cl.p >= 0.1 && c.p_holm[k] >= cl.p);
            clusters += 1;
            println!(
                "  curve {}: cluster {:.0}-{:.0} %, mass {:.1}, p {:.2} (Holm {:.2})",
                c.signal, cl.start_pct, cl.end_pct, cl.mass, cl.p, c.p_holm[k]
            );
        }
    }
    println!("{clusters} clusters over 14 signals");
    for m in t.amplitudes.iter().chain(&t.scalars) {
        // 3 + 2 clips but for tula's left hind duty factor (no cycle): 3 + 1, 4 labelings.
        let (na, nb) = (m.test.n_a as u64, m.test.n_b as u64);
        let count = (1..=nb).fold(1, |c, k| c * (na + k) / k);
        assert!(m.test.labelings.exact && m.test.labelings.count as u64 == count);
        assert!(m.test.p >= 1.0 / count as f64 && m.p_holm >= m.test.p && m.p_holm <= 1.0);
    }
    let smallest = t
        .amplitudes
        .iter()
        .min_by(|a, b| a.test.p.total_cmp(&b.test.p))
        .unwrap();
    let at_floor = t
        .amplitudes
        .iter()
        .filter(|m| m.test.p <= 0.1 + 1e-12)
        .count();
    println!(
        "{at_floor} of {} amplitude tests at the floor p = 0.1",
        t.amplitudes.len()
    );
    println!(
        "smallest amplitude p: {} {:+.2} deg, p {:.2}, Holm {:.2}",
        smallest.measure, smallest.test.difference, smallest.test.p, smallest.p_holm
    );
    for m in &t.scalars {
        println!(
            "  {}: {:.3} vs {:.3}, p {:.2}, Holm {:.2}",
            m.measure, m.test.mean_a, m.test.mean_b, m.test.p, m.p_holm
        );
    }
    // The table: a header and five rows, units in the names.
    let lines: Vec<&str> = report.table.lines().collect();
    assert_eq!(lines.len(), 6);
    for col in [
        "stride_s",
        "duty_factor_front_left",
        "rms_error_deg",
        "harmonics_for_1deg",
    ] {
        assert!(lines[0].split(',').any(|c| c == col), "{col}");
    }
    println!("{}", report.table);
    // Deterministic, and JSON-ready.
    let again = horse_study(&by_date());
    assert_eq!(report, again);
    let json = serde_json::to_string(&report).unwrap();
    for key in [
        "\"harmonicsFor1deg\"",
        "\"meanDeg\"",
        "\"pHolm\"",
        "\"pointsPct\"",
        "\"dutyFactor\"",
    ] {
        assert!(json.contains(key), "{key}");
    }
}

#[test]
fn a_failing_file_is_a_row_and_the_others_go_on() {
    let horses = gaitwave_fixtures::horses();
    let mut options = by_date();
    // An explicit map wins over the pattern; per-file options are merged.
    options.groups = BTreeMap::from([(horses[0].0.clone(), "other".to_string())]);
    options.per_file = BTreeMap::from([
        (
            horses[1].0.clone(),
            Options {
                components: Some(50.0),
                ..Default::default()
            },
        ),
        ("missing.csv".to_string(), Options::default()),
    ]);
    options.permutations = 500;
    let mut study = Study::new(options).unwrap();
    for (name, text) in &horses[..3] {
        study.add(name, text);
    }
    let row = study
        .add("20210201_broken.csv", "this is not a table\n")
        .clone();
    assert!(row.error.is_some() && row.fps.is_none(), "{row:?}");
    let dup = study.add(&horses[2].0, &horses[2].1).clone();
    assert!(dup.error.as_deref().unwrap().contains("name"), "{dup:?}");
    let unmatched = study.add("nodate.csv", &horses[3].1).clone();
    assert_eq!(unmatched.group, None);
    assert!(unmatched.error.is_none());
    let report = study.finish();
    assert_eq!(report.clips.len(), 6);
    assert_eq!(report.clips[0].group.as_deref(), Some("other"));
    let names: Vec<&str> = report.groups.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["20210201", "other"]);
    // The unmatched clip is in the PCA but in no group.
    assert_eq!(report.pca.as_ref().unwrap().scores.len(), 4);
    assert!(
        report.notes.iter().any(|n| n.contains("missing.csv")),
        "{:?}",
        report.notes
    );
    // 2 vs 1 clips: the curve test runs (df 1), 3 labelings.
    let t = &report.tests[0];
    assert!(t.curves.iter().all(|c| c.test.labelings.count == 3));
    assert_eq!(report.table.lines().count(), 7);
    let errors = report
        .table
        .lines()
        .filter(|l| l.contains("not a table") || l.contains("this name"))
        .count();
    assert!(errors >= 1);
}

#[test]
fn bad_study_options_name_the_option() {
    for (o, name) in [
        (
            StudyOptions {
                permutations: 0,
                ..Default::default()
            },
            "permutations",
        ),
        (
            StudyOptions {
                group_pattern: Some("(unclosed".into()),
                ..Default::default()
            },
            "groupPattern",
        ),
        (
            StudyOptions {
                group_pattern: Some(r"^\d{8}".into()),
                ..Default::default()
            },
            "groupPattern",
        ),
        (
            StudyOptions {
                points: 2,
                ..Default::default()
            },
            "points",
        ),
        (
            StudyOptions {
                analysis: Options {
                    fps: Some(-1.0),
                    ..Default::default()
                },
                ..Default::default()
            },
            "fps",
        ),
    ] {
        let e = Study::new(o).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
    let o: StudyOptions = serde_json::from_str(
        r#"{"analysis": {"fps": 15}, "groupPattern": "^(\\d{8})_", "permutations": 99}"#,
    )
    .unwrap();
    assert_eq!(o.permutations, 99);
    assert_eq!(o.harmonics, 5);
    assert!(serde_json::from_str::<StudyOptions>(r#"{"permutation": 1}"#).is_err());
}

/// The correlation of two curves of one length.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

#[test]
fn the_aligned_coefficients_start_at_the_reference_strike() {
    // The PCA's coefficients put the reference strike at phase 0; the clip's mean curve
    // starts at that strike too. The first five harmonics from the coefficients should
    // follow the mean curve: a misplaced phase (by a quarter stride, say) would not.
    use gaitwave::study::clip::{reduce, Shape};
    let shape = Shape {
        points: 101,
        harmonics: 5,
        error_target_deg: 1.0,
    };
    for model in ["one", "mean"] {
        let settings = gaitwave::Settings::from_options(&Options {
            fps: Some(15.0),
            stride_model: Some(model.into()),
            ..Default::default()
        })
        .unwrap();
        let mut correlations = Vec::new();
        for (name, text) in gaitwave_fixtures::horses() {
            let analysis = gaitwave::analyze(&text, &settings).unwrap();
            let reduced = reduce(&name, None, &analysis, shape);
            for (signal, data) in &reduced.data.signals {
                let (Some(mean), Some(c)) = (&data.mean_curve, &data.coefficients_deg) else {
                    continue;
                };
                let series: Vec<f64> = (0..101)
                    .map(|j| {
                        let x = j as f64 / 100.0;
                        (1..=5)
                            .map(|h| {
                                let w = std::f64::consts::TAU * h as f64 * x;
                                c[2 * (h - 1)] * w.cos() + c[2 * h - 1] * w.sin()
                            })
                            .sum()
                    })
                    .collect();
                let r = correlation(&series, mean);
                // A quarter stride late, for comparison.
                let late: Vec<f64> = (0..101).map(|j| series[(j + 25) % 100]).collect();
                correlations.push((r, correlation(&late, mean), format!("{name} {signal}")));
            }
        }
        correlations.sort_by(|a, b| a.0.total_cmp(&b.0));
        let median = correlations[correlations.len() / 2].0;
        let median_late = {
            let mut l: Vec<f64> = correlations.iter().map(|c| c.1).collect();
            l.sort_by(f64::total_cmp);
            l[l.len() / 2]
        };
        println!(
            "strideModel {model}: median correlation {median:.3} (a quarter stride late \
             {median_late:.3}), lowest {:.3} ({})",
            correlations[0].0, correlations[0].2
        );
        assert!(median > 0.9, "{model}: {median}");
        assert!(median_late < 0.5, "{model}: {median_late}");
    }
}

/// Timing for docs/study.md (`cargo test --release -p gaitwave --test study timing --
/// --ignored --nocapture`): the best of ten runs, as the shared machine's load varies.
#[test]
#[ignore = "a measurement, not a check"]
fn timing() {
    let horses = gaitwave_fixtures::horses();
    let best = |f: &mut dyn FnMut()| {
        (0..10)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::MAX, f64::min)
    };
    let options = by_date();
    let study = best(&mut || {
        run(horses.iter().map(|(n, t)| (n, t)), &options).unwrap();
    });
    let mut settings = gaitwave::Settings::from_options(&options.analysis).unwrap();
    settings.keep_grids = false;
    let analyses = best(&mut || {
        let mut p = gaitwave::Pipeline::new();
        for (_, t) in &horses {
            p.analyze(t, &settings).unwrap();
        }
    });
    println!(
        "five horses: study {:.1} ms ({:.0} clips/s), their analyses alone {:.1} ms",
        1e3 * study,
        5.0 / study,
        1e3 * analyses
    );
    // A difference planted: without an observed cluster the permutations are skipped.
    let mut rng = SplitMix64::new(1);
    let a = curves(50, 0.0, &mut rng);
    let b = curves(50, 8.0, &mut rng);
    let ar: Vec<&[f64]> = a.iter().map(Vec::as_slice).collect();
    let br: Vec<&[f64]> = b.iter().map(Vec::as_slice).collect();
    let t = Instant::now();
    cluster_test(&ar, &br, 0.05, 10_000, 1).unwrap();
    println!(
        "one cluster test, 50 + 50 clips, 101 points, 10,000 permutations: {:.0} ms",
        1e3 * t.elapsed().as_secs_f64()
    );
}

#[test]
fn the_tabled_error_curve_is_the_studio_s() {
    // partial_sum_rms is Harmonics::error_curve's rms, computed faster.
    use gaitwave::harmonics::Harmonics;
    use gaitwave::resample::PeriodicSpline;
    let settings = gaitwave::Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    let (_, text) = &gaitwave_fixtures::horses()[0];
    let a = gaitwave::analyze(text, &settings).unwrap();
    for (sa, sm) in a.signals.iter().zip(&a.model.signals).take(6) {
        let h = Harmonics::of(sm, a.model.stride_frames, a.model.repeats, 1.0);
        let mut reference = vec![0.0; 256];
        PeriodicSpline::new(&sa.conditioned.stride).sample_into(&mut reference);
        let slow = h.error_curve(&h, &reference).rms;
        let fast = gaitwave::study::clip::partial_sum_rms(&h, &reference);
        assert_eq!(slow.len(), fast.len());
        for (x, y) in slow.iter().zip(&fast) {
            assert!((x - y).abs() < 1e-9 * (1.0 + x), "{x} {y}");
        }
    }
}
