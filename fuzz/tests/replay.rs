//! Every committed fuzz corpus (`fuzz/corpora/<target>/`) and the bad-input catalogue
//! (`tests/fixtures/bad/`, the committed part of `fuzz/run.sh`'s seeds) replayed through each
//! fuzz target's body on stable Rust, one test per target: a corpus input that panics today
//! (a fixed crash come back, or a changed check) fails the test and names the file.
//!
//! `cargo xtask test` runs it (`cargo test --no-default-features` in `fuzz/`, no libFuzzer).
//! The corpora are what the recorded fuzz runs found interesting (docs/robustness.md), so
//! this keeps their coverage in every test run without a nightly toolchain.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use gaitwave_fuzz::{Target, TARGETS};

/// The fuzz crate's folder.
fn fuzz_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The repository root.
fn repo_dir() -> &'static Path {
    fuzz_dir().parent().expect("fuzz/ sits in the repository")
}

/// `path` relative to the repository root, for the log.
fn shown(path: &Path) -> String {
    path.strip_prefix(repo_dir())
        .unwrap_or(path)
        .display()
        .to_string()
}

/// The files of `dir`, sorted (so the log and a failure read the same on every machine).
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|entry| entry.expect("a readable folder entry").path())
        .filter(|p| p.is_file())
        .collect();
    out.sort();
    out
}

/// The target named `name`.
fn target(name: &str) -> &'static Target {
    TARGETS
        .iter()
        .find(|t| t.name == name)
        .unwrap_or_else(|| panic!("no fuzz target {name}"))
}

/// A synthetic signals file (the one `fuzz/run.sh` seeds `model_json` from, its angles named
/// for the front left leg so that the default rig has a leg): two joint angles and a root
/// translation over four 24-frame strides at 24 fps.
fn synthetic_csv() -> String {
    let mut rows = vec!["frame,fl_knee_deg,fl_fetlock_deg,root_y_px".to_string()];
    for f in 0..96 {
        let p = std::f64::consts::TAU * f64::from(f) / 24.0;
        rows.push(format!(
            "{f},{:.3},{:.3},{:.3}",
            160.0 + 20.0 * p.cos(),
            140.0 + 9.0 * (2.0 * p).sin(),
            4.0 * (p + 1.0).cos()
        ));
    }
    rows.join("\n") + "\n"
}

