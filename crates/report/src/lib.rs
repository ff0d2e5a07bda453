//! Shared plumbing of the examples and of the `spacearm` tool's figures:
//! the `--out DIR` command line of the examples, the output directory
//! (created and probed for writing), the exit-status convention
//! ([`Stop`]: a usage error exits with status 2, a failed run with 1, after
//! one line `error: ...` on stderr) and SVG line charts of time series
//! (plotters' SVG backend): one panel ([`line_chart`]) or several panels side
//! by side or stacked ([`panels`]), and x-y lines ([`xy_chart`]).
//!
//! Non-finite samples are left out of the lines, never passed to plotters.
//!
//! [`animation`] builds the examples' animation pages. This crate is a
//! dev-dependency of the `spacearm` library (its examples) and a dependency
//! of the command line (`spacearm-cli`); the library itself does not pull in
//! plotters.

#![warn(missing_docs)]

use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use plotters::coord::Shift;
use plotters::prelude::*;

pub mod animation;
pub mod plan;

/// Why a program stops before its end: a usage error (bad option, unusable
/// output directory, a file that cannot be written; exit status 2) or a
/// failed run (exit status 1).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Stop {
    /// Bad command line, output directory or output file: exit status 2.
    Usage(String),
    /// The computation itself failed: exit status 1.
    Failed(String),
}

impl Stop {
    /// A [`Stop::Usage`] for a file `what` that could not be written because
    /// of `e`: "cannot write {what}: {e}".
    pub fn write(what: &str, e: &dyn Display) -> Self {
        Self::Usage(format!("cannot write {what}: {e}"))
    }

    /// A [`Stop::Failed`] from any error.
    pub fn failed(e: impl Display) -> Self {
        Self::Failed(e.to_string())
    }

    /// The message, without the `error: ` prefix.
    pub fn message(&self) -> &str {
        match self {
            Self::Usage(m) | Self::Failed(m) => m,
        }
    }

    /// The exit status: 2 for [`Stop::Usage`], 1 for [`Stop::Failed`].
    pub fn status(&self) -> u8 {
        match self {
            Self::Usage(_) => 2,
            Self::Failed(_) => 1,
        }
    }
}

impl Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Stop {}

/// The exit code of a program's result: success, or the line
/// `error: <message>` on stderr and the status of [`Stop::status`].
pub fn finish(result: Result<(), Stop>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(stop) => {
            eprintln!("error: {stop}");
            ExitCode::from(stop.status())
        }
    }
}

/// The frame of the example program `name`: its ready output directory
/// ([`output_dir`]; nothing more when help was asked for), the example's
/// `body` writing into it, `wrote <dir>` on stdout, and the exit code of
/// [`finish`].
pub fn run_example(name: &str, body: impl FnOnce(&Path) -> Result<(), Stop>) -> ExitCode {
    finish(output_dir(name).and_then(|out| match out {
        Some(dir) => {
            body(&dir)?;
            println!("wrote {}", dir.display());
            Ok(())
        }
        None => Ok(()),
    }))
}

/// The usage text of an example `name` that takes `--out DIR` (default
/// `target/<name>/`) and `-h/--help`.
pub fn usage(name: &str) -> String {
    format!(
        "usage: {name} [--out DIR] [--no-animation]\n  --out DIR   output directory (default target/{name}/)\n  --no-animation  do not write animation.html (also: SPACEARM_NO_ANIMATION=1)\n  -h, --help  this help"
    )
}

/// The spacearm workspace's root folder: two levels above this crate's
/// manifest (`crates/report`), fixed at compile time.
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors().nth(2).unwrap_or(here).to_path_buf()
}

/// The default output directory of the example `name`:
/// `<workspace root>/target/<name>`.
pub fn default_out_dir(name: &str) -> PathBuf {
    workspace_root().join("target").join(name)
}

