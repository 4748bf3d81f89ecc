//! Distribution functions for the significance tests: the quantiles of F and chi-square.

/// ln Gamma(x) for x > 0 (Lanczos, g = 7, 9 terms: about 15 digits).
fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.5203681218851,
        -1259.1392167224028,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507343278686905,
        -0.13857109526572012,
        9.984_369_578_019_572e-6,
        1.5056327351493116e-7,
    ];
    if x < 0.5 {
        // Reflection.
        return (std::f64::consts::PI / (std::f64::consts::PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let a = C[1..].iter().enumerate().fold(C[0], |a, (i, c)| a + c / (x + i as f64 + 1.0));
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularized incomplete beta function I_x(a, b) (continued fraction, modified Lentz).
fn incomplete_beta(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    // The fraction converges fast for x below the mean; use the symmetry above it.
    if x > (a + 1.0) / (a + b + 2.0) {
        return 1.0 - incomplete_beta(b, a, 1.0 - x);
    }
    let front = (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp() / a;
    let tiny = 1e-300;
    let (mut c, mut d) = (1.0, 1.0 - (a + b) * x / (a + 1.0));
    d = 1.0 / if d.abs() < tiny { tiny } else { d };
    let mut h = d;
    for m in 1..10_000 {
        let m = m as f64;
        for num in [
            m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m)),
            -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0)),
        ] {
            d = 1.0 + num * d;
            d = 1.0 / if d.abs() < tiny { tiny } else { d };
            c = 1.0 + num / c;
            c = if c.abs() < tiny { tiny } else { c };
            h *= c * d;
        }
        if (c * d - 1.0).abs() < 1e-15 {
            break;
        }
    }
    front * h
}

/// The p-quantile of Fisher's F distribution with (d1, d2) degrees of freedom, whose distribution
/// function is I_{d1 x / (d1 x + d2)}(d1 / 2, d2 / 2).
pub fn f_quantile(p: f64, d1: f64, d2: f64) -> f64 {
    quantile(p, |x| incomplete_beta(d1 / 2.0, d2 / 2.0, d1 * x / (d1 * x + d2)))
}

/// The regularized lower incomplete gamma function P(a, x) (series below a + 1, continued
/// fraction above).
fn incomplete_gamma(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let front = (a * x.ln() - x - ln_gamma(a)).exp();
    if x < a + 1.0 {
        let (mut term, mut sum) = (1.0 / a, 1.0 / a);
        for n in 1..100_000 {
            term *= x / (a + n as f64);
            sum += term;
            if term.abs() < 1e-16 * sum.abs() {
                break;
            }
        }
        front * sum
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let (mut c, mut d) = (1.0 / tiny, 1.0 / b);
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            d = 1.0 / if d.abs() < tiny { tiny } else { d };
            c = b + an / c;
            c = if c.abs() < tiny { tiny } else { c };
            h *= d * c;
            if (d * c - 1.0).abs() < 1e-16 {
                break;
            }
        }
        1.0 - front * h
    }
}

/// The p-quantile of a distribution function (increasing, from 0 at 0) by bisection.
fn quantile(p: f64, cdf: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    while cdf(hi) < p {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The p-quantile of the chi-square distribution with k degrees of freedom.
pub fn chi2_quantile(p: f64, k: f64) -> f64 {
    quantile(p, |x| incomplete_gamma(k / 2.0, x / 2.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f_and_chi_square_quantiles_match_the_tables() {
        // Tables of the 0.999 and 0.95 quantiles (e.g. NIST/SEMATECH e-Handbook, 1.3.6.7).
        for (p, d1, d2, q) in [
            (0.999, 1.0, 10.0, 21.04),
            (0.999, 2.0, 20.0, 9.953),
            (0.999, 1.0, 120.0, 11.38),
            (0.95, 1.0, 10.0, 4.965),
            (0.95, 3.0, 5.0, 5.409),
        ] {
            let f = f_quantile(p, d1, d2);
            assert!((f / q - 1.0).abs() < 1e-3, "F({d1}, {d2}) at {p}: {f}, table {q}");
        }
        // F(k, d2) tends to chi2(k) / k: the large-sample thresholds of the time-series test.
        assert!((f_quantile(0.999, 2.0, 1e6) / (13.816 / 2.0) - 1.0).abs() < 1e-3);
        for (k, q) in [(1.0, 10.828), (6.0, 22.458), (24.0, 51.179)] {
            let c = chi2_quantile(0.999, k);
            assert!((c / q - 1.0).abs() < 1e-3, "chi2({k}): {c}, table {q}");
        }
    }
}
