//! A hose between two nodes: its volume, half at each end, and its pressure drop (laminar
//! Hagen-Poiseuille blended into turbulent Blasius). The flow is the drop law inverted.

use super::*;
use crate::physics::lines::Hose;

/// The flow that makes the hose's pressure drop equal `dp`: the law is odd and monotone, so a
/// bracketed secant (Illinois) search from the laminar solution converges in a few steps.
fn flow_for(h: &Hose, dp: f64, rho: f64, nu: f64) -> f64 {
    if dp == 0.0 {
        return 0.0;
    }
    let target = dp.abs();
    let lam = target / h.dp_laminar(1.0, rho, nu);
    let f = |q: f64| h.pressure_drop(q, rho, nu) - target;
    // Blasius never exceeds Hagen-Poiseuille by more than it falls short at Re > 2300, so the
    // laminar flow bounds the root from above and a small fraction of it from below.
    let (mut lo, mut hi) = (0.0, lam);
    let (mut f_lo, mut f_hi) = (f(lo), f(hi));
    if f_hi < 0.0 {
        while f_hi < 0.0 {
            lo = hi;
            f_lo = f_hi;
            hi *= 2.0;
            f_hi = f(hi);
        }
    }
    let mut side = 0;
    for _ in 0..60 {
        let q = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        let fq = f(q);
        if fq.abs() <= 1e-12 * target || (hi - lo) <= 1e-14 * hi {
            return q * dp.signum();
        }
        if fq > 0.0 {
            hi = q;
            f_hi = fq;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        } else {
            lo = q;
            f_lo = fq;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        }
    }
    0.5 * (lo + hi) * dp.signum()
}

fn eval(c: &Ctx, o: &mut Out) {
    let h = Hose { length: c.p[0], diameter: c.p[1], wall_bulk_modulus: None };
    let q = flow_for(&h, c.port_p[0] - c.port_p[1], c.fluid.density, c.fluid.kinematic_viscosity);
    through(o, q);
    o.volume[0] = 0.5 * h.volume();
    o.volume[1] = 0.5 * h.volume();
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverted_drop_reproduces_the_pressure_difference() {
        let h = Hose { length: 2.0, diameter: 0.01, wall_bulk_modulus: None };
        let (rho, nu) = (870.0, 46e-6);
        for dp in [-3e6, -1e4, 10.0, 1e5, 2e6, 2e7] {
            let q = flow_for(&h, dp, rho, nu);
            let back = h.pressure_drop(q, rho, nu);
            assert!((back - dp).abs() <= 1e-9 * dp.abs(), "dp {dp}: q {q} gives {back}");
        }
    }
}
