//! One drawing backend type for the page's canvases and its SVG exports.
//!
//! Every chart is generic over plotters' `DrawingBackend`, so each backend type used here
//! compiles every chart, its mesh, legend and caption code once more. [`Backend`] hands each
//! call to the canvas or to the SVG writer, so the charts are compiled once in the wasm module
//! (issue 7's size target); natively the charts stay generic and tests draw them to SVG
//! directly.

use plotters::prelude::SVGBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;

/// A canvas of the page or an SVG document being written.
pub(crate) enum Backend<'a> {
    /// A 2-D canvas context.
    Canvas(CanvasBackend),
    /// SVG text written into a string.
    Svg(SVGBackend<'a>),
}

impl Backend<'_> {
    /// The 2-D context of `canvas`, or an error for a canvas that has none.
    pub(crate) fn canvas(
        canvas: web_sys::HtmlCanvasElement,
    ) -> Result<Self, wasm_bindgen::JsError> {
        CanvasBackend::with_canvas_object(canvas)
            .map(Backend::Canvas)
            .ok_or_else(|| wasm_bindgen::JsError::new("canvas: no 2-D context"))
    }
}

/// A failure of either backend, as its message.
#[derive(Debug)]
pub(crate) struct BackendError(String);

impl std::fmt::Display for BackendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BackendError {}

/// The inner backend's error with its message kept.
fn lift<E: std::error::Error + Send + Sync>(
    e: DrawingErrorKind<E>,
) -> DrawingErrorKind<BackendError> {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(BackendError(e.to_string()))
        }
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// The `DrawingBackend` methods that hand the call to whichever backend this is, lifting its
/// error: `fn name<generics>(args) -> output;` for each.
macro_rules! forward {
    ($(fn $name:ident $(<$($g:ident: $bound:path),*>)? ($($arg:ident: $ty:ty),*) -> $out:ty;)*) => {$(
        fn $name $(<$($g: $bound),*>)? (
            &mut self,
            $($arg: $ty),*
        ) -> Result<$out, DrawingErrorKind<BackendError>> {
            match self {
                Backend::Canvas(b) => b.$name($($arg),*).map_err(lift),
                Backend::Svg(b) => b.$name($($arg),*).map_err(lift),
            }
        }
    )*};
}

impl DrawingBackend for Backend<'_> {
    type ErrorType = BackendError;

    fn get_size(&self) -> (u32, u32) {
        match self {
            Backend::Canvas(b) => b.get_size(),
            Backend::Svg(b) => b.get_size(),
        }
    }

    forward! {
        fn ensure_prepared() -> ();
        fn present() -> ();
        fn draw_pixel(point: BackendCoord, color: BackendColor) -> ();
        fn draw_line<S: BackendStyle>(from: BackendCoord, to: BackendCoord, style: &S) -> ();
        fn draw_rect<S: BackendStyle>(
            upper_left: BackendCoord, bottom_right: BackendCoord, style: &S, fill: bool
        ) -> ();
        fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            path: I, style: &S
        ) -> ();
        fn draw_circle<S: BackendStyle>(
            center: BackendCoord, radius: u32, style: &S, fill: bool
        ) -> ();
        fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            vert: I, style: &S
        ) -> ();
        fn draw_text<T: BackendTextStyle>(text: &str, style: &T, pos: BackendCoord) -> ();
        fn blit_bitmap(pos: BackendCoord, size: (u32, u32), src: &[u8]) -> ();
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<BackendError>> {
        // Where there is no page to lay text out in (crate::plot::with_fixed_advance_text).
        if crate::plot::fixed_advance_text() {
            return Ok(crate::plot::fixed_advance_size(style.size(), text));
        }
        match self {
            Backend::Canvas(b) => b.estimate_text_size(text, style).map_err(lift),
            Backend::Svg(b) => b.estimate_text_size(text, style).map_err(lift),
        }
    }
}
