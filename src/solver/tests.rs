//! Tests of the integrator. Each asserts something that can fail; the `bench_*` tests are
//! `#[ignore]`d measurements (run with `cargo test --release -- --ignored --nocapture bench`).

use super::*;
use crate::meta::math::Portable;
use std::cell::Cell;

// ---------------------------------------------------------------- test systems

/// Non-stiff system with a known solution and explicit time dependence:
/// y0' = -y0 + sin t, (y1, y2) a rotation.
struct Smooth;
impl OdeSystem for Smooth {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -y[0] + t.sin_();
        d[1] = -y[2];
        d[2] = y[1];
    }
}
fn smooth_exact(t: f64) -> [f64; 3] {
    // y(0) = (1, 1, 0)
    [1.5 * (-t).exp_() + 0.5 * (t.sin_() - t.cos_()), t.cos_(), t.sin_()]
}

/// Stiff linear system with eigenvalues -1 and -1e6 and a non-normal coupling:
/// A = V diag(-1, -1e6) V^-1, V = [[1, 1], [0, 1]]; y(0) = (2, 1) gives
/// y(t) = (e^-t + e^-1e6 t, e^-1e6 t) (+ a held input u adding a constant forcing).
struct StiffLin {
    u: f64,
}
impl OdeSystem for StiffLin {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -y[0] + (1.0 - 1e6) * y[1] + self.u;
        d[1] = -1e6 * y[1];
    }
}
fn stiff_lin_exact(t: f64) -> [f64; 2] {
    let f = (-1e6 * t).exp_();
    [(-t).exp_() + f, f]
}

/// Robertson's chemical kinetics.
struct Robertson;
impl OdeSystem for Robertson {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
        d[2] = 3e7 * y[1] * y[1];
        d[1] = -d[0] - d[2];
    }
}

/// Van der Pol oscillator y'' - mu (1 - y^2) y' + y = 0.
struct VanDerPol {
    mu: f64,
}
impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = self.mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
    }
}

/// First-order lag towards a held input: y' = -k (y - u).
struct Lag {
    k: f64,
    u: f64,
}
impl OdeSystem for Lag {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -self.k * (y[0] - self.u);
    }
}

/// y' = 1, undefined (NaN) beyond y = 1.
struct NanBeyond;
impl OdeSystem for NanBeyond {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = if y[0] > 1.0 { f64::NAN } else { 1.0 };
    }
}

/// y' = -sqrt(y): reaches the boundary y = 0 of its domain at t = 2 sqrt(y0).
struct SqrtDecay;
impl OdeSystem for SqrtDecay {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -y[0].sqrt();
    }
}

/// Defined only at y = 0 exactly: no finite-difference Jacobian can be formed.
struct Pointwise;
impl OdeSystem for Pointwise {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = if y[0] == 0.0 { 1.0 } else { f64::NAN };
    }
}

/// Mass driven into a stiff end stop (kink at x = 1) with a ramp-opening damper:
/// piecewise smooth like valves and end stops of an actuator.
struct EndStop {
    force: f64,
}
impl OdeSystem for EndStop {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        let (x, v) = (y[0], y[1]);
        let pen = (x - 1.0).max(0.0);
        let stop = 1e6 * pen + if pen > 0.0 { 2e3 * v } else { 0.0 };
        // ramp valve: extra damping that opens linearly with |v| above 0.5, saturating at 1
        let open = ((v.abs() - 0.5) / 0.5).clamp(0.0, 1.0);
        d[0] = v;
        d[1] = self.force - 2.0 * v - 20.0 * open * v - stop;
    }
}

/// Counts rhs calls independently of the integrator's statistics.
struct Counting<S> {
    inner: S,
    calls: Cell<u64>,
}
impl<S: OdeSystem> OdeSystem for Counting<S> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.calls.set(self.calls.get() + 1);
        self.inner.rhs(t, y, d)
    }
}

/// 6-state stiff linear system dy/dt = A y + b u, eigenvalues -0.5, -5, -50 +- 200i, -5e3,
/// -5e5, with a non-normal similarity transform; `u` is a held input.
struct Linear6 {
    a: [f64; 36],
    b: [f64; 6],
    u: f64,
}
impl Linear6 {
    fn new() -> Self {
        let mut d = nalgebra::DMatrix::<f64>::zeros(6, 6);
        d[(0, 0)] = -0.5;
        d[(1, 1)] = -5.0;
        d[(2, 2)] = -50.0;
        d[(2, 3)] = 200.0;
        d[(3, 2)] = -200.0;
        d[(3, 3)] = -50.0;
        d[(4, 4)] = -5e3;
        d[(5, 5)] = -5e5;
        let mut t = nalgebra::DMatrix::<f64>::identity(6, 6);
        for i in 0..6 {
            for j in (i + 1)..6 {
                t[(i, j)] = 0.3 + 0.1 * (i + j) as f64;
            }
        }
        let ti = t.clone().try_inverse().unwrap();
        let m = &t * d * ti;
        let mut a = [0.0; 36];
        for i in 0..6 {
            for j in 0..6 {
                a[i * 6 + j] = m[(i, j)];
            }
        }
        Linear6 { a, b: [1.0, 0.5, 2.0, -1.0, 100.0, 1e4], u: 0.0 }
    }
}
impl OdeSystem for Linear6 {
    fn dim(&self) -> usize {
        6
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        for i in 0..6 {
            let row = &self.a[i * 6..i * 6 + 6];
            let mut s = self.b[i] * self.u;
            for j in 0..6 {
                s += row[j] * y[j];
            }
            d[i] = s;
        }
    }
}

fn max_rel_err(a: &[f64], b: &[f64], floor: f64) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(floor)).fold(0.0, f64::max)
}

// ---------------------------------------------------------------- method

