//! The posture sweep of `spacearm sweep` and of the Python package's
//! `sweep_rows`: how sample k's posture is drawn, its reaction-null-space
//! analysis ([`crate::posture`]) and its CSV row text. One implementation
//! for both, so that a study split over workers (Ray) writes the same bytes
//! as the command-line tool.
//!
//! Postures (base at the origin, identity attitude: the metrics do not
//! depend on the base pose):
//! - random: each one-coordinate joint uniform within its URDF limits
//!   (joints without limits: [−π, π] rad for revolute, [−1, 1] m for
//!   prismatic); a multi-DoF joint (spherical; docs/CONVENTIONS.md, *Joint
//!   model and coordinates*) at its random configuration
//!   (`JointKind::random`: a quaternion uniform on the unit sphere); sample
//!   k draws from the ChaCha8 generator seeded with the seed on stream k,
//!   so a sample does not depend on which samples are computed with it,
//!   nor on the number of threads;
//! - grid: two one-coordinate joints on a K×K grid spanning their ranges,
//!   the others at a base posture; sample k is grid point (k mod K, k div K).
//!
//! CSV columns: `sample`, `q_<coordinate>` (rad or m, one per entry of q,
//! named by `Model::q_names`: the joint's name for a one-coordinate joint,
//! `q_shoulder.qw` .. for a spherical one), `rns_dim`,
//! `coupling_sigma_max`, `coupling_sigma_min` (of H̃_ωm), `eq17_sigma_min`,
//! `eq17_sigma_max`, `eq17_condition`, `eq17_condition_eq`,
//! `eq16_sigma_min`, `eq16_condition`, `eq16_condition_eq`,
//! `base_rotation_max`, `base_rotation_<coordinate>` (one per joint rate,
//! named by `Model::v_names`); numbers in Rust's shortest round-trip form
//! (`inf` for an infinite condition number). A robot with a passive joint
//! (a planar or floating joint inside the tree) is refused with the
//! one-line error naming it: the reaction null space assumes every joint
//! rate is commanded.
//!
//! Opt-in columns (`spacearm sweep --metrics`, [`METRIC_COLUMNS`]), appended
//! after those: the dynamic-singularity measures of
//! `spacearm_rns::reach::SingularityMeasures` — `gj_sigma_min_linear`
//! (σ_min of the translational block of the generalized Jacobian J*, m/rad),
//! `gj_sigma_min_scaled` (σ_min of J* with its rows scaled to unit norm),
//! `eq16_sigma_min_scaled` and `eq17_sigma_min_scaled` (σ_min of the
//! row-scaled eq. 16 and 17 systems).

use std::ops::Range;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use spacearm_dynamics::simulate::csv_name;
use spacearm_kinematics::State;
use spacearm_model::{FrameId, JointKind, JointLimits, Model};

use spacearm_rns::reach::{SingularityMeasures, SingularityMeter};

use crate::posture::{default_frame, AnalysisError, Analyzer, PostureMetrics};
use crate::shortest::push_shortest;
use crate::sweep_metrics::{SweepAnalyzer, SweepMetrics};

/// The sampling range of joint k: its limits, or [−π, π] / [−1, 1] when
/// unlimited (a multi-DoF joint's: that of its first coordinate).
pub fn joint_range(model: &Model, k: usize) -> (f64, f64) {
    let j = &model.joints()[k];
    j.kind.range_within(&j.limits, false)
}

/// The sampling range of every configuration coordinate (n_q, q order): a
/// one-coordinate joint's [`joint_range`]; a multi-DoF joint's
/// coordinates' default ranges (`JointKind::default_range`: [−1, 1] m for a
/// position, [−π, π] for θ, [−1, 1] for a quaternion component).
pub fn coordinate_ranges(model: &Model) -> Vec<(f64, f64)> {
    let mut ranges = Vec::with_capacity(model.nq());
    for (k, jm) in model.joint_models()[1..].iter().enumerate() {
        match jm.nq() {
            1 => ranges.push(joint_range(model, k)),
            nq => ranges.extend((0..nq).map(|c| jm.kind.default_range(c))),
        }
    }
    ranges
}

