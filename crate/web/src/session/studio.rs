//! The session's studio: one signal's stride harmonics ([`gaitwave::harmonics`]) with the
//! student's edits, the partial sums the page draws over one stride, and the edited model cut
//! to H harmonics that the walk, the exports and the link carry.

use serde::Serialize;

use super::Session;
use gaitwave::error::{Error, Result};
use gaitwave::harmonics::{
    apply_edits, edit_harmonics, first_stride, ErrorCurve, HarmonicEdit, Harmonics,
};
use gaitwave::model::GaitModel;
use gaitwave::settings::DEFAULT_SAMPLES;

/// The most points a studio curve is sampled at.
pub const MAX_STUDIO_SAMPLES: usize = 4096;

/// What the studio shows of one signal, edits applied.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StudioSignal {
    /// The signal's name.
    pub name: String,
    /// Its unit (`deg`, `px`).
    pub unit: String,
    /// Repeats R: harmonic h is bin `R h`.
    pub repeats: usize,
    /// Stride length L, frames.
    pub stride_frames: usize,
    /// The highest harmonic the model holds (`K / R`).
    pub max_harmonic: usize,
    /// Each harmonic's amplitude, edits applied (the series' scale, also in thesis mode).
    #[serde(serialize_with = "crate::wire::numbers")]
    pub amplitude: Vec<f64>,
    /// Each harmonic's amplitude before any edit.
    #[serde(serialize_with = "crate::wire::numbers")]
    pub full_amplitude: Vec<f64>,
    /// Each harmonic's phase, edits applied, radians.
    #[serde(serialize_with = "crate::wire::numbers")]
    pub phase: Vec<f64>,
    /// The frames of one stride the curves are sampled at.
    #[serde(serialize_with = "crate::wire::numbers")]
    pub frames: Vec<f64>,
    /// The signal over one stride (the upsampled signal of a file; the full series of a model
    /// alone), bias removed.
    #[serde(serialize_with = "crate::wire::numbers")]
    pub reference: Vec<f64>,
    /// Error and energy of the partial sums against H.
    pub curve: ErrorCurve,
    /// The factor put on the model's amplitudes: `2 / N` for a thesis-exact model (whose
    /// `|X|` are unscaled), else 1.
    pub amplitude_scale: f64,
    /// True when the model is thesis-exact (bin 0 dropped, `|X|` unscaled).
    pub thesis_exact: bool,
}

/// The partial sums of one moment of the studio, over one stride.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StudioCurves {
    /// The partial sum of harmonics `0 ..= H`.
    #[serde(serialize_with = "crate::wire::numbers")]
    pub partial: Vec<f64>,
    /// The focused harmonic's own cosine, when one is focused.
    #[serde(serialize_with = "crate::wire::optional_numbers")]
    pub cosine: Option<Vec<f64>>,
    /// The running partial sum `0 ..= focus`, when one is focused.
    #[serde(serialize_with = "crate::wire::optional_numbers")]
    pub up_to_focus: Option<Vec<f64>>,
}

/// One signal's harmonics as rotating arms at one instant ([`Harmonics::phasor_tips`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Phasor {
    /// The signal played (a twin's name has its leg replaced).
    pub name: String,
    /// The tips of the arms `0 ..= H`, `[re, im]`, in the signal's unit.
    pub tips: Vec<[f64; 2]>,
    /// Harmonic 1's angle at the clip's time 0, radians: where the leg is in its cycle.
    pub phase_at_zero_rad: f64,
}

/// The selected signal and its opposite leg's, as phasors at one instant of the walk.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PhasorPair {
    /// The selected signal.
    pub this: Phasor,
    /// The same joint of the opposite leg (measured, or the half-stride twin).
    pub opposite: Option<Phasor>,
    /// True when the opposite leg is the half-stride twin (it was not tracked).
    pub twin: bool,
    /// How far the opposite leg lags, as a fraction of the stride (0 to 1), from harmonic 1.
    pub lag_stride: f64,
    /// The largest reach of either set of arms (for a common scale).
    pub reach: f64,
}