#[test]
fn tableaux_satisfy_order_conditions() {
    for (tab, p, phat) in [(&ESDIRK32, 3, 2), (&TRBDF2, 2, 3)] {
        let s = tab.s;
        let b: Vec<f64> = (0..s).map(|j| tab.a[s - 1][j]).collect();
        let bhat: Vec<f64> = (0..s).map(|j| b[j] - tab.e[j]).collect();
        for i in 0..s {
            let row: f64 = tab.a[i].iter().sum();
            assert!((row - tab.c[i]).abs() < 1e-14, "row sum {i}");
            if i > 0 {
                assert_eq!(tab.a[i][i], tab.gamma);
            }
        }
        let cond = |w: &[f64], q: u32| -> bool {
            let mut ok = (w.iter().sum::<f64>() - 1.0).abs() < 1e-12;
            if q >= 2 {
                let v: f64 = (0..s).map(|j| w[j] * tab.c[j]).sum();
                ok &= (v - 0.5).abs() < 1e-12;
            }
            if q >= 3 {
                let v: f64 = (0..s).map(|j| w[j] * tab.c[j] * tab.c[j]).sum();
                ok &= (v - 1.0 / 3.0).abs() < 1e-12;
                let v: f64 = (0..s).map(|i| w[i] * (0..s).map(|j| tab.a[i][j] * tab.c[j]).sum::<f64>()).sum();
                ok &= (v - 1.0 / 6.0).abs() < 1e-12;
            }
            ok
        };
        assert!(cond(&b, p), "main method order {p}");
        assert!(cond(&bhat, phat), "embedded order {phat}");
        // L-stability: R(-inf) = 0 for a stiffly accurate method with explicit first stage
        // means the last row of A^-1-like recursion vanishes; check numerically on z = -1e12.
        let z = -1e12;
        let mut st = [0.0f64; MAX_STAGES];
        st[0] = 1.0;
        for i in 1..s {
            let mut acc = 1.0;
            for j in 0..i {
                acc += z * tab.a[i][j] * st[j];
            }
            st[i] = acc / (1.0 - z * tab.gamma);
        }
        assert!(st[s - 1].abs() < 1e-6, "L-stable: R(-inf) ~ {}", st[s - 1]);
    }
}

/// Observed order of the fixed-step method (error estimate off) on a problem with a known
/// exact solution: log2 of the error ratio when halving h.
fn observed_orders(method: Method) -> Vec<f64> {
    let tol = Tolerance::uniform(1e-10, 1e-10, 3);
    let errs: Vec<f64> = [10usize, 20, 40, 80]
        .iter()
        .map(|&n| {
            let mut it = Integrator::with_method(3, method);
            let mut y = [1.0, 1.0, 0.0];
            it.integrate_fixed(&Smooth, 0.0, 2.0, n, &mut y, &tol);
            let ex = smooth_exact(2.0);
            (0..3).map(|i| (y[i] - ex[i]).abs()).fold(0.0, f64::max)
        })
        .collect();
    errs.windows(2).map(|w| (w[0] / w[1]).log2_()).collect()
}

#[test]
fn order_of_accuracy_esdirk32_is_3() {
    let orders = observed_orders(Method::Esdirk32);
    for p in &orders {
        assert!((p - 3.0).abs() < 0.3, "observed orders {orders:?}");
    }
}

#[test]
fn order_of_accuracy_ros34pw2_is_3() {
    let orders = observed_orders(Method::Ros34Pw2);
    assert!(orders.iter().all(|o| (o - 3.0).abs() < 0.3), "observed orders {orders:?}");
}

#[test]
fn order_of_accuracy_trbdf2_is_2() {
    let orders = observed_orders(Method::TrBdf2);
    for p in &orders {
        assert!((p - 2.0).abs() < 0.3, "observed orders {orders:?}");
    }
}

#[test]
fn adaptive_error_tracks_tolerance() {
    // Tolerance proportionality: a 100x tighter tolerance gives a clearly smaller error, and
    // the global error stays within a modest multiple of the tolerance (the local error per
    // step is about the tolerance; ESDIRK3(2)'s order-2 estimate is only ~1.2-5x the true
    // local error at these step sizes, and global error accumulates over ~100 steps).
    let mut errs = vec![];
    for rtol in [1e-5, 1e-7, 1e-9] {
        let tol = Tolerance::uniform(rtol, rtol, 3);
        let mut it = Integrator::new(3);
        let mut y = [1.0, 1.0, 0.0];
        it.advance(&Smooth, 0.0, 10.0, &mut y, &tol).unwrap();
        let ex = smooth_exact(10.0);
        let e = (0..3).map(|i| (y[i] - ex[i]).abs()).fold(0.0, f64::max);
        assert!(e < 100.0 * rtol, "rtol {rtol}: error {e}");
        errs.push(e);
    }
    assert!(errs[1] < errs[0] / 10.0 && errs[2] < errs[1] / 10.0, "{errs:?}");
}

// ---------------------------------------------------------------- stiff problems

#[test]
fn robertson_to_40() {
    for method in [Method::Esdirk32, Method::TrBdf2, Method::Ros34Pw2] {
        let tol = Tolerance { rtol: 1e-6, atol: vec![1e-10, 1e-12, 1e-10] };
        let mut it = Integrator::with_method(3, method);
        let mut y = [1.0, 0.0, 0.0];
        it.advance(&Robertson, 0.0, 40.0, &mut y, &tol).unwrap();
        let reference = [0.7158270687, 9.185534764e-6, 0.2841637457];
        for i in 0..3 {
            let rel = (y[i] - reference[i]).abs() / reference[i];
            assert!(rel < 1e-3, "{method:?} y{i} = {} rel err {rel}", y[i]);
        }
        let st = it.stats();
        assert!(st.steps < 1000, "{method:?} {st:?}");
        assert!(st.rejected < st.steps / 4 + 5, "{method:?} {st:?}");
    }
}

