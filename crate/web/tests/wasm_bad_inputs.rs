//! The bad-input catalogue through the JS API as wasm in Node (wasm-bindgen-test): every
//! file, bad option and wrong-typed argument throws a JS `Error` (not a trap) whose message
//! says what and where, and the next valid call works. The expected parts are those of
//! `tests/fixtures/bad/README.md` (checked against it by `bad_inputs.rs`).
#![cfg(target_arch = "wasm32")]

use gaitwave_web::wasm::{analyze, describe};
use js_sys::{Error as JsErr, JsString, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

const JONES: &str = gaitwave_fixtures::JONES;

macro_rules! bad {
    ($name:literal, $expected:literal) => {
        (
            $name,
            include_bytes!(concat!("../../../tests/fixtures/bad/", $name)) as &[u8],
            $expected,
        )
    };
}

/// A selection of the catalogue (the text ones, read as a browser would).
const FILES: &[(&str, &[u8], &str)] = &[
    bad!("empty.csv", "the file is empty"),
    bad!(
        "binary.bin",
        "line 2: the file contains the control character U+001A"
    ),
    bad!(
        "utf16le_bom.csv",
        "line 1: the file contains NUL characters"
    ),
    bad!("json.csv", "looks like JSON, XML or HTML"),
    bad!("header_only_dlc.csv", "header but no data rows"),
    bad!("one_frame.csv", "only 1 usable frame(s)"),
    bad!(
        "ragged_long_row.csv",
        "line 11: the row has 17 fields but the header has 15"
    ),
    bad!(
        "sleap_ragged.csv",
        "line 3: the row has 8 fields but the header has 6"
    ),
    bad!(
        "non_numeric.csv",
        "line 26, column 2: not a number: \"abc\" (column \"Withers_x\")"
    ),
    bad!(
        "inf_cells.csv",
        "line 8, column 15: not a finite number: \"inf\""
    ),
    bad!(
        "overflow_1e309.csv",
        "line 4, column 3: not a finite number: \"1e309\""
    ),
    bad!(
        "coords_1e153.csv",
        "line 2, column 2: a number too large (at most 1e100 in size): \"1.8e+153\""
    ),
    bad!(
        "coords_times_1e200.csv",
        "line 2, column 2: a number too large (at most 1e100 in size): \"1.8e+203\""
    ),
    bad!("nan_everywhere.csv", "above the likelihood cut-off"),
    bad!(
        "duplicate_columns.csv",
        "line 1, column 16: the column name \"Withers_x\" appears twice"
    ),
    bad!(
        "dlc_truncated_header.csv",
        "line 2, column 1: a DeepLabCut file"
    ),
    bad!("dlc_low_likelihood.csv", "above the likelihood cut-off 0.6"),
    bad!("short_clip.csv", "no clear stride"),
    bad!("noise.csv", "no clear stride"),
    bad!("constant.csv", "no stride found"),
    bad!("long_point_name.csv", "fit no preset"),
    bad!("unclosed_quote.csv", "line 13, column 2: not a number"),
];

fn opts(json: &str) -> JsValue {
    JSON::parse(json).expect("valid JSON")
}

/// The message of a thrown JS `Error` (and proof that it is one, not a trap).
fn message(r: Result<JsValue, wasm_bindgen::JsError>, case: &str) -> String {
    let e: JsValue = match r {
        Ok(_) => panic!("{case}: must throw, but returned a result"),
        Err(e) => e.into(),
    };
    let e: JsErr = e.dyn_into().expect("a JS Error");
    String::from(e.message())
}

fn still_works() {
    let a = analyze(JONES.into(), opts(r#"{"fps": 15}"#)).expect("the next valid call works");
    let l = Reflect::get(&a, &"strideFrames".into()).unwrap();
    assert_eq!(l.as_f64(), Some(24.0));
}

#[wasm_bindgen_test]
fn catalogue_files_throw_their_message() {
    for (name, bytes, expected) in FILES {
        let text = String::from_utf8_lossy(bytes).into_owned();
        let m = message(analyze(text.into(), JsValue::UNDEFINED), name);
        assert!(m.contains(expected), "{name}: {m}");
        assert!(m.len() < 700, "{name}: {m}");
        still_works();
    }
}

#[wasm_bindgen_test]
fn bad_and_wrong_typed_options_name_the_option() {
    let cases = [
        (
            r#"{"fps": 0}"#,
            "setting fps: must be a frame rate of at least 0.001",
        ),
        (r#"{"fps": -15}"#, "setting fps:"),
        (r#"{"fps": 1e9}"#, "at most 10000 frames per second"),
        (
            r#"{"fps": "15"}"#,
            "options: fps: invalid type: string \"15\"",
        ),
        (r#"{"fps": true}"#, "options: fps: invalid type: boolean"),
        (r#"{"fps": [15]}"#, "options: fps: invalid type"),
        (r#"{"samples": "lots"}"#, "options: samples: invalid type"),
        (
            r#"{"chains": "Withers"}"#,
            "options: chains: must be an array",
        ),
        (
            r#"{"chains": [{"leg": "front-middle", "points": ["Withers", "LeftKnee"]}]}"#,
            "options: chains: unknown variant `front-middle`",
        ),
        (
            r#"{"chains": [{"leg": "front-left", "points": ["Withers", "Nope"]}]}"#,
            "track \"Nope\": is named in the chain of leg front-left",
        ),
        (
            r#"{"thesisExact": "yes"}"#,
            "options: thesisExact: invalid type",
        ),
        (r#"{"startFrame": "late"}"#, "options: startFrame:"),
        (r#"{"fsp": 15}"#, "options: unknown option \"fsp\""),
        ("42", "options: must be an object"),
        ("[15]", "options: must be an object"),
        (r#""fps""#, "options: must be an object"),
    ];
    for (json, expected) in cases {
        let m = message(analyze(JONES.into(), opts(json)), json);
        assert!(m.contains(expected), "{json}: {m}");
        still_works();
    }
    // NaN cannot be written in JSON.
    let o = opts("{}");
    Reflect::set(&o, &"fps".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    assert!(message(analyze(JONES.into(), o), "NaN").contains("setting fps:"));
}

#[wasm_bindgen_test]
fn a_text_that_is_no_string_is_refused() {
    for (text, kind) in [
        (JsValue::from_f64(42.0), "number"),
        (JsValue::NULL, "null"),
        (JsValue::UNDEFINED, "undefined"),
        (opts(r#"{"text": "a,b"}"#), "object"),
    ] {
        let m = message(analyze(text.clone(), JsValue::UNDEFINED), kind);
        assert!(
            m.contains(&format!(
                "text: must be the file's text as a string, got {kind}"
            )),
            "{m}"
        );
        let m = message(describe(text, JsValue::UNDEFINED), kind);
        assert!(m.contains("text: must be"), "{m}");
        still_works();
    }
}

#[wasm_bindgen_test]
fn a_200_mb_text_is_refused_before_it_is_copied() {
    // Built in JS and never copied into wasm memory: the check reads its length only.
    let row: JsString = "12,1500.5,480.25,1490.5,590.75\n".into();
    let big = row.repeat(200 * 1024 * 1024 / 31 + 1);
    let m = message(analyze(big.clone().into(), JsValue::UNDEFINED), "200 MB");
    assert!(m.contains("the limit is 67108864 bytes (64 MiB)"), "{m}");
    assert!(message(describe(big.into(), JsValue::UNDEFINED), "200 MB").contains("64 MiB"));
    still_works();
}
