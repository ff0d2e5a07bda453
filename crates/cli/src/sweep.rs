//! `spacearm sweep ROBOT.urdf --samples N --out DIR [--seed S] [--frame NAME]
//! [--joints I,J] [--grid] [--state STATE.json] [--quiet]`: where reactionless
//! operation is well posed, over many postures, in parallel on all cores.
//!
//! For every posture it evaluates (as `spacearm rns` does, same code):
//! - the attitude reaction null space (RNS) of H̃_ωm: its dimension and the
//!   singular values of H̃_ωm;
//! - the conditioning of the seed's equation 17 system [H̃_ωm; J_ω] (the
//!   task frame's angular rate with the base attitude held) and of
//!   equation 16, [H̃_ωm; J_v − J_Tg]: smallest and largest singular value,
//!   the condition number σ_max/σ_min, and the condition number with the
//!   rows scaled to unit norm (`_eq`, free of the mixed units);
//! - the base rotation a unit joint motion causes with zero angular momentum
//!   about the centre of mass: ‖H̃_ω⁻¹ H̃_ωm e_j‖ for each joint j
//!   (rad of base rotation per rad of joint motion) and the largest over all
//!   unit joint-rate vectors, ‖H̃_ω⁻¹ H̃_ωm‖₂.
//!
//! These quantities do not depend on the base pose (a rotation of the base
//! rotates all rows alike), so the base is at the origin with the identity
//! attitude.
//!
//! # Postures
//!
//! - default: N random postures, each joint uniform within its URDF limits
//!   (joints without limits: [−π, π] rad for revolute, [−1, 1] m for
//!   prismatic). Sample k draws from the ChaCha8 generator seeded with
//!   `--seed` (default 0) on stream k, so every sample, hence the output, is
//!   the same whatever the number of threads (`RAYON_NUM_THREADS`) and the
//!   order in which they run.
//! - `--grid`: the two chosen joints on a K×K grid spanning their ranges
//!   (N = K², a square), the other joints at the `q` of `--state` (default
//!   zero, clamped into the limits). Sample k is grid point
//!   (k mod K, k div K).
//!
//! # Output (in DIR, created if needed)
//!
//! - `sweep.csv`: one row per sample, `sample`, `q_<coordinate>` (rad or m;
//!   one per entry of q, `Model::q_names`: the joint's name, or
//!   `joint.qw` .. for a multi-DoF joint), `rns_dim`,
//!   `coupling_sigma_max`, `coupling_sigma_min` (of H̃_ωm), `eq17_sigma_min`,
//!   `eq17_sigma_max`, `eq17_condition`, `eq17_condition_eq`,
//!   `eq16_sigma_min`, `eq16_condition`, `eq16_condition_eq`,
//!   `base_rotation_max`, `base_rotation_<coordinate>` (one per joint rate,
//!   `Model::v_names`); numbers in Rust's shortest round-trip form (`inf`
//!   for an infinite condition number). A passive joint (planar or
//!   floating inside the tree) is the one-line error naming it.
//! - `heatmap.svg`: log10 of `eq17_condition_eq` over the two chosen joints
//!   (`--joints`, names or 0-based joint indices, joints of one coordinate,
//!   default the first two; capped
//!   at 16, numerical singularity). On the grid, one cell per sample; for
//!   random postures, the mean over the samples in each of B×B bins
//!   (B = ⌊√(N/4)⌋ clamped to [1, 50]; empty bins grey). Dark is well
//!   posed.
//! - `heatmap_base_rotation.svg`: `base_rotation_max` on the same cells.
//! - `summary.json`: the settings and the range of each metric.
//!
//! `--metrics` appends opt-in columns to `sweep.csv` (the default output is
//! unchanged): the dynamic-singularity measures `gj_sigma_min_linear`
//! (σ_min of the translational block of the generalized Jacobian J* of the
//! task frame, m/rad), `gj_sigma_min_scaled` (σ_min of J* with its rows
//! scaled to unit norm), `eq16_sigma_min_scaled` and `eq17_sigma_min_scaled`
//! (σ_min of the row-scaled eq. 16 and 17 systems), and their ranges to
//! `summary.json`.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::json;
use spacearm::experiments::sweep::{
    csv_header, metrics_header, stream_samples, Plan, SampleSummary, StreamColumns, METRIC_COLUMNS,
};
use spacearm::model::{FrameId, Model};

