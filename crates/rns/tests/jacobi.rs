//! The Jacobi singular values of `spacearm sweep`
//! (`linalg::singular_values_jacobi`, `LowerFactor`,
//! `singular_values_of_columns`) against faer's SVD (`linalg::Svd`) and
//! against known spectra:
//! - random matrices of the sweep's shapes (3×n and 6×n, n = 3…96, rows of
//!   mixed scale like [H̃_ωm; J]): every singular value within 1e-12
//!   (relative to itself) of faer's when the matrix is well conditioned;
//! - A = U diag(σ) Vᵀ with random orthogonal U, V and a prescribed σ
//!   (condition numbers up to 1e8, a repeated σ_max, a rank-deficient
//!   case): every value within a few ε σ_max of σ (the rounding of forming
//!   A), σ_min/σ_max to 1e-12 relative when cond ≤ 1e3;
//! - the row-scaled factor (`LowerFactor::scale_rows`) has the singular
//!   values of D A;
//! - `singular_values_of_columns_batch` gives each matrix of a batch the
//!   bits it gets alone.

use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_rns::linalg::{
    singular_values_jacobi, singular_values_of_columns, singular_values_of_columns_batch,
    LowerFactor, Svd,
};

/// faer's singular values of `a`, non-increasing.
fn faer_values(a: &DMatrix<f64>) -> Vec<f64> {
    let mut svd = Svd::new(a.nrows(), a.ncols());
    svd.compute(a, "test matrix").expect("SVD");
    svd.singular_values().iter().copied().collect()
}

/// The Jacobi singular values of `a` (m ≤ 6 rows, m ≤ n) through the
/// generic entry point.
fn jacobi_values(a: &DMatrix<f64>) -> Vec<f64> {
    let (m, n) = a.shape();
    let mut rows: Vec<f64> = (0..m)
        .flat_map(|i| (0..n).map(move |j| a[(i, j)]))
        .collect();
    let mut out = vec![0.0; m];
    singular_values_jacobi(&mut rows, m, n, &mut out);
    out
}

/// The same through the sweep's fixed-size path (6 rows), raw and with
/// the rows scaled by `d`, in one batch of four as the sweep runs its four
/// factors (here the two, and the two again in the other order), checked
/// to be bit-identical to one matrix at a time.
fn factor_values(a: &DMatrix<f64>, d: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
    let n = a.ncols();
    let mut rows: Vec<f64> = (0..6)
        .flat_map(|i| (0..n).map(move |j| a[(i, j)]))
        .collect();
    let l = LowerFactor::<6>::of_rows(&mut rows, n);
    let [raw, scaled, scaled_b, raw_b] =
        singular_values_of_columns_batch(&[l.columns, l.scale_rows(d), l.scale_rows(d), l.columns]);
    assert_eq!(raw, singular_values_of_columns(l.columns));
    assert_eq!(scaled, singular_values_of_columns(l.scale_rows(d)));
    assert_eq!((raw_b, scaled_b), (raw, scaled));
    (raw, scaled)
}

fn random_orthogonal(rng: &mut ChaCha8Rng, n: usize) -> DMatrix<f64> {
    let g = DMatrix::from_fn(n, n, |_, _| rng.random::<f64>() - 0.5);
    g.qr().q()
}

