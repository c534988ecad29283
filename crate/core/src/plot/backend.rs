//! One drawing backend type over a screen's backend and the SVG writer.
//!
//! Every chart is generic over plotters' [`DrawingBackend`], so each backend type a build
//! draws on compiles every chart, its mesh, legend and caption code once more. A build that
//! draws on a screen and also writes SVG exports draws both through [`Backend`], which hands
//! each call to the one it holds: the charts are then compiled once (the wasm module draws on
//! canvases this way, issue 7's size target). Native callers can stay with `SVGBackend`.
//!
//! How an SVG export sizes its text is the backend's choice too ([`SvgText`]): where there
//! is no page to lay text out in, [`Backend::SvgFixedAdvance`] sizes it by a fixed advance.

use plotters::prelude::SVGBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

use super::text::fixed_advance_size;

/// A screen's backend `S` (the page's canvas) or an SVG document being written.
pub enum Backend<'a, S> {
    /// The screen's backend.
    Screen(S),
    /// SVG text written into a string, text sized by plotters' font (in the browser, by
    /// laying it out in the page).
    Svg(SVGBackend<'a>),
    /// SVG text written into a string, text sized by [`fixed_advance_size`] instead of any
    /// font.
    ///
    /// plotters' wasm build sizes text by laying out a `<span>` in the page, which traps
    /// where there is no page (Node, a worker): the SVG export is drawn on this there, with
    /// the estimate plotters' native build uses (the native tests' SVGs are sized the same
    /// way).
    SvgFixedAdvance(SVGBackend<'a>),
}

/// How an SVG export sizes its text (see [`Backend::svg`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SvgText {
    /// By plotters' font, as [`Backend::Svg`] does.
    #[default]
    Font,
    /// By the fixed advance, as [`Backend::SvgFixedAdvance`] does.
    FixedAdvance,
}

impl<'a, S> Backend<'a, S> {
    /// The SVG backend `svg` with its text sized as `text` says.
    pub fn svg(svg: SVGBackend<'a>, text: SvgText) -> Self {
        match text {
            SvgText::Font => Backend::Svg(svg),
            SvgText::FixedAdvance => Backend::SvgFixedAdvance(svg),
        }
    }
}

/// A failure of either backend, as its message.
#[derive(Debug)]
pub struct BackendError(String);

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
                Backend::Screen(b) => b.$name($($arg),*).map_err(lift),
                Backend::Svg(b) | Backend::SvgFixedAdvance(b) => b.$name($($arg),*).map_err(lift),
            }
        }
    )*};
}

impl<S: DrawingBackend> DrawingBackend for Backend<'_, S> {
    type ErrorType = BackendError;

    fn get_size(&self) -> (u32, u32) {
        match self {
            Backend::Screen(b) => b.get_size(),
            Backend::Svg(b) | Backend::SvgFixedAdvance(b) => b.get_size(),
        }
    }

    forward! {
        fn ensure_prepared() -> ();
        fn present() -> ();
        fn draw_pixel(point: BackendCoord, color: BackendColor) -> ();
        fn draw_line<T: BackendStyle>(from: BackendCoord, to: BackendCoord, style: &T) -> ();
        fn draw_rect<T: BackendStyle>(
            upper_left: BackendCoord, bottom_right: BackendCoord, style: &T, fill: bool
        ) -> ();
        fn draw_path<T: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            path: I, style: &T
        ) -> ();
        fn draw_circle<T: BackendStyle>(
            center: BackendCoord, radius: u32, style: &T, fill: bool
        ) -> ();
        fn fill_polygon<T: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            vert: I, style: &T
        ) -> ();
        fn draw_text<T: BackendTextStyle>(text: &str, style: &T, pos: BackendCoord) -> ();
        fn blit_bitmap(pos: BackendCoord, size: (u32, u32), src: &[u8]) -> ();
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<BackendError>> {
        match self {
            Backend::Screen(b) => b.estimate_text_size(text, style).map_err(lift),
            Backend::Svg(b) => b.estimate_text_size(text, style).map_err(lift),
            Backend::SvgFixedAdvance(_) => Ok(fixed_advance_size(style.size(), text)),
        }
    }
}

