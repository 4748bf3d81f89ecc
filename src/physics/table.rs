//! Piecewise-linear laws over knots: the shape of a law the library lacks, as a curve of one port
//! quantity (a friction force over the rod's speed, a leakage over the pressure difference).
//! The knots lie over [0, span], closer together near zero where friction and leakage bend most
//! (at span (k / (N - 1))^2); the physics makes the curves odd, and a leak's also monotone.
//! A unit's torque loss is a curve of two: its speed and its pressure load, as a speed curve at
//! no load plus a second speed curve that scales with the load (`torque_loss`).

use crate::meta::math::Portable;

/// How many knots a table has: enough that a Coulomb-Stribeck friction or a power-law leak over
/// the covered range is within a few per cent of its largest value (see the tests).
pub const KNOTS: usize = 8;

/// The abscissa of knot `k` of `n` over [0, span]: quadratic spacing, knot 0 at zero.
pub fn knot(k: usize, n: usize, span: f64) -> f64 {
    let s = k as f64 / (n - 1) as f64;
    span * s * s
}

/// The piecewise-linear interpolant through (knot(k), y[k]) at x >= 0, extrapolated beyond the
/// last knot along the last segment (a viscous friction or a laminar leak keeps growing).
pub fn interpolate(y: &[f64], span: f64, x: f64) -> f64 {
    let n = y.len();
    if n == 1 || span <= 0.0 {
        return y[0];
    }
    // The segment holding x: the inverse of the quadratic spacing, clamped to the last one.
    let s = (x / span).max(0.0).sqrt() * (n - 1) as f64;
    let k = (s.floor() as usize).min(n - 2);
    let (x0, x1) = (knot(k, n, span), knot(k + 1, n, span));
    y[k] + (y[k + 1] - y[k]) * (x - x0) / (x1 - x0)
}

/// A friction force (or torque) over a speed: tanh(v / v_c) L(|v|), with L through the levels
/// at the knots (L(0) the breakaway level). Odd in v; v_c smooths the sign as in
/// `friction::coulomb`.
pub fn friction(levels: &[f64], span: f64, v_c: f64, v: f64) -> f64 {
    (v / v_c).tanh_() * interpolate(levels, span, v.abs())
}

/// A pump's or motor's friction torque over its speed and its pressure load:
/// tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through `levels` (no load) and M through
/// `load_levels` (the excess at dp_span), both at the same knots. Linear in the load, as the
/// torque-loss models of units are (Wilson's C_f D dp; Ivantysyn & Ivantysynova), with a speed
/// dependence of its own (mixed friction at low speed giving way to a lubricating film); odd in
/// w, even in dp.
pub fn torque_loss(
    levels: &[f64],
    load_levels: &[f64],
    span: f64,
    dp_span: f64,
    w_c: f64,
    w: f64,
    dp: f64,
) -> f64 {
    let load = if dp_span > 0.0 { dp.abs() / dp_span } else { 0.0 };
    (w / w_c).tanh_() * (interpolate(levels, span, w.abs()) + load * interpolate(load_levels, span, w.abs()))
}

