//! A whole study at once (docs/study.md): dozens to hundreds of clips in groups, each
//! analysed as it comes, reduced to a row of figures and to what the statistics need, and
//! compared between groups.
//!
//! ```text
//! (name, text) ... -> Study::add: analyze -> clip::reduce -> row, per-clip data, group sums
//!                  -> Study::finish -> groups' mean curves, PCA, pairwise tests, CSV table
//! ```
//!
//! [`run`] does both for an iterator of files; [`Study`] takes them one at a time (a page
//! reading files one by one, a command line walking a folder). A clip's analysis is dropped
//! once reduced: per angle signal a study keeps one mean curve (P points), H amplitudes and
//! 2H coefficients per clip, and a running mean and SD per group, so that a thousand clips
//! fit in a few MB. Only angle signals are compared: root translations are in pixels, which
//! depend on each camera's distance and zoom.
//!
//! - [`curves`]: cycles normalised to the stride, running mean and SD.
//! - [`clip`]: one clip's row ([`ClipRow`]) and data.
//! - [`stats`]: the seeded generator, permutation labelings, the difference-of-means test,
//!   Holm, Student's t.
//! - [`cluster`]: the cluster-based permutation test over the stride.
//! - [`pca`]: the Jacobi eigen solver and the principal components.
//! - [`table`]: the clips as CSV.

use clip::ClipRow;
use cluster::ClusterTest;
use pca::Pca;
use stats::MeanDifference;
use std::collections::{BTreeMap, BTreeSet};

use regex_lite::Regex;
use serde::{Deserialize, Serialize};

pub mod clip;
pub mod cluster;
pub mod curves;
pub mod pca;
pub mod stats;
pub mod table;

use crate::error::{Error, Result};
use crate::pipeline::Pipeline;
use crate::settings::{Options, Settings};
use clip::{ClipData, Shape};
use curves::Running;

/// Permutations per test unless the options say otherwise.
pub const DEFAULT_PERMUTATIONS: usize = 10_000;
/// The most permutations a test may ask for: a million labelings of a hundred clips' curves
/// take minutes, and p-values finer than 1e-6 say nothing more.
pub const MAX_PERMUTATIONS: usize = 1_000_000;
/// Points per normalised stride unless the options say otherwise: 0, 1, ..., 100 %.
pub const DEFAULT_POINTS: usize = 101;
/// The most points per normalised stride.
pub const MAX_POINTS: usize = 1001;
/// Harmonics per signal for the PCA and the amplitude tests unless the options say otherwise.
pub const DEFAULT_HARMONICS: usize = 5;
/// The most harmonics per signal for the PCA and the amplitude tests.
pub const MAX_HARMONICS: usize = 20;
/// The most clips one study takes.
pub const MAX_CLIPS: usize = 10_000;
/// The seed of the permutations unless the options say otherwise ("gaitwa" in ASCII): below
/// 2^53, like any seed a JS caller should give, so that a JS number carries it exactly.
pub const DEFAULT_SEED: u64 = 0x6761_6974_7761;

/// What a study runs with (all optional in JSON, camelCase).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct StudyOptions {
    /// The analysis options of every clip.
    pub analysis: Options,
    /// Per file name, the options that differ for that clip (merged over `analysis`: each
    /// option set here replaces the common one).
    pub per_file: BTreeMap<String, Options>,
    /// A regular expression (the `regex-lite` crate's syntax, the `regex` crate's but with
    /// ASCII classes: `\d` is `[0-9]`) whose first capture group, found in a file name, is the
    /// clip's group: `^(\d{8})_` groups by a leading date.
    pub group_pattern: Option<String>,
    /// Groups by file name; a name listed here takes this group whatever the pattern says.
    pub groups: BTreeMap<String, String>,
    /// Random labelings per permutation test; a test enumerates every labeling instead when
    /// there are at most this many.
    pub permutations: usize,
    /// The seed of the random labelings.
    pub seed: u64,
    /// Harmonics per signal (1 ..= H) for the PCA and the amplitude tests.
    pub harmonics: usize,
    /// Points per normalised stride (0 to 100 % of it, both ends included).
    pub points: usize,
    /// The cluster-forming level of the cluster test: points whose two-sided pointwise
    /// p is below it form clusters.
    pub cluster_alpha: f64,
    /// The RMS error, degrees, that `harmonicsFor1deg` asks the series to reach.
    pub error_target_deg: f64,
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions {
            analysis: Options::default(),
            per_file: BTreeMap::new(),
            group_pattern: None,
            groups: BTreeMap::new(),
            permutations: DEFAULT_PERMUTATIONS,
            seed: DEFAULT_SEED,
            harmonics: DEFAULT_HARMONICS,
            points: DEFAULT_POINTS,
            cluster_alpha: 0.05,
            error_target_deg: 1.0,
        }
    }
}