#[test]
fn random_matrices_match_faer() {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut checked = 0;
    for &(m, n) in &[
        (3, 3),
        (3, 6),
        (3, 7),
        (3, 40),
        (6, 6),
        (6, 7),
        (6, 12),
        (6, 96),
    ] {
        for trial in 0..200 {
            // Rows of mixed scale, as in [H̃_ωm (kg m²); J (1)].
            let scale: Vec<f64> = (0..m)
                .map(|i| if i < 3 && trial % 2 == 0 { 100.0 } else { 1.0 })
                .collect();
            let a = DMatrix::from_fn(m, n, |i, _| scale[i] * (2.0 * rng.random::<f64>() - 1.0));
            let want = faer_values(&a);
            if want[m - 1] < 1e-3 * want[0] {
                continue;
            }
            checked += 1;
            let got = jacobi_values(&a);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                assert!(
                    (g - w).abs() <= 1e-12 * w,
                    "{m}x{n} trial {trial} σ{k}: {g} vs faer {w}"
                );
            }
            if m == 6 {
                let d: [f64; 6] = std::array::from_fn(|i| 1.0 / a.row(i).norm());
                let (raw, eq) = factor_values(&a, &d);
                let scaled = DMatrix::from_fn(6, n, |i, j| d[i] * a[(i, j)]);
                let want_eq = faer_values(&scaled);
                for k in 0..6 {
                    assert!((raw[k] - want[k]).abs() <= 1e-12 * want[k], "{n}: raw σ{k}");
                    let w = want_eq[k];
                    if want_eq[5] >= 1e-3 * want_eq[0] {
                        assert!((eq[k] - w).abs() <= 1e-12 * w, "{n}: scaled σ{k}");
                    }
                }
            }
        }
    }
    assert!(checked > 1000, "only {checked} well-conditioned cases");
}

#[test]
fn known_spectra() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let spectra: [[f64; 6]; 6] = [
        [10.0, 5.0, 2.0, 1.0, 0.5, 0.1],
        [1.0, 1.0, 0.5, 0.5, 0.25, 0.25],
        [3.0, 3.0, 3.0, 3.0, 3.0, 3.0],
        [1e3, 1.0, 1e-1, 1e-2, 1e-3, 1e-5],
        [1.0, 1e-2, 1e-4, 1e-5, 1e-6, 1e-8],
        [4.0, 2.0, 1.0, 0.5, 0.0, 0.0],
    ];
    for n in [6, 7, 12] {
        for sigma in &spectra {
            for _ in 0..20 {
                let u = random_orthogonal(&mut rng, 6);
                let v = random_orthogonal(&mut rng, n);
                let mut s = DMatrix::zeros(6, n);
                for (k, &x) in sigma.iter().enumerate() {
                    s[(k, k)] = x;
                }
                let a = &u * s * v.transpose();
                let got = jacobi_values(&a);
                let (fixed, _) = factor_values(&a, &[1.0; 6]);
                let faer = faer_values(&a);
                let cond = sigma[0] / sigma[5];
                for k in 0..6 {
                    // Forming A rounds it by a few ε σ_max.
                    let abs = 64.0 * f64::EPSILON * sigma[0];
                    for (what, x) in [("jacobi", got[k]), ("fixed", fixed[k]), ("faer", faer[k])] {
                        assert!(
                            (x - sigma[k]).abs() <= abs,
                            "n = {n}, σ = {sigma:?}: {what} σ{k} = {x}"
                        );
                    }
                    if cond <= 1e3 {
                        let rel = (got[k] - faer[k]).abs() / faer[k];
                        assert!(
                            rel <= 1e-12,
                            "n = {n}, σ = {sigma:?}: σ{k} {rel:e} from faer"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn tall_and_degenerate_inputs() {
    // A tall 6×2 matrix given by its two columns: two values.
    let a = DMatrix::from_fn(6, 2, |i, j| ((i * 5 + j * 3) as f64).sin());
    let want = faer_values(&a);
    // Column-major storage: the two columns, contiguous.
    let mut cols = a.as_slice().to_vec();
    let mut out = [0.0; 2];
    singular_values_jacobi(&mut cols, 2, 6, &mut out);
    for k in 0..2 {
        assert!((out[k] - want[k]).abs() <= 1e-13 * want[0]);
    }
    // Zero and repeated rows: exact zeros, no NaN.
    let mut rows = vec![0.0; 18];
    rows[..6].copy_from_slice(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    rows[6..12].copy_from_slice(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    let mut out = [0.0; 3];
    singular_values_jacobi(&mut rows, 3, 6, &mut out);
    assert!((out[0] - 2.0f64.sqrt() * 91.0f64.sqrt()).abs() < 1e-13 * out[0]);
    assert!(out[1].abs() < 1e-14 * out[0] && out[2] == 0.0, "{out:?}");
    let zero = LowerFactor::<6>::of_rows(&mut [0.0; 36], 6);
    assert_eq!(singular_values_of_columns(zero.columns), [0.0; 6]);
}
