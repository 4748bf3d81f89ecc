//! A measured loss map of a pump/motor (leakage flow or friction torque) over pressure difference
//! and speed, interpolated bilinearly. Outside the measured grid the edge values are held: a map
//! extrapolated linearly can change sign, which a loss must not.

/// Values on the grid dp[i] x w[j], stored row by row: `values[i * w.len() + j]`.
/// A 4-quadrant map carries its own signs: its axes then span negative dp and w too.
#[derive(Clone, Debug, PartialEq)]
pub struct LossTable {
    dp: Vec<f64>,
    w: Vec<f64>,
    values: Vec<f64>,
}

fn check_axis(name: &str, axis: &[f64]) -> Result<(), String> {
    if axis.len() < 2 {
        return Err(format!("axis {name} has {} point(s): at least 2 are needed", axis.len()));
    }
    if let Some(i) = axis.iter().position(|x| !x.is_finite()) {
        return Err(format!("axis {name}[{i}] = {} is not finite", axis[i]));
    }
    if let Some(i) = axis.windows(2).position(|p| p[1] <= p[0]) {
        return Err(format!(
            "axis {name} is not strictly increasing: {name}[{}] = {} >= {name}[{}] = {}",
            i,
            axis[i],
            i + 1,
            axis[i + 1]
        ));
    }
    Ok(())
}

/// The cell [k, k+1] holding x (clamped to the axis) and the weight of its upper node.
fn locate(axis: &[f64], x: f64) -> (usize, f64) {
    let x = x.clamp(axis[0], axis[axis.len() - 1]);
    let k = axis.partition_point(|&a| a <= x).clamp(1, axis.len() - 1) - 1;
    (k, (x - axis[k]) / (axis[k + 1] - axis[k]))
}

impl LossTable {
    /// Checks that both axes are finite, strictly increasing and at least 2 long, and that there
    /// are dp.len() * w.len() finite values; the error names the axis or the value at fault.
    pub fn new(dp: Vec<f64>, w: Vec<f64>, values: Vec<f64>) -> Result<Self, String> {
        check_axis("dp", &dp)?;
        check_axis("w", &w)?;
        let expected = dp.len() * w.len();
        if values.len() != expected {
            return Err(format!(
                "values has {} entries: {} (dp) x {} (w) = {expected} are needed",
                values.len(),
                dp.len(),
                w.len()
            ));
        }
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            let (i, j) = (k / w.len(), k % w.len());
            return Err(format!("value at dp[{i}], w[{j}] = {} is not finite", values[k]));
        }
        Ok(Self { dp, w, values })
    }

    /// Bilinear interpolation at (dp, w), clamped to the grid.
    pub fn eval(&self, dp: f64, w: f64) -> f64 {
        let (i, s) = locate(&self.dp, dp);
        let (j, t) = locate(&self.w, w);
        let n = self.w.len();
        let v = |i: usize, j: usize| self.values[i * n + j];
        (1.0 - s) * ((1.0 - t) * v(i, j) + t * v(i, j + 1))
            + s * ((1.0 - t) * v(i + 1, j) + t * v(i + 1, j + 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f = 1e-12 dp + 1e-8 w + 1e-14 dp w on a 3 x 2 grid: bilinear, so it is reproduced exactly.
    fn table() -> LossTable {
        let f = |dp: f64, w: f64| 1e-12 * dp + 1e-8 * w + 1e-14 * dp * w;
        let (dp, w) = (vec![0.0, 1e6, 3e6], vec![0.0, 200.0]);
        let values = dp.iter().flat_map(|&p| w.iter().map(move |&s| f(p, s))).collect();
        LossTable::new(dp, w, values).unwrap()
    }

    #[test]
    fn reproduces_a_bilinear_function() {
        let t = table();
        // 1e-12 * 2e6 + 1e-8 * 50 + 1e-14 * 2e6 * 50 = 2e-6 + 5e-7 + 1e-6.
        assert!((t.eval(2e6, 50.0) - 3.5e-6).abs() < 1e-18);
        assert!((t.eval(1e6, 200.0) - 5e-6).abs() < 1e-20); // a node: 1e-6 + 2e-6 + 2e-6
    }

    #[test]
    fn holds_the_edge_values_outside_the_grid() {
        let t = table();
        assert_eq!(t.eval(-5e6, 50.0), t.eval(0.0, 50.0));
        assert_eq!(t.eval(9e6, 900.0), t.eval(3e6, 200.0));
    }

    #[test]
    fn constructor_names_what_is_wrong() {
        let e = LossTable::new(vec![0.0, 2.0, 1.0], vec![0.0, 1.0], vec![0.0; 6]).unwrap_err();
        assert!(e.contains("axis dp is not strictly increasing: dp[1] = 2 >= dp[2] = 1"), "{e}");
        let e = LossTable::new(vec![0.0, 1.0], vec![5.0], vec![0.0; 2]).unwrap_err();
        assert!(e.contains("axis w has 1 point(s)"), "{e}");
        let e = LossTable::new(vec![0.0, 1.0], vec![0.0, 1.0], vec![0.0; 3]).unwrap_err();
        assert!(e.contains("values has 3 entries: 2 (dp) x 2 (w) = 4"), "{e}");
        let e = LossTable::new(vec![0.0, 1.0], vec![0.0, 1.0], vec![0.0, 0.0, f64::NAN, 0.0]).unwrap_err();
        assert!(e.contains("value at dp[1], w[0]"), "{e}");
    }
}
