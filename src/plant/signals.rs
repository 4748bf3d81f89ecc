//! The plant's observable signals: the contract outputs of SPEC.md and the flows and forces that
//! show which part does what. Declared once here; the FMU's outputs come from this table.

use super::{loss, state, Drive, Evaluation, PowerFlows};

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Signal {
    XRod,
    VRod,
    PA,
    PB,
    PR,
    MotorTorque,
    MotorSpeed,
    TShaft,
    QPumpA,
    QPumpB,
    QLeakA,
    QLeakB,
    QCheckA,
    QCheckB,
    QReliefA,
    QReliefB,
    VOil,
    FFriction,
    FEnd,
    PLoss,
    PShaft,
    PHydraulic,
    PCylinder,
    PLoad,
    /// A part's dissipated power (an index of `plant::loss`).
    Loss(usize),
}

pub struct SignalSpec {
    pub signal: Signal,
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// Whether the signal is an output of that drive (the shaft quantity that is not an input).
    pub speed: bool,
    pub torque: bool,
}

const fn both(
    signal: Signal,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
) -> SignalSpec {
    SignalSpec { signal, name, unit, description, speed: true, torque: true }
}

pub const SIGNALS: &[SignalSpec] = &[
    both(Signal::XRod, "x_rod", "m", "rod position, 0 = fully retracted"),
    both(Signal::VRod, "v_rod", "m/s", "rod velocity, + extending"),
    both(Signal::PA, "p_A", "Pa", "absolute pressure of chamber A (piston side) with its hose"),
    both(Signal::PB, "p_B", "Pa", "absolute pressure of chamber B (rod side) with its hose"),
    both(Signal::PR, "p_R", "Pa", "absolute pressure of the accumulator (reservoir)"),
    SignalSpec {
        signal: Signal::MotorTorque,
        name: "motor_torque",
        unit: "N.m",
        description: "torque the motor delivers to hold the imposed speed",
        speed: true,
        torque: false,
    },
    SignalSpec {
        signal: Signal::MotorSpeed,
        name: "motor_speed",
        unit: "rad/s",
        description: "shaft speed, + moves oil from the accumulator into chamber A",
        speed: false,
        torque: true,
    },
    both(Signal::TShaft, "T_shaft", "N.m", "torque taken from the shaft by the pumps and their friction"),
    both(Signal::QPumpA, "pump_A.q", "m3/s", "net flow of pump A into chamber A (geometric minus leakage)"),
    both(Signal::QPumpB, "pump_B.q", "m3/s", "net flow of chamber B into pump B (geometric plus leakage)"),
    both(Signal::QLeakA, "pump_A.q_leak", "m3/s", "total leakage of pump A to the accumulator"),
    both(Signal::QLeakB, "pump_B.q_leak", "m3/s", "total leakage of pump B to the accumulator"),
    both(
        Signal::QCheckA,
        "check_valve_A.q",
        "m3/s",
        "flow through the check valve from the accumulator into A",
    ),
    both(
        Signal::QCheckB,
        "check_valve_B.q",
        "m3/s",
        "flow through the check valve from the accumulator into B",
    ),
    both(
        Signal::QReliefA,
        "relief_valve_A.q",
        "m3/s",
        "flow through the relief valve from A to the accumulator",
    ),
    both(
        Signal::QReliefB,
        "relief_valve_B.q",
        "m3/s",
        "flow through the relief valve from B to the accumulator",
    ),
    both(Signal::VOil, "accumulator.V_oil", "m3", "oil volume in the accumulator"),
    both(
        Signal::FFriction,
        "cylinder.F_friction",
        "N",
        "total friction force on the rod (viscous and effects), opposing extension",
    ),
    both(Signal::FEnd, "cylinder.F_end", "N", "end-stop force on the rod, + extending"),
    both(
        Signal::PLoss,
        "P_loss",
        "W",
        "power dissipated in the oil: leakage and valve flows through their pressure drops, rod and shaft friction",
    ),
    both(
        Signal::PShaft,
        "P_shaft",
        "W",
        "mechanical power the motor gives the shaft, torque times speed (negative: regenerating)",
    ),
    both(
        Signal::PHydraulic,
        "P_hydraulic",
        "W",
        "hydraulic power of the pumps, their net flows times their pressure rises (negative: they motor)",
    ),
    both(
        Signal::PCylinder,
        "P_cylinder",
        "W",
        "power of the chamber pressures on the piston (counted from the atmosphere), pressure force times rod velocity",
    ),
    both(
        Signal::PLoad,
        "P_load",
        "W",
        "power the rod gives the external load, load_force v (negative: the load drives the rod)",
    ),
    both(
        Signal::Loss(loss::PUMP_A),
        "pump_A.P_loss",
        "W",
        "power lost in pump A: its leakage flow through its pressure rise",
    ),
    both(
        Signal::Loss(loss::PUMP_B),
        "pump_B.P_loss",
        "W",
        "power lost in pump B: its leakage flow through its pressure rise",
    ),
    both(
        Signal::Loss(loss::SHAFT),
        "shaft.P_loss",
        "W",
        "power lost to the pumps' friction torques on the shaft (viscous and effects)",
    ),
    both(Signal::Loss(loss::CHECK_VALVE_A), "check_valve_A.P_loss", "W", "power lost throttling in check valve A"),
    both(Signal::Loss(loss::CHECK_VALVE_B), "check_valve_B.P_loss", "W", "power lost throttling in check valve B"),
    both(Signal::Loss(loss::RELIEF_VALVE_A), "relief_valve_A.P_loss", "W", "power lost throttling in relief valve A"),
    both(Signal::Loss(loss::RELIEF_VALVE_B), "relief_valve_B.P_loss", "W", "power lost throttling in relief valve B"),
    both(
        Signal::Loss(loss::CYLINDER),
        "cylinder.P_loss",
        "W",
        "power lost in the cylinder: rod friction (viscous and effects), leakage across the piston and past the rod seal",
    ),
    both(
        Signal::Loss(loss::END_STOPS),
        "end_stops.P_loss",
        "W",
        "power the end stops' damping dissipates (in the stops, not in the oil)",
    ),
];