#[test]
fn van_der_pol_mu_1000_one_period() {
    // Relaxation oscillation: landing at y1 = 2 every T = (3 - 2 ln 2) mu + 7.014 mu^-1/3
    // ~= 1614.40, and at -2 half a period later; on the slow manifold near |y1| = 2,
    // |y1| decreases at 2/(3 mu) per unit time.
    let sys = VanDerPol { mu: 1000.0 };
    let tol = Tolerance::uniform(1e-6, 1e-6, 2);
    let mut it = Integrator::new(2);
    let mut y = [2.0, 0.0];
    let t_half = 807.2;
    it.advance(&sys, 0.0, t_half + 3.0, &mut y, &tol).unwrap();
    let expect = -2.0 + 3.0 / 1500.0;
    assert!((y[0] - expect).abs() < 1.5e-3, "half period y1 = {}", y[0]);
    let mut y2 = y;
    it.advance(&sys, t_half + 3.0, 1614.4 + 3.0, &mut y2, &tol).unwrap();
    let expect = 2.0 - 3.0 / 1500.0;
    assert!((y2[0] - expect).abs() < 1.5e-3, "full period y1 = {}", y2[0]);
    let st = it.stats().clone();
    assert!(st.steps < 2500, "{st:?}");

    // Against a tighter-tolerance solution of the same problem.
    let tight = Tolerance::uniform(1e-9, 1e-9, 2);
    let mut it2 = Integrator::new(2);
    let mut yr = [2.0, 0.0];
    it2.advance(&sys, 0.0, 1614.4 + 3.0, &mut yr, &tight).unwrap();
    assert!((y2[0] - yr[0]).abs() < 1e-4, "{} vs {}", y2[0], yr[0]);
}

#[test]
fn stiff_linear_against_exact() {
    // Local error control does not bound the global error: through the fast transient the
    // order-2 TR-BDF2 accumulates ~100 local errors of the tolerance's size.
    for (method, allowed) in [(Method::Esdirk32, 50.0), (Method::TrBdf2, 300.0), (Method::Ros34Pw2, 50.0)] {
        let tol = Tolerance::uniform(1e-7, 1e-9, 2);
        let mut it = Integrator::with_method(2, method);
        let mut y = [2.0, 1.0];
        let mut t = 0.0;
        for t1 in [1e-6, 1e-3, 1.0, 10.0] {
            it.advance(&StiffLin { u: 0.0 }, t, t1, &mut y, &tol).unwrap();
            t = t1;
            let ex = stiff_lin_exact(t);
            for i in 0..2 {
                let e = (y[i] - ex[i]).abs() / (1e-9 + 1e-7 * ex[i].abs());
                assert!(e < allowed, "{method:?} t={t} comp {i}: {} vs {}", y[i], ex[i]);
            }
        }
        // Not limited by explicit stability (|h lambda| < 2.5 would need 4e6 steps): the steps
        // grow far beyond 1/|lambda_fast| = 1e-6.
        assert!(it.stats().steps < 2000, "{method:?} {:?}", it.stats());
        assert!(it.step_size().unwrap() > 1e-2, "{method:?} {:?}", it.step_size());
    }
}

// ---------------------------------------------------------------- communication steps

#[test]
fn many_small_calls_equal_few_long_calls() {
    let sys = VanDerPol { mu: 10.0 };
    let tol = Tolerance::uniform(1e-8, 1e-8, 2);
    let y0 = [2.0, 0.0];
    let mut y_long = y0;
    let mut it = Integrator::new(2);
    for i in 0..5 {
        let t0 = i as f64 * 0.01;
        it.advance(&sys, t0, t0 + 0.01, &mut y_long, &tol).unwrap();
    }
    let mut y_short = y0;
    let mut it = Integrator::new(2);
    let n = 5000;
    for i in 0..n {
        let t0 = i as f64 * 1e-5;
        let t1 = (i + 1) as f64 * 1e-5;
        it.advance(&sys, t0, t1, &mut y_short, &tol).unwrap();
    }
    // Short calls are each a single (clipped) step: nothing like 5000 rejections or restarts.
    assert!(it.stats().steps <= n as u64 + 20, "{:?}", it.stats());
    let e = max_rel_err(&y_short, &y_long, 1e-3);
    assert!(e < 1e-6, "{y_short:?} vs {y_long:?}");
}

#[test]
fn calls_that_do_not_divide_the_end_time() {
    let tol = Tolerance::uniform(1e-8, 1e-10, 3);
    let mut it = Integrator::new(3);
    let mut y = [1.0, 1.0, 0.0];
    let dt = 0.0137f64;
    let t_end = 1.0f64;
    let mut t = 0.0f64;
    while t < t_end {
        let t1 = (t + dt).min(t_end);
        it.advance(&Smooth, t, t1, &mut y, &tol).unwrap();
        t = t1;
    }
    assert_eq!(t, t_end);
    let ex = smooth_exact(t_end);
    assert!(max_rel_err(&y, &ex, 1e-2) < 1e-6, "{y:?} vs {ex:?}");
    // A call of varying length (including a tiny one) in the middle of a run.
    let mut y2 = y;
    it.advance(&Smooth, 1.0, 1.0 + 1e-9, &mut y2, &tol).unwrap();
    it.advance(&Smooth, 1.0 + 1e-9, 1.7, &mut y2, &tol).unwrap();
    let ex = smooth_exact(1.7);
    assert!(max_rel_err(&y2, &ex, 1e-2) < 1e-6, "{y2:?} vs {ex:?}");
}

#[test]
fn clipped_last_step_does_not_shrink_next_call() {
    let sys = Lag { k: 1.0, u: 1.0 };
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    let mut y = [0.0];
    it.advance(&sys, 0.0, 5.0, &mut y, &tol).unwrap();
    let h_before = it.step_size().unwrap();
    assert!(h_before > 1e-2, "h = {h_before}");
    it.advance(&sys, 5.0, 5.0 + 1e-5, &mut y, &tol).unwrap();
    let h_after = it.step_size().unwrap();
    assert!(h_after >= h_before, "{h_after} < {h_before}");
}

