//! Contact between a point of one scene body (a frame's origin, or a point
//! fixed in a frame) and a surface of another (a face: a plane, or a point
//! with a contact radius), and the two contact models:
//!
//! - **impulsive** ([`ImpactModel`]): a collision with restitution e along
//!   the contact normal and optional Coulomb friction; the impulse follows
//!   from the two bodies' extended-inversed inertias G ([`crate::opspace`])
//!   and both bodies' velocities jump ([`predict_impact`], [`apply_impact`]);
//! - **compliant** ([`NormalForce`]): a linear spring-damper or a
//!   Hunt–Crossley normal force on the penetration, integrated with the
//!   bodies' dynamics ([`crate::system::SceneDynamics`]).
//!
//! Geometry (world frame): the contact normal n points from the surface
//! toward the point body; the gap is g = nᵀ(p − s) (plane) or |p − c| − r
//! (point with radius r); the penetration is δ = −g. The relative velocity
//! at the contact is v_rel = ṗ_A − ṗ_B, both taken at the contact point p
//! (ṗ_B the velocity of the point of B coinciding with p); the penetration
//! rate is δ̇ = −nᵀ v_rel.

use nalgebra::{Matrix3, Vector3, Vector6};
use spacearm_kinematics::{forward_velocity, KinematicsData};
use spacearm_model::FrameId;

use crate::error::{bad, CaptureError};
use crate::opspace::{apply_impulse, inversed_inertia, JointCondition};
use crate::scene::{BodyShape, Scene, SceneState, SceneWorkspace};

/// A point fixed on a scene body: `offset` in frame `frame` of body `body`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoint {
    /// Scene body index.
    pub body: usize,
    /// The frame (of that body's model) the point is fixed in.
    pub frame: FrameId,
    /// The point in that frame (m).
    pub offset: Vector3<f64>,
}

/// The surface a [`BodyPoint`] touches, fixed on another scene body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// A plane (a face): a point on it and its outward unit normal, both in
    /// frame `frame` of body `body`.
    Plane {
        /// Scene body index.
        body: usize,
        /// The frame the plane is given in.
        frame: FrameId,
        /// A point of the plane, in that frame (m).
        point: Vector3<f64>,
        /// Outward normal, in that frame (normalized when built).
        normal: Vector3<f64>,
    },
    /// A point with a contact radius (a small sphere) in frame `frame` of
    /// body `body`: contact when the distance falls below `radius`.
    Point {
        /// Scene body index.
        body: usize,
        /// The frame the point is given in.
        frame: FrameId,
        /// The point (m).
        center: Vector3<f64>,
        /// Contact radius (m, > 0).
        radius: f64,
    },
}

impl Surface {
    /// The body carrying the surface.
    pub fn body(&self) -> usize {
        match self {
            Surface::Plane { body, .. } | Surface::Point { body, .. } => *body,
        }
    }

    /// The frame (of [`Surface::body`]) the surface is given in.
    pub fn frame(&self) -> FrameId {
        match self {
            Surface::Plane { frame, .. } | Surface::Point { frame, .. } => *frame,
        }
    }

    /// Face `face` of the box body `body` of `scene` (0..6: +x, −x, +y, −y,
    /// +z, −z of the box frame).
    pub fn box_face(scene: &Scene, body: usize, face: usize) -> Result<Surface, CaptureError> {
        let b = scene.body(body)?;
        let BodyShape::Box { size } = b.shape else {
            return Err(CaptureError::Scene(format!(
                "body `{}` is not a box: give the face as a plane",
                b.name
            )));
        };
        if face >= 6 {
            return Err(CaptureError::Scene(format!(
                "box face {face} (must be 0..6: +x, -x, +y, -y, +z, -z)"
            )));
        }
        let axis = face / 2;
        let sign = if face % 2 == 0 { 1.0 } else { -1.0 };
        let mut normal = Vector3::zeros();
        normal[axis] = sign;
        Ok(Surface::Plane {
            body,
            frame: FrameId(0),
            point: normal * (0.5 * size[axis]),
            normal,
        })
    }
}

/// A contact pair: a point of one body against a surface of another.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPair {
    /// The point (body A).
    pub point: BodyPoint,
    /// The surface (body B).
    pub surface: Surface,
}

