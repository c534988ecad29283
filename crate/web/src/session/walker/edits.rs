//! The walker playing an edited model: the studio's harmonic edits
//! ([`gaitwave::harmonics::apply_edits`]) reach the walk without a new walker, so the camera and
//! the twins' choice stay.

use super::{default_camera, left_only, planter, Walker};
use gaitwave::error::{Error, Result};
use gaitwave::model::GaitModel;

impl Walker {
    /// Plays `model` in place of the one the walker was made with, at the K asked for; it
    /// must be the same model's signals (same names, order and stride), edited.
    ///
    /// # Errors
    ///
    /// A model of other signals, stride or frame rate.
    pub fn set_model(&mut self, model: GaitModel) -> Result<()> {
        let same = model.signals.len() == self.full.signals.len()
            && model.stride_frames == self.full.stride_frames
            && model.repeats == self.full.repeats
            && model.fps == self.full.fps
            && model
                .signals
                .iter()
                .zip(&self.full.signals)
                .all(|(a, b)| a.id == b.id);
        if !same {
            return Err(Error::analysis(
                "walk: the edited model must have the walk's own signals and stride",
            ));
        }
        self.full = model;
        let k = self.k;
        self.measured.set_model(self.full.with_components(k));
        self.planted.0 = planter(&self.measured);
        if let Some(twins) = &mut self.twins {
            twins.set_model(left_only(&self.full.with_components(k)));
            self.planted.1 = Some(planter(twins));
        }
        // The camera looks where the new walk's ground is (a thesis model scaled back walks
        // far from where its unscaled one did); its angles and distance stay the user's.
        self.camera.target = default_camera(&self.measured).target;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::session::walker::Walker;
    use gaitwave::harmonics::{apply_edits, HarmonicEdit};
    use gaitwave::rig::defaults::default_rig;
    use gaitwave::testing::four_leg_model;

    #[test]
    fn an_edited_model_changes_the_pose_and_a_foreign_one_is_refused() {
        let model = four_leg_model();
        let rig = default_rig(&model).expect("a rig");
        let mut walker = Walker::new(rig, model.clone(), None);
        let before = walker.pose(0.3);
        let off: Vec<HarmonicEdit> = model
            .signals
            .iter()
            .map(|s| HarmonicEdit {
                signal: s.id.name.clone(),
                harmonic: 1,
                off: true,
                gain: 1.0,
                shift_rad: 0.0,
            })
            .collect();
        walker
            .set_model(apply_edits(&model, &off, model.components).unwrap())
            .unwrap();
        assert_ne!(
            walker.pose(0.3),
            before,
            "harmonic 1 turned off moves the legs"
        );
        walker.set_model(model.clone()).unwrap();
        assert_eq!(
            walker.pose(0.3),
            before,
            "the unedited model walks as before"
        );
        let mut other = model.clone();
        other.stride_frames += 1;
        assert!(walker.set_model(other).is_err());
        // The camera's target follows the walk's ground; its angles stay.
        walker.orbit(10.0, 5.0);
        let turned = *walker.camera();
        walker.set_model(model.clone()).unwrap();
        assert_eq!(
            (walker.camera().yaw_deg, walker.camera().pitch_deg),
            (turned.yaw_deg, turned.pitch_deg)
        );
    }
}
