//! The gait events as a model records them (docs/model-json.md): what the footfalls of the
//! clip were, in the model's frames.

use super::{ModelEvents, ModelLegEvents};
use crate::gait::{stride::kept_bounds, GaitEvents};

impl ModelEvents {
    /// The events of a clip whose kept frames start at file frame `first_row`, in kept
    /// frames (`startFrame`'s count), with the cycles the mean stride averaged (already kept
    /// frames); `None` when no foot gave a stance.
    pub fn from_gait(
        gait: &GaitEvents,
        first_row: usize,
        mean_cycles: &[(usize, usize)],
    ) -> Option<ModelEvents> {
        if gait.legs.iter().all(|l| l.stances.is_empty()) {
            return None;
        }
        let kept = |spans: Vec<(usize, usize)>| -> Vec<[usize; 2]> {
            kept_bounds(&spans, first_row)
                .into_iter()
                .map(|(a, b)| [a, b])
                .collect()
        };
        Some(ModelEvents {
            gait: gait.gait.map(|g| g.name.name().to_string()),
            hind_duty_factor: gait.gait.map(|g| g.hind_duty_factor),
            fore_lag_fraction: gait.gait.map(|g| g.fore_lag_fraction),
            legs: gait
                .legs
                .iter()
                .map(|l| ModelLegEvents {
                    leg: l.leg,
                    duty_factor: l.duty_factor,
                    stances: kept(
                        l.stances
                            .iter()
                            .map(|s| (s.start_frame, s.end_frame))
                            .collect(),
                    ),
                    cycles: kept(l.cycles.iter().map(|c| c.bounds()).collect()),
                })
                .collect(),
            mean_cycles: mean_cycles.iter().map(|&(a, b)| [a, b]).collect(),
            // The signals' spread is the pipeline's to add: the events do not know it.
            spread: Vec::new(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::Leg;
    use crate::gait::{cycles::LegEvents, stance::Stance};

    fn stance(start_frame: usize, end_frame: usize, next: Option<usize>) -> Stance {
        Stance {
            start_frame,
            end_frame,
            next_strike_frame: next,
        }
    }

    #[test]
    fn no_stance_no_events() {
        assert_eq!(ModelEvents::from_gait(&GaitEvents::default(), 0, &[]), None);
    }

    #[test]
    fn the_events_are_counted_from_the_first_kept_frame() {
        let stances = vec![
            stance(12, 20, Some(30)),
            stance(30, 38, Some(48)),
            stance(48, 56, None),
        ];
        let gait = GaitEvents {
            legs: vec![LegEvents::new(Leg::RearLeft, stances, 15.0)],
            phases: None,
            gait: None,
        };
        let e = ModelEvents::from_gait(&gait, 10, &[(2, 20)]).unwrap();
        assert_eq!(e.gait, None);
        assert_eq!(e.legs.len(), 1);
        assert_eq!(e.legs[0].leg, Leg::RearLeft);
        assert_eq!(e.legs[0].stances, [[2, 10], [20, 28], [38, 46]]);
        assert_eq!(e.legs[0].cycles, [[2, 20], [20, 38]]);
        assert_eq!(e.mean_cycles, [[2, 20]]);
        // Stance time over cycle time: 16 of 36 frames.
        assert!((e.legs[0].duty_factor.unwrap() - 16.0 / 36.0).abs() < 1e-9);
    }
}