/// A leakage flow over a pressure difference: sign(dp) L(|dp|), with L(0) = 0 and L rising with
/// slope `slopes[k] >= 0` from knot k to knot k + 1 of `slopes.len() + 1` knots (so monotone;
/// negative slopes count as zero), and with the last slope beyond the last knot. Odd in dp.
pub fn leak(slopes: &[f64], span: f64, dp: f64) -> f64 {
    let n = slopes.len() + 1;
    let x = dp.abs();
    let mut y = 0.0;
    for (k, s) in slopes.iter().enumerate() {
        let (x0, x1) = (knot(k, n, span), knot(k + 1, n, span));
        let last = k + 1 == slopes.len();
        if x <= x0 {
            break;
        }
        y += s.max(0.0) * (if last { x } else { x.min(x1) } - x0);
    }
    dp.signum() * y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest difference between `law` and its table over [0, span], relative to the
    /// law's largest value there, on a fine grid.
    fn table_error(law: &dyn Fn(f64) -> f64, table: &dyn Fn(f64) -> f64, span: f64) -> f64 {
        let xs: Vec<f64> = (0..=4000).map(|i| span * i as f64 / 4000.0).collect();
        let top = xs.iter().map(|&x| law(x).abs()).fold(0.0, f64::max);
        xs.iter().map(|&x| (law(x) - table(x)).abs()).fold(0.0, f64::max) / top
    }

    #[test]
    fn the_interpolant_passes_through_the_knots_and_extrapolates_linearly() {
        let y = [3.0, 1.0, 2.0, 5.0];
        for (k, yk) in y.iter().enumerate() {
            assert!((interpolate(&y, 0.09, knot(k, 4, 0.09)) - yk).abs() < 1e-12);
        }
        // Knots at 0, 0.01, 0.04, 0.09: halfway between the last two, and beyond the last.
        assert!((interpolate(&y, 0.09, 0.065) - 3.5).abs() < 1e-12);
        assert!((interpolate(&y, 0.09, 0.14) - 8.0).abs() < 1e-12);
    }

    #[test]
    fn friction_is_odd_and_leakage_odd_and_monotone() {
        let levels = [500.0, 300.0, 280.0, 320.0];
        for v in [1e-4, 3e-3, 0.02, 0.2] {
            assert_eq!(friction(&levels, 0.05, 1e-3, -v), -friction(&levels, 0.05, 1e-3, v));
        }
        assert_eq!(friction(&levels, 0.05, 1e-3, 0.0), 0.0);
        let slopes = [1e-12, 0.0, 3e-13, -1.0, 2e-13];
        let mut last = 0.0;
        for i in 0..=1000 {
            let dp = 3e7 * i as f64 / 1000.0;
            let q = leak(&slopes, 2e7, dp);
            assert!(q >= last && leak(&slopes, 2e7, -dp) == -q, "{dp}");
            last = q;
        }
        // Slope 1e-12 up to the first knot (2e7 / 25), beyond the last with the last slope.
        assert!((leak(&slopes, 2e7, 4e5) - 4e-7).abs() < 1e-18);
        let at_span = leak(&slopes, 2e7, 2e7);
        assert!((leak(&slopes, 2e7, 3e7) - at_span - 2e-13 * 1e7).abs() < 1e-15);
    }

    #[test]
    fn a_power_law_leak_is_within_two_percent_of_its_largest_value() {
        // The off-library leak, q = K dp^0.75, over 0 .. 200 bar, through its own values at
        // the knots: what a fit of the table can reach at best.
        let (k, span) = (3e-9, 2e7);
        let law = |dp: f64| k * dp.powf_(0.75);
        let slopes: Vec<f64> = (0..KNOTS)
            .map(|i| {
                let (a, b) = (knot(i, KNOTS + 1, span), knot(i + 1, KNOTS + 1, span));
                (law(b) - law(a)) / (b - a)
            })
            .collect();
        let e = table_error(&law, &|dp| leak(&slopes, span, dp), span);
        assert!(e < 0.02, "{e}");
    }

    #[test]
    fn an_off_library_torque_loss_over_speed_and_load_is_within_ten_percent() {
        // A unit whose pressure-dependent friction fades as a lubricating film builds up with
        // speed (not a law of the library, which has c_p D |dp| at every speed): 0.4 N m of
        // Coulomb torque plus D |dp| 0.06 exp(-w / 60 rad/s), D = 2 cm3/rev, up to 200 bar and
        // 300 rad/s; the table through the law's own values at its knots.
        let (d, dp_span, span) = (2e-6 / (2.0 * std::f64::consts::PI), 2e7, 300.0);
        let excess = |w: f64| d * dp_span * 0.06 * (-w.abs() / 60.0).exp_();
        let law = |w: f64, dp: f64| (w / 1.0).tanh_() * (0.4 + dp.abs() / dp_span * excess(w));
        let levels = [0.4; KNOTS];
        let load: Vec<f64> = (0..KNOTS).map(|i| excess(knot(i, KNOTS, span))).collect();
        for dp in [0.0, 5e6, 1e7, 2e7] {
            let e = table_error(
                &|w| law(w, dp),
                &|w| torque_loss(&levels, &load, span, dp_span, 1.0, w, dp),
                span,
            );
            assert!(e < 0.10, "{dp}: {e}");
        }
        // Odd in the speed, even in the load; no load: the speed curve alone.
        assert_eq!(
            torque_loss(&levels, &load, span, dp_span, 1.0, -5.0, -1e7),
            -torque_loss(&levels, &load, span, dp_span, 1.0, 5.0, 1e7)
        );
        assert_eq!(
            torque_loss(&levels, &load, span, dp_span, 1.0, 5.0, 0.0),
            torque_loss(&levels, &[0.0; KNOTS], span, dp_span, 1.0, 5.0, 3e7)
        );
    }

    #[test]
    fn a_coulomb_stribeck_friction_is_within_ten_percent_of_its_largest_value() {
        // The off-library friction: 250 N of Coulomb plus a 300 N Stribeck peak decaying
        // as exp(-v / 8 mm/s), both smoothed over 0.3 mm/s, over 0 .. 50 mm/s.
        let level = |v: f64| 250.0 + 300.0 * (-v.abs() / 8e-3).exp_();
        let law = |v: f64| (v / 3e-4).tanh_() * level(v);
        let span = 0.05;
        let levels: Vec<f64> = (0..KNOTS).map(|i| level(knot(i, KNOTS, span))).collect();
        let e = table_error(&law, &|v| friction(&levels, span, 3e-4, v), span);
        assert!(e < 0.10, "{e}");
    }
}