impl Session {
    /// One signal's harmonics for the studio, `edits` applied, sampled at `samples` points of
    /// one stride.
    ///
    /// # Errors
    ///
    /// Nothing shown, no signal `signal`, or `samples` not from 8 to [`MAX_STUDIO_SAMPLES`].
    pub fn studio(
        &mut self,
        signal: usize,
        edits: &[HarmonicEdit],
        samples: usize,
    ) -> Result<StudioSignal> {
        check_samples(samples)?;
        if self.analysis.is_some() {
            self.complete(signal)?;
        }
        let (full, scale) = self.harmonics_of(signal)?;
        let (input, _, model) = self.input(signal)?;
        let id = input.spectrum.id;
        let name = id.name.clone();
        let edited = edit_harmonics(&full, &name, edits);
        // A model alone has its own series as the signal: scaled like its amplitudes.
        let view_scale = if self.analysis.is_some() { 1.0 } else { scale };
        let reference: Vec<f64> = first_stride(input.upsampled, model.repeats, samples)
            .into_iter()
            .map(|v| v * view_scale)
            .collect();
        Ok(StudioSignal {
            unit: id.unit.clone(),
            repeats: full.repeats,
            stride_frames: full.stride_frames,
            max_harmonic: full.max_harmonic(),
            curve: edited.error_curve(&full, &reference),
            amplitude: edited.amplitude.clone(),
            full_amplitude: full.amplitude.clone(),
            phase: edited.phase,
            frames: full.frames(samples),
            reference,
            amplitude_scale: scale,
            thesis_exact: model.thesis_exact,
            name,
        })
    }

    /// The partial sum up to harmonic `up_to` of one signal, and with `focus` that harmonic's
    /// cosine and the running sum up to it, `edits` applied, at `samples` points of a stride.
    ///
    /// # Errors
    ///
    /// As [`Session::studio`].
    pub fn studio_curves(
        &self,
        signal: usize,
        up_to: usize,
        focus: Option<usize>,
        edits: &[HarmonicEdit],
        samples: usize,
    ) -> Result<StudioCurves> {
        check_samples(samples)?;
        let (full, _) = self.harmonics_of(signal)?;
        let name = &self.input(signal)?.0.spectrum.id.name;
        let h = edit_harmonics(&full, name, edits);
        Ok(StudioCurves {
            partial: h.partial_sum(up_to, samples),
            cosine: focus.map(|f| h.cosine(f, samples)),
            up_to_focus: focus.map(|f| h.partial_sum(f, samples)),
        })
    }

    /// The harmonics `0 ..= up_to` of `signal` and of the same joint of the opposite leg as
    /// rotating arms at `t_s` seconds of the walk, `edits` applied: the opposite leg's signal
    /// is the one at the same place among its leg's signals, or, when that leg was not
    /// tracked, the half-stride twin the walk plays.
    ///
    /// # Errors
    ///
    /// Nothing shown, no signal `signal`, or a time that is not finite.
    pub fn studio_phasors(
        &self,
        signal: usize,
        t_s: f64,
        up_to: usize,
        edits: &[HarmonicEdit],
    ) -> Result<PhasorPair> {
        if !t_s.is_finite() {
            return Err(Error::analysis("studio: the time must be finite"));
        }
        let (model, s) = self.model_signal(signal)?;
        let l = model.stride_frames as f64;
        let arms = |index: usize, name: String, delay_frames: f64| -> Result<Phasor> {
            let sm = super::pick(&model.signals, index)?;
            let h = edit_harmonics(&self.harmonics_of(index)?.0, &sm.id.name, edits);
            let shift = sm.start_frame as f64 + delay_frames;
            let u = (t_s * model.fps - shift).rem_euclid(l);
            let phase1 = h.phase.get(1).copied().unwrap_or(0.0);
            Ok(Phasor {
                name,
                tips: h.phasor_tips(u, up_to),
                phase_at_zero_rad: (phase1 - std::f64::consts::TAU * shift / l)
                    .rem_euclid(std::f64::consts::TAU),
            })
        };
        let this = arms(signal, s.id.name.clone(), 0.0)?;
        let (opposite, twin) = match s.id.leg {
            // The head chain has no other side.
            None | Some(gaitwave::chains::Leg::Head) => (None, false),
            Some(leg) => {
                let other = leg.opposite();
                let place = model.signals[..signal]
                    .iter()
                    .filter(|x| x.id.leg == Some(leg))
                    .count();
                let measured: Vec<usize> = (0..model.signals.len())
                    .filter(|&i| model.signals[i].id.leg == Some(other))
                    .collect();
                match measured.get(place) {
                    Some(&i) => (Some(arms(i, model.signals[i].id.name.clone(), 0.0)?), false),
                    None if measured.is_empty() => {
                        let name = s.id.name.replacen(leg.name(), other.name(), 1);
                        (Some(arms(signal, name, l / 2.0)?), true)
                    }
                    None => (None, false),
                }
            }
        };
        let lag_stride = opposite.as_ref().map_or(0.0, |o| {
            ((this.phase_at_zero_rad - o.phase_at_zero_rad) / std::f64::consts::TAU).rem_euclid(1.0)
        });
        let reach = std::iter::once(&this)
            .chain(opposite.as_ref())
            .flat_map(|p| p.tips.iter())
            .map(|t| t[0].hypot(t[1]))
            .fold(0.0, f64::max);
        Ok(PhasorPair {
            this,
            opposite,
            twin,
            lag_stride,
            reach,
        })
    }

