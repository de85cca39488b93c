//! The few statistics the summaries and the claims use.

/// The mean of `xs` (`None` if empty).
#[must_use]
pub fn mean(xs: &[f64]) -> Option<f64> {
    (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
}

/// The sample standard deviation (n − 1) of `xs` (`None` with fewer than two values).
#[must_use]
pub fn sample_sd(xs: &[f64]) -> Option<f64> {
    if xs.len() < 2 {
        return None;
    }
    let m = mean(xs)?;
    let ss: f64 = xs.iter().map(|x| (x - m) * (x - m)).sum();
    Some((ss / (xs.len() - 1) as f64).sqrt())
}

/// The smallest and largest of `xs` (`None` if empty).
#[must_use]
pub fn min_max(xs: &[f64]) -> Option<(f64, f64)> {
    let first = *xs.first()?;
    Some(
        xs.iter()
            .fold((first, first), |(lo, hi), &x| (lo.min(x), hi.max(x))),
    )
}

/// The exact two-sided sign test of `a` against `b` outcomes (McNemar's exact test on discordant pairs): the
/// probability, with `a + b` fair coin flips, of a split at least as uneven as `a : b`, i.e.
/// min(1, 2 · P(X ≤ min(a, b))) for X ~ Binomial(a + b, ½). `None` if `a + b = 0`.
#[must_use]
pub fn sign_test(a: usize, b: usize) -> Option<f64> {
    let n = a + b;
    if n == 0 {
        return None;
    }
    let k = a.min(b);
    // Σ_{i ≤ k} C(n, i) / 2ⁿ, each term in log space (n may be thousands).
    let ln2n = n as f64 * std::f64::consts::LN_2;
    let mut ln_c = 0.0;
    let mut tail = 0.0;
    for i in 0..=k {
        if i > 0 {
            ln_c += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        tail += (ln_c - ln2n).exp();
    }
    Some((2.0 * tail).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_sd_and_range() {
        assert_eq!(mean(&[]), None);
        assert_eq!(mean(&[1.0, 2.0, 6.0]), Some(3.0));
        assert_eq!(sample_sd(&[5.0]), None);
        assert_eq!(sample_sd(&[100.0, 200.0]), Some(5000f64.sqrt()));
        assert_eq!(min_max(&[]), None);
        assert_eq!(min_max(&[3.0, -1.0, 2.0]), Some((-1.0, 3.0)));
    }

    #[test]
    fn sign_test_by_hand() {
        assert_eq!(sign_test(0, 0), None);
        assert_eq!(sign_test(3, 3), Some(1.0));
        // 10 : 0 — 2 / 2¹⁰.
        assert!((sign_test(10, 0).unwrap() - 2.0 / 1024.0).abs() < 1e-15);
        // 8 : 2 — 2 (1 + 10 + 45) / 1024 = 0.109375.
        assert!((sign_test(2, 8).unwrap() - 0.109_375).abs() < 1e-12);
        // Large counts stay finite: 600 : 400 is far beyond chance, 510 : 490 is not.
        assert!(sign_test(600, 400).unwrap() < 1e-9);
        assert!(sign_test(510, 490).unwrap() > 0.5);
    }
}
