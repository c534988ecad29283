//! What a chart is drawn with besides its area and its data: the smallest scale its text and
//! strokes may shrink to, and how its captions and legends are sized. The caller builds one
//! [`DrawContext`] and hands it to every `draw_*` function, so no drawing state hides in the
//! crate between calls.

use super::text::{MeasuredText, TextCache, TextMeasure};

/// The scale a chart is drawn at when its caller asks for none: half the design size, so a
/// small area still fits its chart.
const DEFAULT_MIN_SCALE: f64 = 0.5;

/// The largest scale any chart is drawn at (an 8x backend of a 600 x 300 chart).
pub(crate) const MAX_SCALE: f64 = 8.0;

/// How charts are drawn on the caller's backend: the minimum scale and the text measure.
///
/// [`DrawContext::new`] (also the `Default`) is what the SVG export and the native tests
/// draw with: a scale of at least 0.5 and text sized by the backend. A page drawing on a
/// canvas sets a larger minimum for small screens ([`DrawContext::with_min_scale`]) and the
/// canvas's own measure ([`DrawContext::with_text_measure`]).
#[derive(Clone, Copy)]
pub struct DrawContext<'a> {
    /// The smallest scale a chart is drawn at, 0.5 ..= 8.
    min_scale: f64,
    /// The captions' and legends' measure, when not the backend's.
    text: Option<MeasuredText<'a>>,
}

impl DrawContext<'_> {
    /// Charts at a scale of at least 0.5, text sized by the backend.
    pub const fn new() -> Self {
        DrawContext {
            min_scale: DEFAULT_MIN_SCALE,
            text: None,
        }
    }

    /// The smallest scale a chart is drawn at (see [`DrawContext::with_min_scale`]).
    pub fn min_scale(&self) -> f64 {
        self.min_scale
    }

    /// The measure the captions and legends are sized by, `None` for the backend's.
    pub(crate) fn text(&self) -> Option<MeasuredText<'_>> {
        self.text
    }
}

impl<'a> DrawContext<'a> {
    /// The same context with charts drawn at a scale of at least `min` (clamped to
    /// 0.5 ..= 8; 0.5 when not finite). A page passes `0.9 * devicePixelRatio` so that a
    /// chart narrower than 600 CSS px (a phone, a small multiple) keeps legible text and gives
    /// it the room it needs, instead of shrinking it.
    pub fn with_min_scale(self, min: f64) -> Self {
        let min_scale = if min.is_finite() {
            min.clamp(DEFAULT_MIN_SCALE, MAX_SCALE)
        } else {
            DEFAULT_MIN_SCALE
        };
        DrawContext { min_scale, ..self }
    }

    /// The same context with the captions and legends sized by `measure` instead of the
    /// backend, what it gives kept in `cache` (which the caller keeps between draws, so that
    /// a legend line is measured once: see [`TextCache`]). A page drawing on a canvas passes
    /// the canvas's `measureText`, which needs no layout of the page.
    pub fn with_text_measure(self, measure: &'a dyn TextMeasure, cache: &'a TextCache) -> Self {
        DrawContext {
            text: Some(MeasuredText { measure, cache }),
            ..self
        }
    }
}

impl Default for DrawContext<'_> {
    fn default() -> Self {
        DrawContext::new()
    }
}

impl std::fmt::Debug for DrawContext<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DrawContext")
            .field("min_scale", &self.min_scale)
            .field("text_measure", &self.text.is_some())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Nothing;

    impl TextMeasure for Nothing {
        fn width_px(&self, _: &str, _: &str) -> Option<u32> {
            None
        }
    }

    #[test]
    fn the_minimum_scale_is_clamped_and_the_measure_kept() {
        assert_eq!(DrawContext::new().min_scale(), 0.5);
        assert_eq!(DrawContext::default().with_min_scale(2.0).min_scale(), 2.0);
        assert_eq!(DrawContext::new().with_min_scale(0.1).min_scale(), 0.5);
        assert_eq!(DrawContext::new().with_min_scale(20.0).min_scale(), 8.0);
        assert_eq!(DrawContext::new().with_min_scale(f64::NAN).min_scale(), 0.5);
        let cache = TextCache::default();
        let cx = DrawContext::new().with_text_measure(&Nothing, &cache);
        assert!(cx.text().is_some() && DrawContext::new().text().is_none());
        assert_eq!(cx.with_min_scale(1.5).min_scale(), 1.5);
        assert!(cx.with_min_scale(1.5).text().is_some());
        assert_eq!(
            format!("{cx:?}"),
            "DrawContext { min_scale: 0.5, text_measure: true }"
        );
    }
}
