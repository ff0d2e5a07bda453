//! Scenes of several free-floating multibodies (a chaser robot, a target),
//! each with its own [`Model`] — loaded from its URDF or built as a rigid
//! box — their joint state ([`SceneState`]) and the scene's total momentum
//! and kinetic energy.
//!
//! Every body's state is world-frame (docs/CONVENTIONS.md); the scene's
//! momentum [P; L_O] has its angular part about the **world origin** O, the
//! one point about which the momenta of separate bodies add.

use nalgebra::{Matrix3, Vector3, Vector6};
use spacearm_dynamics::simulate::momentum_and_energy;
use spacearm_dynamics::{AboutWorldOrigin, DynamicsData, Momentum};
use spacearm_kinematics::{KinematicsData, State};
use spacearm_model::{Geometry, LinkSpec, Model, ModelBuilder, Pose, Visual};

use crate::error::CaptureError;

/// The shape a scene body was made from.
#[derive(Debug, Clone, PartialEq)]
pub enum BodyShape {
    /// A robot loaded from a URDF (or built in code).
    Robot,
    /// A uniform rigid box centred on its frame, edge lengths along the
    /// frame's x, y, z (m).
    Box {
        /// Edge lengths (m).
        size: [f64; 3],
    },
}

/// One free-floating multibody of a [`Scene`].
#[derive(Debug, Clone)]
pub struct SceneBody {
    /// Its name in the scene (unique).
    pub name: String,
    /// The constant model.
    pub model: Model,
    /// What it was made from.
    pub shape: BodyShape,
}

/// Several free-floating multibodies sharing one world frame, indexed in the
/// order they were added (the chaser is usually body 0, the target body 1).
#[derive(Debug, Clone, Default)]
pub struct Scene {
    bodies: Vec<SceneBody>,
}

/// The state of every body of a [`Scene`] (world frame, in the scene's body
/// order) and the contact impulses integrated so far (one world vector per
/// compliant contact of the simulated system, N s, the impulse on the
/// contact's point body).
#[derive(Debug, Clone, PartialEq)]
pub struct SceneState {
    /// One [`State`] per body.
    pub bodies: Vec<State>,
    /// ∫ f dt of each compliant contact (world, N s).
    pub contact_impulse: Vec<Vector3<f64>>,
}

impl SceneState {
    /// Every body at rest at the world origin, q = 0 (no contact impulses).
    pub fn zero(scene: &Scene) -> Self {
        Self {
            bodies: scene.bodies.iter().map(|b| State::zero(&b.model)).collect(),
            contact_impulse: Vec::new(),
        }
    }
}

/// A uniform rigid box of mass `mass` (kg) and edge lengths `size` (m), as a
/// one-link model named `name` (its frame at the box centre, the principal
/// axes along the edges), with a box visual for the viewer.
pub fn rigid_box(name: &str, mass: f64, size: [f64; 3]) -> Result<Model, CaptureError> {
    if !(mass.is_finite() && mass > 0.0) {
        return Err(CaptureError::Scene(format!(
            "box `{name}`: mass {mass} (must be finite and positive)"
        )));
    }
    if !size.iter().all(|s| s.is_finite() && *s > 0.0) {
        return Err(CaptureError::Scene(format!(
            "box `{name}`: size {size:?} (edges must be finite and positive)"
        )));
    }
    let [a, b, c] = size;
    let k = mass / 12.0;
    let inertia = Matrix3::from_diagonal(&Vector3::new(
        k * (b * b + c * c),
        k * (a * a + c * c),
        k * (a * a + b * b),
    ));
    let mut builder = ModelBuilder::new(name);
    builder.add_link(LinkSpec::new(name, mass, Vector3::zeros(), inertia));
    builder.add_visual(Visual {
        link: name.to_string(),
        origin: Pose::IDENTITY,
        geometry: Geometry::Box { size },
    });
    Ok(builder.build()?)
}

impl Scene {
    /// An empty scene.
    pub fn new() -> Self {
        Self::default()
    }

    fn check_name(&self, name: &str) -> Result<(), CaptureError> {
        if name.trim().is_empty() {
            return Err(CaptureError::Scene("a body needs a non-empty name".into()));
        }
        if self.bodies.iter().any(|b| b.name == name) {
            return Err(CaptureError::Scene(format!("duplicate body name `{name}`")));
        }
        Ok(())
    }

    /// Adds a robot (any model) named `name`; returns its index.
    pub fn add_robot(&mut self, name: &str, model: Model) -> Result<usize, CaptureError> {
        self.check_name(name)?;
        self.bodies.push(SceneBody {
            name: name.to_string(),
            model,
            shape: BodyShape::Robot,
        });
        Ok(self.bodies.len() - 1)
    }