/// One angle signal of a group: its cycles' mean and SD over the normalised stride.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GroupSignal {
    /// The signal's name (`front-left.LeftKnee.angle`).
    pub name: String,
    /// The group's clips that gave it a cycle.
    pub clips: usize,
    /// The cycles pooled: every cycle of every clip.
    pub cycles: usize,
    /// The mean over the cycles at each point, degrees.
    pub mean_deg: Vec<f64>,
    /// The sample SD over the cycles at each point, degrees (0 below two cycles). Cycles of
    /// one clip are alike, so this is the spread of strides, not of animals.
    pub sd_deg: Vec<f64>,
}

/// One group of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GroupSummary {
    /// The group's name.
    pub name: String,
    /// Its clips that were analysed, by file name.
    pub clips: Vec<String>,
    /// Its angle signals.
    pub signals: Vec<GroupSignal>,
}

/// The cluster test of one signal.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CurveTest {
    /// The signal's name.
    pub signal: String,
    /// The test (clusters in stride order).
    pub test: ClusterTest,
    /// Each cluster's p, Holm-adjusted over every cluster of every signal of the pair (the
    /// cluster test holds the error over one signal's stride, not over signals).
    pub p_holm: Vec<f64>,
}

/// A difference-of-means test of one measure, in a Holm family.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MeasureTest {
    /// The measure: a table column (`stride_s`, `duty_factor_rear_left`) or
    /// `<signal> h<k> amplitude_deg`.
    pub measure: String,
    /// The signal, for an amplitude.
    pub signal: Option<String>,
    /// The harmonic, for an amplitude.
    pub harmonic: Option<usize>,
    /// The test.
    pub test: MeanDifference,
    /// Its p, Holm-adjusted over its family.
    pub p_holm: f64,
}

/// Every test between two groups.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PairTests {
    /// Group A (the differences are A minus B).
    pub group_a: String,
    /// Group B.
    pub group_b: String,
    /// Per angle signal, the cluster test over the stride.
    pub curves: Vec<CurveTest>,
    /// Per angle signal and harmonic 1 ..= H, the amplitude's test; one Holm family.
    pub amplitudes: Vec<MeasureTest>,
    /// Stride duration and each leg's duty factor; one Holm family.
    pub scalars: Vec<MeasureTest>,
    /// The tests that could not run, and why.
    pub skipped: Vec<String>,
}

/// What a study gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StudyReport {
    /// Where each point of a normalised stride lies, percent (0 .. 100).
    pub points_pct: Vec<f64>,
    /// One row per file, in the order they came.
    pub clips: Vec<ClipRow>,
    /// The groups, by name.
    pub groups: Vec<GroupSummary>,
    /// The clips' principal components, when two or more clips share a signal.
    pub pca: Option<Pca>,
    /// The tests of each pair of groups (A before B by name).
    pub tests: Vec<PairTests>,
    /// The clips as CSV ([`table::csv`]).
    pub table: String,
    /// What the study should say of itself (no PCA and why, options for unknown files, ...).
    pub notes: Vec<String>,
    /// The random labelings per test asked for (a test reports what it used).
    pub permutations: usize,
    /// The seed the tests' own seeds were derived from, to report with the results.
    pub seed: u64,
}

/// A group's running sums.
#[derive(Debug, Clone, Default)]
struct GroupSums {
    clips: Vec<usize>,
    signals: BTreeMap<String, (usize, Running)>,
}

/// A study in progress: files added one at a time, statistics at the end.
#[derive(Debug)]
pub struct Study {
    options: StudyOptions,
    pattern: Option<Regex>,
    pipeline: Pipeline,
    rows: Vec<ClipRow>,
    data: Vec<Option<ClipData>>,
    names: BTreeSet<String>,
    groups: BTreeMap<String, GroupSums>,
}

