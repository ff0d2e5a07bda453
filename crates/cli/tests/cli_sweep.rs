//! `spacearm sweep`, run as a program:
//! - the CSV is byte-identical with RAYON_NUM_THREADS=1 and 2 (and differs
//!   for another seed), also over several stream blocks; one row per
//!   sample; postures within the joint limits;
//!   every metric finite on ets7;
//! - one sample agrees with `spacearm rns` at the same posture, and its base
//!   rotation per joint with ‖H̃_ω⁻¹ H̃_ωm e_j‖ recomputed from `spacearm
//!   eval`'s H and CoM;
//! - `--grid` puts the two chosen joints on a K×K grid and keeps the others
//!   at the `--state` posture; bad arguments are one-line errors.

use nalgebra::{Matrix3, Vector3};
use serde_json::Value;

mod common;
use common::cli::{
    read_csv, robot_arg, skew, spacearm_threads as spacearm, stdout_ok, vecf, TempDir,
};

fn sweep_ok(args: &[&str], threads: Option<usize>) -> String {
    stdout_ok(args, &spacearm(args, threads))
}

fn col(h: &[String], name: &str) -> usize {
    h.iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&sweep_ok(args, None)).expect("JSON")
}

#[track_caller]
fn rel(what: &str, a: f64, b: f64, tol: f64) {
    assert!(
        (a - b).abs() <= tol * b.abs().max(1e-300),
        "{what}: {a} vs {b}"
    );
}

#[test]
/// Several blocks of the stream (two and a half blocks of
/// `STREAM_BLOCK` samples): with two
/// threads each block is written while the next is computed; the CSV must
/// be the one-thread CSV to the byte, every sample once, in order.
fn several_blocks_are_written_in_order_with_two_threads() {
    let dir = TempDir::new("blocks");
    let urdf_s = robot_arg!("ets7.urdf");
    let samples = 5 * spacearm::experiments::sweep::STREAM_BLOCK / 2;
    let count = samples.to_string();
    let mut texts = Vec::new();
    for threads in [1, 2] {
        let out = dir.path(&format!("t{threads}"));
        let args = ["sweep", urdf_s, "--samples", count.as_str(), "--quiet"];
        sweep_ok(
            &[&args[..], &["--out", out.to_str().unwrap()]].concat(),
            Some(threads),
        );
        texts.push(std::fs::read_to_string(out.join("sweep.csv")).expect("csv"));
    }
    assert!(
        texts[0] == texts[1],
        "1 and 2 threads must give the same CSV"
    );
    let rows: Vec<&str> = texts[0].lines().skip(1).collect();
    assert_eq!(rows.len(), samples);
    for (k, row) in rows.iter().enumerate() {
        assert!(row.starts_with(&format!("{k},")), "row {k} out of order");
    }
}

