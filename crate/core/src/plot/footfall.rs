//! The footfall (Hildebrand) diagram: one row per foot over the clip's frames, a bar while the
//! foot is on the ground, with the duty factors, the limb phases against the thesis's assumed
//! half cycle and the gait named by Hildebrand's two numbers (docs/gait-events.md, sections 1
//! to 3). It draws from a small input ([`FootfallInput`]), not from a signal.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::labels::{fmt_num, tick};
use super::layout::{info_of, plot_error, ChartInfo, Scale};
use super::palette;
use super::text::caption_font;
use crate::analysis::Analysis;
use crate::chains::Leg;
use crate::error::{Error, Result};

/// Hildebrand's row order, top to bottom: the left hind, the left fore, the right fore, the
/// right hind.
pub const ROWS: [Leg; 4] = [
    Leg::RearLeft,
    Leg::FrontLeft,
    Leg::FrontRight,
    Leg::RearRight,
];

/// One foot's row: its stances and duty factor.
#[derive(Debug, Clone, PartialEq)]
pub struct FootfallLeg {
    /// Which leg.
    pub leg: Leg,
    /// Its stances, `(foot strike, foot off)` in file frames.
    pub stances: Vec<(usize, usize)>,
    /// Stance time over cycle time, `None` without a cycle.
    pub duty_factor: Option<f64>,
}

/// What the footfall diagram draws.
#[derive(Debug, Clone, PartialEq)]
pub struct FootfallInput {
    /// The feet with events, any order (drawn in [`ROWS`] order; a leg missing is an empty
    /// row).
    pub legs: Vec<FootfallLeg>,
    /// The kept frames, file frames `[start, end)`: the diagram's x range.
    pub frames: std::ops::Range<usize>,
    /// Right hind after left hind, fraction of the cycle (the thesis assumes 0.5).
    pub hind_pair: Option<f64>,
    /// Right fore after left fore, fraction of the cycle (the thesis assumes 0.5).
    pub fore_pair: Option<f64>,
    /// Hildebrand's name of the gait and his two numbers (the hind duty factor, the fore
    /// footfall's lag behind the hind of its side), when the events name it.
    pub gait: Option<(&'static str, f64, f64)>,
    /// The stretches the mean stride averaged, file frames, shaded behind the bars (empty
    /// for the one-stride model).
    pub mean_cycles: Vec<(usize, usize)>,
}

impl FootfallInput {
    /// The diagram's input from an analysis's events.
    pub fn from_analysis(a: &Analysis) -> Self {
        let first = a.kinematics.first_row;
        let phases = a.gait.phases.as_ref();
        FootfallInput {
            legs: a
                .gait
                .legs
                .iter()
                .map(|l| FootfallLeg {
                    leg: l.leg,
                    stances: l
                        .stances
                        .iter()
                        .map(|s| (s.start_frame, s.end_frame))
                        .collect(),
                    duty_factor: l.duty_factor,
                })
                .collect(),
            frames: first..first + a.kinematics.frames(),
            hind_pair: phases.and_then(|p| p.hind_pair).map(|p| p.fraction),
            fore_pair: phases.and_then(|p| p.fore_pair).map(|p| p.fraction),
            gait: a
                .gait
                .gait
                .map(|g| (g.name.name(), g.hind_duty_factor, g.fore_lag_fraction)),
            mean_cycles: a
                .mean_cycles
                .iter()
                .map(|&(s, e)| (s + first, e + first))
                .collect(),
        }
    }

    /// The row of `leg`, when it has events.
    fn leg(&self, leg: Leg) -> Option<&FootfallLeg> {
        self.legs.iter().find(|l| l.leg == leg)
    }
}

/// A leg in words: "left hind", "right fore".
pub fn leg_words(leg: Leg) -> &'static str {
    match leg {
        Leg::RearLeft => "left hind",
        Leg::FrontLeft => "left fore",
        Leg::FrontRight => "right fore",
        Leg::RearRight => "right hind",
        // The head has no foot: the gait events never hold it.
        Leg::Head => "head",
    }
}

/// A fraction or a dash.
fn num(v: Option<f64>) -> String {
    v.map_or("-".to_string(), |v| fmt_num(v, 2))
}

