//! Gas accumulators: on a node, adding the compliance of their gas (`accumulator`), or holding
//! their node's pressure as the circuit's reservoir (`gas_reservoir`).
//!
//! Gas accumulator on a node. Its oil pressure is the node's pressure, so it adds no state: it
//! adds the compliance dV_oil/dp of its gas to the node. Between empty (p <= precharge) and full
//! (the gas margin left) the oil volume follows the polytropic law; outside it stays at the stop.

use super::*;
use crate::meta::math::Portable;
use crate::physics::accumulator::GasAccumulator;

fn gas(p: &[f64]) -> GasAccumulator {
    GasAccumulator { gas_volume: p[0], precharge: p[1], polytropic_exponent: p[2] }
}

/// Smooth step from 0 to 1 around `x = 0` over `width`, so the compliance has no jump at a stop.
fn step(x: f64, width: f64) -> f64 {
    0.5 * (1.0 + (x / width).tanh_())
}

fn eval(c: &Ctx, o: &mut Out) {
    let acc = gas(c.p);
    let p = c.ports[0].p;
    let v_max = c.p[0] * (1.0 - c.p[3]);
    let p_full = acc.pressure(v_max);
    let width = 0.01 * c.p[1];
    let v = acc.oil_volume_at(p.max(c.p[1])).min(v_max);
    // dV/dp of p V_gas^n = const: V_gas / (n p).
    let dv_dp = (c.p[0] - v) / (c.p[2] * p.max(c.p[1]));
    o.ports[0].compliance = dv_dp * step(p - c.p[1], width) * step(p_full - p, width);
    o.y.copy_from_slice(&[v, p]);
}

fn check(p: &[f64], _: &[usize]) -> Result<(), String> {
    if !(p[3] > 0.0 && p[3] < 1.0) {
        return Err(format!("margin = {} must lie in (0, 1)", p[3]));
    }
    Ok(())
}

pub static ACCUMULATOR: ComponentType = ComponentType {
    name: "accumulator",
    description: "gas-loaded accumulator (polytropic gas, precharge, hard stops when empty and full)",
    ports: &[port("a", Domain::Hydraulic, "oil port")],
    params: &[
        required("V_gas", "m3", Bound::Positive, "gas volume at precharge (the accumulator's size)"),
        required("p_pre", "Pa", Bound::Positive, "absolute precharge pressure"),
        optional("n", "1", 1.4, Bound::Within(1.0, 1.67), "polytropic exponent of the gas"),
        optional("margin", "1", 0.1, Bound::Positive, "fraction of the gas volume left when full"),
    ],
    outputs: &[signal("V_oil", "m3", "oil volume inside"), signal("p", "Pa", "oil (and gas) pressure")],
    check,
    eval,
    ..ComponentType::DEFAULT
};

fn reservoir_pressure(p: &[f64], oil_volume: f64) -> f64 {
    gas(p).pressure(oil_volume)
}

fn reservoir(c: &Ctx, o: &mut Out) {
    o.y.copy_from_slice(&[c.s[0], c.ports[0].p]);
}

/// The reservoir of a closed circuit (SPEC's accumulator): its oil volume is the state, its node's
/// pressure the polytropic gas's, p_pre (V_gas / max(V_gas - V_oil, 1e-3 V_gas))^n. It starts with
/// the oil that its node's p0 implies.
pub static GAS_RESERVOIR: ComponentType = ComponentType {
    name: "gas_reservoir",
    description: "gas-loaded accumulator as the circuit's reservoir: its oil volume is a state and sets its node's pressure (polytropic gas)",
    ports: &[port("a", Domain::Hydraulic, "oil port: its node's pressure is the reservoir's")],
    params: &[
        required("V_gas", "m3", Bound::Positive, "gas volume at precharge (the accumulator's size)"),
        required("p_pre", "Pa", Bound::Positive, "absolute precharge pressure"),
        optional("n", "1", 1.4, Bound::Within(1.0, 1.67), "polytropic exponent of the gas"),
    ],
    outputs: &[signal("V_oil", "m3", "oil volume inside"), signal("p", "Pa", "oil (and gas) pressure")],
    states: &[(signal("V_oil", "m3", "oil volume inside"), 1e-3)],
    role: Role::Reservoir { pressure: reservoir_pressure },
    initial: |c, s| s[0] = gas(c.p).oil_volume_at(c.ports[0].p),
    check_start: |c| {
        let (p0, p_pre) = (c.ports[0].p, c.p[1]);
        if p0 < p_pre {
            return Err(format!(
                "its node starts at {p0} Pa, below its precharge p_pre = {p_pre} Pa: it would hold negative oil"
            ));
        }
        Ok(())
    },
    check: |p, _| {
        if p[1] <= 0.0 {
            return Err(format!("p_pre = {} Pa must be positive", p[1]));
        }
        Ok(())
    },
    eval: reservoir,
    ..ComponentType::DEFAULT
};