#[test]
fn discontinuity_in_held_input() {
    // y' = -50 (y - u), u jumps 0 -> 1 at t = 0.5 (between calls); exact piecewise solution.
    let tol = Tolerance::uniform(1e-7, 1e-9, 1);
    for reset in [false, true] {
        let mut it = Integrator::new(1);
        let mut sys = Lag { k: 50.0, u: 0.0 };
        let mut y = [1.0];
        let dt = 0.001;
        let mut rejected_after = 0;
        for i in 0..1000 {
            let t0 = i as f64 * dt;
            if i == 500 {
                sys.u = 1.0;
                if reset {
                    it.reset();
                }
                rejected_after = it.stats().rejected;
            }
            it.advance(&sys, t0, t0 + dt, &mut y, &tol).unwrap();
            let t1 = t0 + dt;
            let ex = if t1 <= 0.5 + 1e-12 {
                (-50.0 * t1).exp_()
            } else {
                let y_half = (-25.0f64).exp_();
                1.0 + (y_half - 1.0) * (-50.0 * (t1 - 0.5)).exp_()
            };
            assert!((y[0] - ex).abs() < 1e-6, "reset {reset} t={t1}: {} vs {ex}", y[0]);
        }
        let rej = it.stats().rejected - rejected_after;
        assert!(rej < 10, "reset {reset}: {rej} rejections after the jump");
    }
}

#[test]
fn end_stop_and_ramp_valve_kinks() {
    // Piecewise-smooth right-hand side: the solver must pass kinks without hanging.
    let sys = EndStop { force: 10.0 };
    let tol = Tolerance::uniform(1e-6, 1e-8, 2);
    let mut it = Integrator::new(2);
    let mut y = [0.0, 0.0];
    for i in 0..3000 {
        let t0 = i as f64 * 1e-3;
        it.advance(&sys, t0, t0 + 1e-3, &mut y, &tol).unwrap();
        assert!(y.iter().all(|v| v.is_finite()));
    }
    // Resting in the stop: x = 1 + F / k.
    assert!((y[0] - (1.0 + 1e-5)).abs() < 1e-6, "{y:?}");
    assert!(y[1].abs() < 1e-4, "{y:?}");
    let st = it.stats();
    assert!(st.rejected * 4 < st.steps, "{st:?}");
}

/// y' = -sign(y): reaches y = 0 at t = 1, then has no classical solution (sliding mode); the
/// stage equations have no solution for small |y|.
struct Relay;
impl OdeSystem for Relay {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = if y[0] > 0.0 {
            -1.0
        } else if y[0] < 0.0 {
            1.0
        } else {
            0.0
        };
    }
}

#[test]
fn discontinuous_relay_terminates() {
    // A jump in f (not just a kink) is outside what the method resolves: after y reaches 0 the
    // result chatters around 0 with an amplitude of about the step. What must hold: advance
    // returns (no endless retries), the state stays finite and bounded by the call length.
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    it.set_max_steps(20_000);
    let mut y = [1.0];
    for i in 0..1500 {
        let (t0, t1) = (i as f64 * 1e-3, (i + 1) as f64 * 1e-3);
        match it.advance(&Relay, t0, t1, &mut y, &tol) {
            Ok(()) => {}
            Err(e) => {
                assert!(e.t > 0.99 && e.y[0].is_finite(), "{e}");
                break;
            }
        }
        assert!(y[0].is_finite());
        if t1 < 0.995 {
            assert!((y[0] - (1.0 - t1)).abs() < 1e-6, "t={t1} y={y:?}");
        } else {
            assert!(y[0].abs() < 6e-3, "t={t1} y={y:?}");
        }
    }
}

// ---------------------------------------------------------------- determinism

fn run_calls(it: &mut Integrator, y: &mut [f64], from: usize, to: usize) {
    let sys = VanDerPol { mu: 100.0 };
    let tol = Tolerance::uniform(1e-7, 1e-9, 2);
    for i in from..to {
        let t0 = i as f64 * 0.003;
        it.advance(&sys, t0, t0 + 0.003, y, &tol).unwrap();
    }
}

#[test]
fn clone_mid_run_is_bit_identical() {
    let mut it = Integrator::new(2);
    let mut y = [2.0, 0.0];
    run_calls(&mut it, &mut y, 0, 300);
    let mut it2 = it.clone();
    let mut y2 = y;
    run_calls(&mut it, &mut y, 300, 700);
    run_calls(&mut it2, &mut y2, 300, 700);
    assert_eq!(y[0].to_bits(), y2[0].to_bits());
    assert_eq!(y[1].to_bits(), y2[1].to_bits());
    assert_eq!(it.stats(), it2.stats());
}

#[test]
fn serde_round_trip_mid_run_is_bit_identical() {
    // Through serde_json's Value tree, which keeps every f64 exactly. (JSON *text* round-trips
    // f64 exactly only with serde_json's `float_roundtrip` feature; postcard always does.)
    let mut it = Integrator::new(2);
    let mut y = [2.0, 0.0];
    run_calls(&mut it, &mut y, 0, 300);
    let value = serde_json::to_value(&it).unwrap();
    assert!(value.get("work").is_none(), "cache must not be serialized");
    assert!(value.get("jac").is_some());
    let mut it2: Integrator = serde_json::from_value(value.clone()).unwrap();
    assert!(it2.work.is_none());
    let mut y2 = y;
    run_calls(&mut it, &mut y, 300, 700);
    run_calls(&mut it2, &mut y2, 300, 700);
    assert_eq!(y[0].to_bits(), y2[0].to_bits());
    assert_eq!(y[1].to_bits(), y2[1].to_bits());
    assert_eq!(it.stats(), it2.stats());
    // and the continued copies serialize identically
    assert_eq!(serde_json::to_value(&it).unwrap(), serde_json::to_value(&it2).unwrap());
}

// ---------------------------------------------------------------- failures

