//! The heatmaps of `sheepdog report` as data: the value each cell shows, its text, its colour on the report's
//! colour scale, and the scale itself. The SVG figures (`plot`, native) draw them; the page's sweep view (`wasm`)
//! hands them to JS, which only draws. One computation, so the page's colours and numbers are the report's.
//!
//! # The layout (Figures 12 and 13 as heatmaps)
//! One panel per method (in [`SweepMethod::ALL`] order), N on the vertical axis (ascending upwards), ρ on the
//! horizontal axis (ascending), the value printed in each cell; one colour scale shared by the panels.
//!
//! # The colour scale
//! plotters' viridis ([`VIRIDIS`]: the eight stops of `plotters::style::colors::colormaps::ViridisRGB`, linear
//! in RGB between them and rounded as plotters rounds; [`viridis`] is checked against plotters for every
//! t in steps of 10⁻⁴). Success is linear from 0 to 100 %; J and k_end are logarithmic between the smallest and
//! the largest value shown ([`Scale`]), since both have heavy tails. A cell without a value (no run, or no
//! successful run for a mean over successful runs) is grey ([`MISSING`]). The text is black on light cells and
//! white on dark ones ([`ink_on`]).

use super::grid::SweepMethod;
use super::summary::{Axes, CellSummary, Summary};
use crate::choice::{impl_choice, Choice};

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// The colour as CSS writes it: `#rrggbb`.
    #[must_use]
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// The stops of plotters' `ViridisRGB` (plotters 0.3.7, `style/colors/colormaps.rs`), evenly spaced on [0, 1].
pub const VIRIDIS: [Rgb; 8] = [
    Rgb(68, 1, 84),
    Rgb(70, 50, 127),
    Rgb(54, 92, 141),
    Rgb(39, 127, 143),
    Rgb(31, 162, 136),
    Rgb(74, 194, 110),
    Rgb(160, 219, 57),
    Rgb(254, 232, 37),
];

/// The colour of a cell without a value.
pub const MISSING: Rgb = Rgb(210, 210, 210);

/// The colour of `t` on viridis, exactly as plotters computes `ViridisRGB.get_color(t)` for an `f64`: `t` is
/// clamped to [0, 1] (a value that is not finite gets the colour of 0), then interpolated linearly between the
/// two nearest of the [`VIRIDIS`] stops and rounded.
#[must_use]
pub fn viridis(t: f64) -> Rgb {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let (lower, upper) = (x.floor() as usize, x.ceil() as usize);
    // plotters' weight of the lower stop: ceil(x) − x (0 when x is a whole number, where both stops are one).
    let r = x.ceil() - x;
    let mix = |a: u8, b: u8| ((1.0 - r) * f64::from(a) + r * f64::from(b)).round() as u8;
    let (a, b) = (VIRIDIS[upper], VIRIDIS[lower]);
    Rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The text colour on `fill`, as the report prints it: black on light colours (luma above 140), else white.
#[must_use]
pub fn ink_on(fill: Rgb) -> Rgb {
    let luma = 0.299 * f64::from(fill.0) + 0.587 * f64::from(fill.1) + 0.114 * f64::from(fill.2);
    if luma > 140.0 {
        Rgb(0, 0, 0)
    } else {
        Rgb(255, 255, 255)
    }
}

/// The quantity a heatmap shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Metric {
    /// The success rate (Figure 12), printed in %.
    Success,
    /// The mean J over the successful runs (Figure 13).
    Distance,
    /// The mean k_end over the successful runs.
    Steps,
}

impl Choice for Metric {
    const FIELD: &'static str = "metric";
    const ALL: &'static [Self] = &[Metric::Success, Metric::Distance, Metric::Steps];

    fn name(self) -> &'static str {
        match self {
            Metric::Success => "success",
            Metric::Distance => "distance",
            Metric::Steps => "k-end",
        }
    }
}

impl_choice!(Metric);