    /// The model on screen with `edits` applied, cut to `components` bins (`R H`).
    ///
    /// # Errors
    ///
    /// Nothing shown, or an edit [`apply_edits`] refuses.
    pub fn studio_model(&self, edits: &[HarmonicEdit], components: usize) -> Result<GaitModel> {
        let model = self.model().ok_or_else(super::no_file)?;
        apply_edits(model, edits, components)
    }

    /// The model the studio's walk plays: every component with `edits` applied, and a
    /// thesis-exact model's unscaled `|X|` scaled back by `2 / N` (its bin 0 stays dropped),
    /// so that it walks like the series the studio draws instead of leaving the screen.
    ///
    /// # Errors
    ///
    /// As [`Session::studio_model`].
    pub fn walk_model(&self, edits: &[HarmonicEdit]) -> Result<GaitModel> {
        let full = self.model().map_or(0, |m| m.components);
        let mut model = self.studio_model(edits, full)?;
        if model.thesis_exact {
            let scale = self.harmonics_of(0)?.1;
            for s in &mut model.signals {
                s.amplitude.iter_mut().for_each(|a| *a *= scale);
            }
        }
        Ok(model)
    }

    /// The link fragment's value for the edited model cut to `components` bins, with the rig
    /// when [`Session::share_link`] would carry it.
    ///
    /// # Errors
    ///
    /// As [`Session::studio_model`].
    pub fn studio_link(&self, edits: &[HarmonicEdit], components: usize) -> Result<String> {
        let model = self.studio_model(edits, components)?;
        match self.shared_rig() {
            Some(rig) => gaitwave::link::encode_walk(&model, rig),
            None => gaitwave::link::encode(&model),
        }
    }

    /// A text of the edited model cut to `components` bins by its kind's name: `link`
    /// ([`Session::studio_link`]), `json`, `csv` or `note`.
    ///
    /// # Errors
    ///
    /// An unknown kind, or what that text's function refuses.
    pub fn studio_text(
        &self,
        kind: &str,
        edits: &[HarmonicEdit],
        components: usize,
    ) -> Result<String> {
        match kind {
            "link" => self.studio_link(edits, components),
            "json" => self.studio_json(edits, components),
            "csv" => self.studio_csv(edits, components),
            "note" => self.studio_note(edits, components),
            _ => Err(Error::analysis(format!(
                "studioText: kind must be link, json, csv or note, got {kind:?}"
            ))),
        }
    }

    /// A sentence for an export's header: the H kept, the bins that is, and the edits.
    ///
    /// # Errors
    ///
    /// Nothing shown.
    pub fn studio_note(&self, edits: &[HarmonicEdit], components: usize) -> Result<String> {
        let model = self.model().ok_or_else(super::no_file)?;
        let r = model.repeats.max(1);
        let k = components.min(model.components);
        let mut note = format!(
            "as on screen: H = {} stride harmonics (K = {k} of the model's {} FFT bins, R = {r})",
            k / r,
            model.components
        );
        let said: Vec<String> = edits
            .iter()
            .map(|e| match e.off {
                true => format!("{} harmonic {} off", e.signal, e.harmonic),
                false => format!(
                    "{} harmonic {} x{:.3} {:+.3} rad",
                    e.signal, e.harmonic, e.gain, e.shift_rad
                ),
            })
            .collect();
        if said.is_empty() {
            note.push_str("; no harmonic edited");
        } else {
            note.push_str(&format!("; edited: {}", said.join(", ")));
        }
        Ok(note)
    }

    /// The model JSON (`docs/model-json.md`) of the edited model cut to `components` bins,
    /// with a `studio` object saying so (`harmonics`, `components`, `edits`, `note`).
    ///
    /// # Errors
    ///
    /// As [`Session::studio_model`].
    pub fn studio_json(&self, edits: &[HarmonicEdit], components: usize) -> Result<String> {
        let model = self.studio_model(edits, components)?;
        let note = self.studio_note(edits, components)?;
        Ok(gaitwave::export::json::to_studio_json(&model, edits, &note))
    }