impl SignalSpec {
    pub fn exists_for(&self, drive: Drive) -> bool {
        match drive {
            Drive::Speed => self.speed,
            Drive::Torque => self.torque,
        }
    }
}

impl Signal {
    /// The value of the signal at state `y` from the plant's evaluation there, and its power flows
    /// (`flows` is called only for a power signal: the others do not pay for them).
    pub fn value<'a>(self, y: &[f64], e: &Evaluation, flows: impl FnOnce() -> &'a PowerFlows) -> f64 {
        match self {
            Signal::XRod => y[state::X],
            Signal::VRod => y[state::V],
            Signal::PA => y[state::P_A],
            Signal::PB => y[state::P_B],
            Signal::PR => e.p_r,
            Signal::MotorTorque | Signal::TShaft => e.t_shaft,
            Signal::MotorSpeed => e.w,
            Signal::QPumpA => e.q_pump_a,
            Signal::QPumpB => e.q_pump_b,
            Signal::QLeakA => e.q_leak_a,
            Signal::QLeakB => e.q_leak_b,
            Signal::QCheckA => e.q_check_a,
            Signal::QCheckB => e.q_check_b,
            Signal::QReliefA => e.q_relief_a,
            Signal::QReliefB => e.q_relief_b,
            Signal::VOil => y[state::V_FL],
            Signal::FFriction => e.f_friction,
            Signal::FEnd => e.f_end,
            Signal::PLoss => e.p_loss,
            Signal::PShaft => flows().shaft,
            Signal::PHydraulic => flows().hydraulic,
            Signal::PCylinder => flows().cylinder,
            Signal::PLoad => flows().load,
            Signal::Loss(k) => flows().losses[k],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_loss_is_an_output() {
        for k in 0..loss::COUNT {
            assert!(SIGNALS.iter().any(|s| s.signal == Signal::Loss(k)), "loss {k}");
        }
    }

    #[test]
    fn names_are_unique_and_each_drive_has_its_shaft_output() {
        for (i, a) in SIGNALS.iter().enumerate() {
            assert!(SIGNALS[i + 1..].iter().all(|b| b.name != a.name), "{}", a.name);
        }
        let names = |d| SIGNALS.iter().filter(|s| s.exists_for(d)).map(|s| s.name).collect::<Vec<_>>();
        assert!(
            names(Drive::Speed).contains(&"motor_torque") && !names(Drive::Speed).contains(&"motor_speed")
        );
        assert!(
            names(Drive::Torque).contains(&"motor_speed") && !names(Drive::Torque).contains(&"motor_torque")
        );
    }
}

/// The plant's inputs, held by the importer over each step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Input {
    MotorSpeed,
    MotorTorque,
    LoadForce,
}

pub struct InputSpec {
    pub input: Input,
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub drive: Option<Drive>,
}

pub const INPUTS: &[InputSpec] = &[
    InputSpec {
        input: Input::MotorSpeed,
        name: "motor_speed",
        unit: "rad/s",
        description: "imposed shaft speed, + moves oil from the accumulator into chamber A",
        drive: Some(Drive::Speed),
    },
    InputSpec {
        input: Input::MotorTorque,
        name: "motor_torque",
        unit: "N.m",
        description: "motor torque on the shaft, + accelerates towards + speed",
        drive: Some(Drive::Torque),
    },
    InputSpec {
        input: Input::LoadForce,
        name: "load_force",
        unit: "N",
        description: "external load force on the rod, + pushes the rod in (against extension)",
        drive: None,
    },
];

impl InputSpec {
    pub fn exists_for(&self, drive: Drive) -> bool {
        self.drive.is_none_or(|d| d == drive)
    }
}

impl Input {
    pub fn get(self, u: &super::Inputs) -> f64 {
        match self {
            Input::MotorSpeed => u.motor_speed,
            Input::MotorTorque => u.motor_torque,
            Input::LoadForce => u.load_force,
        }
    }

    pub fn set(self, u: &mut super::Inputs, value: f64) {
        match self {
            Input::MotorSpeed => u.motor_speed = value,
            Input::MotorTorque => u.motor_torque = value,
            Input::LoadForce => u.load_force = value,
        }
    }
}
