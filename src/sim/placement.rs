//! The initial flock: uniform on the disk of eq. 27, then the settling steps of section 4.1.
//!
//! 1. **Placement.** N sheep uniform on the closed disk of radius R_init = √(N / (π ρ)) centred at x_g (eq. 27),
//!    drawn by rejection from the bounding square (two uniforms per try, kept when inside the disk). Rejection
//!    uses only `+ − × ≤`, so the placement is bit-identical natively and in wasm (a polar draw would need
//!    `sin`/`cos`, whose last bit differs between platform math libraries).
//! 2. **Settling.** `settling_steps` (50) steps of the sheep law, eq. 2. The dog does **not move** while the flock
//!    settles. Whether it *repels* is the model option `settle_with_dog`: the paper reading (`true`) keeps the
//!    flight term of eq. 3 with the dog standing at x_d\[0\], because eq. 2 is the whole sheep law and the dog is
//!    already placed there; `false` settles the flock as if the dog were absent.
//! 3. The settled flock is the state at **k = 0**; the velocities of the last settling step are carried over as
//!    v\[−1\], so the first guided step sees the flock's actual motion (with 0 settling steps, v\[−1\] = 0).
//!    The dog's travel J counts from k = 0 only.

use glam::DVec2;
use rand::Rng as _;

use super::flock::{Flock, FlockDynamics};
use crate::error::Result;
use crate::params::Params;
use crate::rng::{self, Stream};

/// Draws N positions uniformly on the disk of radius R_init around x_g (eq. 27), by rejection.
#[must_use = "the positions are the only result (the generator has advanced)"]
pub fn scatter(params: &Params, rng: &mut rng::Rng) -> Vec<DVec2> {
    let r = params.initial_radius();
    let mut out = Vec::with_capacity(params.n);
    while out.len() < params.n {
        let u = DVec2::new(
            2.0 * rng.random::<f64>() - 1.0,
            2.0 * rng.random::<f64>() - 1.0,
        );
        if u.length_squared() <= 1.0 {
            out.push(params.goal + r * u);
        }
    }
    out
}

/// Runs the settling steps of section 4.1 on a flock (the dog standing at x_d\[0\] repels it when
/// `settle_with_dog`).
pub fn settle(params: &Params, flock: &mut Flock) {
    let mut dynamics = FlockDynamics::new(params);
    let dog = params.model.settle_with_dog.then_some(params.dog_start);
    for _ in 0..params.settling_steps {
        dynamics.step(flock, dog);
    }
}

/// The settled initial flock for (`params`, `seed`): placement, then settling.
///
/// # Errors
/// [`crate::Error::OutOfRange`] if `params` is invalid.
pub fn place(params: &Params, seed: u64) -> Result<Flock> {
    params.validate()?;
    let mut rng = rng::stream(seed, Stream::Placement);
    let mut flock = Flock::at_rest(scatter(params, &mut rng));
    settle(params, &mut flock);
    Ok(flock)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scatter_stays_on_the_disk_and_fills_it() {
        let p = Params::with_flock(2000, 0.001);
        let r = p.initial_radius();
        let pts = scatter(&p, &mut rng::stream(1, Stream::Placement));
        assert_eq!(pts.len(), 2000);
        assert!(pts.iter().all(|x| x.distance(p.goal) <= r));
        // Uniform on the disk: about a quarter inside r/2 (area ratio), about half in the upper half-plane.
        let inner = pts.iter().filter(|x| x.distance(p.goal) <= r / 2.0).count() as f64 / 2000.0;
        let upper = pts.iter().filter(|x| x.y > 0.0).count() as f64 / 2000.0;
        assert!((inner - 0.25).abs() < 0.04, "inner fraction {inner}");
        assert!((upper - 0.5).abs() < 0.04, "upper fraction {upper}");
    }

    #[test]
    fn placement_is_a_function_of_the_seed() {
        let p = Params::default();
        assert_eq!(place(&p, 5).unwrap(), place(&p, 5).unwrap());
        assert_ne!(place(&p, 5).unwrap(), place(&p, 6).unwrap());
    }

    #[test]
    fn settling_moves_the_flock_and_carries_velocities() {
        let p = Params::default();
        let raw = Flock::at_rest(scatter(&p, &mut rng::stream(5, Stream::Placement)));
        let settled = place(&p, 5).unwrap();
        assert_ne!(raw.positions, settled.positions);
        assert!(settled.velocities.iter().any(|v| *v != DVec2::ZERO));
        let none = Params {
            settling_steps: 0,
            ..p.clone()
        };
        let unsettled = place(&none, 5).unwrap();
        assert_eq!(unsettled, raw);
    }

    #[test]
    fn settling_with_and_without_the_dog_differ_only_by_flight() {
        let p = Params::default();
        let mut q = p.clone();
        q.model.settle_with_dog = false;
        let a = place(&p, 9).unwrap();
        let b = place(&q, 9).unwrap();
        assert_ne!(
            a, b,
            "the dog at x_d[0] sits inside the disk and must push some sheep"
        );
        let mut r = p.clone();
        r.k_flight = 0.0;
        assert_eq!(
            place(&r, 9).unwrap(),
            b,
            "with K_s4 = 0 the dog's presence is irrelevant"
        );
    }

    #[test]
    fn invalid_params_are_refused() {
        assert!(place(&Params::with_flock(0, 0.001), 1).is_err());
    }
}