use crate::cli_error::CliError;
use crate::plot::{heat_map, Grid, HeatLabels};
use crate::rns::{default_frame, num, AnalysisError, Analyzer};
use crate::simulate::Progress;
use crate::state_json;

/// Arguments of `spacearm sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    pub robot: PathBuf,
    /// Number of postures (with `--grid`: a square K², the K×K grid).
    #[arg(long, value_name = "N")]
    pub samples: usize,
    /// Output directory (created if needed): sweep.csv, heatmap.svg,
    /// heatmap_base_rotation.svg, summary.json.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Seed of the random postures (sample k uses stream k of ChaCha8).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Task frame of equations 16 and 17 (default: the model's last frame).
    #[arg(long, value_name = "NAME")]
    pub frame: Option<String>,
    /// The two joints of the heat map (and of the grid), each of one
    /// coordinate: names or 0-based joint indices, e.g. `--joints 1,2` or
    /// `--joints joint2,joint3` (default: the first two).
    #[arg(long, value_name = "I,J", value_delimiter = ',')]
    pub joints: Option<Vec<String>>,
    /// Sample the two joints on a regular K×K grid (N = K²) instead of at
    /// random; the other joints stay at the `q` of `--state`.
    #[arg(long)]
    pub grid: bool,
    /// Posture of the joints not on the grid (STATE.json `q`; default zero).
    #[arg(long, value_name = "STATE.json")]
    pub state: Option<PathBuf>,
    /// No progress bar (it is shown only on a terminal, for runs longer
    /// than half a second).
    #[arg(long)]
    pub quiet: bool,
    /// Append the dynamic-singularity columns (σ_min of J*'s translational
    /// block, of the row-scaled J* and of the row-scaled eq. 16/17 systems).
    #[arg(long)]
    pub metrics: bool,
}

/// Largest log10 condition number drawn (σ_min/σ_max below round-off).
const LOG_CONDITION_CAP: f64 = 16.0;

/// A joint given by name or 0-based index (in the list of joints), of one
/// coordinate: a heat map's axis is one joint position.
fn joint_arg(model: &Model, s: &str) -> Result<usize, CliError> {
    let s = s.trim();
    let joints = model.joints();
    let k = if let Ok(k) = s.parse::<usize>() {
        if k >= joints.len() {
            return Err(CliError::new(format!(
                "`--joints`: index {k} out of range (0-based, the robot has {} joints: {})",
                joints.len(),
                model.joint_names().join(", ")
            )));
        }
        k
    } else {
        model.joint_index(s).map_err(|_| {
            CliError::new(format!(
                "`--joints`: no joint `{s}` (joints: {}; or give 0-based indices)",
                model.joint_names().join(", ")
            ))
        })?
    };
    let kind = model.joint_model(k + 1).kind;
    if kind.nq() != 1 {
        return Err(CliError::new(format!(
            "`--joints`: joint `{}` ({}) has {} coordinates; the heat map and the grid take \
             joints of one coordinate",
            joints[k].name,
            kind.type_name(false),
            kind.nq()
        )));
    }
    Ok(k)
}

/// The q index of joint k (its coordinate, a one-coordinate joint).
fn coordinate_of(model: &Model, k: usize) -> usize {
    model.idx_q(k + 1)
}

