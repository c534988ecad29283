//! The words and numbers on a chart: axis labels of a signal, numbers for captions and ticks.

use crate::kinematics::{Signal, SignalId};

/// The axis label of a signal's values: its quantity and unit, `angle (deg)`.
pub fn value_label(signal: &Signal) -> String {
    format!("{} ({})", signal.id.kind.name(), signal.id.unit)
}

/// The axis label of a conditioned signal (bias removed): `angle - bias (deg)`.
pub fn conditioned_label(signal: &Signal) -> String {
    conditioned_label_of(&signal.id)
}

/// [`conditioned_label`] of a signal known by its identity alone (a model shown alone).
pub fn conditioned_label_of(id: &SignalId) -> String {
    format!("{} - bias ({})", id.kind.name(), id.unit)
}

/// A number for a caption: at most `digits` decimals, trailing zeros dropped (`15`, `2.4`).
pub fn fmt_num(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// An axis tick: `20`, not `20.0` (plotters' default for f64 axes).
pub(crate) fn tick(v: &f64) -> String {
    let t = fmt_num(*v, 4);
    if t == "-0" {
        "0".to_string()
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_whole_where_they_can_be() {
        assert_eq!(tick(&-0.00001), "0");
        assert_eq!(tick(&20.0), "20");
    }
}
