//! SVG figures of the subcommands (plotters' SVG backend): stacked
//! time-series panels (`simulate`, drawn by [`spacearm_report::panels`]) and a heat map with a colour bar
//! (`sweep`). Every function returns a [`CliError`] naming the file on
//! failure; non-finite samples are left out of lines and drawn grey in heat
//! maps, never passed to plotters.

use std::path::Path;

use plotters::prelude::*;

use spacearm_report::{self as report, tick_format};

use crate::cli_error::CliError;

/// One panel of a time-series figure: a y-axis label and named series (each
/// sampled at the figure's common times).
pub struct Panel {
    /// The y-axis label, with the unit.
    pub y_label: String,
    /// `(name, values)`; `values` has one entry per time.
    pub series: Vec<(String, Vec<f64>)>,
}

impl Panel {
    /// A panel with the label `y_label`.
    pub fn new(y_label: impl Into<String>, series: Vec<(String, Vec<f64>)>) -> Self {
        Self {
            y_label: y_label.into(),
            series,
        }
    }
}

type PlotResult = Result<(), Box<dyn std::error::Error>>;

fn draw_error(path: &Path) -> impl Fn(Box<dyn std::error::Error>) -> CliError + '_ {
    move |e| CliError::new(format!("cannot draw {}: {e}", path.display()))
}

/// The y range covering every finite value of `series`, padded by 5 %; a
/// constant (or empty) range is widened so that the axis stays readable.
pub fn value_range<'a>(series: impl IntoIterator<Item = &'a [f64]>) -> (f64, f64) {
    let Some((lo, hi)) = report::finite_bounds(series) else {
        return (-1.0, 1.0);
    };
    let mid = 0.5 * (lo + hi);
    let half = if hi > lo {
        0.525 * (hi - lo)
    } else {
        // A constant: a window of ±10 % of it (±1 about zero).
        if mid == 0.0 {
            1.0
        } else {
            0.1 * mid.abs()
        }
    };
    (mid - half, mid + half)
}

/// Draws the panels stacked vertically, all against the times `t` (s), into
/// the SVG file `path`.
pub fn time_series(path: &Path, title: &str, t: &[f64], panels: &[Panel]) -> Result<(), CliError> {
    draw_time_series(path, title, t, panels).map_err(draw_error(path))
}

fn draw_time_series(path: &Path, title: &str, t: &[f64], panels: &[Panel]) -> PlotResult {
    let drawn: Vec<report::Panel<'_>> = panels
        .iter()
        .map(|p| {
            let range = value_range(p.series.iter().map(|(_, v)| v.as_slice()));
            report::Panel::new(&p.y_label, t, &p.series).y_range(range)
        })
        .collect();
    report::panels(path, title, report::Layout::Stacked, &drawn)
}

/// A regular grid of cells for [`heat_map`]: `nx × ny` cells covering
/// `x_range × y_range`, the value of cell (ix, iy) at `values[iy * nx + ix]`
/// (`None` or non-finite: no data, drawn grey).
pub struct Grid<'a> {
    /// Number of cells along x.
    pub nx: usize,
    /// Number of cells along y.
    pub ny: usize,
    /// The x extent (left edge of the first cell, right edge of the last).
    pub x_range: (f64, f64),
    /// The y extent.
    pub y_range: (f64, f64),
    /// Cell values, row-major in y.
    pub values: &'a [Option<f64>],
}

/// Labels of a [`heat_map`].
pub struct HeatLabels<'a> {
    /// Figure title.
    pub title: &'a str,
    /// x-axis label with unit.
    pub x: &'a str,
    /// y-axis label with unit.
    pub y: &'a str,
    /// What the colour shows, with unit.
    pub value: &'a str,
}

/// A colour of the sequential map (dark blue → teal → green → yellow) for
/// `s` in [0, 1].
pub fn colormap(s: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [68.0, 1.0, 84.0]),
        (0.25, [59.0, 82.0, 139.0]),
        (0.5, [33.0, 145.0, 140.0]),
        (0.75, [94.0, 201.0, 98.0]),
        (1.0, [253.0, 231.0, 37.0]),
    ];
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let k = STOPS
        .windows(2)
        .position(|w| s <= w[1].0)
        .unwrap_or(STOPS.len() - 2);
    let ((a, ca), (b, cb)) = (STOPS[k], STOPS[k + 1]);
    let f = if b > a { (s - a) / (b - a) } else { 0.0 };
    let mix = |i: usize| (ca[i] + f * (cb[i] - ca[i])).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(0), mix(1), mix(2))
}

