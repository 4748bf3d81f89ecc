//! Energy accounting, the same for every plant: three instantaneous powers (what the drives
//! supply, what the external loads take, what the components dissipate), their five integrals
//! (positive and negative parts apart, so that resistive and assistive phases are told apart),
//! the stored energy the balance implies and the cycle efficiency. Names and descriptions are
//! declared here once, so that every FMU spells them alike (`energy.<name>`).

use serde::{Deserialize, Serialize};

/// The energy integrals, J, in the order of [`rates`].
pub const ENERGIES: &[(&str, &str)] = &[
    ("E_supplied", "energy the drives supplied while motoring"),
    ("E_regenerated", "energy the drives took back while regenerating"),
    ("E_delivered", "energy delivered to external loads (resistive phases)"),
    ("E_assisted", "energy external loads gave to the plant (assistive phases)"),
    ("E_loss", "energy dissipated in the components"),
];

/// The instantaneous powers, W.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Powers {
    /// Supplied by the drives; negative while regenerating.
    pub supplied: f64,
    /// Delivered to external loads; negative when the loads drive the plant.
    pub delivered: f64,
    /// Dissipated in all components.
    pub loss: f64,
}

/// d/dt of the integrals of `ENERGIES`.
pub fn rates(p: Powers) -> [f64; 5] {
    [p.supplied.max(0.0), (-p.supplied).max(0.0), p.delivered.max(0.0), (-p.delivered).max(0.0), p.loss]
}

/// One output of the accounting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EnergyOutput {
    PowerSupplied,
    PowerDelivered,
    PowerLoss,
    /// One of `ENERGIES`.
    Integral(usize),
    Stored,
    CycleEfficiency,
}

/// The outputs other than the integrals: (output, name, unit, description).
const DERIVED: &[(EnergyOutput, &str, &str, &str)] = &[
    (EnergyOutput::PowerSupplied, "P_supplied", "W", "power the drives supply (negative: regenerating)"),
    (EnergyOutput::PowerDelivered, "P_delivered", "W", "power delivered to external loads (negative: the loads drive)"),
    (EnergyOutput::PowerLoss, "P_loss", "W", "power dissipated in all components"),
    (EnergyOutput::Stored, "E_stored", "J", "energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss"),
    (EnergyOutput::CycleEfficiency, "eta_cycle", "1", "cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases"),
];

impl EnergyOutput {
    /// Every output, in the order an FMU lists them.
    pub fn all() -> impl Iterator<Item = EnergyOutput> {
        DERIVED.iter().map(|d| d.0).chain((0..ENERGIES.len()).map(EnergyOutput::Integral))
    }

    /// Whether it comes from the integrals (0 unless the counters are on), not the powers alone.
    pub fn integrated(self) -> bool {
        matches!(self, EnergyOutput::Integral(_) | EnergyOutput::Stored | EnergyOutput::CycleEfficiency)
    }

    /// (variable name, unit, description).
    pub fn describe(self) -> (String, &'static str, &'static str) {
        match self {
            EnergyOutput::Integral(k) => (format!("energy.{}", ENERGIES[k].0), "J", ENERGIES[k].1),
            o => {
                let (_, name, unit, description) =
                    DERIVED.iter().find(|d| d.0 == o).expect("every output is declared");
                (format!("energy.{name}"), unit, description)
            }
        }
    }

    /// The value from the integrals (in the order of `ENERGIES`) and the powers now.
    pub fn value(self, integrals: &[f64], p: Powers) -> f64 {
        let [sup, regen, del, assist, lost] =
            [integrals[0], integrals[1], integrals[2], integrals[3], integrals[4]];
        match self {
            EnergyOutput::PowerSupplied => p.supplied,
            EnergyOutput::PowerDelivered => p.delivered,
            EnergyOutput::PowerLoss => p.loss,
            EnergyOutput::Integral(k) => integrals[k],
            EnergyOutput::Stored => sup - regen - del + assist - lost,
            EnergyOutput::CycleEfficiency if sup + assist > 0.0 => (del + regen) / (sup + assist),
            EnergyOutput::CycleEfficiency => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stored_energy_and_efficiency_follow_the_balance() {
        // A lift (1000 J supplied, 800 J into the load) and a lowering (600 J back from the load,
        // 450 J regenerated): 350 J lost; nothing stays stored.
        let e = [1000.0, 450.0, 800.0, 600.0, 350.0];
        let p = Powers::default();
        assert_eq!(EnergyOutput::Stored.value(&e, p), 0.0);
        // (800 + 450) / (1000 + 600)
        assert_eq!(EnergyOutput::CycleEfficiency.value(&e, p), 1250.0 / 1600.0);
        assert_eq!(rates(Powers { supplied: -2.0, delivered: 3.0, loss: 1.0 }), [0.0, 2.0, 3.0, 0.0, 1.0]);
    }

    #[test]
    fn every_output_has_a_distinct_name() {
        let names: Vec<String> = EnergyOutput::all().map(|o| o.describe().0).collect();
        assert_eq!(names.len(), 10);
        for (i, n) in names.iter().enumerate() {
            assert!(!names[i + 1..].contains(n), "{n}");
        }
    }
}