impl Study {
    /// A study with no clip yet.
    ///
    /// # Errors
    ///
    /// [`Error::Setting`] naming the option that is out of range: permutations (1 ..=
    /// [`MAX_PERMUTATIONS`]), harmonics (1 ..= [`MAX_HARMONICS`]), points (3 ..=
    /// [`MAX_POINTS`]), clusterAlpha (in (0, 1)), errorTargetDeg (positive), a groupPattern
    /// that is not a regular expression or has no capture group, the common analysis options.
    pub fn new(options: StudyOptions) -> Result<Study> {
        let o = &options;
        if !(1..=MAX_PERMUTATIONS).contains(&o.permutations) {
            return Err(Error::setting(
                "permutations",
                format!(
                    "must be from 1 to {MAX_PERMUTATIONS}, got {}",
                    o.permutations
                ),
            ));
        }
        if !(1..=MAX_HARMONICS).contains(&o.harmonics) {
            return Err(Error::setting(
                "harmonics",
                format!("must be from 1 to {MAX_HARMONICS}, got {}", o.harmonics),
            ));
        }
        if !(3..=MAX_POINTS).contains(&o.points) {
            return Err(Error::setting(
                "points",
                format!("must be from 3 to {MAX_POINTS}, got {}", o.points),
            ));
        }
        if !(o.cluster_alpha > 0.0 && o.cluster_alpha < 1.0) {
            return Err(Error::setting(
                "clusterAlpha",
                format!("must be between 0 and 1, got {}", o.cluster_alpha),
            ));
        }
        if !(o.error_target_deg.is_finite() && o.error_target_deg > 0.0) {
            return Err(Error::setting(
                "errorTargetDeg",
                format!(
                    "must be a positive number of degrees, got {}",
                    o.error_target_deg
                ),
            ));
        }
        Settings::from_options(&o.analysis)?;
        let pattern = match &o.group_pattern {
            None => None,
            Some(p) => {
                let re = Regex::new(p).map_err(|e| {
                    Error::setting("groupPattern", format!("is not a regular expression: {e}"))
                })?;
                if re.captures_len() < 2 {
                    return Err(Error::setting(
                        "groupPattern",
                        "needs a capture group, (...), whose match is the group",
                    ));
                }
                Some(re)
            }
        };
        Ok(Study {
            options,
            pattern,
            pipeline: Pipeline::new(),
            rows: Vec::new(),
            data: Vec::new(),
            names: BTreeSet::new(),
            groups: BTreeMap::new(),
        })
    }

    /// The group of a file name: the `groups` map's, else the pattern's first capture, else
    /// `"all"` when the study has neither; `None` when the pattern does not match.
    pub fn group_of(&self, name: &str) -> Option<String> {
        if let Some(g) = self.options.groups.get(name) {
            return Some(g.clone());
        }
        match &self.pattern {
            Some(re) => re
                .captures(name)
                .and_then(|c| c.get(1))
                .map(|m| m.as_str().to_string()),
            None if self.options.groups.is_empty() => Some("all".to_string()),
            None => None,
        }
    }

    /// Analyses one file and keeps what the statistics need. A file that fails is a row
    /// with its error (so is a name already added, or a clip past [`MAX_CLIPS`]); the study
    /// goes on.
    pub fn add(&mut self, name: &str, text: &str) -> &ClipRow {
        let group = self.group_of(name);
        let mut row = ClipRow {
            name: name.to_string(),
            group: group.clone(),
            ..Default::default()
        };
        let refused = if self.rows.len() >= MAX_CLIPS {
            Some(format!("a study takes at most {MAX_CLIPS} clips"))
        } else if !self.names.insert(name.to_string()) {
            Some("another file of the study has this name: each is taken once".to_string())
        } else {
            None
        };
        if let Some(e) = refused {
            row.error = Some(e);
            return self.push(row, None);
        }
        let options = match self.options.per_file.get(name) {
            Some(e) => clip::merged_options(&self.options.analysis, e),
            None => self.options.analysis.clone(),
        };
        let analysis = Settings::from_options(&options).and_then(|mut settings| {
            // The study reads the closed-form model and its errors: no N-point grids.
            settings.keep_grids = false;
            self.pipeline.analyze(text, &settings)
        });
        let analysis = match analysis {
            Ok(a) => a,
            Err(e) => {
                row.error = Some(e.to_string());
                return self.push(row, None);
            }
        };
        let shape = Shape {
            points: self.options.points,
            harmonics: self.options.harmonics,
            error_target_deg: self.options.error_target_deg,
        };
        let clip::Reduced {
            mut row,
            data,
            cycles,
        } = clip::reduce(name, group.clone(), &analysis, shape);
        match &group {
            Some(g) => {
                let sums = self.groups.entry(g.clone()).or_default();
                sums.clips.push(self.rows.len());
                for (signal, curves) in cycles {
                    if curves.is_empty() {
                        continue;
                    }
                    let (clips, running) = sums
                        .signals
                        .entry(signal)
                        .or_insert_with(|| (0, Running::new(self.options.points)));
                    *clips += 1;
                    for c in &curves {
                        running.add(c);
                    }
                }
            }
            None => row.warnings.push(
                "the group pattern does not match this name and the groups do not list it: \
                 the clip is in no group (its row and the PCA only)"
                    .to_string(),
            ),
        }
        self.push(row, Some(data))
    }