/// The posture plan: how sample k's q is made.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The sampling range of every configuration coordinate (n_q,
    /// [`coordinate_ranges`]).
    pub ranges: Vec<(f64, f64)>,
    /// Seed of the random postures (sample k uses stream k).
    pub seed: u64,
    /// (q index a, q index b, K, base posture q (n_q)) for the grid, a and
    /// b the coordinates of two one-coordinate joints; `None`: random.
    pub grid: Option<(usize, usize, usize, Vec<f64>)>,
    /// The multi-DoF joints, (kind, idx_q) in q order, drawn by
    /// `JointKind::random` (empty when every joint has one coordinate).
    pub multi_dof: Vec<(JointKind, usize)>,
}

impl Plan {
    /// The random plan of `model` with `seed`.
    pub fn random(model: &Model, seed: u64) -> Self {
        Self {
            ranges: coordinate_ranges(model),
            seed,
            grid: None,
            multi_dof: model.joint_models()[1..]
                .iter()
                .filter(|jm| jm.kind.single_dof().is_none())
                .map(|jm| (jm.kind, jm.idx_q))
                .collect(),
        }
    }

    /// Writes sample k's configuration q (n_q entries) into `q`.
    pub fn posture(&self, k: usize, q: &mut [f64]) {
        match &self.grid {
            None => {
                let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
                rng.set_stream(k as u64);
                let mut uniform = || rng.random::<f64>();
                let mut multi = self.multi_dof.iter().peekable();
                let mut c = 0;
                while c < q.len().min(self.ranges.len()) {
                    match multi.next_if(|&&(_, at)| at == c) {
                        Some(&(kind, _)) => {
                            let end = (c + kind.nq()).min(q.len());
                            kind.random(&JointLimits::NONE, &mut uniform, &mut q[c..end]);
                            c = end;
                        }
                        None => {
                            let (lo, hi) = self.ranges[c];
                            q[c] = lo + (hi - lo) * uniform();
                            c += 1;
                        }
                    }
                }
            }
            Some((a, b, kk, base)) => {
                q.copy_from_slice(base);
                let at = |j: usize, i: usize| {
                    let (lo, hi) = self.ranges[j];
                    if *kk > 1 {
                        lo + (hi - lo) * i as f64 / (*kk - 1) as f64
                    } else {
                        0.5 * (lo + hi)
                    }
                };
                q[*a] = at(*a, k % kk);
                q[*b] = at(*b, k / kk);
            }
        }
    }
}

/// A sample: its q (n_q) and its metrics.
pub type Sample = (Vec<f64>, PostureMetrics);

