//! How the captions and legends are sized: by the backend (plotters' own estimate), or by a
//! caller's [`TextMeasure`] with the widths and line heights kept in a [`TextCache`] between
//! draws; and the fixed advance the SVG export sizes text by where there is no page.

use std::cell::RefCell;
use std::collections::HashMap;

use plotters::style::{FontStyle, TextStyle};

use crate::error::Error;

/// Sizes text as a page lays it out, for the captions and legends (handed to the charts in a
/// [`DrawContext`](super::context::DrawContext)).
pub trait TextMeasure {
    /// The width in whole pixels of one line of `text` in the CSS `font`; `None` when it
    /// cannot tell (the backend's own estimate is used then).
    fn width_px(&self, font: &str, text: &str) -> Option<u32>;
}

/// Entries kept in each of a [`TextCache`]'s maps; more (many canvas sizes, long sessions)
/// starts again.
const TEXTS_KEPT: usize = 256;

/// What a [`TextMeasure`] gave, kept between draws by the caller that owns the measure (the
/// wasm shell keeps one per session): widths by CSS font and text (a legend line comes back
/// every draw), and line heights by CSS font, each measured once by the backend.
#[derive(Debug, Default)]
pub struct TextCache {
    /// Line heights by CSS font (see [`line_height`]).
    line_heights: RefCell<HashMap<String, u32>>,
    /// Widths by CSS font and text, from the measure.
    widths: RefCell<HashMap<(String, String), u32>>,
}

/// A measure and the cache of what it gave, as a drawing context holds them.
#[derive(Clone, Copy)]
pub(crate) struct MeasuredText<'a> {
    /// Sizes the text.
    pub measure: &'a dyn TextMeasure,
    /// Keeps its widths and the backend's line heights.
    pub cache: &'a TextCache,
}

/// The size of one line of `text` at a font size of `size_px`, without any font: 0.7 em a
/// byte, 1.24 em high, the em being `size_px / 1.24^2` (plotters' own estimate when it has no
/// font library). [`Backend::SvgFixedAdvance`](super::backend::Backend::SvgFixedAdvance)
/// sizes its text so.
pub fn fixed_advance_size(size_px: f64, text: &str) -> (u32, u32) {
    let em = size_px.max(0.0) / 1.24 / 1.24;
    let width = (em * 0.7 * text.len() as f64).round();
    let height = em.round() + (em * 0.24).round();
    (width as u32, height as u32)
}

/// A measured text width (CSS px, fractional) in whole pixels as a page lays the text out:
/// ceiled to the 1/64 px layout unit, then rounded, as the `<span>` plotters measures in the
/// page is, so that captions and legends measured by a canvas land where they did. `None`
/// for a width that is negative or not finite.
pub fn layout_width_px(width_px: f64) -> Option<u32> {
    let ok = width_px.is_finite() && width_px >= 0.0;
    ok.then(|| ((width_px * 64.0).ceil() / 64.0).round() as u32)
}

/// The CSS font of a text style, as plotters' canvas backend sets it to draw.
fn css_font(style: &TextStyle<'_>) -> String {
    format!(
        "{} {}px {}",
        style.font.get_style().as_str(),
        style.font.get_size(),
        style.font.get_name()
    )
}

/// The CSS font of a text a measure can size, when there is one: plain text (printable
/// ASCII, where no fallback font can change the line height) in the normal style (which
/// plotters' own estimate and the canvas read alike).
fn measured_font(
    text: &str,
    style: &TextStyle<'_>,
    measured: Option<MeasuredText<'_>>,
) -> Option<String> {
    let plain = !text.is_empty() && text.bytes().all(|b| (0x20..0x7f).contains(&b));
    let normal = matches!(style.font.get_style(), FontStyle::Normal);
    (plain && normal && measured.is_some()).then(|| css_font(style))
}

/// Keeps at most [`TEXTS_KEPT`] entries: past it the map starts again.
fn keep<K: std::hash::Hash + Eq, V>(map: &mut HashMap<K, V>, key: K, value: V) {
    if map.len() >= TEXTS_KEPT {
        map.clear();
    }
    map.insert(key, value);
}

