//! Plain reference versions of ABA and CRBA, at the length of spatial_v2's
//! `FDab.m` and `HandC.m` (Featherstone, "Rigid Body Dynamics Algorithms",
//! 2008, Tables 7.1 and 6.2, floating base as in §9.2): dense 6×6 matrices,
//! body coordinates, no fusion and no packing, allocating. They are for
//! reading and for the tests, which hold [`crate::aba`] and [`crate::crba`]
//! equal to them; they are several times slower.
//!
//! The joint armature ([`Model::armature`]) adds to ABA's pivots D_i and to
//! H's joint diagonal, as in the optimized forms.
//!
//! Spatial vectors are `[linear; angular]` in each body's frame about its
//! origin; `Xup[i]` maps motions from the parent's frame to body i's. The
//! base's body twist is `T [v_b; ω_b]` with `T = blockdiag(A_bᵀ, A_bᵀ)`.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_kinematics::State;
use spacearm_model::{skew, Model, Pose, RigidInertia};

/// The motion transform child-from-parent for `ᵖX_c = x`:
/// `[Rᵀ, −Rᵀ[p]×; 0, Rᵀ]`.
fn xup(x: &Pose) -> Matrix6<f64> {
    let rt = x.rotation.transpose();
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    m.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-rt * skew(&x.translation)));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    m
}

/// `(v×)` for motions: `[[ω]×, [v]×; 0, [ω]×]`; `(v×*)` is `−(v×)ᵀ`.
fn crm(v: &Vector6<f64>) -> Matrix6<f64> {
    let (w, l) = (
        skew(&v.fixed_rows::<3>(3).into_owned()),
        skew(&v.fixed_rows::<3>(0).into_owned()),
    );
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&l);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    m
}

/// The 6×6 spatial inertia about the body origin:
/// `[m E, −m[c]×; m[c]×, I_c − m[c]×[c]×]`.
fn inertia(r: &RigidInertia) -> Matrix6<f64> {
    let c = skew(&r.com) * r.mass;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * r.mass));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-c));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&c);
    m.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(r.inertia - c * skew(&r.com)));
    m
}

/// S_i in body i's frame, 6×n_v,j.
fn subspace(model: &Model, i: usize) -> Matrix6xX<f64> {
    model.joint_kind(i).subspace()
}

/// Joint i's entries (n_v,j) of a velocity-sized vector `x` (q̇, τ).
fn part(model: &Model, x: &[f64], i: usize) -> DVector<f64> {
    DVector::from_column_slice(model.joint_model(i).v(x))
}

/// `ⁱX_p` of body i as a 6×6 motion transform.
fn parent_to_child(model: &Model, state: &State, i: usize) -> Matrix6<f64> {
    let j = model.joint_model(i);
    xup(&j
        .kind
        .placement(model.tree_placement(i), j.q(state.q.as_slice())))
}

/// `blockdiag(A, A)` for a 3×3 A.
fn block2(a: &Matrix3<f64>) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(a);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(a);
    m
}