    /// Adds a uniform rigid box ([`rigid_box`]); returns its index.
    pub fn add_box(
        &mut self,
        name: &str,
        mass: f64,
        size: [f64; 3],
    ) -> Result<usize, CaptureError> {
        self.check_name(name)?;
        let model = rigid_box(name, mass, size)?;
        self.bodies.push(SceneBody {
            name: name.to_string(),
            model,
            shape: BodyShape::Box { size },
        });
        Ok(self.bodies.len() - 1)
    }

    /// The bodies, in index order.
    pub fn bodies(&self) -> &[SceneBody] {
        &self.bodies
    }

    /// Body `i`.
    pub fn body(&self, i: usize) -> Result<&SceneBody, CaptureError> {
        self.bodies.get(i).ok_or_else(|| {
            CaptureError::Scene(format!(
                "no body #{i} (the scene has {})",
                self.bodies.len()
            ))
        })
    }

    /// The index of the body named `name`.
    pub fn index(&self, name: &str) -> Result<usize, CaptureError> {
        self.bodies
            .iter()
            .position(|b| b.name == name)
            .ok_or_else(|| CaptureError::Scene(format!("unknown body `{name}`")))
    }

    /// Checks a scene state: one state per body, each of the right sizes and
    /// finite.
    pub fn validate_state(&self, state: &SceneState) -> Result<(), CaptureError> {
        if state.bodies.len() != self.bodies.len() {
            return Err(CaptureError::Scene(format!(
                "the state has {} bodies, the scene {}",
                state.bodies.len(),
                self.bodies.len()
            )));
        }
        for (b, s) in self.bodies.iter().zip(&state.bodies) {
            s.validate(&b.model)
                .map_err(|e| CaptureError::Scene(format!("body `{}`: {e}", b.name)))?;
        }
        Ok(())
    }

    /// A workspace for the scene's computations.
    pub fn workspace(&self) -> SceneWorkspace {
        SceneWorkspace {
            dynamics: self
                .bodies
                .iter()
                .map(|b| DynamicsData::new(&b.model))
                .collect(),
            kinematics: self.kinematics_data(),
        }
    }

    /// One kinematics workspace per body, in body order.
    pub fn kinematics_data(&self) -> Vec<KinematicsData> {
        self.bodies
            .iter()
            .map(|b| KinematicsData::new(&b.model))
            .collect()
    }

    /// The scene's total momentum [P; L_O] (world, L about the world origin:
    /// the sum of every body's) and kinetic energy T (J, the sum of
    /// ½ νᵀ H ν). Without external forces both are constant, whatever the
    /// contacts and grasps between the bodies (T only through elastic ones).
    pub fn momentum_and_energy(
        &self,
        ws: &mut SceneWorkspace,
        state: &SceneState,
    ) -> Result<(Momentum<AboutWorldOrigin>, f64), CaptureError> {
        self.validate_state(state)?;
        let mut m = Vector6::zeros();
        let mut t = 0.0;
        for (i, b) in self.bodies.iter().enumerate() {
            let (mi, ti) = momentum_and_energy(&b.model, &mut ws.dynamics[i], &state.bodies[i])?;
            m += mi;
            t += ti;
        }
        Ok((Momentum::from_vector(&m), t))
    }

    /// The scene's total momentum [P; L_O] (see [`Scene::momentum_and_energy`]).
    pub fn momentum(&self, state: &SceneState) -> Result<Momentum<AboutWorldOrigin>, CaptureError> {
        let mut ws = self.workspace();
        Ok(self.momentum_and_energy(&mut ws, state)?.0)
    }

    /// The centre of mass of the whole scene (world, m).
    pub fn center_of_mass(&self, ws: &mut SceneWorkspace, state: &SceneState) -> Vector3<f64> {
        let mut s = Vector3::zeros();
        let mut mass = 0.0;
        for (i, b) in self.bodies.iter().enumerate() {
            spacearm_kinematics::forward_kinematics(
                &b.model,
                &mut ws.kinematics[i],
                &state.bodies[i],
            );
            s += ws.kinematics[i].center_of_mass(&b.model) * b.model.total_mass();
            mass += b.model.total_mass();
        }
        s / mass
    }
}

/// Per-body workspaces of a [`Scene`] (the Model/Data split): one
/// [`DynamicsData`] and one [`KinematicsData`] per body.
#[derive(Debug, Clone)]
pub struct SceneWorkspace {
    /// Dynamics workspaces, in body order.
    pub dynamics: Vec<DynamicsData>,
    /// Kinematics workspaces, in body order.
    pub kinematics: Vec<KinematicsData>,
}