    fn push(&mut self, row: ClipRow, data: Option<ClipData>) -> &ClipRow {
        self.rows.push(row);
        self.data.push(data);
        self.rows.last().expect("a row was pushed")
    }

    /// The rows so far.
    pub fn clips(&self) -> &[ClipRow] {
        &self.rows
    }

    /// The groups' curves, the PCA, the tests between every pair of groups and the table.
    pub fn finish(self) -> StudyReport {
        let o = &self.options;
        let mut notes = Vec::new();
        for name in o.per_file.keys() {
            if !self.names.contains(name) {
                notes.push(format!(
                    "the options for \"{}\" name no file of the study",
                    crate::chains::clip(name)
                ));
            }
        }
        let points_pct = (0..o.points)
            .map(|j| 100.0 * j as f64 / (o.points - 1) as f64)
            .collect();
        let groups = self
            .groups
            .iter()
            .map(|(name, sums)| GroupSummary {
                name: name.clone(),
                clips: sums
                    .clips
                    .iter()
                    .map(|&i| self.rows[i].name.clone())
                    .collect(),
                signals: sums
                    .signals
                    .iter()
                    .map(|(signal, (clips, r))| GroupSignal {
                        name: signal.clone(),
                        clips: *clips,
                        cycles: r.count,
                        mean_deg: r.mean(),
                        sd_deg: r.sd(),
                    })
                    .collect(),
            })
            .collect();
        let pca = match self.pca() {
            Ok(p) => Some(p),
            Err(e) => {
                notes.push(format!("no principal components: {e}"));
                None
            }
        };
        let names: Vec<&String> = self.groups.keys().collect();
        let mut tests = Vec::new();
        for i in 0..names.len() {
            for j in i + 1..names.len() {
                let index = tests.len() as u64;
                tests.push(self.pair_tests(names[i], names[j], index));
            }
        }
        if names.len() < 2 {
            notes.push(format!(
                "{} group(s): the tests compare two groups or more",
                names.len()
            ));
        }
        StudyReport {
            points_pct,
            table: table::csv(&self.rows),
            clips: self.rows,
            groups,
            pca,
            tests,
            notes,
            permutations: o.permutations,
            seed: o.seed,
        }
    }

    /// The PCA of the clips that have aligned coefficients, over the signals all of them
    /// have.
    fn pca(&self) -> Result<Pca> {
        let with: Vec<(usize, &ClipData)> = self
            .data
            .iter()
            .enumerate()
            .filter_map(|(i, d)| Some((i, d.as_ref()?)))
            .filter(|(_, d)| d.signals.values().any(|s| s.coefficients_deg.is_some()))
            .collect();
        let mut common: Option<BTreeSet<&String>> = None;
        for (_, d) in &with {
            let here: BTreeSet<&String> = d
                .signals
                .iter()
                .filter(|(_, s)| s.coefficients_deg.is_some())
                .map(|(n, _)| n)
                .collect();
            common = Some(match common {
                None => here,
                Some(c) => c.intersection(&here).copied().collect(),
            });
        }
        let signals: Vec<String> = common.unwrap_or_default().into_iter().cloned().collect();
        if signals.is_empty() {
            return Err(Error::analysis(
                "no angle signal with a reference strike is common to every analysed clip",
            ));
        }
        let h = self.options.harmonics;
        let features: Vec<String> = signals
            .iter()
            .flat_map(|s| {
                (1..=h).flat_map(move |k| [format!("{s} h{k} cos"), format!("{s} h{k} sin")])
            })
            .collect();
        let rows: Vec<(String, Option<String>, Vec<f64>)> = with
            .iter()
            .map(|(i, d)| {
                let values = signals
                    .iter()
                    .flat_map(|s| d.signals[s].coefficients_deg.clone().unwrap_or_default())
                    .collect();
                (
                    self.rows[*i].name.clone(),
                    self.rows[*i].group.clone(),
                    values,
                )
            })
            .collect();
        pca::pca(&rows, &features, h, signals)
    }