/// Where a [`ContactPair`] stands at a state (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactGeometry {
    /// The contact point p: the point body's point (world, m).
    pub point: Vector3<f64>,
    /// Unit normal n, from the surface toward the point body (world).
    pub normal: Vector3<f64>,
    /// Gap g (m): positive apart, negative in penetration (δ = −g).
    pub gap: f64,
    /// Relative velocity v_rel = ṗ_A − ṗ_B at p (world, m/s).
    pub relative_velocity: Vector3<f64>,
}

impl ContactGeometry {
    /// The normal relative velocity nᵀ v_rel (negative while approaching).
    pub fn normal_velocity(&self) -> f64 {
        self.normal.dot(&self.relative_velocity)
    }
}

impl ContactPair {
    /// Checks the pair against `scene`: bodies and frames exist, the two
    /// bodies differ, the numbers are finite, the normal is non-zero and the
    /// radius positive. Normalizes the plane normal.
    pub fn validated(mut self, scene: &Scene) -> Result<Self, CaptureError> {
        let a = scene.body(self.point.body)?;
        let b = scene.body(self.surface.body())?;
        if self.point.body == self.surface.body() {
            return Err(CaptureError::Scene(format!(
                "contact: the point and the surface are both on body `{}`",
                a.name
            )));
        }
        for (body, frame) in [(a, self.point.frame), (b, self.surface.frame())] {
            if frame.0 >= body.model.frames().len() {
                return Err(CaptureError::Scene(format!(
                    "contact: body `{}` has no frame #{}",
                    body.name, frame.0
                )));
            }
        }
        if !self.point.offset.iter().all(|x| x.is_finite()) {
            return Err(bad("contact point offset is not finite"));
        }
        match &mut self.surface {
            Surface::Plane { point, normal, .. } => {
                let len = normal.norm();
                if !(len.is_finite() && len > 0.0 && point.iter().all(|x| x.is_finite())) {
                    return Err(bad(format!(
                        "contact plane of `{}`: point {point:?} and normal {normal:?} must be finite, the normal non-zero",
                        b.name
                    )));
                }
                *normal /= len;
            }
            Surface::Point { center, radius, .. } => {
                if !(radius.is_finite() && *radius > 0.0 && center.iter().all(|x| x.is_finite())) {
                    return Err(bad(format!(
                        "contact point of `{}`: radius {radius} must be finite and positive",
                        b.name
                    )));
                }
            }
        }
        Ok(self)
    }

    /// The contact geometry at `state` (runs forward kinematics and
    /// velocities of both bodies on `kin`, indexed by scene body).
    pub fn geometry(
        &self,
        scene: &Scene,
        kin: &mut [KinematicsData],
        state: &SceneState,
    ) -> ContactGeometry {
        let (ia, ib) = (self.point.body, self.surface.body());
        let (ma, mb) = (&scene.bodies()[ia].model, &scene.bodies()[ib].model);
        forward_velocity(ma, &mut kin[ia], &state.bodies[ia]);
        forward_velocity(mb, &mut kin[ib], &state.bodies[ib]);
        geometry_from_kinematics(self, scene, &kin[ia], &kin[ib])
    }
}

/// The contact geometry from the bodies' kinematics (poses and velocities
/// already computed).
pub(crate) fn geometry_from_kinematics(
    pair: &ContactPair,
    scene: &Scene,
    ka: &KinematicsData,
    kb: &KinematicsData,
) -> ContactGeometry {
    let ma = &scene.bodies()[pair.point.body].model;
    let mb = &scene.bodies()[pair.surface.body()].model;
    let fa = ma.frame(pair.point.frame);
    let p = ka
        .frame_pose(ma, pair.point.frame)
        .transform_point(&pair.point.offset);
    let va = ka.point_twist(fa.body, &p).linear;
    let (normal, gap, body_b) = match &pair.surface {
        Surface::Plane {
            frame,
            point,
            normal,
            ..
        } => {
            let pose = kb.frame_pose(mb, *frame);
            let n = pose.rotation * normal;
            let s = pose.transform_point(point);
            (n, n.dot(&(p - s)), mb.frame(*frame).body)
        }
        Surface::Point {
            frame,
            center,
            radius,
            ..
        } => {
            let c = kb.frame_pose(mb, *frame).transform_point(center);
            let d = p - c;
            let dist = d.norm();
            let n = if dist > 0.0 { d / dist } else { Vector3::z() };
            (n, dist - radius, mb.frame(*frame).body)
        }
    };
    let vb = kb.point_twist(body_b, &p).linear;
    ContactGeometry {
        point: p,
        normal,
        gap,
        relative_velocity: va - vb,
    }
}