/// Runs the sweep and writes the outputs.
pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    if args.samples == 0 {
        return Err(CliError::new("`--samples` must be at least 1"));
    }
    let frame = match &args.frame {
        Some(name) => model.frame_id(name).map_err(|_| {
            let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
            CliError::new(format!(
                "`--frame`: the robot has no link or frame `{name}` (it has: {})",
                names.join(", ")
            ))
        })?,
        None => default_frame(&model)?,
    };
    // Validates the robot (joints) before any work.
    Analyzer::new(&model)?;
    let pair = match &args.joints {
        Some(v) => {
            if v.len() != 2 {
                return Err(CliError::new(format!(
                    "`--joints` needs two joints (e.g. `--joints 0,1`), got {}",
                    v.len()
                )));
            }
            let (a, b) = (joint_arg(&model, &v[0])?, joint_arg(&model, &v[1])?);
            if a == b {
                return Err(CliError::new("`--joints`: the two joints must differ"));
            }
            Some((a, b))
        }
        // The first two joints of one coordinate.
        None => {
            let mut one = (0..model.joints().len()).filter(|&k| model.joint_model(k + 1).nq() == 1);
            one.next().zip(one.next())
        }
    };
    let mut plan = Plan::random(&model, args.seed);
    // The heat-map joints' coordinates in q.
    let pair_q = pair.map(|(a, b)| (coordinate_of(&model, a), coordinate_of(&model, b)));
    plan.grid = if args.grid {
        let (a, b) = pair_q.ok_or_else(|| {
            CliError::new("`--grid` needs a robot with at least two joints of one coordinate")
        })?;
        let kk = (args.samples as f64).sqrt().round() as usize;
        if kk * kk != args.samples {
            return Err(CliError::new(format!(
                "`--grid` needs `--samples` to be a square K² (a K×K grid), got {}; e.g. {} or {}",
                args.samples,
                kk.saturating_sub(1).max(1).pow(2),
                (kk + 1).pow(2)
            )));
        }
        let mut base = model.neutral_configuration();
        if let Some(p) = &args.state {
            let s = state_json::load(p, &model)?;
            base.copy_from_slice(s.state.q.as_slice());
        } else {
            for jm in model.joint_models()[1..].iter().filter(|jm| jm.nq() == 1) {
                let (lo, hi) = plan.ranges[jm.idx_q];
                base[jm.idx_q] = base[jm.idx_q].clamp(lo, hi);
            }
        }
        Some((a, b, kk, base))
    } else {
        if args.state.is_some() {
            return Err(CliError::new(
                "`--state` sets the joints off the grid: it needs `--grid`",
            ));
        }
        None
    };
    check_size(args.samples, model.nq())?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", args.out.display())))?;

    let progress = Progress::new(args.quiet, "postures");
    let started = std::time::Instant::now();
    let total = args.samples;
    let csv_path = args.out.join("sweep.csv");
    let fail =
        |e: std::io::Error| CliError::new(format!("cannot write {}: {e}", csv_path.display()));
    let file = std::fs::File::create(&csv_path).map_err(fail)?;
    let mut csv = std::io::BufWriter::with_capacity(1 << 20, file);
    let extra = if args.metrics {
        metrics_header()
    } else {
        String::new()
    };
    writeln!(csv, "{}{extra}", csv_header(&model)).map_err(fail)?;
    let mut maps = MapCells::new(&plan, pair_q, total);
    let mut stats = Stats::default();
    let mut write_error = None;
    let streamed = stream_samples(
        &model,
        &plan,
        frame,
        0..total,
        StreamColumns {
            pair: pair_q,
            metrics: args.metrics,
        },
        &mut |first, rows, sums| {
            if let Err(e) = csv.write_all(rows.as_bytes()) {
                write_error = Some(fail(e));
                return Err(AnalysisError("write failed".into()));
            }
            for (i, s) in sums.iter().enumerate() {
                maps.add(first + i, s);
                stats.add(s);
            }
            Ok(())
        },
        &|done| progress.set_fraction(done as f64 / total as f64),
    );
    progress.finish();
    if let Some(e) = write_error {
        return Err(e);
    }
    streamed?;
    csv.flush().map_err(fail)?;
    drop(csv);
    let wall = started.elapsed().as_secs_f64();

    let mut notes = Vec::new();
    if let Some((a, b)) = pair {
        draw_maps(&args.out, &model, &plan, (a, b), &maps)?;
    } else {
        notes.push("fewer than two joints of one coordinate: no heat map");
    }
    write_summary(args, &model, frame, &plan, pair, &stats, wall)?;
    let (lo, hi) = stats.eq17_condition_eq;
    let mut text = format!(
        "{} postures of {} in {:.3} s on {} threads: eq. 17 condition number (rows equilibrated) {} .. {}\n",
        stats.count,
        model.name(),
        wall,
        rayon::current_num_threads(),
        fmt(lo),
        fmt(hi)
    );
    for note in notes {
        text.push_str(note);
        text.push('\n');
    }
    text.push_str(&format!("wrote {}\n", args.out.display()));
    crate::write_stdout(&text)
}