#[test]
fn nan_beyond_boundary_gives_error_not_nan() {
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    let mut y = [0.0];
    let err = it.advance(&NanBeyond, 0.0, 2.0, &mut y, &tol).unwrap_err();
    assert!(matches!(err.kind, SolverFailure::StepSizeTooSmall | SolverFailure::NonFiniteState), "{err}");
    assert!(y[0].is_finite() && y[0] <= 1.0, "{y:?}");
    assert_eq!(err.y, y.to_vec());
    assert!(err.t > 0.9 && err.t <= 1.0, "{err}");
    // The integrator stays usable afterwards.
    let mut y = [0.0];
    it.advance(&NanBeyond, 0.0, 0.5, &mut y, &tol).unwrap();
    assert!((y[0] - 0.5).abs() < 1e-12);
}

#[test]
fn sqrt_domain_boundary_never_yields_nan() {
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    let mut y = [1.0];
    let r = it.advance(&SqrtDecay, 0.0, 3.0, &mut y, &tol);
    assert!(y[0].is_finite() && y[0] >= 0.0, "{r:?} {y:?}");
    if let Err(e) = r {
        assert!(e.t > 1.9, "{e}");
    }
}

#[test]
fn jacobian_undefined_gives_error() {
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    let mut y = [0.0];
    let err = it.advance(&Pointwise, 0.0, 1.0, &mut y, &tol).unwrap_err();
    assert_eq!(err.kind, SolverFailure::JacobianFailure, "{err}");
    assert_eq!(y, [0.0]);
}

#[test]
fn non_finite_initial_state_and_bad_arguments() {
    let tol = Tolerance::uniform(1e-6, 1e-8, 1);
    let mut it = Integrator::new(1);
    let sys = Lag { k: 1.0, u: 0.0 };
    let mut y = [f64::NAN];
    let e = it.advance(&sys, 0.0, 1.0, &mut y, &tol).unwrap_err();
    assert_eq!(e.kind, SolverFailure::NonFiniteState);
    let mut y = [1.0];
    let e = it.advance(&sys, 1.0, 0.0, &mut y, &tol).unwrap_err();
    assert!(matches!(e.kind, SolverFailure::InvalidArgument(_)));
    let e = it.advance(&sys, 0.0, 1.0, &mut y, &Tolerance::uniform(1e-6, 0.0, 1)).unwrap_err();
    assert!(matches!(e.kind, SolverFailure::InvalidArgument(_)));
    let e = it.advance(&sys, 0.0, 1.0, &mut y, &Tolerance::uniform(1e-6, 1e-8, 2)).unwrap_err();
    assert!(matches!(e.kind, SolverFailure::InvalidArgument(_)));
    let mut y2 = [1.0, 2.0];
    let e = it.advance(&sys, 0.0, 1.0, &mut y2, &tol).unwrap_err();
    assert!(matches!(e.kind, SolverFailure::InvalidArgument(_)));
    // t1 == t0 is a no-op
    it.advance(&sys, 1.0, 1.0, &mut y, &tol).unwrap();
    assert_eq!(y, [1.0]);
}

#[test]
fn too_many_steps() {
    let tol = Tolerance::uniform(1e-8, 1e-10, 3);
    let mut it = Integrator::new(3);
    it.set_max_steps(5);
    let mut y = [1.0, 1.0, 0.0];
    let e = it.advance(&Smooth, 0.0, 100.0, &mut y, &tol).unwrap_err();
    assert_eq!(e.kind, SolverFailure::TooManySteps);
    assert!(e.t > 0.0 && e.t < 100.0);
    assert!(y.iter().all(|v| v.is_finite()));
}

#[test]
fn error_message_names_time_step_and_state() {
    let e = SolverError { t: 1.25, h: 1e-15, kind: SolverFailure::StepSizeTooSmall, y: vec![1.0, -2.5] };
    let msg = e.to_string();
    assert!(!msg.contains('\n'));
    assert!(msg.contains("step size too small"), "{msg}");
    assert!(msg.contains("t = 1.25"), "{msg}");
    assert!(msg.contains("h = 1e-15"), "{msg}");
    assert!(msg.contains("[1e0, -2.5e0]"), "{msg}");
}

// ---------------------------------------------------------------- reuse and cost

#[test]
fn steady_state_reuses_jacobian_and_lu() {
    // 1 ms calls on a stiff linear system: after the transient, one step per call with the
    // same h, no new Jacobian, no refactorization, and few rhs evaluations per step.
    let mut sys = Counting { inner: Linear6::new(), calls: Cell::new(0) };
    sys.inner.u = 1.0;
    let tol = Tolerance::uniform(1e-6, 1e-8, 6);
    let mut it = Integrator::new(6);
    let mut y = [0.0; 6];
    for i in 0..3000 {
        let t0 = i as f64 * 1e-3;
        it.advance(&sys, t0, t0 + 1e-3, &mut y, &tol).unwrap();
    }
    let before = it.stats().clone();
    let calls_before = sys.calls.get();
    for i in 3000..4000 {
        let t0 = i as f64 * 1e-3;
        it.advance(&sys, t0, t0 + 1e-3, &mut y, &tol).unwrap();
    }
    let after = it.stats();
    assert_eq!(after.steps - before.steps, 1000, "{after:?}");
    assert_eq!(after.rejected, before.rejected);
    assert_eq!(after.jacobians, before.jacobians);
    assert_eq!(after.factorizations, before.factorizations);
    let evals = after.rhs_evals - before.rhs_evals;
    assert_eq!(evals, sys.calls.get() - calls_before);
    assert!(evals <= 6000, "{evals} rhs evaluations for 1000 steps");
}