/// The relation between the restitution e of a linear spring-damper contact
/// and its damping ratio ζ: e = exp(−πζ/√(1−ζ²)) (the rebound speed over the
/// approach speed after half a damped period, contact ending at δ = 0).
pub fn restitution_from_damping_ratio(zeta: f64) -> Result<f64, CaptureError> {
    if !(zeta.is_finite() && (0.0..1.0).contains(&zeta)) {
        return Err(bad(format!("damping ratio ζ = {zeta} (must be in [0, 1))")));
    }
    Ok((-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp())
}

/// The inverse of [`restitution_from_damping_ratio`]:
/// ζ = −ln e / √(π² + ln² e), for e in (0, 1].
pub fn damping_ratio_from_restitution(e: f64) -> Result<f64, CaptureError> {
    if !(e.is_finite() && e > 0.0 && e <= 1.0) {
        return Err(bad(format!("restitution e = {e} (must be in (0, 1])")));
    }
    let l = e.ln();
    Ok(-l / (std::f64::consts::PI.powi(2) + l * l).sqrt())
}

/// A compliant normal force F_n(δ, δ̇) ≥ … on the penetration δ > 0 and its
/// rate δ̇ (N); zero while apart. The force pushes the bodies apart along n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalForce {
    /// Linear spring-damper (Kelvin–Voigt), F = k δ + c δ̇ while δ > 0. The
    /// damper may pull at the end of the contact (F < 0 when δ̇ < 0 and δ
    /// is small): that is what makes e = exp(−πζ/√(1−ζ²)) exact with
    /// ζ = c / (2√(k m)), m the virtual mass along the normal.
    SpringDamper {
        /// k (N/m).
        stiffness: f64,
        /// c (N s/m).
        damping: f64,
    },
    /// Hunt–Crossley, F = k δ^p (1 + d δ̇), clamped at zero (never pulls);
    /// for a Hertzian contact p = 3/2. Hunt and Crossley's estimate of the
    /// damping for an approach speed v⁻ and a restitution e is
    /// d = 3(1 − e)/(2 v⁻) ([`NormalForce::hunt_crossley`]).
    HuntCrossley {
        /// k (N/m^p).
        stiffness: f64,
        /// p (> 0).
        exponent: f64,
        /// d (s/m).
        damping: f64,
    },
}

impl NormalForce {
    /// The linear spring-damper of stiffness `k` whose restitution is `e`
    /// for a virtual mass `m` along the normal: c = 2ζ√(k m),
    /// ζ = [`damping_ratio_from_restitution`]`(e)`.
    pub fn spring_damper_for_restitution(k: f64, e: f64, m: f64) -> Result<Self, CaptureError> {
        if !(k.is_finite() && k > 0.0 && m.is_finite() && m > 0.0) {
            return Err(bad(format!(
                "spring-damper: stiffness {k} and mass {m} must be finite and positive"
            )));
        }
        let zeta = damping_ratio_from_restitution(e)?;
        Ok(NormalForce::SpringDamper {
            stiffness: k,
            damping: 2.0 * zeta * (k * m).sqrt(),
        })
    }

    /// Hunt–Crossley with exponent `p`, stiffness `k` and the damping
    /// d = 3(1 − e)/(2 v⁻) for the restitution `e` at the approach speed
    /// `v_approach` (m/s).
    pub fn hunt_crossley(k: f64, p: f64, e: f64, v_approach: f64) -> Result<Self, CaptureError> {
        if !(v_approach.is_finite() && v_approach > 0.0) {
            return Err(bad(format!(
                "Hunt–Crossley: approach speed {v_approach} (must be positive)"
            )));
        }
        if !(e.is_finite() && (0.0..=1.0).contains(&e)) {
            return Err(bad(format!("restitution e = {e} (must be in [0, 1])")));
        }
        let f = NormalForce::HuntCrossley {
            stiffness: k,
            exponent: p,
            damping: 1.5 * (1.0 - e) / v_approach,
        };
        f.validate()?;
        Ok(f)
    }

