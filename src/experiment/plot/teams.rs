//! The figures of a sweep over several dogs (issue 25 item 4): one metric against M, one panel per (N, ρ), one
//! line per method (FAT per target rule). Colours from Okabe and Ito's palette, safe for colour-blind viewers,
//! and each line with its own marker shape as well, so no line is told by its colour alone.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{draw_heading, FONT};
use crate::choice::Choice;
use crate::experiment::grid::SweepMethod;
use crate::experiment::summary::Summary;
use crate::experiment::team::{dogs, lines, panels, point, Line, TeamMetric};
use crate::experiment::{ExperimentError, Result};
use crate::params::FatDogs;

/// Okabe–Ito: vermilion, blue, bluish green, reddish purple, orange, sky blue, black.
const PALETTE: [RGBColor; 7] = [
    RGBColor(213, 94, 0),
    RGBColor(0, 114, 178),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

/// How far apart (in M) the lines are drawn, so that equal values stay visible.
const DODGE: f64 = 0.06;

/// The marker shapes, in the order of the lines' styles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Circle,
    Triangle,
    Square,
    Cross,
}

/// The style of a line: FAT-shared vermilion circles, FAT-partitioned blue triangles, the proposed method's
/// Reverse bluish-green squares; any other line the next colour with crosses.
fn style(line: &Line, others: &mut usize) -> (RGBColor, Marker) {
    match (line.method, line.rule) {
        (SweepMethod::Fat, Some(FatDogs::Partitioned)) => (PALETTE[1], Marker::Triangle),
        (SweepMethod::Fat, _) => (PALETTE[0], Marker::Circle),
        (m, _) if m.name() == "reverse" => (PALETTE[2], Marker::Square),
        _ => {
            *others += 1;
            (PALETTE[2 + *others % (PALETTE.len() - 2)], Marker::Cross)
        }
    }
}

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    at: (i32, i32),
    marker: Marker,
    color: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let s = color.filled();
    match marker {
        Marker::Circle => area.draw(&Circle::new(at, 5, s))?,
        Marker::Triangle => area.draw(&TriangleMarker::new(at, 6, s))?,
        Marker::Square => area.draw(&Rectangle::new(
            [(at.0 - 4, at.1 - 4), (at.0 + 4, at.1 + 4)],
            s,
        ))?,
        Marker::Cross => area.draw(&Cross::new(at, 5, color.stroke_width(2)))?,
    }
    Ok(())
}