/// The y of a row's centre: the top row ([`ROWS`]`[0]`) highest.
fn row_y(i: usize) -> f64 {
    (ROWS.len() - 1 - i) as f64
}

/// Draws the footfall diagram: per foot in [`ROWS`] order a bar from each strike to its foot
/// off over the kept file frames, hind feet in the signal colour and fore feet in the model
/// colour, the duty factor beside each foot's name, the mean stride's stretches shaded, the
/// gait's name and Hildebrand's numbers in the caption and the left/right phases against the
/// thesis's 0.5 under the axis.
///
/// # Errors
///
/// No foot with a stance, an empty frame range, or the backend's drawing errors.
pub fn draw_footfall<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: &FootfallInput,
) -> Result<ChartInfo> {
    if input.legs.iter().all(|l| l.stances.is_empty()) {
        return Err(Error::analysis(
            "footfalls: no foot gave a stance (a signals file, or feet never seen still)",
        ));
    }
    let (x0, x1) = (input.frames.start as f64, input.frames.end as f64);
    if input.frames.end <= input.frames.start + 1 {
        return Err(Error::analysis("footfalls: empty frame range"));
    }
    let s = Scale::of(area, cx);
    area.fill(&palette::BACKGROUND).map_err(plot_error)?;
    let caption = match input.gait {
        Some((name, duty, lag)) => format!(
            "Footfalls: {name} (hind duty {}, fore lag {})",
            fmt_num(duty, 2),
            fmt_num(lag, 2)
        ),
        None => "Footfalls: the gait is not named (too few cycles)".to_string(),
    };
    let x_desc = format!(
        "file frame; right after left: hind {}, fore {} (thesis 0.5)",
        num(input.hind_pair),
        num(input.fore_pair)
    );
    // A narrow canvas (the page's side column) shrinks the texts to fit, not clips them: the
    // row labels' strip is as wide as "right hind 0.75" at the label font (glyphs of at most
    // 0.65 em, plotters writing 1/1.24 of the size given), the axis title as wide as the plot.
    let width = area.dim_in_pixel().0;
    let caption_size = caption_font(s.font(16.0), &caption, width);
    let label_size = s.font(13.0);
    let labels_px = (15.0 * 0.65 * label_size / 1.24).ceil() as i32 + s.px(12.0);
    let plot_px = (width as i32 - labels_px - 2 * s.px(8.0)).max(1) as u32;
    let desc_size = caption_font(s.font(13.0), &x_desc, plot_px);
    let row_label = |v: &f64| -> String {
        let i = ROWS.len() as f64 - 1.0 - v.round();
        if (v - v.round()).abs() > 1e-6 || !(0.0..ROWS.len() as f64).contains(&i) {
            return String::new();
        }
        let leg = ROWS[i as usize];
        let duty = input.leg(leg).and_then(|l| l.duty_factor);
        format!("{} {}", leg_words(leg), num(duty))
    };
    let m = s.px(8.0);
    let mut chart = ChartBuilder::on(&area.margin(m, m, m, m))
        .caption(
            &caption,
            (FontFamily::SansSerif, caption_size)
                .into_font()
                .color(&palette::INK),
        )
        .x_label_area_size(s.px(36.0))
        .y_label_area_size(labels_px)
        .build_cartesian_2d(x0..x1, -0.5..ROWS.len() as f64 - 0.5)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(x_desc.as_str())
        .x_labels((plot_px as usize / 60).clamp(3, 8))
        .y_labels(ROWS.len())
        .x_label_formatter(&tick)
        .y_label_formatter(&row_label)
        .disable_y_mesh()
        .bold_line_style(palette::GRID.stroke_width(1))
        .light_line_style(palette::GRID_LIGHT.stroke_width(1))
        .axis_style(palette::INK.stroke_width(s.stroke(1.0)))
        .label_style(
            (FontFamily::SansSerif, label_size)
                .into_font()
                .color(&palette::INK),
        )
        .axis_desc_style(
            (FontFamily::SansSerif, desc_size)
                .into_font()
                .color(&palette::INK),
        )
        .set_all_tick_mark_size(s.px(4.0))
        .draw()
        .map_err(plot_error)?;
    // The mean stride's stretches behind the bars, over every row.
    let shade = palette::SHADE.mix(0.45).filled();
    let top = ROWS.len() as f64 - 0.5;
    chart
        .draw_series(
            input
                .mean_cycles
                .iter()
                .map(|&(a, b)| Rectangle::new([(a as f64, -0.5), (b as f64, top)], shade)),
        )
        .map_err(plot_error)?;
    for (i, &leg) in ROWS.iter().enumerate() {
        let Some(l) = input.leg(leg) else {
            continue;
        };
        let colour = if leg.is_front() {
            palette::MODEL
        } else {
            palette::SIGNAL
        };
        let y = row_y(i);
        chart
            .draw_series(l.stances.iter().map(|&(a, b)| {
                Rectangle::new([(a as f64, y - 0.3), (b as f64, y + 0.3)], colour.filled())
            }))
            .map_err(plot_error)?;
    }
    let mut series = vec!["stance (foot on the ground)".to_string()];
    if !input.mean_cycles.is_empty() {
        series.push(format!(
            "averaged by the mean stride ({} stretches)",
            input.mean_cycles.len()
        ));
    }
    Ok(info_of(&chart, series))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::fixture;

    fn input() -> FootfallInput {
        let leg = |leg, stances: &[(usize, usize)], d| FootfallLeg {
            leg,
            stances: stances.to_vec(),
            duty_factor: Some(d),
        };
        FootfallInput {
            legs: vec![
                leg(Leg::RearLeft, &[(10, 28), (34, 52)], 0.75),
                leg(Leg::FrontLeft, &[(16, 34), (40, 58)], 0.74),
                leg(Leg::RearRight, &[(22, 40), (46, 64)], 0.73),
                leg(Leg::FrontRight, &[(4, 22), (28, 46)], 0.72),
            ],
            frames: 2..70,
            hind_pair: Some(0.5),
            fore_pair: Some(0.52),
            gait: Some(("lateral-sequence walk", 0.74, 0.25)),
            mean_cycles: vec![(10, 34), (34, 58)],
        }
    }

    #[test]
    fn svg_draws_a_bar_per_stance_and_says_the_gait() {
        let input = input();
        let (svg, info) = fixture::svg(|a| draw_footfall(a, &fixture::CX, &input));
        let info = info.unwrap();
        assert_eq!(info.x_range, [2.0, 70.0]);
        // Eight stances, four hind in the signal colour and four fore in the model colour.
        let fill = |c| fixture::count(&svg, "rect", "fill", &fixture::hex(c));
        assert_eq!(fill(palette::SIGNAL), 4, "{svg}");
        assert_eq!(fill(palette::MODEL), 4);
        assert_eq!(fill(palette::SHADE), 2);
        for text in [
            "lateral-sequence walk (hind duty 0.74, fore lag 0.25)",
            "left hind 0.75",
            "right fore 0.72",
            "right after left: hind 0.5, fore 0.52 (thesis 0.5)",
        ] {
            assert!(svg.contains(text), "{text}");
        }
        assert_eq!(info.series.len(), 2);
    }

    #[test]
    fn the_readout_says_which_feet_carry_the_animal() {
        use crate::plot::readout::footfall as footfall_readout;
        let input = input();
        assert_eq!(
            footfall_readout(&input, 24.2),
            "frame 24: on the ground left hind, left fore, right hind; in the air right fore"
        );
        // Before a foot's first event it is not known; x is clamped to the kept frames.
        assert_eq!(
            footfall_readout(&input, -5.0),
            "frame 2: on the ground none; in the air none; not known left hind, left fore, \
             right fore, right hind"
        );
        let mut one = input.clone();
        one.legs.truncate(1);
        assert!(
            footfall_readout(&one, 12.0).ends_with("not known left fore, right fore, right hind")
        );
    }

    #[test]
    fn no_stance_no_diagram() {
        let mut input = input();
        for l in &mut input.legs {
            l.stances.clear();
        }
        let (_, r) = fixture::svg(|a| draw_footfall(a, &fixture::CX, &input));
        assert!(r.unwrap_err().to_string().starts_with("footfalls: no foot"));
    }
}