/// Draws a heat map of `grid` with a colour bar into the SVG file `path`.
/// The colour scale spans the finite values (low: dark, high: yellow).
pub fn heat_map(path: &Path, labels: &HeatLabels<'_>, grid: &Grid<'_>) -> Result<(), CliError> {
    if grid.values.len() != grid.nx * grid.ny || grid.nx == 0 || grid.ny == 0 {
        return Err(CliError::new(format!(
            "cannot draw {}: {} cell values for a {}×{} grid",
            path.display(),
            grid.values.len(),
            grid.nx,
            grid.ny
        )));
    }
    draw_heat_map(path, labels, grid).map_err(draw_error(path))
}

fn draw_heat_map(path: &Path, labels: &HeatLabels<'_>, grid: &Grid<'_>) -> PlotResult {
    let finite = |v: &Option<f64>| v.filter(|x| x.is_finite());
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in grid.values.iter().filter_map(finite) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (0.0, 1.0);
    }
    if hi <= lo {
        hi = lo + 1e-12 * lo.abs().max(1.0);
    }
    let scale = |v: f64| (v - lo) / (hi - lo);

    let root = SVGBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(labels.title, ("sans-serif", 22))?;
    let (left, right) = root.split_horizontally(740);
    let (x0, x1) = grid.x_range;
    let (y0, y1) = grid.y_range;
    let mut chart = ChartBuilder::on(&left)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(labels.x)
        .y_desc(labels.y)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    let dx = (x1 - x0) / grid.nx as f64;
    let dy = (y1 - y0) / grid.ny as f64;
    let grey = RGBColor(200, 200, 200);
    chart.draw_series((0..grid.ny).flat_map(|iy| {
        (0..grid.nx).map(move |ix| {
            let color = match finite(&grid.values[iy * grid.nx + ix]) {
                Some(v) => colormap(scale(v)),
                None => grey,
            };
            let (ax, ay) = (x0 + ix as f64 * dx, y0 + iy as f64 * dy);
            Rectangle::new([(ax, ay), (ax + dx, ay + dy)], color.filled())
        })
    }))?;

    // The colour bar: a column of cells from lo to hi.
    let mut bar = ChartBuilder::on(&right)
        .margin_top(15)
        .margin_bottom(60)
        .margin_right(20)
        .y_label_area_size(100)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(labels.value)
        .y_label_formatter(&tick_format((lo, hi)))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 15))
        .draw()?;
    let steps = 100;
    let h = (hi - lo) / steps as f64;
    bar.draw_series((0..steps).map(|k| {
        let a = lo + k as f64 * h;
        Rectangle::new(
            [(0.0, a), (1.0, a + h)],
            colormap((k as f64 + 0.5) / steps as f64).filled(),
        )
    }))?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_cover_the_values_and_survive_constants() {
        let (lo, hi) = value_range([[1.0, 3.0, f64::NAN].as_slice()]);
        assert!(lo < 1.0 && hi > 3.0, "{lo} {hi}");
        let (lo, hi) = value_range([[2.0, 2.0].as_slice()]);
        assert!(
            (lo - 1.8).abs() < 1e-12 && (hi - 2.2).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert_eq!(value_range([[0.0].as_slice()]), (-1.0, 1.0));
        assert_eq!(tick_format((0.0, 1.0))(&0.25), "0.25");
        assert_eq!(tick_format((0.0, 1.0))(&-0.0), "0");
        assert_eq!(tick_format((0.0, 1e-6))(&5e-7), "5.000e-7");
        assert_eq!(value_range(std::iter::empty()), (-1.0, 1.0));
    }

    #[test]
    fn colormap_ends_and_clamps() {
        assert_eq!(colormap(0.0), RGBColor(68, 1, 84));
        assert_eq!(colormap(1.0), RGBColor(253, 231, 37));
        assert_eq!(colormap(2.0), colormap(1.0));
        assert_eq!(colormap(f64::NAN), colormap(0.0));
    }
}
