//! A hose between two nodes: its volume, half at each end, and its pressure drop (laminar
//! Hagen-Poiseuille blended into turbulent Blasius, `physics::lines`). The flow is the drop law
//! inverted.

use super::*;
use crate::physics::lines::Hose;

fn eval(c: &Ctx, o: &mut Out) {
    let h = Hose { length: c.p[0], diameter: c.p[1], wall_bulk_modulus: None };
    let q = h.flow(c.ports[0].p - c.ports[1].p, c.fluid.density, c.fluid.kinematic_viscosity);
    through(o, q);
    o.ports[0].volume = 0.5 * h.volume();
    o.ports[1].volume = 0.5 * h.volume();
    o.y[0] = q;
}

pub static HOSE: ComponentType = ComponentType {
    name: "hose",
    description: "hose or pipe: its volume (half at each end) and its laminar/turbulent pressure drop",
    ports: &[port("a", Domain::Hydraulic, "end a"), port("b", Domain::Hydraulic, "end b")],
    params: &[
        required("length", "m", Bound::Positive, "length"),
        required("diameter", "m", Bound::Positive, "inner diameter"),
    ],
    outputs: &[signal("q", "m3/s", "flow from a to b")],
    eval,
    ..ComponentType::DEFAULT
};
