//! The dog's control law, eqs. 10–15 (Farthest Agent Targeting, FAT).
//!
//! v_d = K_d1 v_d1 + K_d2 v_d2 + K_d3 v_d3 (eq. 11) with
//! * v_d1 = −(x_d − x_t) / ‖x_d − x_t‖ — attraction to the target sheep t (eq. 12);
//! * v_d2 = (x_d − x_n) / ‖x_d − x_n‖³ — repulsion from the nearest sheep n (eq. 13);
//! * v_d3 = (x_d − p) / ‖x_d − p‖ — repulsion from the point p the flock is pushed towards (eq. 14; p = x_g
//!   for FAT, the provisional destination x_πν in the proposed method's Operation A, eq. 23).
//!
//! [`control_velocity`] is that law as a function of (target, nearest, push point), reused by every guidance
//! strategy. [`farthest_from`] and [`nearest_to`] are the arg max / arg min of eqs. 15–16 over any index set.
//!
//! # Conventions
//! * Each unit vector (or inverse-square vector) whose base and tip coincide is **0**: a dog exactly on its
//!   target, on its nearest sheep, or on the push point gets no contribution from that term.
//! * **Ties** in the arg max / arg min go to the **lowest sheep index**.

use glam::DVec2;

use super::flock::{separation_summand, unit_or_zero};
use crate::params::Params;

/// The dog's gains K_d1..K_d3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DogGains {
    /// K_d1: attraction to the target.
    pub attraction: f64,
    /// K_d2: repulsion from the nearest sheep.
    pub repulsion: f64,
    /// K_d3: repulsion from the push point.
    pub push_repulsion: f64,
}

impl DogGains {
    /// The gains of `params`.
    pub fn from_params(params: &Params) -> Self {
        Self {
            attraction: params.k_attraction,
            repulsion: params.k_repulsion,
            push_repulsion: params.k_goal_repulsion,
        }
    }
}

/// v_d1 (eq. 12): the unit vector from the dog towards its target.
#[inline]
pub fn attraction(dog: DVec2, target: DVec2) -> DVec2 {
    -unit_or_zero(dog - target)
}

/// v_d2 (eq. 13): the inverse-square repulsion from the nearest sheep.
#[inline]
pub fn repulsion(dog: DVec2, nearest: DVec2) -> DVec2 {
    // (x_d − x_n) / ‖x_d − x_n‖³ is the separation summand of the offset x_d − x_n.
    separation_summand(dog - nearest)
}

/// v_d3 (eq. 14 / eq. 23): the unit vector from the push point to the dog.
#[inline]
pub fn push_repulsion(dog: DVec2, push_point: DVec2) -> DVec2 {
    unit_or_zero(dog - push_point)
}

/// The FAT control law (eq. 11) for a given target sheep position, nearest sheep position and push point.
#[inline]
pub fn control_velocity(
    gains: &DogGains,
    dog: DVec2,
    target: DVec2,
    nearest: DVec2,
    push_point: DVec2,
) -> DVec2 {
    gains.attraction * attraction(dog, target)
        + gains.repulsion * repulsion(dog, nearest)
        + gains.push_repulsion * push_repulsion(dog, push_point)
}

/// The index in `ids` of the sheep farthest from `point` (eq. 15); ties to the lowest index; `None` if empty.
pub fn farthest_from(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
) -> Option<usize> {
    extremum(positions, ids, point, |d, best| d > best)
}

/// The index in `ids` of the sheep nearest to `point` (eq. 16); ties to the lowest index; `None` if empty.
pub fn nearest_to(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
) -> Option<usize> {
    extremum(positions, ids, point, |d, best| d < best)
}

#[inline]
fn extremum(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
    better: impl Fn(f64, f64) -> bool,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for i in ids {
        let d = positions[i].distance_squared(point);
        best = match best {
            Some((bi, bd)) if !(better(d, bd) || (d == bd && i < bi)) => Some((bi, bd)),
            _ => Some((i, d)),
        };
    }
    best.map(|(i, _)| i)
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
            push_repulsion(dog, DVec2::new(-5.0, 0.0)),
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

    #[test]
    fn farthest_and_nearest_with_ties_to_lowest_index() {
        let pos = [
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 5.0),
            DVec2::new(-5.0, 0.0),
            DVec2::new(0.0, 1.0),
        ];
        assert_eq!(farthest_from(&pos, 0..4, DVec2::ZERO), Some(1));
        assert_eq!(farthest_from(&pos, [2, 1], DVec2::ZERO), Some(1));
        assert_eq!(nearest_to(&pos, 0..4, DVec2::ZERO), Some(0));
        assert_eq!(nearest_to(&pos, [3, 0], DVec2::ZERO), Some(0));
        assert_eq!(nearest_to(&pos, [2], DVec2::ZERO), Some(2));
        assert_eq!(nearest_to(&pos, [], DVec2::ZERO), None);
    }
}
