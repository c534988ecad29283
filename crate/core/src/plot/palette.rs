//! The project's one palette: every colour the charts and the walking rig are drawn in, and
//! the few the page draws its own canvases in, each named once with its hex code and what it
//! stands for, so that one quantity looks the same on every chart and on the page.
//!
//! The Rust drawing uses the constants ([`SIGNAL`], [`MODEL`], ...); the page reads the same
//! table through [`listing`] (`{ name, hex, role }` rows) instead of spelling the codes again.

use plotters::style::RGBColor;
use serde::Serialize;

/// One colour of the palette as the page reads it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Swatch {
    /// The colour's name, camelCase (`signal`, `gridLight`).
    pub name: &'static str,
    /// Its CSS hex code, `#rrggbb` in lower case.
    pub hex: &'static str,
    /// What it is drawn for.
    pub role: &'static str,
}

impl Swatch {
    /// The colour as plotters draws it.
    pub const fn rgb(&self) -> RGBColor {
        rgb(self.hex)
    }
}

/// The colour of a `#rrggbb` code (lower case), at compile time: a malformed code in the
/// table below fails the build instead of drawing black.
const fn rgb(hex: &str) -> RGBColor {
    let b = hex.as_bytes();
    assert!(b.len() == 7 && b[0] == b'#', "a palette colour is #rrggbb");
    RGBColor(byte(b, 1), byte(b, 3), byte(b, 5))
}

/// The byte of the two hex digits at `b[i..i + 2]`.
const fn byte(b: &[u8], i: usize) -> u8 {
    16 * nibble(b[i]) + nibble(b[i + 1])
}

/// One lower-case hex digit's value.
const fn nibble(c: u8) -> u8 {
    match c {
        b'0'..=b'9' => c - b'0',
        b'a'..=b'f' => c - b'a' + 10,
        _ => panic!("a palette colour is lower-case hex"),
    }
}

/// Each colour's constant and its row of [`PALETTE`] from one line, so that the table the page
/// reads and the colours the charts draw cannot drift apart.
macro_rules! palette {
    ($($konst:ident, $name:literal, $hex:literal, $role:literal;)+) => {
        $(
            #[doc = $role]
            pub const $konst: RGBColor = rgb($hex);
        )+

        /// Every colour, in the order the page lists them: the charts' colours, the rig's,
        /// then those only the page's own canvases use.
        pub const PALETTE: &[Swatch] = &[$(Swatch { name: $name, hex: $hex, role: $role }),+];
    };
}

palette! {
    BACKGROUND, "background", "#ffffff",
        "Background of every chart, the rig's views and the page's canvases.";
    INK, "ink", "#282830",
        "Text, axes and ticks; the rig's ground line, body and head chain.";
    GRID, "grid", "#cdd0d6",
        "Major mesh lines and the legend's border; the rig's ground ticks and 3-D ground grid.";
    GRID_LIGHT, "gridLight", "#ebedf0",
        "Minor mesh lines.";
    SIGNAL, "signal", "#1f77b4",
        "The measured signal (raw, upsampled, the series chart's signal); the rig's left fore leg and the footfall diagram's hind feet.";
    MODEL, "model", "#e67300",
        "What the method makes of the signal (the extension, the series, the stride harmonics, the mean stride); the rig's left hind leg and the footfall diagram's fore feet.";
    ACCENT, "accent", "#c81e2d",
        "Warnings on a chart: the extension's seam jump; the page's cut-off and turned-off harmonics.";
    MUTED, "muted", "#828791",
        "Secondary data: the bins between the stride harmonics, the raw signal under the extension; the measured pose behind the rig.";
    SHADE, "shade", "#ffc85a",
        "The shaded selection: the stride on the raw chart, the mean stride's cycles on the footfall diagram.";
    SIGNAL_LIGHT, "signalLight", "#8cb9dc",
        "The rig's right fore leg: the signal colour, lighter on the far side.";
    MODEL_LIGHT, "modelLight", "#f5b978",
        "The rig's right hind leg: the model colour, lighter on the far side.";
    COAT, "coat", "#b09c86",
        "The solid rig's body, neck and head.";
    HOOF, "hoof", "#3c3430",
        "The solid rig's hooves.";
    INK_SOFT, "inkSoft", "#555a66",
        "Page only: axis labels and ticks on the studio's canvases.";
    RULE, "rule", "#e4e6ea",
        "Page only: grid and zero lines on the studio's and the phasors' canvases.";
    QUIET, "quiet", "#9aa0aa",
        "Page only: the reference signal under the studio's partial sum, the phasors' circles.";
    PALE, "pale", "#b8bdc7",
        "Page only: the studio's harmonics above the cut-off.";
    SUM, "sum", "#2a9d55",
        "Page only: the studio's running sum up to the focused harmonic.";
}

/// The palette as the page reads it (`palette()` in JS): every [`Swatch`], in [`PALETTE`]
/// order, serialised as `{ name, hex, role }`.
pub fn listing() -> &'static [Swatch] {
    PALETTE
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_constants_are_the_colours_they_always_were() {
        // The values the charts were drawn in before the table (the same SVG text).
        let before = [
            (BACKGROUND, (255, 255, 255)),
            (INK, (40, 40, 48)),
            (GRID, (205, 208, 214)),
            (GRID_LIGHT, (235, 237, 240)),
            (SIGNAL, (31, 119, 180)),
            (MODEL, (230, 115, 0)),
            (ACCENT, (200, 30, 45)),
            (MUTED, (130, 135, 145)),
            (SHADE, (255, 200, 90)),
            (SIGNAL_LIGHT, (140, 185, 220)),
            (MODEL_LIGHT, (245, 185, 120)),
            (COAT, (176, 156, 134)),
            (HOOF, (60, 52, 48)),
        ];
        for (c, (r, g, b)) in before {
            assert_eq!(c, RGBColor(r, g, b));
        }
    }

    #[test]
    fn the_table_names_each_colour_once_with_its_code() {
        let list = listing();
        assert_eq!(list.len(), 18);
        for (i, s) in list.iter().enumerate() {
            assert!(list[..i].iter().all(|o| o.name != s.name), "{}", s.name);
            assert_eq!(rgb(s.hex), s.rgb());
            assert!(s.role.ends_with('.'), "{}", s.name);
        }
        let signal = list.iter().find(|s| s.name == "signal").unwrap();
        assert_eq!(signal.rgb(), SIGNAL);
        let json = serde_json::to_string(&list[1]).unwrap();
        assert_eq!(
            json,
            r##"{"name":"ink","hex":"#282830","role":"Text, axes and ticks; the rig's ground line, body and head chain."}"##
        );
    }
}