#[cfg(test)]
mod tests {
    use plotters::prelude::*;

    use super::*;
    use crate::plot::fixture;
    use crate::plot::stems::{draw_stems, StemMode};

    /// The fixture's amplitude stems (captions, legend, mesh and lines), drawn on `area`.
    fn drawn<DB: DrawingBackend>(area: DrawingArea<DB, plotters::coord::Shift>) {
        draw_stems(
            &area,
            &fixture::CX,
            &fixture::analysis(),
            100,
            StemMode::Amplitude,
        )
        .unwrap();
        area.present().unwrap();
    }

    #[test]
    fn either_arm_writes_what_its_backend_writes_alone() {
        let (mut alone, mut screen, mut svg) = (String::new(), String::new(), String::new());
        drawn(SVGBackend::with_string(&mut alone, (600, 300)).into_drawing_area());
        let inner = SVGBackend::with_string(&mut screen, (600, 300));
        drawn(Backend::Screen(inner).into_drawing_area());
        let inner = SVGBackend::with_string(&mut svg, (600, 300));
        drawn(Backend::<SVGBackend>::Svg(inner).into_drawing_area());
        assert!(alone.contains("<polyline") && alone.len() > 2000, "{alone}");
        assert_eq!(screen, alone);
        assert_eq!(svg, alone);
    }

    #[test]
    fn the_fixed_advance_sizes_text_as_the_native_build_does() {
        let (mut font, mut fixed) = (String::new(), String::new());
        let inner = SVGBackend::with_string(&mut font, (600, 300));
        drawn(Backend::<SVGBackend>::svg(inner, SvgText::Font).into_drawing_area());
        let inner = SVGBackend::with_string(&mut fixed, (600, 300));
        let b = Backend::<SVGBackend>::svg(inner, SvgText::FixedAdvance);
        let style = TextStyle::from(("sans-serif", 14.0).into_font());
        let native = b.estimate_text_size("K = 40", &style).unwrap();
        assert_eq!(native, fixed_advance_size(14.0, "K = 40"));
        drawn(b.into_drawing_area());
        // Natively plotters' font is the same estimate: the same SVG.
        assert_eq!(fixed, font);
    }

    /// A screen whose every drawing call fails, as a canvas that is gone would.
    struct Failing;

    #[derive(Debug)]
    struct Gone;

    impl std::fmt::Display for Gone {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("the canvas is gone")
        }
    }

    impl std::error::Error for Gone {}

    impl DrawingBackend for Failing {
        type ErrorType = Gone;

        fn get_size(&self) -> (u32, u32) {
            (600, 300)
        }

        fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Gone>> {
            Err(DrawingErrorKind::DrawingError(Gone))
        }

        fn present(&mut self) -> Result<(), DrawingErrorKind<Gone>> {
            Err(DrawingErrorKind::DrawingError(Gone))
        }

        fn draw_pixel(
            &mut self,
            _: BackendCoord,
            _: BackendColor,
        ) -> Result<(), DrawingErrorKind<Gone>> {
            Err(DrawingErrorKind::DrawingError(Gone))
        }
    }

    #[test]
    fn a_failing_screen_keeps_its_message_and_size() {
        let mut b = Backend::<Failing>::Screen(Failing);
        assert_eq!(b.get_size(), (600, 300));
        let e = b.draw_pixel((1, 1), BLACK.to_backend_color()).unwrap_err();
        assert_eq!(e.to_string(), "Drawing backend error: the canvas is gone");
        let e = b.present().unwrap_err();
        assert!(e.to_string().ends_with("the canvas is gone"), "{e}");
    }
}