/// Parses the command line `args` (without the program name) of the example
/// `name`: `--out DIR` or `--out=DIR` (default [`default_out_dir`]) and
/// `-h/--help`. `Ok(None)` means help was asked for (and is not printed
/// here: see [`out_dir_from_env`]); a missing or empty DIR or an unknown
/// option is a [`Stop::Usage`].
pub fn parse_out_args(
    name: &str,
    args: impl IntoIterator<Item = String>,
) -> Result<Option<PathBuf>, Stop> {
    let mut out = default_out_dir(name);
    let mut args = args.into_iter();
    while let Some(a) = args.next() {
        if a == "-h" || a == "--help" {
            return Ok(None);
        }
        if a == "--no-animation" {
            continue;
        }
        let dir = if a == "--out" {
            args.next()
        } else if let Some(d) = a.strip_prefix("--out=") {
            Some(d.to_string())
        } else {
            return Err(Stop::Usage(format!(
                "unknown option `{a}`\n{}",
                usage(name)
            )));
        };
        match dir {
            Some(d) if !d.is_empty() => out = PathBuf::from(d),
            _ => return Err(Stop::Usage("--out needs a directory".into())),
        }
    }
    Ok(Some(out))
}

/// [`parse_out_args`] on the process's arguments; prints the [`usage`] text
/// on stdout when help was asked for (then `Ok(None)`).
pub fn out_dir_from_env(name: &str) -> Result<Option<PathBuf>, Stop> {
    let out = parse_out_args(name, std::env::args().skip(1))?;
    if out.is_none() {
        println!("{}", usage(name));
    }
    Ok(out)
}

