//! Text across the boundary: a file's text from JS into Rust by the browser's encoder, and
//! the canvas's own text measure for the charts' captions and legends.

use js_sys::JsString;
use wasm_bindgen::prelude::*;

use super::JsResult;
use gaitwave::parse::MAX_TEXT_BYTES;

#[wasm_bindgen(module = "/js/text.js")]
extern "C" {
    /// `TextEncoder.encodeInto` of `text` from UTF-16 unit `start` into `capacity` bytes of
    /// wasm memory at `ptr`; writes the units read and the bytes written to `progress[0..2]`.
    fn encode_utf8(
        text: &JsString,
        start: u32,
        memory: &JsValue,
        ptr: *mut u8,
        capacity: usize,
        progress: *mut u32,
    );
    /// True where plotters can size text in the page: a global `document` with a `body` (not
    /// in Node or a worker, where its `<span>` measure would trap).
    pub(crate) fn has_dom() -> bool;
}

/// The file's text from JS: a string, refused before it is copied into wasm memory when it
/// has more UTF-16 units than the parser's byte limit (it then has at least as many bytes).
/// Anything else is refused by its `typeof` (`got number`), never converted.
pub fn text_from_js(text: &JsValue) -> JsResult<String> {
    let Some(s) = text.dyn_ref::<JsString>() else {
        let kind = if text.is_null() {
            "null".to_string()
        } else {
            text.js_typeof().as_string().unwrap_or_default()
        };
        return Err(JsError::new(&format!(
            "text: must be the file's text as a string, got {kind}"
        )));
    };
    let units = usize::try_from(s.length()).unwrap_or(usize::MAX);
    if units > MAX_TEXT_BYTES {
        return Err(gaitwave::Error::layout(format!(
            "the file is {units} characters; the limit is {MAX_TEXT_BYTES} bytes (64 MiB)"
        ))
        .into());
    }
    Ok(utf8_from_js(s, units))
}

/// The UTF-8 bytes of a JS string of `units` UTF-16 units, by the browser's native encoder.
/// wasm-bindgen's own string passing copies ASCII in a JavaScript loop, which took 4 ns per
/// character (0.48 ms of a 115 KB clip) in Node; `encodeInto` takes a fraction of that. The
/// buffer starts at one byte per unit (an ASCII file fits at once) and grows only by what the
/// rest can need, so a large file with a few accented names is not given three times its size.
pub(crate) fn utf8_from_js(text: &JsString, units: usize) -> String {
    let memory = wasm_bindgen::memory();
    let mut bytes: Vec<u8> = Vec::with_capacity(units);
    let mut read = 0usize;
    let mut progress = [0u32; 2];
    while read < units {
        let spare = bytes.capacity() - bytes.len();
        // SAFETY: `spare` bytes after `len` are allocated; the encoder writes at most that
        // many, and says how many, before `set_len` exposes them.
        encode_utf8(
            text,
            u32::try_from(read).unwrap_or(u32::MAX),
            &memory,
            unsafe { bytes.as_mut_ptr().add(bytes.len()) },
            spare,
            progress.as_mut_ptr(),
        );
        let (r, w) = (progress[0] as usize, progress[1] as usize);
        unsafe { bytes.set_len(bytes.len() + w.min(spare)) };
        read += r;
        if r == 0 && spare >= 4 {
            // Room for any character and none read: nothing more will come.
            break;
        }
        // Every UTF-16 unit takes at most 3 bytes; make room for the next million units.
        bytes.reserve(3 * (units - read).min(1 << 20));
    }
    // The encoder writes well-formed UTF-8 (a lone surrogate becomes U+FFFD).
    String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// The charts' text measure on a canvas (see
/// [`DrawContext::with_text_measure`](gaitwave::plot::context::DrawContext::with_text_measure)).
pub(crate) struct CanvasText {
    context: web_sys::CanvasRenderingContext2d,
}

impl CanvasText {
    /// The measure of a canvas's 2-D context (the one plotters' backend draws with).
    pub(crate) fn of(canvas: &web_sys::HtmlCanvasElement) -> JsResult<CanvasText> {
        let context = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .ok_or_else(|| JsError::new("canvas: no 2-D context"))?
            .unchecked_into();
        Ok(CanvasText { context })
    }
}

impl gaitwave::plot::text::TextMeasure for CanvasText {
    /// `measureText`'s width as the page lays it out ([`gaitwave::plot::text::layout_width_px`]).
    fn width_px(&self, font: &str, text: &str) -> Option<u32> {
        self.context.set_font(font);
        let metrics = self.context.measure_text(text).ok()?;
        gaitwave::plot::text::layout_width_px(metrics.width())
    }
}
