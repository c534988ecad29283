//! The whole pipeline (`gaitwave::pipeline::Pipeline::analyze`) on generated files and
//! options. The input bytes drive a small generator of CSV files in every layout (signals,
//! positions, DeepLabCut with likelihoods, SLEAP), mostly periodic so that the later stages
//! run, with corrupt cells, ragged rows and odd options; or, for one input in eight, the bytes
//! are the file's text itself (so the seed corpus's real files reach the pipeline too).
//! `samples` stays at most 1024 to keep executions fast. Each run must end in an analysis or
//! an error, never a panic, and an analysis must hold only finite numbers.

use gaitwave::pipeline::Pipeline;
use gaitwave::settings::Settings;

use crate::generate::Input;

/// Decodes `data` as the `analyze` target's input and checks it; `false` when the bytes are
/// not an input (libFuzzer's reject).
pub fn run(data: &[u8]) -> bool {
    crate::decode(data).map(check).is_some()
}

/// The target's body: one analysis of `input`, or an error, never a panic.
///
/// # Panics
///
/// When the analysis holds a number that is not finite, or a model that fails validation
/// (what the fuzzer reports).
pub fn check(input: Input) {
    let Ok(settings) = Settings::from_options(&input.options) else {
        return;
    };
    let mut pipeline = Pipeline::new();
    if let Ok(a) = pipeline.analyze(&input.text, &settings) {
        assert!(a.fps.is_finite() && a.fps > 0.0);
        for s in &a.model.signals {
            assert!(s.bias.is_finite(), "{}: bias {}", s.id.name, s.bias);
            assert!(s.amplitude.iter().all(|v| v.is_finite()), "{}", s.id.name);
            assert!(s.phase.iter().all(|v| v.is_finite()), "{}", s.id.name);
        }
        for sa in &a.signals {
            assert!(sa.error.rms.is_finite(), "{}", sa.signal.id.name);
            assert!(sa.clip_error.rms.is_finite(), "{}", sa.signal.id.name);
        }
        assert!(a.model.validate().is_ok(), "{:?}", a.model.validate());
        // The JS summary serialises.
        let _ = gaitwave_web::summary(&a);
    }
}