/// Creates the output directory `dir` (and its parents) and checks that it
/// takes files by writing and removing a probe file; a failure is a
/// [`Stop::Usage`] naming the directory.
pub fn prepare_out_dir(dir: &Path) -> Result<(), Stop> {
    std::fs::create_dir_all(dir).map_err(|e| {
        Stop::Usage(format!(
            "cannot create output directory {}: {e}",
            dir.display()
        ))
    })?;
    let probe = dir.join(".write_test");
    std::fs::write(&probe, b"")
        .map_err(|e| Stop::Usage(format!("cannot write to {}: {e}", dir.display())))?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

/// [`out_dir_from_env`], then [`prepare_out_dir`]: the ready output
/// directory of the example `name`, or `Ok(None)` when help was asked for.
pub fn output_dir(name: &str) -> Result<Option<PathBuf>, Stop> {
    let out = out_dir_from_env(name)?;
    if let Some(dir) = &out {
        prepare_out_dir(dir)?;
    }
    Ok(out)
}

/// Whether an example writes its `animation.html`: not when its command
/// line has `--no-animation`, nor when `SPACEARM_NO_ANIMATION` is set to
/// anything but `0` or nothing.
pub fn animation_wanted() -> bool {
    let env_off = std::env::var("SPACEARM_NO_ANIMATION").is_ok_and(|v| !v.is_empty() && v != "0");
    !env_off && !std::env::args().skip(1).any(|a| a == "--no-animation")
}

/// Writes `out/animation.html` from the page `build` makes (see
/// [`crate::animation`]) unless [`animation_wanted`] says not; prints the
/// page's warnings on stderr. A failure is a [`Stop::Usage`] naming the
/// page.
pub fn write_animation(
    out: &Path,
    build: impl FnOnce() -> Result<spacearm_viewer::Animation, spacearm_viewer::ViewerError>,
) -> Result<(), Stop> {
    if !animation_wanted() {
        return Ok(());
    }
    let page = out.join("animation.html");
    let warnings = build()
        .and_then(|a| a.write_html(&page))
        .map_err(|e| Stop::write("animation.html", &e))?;
    for w in warnings {
        eprintln!("warning: {w}");
    }
    Ok(())
}

/// The path of the file `file` of the workspace's `robots/` folder.
pub fn robot_file(file: &str) -> PathBuf {
    workspace_root().join("robots").join(file)
}

/// Loads the URDF `robots/<file>` of the workspace; a failure is a
/// [`Stop::Failed`] naming the file.
pub fn load_robot(file: &str) -> Result<spacearm_model::Model, Stop> {
    let path = robot_file(file);
    spacearm_model::Model::from_urdf_file(&path)
        .map_err(|e| Stop::Failed(format!("{}: {e}", path.display())))
}

/// A robot of the workspace's `robots/` folder on its flexible base: the
/// URDF `robots/<name>.urdf` (its path for the animation's colours, and
/// the loaded model) and the base file `robots/<name>.flex.toml`.
pub struct FlexibleRobot {
    /// The URDF's path.
    pub urdf: PathBuf,
    /// The loaded model.
    pub model: spacearm_model::Model,
    /// The flexible-base file's path.
    pub flex: PathBuf,
    /// The base parameters read from it (K_b, D_b, mask, rest pose).
    pub params: spacearm_flexible_base::BaseParameters,
}

/// Loads `robots/<name>.urdf` and `robots/<name>.flex.toml`; a failure is a
/// [`Stop::Failed`] naming the file.
pub fn load_flexible_robot(name: &str) -> Result<FlexibleRobot, Stop> {
    let model = load_robot(&format!("{name}.urdf"))?;
    let flex = robot_file(&format!("{name}.flex.toml"));
    // The error names the file.
    let params =
        spacearm_flexible_base::BaseParameters::from_toml_file(&flex).map_err(Stop::failed)?;
    Ok(FlexibleRobot {
        urdf: robot_file(&format!("{name}.urdf")),
        model,
        flex,
        params,
    })
}

/// Writes `summary` as indented JSON, with a final newline, to
/// `out/summary.json`.
pub fn write_summary(out: &Path, summary: &impl serde::Serialize) -> Result<(), Stop> {
    let text = serde_json::to_string_pretty(summary)
        .map_err(|e| Stop::Failed(format!("summary.json: {e}")))?;
    std::fs::write(out.join("summary.json"), text + "\n")
        .map_err(|e| Stop::write("summary.json", &e))
}

/// A drawing failure of plotters (I/O of the SVG file or a layout error).
pub type DrawError = Box<dyn std::error::Error>;

/// The smallest and largest finite values of `series`; `None` without any
/// finite value.
pub fn finite_bounds<'a>(series: impl IntoIterator<Item = &'a [f64]>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for ys in series {
        for &y in ys.iter().filter(|y| y.is_finite()) {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// The y range `(lo, hi)` covering every finite value of `series`: centred
/// on the values, half-width 0.55 × their span but at least `min_half_span`.
/// Without any finite value: `(-1, 1)`.
pub fn padded_range(series: &[(String, Vec<f64>)], min_half_span: f64) -> (f64, f64) {
    let Some((lo, hi)) = finite_bounds(series.iter().map(|(_, v)| v.as_slice())) else {
        return (-1.0, 1.0);
    };
    let mid = 0.5 * (lo + hi);
    let half = (0.55 * (hi - lo)).max(min_half_span);
    (mid - half, mid + half)
}

/// Tick labels readable at any scale for the axis range `range`: scientific
/// notation when the span is below 1e-2 or the values reach 1e4, otherwise
/// up to three decimals without trailing zeros.
pub fn tick_format(range: (f64, f64)) -> impl Fn(&f64) -> String {
    let span = range.1 - range.0;
    let big = range.0.abs().max(range.1.abs());
    let sci = span < 1e-2 || big >= 1e4;
    move |x: &f64| {
        if sci {
            format!("{x:.3e}")
        } else {
            let s = format!("{x:.3}");
            let s = s.trim_end_matches('0').trim_end_matches('.');
            if s == "-0" {
                "0".into()
            } else {
                s.into()
            }
        }
    }
}

/// The numbers `xs`, each written by `fmt`, joined by `sep` (a table cell
/// of a joint vector or an attitude).
pub fn join_numbers(xs: &[f64], sep: &str, fmt: impl Fn(&f64) -> String) -> String {
    let cells: Vec<String> = xs.iter().map(fmt).collect();
    cells.join(sep)
}

/// One panel of a time-series chart: named series sampled at the times `t`
/// (s, the x axis).
pub struct Panel<'a> {
    /// Caption above the panel (none: no caption).
    pub caption: Option<&'a str>,
    /// The y-axis label, with the unit.
    pub y_label: &'a str,
    /// The sample times (s).
    pub t: &'a [f64],
    /// `(name, values)`, one value per time; named in the legend.
    pub series: &'a [(String, Vec<f64>)],
    /// The y range; `None`: [`padded_range`] of the values with a minimum
    /// half-span of 1e-9.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes.
    pub legend: SeriesLabelPosition,
}

impl<'a> Panel<'a> {
    /// A panel without caption, on the values' own range, with the legend
    /// at the upper right.
    pub fn new(y_label: &'a str, t: &'a [f64], series: &'a [(String, Vec<f64>)]) -> Self {
        Self {
            caption: None,
            y_label,
            t,
            series,
            y_range: None,
            legend: SeriesLabelPosition::UpperRight,
        }
    }

    /// The same panel with the caption `caption`.
    pub fn caption(mut self, caption: &'a str) -> Self {
        self.caption = Some(caption);
        self
    }

    /// The same panel on the y range `range`.
    pub fn y_range(mut self, range: (f64, f64)) -> Self {
        self.y_range = Some(range);
        self
    }

    /// The same panel on [`padded_range`] of its own values, with the
    /// minimum half-span `min_half_span`.
    pub fn padded(self, min_half_span: f64) -> Self {
        let range = padded_range(self.series, min_half_span);
        self.y_range(range)
    }

    /// The same panel with the legend at `position`.
    pub fn legend(mut self, position: SeriesLabelPosition) -> Self {
        self.legend = position;
        self
    }
}

/// [`line_chart`] written to `out/file`; a failure is a [`Stop::write`]
/// naming `file`.
pub fn write_line_chart(
    out: &Path,
    file: &str,
    title: &str,
    panel: &Panel<'_>,
) -> Result<(), Stop> {
    line_chart(&out.join(file), title, panel).map_err(|e| Stop::write(file, &e))
}

/// How [`panels`] arranges its panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// In one row, left to right (a figure of 700 × 560 px per panel).
    SideBySide,
    /// In one column, top to bottom (960 px wide, 330 px per panel).
    Stacked,
}

/// Draws a one-panel time-series line chart titled `title` (time in s on
/// the x axis) into the SVG file `path` (960 × 540 px).
pub fn line_chart(path: &Path, title: &str, panel: &Panel<'_>) -> Result<(), DrawError> {
    let root = SVGBackend::new(path, (960, 540)).into_drawing_area();
    root.fill(&WHITE)?;
    draw_panel(&root, panel, Some((title, 22)))?;
    root.present()?;
    Ok(())
}

/// Draws the `panels` under the common title `title`, arranged by `layout`,
/// into the SVG file `path`.
pub fn panels(
    path: &Path,
    title: &str,
    layout: Layout,
    panels: &[Panel<'_>],
) -> Result<(), DrawError> {
    let n = panels.len().max(1);
    let (size, grid) = match layout {
        Layout::SideBySide => ((700 * n as u32, 560), (1, n)),
        Layout::Stacked => ((960, 80 + 330 * n as u32), (n, 1)),
    };
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 24))?;
    for (area, panel) in root.split_evenly(grid).iter().zip(panels) {
        draw_panel(area, panel, panel.caption.map(|c| (c, 20)))?;
    }
    root.present()?;
    Ok(())
}