    /// The CSV of every stage (`gaitwave::export::csv`) with the edited model cut to
    /// `components` bins in its model columns, and a `#` line saying so.
    ///
    /// # Errors
    ///
    /// No file shown (a model alone has no stages to write), or an edit refused.
    pub fn studio_csv(&self, edits: &[HarmonicEdit], components: usize) -> Result<String> {
        let a = self.analysis.as_ref().ok_or_else(super::no_file)?;
        let mut edited = a.clone();
        edited.model = self.studio_model(edits, components)?;
        let note = self.studio_note(edits, components)?;
        Ok(format!(
            "# {note}\n{}",
            gaitwave::export::csv::to_csv(&edited)
        ))
    }

    /// The model on screen and its signal `signal`.
    fn model_signal(&self, signal: usize) -> Result<(&GaitModel, &gaitwave::model::SignalModel)> {
        let model = self.model().ok_or_else(super::no_file)?;
        let s = model.signals.get(signal).ok_or_else(|| {
            Error::analysis(format!(
                "signal: no signal {signal}, the model has {}",
                model.signals.len()
            ))
        })?;
        Ok((model, s))
    }

    /// The unedited harmonics of one signal and the factor put on its amplitudes.
    fn harmonics_of(&self, signal: usize) -> Result<(Harmonics, f64)> {
        let (model, s) = self.model_signal(signal)?;
        let samples = self
            .analysis
            .as_ref()
            .map_or(DEFAULT_SAMPLES, |a| a.settings.samples);
        let scale = if model.thesis_exact {
            2.0 / samples as f64
        } else {
            1.0
        };
        Ok((
            Harmonics::of(s, model.stride_frames, model.repeats, scale),
            scale,
        ))
    }
}