/// The line height of a CSS font: `exact` of one digit the first time, then kept. A digit,
/// because a long line measured in the page wraps at the viewport's width (and is cut to it),
/// which on a narrow phone screen gave the captions and legends boxes too tall and too narrow.
fn line_height(
    cache: &TextCache,
    font: &str,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<u32, Error> {
    if let Some(h) = cache.line_heights.borrow().get(font).copied() {
        return Ok(h);
    }
    let (_, h) = exact("0")?;
    keep(&mut cache.line_heights.borrow_mut(), font.to_string(), h);
    Ok(h)
}

/// The size plotters would estimate for one line of text: from the `measured` text where it
/// applies ([`measured_font`]), each text measured once, else from `exact(text)`, the
/// backend's own estimate.
///
/// In the browser plotters sizes a caption or legend line by appending a styled `<span>` to
/// the page and reading its size back, which forces a layout of the whole page (five per
/// series chart, over half a millisecond each on a loaded machine). A canvas's `measureText`
/// needs no layout; the line height, the same for every line of a font, is then measured
/// once per font. Widths are kept by font and text across draws: the measure must give the
/// same width for the same font and text every time (a page's fonts, once loaded, do). The
/// SVG export and the native tests draw without a measure, with plotters' own sizes.
pub(crate) fn label_size(
    text: &str,
    style: &TextStyle<'_>,
    measured: Option<MeasuredText<'_>>,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<(u32, u32), Error> {
    let (Some(font), Some(m)) = (measured_font(text, style, measured), measured) else {
        return exact(text);
    };
    let key = (font, text.to_string());
    let known = m.cache.widths.borrow().get(&key).copied();
    let width = match known {
        Some(w) => w,
        None => {
            let Some(w) = m.measure.width_px(&key.0, text) else {
                return exact(text);
            };
            keep(&mut m.cache.widths.borrow_mut(), key.clone(), w);
            w
        }
    };
    Ok((width, line_height(m.cache, &key.0, exact)?))
}

/// The height of [`label_size`], which needs no measure of the text itself.
pub(crate) fn label_height(
    text: &str,
    style: &TextStyle<'_>,
    measured: Option<MeasuredText<'_>>,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<u32, Error> {
    match (measured_font(text, style, measured), measured) {
        (Some(font), Some(m)) => line_height(m.cache, &font, exact),
        _ => Ok(exact(text)?.1),
    }
}

/// The caption's font size: `size`, or smaller so that the caption fits `width` pixels (an
/// estimate: sans-serif glyphs of these captions average about 0.6 em, and plotters writes
/// 1/1.24 of the size it is given); at least half of `size`, below which a caption is better
/// cut than unreadable.
pub(crate) fn caption_font(size: f64, caption: &str, width: u32) -> f64 {
    let chars = caption.chars().count().max(1) as f64;
    let fits = f64::from(width) * 0.94 / (chars * 0.6 / 1.24);
    size.min(fits).max(0.5 * size)
}

#[cfg(test)]
mod tests {
    use plotters::style::FontFamily;

    use super::*;

    #[test]
    fn widths_are_laid_out_in_64ths_then_whole_pixels() {
        assert_eq!(layout_width_px(0.0), Some(0));
        assert_eq!(layout_width_px(10.45), Some(10));
        // 10.49 ceils to 10.5 (672/64), which rounds up: a plain rounding would give 10.
        assert_eq!(layout_width_px(10.49), Some(11));
        assert_eq!(layout_width_px(10.5), Some(11));
        assert_eq!(layout_width_px(-1.0), None);
        assert_eq!(layout_width_px(f64::NAN), None);
        assert_eq!(layout_width_px(f64::INFINITY), None);
    }

    /// A measure that counts its calls and gives 7 px per character.
    struct Counting(std::rc::Rc<std::cell::Cell<usize>>);

    impl TextMeasure for Counting {
        fn width_px(&self, font: &str, text: &str) -> Option<u32> {
            assert_eq!(font, "normal 14px sans-serif");
            self.0.set(self.0.get() + 1);
            Some(7 * text.len() as u32)
        }
    }

    #[test]
    fn a_measure_sizes_plain_text_once_and_probes_the_line_height() {
        let calls = std::rc::Rc::new(std::cell::Cell::new(0));
        let style = TextStyle::from((FontFamily::SansSerif, 14.0));
        let probes = std::cell::RefCell::new(Vec::new());
        let exact = |text: &str| {
            probes.borrow_mut().push(text.to_string());
            Ok((1000, 2 * 17)) // as the page's span gives a line that wrapped
        };
        let (measure, cache) = (Counting(calls.clone()), TextCache::default());
        let m = Some(MeasuredText {
            measure: &measure,
            cache: &cache,
        });
        assert_eq!(label_size("K = 40", &style, m, exact).unwrap(), (42, 34));
        assert_eq!(label_size("K = 40", &style, m, exact).unwrap(), (42, 34));
        assert_eq!(label_height("any caption", &style, m, exact).unwrap(), 34);
        // Not plain ASCII: the backend's own estimate, as before.
        assert_eq!(
            label_size("Genou \u{e9}", &style, m, exact).unwrap(),
            (1000, 34)
        );
        assert_eq!(calls.get(), 1, "one measure per text");
        assert_eq!(*probes.borrow(), ["0", "Genou \u{e9}"]);
        // Without a measure: the backend's estimate of the text itself.
        assert_eq!(
            label_size("K = 40", &style, None, exact).unwrap(),
            (1000, 34)
        );
    }

    #[test]
    fn a_full_cache_starts_again() {
        let mut map = HashMap::new();
        for i in 0..TEXTS_KEPT {
            keep(&mut map, i, i);
        }
        assert_eq!(map.len(), TEXTS_KEPT);
        keep(&mut map, TEXTS_KEPT, 0);
        assert_eq!(map.len(), 1);
    }
}
