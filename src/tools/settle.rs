//! When a run of a steady-state point counts as steady.

/// When a run counts as steady: advanced in chunks of `chunk` s at the communication step `step`,
/// it is steady once every watched output (`names`) stayed within its band `tol` over a whole
/// chunk (max - min of the values at every step); at most `max_time` s.
#[derive(Clone, Debug)]
pub struct Settle {
    pub step: f64,
    pub chunk: f64,
    pub max_time: f64,
    pub names: Vec<String>,
    pub tol: Vec<f64>,
}

/// The spread of each output over the current chunk, against its tolerance.
pub struct Settler<'a> {
    tol: &'a [f64],
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl<'a> Settler<'a> {
    pub fn new(tol: &'a [f64]) -> Self {
        Settler { tol, lo: vec![f64::INFINITY; tol.len()], hi: vec![f64::NEG_INFINITY; tol.len()] }
    }

    pub fn observe(&mut self, y: &[f64]) {
        for ((lo, hi), v) in self.lo.iter_mut().zip(&mut self.hi).zip(y) {
            // A NaN stays for the chunk (min and max would drop it).
            if lo.is_nan() || v.is_nan() {
                (*lo, *hi) = (f64::NAN, f64::NAN);
            } else {
                *lo = lo.min(*v);
                *hi = hi.max(*v);
            }
        }
    }

    /// Ends the chunk: Ok when every output stayed within its band (a NaN never does), else the
    /// output that moved most relative to its band, and by how much. The next chunk starts afresh.
    pub fn end_chunk(&mut self) -> Result<(), (usize, f64)> {
        let mut worst: Option<(usize, f64, f64)> = None;
        for (c, ((lo, hi), tol)) in self.lo.iter().zip(&self.hi).zip(self.tol).enumerate() {
            let spread = hi - lo;
            let ratio = if spread.is_nan() { f64::INFINITY } else { spread / tol };
            let quiet = spread < *tol;
            if !quiet && worst.is_none_or(|w| ratio > w.2) {
                worst = Some((c, spread, ratio));
            }
        }
        self.lo.fill(f64::INFINITY);
        self.hi.fill(f64::NEG_INFINITY);
        worst.map_or(Ok(()), |(c, spread, _)| Err((c, spread)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Chunks (of `n` samples of `f` at times k dt) until steady, or None within `max` chunks.
    fn chunks_to_settle(f: impl Fn(f64) -> f64, tol: f64, n: usize, max: usize) -> Option<usize> {
        let tol = [tol];
        let mut s = Settler::new(&tol);
        let dt = 1e-3;
        for chunk in 1..=max {
            for k in 0..n {
                s.observe(&[f(((chunk - 1) * n + k) as f64 * dt)]);
            }
            if s.end_chunk().is_ok() {
                return Some(chunk);
            }
        }
        None
    }

    #[test]
    fn settling_needs_a_whole_quiet_chunk() {
        assert_eq!(chunks_to_settle(|_| 3.0, 1e-6, 1000, 5), Some(1));
        // e^(-t / 0.5 s): a 1 s chunk spans (1 - e^-2) e^(-2 (chunk - 1)) of it, below 1e-6
        // from the eighth chunk on.
        assert_eq!(chunks_to_settle(|t| (-t / 0.5).exp(), 1e-6, 1000, 20), Some(8));
        // An oscillation is never steady, even when a chunk ends where it began.
        assert_eq!(chunks_to_settle(|t| (2.0 * std::f64::consts::PI * t).sin(), 1e-6, 1000, 20), None);
        assert_eq!(chunks_to_settle(|_| f64::NAN, 1e-6, 10, 3), None);
    }

    #[test]
    fn the_worst_output_is_named() {
        let tol = [1.0, 1.0];
        let mut s = Settler::new(&tol);
        s.observe(&[0.0, 0.0]);
        s.observe(&[0.5, 4.0]);
        assert_eq!(s.end_chunk(), Err((1, 4.0)));
        s.observe(&[0.5, 4.0]);
        assert_eq!(s.end_chunk(), Ok(()));
    }
}
