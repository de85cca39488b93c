//! Table 2 of the paper (section 4.1): R_init = √(N / (π ρ)) (eq. 27) recomputed, entry by entry against the
//! printed values.

use super::record::into_string;
use crate::params::initial_radius;

/// Table 2 of the paper as printed: rows ρ, columns N = 10 … 50.
pub const TABLE2_PRINTED: [(f64, [f64; 5]); 5] = [
    (0.0006, [72.84, 103.0, 126.2, 145.7, 162.9]),
    (0.0008, [63.08, 89.21, 109.3, 126.2, 141.0]),
    (0.0010, [56.42, 79.79, 97.72, 112.8, 126.2]),
    (0.0012, [51.50, 72.84, 89.21, 103.0, 115.2]),
    (0.0014, [47.68, 67.43, 82.59, 95.47, 106.6]),
];

/// The columns N of Table 2.
pub const TABLE2_NS: [usize; 5] = [10, 20, 30, 40, 50];

/// One entry of Table 2: eq. 27 against the printed value.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2Entry {
    /// ρ.
    pub rho: f64,
    /// N.
    pub n: usize,
    /// R_init = √(N / (π ρ)).
    pub r_init: f64,
    /// The value printed in the paper.
    pub printed: f64,
    /// Whether eq. 27 to 4 significant figures equals the printed value.
    pub matches: bool,
}

/// Table 2 recomputed from eq. 27, entry by entry against the paper's printed values (rows ρ, then N).
#[must_use]
pub fn table2() -> Vec<Table2Entry> {
    let mut out = Vec::new();
    for (rho, row) in TABLE2_PRINTED {
        for (n, printed) in TABLE2_NS.into_iter().zip(row) {
            let r = initial_radius(n, rho);
            let matches = sig4(r).parse::<f64>().is_ok_and(|v| v == printed);
            out.push(Table2Entry {
                rho,
                n,
                r_init: r,
                printed,
                matches,
            });
        }
    }
    out
}

/// Formats `x` to 4 significant figures (`72.84`, `103.0`, `0.001200`), as Table 2 prints its values.
#[must_use]
pub fn sig4(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let mut decimals = 3 - x.abs().log10().floor() as i32;
    loop {
        let s = format!("{:.*}", decimals.max(0) as usize, x);
        let digits = s
            .trim_start_matches(['-', '0', '.'])
            .chars()
            .filter(char::is_ascii_digit)
            .count();
        if digits > 4 && decimals > 0 {
            decimals -= 1; // rounding carried into a new leading digit (9.9996 → 10.000)
            continue;
        }
        return s;
    }
}

/// Table 2 as CSV: `rho,n,r_init,r_init_4sf,printed,matches`.
#[must_use]
pub fn table2_csv(t: &[Table2Entry]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["rho", "n", "r_init", "r_init_4sf", "printed", "matches"])
        .expect("writing to memory cannot fail");
    for e in t {
        w.write_record([
            e.rho.to_string(),
            e.n.to_string(),
            e.r_init.to_string(),
            sig4(e.r_init),
            e.printed.to_string(),
            e.matches.to_string(),
        ])
        .expect("writing to memory cannot fail");
    }
    into_string(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_figures() {
        assert_eq!(sig4(72.8366), "72.84");
        assert_eq!(sig4(103.0), "103.0");
        assert_eq!(sig4(102.99), "103.0");
        assert_eq!(sig4(97.7205), "97.72");
        assert_eq!(sig4(9.99996), "10.00");
        assert_eq!(sig4(0.0012), "0.001200");
        assert_eq!(sig4(1234.6), "1235");
        assert_eq!(sig4(12345.6), "12346");
    }

    #[test]
    fn table2_matches_but_one() {
        let t = table2();
        assert_eq!(t.len(), 25);
        let bad: Vec<_> = t
            .iter()
            .filter(|e| !e.matches)
            .map(|e| (e.n, e.rho))
            .collect();
        assert_eq!(
            bad,
            vec![(40, 0.0014)],
            "the paper's one slip: 95.37 printed as 95.47"
        );
    }
}