    /// Every test between groups `a` and `b`; `pair` seeds them.
    fn pair_tests(&self, a: &str, b: &str, pair: u64) -> PairTests {
        let o = &self.options;
        let members = |g: &str| -> Vec<usize> {
            self.groups[g]
                .clips
                .iter()
                .copied()
                .filter(|&i| self.data[i].is_some())
                .collect()
        };
        let (in_a, in_b) = (members(a), members(b));
        let mut skipped = Vec::new();
        let signals: BTreeSet<&String> = in_a
            .iter()
            .chain(&in_b)
            .flat_map(|&i| {
                self.data[i]
                    .as_ref()
                    .into_iter()
                    .flat_map(|d| d.signals.keys())
            })
            .collect();
        // The curves: one mean curve per clip.
        let mut curves = Vec::new();
        for (k, signal) in signals.iter().enumerate() {
            let of = |clips: &[usize]| -> Vec<&[f64]> {
                clips
                    .iter()
                    .filter_map(|&i| {
                        self.data[i]
                            .as_ref()?
                            .signals
                            .get(*signal)?
                            .mean_curve
                            .as_deref()
                    })
                    .collect()
            };
            let (ca, cb) = (of(&in_a), of(&in_b));
            let seed = stats::derive_seed(o.seed, &[pair, 0, k as u64]);
            match cluster::cluster_test(&ca, &cb, o.cluster_alpha, o.permutations, seed) {
                Ok(test) => curves.push(CurveTest {
                    signal: (*signal).clone(),
                    p_holm: test.clusters.iter().map(|c| c.p).collect(),
                    test,
                }),
                Err(e) => skipped.push(format!("{signal} curve: {e}")),
            }
        }
        let all_p: Vec<f64> = curves.iter().flat_map(|c| c.p_holm.clone()).collect();
        let mut adjusted = stats::holm(&all_p).into_iter();
        for c in &mut curves {
            for p in &mut c.p_holm {
                *p = adjusted.next().unwrap_or(f64::NAN);
            }
        }
        // The amplitudes.
        let mut amplitudes = Vec::new();
        for signal in &signals {
            for h in 1..=o.harmonics {
                let of = |clips: &[usize]| -> Vec<f64> {
                    clips
                        .iter()
                        .filter_map(|&i| {
                            let s = self.data[i].as_ref()?.signals.get(*signal)?;
                            s.amplitudes_deg.get(h - 1).copied()
                        })
                        .collect()
                };
                let measure = format!("{signal} h{h} amplitude_deg");
                let seed = stats::derive_seed(o.seed, &[pair, 1, amplitudes.len() as u64]);
                match stats::mean_difference_test(&of(&in_a), &of(&in_b), o.permutations, seed) {
                    Ok(test) => amplitudes.push(MeasureTest {
                        measure,
                        signal: Some((*signal).clone()),
                        harmonic: Some(h),
                        p_holm: test.p,
                        test,
                    }),
                    Err(e) => skipped.push(format!("{measure}: {e}")),
                }
            }
        }
        adjust(&mut amplitudes);
        // Stride duration and duty factors.
        let mut scalars = Vec::new();
        for (k, (measure, get)) in table::scalar_measures().into_iter().enumerate() {
            let of = |clips: &[usize]| -> Vec<f64> {
                clips.iter().filter_map(|&i| get(&self.rows[i])).collect()
            };
            let seed = stats::derive_seed(o.seed, &[pair, 2, k as u64]);
            match stats::mean_difference_test(&of(&in_a), &of(&in_b), o.permutations, seed) {
                Ok(test) => scalars.push(MeasureTest {
                    measure: measure.to_string(),
                    signal: None,
                    harmonic: None,
                    p_holm: test.p,
                    test,
                }),
                Err(e) => skipped.push(format!("{measure}: {e}")),
            }
        }
        adjust(&mut scalars);
        PairTests {
            group_a: a.to_string(),
            group_b: b.to_string(),
            curves,
            amplitudes,
            scalars,
            skipped,
        }
    }
}

/// Holm over a family of tests, in place.
fn adjust(family: &mut [MeasureTest]) {
    let p: Vec<f64> = family.iter().map(|t| t.test.p).collect();
    for (t, q) in family.iter_mut().zip(stats::holm(&p)) {
        t.p_holm = q;
    }
}

/// Runs a study over `files` (`(name, text)` pairs, taken one at a time: an iterator that
/// reads each file as it is asked for keeps one text in memory at once).
///
/// # Errors
///
/// What [`Study::new`] refuses; a file that fails is a row with its error, not an error.
pub fn run<I, N, T>(files: I, options: &StudyOptions) -> Result<StudyReport>
where
    I: IntoIterator<Item = (N, T)>,
    N: AsRef<str>,
    T: AsRef<str>,
{
    let mut study = Study::new(options.clone())?;
    for (name, text) in files {
        study.add(name.as_ref(), text.as_ref());
    }
    Ok(study.finish())
}