/// Draws a chart of `(x, y)` lines (one legend entry each) titled `title`
/// into the SVG file `path` of `size` px: axis labels `labels` (x, y), axis
/// ranges `x_range`, `y_range`, the legend at `legend`. For plots that are
/// not against time, such as paths in a plane.
pub fn xy_chart(
    path: &Path,
    title: &str,
    size: (u32, u32),
    labels: (&str, &str),
    ranges: ((f64, f64), (f64, f64)),
    lines: &[(String, Vec<(f64, f64)>)],
    legend: SeriesLabelPosition,
) -> Result<(), DrawError> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let lines = lines.iter().map(|(n, pts)| (n.as_str(), pts.clone()));
    draw_lines(&root, Some((title, 22)), labels, ranges, lines, legend)?;
    root.present()?;
    Ok(())
}

fn draw_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel<'_>,
    caption: Option<(&str, u32)>,
) -> Result<(), DrawError> {
    let t = panel.t;
    let t0 = t.first().copied().filter(|x| x.is_finite()).unwrap_or(0.0);
    let mut t1 = t.last().copied().unwrap_or(1.0);
    if t1 <= t0 || t1.is_nan() {
        t1 = t0 + 1.0;
    }
    let y_range = panel
        .y_range
        .unwrap_or_else(|| padded_range(panel.series, 1e-9));
    let lines = panel.series.iter().map(|(name, ys)| {
        let points = t.iter().copied().zip(ys.iter().copied()).collect();
        (name.as_str(), points)
    });
    let labels = ("time (s)", panel.y_label);
    draw_lines(
        area,
        caption,
        labels,
        ((t0, t1), y_range),
        lines,
        panel.legend.clone(),
    )
}