/// The largest sweep.csv a sweep may write (1 TiB): beyond it the sweep
/// would run for days and fill any disk; it is refused before any work.
const MAX_CSV_BYTES: u128 = 1 << 40;

/// Refuses a sample count whose CSV would exceed [`MAX_CSV_BYTES`], with
/// one line naming the size.
fn check_size(samples: usize, n: usize) -> Result<(), CliError> {
    // A row has n + 12 numbers of at most 24 characters and the index.
    let row = (n as u128 + 12) * 24 + 21;
    let bytes = samples as u128 * row;
    if bytes > MAX_CSV_BYTES {
        return Err(CliError::new(format!(
            "`--samples {samples}`: sweep.csv would take up to {:.0} TB (the limit is 1 TiB, \
             about {} postures of this robot); sample fewer postures or split the study \
             (`sweep_rows` of the Python package takes sample ranges)",
            bytes as f64 / 1e12,
            MAX_CSV_BYTES / row
        )));
    }
    Ok(())
}

/// Running (min, max) of the metrics the summary reports.
struct Stats {
    count: usize,
    eq17_condition_eq: (f64, f64),
    eq17_sigma_min: (f64, f64),
    eq16_condition_eq: (f64, f64),
    base_rotation_max: (f64, f64),
    rns_dim: (f64, f64),
    eq17_singular: usize,
    singularity: [(f64, f64); 4],
}

impl Default for Stats {
    fn default() -> Self {
        let e = (f64::INFINITY, f64::NEG_INFINITY);
        Self {
            count: 0,
            eq17_condition_eq: e,
            eq17_sigma_min: e,
            eq16_condition_eq: e,
            base_rotation_max: e,
            rns_dim: e,
            eq17_singular: 0,
            singularity: [e; 4],
        }
    }
}

impl Stats {
    fn add(&mut self, s: &SampleSummary) {
        let fold = |r: &mut (f64, f64), x: f64| *r = (r.0.min(x), r.1.max(x));
        self.count += 1;
        fold(&mut self.eq17_condition_eq, s.eq17_condition_eq);
        fold(&mut self.eq17_sigma_min, s.eq17_sigma_min);
        fold(&mut self.eq16_condition_eq, s.eq16_condition_eq);
        fold(&mut self.base_rotation_max, s.base_rotation_max);
        fold(&mut self.rns_dim, s.rns_dim as f64);
        self.eq17_singular += usize::from(!s.eq17_condition_eq.is_finite());
        for (r, &x) in self.singularity.iter_mut().zip(&s.singularity) {
            fold(r, x);
        }
    }
}

fn fmt(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4e}")
    } else {
        "inf".into()
    }
}

/// Largest grid drawn with one cell per grid point; a finer grid is
/// binned into this many cells per axis (memory stays flat).
const MAX_GRID_CELLS: usize = 200;

/// The heat-map cells, filled sample by sample as the sweep streams: the
/// layout (nx × ny cells over the extents) and, per cell, the sum and the
/// count of the finite values of the two mapped metrics.
struct MapCells {
    nx: usize,
    ny: usize,
    x_range: (f64, f64),
    y_range: (f64, f64),
    /// K when every grid point has its own cell (sample k in cell k).
    grid: Option<usize>,
    ranges: ((f64, f64), (f64, f64)),
    cond: (Vec<f64>, Vec<usize>),
    rot: (Vec<f64>, Vec<usize>),
}

