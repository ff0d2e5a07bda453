//! Error measures of the tests' comparisons.

/// The relative max-norm error max|got − want| / max(1, max|want|) of two
/// equally long lists (`what` names them when the lengths differ).
#[track_caller]
pub fn rel_max_err(what: &str, got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len(), "{what}: sizes differ");
    let scale = want.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    got.iter()
        .zip(want)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}