/// Analyzes the samples `samples` of `plan` with the task frame `frame`, in
/// parallel on the current rayon pool; `on_done` is called once per finished
/// sample (progress). The result is in sample order; the error of a sample
/// names it.
pub fn analyze_samples(
    model: &Model,
    plan: &Plan,
    frame: FrameId,
    samples: std::ops::Range<usize>,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<Sample>, AnalysisError> {
    // Validates the robot (joints) before any work.
    Analyzer::new(model)?;
    samples
        .into_par_iter()
        .map_init(
            || (Analyzer::new(model), State::zero(model)),
            |(analyzer, state), k| {
                let analyzer = analyzer.as_mut().map_err(|e| e.clone())?;
                plan.posture(k, state.q.as_mut_slice());
                let m = analyzer
                    .analyze(model, state, frame)
                    .map_err(|e| AnalysisError(format!("sample {k}: {e}")))?;
                on_done();
                Ok((state.q.as_slice().to_vec(), m))
            },
        )
        .collect()
}

/// The CSV header line (module documentation), without the line end.
pub fn csv_header(model: &Model) -> String {
    let q_names: Vec<String> = model.q_names().iter().map(|s| csv_name(s)).collect();
    let v_names: Vec<String> = model.v_names().iter().map(|s| csv_name(s)).collect();
    let mut h = vec!["sample".to_string()];
    h.extend(q_names.iter().map(|j| format!("q_{j}")));
    for c in [
        "rns_dim",
        "coupling_sigma_max",
        "coupling_sigma_min",
        "eq17_sigma_min",
        "eq17_sigma_max",
        "eq17_condition",
        "eq17_condition_eq",
        "eq16_sigma_min",
        "eq16_condition",
        "eq16_condition_eq",
        "base_rotation_max",
    ] {
        h.push(c.into());
    }
    h.extend(v_names.iter().map(|j| format!("base_rotation_{j}")));
    h.join(",")
}

/// Appends sample k's CSV row (without the line end) to `line`.
pub fn push_csv_row(line: &mut String, k: usize, (q, m): &Sample) {
    push_metrics_row(line, k, q, &SweepMetrics::from(m));
}

/// Appends sample k's CSV row (without the line end) to `line`, from its
/// q and its [`SweepMetrics`] ([`push_metrics_bytes`]).
pub fn push_metrics_row(line: &mut String, k: usize, q: &[f64], m: &SweepMetrics) {
    let mut bytes = std::mem::take(line).into_bytes();
    push_metrics_bytes(&mut bytes, k, q, m);
    // Only ASCII is written, so this is never lossy.
    *line = String::from_utf8(bytes)
        .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
}

/// Appends sample k's CSV row (without the line end) to `out`, from its q
/// and its [`SweepMetrics`]: the floats by [`push_shortest`] (Rust's
/// shortest round-trip form, the bytes of `{}`), the two integer columns
/// by [`push_integer`] (the same bytes as their f64 form). ASCII only.
pub fn push_metrics_bytes(out: &mut Vec<u8>, k: usize, q: &[f64], m: &SweepMetrics) {
    push_integer(out, k);
    push_floats(out, q);
    out.push(b',');
    push_integer(out, m.rns_dim);
    let [a, b, c, d] = m.eq17;
    let [e, f, g] = m.eq16;
    push_floats(
        out,
        &[
            m.coupling_sigma_max,
            m.coupling_sigma_min,
            a,
            b,
            c,
            d,
            e,
            f,
            g,
            m.base_rotation_max,
        ],
    );
    push_floats(out, &m.base_rotation_per_joint);
}

/// Appends `,x` for every x of `xs` (shortest round-trip form).
fn push_floats(out: &mut Vec<u8>, xs: &[f64]) {
    for &x in xs {
        out.push(b',');
        push_shortest(out, x);
    }
}

/// Appends the decimal digits of `k` to `out` (for an integer below 2⁵³
/// the bytes of its f64's shortest form too: `3` for 3.0).
pub fn push_integer(out: &mut Vec<u8>, mut k: usize) {
    let mut digits = [0u8; 20];
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (k % 10) as u8;
        k /= 10;
        if k == 0 {
            break;
        }
    }
    out.extend_from_slice(&digits[i..]);
}

/// The opt-in columns of `--metrics` (module documentation), in order.
pub const METRIC_COLUMNS: [&str; 4] = [
    "gj_sigma_min_linear",
    "gj_sigma_min_scaled",
    "eq16_sigma_min_scaled",
    "eq17_sigma_min_scaled",
];

/// What the heat maps and the summary of `spacearm sweep` keep of one
/// sample (the rest goes to the CSV as it is made).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleSummary {
    /// The positions of the two heat-map joints (0 without a pair).
    pub q_pair: (f64, f64),
    /// dim RNS of H̃_ωm.
    pub rns_dim: usize,
    /// Eq. 17: σ_min and the row-equilibrated condition number.
    pub eq17_sigma_min: f64,
    /// Eq. 17 row-equilibrated condition number.
    pub eq17_condition_eq: f64,
    /// Eq. 16 row-equilibrated condition number.
    pub eq16_condition_eq: f64,
    /// ‖H̃_ω⁻¹ H̃_ωm‖₂.
    pub base_rotation_max: f64,
    /// The opt-in columns ([`METRIC_COLUMNS`], in order) with `metrics`
    /// on; NaN without.
    pub singularity: [f64; 4],
}

/// The receiver of [`stream_samples`]' rows, piece by piece in sample
/// order: `(first sample, CSV rows, summaries)`.
pub type RowSink<'a> = dyn FnMut(usize, &str, &[SampleSummary]) -> Result<(), AnalysisError> + 'a;