fn draw_lines<'a>(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    caption: Option<(&str, u32)>,
    (x_label, y_label): (&str, &str),
    ((x0, x1), (y0, y1)): ((f64, f64), (f64, f64)),
    lines: impl Iterator<Item = (&'a str, Vec<(f64, f64)>)>,
    legend: SeriesLabelPosition,
) -> Result<(), DrawError> {
    let mut builder = ChartBuilder::on(area);
    if let Some((text, size)) = caption {
        builder.caption(text, ("sans-serif", size));
    }
    let mut chart = builder
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(100)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&tick_format((x0, x1)))
        .y_label_formatter(&tick_format((y0, y1)))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    for (k, (name, mut points)) in lines.enumerate() {
        let color = Palette99::pick(k).to_rgba();
        points.retain(|(x, y)| x.is_finite() && y.is_finite());
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))?
            .label(name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(legend)
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn out_arguments() {
        let p = |a: &[&str]| parse_out_args("ex", args(a));
        assert_eq!(p(&[]), Ok(Some(default_out_dir("ex"))));
        assert!(default_out_dir("ex").ends_with("target/ex"));
        assert_eq!(p(&["--out", "/a"]), Ok(Some(PathBuf::from("/a"))));
        assert_eq!(p(&["--out=/b"]), Ok(Some(PathBuf::from("/b"))));
        assert_eq!(p(&["-h"]), Ok(None));
        assert_eq!(p(&["--out", "/a", "--help"]), Ok(None));
        for bad in [&["--out"][..], &["--out="], &["--out", ""]] {
            assert_eq!(p(bad), Err(Stop::Usage("--out needs a directory".into())));
        }
        let e = p(&["-x"]).unwrap_err();
        assert_eq!(e.status(), 2);
        assert!(e
            .message()
            .starts_with("unknown option `-x`\nusage: ex [--out DIR]"));
        assert_eq!(Stop::failed("boom").status(), 1);
        assert_eq!(
            Stop::write("a.csv", &"full").message(),
            "cannot write a.csv: full"
        );
    }

    #[test]
    fn ranges_and_ticks() {
        let s = |v: Vec<f64>| vec![("s".to_string(), v)];
        let (lo, hi) = padded_range(&s(vec![1.0, 3.0, f64::NAN]), 0.0);
        assert!(
            (lo - 0.9).abs() < 1e-12 && (hi - 3.1).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert_eq!(padded_range(&s(vec![2.0, 2.0]), 0.5), (1.5, 2.5));
        assert_eq!(padded_range(&[], 0.5), (-1.0, 1.0));
        assert_eq!(
            finite_bounds([[f64::NAN, -2.0, 5.0].as_slice()]),
            Some((-2.0, 5.0))
        );
        assert_eq!(finite_bounds([[f64::INFINITY].as_slice()]), None);
        assert_eq!(tick_format((0.0, 1.0))(&0.25), "0.25");
        assert_eq!(tick_format((0.0, 1.0))(&-0.0), "0");
        assert_eq!(tick_format((0.0, 1e-6))(&5e-7), "5.000e-7");
    }

    #[test]
    fn charts_are_written() {
        let dir = std::env::temp_dir().join(format!("spacearm_report_{}", std::process::id()));
        prepare_out_dir(&dir).unwrap();
        let t = [0.0, 0.5, 1.0];
        let s = vec![("a".to_string(), vec![0.0, f64::NAN, 2.0])];
        line_chart(&dir.join("one.svg"), "one", &Panel::new("y (m)", &t, &s)).unwrap();
        let p = [
            Panel::new("y", &t, &s).caption("left"),
            Panel::new("y", &t, &s).y_range((-1.0, 3.0)),
        ];
        panels(&dir.join("two.svg"), "two", Layout::SideBySide, &p).unwrap();
        panels(&dir.join("col.svg"), "col", Layout::Stacked, &p).unwrap();
        let xy = vec![(
            "p".to_string(),
            vec![(0.0, 1.0), (f64::NAN, 0.0), (1.0, 2.0)],
        )];
        let ranges = ((0.0, 1.0), (0.0, 2.0));
        let ul = SeriesLabelPosition::UpperLeft;
        xy_chart(
            &dir.join("xy.svg"),
            "xy",
            (400, 400),
            ("x", "y"),
            ranges,
            &xy,
            ul,
        )
        .unwrap();
        for f in ["one.svg", "two.svg", "col.svg"] {
            let text = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(text.starts_with("<svg") && text.contains("time (s)"), "{f}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