#[test]
fn deterministic_in_parallel_and_consistent_with_rns() {
    let dir = TempDir::new("random");
    let urdf_s = robot_arg!("ets7.urdf");
    let samples = 60;
    let n_s = samples.to_string();
    let mut texts = Vec::new();
    for (threads, seed, tag) in [(1, "11", "a"), (2, "11", "b"), (2, "12", "c")] {
        let out = dir.path(tag);
        sweep_ok(
            &[
                "sweep",
                urdf_s,
                "--samples",
                &n_s,
                "--seed",
                seed,
                "--out",
                out.to_str().unwrap(),
            ],
            Some(threads),
        );
        for f in ["heatmap.svg", "heatmap_base_rotation.svg"] {
            let svg = std::fs::read_to_string(out.join(f)).expect(f);
            assert!(svg.contains("<svg"), "{f}");
        }
        texts.push(std::fs::read_to_string(out.join("sweep.csv")).expect("csv"));
    }
    assert_eq!(texts[0], texts[1], "1 and 2 threads must give the same CSV");
    assert_ne!(texts[1], texts[2], "another seed, other postures");

    let (h, rows) = read_csv(&dir.path("a").join("sweep.csv"));
    assert_eq!(rows.len(), samples);
    assert_eq!(h.len(), 1 + 6 + 11 + 6);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), h.len());
        assert_eq!(r[0], k as f64);
        assert!(r.iter().all(|x| x.is_finite()), "row {k}: {r:?}");
        for j in 1..=6 {
            assert!(r[j].abs() <= std::f64::consts::PI, "q out of limits: {r:?}");
        }
        assert_eq!(r[col(&h, "rns_dim")], 3.0);
        assert!(r[col(&h, "eq17_condition")] >= 1.0);
        assert!(r[col(&h, "eq17_condition_eq")] >= 1.0);
    }

    // Sample 7 against `spacearm rns` at the same posture (the CSV's numbers
    // read back to the same f64).
    let k = 7;
    let q: Vec<f64> = rows[k][1..=6].to_vec();
    let qs: Vec<String> = q.iter().map(|x| x.to_string()).collect();
    let state = dir.write("s.json", &format!("{{\"q\": [{}]}}", qs.join(", ")));
    let st = state.to_str().unwrap();
    let r = json(&["rns", urdf_s, "--state", st, "--json"]);
    let row = &rows[k];
    let s17 = vecf(&r["eq17"]["singular_values"]);
    rel("eq17 σ_min", row[col(&h, "eq17_sigma_min")], s17[5], 1e-12);
    rel("eq17 σ_max", row[col(&h, "eq17_sigma_max")], s17[0], 1e-12);
    rel(
        "eq17 condition",
        row[col(&h, "eq17_condition")],
        r["eq17"]["condition_number"].as_f64().unwrap(),
        1e-12,
    );
    rel(
        "eq17 condition (eq)",
        row[col(&h, "eq17_condition_eq")],
        r["eq17"]["condition_number_row_equilibrated"]
            .as_f64()
            .unwrap(),
        1e-12,
    );
    rel(
        "eq16 condition (eq)",
        row[col(&h, "eq16_condition_eq")],
        r["eq16"]["condition_number_row_equilibrated"]
            .as_f64()
            .unwrap(),
        1e-12,
    );
    rel(
        "base rotation max",
        row[col(&h, "base_rotation_max")],
        r["base_rotation_max"].as_f64().unwrap(),
        1e-12,
    );
    // Per-joint base rotation, recomputed from eval's H and CoM.
    let e = json(&["eval", urdf_s, "--state", st]);
    let hrows: Vec<Vec<f64>> = e["H"].as_array().unwrap().iter().map(vecf).collect();
    let m = hrows[0][0];
    let rbg = Vector3::from_vec(vecf(&e["com"]));
    let h_w = Matrix3::from_fn(|i, j| hrows[3 + i][3 + j]);
    let h_w_tilde = h_w + skew(&rbg) * skew(&rbg) * m;
    let inv = h_w_tilde.try_inverse().expect("H̃_ω invertible");
    for (j, name) in ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]
        .iter()
        .enumerate()
    {
        let hv = Vector3::new(hrows[0][6 + j], hrows[1][6 + j], hrows[2][6 + j]);
        let hw = Vector3::new(hrows[3][6 + j], hrows[4][6 + j], hrows[5][6 + j]);
        let want = (inv * (hw - rbg.cross(&hv))).norm();
        rel(
            name,
            row[col(&h, &format!("base_rotation_{name}"))],
            want,
            1e-10,
        );
    }
}

#[test]
fn grid_mode_and_errors() {
    let dir = TempDir::new("grid");
    let urdf_s = robot_arg!("ets7.urdf");
    let state = dir.write("s.json", r#"{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}"#);
    let out = dir.path("g");
    sweep_ok(
        &[
            "sweep",
            urdf_s,
            "--samples",
            "16",
            "--grid",
            "--joints",
            "joint2,3",
            "--state",
            state.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    let (h, rows) = read_csv(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 16);
    let pi = std::f64::consts::PI;
    let grid: Vec<f64> = (0..4).map(|i| -pi + 2.0 * pi * i as f64 / 3.0).collect();
    for (k, r) in rows.iter().enumerate() {
        let (a, b) = (k % 4, k / 4);
        assert!((r[col(&h, "q_joint2")] - grid[a]).abs() < 1e-15, "{r:?}");
        assert!((r[col(&h, "q_joint4")] - grid[b]).abs() < 1e-15, "{r:?}");
        for (name, v) in [
            ("q_joint1", 0.1),
            ("q_joint3", 0.3),
            ("q_joint5", 0.5),
            ("q_joint6", 0.6),
        ] {
            assert_eq!(r[col(&h, name)], v);
        }
    }

    let fails = |args: &[&str], needle: &str| {
        let o = spacearm(args, None);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.contains(needle),
            "{stderr} (wanted {needle:?})"
        );
    };
    let o = out.to_str().unwrap();
    // `sweep URDF --samples N ARGS --out O` fails naming `needle`.
    let fails_with = |samples: &str, args: &[&str], needle: &str| {
        let cmd = [
            &["sweep", urdf_s, "--samples", samples],
            args,
            &["--out", o],
        ]
        .concat();
        fails(&cmd, needle)
    };
    fails_with("10", &["--grid"], "square");
    fails_with("0", &[], "--samples");
    fails_with("4", &["--joints", "joint1,elbow"], "elbow");
    fails_with("4", &["--joints", "1,1"], "differ");
    fails_with("4", &["--frame", "nose"], "nose");
    // A count that cannot be done is refused at once, in one line (it
    // used to abort on a failed 256 TB allocation, exit 134).
    fails_with("1000000000000", &[], "TB");
    fails_with("1000000000000", &["--grid"], "TB");
    fails_with("1000000000000000000", &[], "TB");
}
