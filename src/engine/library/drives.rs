//! What turns a shaft: an imposed speed, an imposed torque through an inertia, a flywheel with a
//! load torque, and a rigid gearbox between two shafts.

use super::*;

pub static SPEED_DRIVE: ComponentType = ComponentType {
    name: "speed_drive",
    description: "ideal speed source (a speed-controlled servo motor): the shaft turns at the input speed",
    ports: &[port("shaft", Domain::Rotational, "the driven shaft")],
    inputs: &[signal("speed", "rad/s", "imposed shaft speed")],
    outputs: &[
        signal("torque", "N.m", "torque the drive delivers to hold the speed"),
        signal("P_shaft", "W", "mechanical power delivered"),
    ],
    // The network imposes the speed and writes the reaction torque into the outputs.
    role: Role::SpeedSource,
    ..ComponentType::DEFAULT
};

fn torque_drive(c: &Ctx, o: &mut Out) {
    let w = c.ports[0].w;
    let t = c.u[0] - c.p[1] * w;
    o.ports[0].effort = t;
    o.ports[0].inertia = c.p[0];
    o.y.copy_from_slice(&[w, c.u[0], c.u[0] * w]);
    o.power.supplied = c.u[0] * w;
}

pub static TORQUE_DRIVE: ComponentType = ComponentType {
    name: "torque_drive",
    description:
        "ideal torque source with its rotor inertia and viscous loss (a torque-controlled servo motor)",
    ports: &[port("shaft", Domain::Rotational, "the driven shaft")],
    params: &[
        required("J", "kg.m2", Bound::Positive, "rotor inertia"),
        optional("B", "N.m.s/rad", 0.0, Bound::NonNegative, "viscous loss of the rotor"),
    ],
    inputs: &[signal("torque", "N.m", "motor torque")],
    outputs: &[
        signal("speed", "rad/s", "shaft speed"),
        signal("torque_out", "N.m", "motor torque (the input)"),
        signal("P_shaft", "W", "mechanical power of the motor torque"),
    ],
    eval: torque_drive,
    ..ComponentType::DEFAULT
};

fn inertia(c: &Ctx, o: &mut Out) {
    let w = c.ports[0].w;
    o.ports[0].effort = -c.u[0] - c.p[1] * w;
    o.ports[0].inertia = c.p[0];
    o.y[0] = w;
    o.power.delivered = c.u[0] * w;
}

pub static INERTIA: ComponentType = ComponentType {
    name: "inertia",
    description: "flywheel or rotary load: inertia, viscous loss and a load torque input",
    ports: &[port("shaft", Domain::Rotational, "its shaft")],
    params: &[
        required("J", "kg.m2", Bound::Positive, "moment of inertia"),
        optional("B", "N.m.s/rad", 0.0, Bound::NonNegative, "viscous loss"),
    ],
    inputs: &[signal("load_torque", "N.m", "load torque, + opposing positive rotation")],
    outputs: &[signal("speed", "rad/s", "shaft speed")],
    eval: inertia,
    ..ComponentType::DEFAULT
};

pub static GEARBOX: ComponentType = ComponentType {
    name: "gearbox",
    description: "rigid ideal gearbox: w_out = ratio * w_in (the network joins both shafts into one body)",
    ports: &[port("in", Domain::Rotational, "input shaft"), port("out", Domain::Rotational, "output shaft")],
    params: &[required("ratio", "1", Bound::Positive, "speed ratio w_out / w_in")],
    role: Role::RigidLink,
    ..ComponentType::DEFAULT
};

fn rotary_friction(c: &Ctx, o: &mut Out) {
    let w = c.ports[0].w;
    let at = Point { w, mu: c.fluid.viscosity, temperature: c.fluid.temperature, ..Point::default() };
    let t = sum_terms(c, o, &at)[Site::Rotary as usize];
    o.ports[0].effort = -t;
    o.y.copy_from_slice(&[t, t * w]);
}

/// The friction of what turns on a shaft besides its units' own: bearings, seals, couplings.
pub static ROTARY_FRICTION: ComponentType = ComponentType {
    name: "rotary_friction",
    description:
        "friction torques on a shaft (bearings, seals, couplings): the rotary friction effects of the library",
    ports: &[port("shaft", Domain::Rotational, "the shaft")],
    outputs: &[
        signal("torque", "N.m", "friction torque taken from the shaft"),
        signal("P", "W", "power lost, torque times speed"),
    ],
    sites: &[Site::Rotary],
    eval: rotary_friction,
    ..ComponentType::DEFAULT
};
