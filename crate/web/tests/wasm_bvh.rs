//! `exportBvh`, the JS function, as wasm in Node: the same text as the core's writer, and bad
//! input refused with a message (moved here from the core's BVH tests, which the core's
//! crate cannot run: it has no JS shell).
#![cfg(target_arch = "wasm32")]

use gaitwave::export::bvh::{to_bvh, BvhOptions};
use gaitwave::pipeline::analyze;
use gaitwave::settings::{Options, Settings};
use gaitwave_web::wasm::share::export_bvh;
use js_sys::{Error as JsErr, JSON};
use serde::Serialize;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

const JONES: &str = gaitwave_fixtures::JONES;

fn js<T: Serialize>(v: &T) -> JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

fn message(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    String::from(v.dyn_into::<JsErr>().unwrap().message())
}

#[wasm_bindgen_test]
fn export_bvh_matches_the_native_writer_and_refuses_bad_input() {
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    let a = analyze(JONES, &settings).unwrap();
    let rig = a.rig.clone().unwrap();
    let (model, rig_js) = (js(&a.model), js(&rig));
    let text = export_bvh(
        model.clone(),
        rig_js.clone(),
        JSON::parse(r#"{ "fps": 15, "frames": 30, "inPlace": true }"#).unwrap(),
    )
    .unwrap();
    let native = to_bvh(
        &a.model,
        &rig,
        &BvhOptions {
            fps: Some(15.0),
            frames: Some(30),
            in_place: true,
            scale: None,
        },
    )
    .unwrap();
    assert_eq!(text, native);
    let default = export_bvh(model.clone(), rig_js.clone(), JsValue::UNDEFINED).unwrap();
    assert!(default.contains(&format!("\nFrames: {}\n", a.model.stride_frames)));

    let bad = |rig: JsValue, options: &str| {
        message(export_bvh(model.clone(), rig, JSON::parse(options).unwrap()).expect_err("refused"))
    };
    assert!(bad(rig_js.clone(), r#"{ "frame": 3 }"#).contains("unknown option \"frame\""));
    assert!(bad(rig_js.clone(), r#"{ "fps": 0 }"#).contains("fps"));
    assert!(bad(rig_js.clone(), r#"{ "frames": 2.5 }"#).contains("options"));
    assert!(bad(rig_js.clone(), "[1]").contains("options"));
    assert!(bad(JsValue::from(3), "{}").contains("rig"));
    assert!(bad(JSON::parse(r#"{ "legs": 1 }"#).unwrap(), "{}").contains("rig"));
}
