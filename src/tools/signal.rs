//! Signals sampled in time.

/// Linear interpolation of (xs, ys) at x (xs increasing; clamped at the ends).
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    match xs.partition_point(|&v| v <= x) {
        0 => ys[0],
        i if i >= xs.len() => ys[xs.len() - 1],
        i => {
            let (x0, x1) = (xs[i - 1], xs[i]);
            ys[i - 1] + (ys[i] - ys[i - 1]) * (x - x0) / (x1 - x0)
        }
    }
}
