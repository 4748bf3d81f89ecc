//! A crane boom carried by the rod: the cylinder's length L = L0 + x sets the boom angle; the
//! boom's gravity moment and inertia become a force and a mass on the rod. The boom carries up to
//! two links and a payload, each a mass at its radius and angle from the boom axis (a source's
//! table of masses, centres of gravity and their angles). The velocity-squared term of the
//! varying reflected mass is neglected (slow luffing).

use super::*;
use crate::physics::kinematics::{Boom, BoomGeometry, LinkMass};

fn masses(p: &[f64]) -> [LinkMass; 3] {
    [
        LinkMass { mass: p[5], radius: p[6], angle: p[10], inertia: p[7] },
        LinkMass { mass: p[11], radius: p[12], angle: p[13], inertia: 0.0 },
        LinkMass { mass: p[8], radius: p[9], angle: p[14], inertia: 0.0 },
    ]
}

fn eval(c: &Ctx, o: &mut Out) {
    let p = c.p;
    let geometry = BoomGeometry { base_pivot: (p[0], p[1]), rod_pivot_radius: p[2], rod_pivot_angle: p[3] };
    let b = Boom { geometry, masses: &masses(p) }.on_rod(p[4] + c.ports[0].x);
    let (theta, f) = (b.theta, b.force);
    o.ports[0].effort = -f;
    o.ports[0].inertia = b.mass;
    o.y.copy_from_slice(&[theta, f]);
    // Gravity's share: the rod's work lifts the masses (their inertia is the rod's kinetic energy).
    o.power.storing = f * c.ports[0].w;
}

pub static BOOM: ComponentType = ComponentType {
    name: "boom",
    description: "luffing crane boom on the rod: cylinder between a base pivot and a boom pivot, boom and payload masses",
    ports: &[port("rod", Domain::Translational, "the cylinder rod that lifts the boom")],
    params: &[
        required("x_A", "m", Bound::Any, "base pivot A, horizontal from the boom pivot O"),
        required("y_A", "m", Bound::Any, "base pivot A, vertical from O"),
        required("r_B", "m", Bound::Positive, "distance from O to the rod's pivot B on the boom"),
        optional("angle_B", "rad", 0.0, Bound::Any, "angle of OB from the boom axis"),
        required("L0", "m", Bound::Positive, "pin-to-pin cylinder length at x = 0"),
        required("m_boom", "kg", Bound::NonNegative, "boom mass (its first link)"),
        required("r_boom", "m", Bound::NonNegative, "distance of the boom's centre of gravity from O"),
        optional(
            "J_boom",
            "kg.m2",
            0.0,
            Bound::NonNegative,
            "the links' inertia about their own centres of gravity",
        ),
        optional("m_load", "kg", 0.0, Bound::NonNegative, "payload at the tip"),
        optional("r_load", "m", 0.0, Bound::NonNegative, "distance of the payload from O"),
        optional("angle_boom", "rad", 0.0, Bound::Any, "angle of the boom's centre of gravity from the boom axis"),
        optional("m_2", "kg", 0.0, Bound::NonNegative, "a second link's mass"),
        optional("r_2", "m", 0.0, Bound::NonNegative, "distance of the second link's centre of gravity from O"),
        optional("angle_2", "rad", 0.0, Bound::Any, "angle of the second link's centre of gravity from the boom axis"),
        optional("angle_load", "rad", 0.0, Bound::Any, "angle of the payload from the boom axis"),
    ],
    outputs: &[
        signal("theta", "rad", "boom angle from the horizontal"),
        signal("F_gravity", "N", "rod force that holds the boom against gravity"),
    ],
    eval,
    ..ComponentType::DEFAULT
};