impl Metric {
    /// The cell's value: the success rate, or the mean over the successful runs (`None` without any).
    #[must_use]
    pub fn value(self, c: &CellSummary) -> Option<f64> {
        match self {
            Metric::Success => Some(c.success_rate),
            Metric::Distance => c.mean_distance,
            Metric::Steps => c.mean_k_end,
        }
    }

    /// The sample standard deviation behind a mean (`None` for the success rate and below two successes).
    #[must_use]
    pub fn sd(self, c: &CellSummary) -> Option<f64> {
        match self {
            Metric::Success => None,
            Metric::Distance => c.sd_distance,
            Metric::Steps => c.sd_k_end,
        }
    }

    /// Whether the value is a mean over the successful runs only.
    #[must_use]
    pub fn over_successes(self) -> bool {
        self != Metric::Success
    }

    /// Whether the colour scale is logarithmic (the means) rather than linear from 0 to 100 % (success).
    #[must_use]
    pub fn is_log(self) -> bool {
        self != Metric::Success
    }

    /// The figure's title.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Metric::Success => "Guidance success rate (%)",
            Metric::Distance => {
                "Mean total distance J of the dog over the successful runs (n = their number, if not all)"
            }
            Metric::Steps => "Mean k_end over the successful runs (n = their number, if not all)",
        }
    }

    /// A value as a cell prints it: the success rate in whole per cent, a mean to the unit.
    #[must_use]
    pub fn format(self, v: f64) -> String {
        match self {
            Metric::Success => format!("{:.0}", 100.0 * v),
            Metric::Distance | Metric::Steps => format!("{v:.0}"),
        }
    }
}

/// A heatmap's colour scale: linear on [0, 1] for success, logarithmic on [lo, hi] for the means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// The metric.
    pub metric: Metric,
    /// The value at the bottom of the scale.
    pub lo: f64,
    /// The value at the top.
    pub hi: f64,
    /// Whether any value was shown (without one, a logarithmic scale is only a placeholder: lo = 1, hi = e).
    pub empty: bool,
}

impl Scale {
    /// The scale of `metric` over the finite `values` shown: [0, 1] for success; for the means, from the
    /// smallest value (at least 10⁻⁹) to the largest (at least 1.0001 × the smallest).
    #[must_use]
    pub fn of(metric: Metric, values: impl IntoIterator<Item = f64>) -> Self {
        let values: Vec<f64> = values.into_iter().filter(|v| v.is_finite()).collect();
        let empty = values.is_empty();
        if !metric.is_log() {
            return Self {
                metric,
                lo: 0.0,
                hi: 1.0,
                empty,
            };
        }
        if empty {
            return Self {
                metric,
                lo: 1.0,
                hi: std::f64::consts::E,
                empty,
            };
        }
        let lo = values
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
            .max(1e-9);
        let hi = values
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            .max(lo * 1.0001);
        Self {
            metric,
            lo,
            hi,
            empty,
        }
    }

    /// Where `v` lies on the scale, 0 at `lo` and 1 at `hi` (not clamped).
    #[must_use]
    pub fn position(&self, v: f64) -> f64 {
        if self.metric.is_log() {
            (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            v
        }
    }

    /// The colour of `v`.
    #[must_use]
    pub fn color(&self, v: f64) -> Rgb {
        viridis(self.position(v))
    }

    /// The value at position `t` of the scale.
    #[must_use]
    pub fn value_at(&self, t: f64) -> f64 {
        if self.metric.is_log() {
            (self.lo.ln() + t * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            t
        }
    }

    /// The colour bar's five labelled ticks, as (position, label): `0 %` … `100 %` for success; for the means,
    /// the values at 0, ¼, ½, ¾ and 1 of the scale, to the unit. None for an empty logarithmic scale.
    #[must_use]
    pub fn ticks(&self) -> Vec<(f64, String)> {
        if self.metric.is_log() && self.empty {
            return Vec::new();
        }
        (0..=4)
            .map(|k| {
                let t = f64::from(k) / 4.0;
                let label = if self.metric.is_log() {
                    format!("{:.0}", self.value_at(t))
                } else {
                    format!("{} %", 25 * k)
                };
                (t, label)
            })
            .collect()
    }
}

/// One cell of one panel.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatCell {
    /// The panel's method.
    pub method: SweepMethod,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The value (`None`: no runs, or no successful run behind a mean).
    pub value: Option<f64>,
    /// The value as printed (`—` without one).
    pub text: String,
    /// The fill colour.
    pub fill: Rgb,
    /// The text colour on the fill.
    pub ink: Rgb,
    /// Runs behind the cell (0 without a summary).
    pub runs: usize,
    /// Successful runs among them.
    pub successes: usize,
    /// The sample standard deviation behind a mean.
    pub sd: Option<f64>,
    /// The number of successful runs, printed under a mean that covers only some of the runs (`n = 3`).
    pub partial: Option<usize>,
}

/// A heatmap: its metric, scale and axes, and its cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Heatmap {
    /// The metric.
    pub metric: Metric,
    /// The colour scale, over the values shown.
    pub scale: Scale,
    /// The panels (methods) and the axes of each.
    pub axes: Axes,
    /// The cells, panel by panel (in `axes.methods` order), then N ascending, then ρ ascending.
    pub cells: Vec<HeatCell>,
}