/// Inputs made here for the targets that read links or model JSON: the synthetic clip's
/// model as a link of both formats (`link_decoder`, `link_show`) and as JSON (`model_json`,
/// at K = 3 and 40), what `fuzz/run.sh` seeds them with less the horse clip. The committed
/// corpora hold no link that opens (every input sharing 24 bytes with a horse clip's link
/// was taken out, `corpora/README.md`), so without these the replay of the link targets
/// would reach the decoder's refusals only.
fn made_inputs(name: &str) -> Vec<(String, Vec<u8>)> {
    use gaitwave::settings::{Options, Settings};
    let analysed = |k: Option<f64>| {
        let options = Options {
            fps: Some(24.0),
            components: k,
            ..Options::default()
        };
        let settings = Settings::from_options(&options).expect("valid options");
        let mut session = gaitwave_web::Session::new();
        session
            .load(synthetic_csv(), &settings)
            .expect("the synthetic clip analyses");
        session
    };
    match name {
        "link_decoder" | "link_show" => {
            let session = analysed(None);
            let model = session.model().expect("a model").clone();
            // A signals file has no segment lengths: the rig a link of the model alone gets.
            let rig = gaitwave::rig::defaults::default_rig(&model).expect("a leg's angles");
            let links = [
                ("link of format 1", gaitwave::link::encode(&model)),
                (
                    "link of format 2",
                    gaitwave::link::encode_walk(&model, &rig),
                ),
            ];
            links
                .into_iter()
                .map(|(what, link)| {
                    let link = link.expect("the synthetic model encodes");
                    // So the target does open it, past every refusal.
                    assert!(gaitwave::link::decode_walk(&link).is_ok(), "{what}");
                    (format!("the synthetic clip's {what}"), link.into_bytes())
                })
                .collect()
        }
        "model_json" => [3.0, 40.0]
            .into_iter()
            .map(|k| {
                let session = analysed(Some(k));
                let json = gaitwave::export::json::to_json(session.model().expect("a model"));
                assert!(gaitwave::export::json::from_json(&json).is_ok());
                (
                    format!("the synthetic clip's model JSON, K = {k}"),
                    json.into_bytes(),
                )
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// Runs every input of `name`'s corpus (required unless `corpus_committed` is false), of the
/// bad-input catalogue and [`made_inputs`] through the target; fails naming each input that
/// panicked.
fn replay(name: &str, corpus_committed: bool) {
    let target = target(name);
    let corpus = fuzz_dir().join("corpora").join(name);
    let mut paths = Vec::new();
    if corpus_committed {
        paths = files(&corpus);
        // An emptied or misnamed corpus would replay nothing and pass.
        assert!(!paths.is_empty(), "{} holds no input", shown(&corpus));
    } else {
        assert!(
            !corpus.exists(),
            "{} is committed now: replay it (corpus_committed = true)",
            shown(&corpus)
        );
    }
    let corpus_inputs = paths.len();
    let catalogue = files(&repo_dir().join("tests/fixtures/bad"));
    let catalogue_inputs = catalogue.len();
    paths.extend(catalogue);
    let mut inputs: Vec<(String, Vec<u8>)> = paths
        .iter()
        .map(|p| {
            let data = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", shown(p)));
            (shown(p), data)
        })
        .collect();
    let made = made_inputs(name);
    let made_count = made.len();
    inputs.extend(made);

    let started = Instant::now();
    let (mut ran, mut rejected, mut panicked) = (0, 0, Vec::new());
    let mut slowest = (Duration::ZERO, String::new());
    for (label, data) in &inputs {
        let one = Instant::now();
        // The panic hook has already printed the message; the input is what the log needs.
        match std::panic::catch_unwind(|| (target.run)(data)) {
            Ok(true) => ran += 1,
            Ok(false) => rejected += 1,
            Err(_) => panicked.push(label.clone()),
        }
        if one.elapsed() > slowest.0 {
            slowest = (one.elapsed(), label.clone());
        }
    }
    println!(
        "{name}: {} inputs ({corpus_inputs} from corpora/{name}/, {catalogue_inputs} from \
         tests/fixtures/bad/, {made_count} made here) in {:.2} s: {ran} ran, {rejected} too \
         short for the target's input (skipped as libFuzzer skips them), {} panicked; \
         slowest {} in {:.0} ms",
        inputs.len(),
        started.elapsed().as_secs_f64(),
        panicked.len(),
        slowest.1,
        slowest.0.as_secs_f64() * 1000.0,
    );
    assert!(
        panicked.is_empty(),
        "{name}: {} inputs panicked (messages above; rerun a file with `cargo +nightly fuzz run \
         {name} <file>`):\n{}",
        panicked.len(),
        panicked.join("\n")
    );
    // Most inputs must reach the body: a change of the input type that made the corpus
    // undecodable would otherwise replay nothing and pass.
    assert!(
        rejected * 10 <= inputs.len(),
        "{name}: {rejected} of {} inputs are no input of the target",
        inputs.len()
    );
}

#[test]
fn analyze_corpus() {
    replay("analyze", true);
}

#[test]
fn csv_reader_corpus() {
    replay("csv_reader", true);
}

#[test]
fn exports_corpus() {
    replay("exports", true);
}

#[test]
fn link_decoder_corpus() {
    replay("link_decoder", true);
}

#[test]
fn link_show_corpus() {
    replay("link_show", true);
}

/// `model_json`'s corpus is not committed (docs/robustness.md): the catalogue and the
/// synthetic model's JSON.
#[test]
fn model_json_catalogue() {
    replay("model_json", false);
}

/// Every `[[bin]]` of `Cargo.toml` and every folder of `corpora/` is a target replayed here.
#[test]
fn every_target_and_corpus_is_replayed() {
    let names: Vec<&str> = TARGETS.iter().map(|t| t.name).collect();
    let manifest = std::fs::read_to_string(fuzz_dir().join("Cargo.toml")).unwrap();
    let mut bins: Vec<&str> = manifest
        .split("[[bin]]")
        .skip(1)
        .map(|section| {
            section
                .lines()
                .find_map(|l| l.trim().strip_prefix("name = \""))
                .and_then(|l| l.strip_suffix('"'))
                .expect("a [[bin]] has a name")
        })
        .collect();
    bins.sort_unstable();
    assert_eq!(bins, names, "the [[bin]]s of fuzz/Cargo.toml");
    for entry in std::fs::read_dir(fuzz_dir().join("corpora")).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            let name = path.file_name().unwrap().to_str().unwrap();
            assert!(
                names.contains(&name),
                "corpora/{name}/ belongs to no target"
            );
        }
    }
}
