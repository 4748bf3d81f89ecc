//! A hose between two nodes: its volume, half at each end, and its pressure drop (laminar
//! Hagen-Poiseuille blended into turbulent Blasius, `physics::lines`). The flow is the drop law
//! inverted. Its wall may be compliant (the `wall_compliance` effect).

use super::*;
use crate::physics::lines::Hose;

fn eval(c: &Ctx, o: &mut Out) {
    let h = Hose { length: c.p[0], diameter: c.p[1], wall_bulk_modulus: None };
    let q = h.flow(c.ports[0].p - c.ports[1].p, c.fluid.density, c.fluid.kinematic_viscosity);
    through(o, q);
    let wall = sum_terms(c, o, &across_ports(c))[Site::HoseWall as usize];
    for port in &mut o.ports[..2] {
        port.volume = 0.5 * h.volume();
        port.compliance = 0.5 * h.volume() * wall;
    }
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
    sites: &[Site::HoseWall],
    eval,
    ..ComponentType::DEFAULT
};