impl Heatmap {
    /// The heatmap of `metric` over `axes`, each cell's statistics looked up with `cell(n, ρ, method)` (`None`:
    /// nothing to show yet).
    #[must_use]
    pub fn new<'a>(
        metric: Metric,
        axes: Axes,
        cell: impl Fn(usize, f64, SweepMethod) -> Option<&'a CellSummary>,
    ) -> Self {
        let mut found = Vec::with_capacity(axes.methods.len() * axes.cells());
        for &m in &axes.methods {
            for &n in &axes.ns {
                for &rho in &axes.rhos {
                    found.push((m, n, rho, cell(n, rho, m)));
                }
            }
        }
        let value =
            |c: Option<&CellSummary>| c.and_then(|c| metric.value(c)).filter(|v| v.is_finite());
        let scale = Scale::of(metric, found.iter().filter_map(|(.., c)| value(*c)));
        let cells = found
            .into_iter()
            .map(|(method, n, rho, c)| {
                let v = value(c);
                let fill = v.map_or(MISSING, |v| scale.color(v));
                let partial = c
                    .filter(|c| metric.over_successes() && c.successes > 0 && c.successes < c.runs)
                    .map(|c| c.successes);
                HeatCell {
                    method,
                    n,
                    rho,
                    value: v,
                    text: v.map_or_else(|| "—".to_string(), |v| metric.format(v)),
                    fill,
                    ink: ink_on(fill),
                    runs: c.map_or(0, |c| c.runs),
                    successes: c.map_or(0, |c| c.successes),
                    sd: c.and_then(|c| metric.sd(c)),
                    partial,
                }
            })
            .collect();
        Self {
            metric,
            scale,
            axes,
            cells,
        }
    }

    /// The heatmap of `metric` over a summary (its axes; the first configuration holding each cell).
    #[must_use]
    pub fn of(summary: &Summary, metric: Metric) -> Self {
        Self::new(metric, summary.axes().clone(), |n, rho, m| {
            summary.cell(n, rho, m)
        })
    }

    /// The panel of the method at `method` in `axes.methods`: its cells, N ascending, then ρ ascending.
    #[must_use]
    pub fn panel(&self, method: usize) -> &[HeatCell] {
        let size = self.axes.cells();
        &self.cells[method * size..(method + 1) * size]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::Config;
    use crate::experiment::record::RunRow;
    use crate::experiment::summary::summarize;

    /// The same colours as plotters' `ViridisRGB`, everywhere on [0, 1] and outside it.
    #[cfg(all(feature = "plot", not(target_arch = "wasm32")))]
    #[test]
    fn viridis_is_plotters_viridis() {
        use plotters::style::colors::colormaps::ColorMap as _;
        use plotters::style::colors::colormaps::ViridisRGB;
        for k in 0..=10_000 {
            let t = f64::from(k) / 10_000.0;
            let p = ViridisRGB.get_color(t);
            assert_eq!(viridis(t), Rgb(p.0, p.1, p.2), "t = {t}");
        }
        for t in [-1.0, 2.0] {
            let p = ViridisRGB.get_color(t);
            assert_eq!(viridis(t), Rgb(p.0, p.1, p.2), "t = {t}");
        }
        assert_eq!(viridis(f64::NAN), VIRIDIS[0]);
    }

    #[test]
    fn ends_ink_and_names() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[7]);
        assert_eq!(viridis(3.0 / 7.0), VIRIDIS[3]);
        assert_eq!(viridis(0.0).hex(), "#440154");
        assert_eq!(ink_on(viridis(0.0)), Rgb(255, 255, 255));
        assert_eq!(ink_on(viridis(1.0)), Rgb(0, 0, 0));
        assert_eq!(ink_on(MISSING), Rgb(0, 0, 0));
        crate::choice::assert_round_trip::<Metric>();
    }

    fn row(n: usize, rho: f64, method: SweepMethod, trial: u32, success: bool, j: f64) -> RunRow {
        RunRow {
            config: Config::default(),
            n,
            rho,
            method,
            team: crate::experiment::grid::Team::ONE,
            trial,
            seed: u64::from(trial),
            success,
            k_end: if success { 100 + trial } else { 10_000 },
            distance: j,
            max_distance: j,
            route_cost: None,
            initial_route_cost: None,
            producer: crate::experiment::Producer::of(&Config::default()),
        }
    }

    #[test]
    fn cells_values_scale_and_partial_means() {
        let fat = SweepMethod::Fat;
        let rows = vec![
            row(10, 0.001, fat, 0, true, 100.0),
            row(10, 0.001, fat, 1, false, 900.0),
            row(10, 0.002, fat, 0, true, 1000.0),
            row(10, 0.002, fat, 1, true, 1000.0),
            row(20, 0.001, fat, 0, false, 50.0),
        ];
        let summary = summarize(&rows);
        let success = Heatmap::of(&summary, Metric::Success);
        assert_eq!(success.axes.ns, [10, 20]);
        assert_eq!(success.cells.len(), 4);
        let texts: Vec<&str> = success.cells.iter().map(|c| c.text.as_str()).collect();
        // N = 10 (ρ = 0.001, 0.002), then N = 20 (ρ = 0.001; ρ = 0.002 has no runs).
        assert_eq!(texts, ["50", "100", "0", "—"]);
        assert_eq!(success.cells[3].fill, MISSING);
        assert_eq!(success.cells[1].fill, VIRIDIS[7]);
        assert_eq!(success.scale.ticks()[4], (1.0, "100 %".to_string()));

        let j = Heatmap::of(&summary, Metric::Distance);
        assert_eq!((j.scale.lo, j.scale.hi), (100.0, 1000.0));
        let c = &j.panel(0)[0];
        assert_eq!(
            (c.value, c.partial, c.runs, c.successes, c.sd),
            (Some(100.0), Some(1), 2, 1, None)
        );
        assert_eq!(c.fill, VIRIDIS[0]);
        assert_eq!(j.panel(0)[1].fill, VIRIDIS[7]);
        assert_eq!(j.panel(0)[1].sd, Some(0.0));
        // No successful run: no mean, grey, and nothing on the scale.
        assert_eq!((j.panel(0)[2].value, j.panel(0)[2].fill), (None, MISSING));
        let ticks: Vec<String> = j.scale.ticks().into_iter().map(|(_, l)| l).collect();
        assert_eq!(ticks, ["100", "178", "316", "562", "1000"]);
        let k = Heatmap::of(&summary, Metric::Steps);
        assert_eq!(k.panel(0)[1].value, Some(100.5));
        assert_eq!(k.panel(0)[1].text, "100");
    }

    #[test]
    fn an_empty_log_scale_has_no_ticks() {
        let s = Scale::of(Metric::Distance, [f64::NAN]);
        assert!(s.empty && s.ticks().is_empty());
        assert_eq!(Scale::of(Metric::Success, []).ticks().len(), 5);
    }
}
