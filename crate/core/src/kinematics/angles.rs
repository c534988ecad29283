//! Joint angles and root translations: the signals of each chain, measured on the points'
//! paths in the frame kinematics set up (y up, forward +x).

use super::filters::{despike, unwrap_deg};
use super::{PointPath, Signal, SignalId, SignalKind};
use crate::chains::{clip, Chain};

/// Signed angle from `v1` to `v2` in degrees, in [0, 360).
///
/// Each vector is first divided by its largest component (which leaves the angle as it is), so
/// that the products below cannot overflow, whatever the coordinates' size.
pub fn signed_angle_deg(v1: [f64; 2], v2: [f64; 2]) -> f64 {
    let unit = |v: [f64; 2]| {
        // `f64::max` (the other one when one is NaN), written out: wasm calls a library
        // function for it.
        let (a, b) = (v[0].abs(), v[1].abs());
        let m = if a.is_nan() || b > a { b } else { a };
        if m > 0.0 && m.is_finite() {
            [v[0] / m, v[1] / m]
        } else {
            v
        }
    };
    let (v1, v2) = (unit(v1), unit(v2));
    let cross = v1[0] * v2[1] - v1[1] * v2[0];
    let dot = v1[0] * v2[0] + v1[1] * v2[1];
    let a = cross.atan2(dot).to_degrees();
    if a < 0.0 {
        a + 360.0
    } else {
        a
    }
}

/// The signals of every chain, chain by chain: its joint angles (root first), then its root's
/// translation against the centre of mass `com_px` (one point per kept frame). Spikes replaced
/// (with `despike_deg`) are listed in `warnings`.
pub(super) fn chain_signals(
    chains: &[Chain],
    paths: &[PointPath],
    com_px: &[[f64; 2]],
    despike_deg: Option<f64>,
    warnings: &mut Vec<String>,
) -> Vec<Signal> {
    let find = |name: &str| -> &PointPath {
        // Every chain point is in `paths` by construction.
        paths.iter().find(|p| p.name == name).unwrap_or(&paths[0])
    };
    let mut signals = Vec::new();
    let mut spike_notes = Vec::new();
    // The body's rear end, which a head chain's root angle is measured towards.
    let rear_root = chains
        .iter()
        .find(|c| c.leg.is_rear())
        .map(|c| find(&c.points[0]));
    for c in chains {
        let pts: Vec<&PointPath> = c.points.iter().map(|p| find(p)).collect();
        let body_axis = rear_root.filter(|r| c.leg.is_head() && r.name != pts[0].name);
        joint_angles(
            c,
            &pts,
            body_axis,
            despike_deg,
            &mut signals,
            &mut spike_notes,
        );
        let root = pts[0];
        // A head chain rooted where a leg is (the withers) leaves the translation to the leg.
        let shared_root = c.leg.is_head()
            && chains
                .iter()
                .any(|d| !d.leg.is_head() && d.points[0] == root.name);
        if !shared_root {
            root_translation(c, root, com_px, &mut signals);
        }
    }
    if !spike_notes.is_empty() {
        warnings.push(format!(
            "replaced tracking glitches (angle spikes) by interpolation: {}",
            spike_notes.join(", ")
        ));
    }
    signals
}

/// The joint angles of one chain whose points' paths are `pts`, root first, pushed onto
/// `signals`; `body_axis` is the point a head chain's root angle is measured towards. The
/// joints whose spikes were replaced go into `spike_notes`.
fn joint_angles(
    c: &Chain,
    pts: &[&PointPath],
    body_axis: Option<&PointPath>,
    despike_deg: Option<f64>,
    signals: &mut Vec<Signal>,
    spike_notes: &mut Vec<String>,
) {
    let n = pts[0].x_px.len();
    for j in 0..pts.len() - 1 {
        let mut values: Vec<f64> = (0..n)
            .map(|f| {
                let joint = at(pts[j], f);
                let v2 = sub(at(pts[j + 1], f), joint);
                // The root has no parent: a leg's angle is taken from the backward
                // horizontal, the head's from the body's backward axis.
                let v1 = if j == 0 {
                    body_axis.map_or([-1.0, 0.0], |r| sub(at(r, f), joint))
                } else {
                    sub(at(pts[j - 1], f), joint)
                };
                signed_angle_deg(v1, v2)
            })
            .collect();
        unwrap_deg(&mut values);
        let spikes = despike_deg.map_or(0, |d| despike(&mut values, d));
        if spikes > 0 {
            spike_notes.push(format!("{}.{} {spikes}", c.leg, clip(&pts[j].name)));
        }
        let filled = spikes
            + pts[j.saturating_sub(1)..=j + 1]
                .iter()
                .map(|p| p.filled_frames)
                .max()
                .unwrap_or(0);
        signals.push(Signal {
            id: SignalId {
                name: format!("{}.{}.angle", c.leg, pts[j].name),
                leg: Some(c.leg),
                joint: pts[j].name.clone(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            values,
            filled_frames: filled,
        });
    }
}

/// The x and y translations of a chain's root against the centre of mass, px, pushed onto
/// `signals`.
fn root_translation(c: &Chain, root: &PointPath, com_px: &[[f64; 2]], signals: &mut Vec<Signal>) {
    for (kind, axis) in [(SignalKind::X, 0), (SignalKind::Y, 1)] {
        signals.push(Signal {
            id: SignalId {
                name: format!("{}.{}.{}", c.leg, root.name, kind.name()),
                leg: Some(c.leg),
                joint: root.name.clone(),
                kind,
                unit: "px".into(),
            },
            values: com_px
                .iter()
                .enumerate()
                .map(|(f, com)| at(root, f)[axis] - com[axis])
                .collect(),
            filled_frames: root.filled_frames,
        });
    }
}

/// A path's point at kept frame `f`, px.
fn at(p: &PointPath, f: usize) -> [f64; 2] {
    [p.x_px[f], p.y_px[f]]
}

/// `a - b`.
fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_do_not_overflow() {
        // Issue 15, case 2: at 1e153 px and beyond, cross and dot overflowed to NaN.
        for scale in [1.0, 1e153, 1e200, 1e300, 1e-300] {
            let a = signed_angle_deg([scale, 0.0], [0.0, scale]);
            assert!((a - 90.0).abs() < 1e-9, "{scale}: {a}");
            let b = signed_angle_deg([-scale, scale], [scale, 0.0]);
            assert!((b - 225.0).abs() < 1e-9, "{scale}: {b}");
        }
    }

    #[test]
    fn angles_are_signed_and_stable() {
        assert!((signed_angle_deg([1.0, 0.0], [0.0, 1.0]) - 90.0).abs() < 1e-12);
        assert!((signed_angle_deg([1.0, 0.0], [0.0, -1.0]) - 270.0).abs() < 1e-12);
        assert!((signed_angle_deg([1.0, 0.0], [-1.0, 1e-12]) - 180.0).abs() < 1e-6);
        // Over-extension past 180 degrees stays distinct from the folded angle.
        let over = signed_angle_deg([1.0, 0.0], [-1.0, -0.1]);
        assert!(over > 180.0 && over < 190.0, "{over}");
    }
}
