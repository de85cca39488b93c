//! Farthest Agent Targeting (section 2.3): target t\[k\], the sheep farthest from the goal (eq. 15), be repelled
//! by n\[k\], the sheep nearest to the dog (eq. 16), push towards the goal (v_d3 of eq. 14). Ties go to the lowest
//! index.

use glam::DVec2;

use super::{farthest_from, nearest_to, DogCommand};

/// The FAT strategy (stateless).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Fat;

impl Fat {
    /// The FAT command for the sheep at `sheep`, the dog at `dog` and the goal `goal`.
    ///
    /// # Panics
    /// If `sheep` is empty.
    #[must_use]
    pub fn command(&self, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> DogCommand {
        fat_command(sheep, 0..sheep.len(), dog, goal)
    }
}

/// The FAT command restricted to the sheep `ids`, pushing towards `push_point`: the target is the sheep of `ids`
/// farthest from `push_point` (eq. 15), the nearest the sheep of `ids` nearest to the dog (eq. 16).
///
/// # Panics
/// If `ids` is empty.
#[must_use]
pub fn fat_command(
    sheep: &[DVec2],
    ids: impl Iterator<Item = usize> + Clone,
    dog: DVec2,
    push_point: DVec2,
) -> DogCommand {
    let target =
        farthest_from(sheep, ids.clone(), push_point).expect("FAT needs at least one sheep");
    let nearest = nearest_to(sheep, ids, dog).expect("FAT needs at least one sheep");
    DogCommand {
        target,
        nearest,
        push_point,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_farthest_from_goal_and_nearest_to_dog() {
        let sheep = [
            DVec2::new(10.0, 0.0),
            DVec2::new(-50.0, 0.0),
            DVec2::new(0.0, 30.0),
        ];
        let c = Fat.command(&sheep, DVec2::new(0.0, 40.0), DVec2::ZERO);
        assert_eq!(
            c,
            DogCommand {
                target: 1,
                nearest: 2,
                push_point: DVec2::ZERO
            }
        );
    }
}
