//! The validity policy of link inertials (docs/CONVENTIONS.md, "Validity
//! policy"), shared by the builder and the base-body option: what is refused
//! ([`ModelError`]), what loads with a [`ModelWarning`], what `repair`
//! replaces. Inertias are about the link's centroid in the axes of its
//! inertial origin.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::builder::{LinkSpec, LoadOptions};
use crate::error::ModelError;
use crate::pose::Pose;
use crate::warning::ModelWarning;

pub(crate) fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

pub(crate) fn finite_pose(p: &Pose) -> bool {
    p.rotation.iter().all(|x| x.is_finite()) && finite3(&p.translation)
}

/// Relative shortfall of the inertia triangle inequality (`I_a + I_b ≥ I_c`)
/// tolerated before a tensor is rejected, as a fraction of the largest
/// principal moment.
pub(crate) const TRIANGLE_SLACK: f64 = 0.1;

/// Principal moments rounding-negative down to this fraction of the largest
/// are zero moments (a warning); below, the tensor is refused.
const NEGATIVE_MOMENT_RTOL: f64 = 1e-9;

/// Validates a link's inertial (docs/CONVENTIONS.md, "Validity policy"):
/// errors for what cannot be simulated, warnings for doubtful data; with
/// `options.repair` a doubtful tensor is replaced by the nearest valid one.
pub(crate) fn check_link(
    l: &mut LinkSpec,
    options: &LoadOptions,
    warnings: &mut Vec<ModelWarning>,
) -> Result<(), ModelError> {
    let el = || format!("link `{}`", l.name);
    if !l.mass.is_finite() {
        return Err(ModelError::NonFinite {
            element: el(),
            field: "inertial/mass".into(),
        });
    }
    if !finite_pose(&l.inertial_origin) {
        return Err(ModelError::NonFinite {
            element: el(),
            field: "inertial/origin".into(),
        });
    }
    if !l.inertia.iter().all(|x| x.is_finite()) {
        return Err(ModelError::NonFinite {
            element: el(),
            field: "inertial/inertia".into(),
        });
    }
    if l.mass < 0.0 {
        return Err(ModelError::BadMass {
            link: l.name.clone(),
            mass: l.mass,
        });
    }
    let i = &l.inertia;
    let scale = i.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if (i - i.transpose())
        .iter()
        .any(|x| x.abs() > 1e-12 * scale.max(1e-300))
    {
        return Err(ModelError::BadInertia {
            link: l.name.clone(),
            reason: "the tensor is not symmetric".into(),
        });
    }
    if scale == 0.0 {
        if l.mass > 0.0 {
            warnings.push(ModelWarning::ZeroMoment {
                link: l.name.clone(),
                moments: [0.0; 3],
            });
        }
        return Ok(());
    }
    let eig = SymmetricEigen::new(*i);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&x, &y| eig.eigenvalues[x].total_cmp(&eig.eigenvalues[y]));
    let m = order.map(|k| eig.eigenvalues[k]);
    let largest = m.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    // Rounding is judged against the largest moment, or against m·(1 mm)²
    // for a tensor that is zero up to rounding (entries of 1e-35 kg m²).
    let negligible = NEGATIVE_MOMENT_RTOL * largest.max(l.mass * 1e-6);
    let indefinite = m[0] < -negligible;
    if indefinite && !options.repair {
        // Pinocchio loads such a tensor and computes with it (tiago's and
        // romeo_laas_small's links in example-robot-data 6.0.0): so do we,
        // with a warning; H may then be indefinite.
        warnings.push(ModelWarning::NegativeMoment {
            link: l.name.clone(),
            moments: m,
        });
        return Ok(());
    }
    // Published data sets do not always meet the triangle inequality: ETS-VII's
    // link 2 (Yoshida 2003, Table 1) has 0.102 + 3.378 < 3.752, 7 % short.
    // A shortfall up to triangle_slack of the largest moment is silent.
    let shortfall = (m[2] - m[0] - m[1]) / largest;
    let broken_triangle =
        !indefinite && shortfall > options.triangle_slack.max(0.0) + NEGATIVE_MOMENT_RTOL;
    let mut moments = m;
    if options.repair && (broken_triangle || indefinite || m[0] < 0.0) {
        let mut r = m.map(|x| x.max(0.0));
        let t = (r[2] - r[0] - r[1]) / 3.0;
        if t > 0.0 && (broken_triangle || indefinite) {
            // Orthogonal projection onto I_c = I_a + I_b along (1, 1, -1).
            r = [r[0] + t, r[1] + t, r[2] - t];
        }
        let mut d = Vector3::zeros();
        for (slot, &k) in order.iter().enumerate() {
            d[k] = r[slot];
        }
        let v = eig.eigenvectors;
        l.inertia = v * Matrix3::from_diagonal(&d) * v.transpose();
        l.inertia = (l.inertia + l.inertia.transpose()) * 0.5;
        warnings.push(ModelWarning::InertiaRepaired {
            link: l.name.clone(),
            before: m,
            after: r,
        });
        moments = r;
    } else if broken_triangle {
        warnings.push(ModelWarning::TriangleInequality {
            link: l.name.clone(),
            moments: m,
            shortfall,
        });
    }
    if l.mass > 0.0 && moments[0] <= 0.0 {
        warnings.push(ModelWarning::ZeroMoment {
            link: l.name.clone(),
            moments,
        });
    }
    Ok(())
}