/// Samples analyzed per block of [`stream_samples`]: the rows of one block
/// are all that is held in memory at a time.
pub const STREAM_BLOCK: usize = 8192;

/// What [`stream_samples`] computes beside the default columns.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StreamColumns {
    /// The two heat-map joints whose positions go into
    /// [`SampleSummary::q_pair`] (none: zeros).
    pub pair: Option<(usize, usize)>,
    /// Append the opt-in columns of `spacearm sweep --metrics`.
    pub metrics: bool,
}

/// Samples per parallel task inside a block.
const TASK: usize = 128;

/// Analyzes the samples `samples` of `plan` with the task frame `frame` on
/// the fast path ([`SweepAnalyzer`]), in parallel on the current rayon pool,
/// and hands them on in sample order, block by block
/// ([`STREAM_BLOCK`] samples, handed on in consecutive pieces of up to 128
/// samples): `sink(first, rows, summaries)` gets the
/// CSV rows of samples `first..first + summaries.len()` (each ending in
/// `\n`, [`push_metrics_row`]) and their [`SampleSummary`] (`pair`: the
/// heat-map joints), on the calling thread; with two threads or more in
/// the pool, while the next block is computed. Memory stays flat whatever
/// the number of samples (two blocks at most); the bytes do not depend on
/// the number of threads. `on_done(count)` reports
/// progress after each block. The error of a sample names it. With
/// `columns.metrics` each row also gets the opt-in columns
/// ([`METRIC_COLUMNS`]).
pub fn stream_samples(
    model: &Model,
    plan: &Plan,
    frame: FrameId,
    samples: std::ops::Range<usize>,
    columns: StreamColumns,
    sink: &mut RowSink<'_>,
    on_done: &dyn Fn(usize),
) -> Result<(), AnalysisError> {
    let StreamColumns { pair, metrics } = columns;
    // Validates the robot (joints) before any work.
    SweepAnalyzer::new(model)?;
    let meter_error =
        |e: spacearm_rns::RnsError| AnalysisError(format!("singularity measures: {e}"));
    if metrics {
        SingularityMeter::new(model, frame).map_err(meter_error)?;
    }
    let (n, nq) = (model.nv(), model.nq());
    // The rows and summaries of samples first..last, one piece per task.
    let compute = |block: Range<usize>| -> Result<Vec<Piece>, AnalysisError> {
        let (first, last) = (block.start, block.end);
        let tasks = (last - first).div_ceil(TASK);
        (0..tasks)
            .into_par_iter()
            .map_init(
                || {
                    (
                        SweepAnalyzer::new(model),
                        State::zero(model),
                        SweepMetrics::zeros(n),
                        metrics.then(|| SingularityMeter::new(model, frame)),
                    )
                },
                |(analyzer, state, m, meter), t| {
                    let analyzer = analyzer.as_mut().map_err(|e| e.clone())?;
                    let (a, b) = (first + t * TASK, last.min(first + (t + 1) * TASK));
                    // n_q + n_v + 12 fields (4 more with the metrics) of
                    // usually at most 24 bytes (a shortest f64 in the sweep's
                    // ranges and its comma): as a rule no reallocation.
                    let fields = nq + n + 12 + if meter.is_some() { 4 } else { 0 };
                    let mut text = Vec::with_capacity((b - a) * 24 * fields);
                    let mut sums = Vec::with_capacity(b - a);
                    for k in a..b {
                        plan.posture(k, state.q.as_mut_slice());
                        analyzer
                            .analyze(model, state, frame, m)
                            .map_err(|e| AnalysisError(format!("sample {k}: {e}")))?;
                        let q = state.q.as_slice();
                        push_metrics_bytes(&mut text, k, q, m);
                        let mut singularity = [f64::NAN; 4];
                        if let Some(meter) = meter {
                            let meter = meter.as_mut().map_err(|e| meter_error(e.clone()))?;
                            let extra = meter
                                .measure(model, state)
                                .map_err(|e| AnalysisError(format!("sample {k}: {e}")))?;
                            push_metrics(&mut text, &extra);
                            singularity = metric_values(&extra);
                        }
                        text.push(b'\n');
                        sums.push(SampleSummary {
                            q_pair: pair.map_or((0.0, 0.0), |(i, j)| (q[i], q[j])),
                            rns_dim: m.rns_dim,
                            eq17_sigma_min: m.eq17[0],
                            eq17_condition_eq: m.eq17[3],
                            eq16_condition_eq: m.eq16[2],
                            base_rotation_max: m.base_rotation_max,
                            singularity,
                        });
                    }
                    Ok((text, sums))
                },
            )
            .collect()
    };
    // Each task's rows in sample order, without copying them into one
    // block. They are ASCII (push_metrics_bytes): one check each.
    let mut write = |block: Range<usize>, parts: Vec<Piece>| {
        let mut at = block.start;
        for (text, sums) in &parts {
            let text = std::str::from_utf8(text).map_err(|e| {
                AnalysisError(format!("CSV rows are not UTF-8 (internal error): {e}"))
            })?;
            sink(at, text, sums)?;
            at += sums.len();
        }
        drop(parts);
        on_done(block.end - samples.start);
        Ok::<(), AnalysisError>(())
    };
    let block = |first: usize| first..samples.end.min(first.saturating_add(STREAM_BLOCK));
    // With two threads or more in the pool, a block is written (on this
    // thread) while the pool computes the next one, so that the writing is
    // not a serial phase between the parallel ones (two blocks in memory at
    // most); with one, one block after the other, as before.
    let overlap = rayon::current_num_threads() > 1;
    let first = block(samples.start);
    let mut pending = if first.is_empty() {
        None
    } else {
        Some((first.clone(), compute(first)?))
    };
    while let Some((r, parts)) = pending.take() {
        let next = block(r.end);
        if overlap && !next.is_empty() {
            // The next block as a task of the current pool; this thread
            // writes meanwhile (the scope returns only after the task has
            // run, and passes on its panic).
            let mut computed = None;
            rayon::in_place_scope(|s| {
                let (slot, range) = (&mut computed, next.clone());
                s.spawn(move |_| *slot = Some(compute(range)));
                write(r, parts)
            })?;
            let computed = computed.expect("in_place_scope runs its task before it returns");
            pending = Some((next, computed?));
        } else {
            write(r, parts)?;
            if !next.is_empty() {
                pending = Some((next.clone(), compute(next)?));
            }
        }
    }
    Ok(())
}

