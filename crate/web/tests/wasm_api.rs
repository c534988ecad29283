//! The JS API, run as wasm in Node by wasm-bindgen-test: results, shapes and error paths.
#![cfg(target_arch = "wasm32")]

use gaitwave_web::wasm::{analyze, simd_enabled, synthesize};
use js_sys::{Array, Error as JsErr, Float64Array, JsString, Object, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

const JONES: &str = gaitwave_fixtures::JONES;

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).expect("property")
}

fn opts(json: &str) -> JsValue {
    JSON::parse(json).expect("valid JSON")
}

/// The message of a thrown JS `Error` (and proof that it is one, not a trap).
fn error_message(r: Result<JsValue, wasm_bindgen::JsError>) -> String {
    let e: JsValue = match r {
        Ok(_) => panic!("must throw, but returned a result"),
        Err(e) => e.into(),
    };
    let e: JsErr = e.dyn_into().expect("a JS Error");
    String::from(e.message())
}

#[wasm_bindgen_test]
fn built_with_simd128() {
    assert!(
        simd_enabled(),
        "the wasm build lost +simd128 (is RUSTFLAGS set?)"
    );
}

#[wasm_bindgen_test]
fn analyze_jones_returns_the_documented_shape() {
    let a = analyze(JONES.into(), opts(r#"{"fps": 15}"#)).expect("analysis");
    assert_eq!(get(&a, "fps").as_f64(), Some(15.0));
    assert_eq!(get(&a, "frames").as_f64(), Some(128.0));
    assert_eq!(get(&a, "strideFrames").as_f64(), Some(24.0));
    let signals: Array = get(&a, "signals").dyn_into().unwrap();
    // 4 legs x (3 angles + x + y), and the neck and head's 2 angles.
    assert_eq!(signals.length(), 22);
    let s0 = signals.get(0);
    assert_eq!(
        get(&s0, "name").as_string().unwrap(),
        "front-left.Withers.angle"
    );
    assert_eq!(get(&s0, "kind").as_string().unwrap(), "angle");
    assert_eq!(get(&s0, "unit").as_string().unwrap(), "deg");
    assert_eq!(get(&s0, "leg").as_string().unwrap(), "front-left");
    let amp: Array = get(&s0, "amplitude").dyn_into().unwrap();
    let phase: Array = get(&s0, "phase").dyn_into().unwrap();
    assert_eq!((amp.length(), phase.length()), (251, 251));
    let raw: Array = get(&s0, "raw").dyn_into().unwrap();
    assert_eq!(raw.length(), 128);
    assert!(get(&s0, "rmsError").as_f64().unwrap() < 0.5);
    let legs: Array = get(&a, "legs").dyn_into().unwrap();
    assert_eq!(legs.length(), 4);
    let warnings: Array = get(&a, "warnings").dyn_into().unwrap();
    assert!(warnings.length() > 0);
    // The model is plain data: it survives JSON.
    let model = get(&a, "model");
    let text: String = JSON::stringify(&model).unwrap().into();
    assert!(
        text.contains("\"strideFrames\":24"),
        "{}",
        &text[..200.min(text.len())]
    );
}

#[wasm_bindgen_test]
fn synthesize_reproduces_the_stride_at_its_frames() {
    let a = analyze(JONES.into(), opts(r#"{"fps": 15}"#)).unwrap();
    let model = JSON::parse(&String::from(JSON::stringify(&get(&a, "model")).unwrap())).unwrap();
    let signals: Array = get(&a, "signals").dyn_into().unwrap();
    let s0 = signals.get(0);
    let start = get(&s0, "startFrame").as_f64().unwrap();
    let raw: Vec<f64> = get(&s0, "raw")
        .dyn_into::<Array>()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let times: Vec<f64> = (0..24).map(|i| (start + i as f64) / 15.0).collect();
    let out = synthesize(model, Float64Array::from(&times[..]).into()).expect("synthesis");
    assert_eq!(
        out.length(),
        22,
        "both sides tracked: no twins (and the head has none)"
    );
    let values: Float64Array = get(&out.get(0), "values").dyn_into().unwrap();
    let values = values.to_vec();
    for (i, v) in values.iter().enumerate() {
        let want = raw[start as usize + i];
        assert!(
            (v - want).abs() < 0.5,
            "frame {}: {v} vs {want}",
            start as usize + i
        );
    }
}

#[wasm_bindgen_test]
fn one_sided_files_get_half_stride_twins() {
    let text = "frame,shoulder_x,shoulder_y,knee_x,knee_y,front_hoof_x,front_hoof_y\n".to_string()
        + &(0..60)
            .map(|f| {
                let a = (f as f64 * std::f64::consts::TAU / 20.0).sin();
                format!(
                    "{f},{},{},{},{},{},{}\n",
                    100.0 + f as f64,
                    50.0,
                    100.0 + f as f64 + 10.0 * a,
                    80.0,
                    100.0 + f as f64 + 25.0 * a,
                    110.0 - 5.0 * a
                )
            })
            .collect::<String>();
    let a = analyze(text.as_str().into(), opts(r#"{"fps": 20, "chains": [{"leg": "front-left", "points": ["shoulder", "knee", "front_hoof"]}]}"#))
        .expect("analysis");
    assert_eq!(get(&a, "strideFrames").as_f64(), Some(20.0));
    let out = synthesize(
        get(&a, "model"),
        Float64Array::from(&[0.0, 0.25, 0.5][..]).into(),
    )
    .unwrap();
    let twins = out
        .iter()
        .filter(|s| get(s, "twin").as_bool() == Some(true))
        .count();
    assert_eq!(twins, 4, "one twin per signal of the tracked leg");
    let legs: Array = get(&a, "legs").dyn_into().unwrap();
    assert_eq!(get(&legs.get(1), "measured").as_bool(), Some(false));
}

#[wasm_bindgen_test]
fn bad_input_throws_errors_and_the_module_keeps_working() {
    let msg = error_message(analyze("".into(), JsValue::UNDEFINED));
    assert!(!msg.is_empty());
    let msg = error_message(analyze(
        "frame,a_x,a_y\n0,1,abc\n".into(),
        JsValue::UNDEFINED,
    ));
    assert!(msg.contains("line 2"), "{msg}");
    let msg = error_message(analyze(JONES.into(), opts(r#"{"fps": -3}"#)));
    assert!(msg.contains("fps"), "{msg}");
    let msg = error_message(analyze(JONES.into(), opts(r#"{"fps": "fast"}"#)));
    assert!(msg.starts_with("options:"), "{msg}");
    let msg = error_message(analyze(JONES.into(), opts(r#"{"fsp": 15}"#)));
    assert!(msg.contains("fsp"), "{msg}");
    let msg = error_message(analyze(JONES.into(), JsString::from("15").into()));
    assert!(msg.contains("options"), "{msg}");
    let msg = error_message(analyze(
        JONES.into(),
        opts(r#"{"chains": [{"leg": "front-left", "points": ["Withers", "Nope"]}]}"#),
    ));
    assert!(msg.contains("\"Nope\""), "{msg}");
    let bad_model = Object::new().into();
    assert!(synthesize(bad_model, Float64Array::from(&[0.0][..]).into()).is_err());
    // The next valid call works.
    let a = analyze(JONES.into(), opts(r#"{"fps": 15}"#)).expect("still working");
    assert_eq!(get(&a, "strideFrames").as_f64(), Some(24.0));
}

#[wasm_bindgen_test]
fn charts_lists_every_chart_a_session_draws() {
    let list: Array = gaitwave_web::wasm::charts()
        .expect("a list")
        .dyn_into()
        .expect("an array");
    let names: Vec<String> = list
        .iter()
        .map(|c| get(&c, "name").as_string().expect("a name"))
        .collect();
    assert_eq!(
        names,
        [
            "raw",
            "rawCompact",
            "extension",
            "upsampled",
            "amplitude",
            "phase",
            "series",
            "footfall"
        ]
    );
    let first = list.get(0);
    assert_eq!(get(&first, "needsFile").as_bool(), Some(true));
    assert_eq!(get(&first, "stage").as_f64(), Some(1.0));
    assert_eq!(get(&list.get(4), "needsFile").as_bool(), Some(false));
    assert!(get(&first, "title").as_string().is_some());
    // The footfall diagram reads the file's gait events: a model alone has none.
    assert_eq!(get(&list.get(7), "needsFile").as_bool(), Some(true));
}