/// The SVG of `metric` against M for the rows of `summary`, one panel per (N, ρ) (success on one scale, the
/// others each panel on its own scale from 0), `subtitle` under the title.
///
/// # Errors
/// [`ExperimentError::Input`] if the summary is empty; [`ExperimentError::Plot`] if drawing fails.
pub fn team_figure(summary: &Summary, metric: TeamMetric, subtitle: &str) -> Result<String> {
    let cells = panels(summary);
    let lines = lines(summary);
    let ms = dogs(summary);
    if cells.is_empty() || lines.is_empty() {
        return Err(ExperimentError::Input(
            "nothing to plot: the summary is empty".into(),
        ));
    }
    let several_rhos = summary.axes().rhos.len() > 1;
    // Success on one scale (0–100 %); the others each panel on its own, from 0 (values differ by orders of
    // magnitude between N = 10 and N = 50).
    let ymax_of = |n: usize, rho: f64| match metric {
        TeamMetric::Success => 105.0,
        _ => {
            summary
                .cells()
                .iter()
                .filter(|c| c.n == n && c.rho.to_bits() == rho.to_bits())
                .filter_map(|c| metric.value(c))
                .filter(|v| v.is_finite())
                .fold(0.0, f64::max)
                * 1.08
                + 1.0
        }
    };
    let m_max = ms.last().copied().unwrap_or(1);
    let (x0, x1) = (0.6, m_max as f64 + 0.4);
    let per_row = cells.len().min(3);
    let rows = cells.len().div_ceil(per_row);
    let (pw, ph) = (400u32, 300u32);
    let legend_h = 40u32;
    let (w, h) = (pw * per_row as u32, 56 + ph * rows as u32 + legend_h);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE)?;
        let (top, rest) = root.split_vertically(56);
        draw_heading(&top, w, metric.title(), subtitle)?;
        let (rest, legend_area) = rest.split_vertically(ph * rows as u32);
        let row_areas = rest.split_evenly((rows, 1));
        let mut k = 0;
        for (r, row_area) in row_areas.iter().enumerate() {
            let in_row = (cells.len() - r * per_row).min(per_row);
            let pad = (pw * (per_row - in_row) as u32 / 2) as i32;
            let row_area = row_area.margin(0, 0, pad, pad);
            for area in row_area.split_evenly((1, in_row)) {
                let (n, rho) = cells[k];
                k += 1;
                let caption = if several_rhos {
                    format!("N = {n}, ρ = {rho}")
                } else {
                    format!("N = {n}")
                };
                let mut chart = ChartBuilder::on(&area)
                    .caption(caption, (FONT, 16))
                    .margin(10)
                    .x_label_area_size(38)
                    .y_label_area_size(58)
                    .build_cartesian_2d(x0..x1, 0.0..ymax_of(n, rho))?;
                chart
                    .configure_mesh()
                    .x_labels(m_max)
                    .y_labels(6)
                    .x_desc("M (dogs)")
                    .y_desc(metric.axis())
                    .x_label_formatter(&|v| {
                        if (v - v.round()).abs() < 1e-9 {
                            format!("{v:.0}")
                        } else {
                            String::new()
                        }
                    })
                    .y_label_formatter(&|v| format!("{v:.0}"))
                    .label_style((FONT, 13))
                    .axis_desc_style((FONT, 14))
                    .max_light_lines(1)
                    .light_line_style(RGBColor(235, 235, 235))
                    .draw()?;
                let mut others = 0;
                for (i, line) in lines.iter().enumerate() {
                    let (color, marker) = style(line, &mut others);
                    // Each line a little apart from the others, so that equal values stay visible.
                    let dodge = (i as f64 - (lines.len() - 1) as f64 / 2.0) * DODGE;
                    // One polyline per run of consecutive M with a value: a missing value breaks the line.
                    let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                    for &m in &ms {
                        match point(summary, line, n, rho, m)
                            .and_then(|c| metric.value(c))
                            .filter(|v| v.is_finite())
                        {
                            Some(v) => segments
                                .last_mut()
                                .expect("never empty")
                                .push((m as f64 + dodge, v)),
                            None => segments.push(Vec::new()),
                        }
                    }
                    for seg in segments.iter().filter(|s| !s.is_empty()) {
                        chart.draw_series(LineSeries::new(seg.clone(), color.stroke_width(2)))?;
                        let s = color.filled();
                        let at = seg.iter().map(|&p| EmptyElement::at(p));
                        match marker {
                            Marker::Circle => {
                                chart.draw_series(at.map(|e| e + Circle::new((0, 0), 5, s)))?;
                            }
                            Marker::Triangle => {
                                chart.draw_series(
                                    at.map(|e| e + TriangleMarker::new((0, 0), 6, s)),
                                )?;
                            }
                            Marker::Square => {
                                chart.draw_series(
                                    at.map(|e| e + Rectangle::new([(-4, -4), (4, 4)], s)),
                                )?;
                            }
                            Marker::Cross => {
                                chart.draw_series(
                                    at.map(|e| e + Cross::new((0, 0), 5, color.stroke_width(2))),
                                )?;
                            }
                        }
                    }
                }
            }
        }
        // A shared legend below the panels: each line's colour and marker with its label.
        let (lw, _) = legend_area.dim_in_pixel();
        let slot = (lw / lines.len() as u32) as i32;
        let mut others = 0;
        for (i, line) in lines.iter().enumerate() {
            let (color, marker) = style(line, &mut others);
            let cx = slot * i as i32 + 24;
            legend_area.draw(&PathElement::new(
                vec![(cx, 18), (cx + 30, 18)],
                color.stroke_width(2),
            ))?;
            draw_marker(&legend_area, (cx + 15, 18), marker, color)?;
            legend_area.draw(&Text::new(
                line.label(),
                (cx + 38, 18),
                (FONT, 14)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
        }
        root.present()?;
    }
    Ok(svg)
}