/// The CSV rows of one task and their summaries.
type Piece = (Vec<u8>, Vec<SampleSummary>);

/// The header of the opt-in columns, each preceded by a comma (append to
/// [`csv_header`]).
pub fn metrics_header() -> String {
    METRIC_COLUMNS.iter().map(|c| format!(",{c}")).collect()
}

/// The opt-in columns of one sample, in [`METRIC_COLUMNS`] order.
pub fn metric_values(m: &SingularityMeasures) -> [f64; 4] {
    [m.gj_linear, m.gj_scaled, m.eq16_scaled, m.eq17_scaled]
}

/// Appends the opt-in columns of one sample (each preceded by a comma).
pub fn push_metrics(out: &mut Vec<u8>, m: &SingularityMeasures) {
    push_floats(out, &metric_values(m));
}

/// The CSV rows of random samples `first..last` (each ending in `\n`) with
/// `seed` and the task frame `frame` (default: the model's last frame):
/// exactly the lines `spacearm sweep --seed SEED` writes for those samples
/// after the header ([`csv_header`]).
pub fn sweep_rows(
    model: &Model,
    seed: u64,
    first: usize,
    last: usize,
    frame: Option<FrameId>,
) -> Result<String, AnalysisError> {
    sweep_rows_with(model, seed, first, last, frame, false)
}