impl MapCells {
    fn new(plan: &Plan, pair: Option<(usize, usize)>, total: usize) -> Self {
        let Some((a, b)) = pair else {
            return Self::layout(0, None, (0.0, 0.0), (0.0, 0.0), ((0.0, 0.0), (0.0, 0.0)));
        };
        let (ra, rb) = (plan.ranges[a], plan.ranges[b]);
        let widen = |(lo, hi): (f64, f64)| {
            if hi > lo {
                (lo, hi)
            } else {
                (lo - 0.5, hi + 0.5)
            }
        };
        match &plan.grid {
            Some((_, _, kk, _)) if *kk <= MAX_GRID_CELLS => {
                // Cells centred on the grid points.
                let half = |(lo, hi): (f64, f64)| {
                    if *kk > 1 {
                        0.5 * (hi - lo) / (*kk - 1) as f64
                    } else {
                        0.5 * (hi - lo).max(1e-9)
                    }
                };
                let (ha, hb) = (half(ra), half(rb));
                Self::layout(
                    *kk,
                    Some(*kk),
                    (ra.0 - ha, ra.1 + ha),
                    (rb.0 - hb, rb.1 + hb),
                    (ra, rb),
                )
            }
            Some(_) => Self::layout(MAX_GRID_CELLS, None, widen(ra), widen(rb), (ra, rb)),
            None => {
                let nb = ((total as f64 / 4.0).sqrt().floor() as usize).clamp(1, 50);
                Self::layout(nb, None, widen(ra), widen(rb), (ra, rb))
            }
        }
    }

    fn layout(
        nb: usize,
        grid: Option<usize>,
        x_range: (f64, f64),
        y_range: (f64, f64),
        ranges: ((f64, f64), (f64, f64)),
    ) -> Self {
        let cells = nb * nb;
        Self {
            nx: nb,
            ny: nb,
            x_range,
            y_range,
            grid,
            ranges,
            cond: (vec![0.0; cells], vec![0; cells]),
            rot: (vec![0.0; cells], vec![0; cells]),
        }
    }

    /// Adds sample k.
    fn add(&mut self, k: usize, s: &SampleSummary) {
        if self.nx == 0 {
            return;
        }
        let cell = match self.grid {
            Some(_) => k,
            None => {
                let nb = self.nx;
                let bin = |x: f64, (lo, hi): (f64, f64)| {
                    let t = if hi > lo { (x - lo) / (hi - lo) } else { 0.5 };
                    ((t * nb as f64).floor().max(0.0) as usize).min(nb - 1)
                };
                bin(s.q_pair.1, self.ranges.1) * nb + bin(s.q_pair.0, self.ranges.0)
            }
        };
        let put = |(sum, count): &mut (Vec<f64>, Vec<usize>), v: f64| {
            if v.is_finite() {
                sum[cell] += v;
                count[cell] += 1;
            }
        };
        put(
            &mut self.cond,
            s.eq17_condition_eq.log10().min(LOG_CONDITION_CAP),
        );
        put(&mut self.rot, s.base_rotation_max);
    }

    /// Mean of the finite values per cell.
    fn means((sum, count): &(Vec<f64>, Vec<usize>)) -> Vec<Option<f64>> {
        sum.iter()
            .zip(count)
            .map(|(&s, &k)| (k > 0).then(|| s / k as f64))
            .collect()
    }

    fn grid<'a>(&self, values: &'a [Option<f64>]) -> Grid<'a> {
        Grid {
            nx: self.nx,
            ny: self.ny,
            x_range: self.x_range,
            y_range: self.y_range,
            values,
        }
    }
}

fn draw_maps(
    out: &Path,
    model: &Model,
    plan: &Plan,
    (a, b): (usize, usize),
    c: &MapCells,
) -> Result<(), CliError> {
    let (na, nb) = (&model.joints()[a].name, &model.joints()[b].name);
    let unit = |k: usize| model.joints()[k].kind.coordinate_unit(0);
    let x = format!("{na} ({})", unit(a));
    let y = format!("{nb} ({})", unit(b));
    let how = match (&plan.grid, c.grid) {
        (Some(_), Some(_)) => "grid",
        (Some(_), None) => "bin means over the grid",
        (None, _) => "bin means over random postures",
    };
    let title = format!("{}: eq. 17 [H̃_ωm; J_ω] conditioning ({how})", model.name());
    heat_map(
        &out.join("heatmap.svg"),
        &HeatLabels {
            title: &title,
            x: &x,
            y: &y,
            value: "log10 condition number (rows equilibrated)",
        },
        &c.grid(&MapCells::means(&c.cond)),
    )?;
    let title = format!(
        "{}: base rotation per unit joint motion ‖H̃_ω⁻¹H̃_ωm‖ ({how})",
        model.name()
    );
    heat_map(
        &out.join("heatmap_base_rotation.svg"),
        &HeatLabels {
            title: &title,
            x: &x,
            y: &y,
            value: "rad of base rotation per rad of joint motion",
        },
        &c.grid(&MapCells::means(&c.rot)),
    )
}

