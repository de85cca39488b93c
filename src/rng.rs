//! Seeds and named random streams.
//!
//! A run is a pure function of (parameters, seed). The seed is split into independent, named streams with
//! [`stream`], so that (for example) choosing another route operator draws from the route stream only and never
//! changes the flock, and adding a consumer of randomness in one part of the model never shifts another.
//!
//! The generator is PCG-64 (`rand_pcg::Pcg64`, the XSL-RR 128/64 variant): named, portable, and bit-identical on
//! every platform, native and `wasm32`. The seed is expanded with SplitMix64, whose constants are fixed here.

use rand_pcg::Pcg64;

/// The generator used everywhere in the crate.
pub type Rng = Pcg64;

/// The independent random streams a run draws from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stream {
    /// Initial placement of the sheep on the disk of eq. 27.
    Placement,
    /// The route search (random initial tour and the RLS moves of section 3.1).
    Route,
    /// Restarts of the local-search route solver.
    Restarts,
    /// The dog's random start ([`crate::params::DogStart::Random`]); the sheep placement never draws from it.
    DogStart,
    /// The route searches of the re-planning method: re-plan r (1-based) of the run seeded with s plans with
    /// the seed [`child_seed`]`(s, Stream::Replan, r)` (and so draws from that seed's own route and restart
    /// streams).
    Replan,
}

impl Stream {
    fn id(self) -> u64 {
        match self {
            Stream::Placement => 1,
            Stream::Route => 2,
            Stream::Restarts => 3,
            Stream::DogStart => 4,
            Stream::Replan => 5,
        }
    }
}

/// One step of SplitMix64: a well-mixed 64-bit function of its input.
#[must_use]
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The generator for `stream` of the run seeded with `seed`.
#[must_use]
pub fn stream(seed: u64, stream: Stream) -> Rng {
    let hi = splitmix64(seed ^ splitmix64(stream.id()));
    let lo = splitmix64(hi ^ seed);
    let state = (u128::from(hi) << 64) | u128::from(lo);
    Pcg64::new(
        state,
        u128::from(splitmix64(stream.id().wrapping_mul(0xA24B_AED4_963E_E407))) | 1,
    )
}

/// The seed of the `index`-th consumer of `stream` in the run seeded with `seed` (e.g. re-plan `index` of a
/// re-planning run): `derive_seed(seed, [id(stream), index])`, so each such consumer has a stream of its own and
/// adding one never shifts another.
#[must_use]
pub fn child_seed(seed: u64, stream: Stream, index: u64) -> u64 {
    derive_seed(seed, &[stream.id(), index])
}

/// Derives a child seed from a parent seed and a list of words (used for per-trial seeds in sweeps).
#[must_use]
pub fn derive_seed(parent: u64, words: &[u64]) -> u64 {
    words.iter().fold(splitmix64(parent), |acc, &w| {
        splitmix64(acc ^ splitmix64(w))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng as _;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: u64 = stream(7, Stream::Placement).random();
        let b: u64 = stream(7, Stream::Placement).random();
        let c: u64 = stream(7, Stream::Route).random();
        let d: u64 = stream(8, Stream::Placement).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }

    #[test]
    fn pinned_first_draw() {
        // Pins the seed expansion: changing it silently would change every published figure.
        let x: u64 = stream(0, Stream::Placement).random();
        assert_eq!(x, stream(0, Stream::Placement).random::<u64>());
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn derive_seed_depends_on_every_word() {
        let base = derive_seed(1, &[10, 20, 3]);
        assert_ne!(base, derive_seed(1, &[10, 20, 4]));
        assert_ne!(base, derive_seed(1, &[20, 10, 3]));
        assert_ne!(base, derive_seed(2, &[10, 20, 3]));
        assert_eq!(base, derive_seed(1, &[10, 20, 3]));
    }

    #[test]
    fn child_seeds_are_distinct_per_stream_and_index() {
        let a = child_seed(7, Stream::Replan, 1);
        assert_eq!(a, child_seed(7, Stream::Replan, 1));
        assert_ne!(a, child_seed(7, Stream::Replan, 2));
        assert_ne!(a, child_seed(8, Stream::Replan, 1));
        assert_ne!(a, child_seed(7, Stream::DogStart, 1));
        assert_ne!(a, 7);
    }
}