/// [`sweep_rows`], with the opt-in columns of `--metrics` when `metrics`
/// (the lines of `spacearm sweep --seed SEED --metrics`).
pub fn sweep_rows_with(
    model: &Model,
    seed: u64,
    first: usize,
    last: usize,
    frame: Option<FrameId>,
    metrics: bool,
) -> Result<String, AnalysisError> {
    if last < first {
        return Err(AnalysisError(format!(
            "the sample range {first}..{last} is reversed (last < first)"
        )));
    }
    let frame = match frame {
        Some(f) => f,
        None => default_frame(model)?,
    };
    let plan = Plan::random(model, seed);
    let mut text = String::new();
    stream_samples(
        model,
        &plan,
        frame,
        first..last,
        StreamColumns {
            pair: None,
            metrics,
        },
        &mut |_, rows, _| {
            text.push_str(rows);
            Ok(())
        },
        &|_| {},
    )?;
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use spacearm_test_support::robots::robot;

    #[test]
    fn postures_depend_on_seed_and_sample_only() {
        let m = robot("ets7");
        let plan = Plan::random(&m, 7);
        let (mut a, mut b, mut c) = (vec![0.0; 6], vec![0.0; 6], vec![0.0; 6]);
        plan.posture(3, &mut a);
        plan.posture(4, &mut c);
        plan.posture(3, &mut b);
        assert_eq!(a, b);
        assert_ne!(a, c);
        for (k, q) in a.iter().enumerate() {
            let (lo, hi) = plan.ranges[k];
            assert!(*q >= lo && *q <= hi);
        }
        assert_ne!(Plan::random(&m, 8).ranges, Vec::new());
    }

    #[test]
    fn grid_points_span_the_ranges() {
        let plan = Plan {
            ranges: vec![(-1.0, 1.0), (0.0, 2.0)],
            seed: 0,
            grid: Some((0, 1, 3, vec![0.0, 0.0])),
            multi_dof: Vec::new(),
        };
        let mut q = vec![0.0; 2];
        plan.posture(0, &mut q);
        assert_eq!(q, vec![-1.0, 0.0]);
        plan.posture(5, &mut q);
        assert_eq!(q, vec![1.0, 1.0]);
        plan.posture(7, &mut q);
        assert_eq!(q, vec![0.0, 2.0]);
    }

    #[test]
    /// The row writer gives the bytes of `{}` joined by commas.
    fn rows_are_display_joined_by_commas() {
        let m = SweepMetrics {
            rns_dim: 3,
            coupling_sigma_max: 12.5,
            coupling_sigma_min: 1e-300,
            eq17: [0.1, 2.0 / 3.0, f64::INFINITY, 1e21],
            eq16: [-0.0, 5e-324, 123456.789],
            base_rotation_max: 1e-7,
            base_rotation_per_joint: vec![0.3, 7.0, f64::MAX, f64::MIN_POSITIVE],
        };
        let q = [-std::f64::consts::PI, 1.0, 0.5, -2.5e-5];
        let mut line = String::from("x");
        push_metrics_row(&mut line, 17, &q, &m);
        let mut expected = vec!["x17".to_string()];
        expected.extend(q.iter().map(|x| format!("{x}")));
        expected.push(format!("{}", m.rns_dim));
        let fixed = [m.coupling_sigma_max, m.coupling_sigma_min];
        expected.extend(
            fixed
                .iter()
                .chain(&m.eq17)
                .chain(&m.eq16)
                .map(|x| format!("{x}")),
        );
        expected.push(format!("{}", m.base_rotation_max));
        expected.extend(m.base_rotation_per_joint.iter().map(|x| format!("{x}")));
        assert_eq!(line, expected.join(","));
    }

    #[test]
    fn split_ranges_concatenate_to_the_whole() {
        let m = robot("planar_2link");
        let whole = sweep_rows(&m, 3, 0, 7, None).expect("rows");
        let parts = [(0, 2), (2, 3), (3, 3), (3, 7)]
            .iter()
            .map(|&(a, b)| sweep_rows(&m, 3, a, b, None).expect("part"))
            .collect::<String>();
        assert_eq!(whole, parts);
        assert_eq!(whole.lines().count(), 7);
        assert!(whole.lines().nth(4).unwrap().starts_with("4,"));
        let cols = csv_header(&m).split(',').count();
        assert!(whole.lines().all(|l| l.split(',').count() == cols));
        assert!(matches!(
            sweep_rows(&m, 3, 5, 2, None),
            Err(crate::posture::AnalysisError(m)) if m.contains("reversed")
        ));
    }
}
