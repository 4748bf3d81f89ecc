//! Cavitation is reported, not modelled: the plants' pressures may fall below what oil can hold
//! (its air comes out, then it vaporises) and even below zero. A watch over a run's pressures says
//! the first time each one falls below `P_CAVITATION`.

use serde::{Deserialize, Serialize};

/// Below this absolute pressure mineral oil releases its air and then vaporises (cavitation),
/// which the models do not describe: their pressures may go on falling, even below zero, Pa.
pub const P_CAVITATION: f64 = 1e4;

/// Watches pressures for falling below `P_CAVITATION`: one message per pressure and run, the
/// first time. Once a model cavitates it tends to oscillate through the threshold (nothing holds
/// the pressure at the vapour pressure), and a message per crossing would only repeat itself.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CavitationWatch {
    reported: Vec<bool>,
}

impl CavitationWatch {
    /// The messages for the pressures `(name, p)` at time `t` (always in the same order).
    pub fn check<'a>(&mut self, t: f64, pressures: impl IntoIterator<Item = (&'a str, f64)>) -> Vec<String> {
        let mut messages = Vec::new();
        for (i, (name, p)) in pressures.into_iter().enumerate() {
            if self.reported.len() <= i {
                self.reported.resize(i + 1, false);
            }
            if p < P_CAVITATION && !self.reported[i] {
                messages.push(format!(
                    "{name}: pressure {p:.4e} Pa at t = {t} s is below {P_CAVITATION:.0e} Pa absolute, where the \
                     oil would cavitate; the model does not describe cavitation, so its results are not \
                     physical while it stays there (reported once per run)"
                ));
                self.reported[i] = true;
            }
        }
        messages
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cavitation_is_reported_once_per_pressure() {
        let mut w = CavitationWatch::default();
        assert!(w.check(0.0, [("A", 5e5), ("B", 2e5)]).is_empty());
        let m = w.check(0.1, [("A", 5e5), ("B", -3e4)]);
        assert_eq!(m.len(), 1);
        assert!(m[0].starts_with("B: pressure -3.0000e4 Pa at t = 0.1 s"), "{}", m[0]);
        assert!(w.check(0.2, [("A", 5e5), ("B", 5e3)]).is_empty(), "still below: no repeat");
        assert!(w.check(0.3, [("A", 5e5), ("B", 2e5)]).is_empty());
        let m = w.check(0.4, [("A", 9e3), ("B", 9e3)]);
        assert_eq!(m.len(), 1, "A for the first time, B again: {m:?}");
        assert!(m[0].starts_with("A: "), "{m:?}");
    }
}