/// Checks a studio curve's number of points.
fn check_samples(samples: usize) -> Result<()> {
    if (8..=MAX_STUDIO_SAMPLES).contains(&samples) {
        return Ok(());
    }
    Err(Error::analysis(format!(
        "studio: samples must be 8 to {MAX_STUDIO_SAMPLES}, got {samples}"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use gaitwave::settings::{Options, Settings};
    use gaitwave::testing::four_leg_model;

    const JONES: &str = gaitwave_fixtures::JONES;

    fn jones(thesis_exact: bool) -> Session {
        let o = Options {
            fps: Some(15.0),
            thesis_exact: Some(thesis_exact),
            ..Default::default()
        };
        let settings = Settings {
            keep_grids: false,
            ..Settings::from_options(&o).unwrap()
        };
        let mut s = Session::new();
        s.load(JONES, &settings).unwrap();
        s
    }

    #[test]
    fn a_file_s_harmonics_rebuild_its_stride_and_a_handful_hold_most_of_the_energy() {
        let mut s = jones(false);
        let st = s.studio(0, &[], 256).unwrap();
        assert_eq!(st.repeats, 5);
        assert_eq!(st.max_harmonic, 50);
        assert_eq!(st.curve.rms.len(), 51);
        // Errors fall from H = 0 to 50, and by H = 50 the series is the signal.
        assert!(
            st.curve.rms[50] < 0.05 * st.curve.rms[0],
            "{:?}",
            &st.curve.rms[..6]
        );
        assert!(
            st.curve.energy_pct[6] > 95.0,
            "{:?}",
            &st.curve.energy_pct[..8]
        );
        assert!((st.curve.energy_pct[50] - 100.0).abs() < 1e-9);
        let c = s.studio_curves(0, 50, Some(1), &[], 256).unwrap();
        let e = gaitwave::model::error_between(&c.partial, &st.reference);
        assert!((e.rms - st.curve.rms[50]).abs() < 1e-9);
        assert_eq!(c.cosine.unwrap().len(), 256);
        let name = st.name.clone();
        let off = [HarmonicEdit {
            signal: name,
            harmonic: 1,
            off: true,
            gain: 1.0,
            shift_rad: 0.0,
        }];
        let csv = s.studio_csv(&off, 20).unwrap();
        assert!(
            csv.starts_with("# as on screen: H = 4 stride harmonics (K = 20"),
            "{}",
            &csv[..90]
        );
        assert_ne!(csv, s.studio_csv(&[], 250).unwrap());
    }

    #[test]
    fn the_opposite_leg_lags_about_half_a_stride() {
        let s = jones(false);
        let m = s.model().unwrap();
        let knee = m
            .signals
            .iter()
            .position(|x| x.id.name.contains("LeftKnee"))
            .unwrap();
        let p = s.studio_phasors(knee, 1.3, 5, &[]).unwrap();
        let o = p.opposite.as_ref().expect("the right leg was tracked");
        assert!(o.name.contains("Right"), "{}", o.name);
        assert!(!p.twin);
        assert!((p.lag_stride - 0.5).abs() < 0.15, "lag {}", p.lag_stride);
        assert_eq!(p.this.tips.len(), 6);
        assert!(p.reach > 1.0);
        assert!(s.studio_phasors(knee, f64::NAN, 5, &[]).is_err());
    }

    #[test]
    fn an_untracked_opposite_leg_is_the_half_stride_twin() {
        let mut s = Session::new();
        let mut m = four_leg_model();
        m.signals.retain(|x| x.id.leg.is_some_and(|l| l.is_left()));
        s.show_model(m, None).unwrap();
        let p = s.studio_phasors(0, 0.4, 4, &[]).unwrap();
        assert!(p.twin);
        assert!((p.lag_stride - 0.5).abs() < 1e-9, "{}", p.lag_stride);
        assert!(p.opposite.unwrap().name.starts_with("front-right."));
    }

    #[test]
    fn thesis_mode_is_scaled_back_to_the_series() {
        let mut plain = jones(false);
        let mut thesis = jones(true);
        let a = plain.studio(0, &[], 128).unwrap();
        let b = thesis.studio(0, &[], 128).unwrap();
        assert!(b.thesis_exact && b.amplitude_scale < 1e-3);
        // Same harmonics once scaled, but no mean.
        assert!((a.amplitude[1] - b.amplitude[1]).abs() < 1e-6 * a.amplitude[1]);
        assert_eq!(b.amplitude[0], 0.0);
        assert!(
            b.curve.rms[50] < a.curve.rms[0],
            "a sane error, not N/2 times too large"
        );
    }

    #[test]
    fn edits_reach_the_curves_the_model_and_the_link() {
        let mut s = Session::new();
        s.show_model(four_leg_model(), None).unwrap();
        let name = s.model().unwrap().signals[1].id.name.clone();
        let off = vec![HarmonicEdit {
            signal: name,
            harmonic: 1,
            off: true,
            gain: 1.0,
            shift_rad: 0.0,
        }];
        let st = s.studio(1, &off, 64).unwrap();
        assert_eq!(st.amplitude[1], 0.0);
        assert_eq!(st.full_amplitude[1], 20.0);
        let plain = s.studio_curves(1, 4, None, &[], 64).unwrap();
        let edited = s.studio_curves(1, 4, None, &off, 64).unwrap();
        assert_ne!(plain.partial, edited.partial);
        let m = s.studio_model(&off, 10).unwrap();
        assert_eq!((m.components, m.signals[1].amplitude[5]), (10, 0.0));
        let link = s.studio_link(&off, 10).unwrap();
        let (back, _) = gaitwave::link::decode_walk(&link).unwrap();
        assert_eq!(back.components, 10);
        assert!(back.signals[1].amplitude[5].abs() < 1e-6);
        let json = s.studio_json(&off, 10).unwrap();
        assert!(json.starts_with("{\n  \"studio\": {"), "{}", &json[..80]);
        // The note's line as serde_json wrote it (keys sorted, compact).
        let m10 = s.studio_model(&off, 10).unwrap();
        let studio = serde_json::json!({
            "harmonics": m10.components / m10.repeats.max(1),
            "components": m10.components,
            "edits": &off,
            "note": s.studio_note(&off, 10).unwrap(),
        });
        assert!(json.starts_with(&format!("{{\n  \"studio\": {studio},\n")));
        assert!(json.contains("harmonic 1 off") && json.contains("H = 2 stride harmonics"));
        let back = gaitwave::export::json::from_json(&json).unwrap();
        assert_eq!(back.components, 10);
        assert!(s.studio_csv(&off, 10).is_err(), "a model alone has no CSV");
        assert!(s.studio(1, &[], 4).is_err());
        assert!(s.studio(99, &[], 64).is_err());
        // The texts by their kind's name, as the JS `studioText` asks for them.
        assert_eq!(s.studio_text("link", &off, 10).unwrap(), link);
        assert_eq!(s.studio_text("json", &off, 10).unwrap(), json);
        assert_eq!(
            s.studio_text("note", &off, 10).unwrap(),
            s.studio_note(&off, 10).unwrap()
        );
        assert!(s.studio_text("csv", &off, 10).is_err());
        assert_eq!(
            s.studio_text("pdf", &off, 10).unwrap_err().to_string(),
            "studioText: kind must be link, json, csv or note, got \"pdf\""
        );
    }
}