#[test]
fn work_cache_is_reused_across_calls() {
    // The work cache survives calls (it is what keeps advance allocation-free).
    let tol = Tolerance::uniform(1e-6, 1e-8, 2);
    let mut it = Integrator::new(2);
    let mut y = [2.0, 1.0];
    it.advance(&StiffLin { u: 0.0 }, 0.0, 1e-3, &mut y, &tol).unwrap();
    let p1 = it.work.as_ref().map(|w| w.k.as_ptr());
    it.advance(&StiffLin { u: 0.0 }, 1e-3, 2e-3, &mut y, &tol).unwrap();
    let p2 = it.work.as_ref().map(|w| w.k.as_ptr());
    assert!(p1.is_some());
    assert_eq!(p1, p2);
}

/// `Smooth` with two quadratures: q0' = y0, q1' = y1^2 (= cos^2 t).
struct SmoothWithIntegrals;
impl OdeSystem for SmoothWithIntegrals {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        Smooth.rhs(t, y, d)
    }
    fn quadratures(&self) -> usize {
        2
    }
    fn rhs_with_quadratures(&self, t: f64, y: &[f64], d: &mut [f64], dq: &mut [f64]) {
        self.rhs(t, y, d);
        dq[0] = y[0];
        dq[1] = y[1] * y[1];
    }
}

#[test]
fn quadratures_integrate_the_states_without_changing_them() {
    let tol = Tolerance::uniform(1e-8, 1e-10, 3);
    let (mut plain, mut with_q) = (Integrator::new(3), Integrator::new(3));
    let (mut y_plain, mut y) = ([1.0, 1.0, 0.0], [1.0, 1.0, 0.0]);
    let mut q = [0.0, 0.0];
    for i in 0..10_000 {
        let (t0, t1) = (i as f64 * 1e-3, (i + 1) as f64 * 1e-3);
        plain.advance(&Smooth, t0, t1, &mut y_plain, &tol).unwrap();
        with_q.advance_with_quadratures(&SmoothWithIntegrals, t0, t1, &mut y, &mut q, &tol).unwrap();
    }
    // The quadratures stay out of the Newton iteration and the error test: same states, same work.
    assert_eq!(y_plain.map(f64::to_bits), y.map(f64::to_bits));
    assert_eq!(plain.stats(), with_q.stats());
    // Exact integrals of smooth_exact over [0, 10].
    let t: f64 = 10.0;
    let q0 = 1.5 * (1.0 - (-t).exp_()) + 0.5 * (1.0 - t.cos_() - t.sin_());
    let q1 = t / 2.0 + (2.0 * t).sin_() / 4.0;
    // A linear integrand is carried to the stage values exactly: as accurate as the states
    // (measured 7e-12 absolute; the states' errors are 2e-10).
    assert!((q[0] - q0).abs() < 1e-10 * q0.abs(), "{} vs {q0}", q[0]);
    // A nonlinear one keeps the second-order remainder of the last Newton correction,
    // g''/2 dz^2 per stage (dz ~ 1e-6 from the predictor of a one-iteration stage): measured
    // 4.3e-7 of the integral, far inside the 0.5 % an energy balance is held to.
    assert!((q[1] - q1).abs() < 1e-6 * q1.abs(), "{} vs {q1}", q[1]);
}

/// `StiffLin` with q' = (y0, y1): the integral of a fast transient.
struct StiffLinWithIntegrals;
impl OdeSystem for StiffLinWithIntegrals {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        StiffLin { u: 0.0 }.rhs(t, y, d)
    }
    fn quadratures(&self) -> usize {
        2
    }
    fn rhs_with_quadratures(&self, t: f64, y: &[f64], d: &mut [f64], dq: &mut [f64]) {
        self.rhs(t, y, d);
        dq.copy_from_slice(y);
    }
}

#[test]
fn quadrature_of_a_stiff_transient() {
    // y1 = e^(-1e6 t) decays within microseconds: its integral 1e-6 is taken on the steps that
    // resolve the transient; y0's integral is 1 - e^-t + 1e-6 (1 - e^(-1e6 t)).
    let tol = Tolerance::uniform(1e-6, 1e-10, 2);
    let mut it = Integrator::new(2);
    let (mut y, mut q) = ([2.0, 1.0], [0.0, 0.0]);
    for i in 0..1000 {
        let (t0, t1) = (i as f64 * 1e-3, (i + 1) as f64 * 1e-3);
        it.advance_with_quadratures(&StiffLinWithIntegrals, t0, t1, &mut y, &mut q, &tol).unwrap();
    }
    let exact = [1.0 - (-1.0f64).exp_() + 1e-6, 1e-6];
    assert!((q[0] - exact[0]).abs() < 1e-6 * exact[0], "{q:?}");
    assert!((q[1] - exact[1]).abs() < 1e-2 * exact[1], "{q:?}");
}

#[test]
fn quadrature_length_is_checked() {
    let tol = Tolerance::uniform(1e-6, 1e-8, 3);
    let mut it = Integrator::new(3);
    let mut y = [1.0, 1.0, 0.0];
    let err = it.advance_with_quadratures(&SmoothWithIntegrals, 0.0, 1e-3, &mut y, &mut [0.0], &tol);
    assert!(matches!(err, Err(SolverError { kind: SolverFailure::InvalidArgument(_), .. })), "{err:?}");
}

// ---------------------------------------------------------------- benchmarks (ignored)

/// A held input as a function of the call index.
type InputFn = fn(usize) -> f64;