    /// Checks the parameters (finite; stiffness > 0; damping ≥ 0; exponent > 0).
    pub fn validate(&self) -> Result<(), CaptureError> {
        let (k, c, p) = match *self {
            NormalForce::SpringDamper { stiffness, damping } => (stiffness, damping, 1.0),
            NormalForce::HuntCrossley {
                stiffness,
                exponent,
                damping,
            } => (stiffness, damping, exponent),
        };
        if !(k.is_finite() && k > 0.0) {
            return Err(bad(format!(
                "contact stiffness {k} (must be finite and positive)"
            )));
        }
        if !(c.is_finite() && c >= 0.0) {
            return Err(bad(format!(
                "contact damping {c} (must be finite and >= 0)"
            )));
        }
        if !(p.is_finite() && p > 0.0) {
            return Err(bad(format!(
                "contact exponent {p} (must be finite and positive)"
            )));
        }
        Ok(())
    }

    /// F_n (N) for the penetration `delta` (m) and its rate `delta_dot`
    /// (m/s); zero when δ ≤ 0.
    pub fn force(&self, delta: f64, delta_dot: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        match *self {
            NormalForce::SpringDamper { stiffness, damping } => {
                stiffness * delta + damping * delta_dot
            }
            NormalForce::HuntCrossley {
                stiffness,
                exponent,
                damping,
            } => (stiffness * delta.powf(exponent) * (1.0 + damping * delta_dot)).max(0.0),
        }
    }

    /// The restitution this model gives for the virtual mass `m` (kg) and
    /// the approach speed `v_approach` (m/s): exp(−πζ/√(1−ζ²)) with
    /// ζ = c/(2√(k m)) for the spring-damper (0 when over-damped);
    /// 1 − 2 d v⁻/3 (Hunt and Crossley's estimate, at least 0) for
    /// Hunt–Crossley.
    pub fn equivalent_restitution(&self, m: f64, v_approach: f64) -> f64 {
        match *self {
            NormalForce::SpringDamper { stiffness, damping } => {
                let zeta = damping / (2.0 * (stiffness * m).sqrt());
                restitution_from_damping_ratio(zeta).unwrap_or(0.0)
            }
            NormalForce::HuntCrossley { damping, .. } => {
                (1.0 - 2.0 * damping * v_approach.abs() / 3.0).max(0.0)
            }
        }
    }
}

/// The impulsive contact model: restitution e ∈ [0, 1] along the normal
/// (Newton's law: nᵀ v_rel⁺ = −e nᵀ v_rel⁻) and an optional Coulomb friction
/// coefficient μ (the tangential impulse stops the tangential slip if
/// |Λ_t| ≤ μ Λ_n would allow it, else it is μ Λ_n against the slip).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactModel {
    /// e.
    pub restitution: f64,
    /// μ (`None`: frictionless).
    pub friction: Option<f64>,
}

impl ImpactModel {
    /// A frictionless impact of restitution `e`.
    pub fn frictionless(e: f64) -> Self {
        Self {
            restitution: e,
            friction: None,
        }
    }

    /// Checks e ∈ [0, 1] and μ ≥ 0.
    pub fn validate(&self) -> Result<(), CaptureError> {
        if !(self.restitution.is_finite() && (0.0..=1.0).contains(&self.restitution)) {
            return Err(bad(format!(
                "restitution e = {} (must be in [0, 1])",
                self.restitution
            )));
        }
        if let Some(mu) = self.friction {
            if !(mu.is_finite() && mu >= 0.0) {
                return Err(bad(format!("friction coefficient μ = {mu} (must be >= 0)")));
            }
        }
        Ok(())
    }
}

/// A predicted impact: the impulse on the point body A (the opposite on B),
/// from the two extended-inversed inertias at the contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impact {
    /// The contact geometry just before.
    pub geometry: ContactGeometry,
    /// Λ: the impulse on body A at p (world, N s); −Λ acts on body B.
    pub impulse: Vector3<f64>,
    /// K = G_A,vv + G_B,vv (3×3, world): the relative velocity jump per
    /// unit impulse.
    pub k: Matrix3<f64>,
    /// The virtual mass along the normal, 1/(nᵀ K n) (kg).
    pub effective_mass: f64,
    /// Whether the friction cone was active (the contact slid).
    pub sliding: bool,
}

impl Impact {
    /// The kinetic energy a frictionless impact of restitution e removes:
    /// ½ (1 − e²) m_eff (nᵀ v_rel⁻)² (J).
    pub fn frictionless_energy_loss(&self, e: f64) -> f64 {
        0.5 * (1.0 - e * e) * self.effective_mass * self.geometry.normal_velocity().powi(2)
    }
}

