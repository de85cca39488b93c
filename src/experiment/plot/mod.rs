//! SVG figures with plotters: the heatmaps and paper-layout panels of Figures 12 and 13 (`heatmaps.rs`), and the
//! single-case figures of section 4.2, Figures 3–5, 6 and 11 (`routes.rs`). Every function returns the SVG
//! document as a string. This file holds what both draw with: the colours, the methods' labels, the headings.

use glam::DVec2;
use plotters::coord::Shift;
use plotters::drawing::DrawingAreaErrorKind;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::grid::SweepMethod;
pub use super::heatmap::Metric;
use super::heatmap::{ink_on, viridis, Rgb};
use super::{ExperimentError, Result};
use crate::choice::Choice;
use crate::route::{Operator, Solver};

mod heatmaps;
mod routes;
mod teams;

pub use heatmaps::{heatmaps, paper_panels, replan_heatmaps};
pub use routes::{convergence_figure, route_figure, trajectory_figure};
pub use teams::team_figure;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// A drawing error is a plot error, so `?` converts it.
impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for ExperimentError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        ExperimentError::Plot(e.to_string())
    }
}

const FONT: &str = "sans-serif";
const SHEEP: RGBColor = RGBColor(214, 39, 40);
const DOG: RGBColor = RGBColor(31, 119, 180);
const ROUTE: RGBColor = RGBColor(40, 40, 40);
const GOAL: RGBColor = RGBColor(44, 160, 44);
/// The colour of a cell without a value ([`super::heatmap::MISSING`]).
const MISSING: RGBColor = RGBColor(
    super::heatmap::MISSING.0,
    super::heatmap::MISSING.1,
    super::heatmap::MISSING.2,
);
/// One colour per method, in [`SweepMethod::ALL`] order: FAT, Reverse, Exchange, Jump, two-opt, exact, then
/// the re-planning method with each solver, then Strömbom's dog.
const METHOD_COLORS: [RGBColor; 12] = [
    RGBColor(80, 80, 80),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(0, 0, 128),
];
const _: () = assert!(METHOD_COLORS.len() == SweepMethod::ALL.len());

fn method_color(m: SweepMethod) -> RGBColor {
    METHOD_COLORS[m.index()]
}

fn operator_method(operator: Operator) -> SweepMethod {
    SweepMethod::Proposed(Solver::paper(operator))
}

/// The label of a method in figures: `FAT`, `proposed (Reverse)`, …, `proposed (2-opt)`, `proposed (exact)`,
/// `re-planning (Reverse)`, …, `Strömbom` ([`SweepMethod::label`]).
#[must_use]
pub fn method_label(m: SweepMethod) -> String {
    m.label()
}

/// A colour of the heatmaps' scale as plotters' colour.
fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// The text colour on a cell of colour `c` ([`ink_on`]).
fn text_color_on(c: RGBColor) -> RGBColor {
    rgb(ink_on(Rgb(c.0, c.1, c.2)))
}

/// The heatmap colour of `t` in [0, 1]: plotters' viridis ([`viridis`]; a value that is not finite gets the
/// colour of 0).
fn colormap(t: f64) -> RGBColor {
    rgb(viridis(t))
}

fn centered(size: u32, color: RGBColor) -> TextStyle<'static> {
    (FONT, size)
        .into_font()
        .color(&color)
        .pos(Pos::new(HPos::Center, VPos::Center))
}

/// Draws a figure's title and subtitle, centred across `width`, in the top band `top`.
fn draw_heading(top: &Area<'_>, width: u32, title: &str, subtitle: &str) -> Result<()> {
    top.draw(&Text::new(
        title.to_string(),
        (width as i32 / 2, 18),
        centered(20, BLACK),
    ))?;
    top.draw(&Text::new(
        subtitle.to_string(),
        (width as i32 / 2, 42),
        centered(13, RGBColor(90, 90, 90)),
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_method_has_a_label_and_its_own_colour() {
        let labels: Vec<String> = SweepMethod::ALL.iter().map(|&m| method_label(m)).collect();
        assert_eq!(
            labels,
            [
                "FAT",
                "proposed (Reverse)",
                "proposed (Exchange)",
                "proposed (Jump)",
                "proposed (2-opt)",
                "proposed (exact)",
                "re-planning (Reverse)",
                "re-planning (Exchange)",
                "re-planning (Jump)",
                "re-planning (2-opt)",
                "re-planning (exact)",
                "Strömbom"
            ]
        );
        let m = SweepMethod::parse_with_iterations("jump", 300).unwrap();
        assert_eq!(
            method_color(m),
            method_color(operator_method(Operator::Jump))
        );
    }
}