/// Runs `calls` 1 ms calls of `Linear6` with a held input from `input(i)`; returns the best
/// wall time of 3 runs, the stats of one run and the error against a 1e-12 reference.
fn bench_linear6(method: Method, rtol: f64, calls: usize, input: InputFn) -> (f64, Stats, f64) {
    let mut sys = Linear6::new();
    let tol = Tolerance::uniform(rtol, rtol * 1e-2, 6);
    let run = |sys: &mut Linear6, it: &mut Integrator, y: &mut [f64], tol: &Tolerance| {
        for i in 0..calls {
            sys.u = input(i);
            let t0 = i as f64 * 1e-3;
            it.advance(sys, t0, t0 + 1e-3, y, tol).unwrap();
        }
    };
    let mut best = f64::INFINITY;
    let mut stats = Stats::default();
    let mut y = [0.0; 6];
    for _ in 0..3 {
        let mut it = Integrator::with_method(6, method);
        y = [0.0; 6];
        let start = std::time::Instant::now();
        run(&mut sys, &mut it, &mut y, &tol);
        best = best.min(start.elapsed().as_secs_f64());
        stats = it.stats().clone();
    }
    let mut itr = Integrator::with_method(6, Method::Esdirk32);
    let mut yr = [0.0; 6];
    run(&mut sys, &mut itr, &mut yr, &Tolerance::uniform(1e-12, 1e-14, 6));
    let err = y.iter().zip(&yr).map(|(a, b)| (a - b).abs() / (b.abs() + 1e-2)).fold(0.0, f64::max);
    (best, stats, err)
}

/// One line of a 20000-call benchmark: time per call and per step, and the work counts.
fn print_run(label: &str, el: f64, st: &Stats, err: f64) {
    println!(
        "{label}: {:.2} ms total, {:.3} us/call, {:.3} us/step, steps {}, rej {}, rhs/step {:.2}, jac {}, lu {}, rel err {err:.2e}",
        el * 1e3,
        el * 1e6 / 20000.0,
        el * 1e6 / st.steps as f64,
        st.steps,
        st.rejected,
        st.rhs_evals as f64 / st.steps as f64,
        st.jacobians,
        st.factorizations
    );
}

#[test]
#[ignore]
fn bench_linear6_20000_calls() {
    let inputs: [(&str, InputFn); 3] = [
        ("constant input", |_| 1.0),
        ("input step every 1 s", |i| if (i / 1000) % 2 == 0 { 1.0 } else { -1.0 }),
        ("input step every 0.1 s", |i| if (i / 100) % 2 == 0 { 1.0 } else { -1.0 }),
    ];
    for (name, input) in inputs {
        for method in [Method::Esdirk32, Method::TrBdf2] {
            for rtol in [1e-6, 1e-7, 1e-8] {
                let (el, st, err) = bench_linear6(method, rtol, 20000, input);
                print_run(&format!("{name}, {method:?} rtol {rtol:e}"), el, &st, err);
            }
        }
    }
}

#[test]
#[ignore]
fn bench_work_precision_stiff() {
    for method in [Method::Esdirk32, Method::TrBdf2] {
        for rtol in [1e-6, 1e-7, 1e-8] {
            let tol = Tolerance { rtol, atol: vec![1e-12, 1e-16, 1e-12] };
            let mut it = Integrator::with_method(3, method);
            let mut y = [1.0, 0.0, 0.0];
            it.advance(&Robertson, 0.0, 40.0, &mut y, &tol).unwrap();
            let reference = [0.7158270687, 9.185534764e-6, 0.2841637457];
            let e = max_rel_err(&y, &reference, 0.0);
            let st = it.stats();
            println!(
                "Robertson {method:?} rtol {rtol:e}: steps {} rej {} rhs {} jac {} lu {} err {e:.1e}",
                st.steps, st.rejected, st.rhs_evals, st.jacobians, st.factorizations
            );
        }
        for rtol in [1e-6, 1e-7, 1e-8] {
            let sys = VanDerPol { mu: 1000.0 };
            let mut it = Integrator::with_method(2, method);
            let mut y = [2.0, 0.0];
            it.advance(&sys, 0.0, 1617.4, &mut y, &Tolerance::uniform(rtol, rtol, 2)).unwrap();
            let mut itr = Integrator::new(2);
            let mut yr = [2.0, 0.0];
            itr.advance(&sys, 0.0, 1617.4, &mut yr, &Tolerance::uniform(1e-11, 1e-11, 2)).unwrap();
            let e = (y[0] - yr[0]).abs();
            let st = it.stats();
            println!(
                "VdP1000 {method:?} rtol {rtol:e}: steps {} rej {} rhs {} jac {} lu {} err {e:.1e}",
                st.steps, st.rejected, st.rhs_evals, st.jacobians, st.factorizations
            );
        }
    }
}

/// A nonlinear, piecewise-smooth 6-state stiff system resembling an electro-hydrostatic
/// actuator (only as a realistic test load; the solver knows nothing about it): motor current
/// and speed, pump flow between two chambers with pressure-dependent stiffness, ramp relief
/// valves and anti-cavitation check valves, a piston mass with end stops. The voltage `u` is
/// a held input set by a controller between calls.
struct ActuatorLike {
    u: f64,
    f_load: f64,
}
impl ActuatorLike {
    const AREA: f64 = 1e-3;
    const MASS: f64 = 100.0;
    const DAMP: f64 = 2e4;
    const BETA: f64 = 1.5e9;
    const V0: f64 = 2e-4;
    const STROKE: f64 = 0.2;
    const DISP: f64 = 2e-6;
    const LEAK: f64 = 1e-12;
    const K_RELIEF: f64 = 1e-9;
    const P_CRACK: f64 = 2e7;
    const K_CHECK: f64 = 1e-8;
    const P_TANK: f64 = 5e5;
    const J_M: f64 = 1e-3;
    const B_M: f64 = 1e-3;
    const K_T: f64 = 0.5;
    const R: f64 = 0.5;
    const L: f64 = 1e-3;
    const K_STOP: f64 = 1e8;
    const C_STOP: f64 = 1e5;
}
impl OdeSystem for ActuatorLike {
    fn dim(&self) -> usize {
        6
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        let (x, v, p1, p2, w, i) = (y[0], y[1], y[2], y[3], y[4], y[5]);
        let q_pump = Self::DISP * w;
        let q_leak = Self::LEAK * (p1 - p2);
        let relief = |p: f64| Self::K_RELIEF * (p - Self::P_CRACK).max(0.0);
        let check = |p: f64| Self::K_CHECK * (Self::P_TANK - p).max(0.0);
        let v1 = Self::V0 + Self::AREA * x;
        let v2 = Self::V0 + Self::AREA * (Self::STROKE - x);
        // fluid bulk modulus drops at low pressure (air release): smooth but strongly nonlinear
        let beta = |p: f64| Self::BETA * (p.max(0.0) / (p.max(0.0) + 1e6));
        let stop = if x < 0.0 {
            -Self::K_STOP * x - Self::C_STOP * v
        } else if x > Self::STROKE {
            -Self::K_STOP * (x - Self::STROKE) - Self::C_STOP * v
        } else {
            0.0
        };
        d[0] = v;
        d[1] = (Self::AREA * (p1 - p2) - Self::DAMP * v - self.f_load + stop) / Self::MASS;
        d[2] = beta(p1) / v1 * (q_pump - Self::AREA * v - q_leak - relief(p1) + check(p1));
        d[3] = beta(p2) / v2 * (-q_pump + Self::AREA * v + q_leak - relief(p2) + check(p2));
        d[4] = (Self::K_T * i - Self::DISP * (p1 - p2) - Self::B_M * w) / Self::J_M;
        d[5] = (self.u - Self::R * i - Self::K_T * w) / Self::L;
    }
}