/// Predicts the impact of `pair` at `state` with `model`: the two
/// extended-inversed inertias G_A and G_B at the contact point (joints
/// free), K = G_A,vv + G_B,vv, and the impulse Λ on body A:
/// frictionless, Λ = −(1 + e) (nᵀ v_rel⁻) / (nᵀ K n) n; with friction the
/// sticking impulse K⁻¹(−(1 + e) v_n n − v_t) if inside the cone, otherwise
/// Λ = λ (n − μ t̂) with t̂ the slip direction and λ from the normal
/// restitution. The state is not changed.
pub fn predict_impact(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &SceneState,
    pair: &ContactPair,
    model: &ImpactModel,
) -> Result<Impact, CaptureError> {
    model.validate()?;
    let geometry = pair.geometry(scene, &mut ws.kinematics, state);
    let p = geometry.point;
    let n = geometry.normal;
    let g_of =
        |ws: &mut SceneWorkspace, i: usize, frame: FrameId| -> Result<Matrix3<f64>, CaptureError> {
            let m = &scene.bodies()[i].model;
            let body = m.frame(frame).body;
            Ok(inversed_inertia(
                m,
                &mut ws.kinematics[i],
                &mut ws.dynamics[i],
                &state.bodies[i],
                body,
                &p,
                JointCondition::Free,
            )?
            .linear())
        };
    let frame_b = match pair.surface {
        Surface::Plane { frame, .. } | Surface::Point { frame, .. } => frame,
    };
    let k = g_of(ws, pair.point.body, pair.point.frame)? + g_of(ws, pair.surface.body(), frame_b)?;
    let nkn = n.dot(&(k * n));
    if !(nkn.is_finite() && nkn > 0.0) {
        return Err(CaptureError::Singular("nᵀ (G_A + G_B) n at the contact"));
    }
    let v = geometry.relative_velocity;
    let vn = n.dot(&v);
    let e = model.restitution;
    let frictionless = -(1.0 + e) * vn / nkn * n;
    let (impulse, sliding) = match model.friction {
        None => (frictionless, false),
        Some(mu) => {
            let vt = v - vn * n;
            let target = -(1.0 + e) * vn * n - vt;
            let stick = k
                .lu()
                .solve(&target)
                .ok_or(CaptureError::Singular("G_A + G_B at the contact"))?;
            let sn = stick.dot(&n);
            let st = (stick - sn * n).norm();
            if st <= mu * sn || vt.norm() == 0.0 {
                (stick, false)
            } else {
                let t = vt / vt.norm();
                let d = n - mu * t;
                let lambda = -(1.0 + e) * vn / n.dot(&(k * d));
                (lambda * d, true)
            }
        }
    };
    Ok(Impact {
        geometry,
        impulse,
        k,
        effective_mass: 1.0 / nkn,
        sliding,
    })
}

/// The effective mass m_eff = 1/(nᵀ K n) (kg) of `pair` at `state`: the
/// mass a normal contact impulse or force acts on ([`predict_impact`]'s
/// [`Impact::effective_mass`]; it does not depend on the restitution).
pub fn effective_mass(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &SceneState,
    pair: &ContactPair,
) -> Result<f64, CaptureError> {
    Ok(predict_impact(scene, ws, state, pair, &ImpactModel::frictionless(0.0))?.effective_mass)
}

/// Applies an impulse Λ on body A at the contact point (−Λ on body B):
/// both bodies' ν jump by H⁻¹ Jᵀ [±Λ; 0] (joints free, configuration
/// unchanged). The scene's momentum is unchanged.
pub fn apply_impact(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &mut SceneState,
    pair: &ContactPair,
    impact: &Impact,
) -> Result<(), CaptureError> {
    let p = impact.geometry.point;
    let frame_b = match pair.surface {
        Surface::Plane { frame, .. } | Surface::Point { frame, .. } => frame,
    };
    for (i, frame, sign) in [
        (pair.point.body, pair.point.frame, 1.0),
        (pair.surface.body(), frame_b, -1.0),
    ] {
        let m = &scene.bodies()[i].model;
        let w = Vector6::new(
            sign * impact.impulse.x,
            sign * impact.impulse.y,
            sign * impact.impulse.z,
            0.0,
            0.0,
            0.0,
        );
        apply_impulse(
            m,
            &mut ws.kinematics[i],
            &mut ws.dynamics[i],
            &mut state.bodies[i],
            m.frame(frame).body,
            &p,
            &w,
        )?;
    }
    Ok(())
}
