//! The dog's control law, eqs. 10–14: physics only, as a function of (target, nearest, push point).
//!
//! x_d\[k+1\] = x_d\[k\] + v_d\[k\] (eq. 10) and v_d = K_d1 v_d1 + K_d2 v_d2 + K_d3 v_d3 (eq. 11) with
//! * v_d1 = −(x_d − x_t) / ‖x_d − x_t‖ — attraction to the target sheep t (eq. 12);
//! * v_d2 = (x_d − x_n) / ‖x_d − x_n‖³ — repulsion from the nearest sheep n (eq. 13);
//! * v_d3 = (x_d − p) / ‖x_d − p‖ — repulsion from the point p the flock is pushed towards (eq. 14 with p = x_g;
//!   eq. 26 with p = x_πν, the provisional destination of the proposed method's Operation A).
//!
//! [`control_velocity`] is that law, reused by every guidance strategy. *Which* sheep are t and n and which
//! point is p is the strategy's choice (FAT's eqs. 15–16, the proposed method's eqs. 24–25), made in
//! [`crate::guidance`].
//!
//! # Convention
//! Each unit vector (or inverse-square vector) whose base and tip coincide is **0**: a dog exactly on its
//! target, on its nearest sheep, or on the push point gets no contribution from that term.

use glam::DVec2;

use super::flock::{separation_summand, unit_or_zero};
use crate::params::Params;

/// The dog's gains K_d1..K_d3, named as in [`Params`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DogGains {
    /// K_d1: attraction to the target.
    pub k_attraction: f64,
    /// K_d2: repulsion from the nearest sheep.
    pub k_repulsion: f64,
    /// K_d3: repulsion from the push point (the goal, or x_πν in Operation A).
    pub k_goal_repulsion: f64,
}

impl DogGains {
    /// The gains of `params`.
    #[must_use]
    pub fn from_params(params: &Params) -> Self {
        Self {
            k_attraction: params.k_attraction,
            k_repulsion: params.k_repulsion,
            k_goal_repulsion: params.k_goal_repulsion,
        }
    }
}

/// v_d1 (eq. 12): the unit vector from the dog towards its target.
#[inline]
#[must_use]
pub fn attraction(dog: DVec2, target: DVec2) -> DVec2 {
    -unit_or_zero(dog - target)
}

/// v_d2 (eq. 13): the inverse-square repulsion from the nearest sheep.
#[inline]
#[must_use]
pub fn repulsion(dog: DVec2, nearest: DVec2) -> DVec2 {
    // (x_d − x_n) / ‖x_d − x_n‖³ is the separation summand of the offset x_d − x_n.
    separation_summand(dog - nearest)
}

/// v_d3: the unit vector from the push point to the dog (eq. 14 with the goal; eq. 26 with x_πν).
#[inline]
#[must_use]
pub fn goal_repulsion(dog: DVec2, push_point: DVec2) -> DVec2 {
    unit_or_zero(dog - push_point)
}

/// The three unweighted terms of eq. 11, \[v_d1, v_d2, v_d3\] (eqs. 12, 13 and 14 or 26), for a given target sheep
/// position, nearest sheep position and push point.
#[inline]
#[must_use]
pub fn unweighted_terms(
    dog: DVec2,
    target: DVec2,
    nearest: DVec2,
    push_point: DVec2,
) -> [DVec2; 3] {
    [
        attraction(dog, target),
        repulsion(dog, nearest),
        goal_repulsion(dog, push_point),
    ]
}

/// The three weighted terms of eq. 11, \[K_d1 v_d1, K_d2 v_d2, K_d3 v_d3\]: the summands [`control_velocity`] adds,
/// in that order.
#[inline]
#[must_use]
pub fn weighted_terms(gains: &DogGains, unweighted: [DVec2; 3]) -> [DVec2; 3] {
    let [attraction, repulsion, push] = unweighted;
    [
        gains.k_attraction * attraction,
        gains.k_repulsion * repulsion,
        gains.k_goal_repulsion * push,
    ]
}

/// The dog's velocity v_d (eq. 11) for a given target sheep position, nearest sheep position and push point.
#[inline]
#[must_use]
pub fn control_velocity(
    gains: &DogGains,
    dog: DVec2,
    target: DVec2,
    nearest: DVec2,
    push_point: DVec2,
) -> DVec2 {
    let [attraction, repulsion, push] =
        weighted_terms(gains, unweighted_terms(dog, target, nearest, push_point));
    attraction + repulsion + push
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).length() <= 1e-12 * (1.0 + b.length())
    }

    #[test]
    fn each_term_by_hand() {
        let dog = DVec2::new(0.0, 0.0);
        assert!(close(
            attraction(dog, DVec2::new(3.0, 4.0)),
            DVec2::new(0.6, 0.8)
        ));
        // (0,0)-(0,2) = (0,-2); /8 = (0,-0.25)
        assert!(close(
            repulsion(dog, DVec2::new(0.0, 2.0)),
            DVec2::new(0.0, -0.25)
        ));
        assert!(close(
            goal_repulsion(dog, DVec2::new(-5.0, 0.0)),
            DVec2::new(1.0, 0.0)
        ));
    }

    #[test]
    fn control_law_with_table_1_gains() {
        let g = DogGains::from_params(&Params::default());
        let v = control_velocity(
            &g,
            DVec2::ZERO,
            DVec2::new(3.0, 4.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(-5.0, 0.0),
        );
        // 10*(0.6,0.8) + 1000*(0,-0.25) + 4.5*(1,0) = (10.5, -242)
        assert!(close(v, DVec2::new(10.5, -242.0)));
    }

    #[test]
    fn coincident_points_contribute_zero() {
        let g = DogGains::from_params(&Params::default());
        let p = DVec2::new(1.0, 2.0);
        assert_eq!(control_velocity(&g, p, p, p, p), DVec2::ZERO);
    }
}