/// 20000 calls of 1 ms of `ActuatorLike` under a P position controller with a square-wave
/// reference (period 2 s) and a load step; best time of 3 runs.
fn bench_actuator(method: Method, rtol: f64) -> (f64, Stats, [f64; 6]) {
    let tol = Tolerance { rtol, atol: vec![1e-8, 1e-7, 10.0, 10.0, 1e-3, 1e-4] };
    let mut best = f64::INFINITY;
    let mut stats = Stats::default();
    let mut y = [0.0; 6];
    for _ in 0..3 {
        let mut sys = ActuatorLike { u: 0.0, f_load: 0.0 };
        let mut it = Integrator::with_method(6, method);
        y = [0.1, 0.0, 1e6, 1e6, 0.0, 0.0];
        let start = std::time::Instant::now();
        for k in 0..20000 {
            let t0 = k as f64 * 1e-3;
            let x_ref: f64 = if (k / 1000) % 2 == 0 { 0.15 } else { 0.05 };
            sys.u = (2e4 * (x_ref - y[0])).clamp(-300.0, 300.0);
            sys.f_load = if k >= 5500 { 5e3 } else { 0.0 };
            it.advance(&sys, t0, t0 + 1e-3, &mut y, &tol).unwrap();
        }
        best = best.min(start.elapsed().as_secs_f64());
        stats = it.stats().clone();
    }
    (best, stats, y)
}

#[test]
#[ignore]
fn bench_actuator_20000_calls() {
    let (_, _, yr) = bench_actuator(Method::Esdirk32, 1e-11);
    for method in [Method::Esdirk32, Method::TrBdf2] {
        for rtol in [1e-6, 1e-7, 1e-8] {
            let (el, st, y) = bench_actuator(method, rtol);
            let err = y.iter().zip(&yr).map(|(a, b)| (a - b).abs() / b.abs().max(1e-3)).fold(0.0, f64::max);
            print_run(&format!("actuator {method:?} rtol {rtol:e}"), el, &st, err);
        }
    }
}

/// Compact tuning summary over all benchmark problems (counts are what to compare; timings
/// are noisy on a shared machine).
#[test]
#[ignore]
fn bench_summary() {
    let mut total_t = 0.0;
    let mut line = String::new();
    let inputs: [(&str, InputFn); 3] = [
        ("c", |_| 1.0),
        ("s1", |i| if (i / 1000) % 2 == 0 { 1.0 } else { -1.0 }),
        ("s01", |i| if (i / 100) % 2 == 0 { 1.0 } else { -1.0 }),
    ];
    for (name, input) in inputs {
        for rtol in [1e-6, 1e-8] {
            let (el, st, err) = bench_linear6(Method::Esdirk32, rtol, 20000, input);
            total_t += el;
            line += &format!(
                "lin-{name}-{rtol:e}: {:.1}ms rhs {} lu {} jac {} rej {} err {err:.1e}\n",
                el * 1e3,
                st.rhs_evals,
                st.factorizations,
                st.jacobians,
                st.rejected
            );
        }
    }
    for rtol in [1e-6, 1e-8] {
        let (el, st, _) = bench_actuator(Method::Esdirk32, rtol);
        total_t += el;
        line += &format!(
            "act-{rtol:e}: {:.1}ms rhs {} lu {} jac {} rej {} steps {}\n",
            el * 1e3,
            st.rhs_evals,
            st.factorizations,
            st.jacobians,
            st.rejected,
            st.steps
        );
    }
    for rtol in [1e-6, 1e-8] {
        let tol = Tolerance { rtol, atol: vec![1e-12, 1e-16, 1e-12] };
        let mut it = Integrator::new(3);
        let mut y = [1.0, 0.0, 0.0];
        it.advance(&Robertson, 0.0, 40.0, &mut y, &tol).unwrap();
        let e = max_rel_err(&y, &[0.7158270687, 9.185534764e-6, 0.2841637457], 0.0);
        let st = it.stats();
        line += &format!(
            "rob-{rtol:e}: rhs {} lu {} jac {} rej {} steps {} err {e:.1e}\n",
            st.rhs_evals, st.factorizations, st.jacobians, st.rejected, st.steps
        );
        let sys = VanDerPol { mu: 1000.0 };
        let mut it = Integrator::new(2);
        let mut y = [2.0, 0.0];
        it.advance(&sys, 0.0, 1617.4, &mut y, &Tolerance::uniform(rtol, rtol, 2)).unwrap();
        let st = it.stats();
        line += &format!(
            "vdp-{rtol:e}: rhs {} lu {} jac {} rej {} steps {} y {:.8}\n",
            st.rhs_evals, st.factorizations, st.jacobians, st.rejected, st.steps, y[0]
        );
    }
    println!("{line}TOTAL {:.1} ms", total_t * 1e3);
}
