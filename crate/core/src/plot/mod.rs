//! Charts of every stage (the thesis figures of docs/method.md, section 8), drawn with plotters.
//!
//! Each chart is a function generic over plotters' `DrawingBackend`: it draws into a
//! `DrawingArea` the caller gives (an SVG string in tests, a canvas on the page), with a
//! [`context::DrawContext`] the caller gives (the smallest scale, the text measure), and
//! returns a [`layout::ChartInfo`] with what the page needs to map the mouse back to data for
//! hover read-outs. Sizes (fonts, strokes, label areas) follow the area's size relative to
//! 600 x 300 px, so a caller that scales the backend for a HiDPI screen gets the same layout,
//! only sharper.
//!
//! | chart | thesis figure |
//! | --- | --- |
//! | [`raw::draw_raw`] | 12, 13 |
//! | [`extension::draw_extension`] | 14 |
//! | [`upsampled::draw_upsampled`] | 16 |
//! | [`stems::draw_stems`] | 17, 18 |
//! | [`series::draw_series`] | 20 |
//!
//! Imports run one way: [`charts`] (the table of charts by name) draws through the chart
//! files ([`raw`], [`extension`], [`upsampled`], [`stems`], [`series`], [`footfall`]), which
//! take their data from [`input`] and draw with the shared pieces below them: `frame`
//! (caption, axes, mesh), `legend`, [`layout`] (scale, [`layout::ChartInfo`]), [`points`]
//! (decimation, ranges), [`labels`], [`text`] (sizing captions and legends), [`context`] and
//! [`palette`]. No chart file imports another.

pub mod backend;
pub mod charts;
pub mod context;
pub mod extension;
pub mod footfall;
pub(crate) mod frame;
pub mod input;
pub mod labels;
pub mod layout;
pub(crate) mod legend;
pub mod palette;
pub mod points;
pub mod raw;
pub mod readout;
pub mod rig_view;
pub mod series;
pub mod stems;
pub mod text;
pub mod upsampled;

#[cfg(test)]
pub(crate) mod fixture;