#[allow(clippy::too_many_arguments)]
fn write_summary(
    args: &SweepArgs,
    model: &Model,
    frame: FrameId,
    plan: &Plan,
    pair: Option<(usize, usize)>,
    stats: &Stats,
    wall: f64,
) -> Result<(), CliError> {
    let stat = |(lo, hi): (f64, f64)| json!({"min": num(lo), "max": num(hi)});
    let names = model.joint_names();
    let mut v = json!({
        "robot": model.name(),
        "file": args.robot.display().to_string(),
        "samples": stats.count,
        "seed": args.seed,
        "mode": if plan.grid.is_some() { "grid" } else { "random" },
        "frame": model.frame(frame).name,
        "heat_map_joints": pair.map(|(a, b)| json!([names[a], names[b]])),
        "joint_ranges": plan.ranges.iter().map(|&(lo, hi)| json!([lo, hi])).collect::<Vec<_>>(),
        "wall_time_s": wall,
        "threads": rayon::current_num_threads(),
        "eq17_condition_eq": stat(stats.eq17_condition_eq),
        "eq17_sigma_min": stat(stats.eq17_sigma_min),
        "eq16_condition_eq": stat(stats.eq16_condition_eq),
        "base_rotation_max": stat(stats.base_rotation_max),
        "rns_dim": stat(stats.rns_dim),
        "eq17_singular_samples": stats.eq17_singular,
    });
    if args.metrics {
        for (name, range) in METRIC_COLUMNS.iter().zip(stats.singularity) {
            v[*name] = stat(range);
        }
    }
    let path = args.out.join("summary.json");
    let text = serde_json::to_string_pretty(&v)
        .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
    std::fs::write(&path, text + "\n")
        .map_err(|e| CliError::new(format!("cannot write {}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(name: &str) -> Model {
        let path = format!("{}/../../robots/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
        Model::from_urdf_file(path).expect("robot")
    }

    #[test]
    fn joints_by_name_or_index() {
        let m = model("planar_2link");
        assert_eq!(joint_arg(&m, "joint2").unwrap(), 1);
        assert_eq!(joint_arg(&m, "0").unwrap(), 0);
        let msg = |s: &str| joint_arg(&m, s).unwrap_err().to_string();
        assert!(msg("2").contains("index 2 out of range"), "{}", msg("2"));
        assert!(
            msg("elbow").contains("no joint `elbow`"),
            "{}",
            msg("elbow")
        );
    }

    #[test]
    fn bins_average_finite_values() {
        let plan = Plan {
            ranges: vec![(0.0, 1.0), (0.0, 1.0)],
            seed: 0,
            grid: None,
            multi_dof: Vec::new(),
        };
        // 16 samples: 2×2 bins.
        let mut c = MapCells::new(&plan, Some((0, 1)), 16);
        assert_eq!((c.nx, c.ny), (2, 2));
        let at = |qa: f64, cond: f64| SampleSummary {
            q_pair: (qa, 0.1),
            rns_dim: 3,
            eq17_sigma_min: 1.0,
            eq17_condition_eq: cond,
            eq16_condition_eq: 1.0,
            base_rotation_max: f64::NAN,
            singularity: [f64::NAN; 4],
        };
        c.add(0, &at(0.1, 10.0));
        c.add(1, &at(0.2, 1000.0));
        // A singular posture (infinite condition) is drawn at the cap.
        c.add(2, &at(0.9, f64::INFINITY));
        let means = MapCells::means(&c.cond);
        assert_eq!(means, vec![Some(2.0), Some(16.0), None, None]);
        assert_eq!(MapCells::means(&c.rot), vec![None; 4]);
    }

    #[test]
    fn huge_sample_counts_are_refused() {
        assert!(check_size(100_000_000, 6).is_ok());
        let e = check_size(1_000_000_000_000, 6).unwrap_err().to_string();
        assert!(e.contains("TB") && !e.contains('\n'), "{e}");
    }
}