/// Forward dynamics ν̇ = [v̇_b; ω̇_b; q̈] (world frame) by the articulated-body
/// algorithm, plainly: no external wrenches; `gravity` (world, m/s²)
/// accelerates every body alike, so it adds to v̇_b only. `None` if an
/// articulated inertia is not positive definite.
pub fn aba_reference(
    model: &Model,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
) -> Option<DVector<f64>> {
    let (nb, p) = (model.nbodies(), model.parents());
    let (ab, n) = (state.base_rotation(), model.dof());
    let t = block2(&ab.transpose());
    let mut xu = vec![Matrix6::identity(); nb];
    let nu_b = Vector6::from_iterator(
        state
            .base_velocity
            .iter()
            .chain(&state.base_angular_velocity)
            .copied(),
    );
    let mut v = vec![t * nu_b; nb];
    let (mut c, mut ia, mut pa) = (
        vec![Vector6::zeros(); nb],
        vec![Matrix6::zeros(); nb],
        vec![Vector6::zeros(); nb],
    );
    for i in 0..nb {
        if i > 0 {
            // v_i = ⁱX_p v_p + S q̇_j; c_i = v_i × S q̇_j (S is constant
            // in the child frame: c_J = 0).
            let u = subspace(model, i) * part(model, state.qd.as_slice(), i);
            xu[i] = parent_to_child(model, state, i);
            v[i] = xu[i] * v[p[i]] + u;
            c[i] = crm(&v[i]) * u;
        }
        ia[i] = inertia(model.inertia(i));
        pa[i] = -crm(&v[i]).transpose() * ia[i] * v[i];
    }
    // U_i = I^A_i S (6×n_v,j), D_i = Sᵀ U_i + armature (n_v,j × n_v,j),
    // u_i = τ_j − Sᵀ p^A_i.
    let (mut u, mut d_inv, mut uu) = (
        vec![Matrix6xX::zeros(0); nb],
        vec![DMatrix::zeros(0, 0); nb],
        vec![DVector::zeros(0); nb],
    );
    for i in (1..nb).rev() {
        let s = subspace(model, i);
        u[i] = ia[i] * &s;
        let d = s.transpose() * &u[i] + DMatrix::from_diagonal(&part(model, model.armature(), i));
        d_inv[i] = d.try_inverse()?;
        uu[i] = part(model, tau, i) - s.transpose() * pa[i];
        let iai = ia[i] - &u[i] * &d_inv[i] * u[i].transpose();
        let pai = pa[i] + iai * c[i] + &u[i] * (&d_inv[i] * &uu[i]);
        ia[p[i]] += xu[i].transpose() * iai * xu[i];
        pa[p[i]] += xu[i].transpose() * pai;
    }
    let mut a = vec![-ia[0].cholesky()?.solve(&pa[0]); nb];
    let mut nu_dot = DVector::zeros(6 + n);
    for i in 1..nb {
        let ai = xu[i] * a[p[i]] + c[i];
        let qdd = &d_inv[i] * (&uu[i] - u[i].transpose() * ai);
        nu_dot
            .rows_mut(6 + model.idx_v(i), qdd.len())
            .copy_from(&qdd);
        a[i] = ai + subspace(model, i) * qdd;
    }
    // The base's spatial acceleration to world time derivatives.
    let (al, w, vl) = (
        a[0].fixed_rows::<3>(0),
        v[0].fixed_rows::<3>(3),
        v[0].fixed_rows::<3>(0),
    );
    nu_dot
        .fixed_rows_mut::<3>(0)
        .copy_from(&(ab * (al + w.cross(&vl)) + gravity));
    nu_dot
        .fixed_rows_mut::<3>(3)
        .copy_from(&(ab * a[0].fixed_rows::<3>(3)));
    Some(nu_dot)
}

/// The generalized inertia H (6+n)×(6+n) for ν = [v_b; ω_b; q̇] by the
/// composite-rigid-body algorithm, plainly (configuration only).
pub fn crba_reference(model: &Model, state: &State) -> DMatrix<f64> {
    let (nb, p, n) = (model.nbodies(), model.parents(), model.dof());
    let t = block2(&state.base_rotation().transpose());
    let mut xu = vec![Matrix6::identity(); nb];
    let mut ic: Vec<Matrix6<f64>> = (0..nb).map(|i| inertia(model.inertia(i))).collect();
    for i in 1..nb {
        xu[i] = parent_to_child(model, state, i);
    }
    for i in (1..nb).rev() {
        let icp = xu[i].transpose() * ic[i] * xu[i];
        ic[p[i]] += icp;
    }
    let mut h = DMatrix::zeros(6 + n, 6 + n);
    h.fixed_view_mut::<6, 6>(0, 0)
        .copy_from(&(t.transpose() * ic[0] * t));
    for i in 1..nb {
        // F = I^c_i S_i (6×n_v,i), carried up the path: the block of joint
        // j on it is S_jᵀ F.
        let (ci, ni) = (6 + model.idx_v(i), model.joint_model(i).nv());
        let s = subspace(model, i);
        let mut f = ic[i] * &s;
        let arm = DMatrix::from_diagonal(&part(model, model.armature(), i));
        h.view_mut((ci, ci), (ni, ni))
            .copy_from(&(s.transpose() * &f + arm));
        let mut j = i;
        while p[j] != 0 {
            f = xu[j].transpose() * f;
            j = p[j];
            let (cj, nj) = (6 + model.idx_v(j), model.joint_model(j).nv());
            let b = subspace(model, j).transpose() * &f;
            h.view_mut((cj, ci), (nj, ni)).copy_from(&b);
            h.view_mut((ci, cj), (ni, nj)).copy_from(&b.transpose());
        }
        // Up to the base, then from the base's body twist to [v_b; ω_b].
        let fb = t.transpose() * xu[j].transpose() * f;
        h.view_mut((0, ci), (6, ni)).copy_from(&fb);
        h.view_mut((ci, 0), (ni, 6)).copy_from(&fb.transpose());
    }
    h
}
