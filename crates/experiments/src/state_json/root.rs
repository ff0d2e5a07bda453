//! The base fields of STATE.json on a planar or fixed root
//! (docs/CONVENTIONS.md, "Root joint"): a planar root takes
//! `base_position` [x, y], `base_yaw`, `base_velocity` [ẋ, ẏ],
//! `base_yaw_rate`, `base_acceleration` [ẍ, ÿ] and `base_yaw_acceleration`
//! (world frame; the base at height 0 with zero roll and pitch); a fixed
//! root takes none (the base at the world origin, identity attitude).
//! A field the root lacks is the one-line error naming it.

use nalgebra::{UnitQuaternion, Vector3};
use serde_json::{Map, Value};
use spacearm_model::{Model, Root};

use super::{field, number, vector, StateJsonError};

/// The planar root's own keys (not keys of a free root's STATE.json).
pub const PLANAR_KEYS: [&str; 3] = ["base_yaw", "base_yaw_rate", "base_yaw_acceleration"];

/// The base keys of a free root that are not the planar root's.
const FREE_ONLY: [&str; 4] = [
    "base_rotation",
    "base_quaternion",
    "base_angular_velocity",
    "base_angular_acceleration",
];

/// Every base key of either root (a fixed root has none of them).
const BASE_KEYS: [&str; 6] = [
    "base_position",
    "base_velocity",
    "base_acceleration",
    "base_yaw",
    "base_yaw_rate",
    "base_yaw_acceleration",
];

/// The STATE.json keys a model with the root `root` takes, in
/// documentation order ([`super::KEYS`] on a free root; a planar root's
/// base keys in place of the free base's; no base key on a fixed root).
pub fn keys(root: Root) -> Vec<&'static str> {
    let free = super::KEYS.iter().copied();
    match root {
        Root::Free => free.collect(),
        Root::Planar => free
            .filter(|k| !FREE_ONLY.contains(k))
            .chain(PLANAR_KEYS)
            .collect(),
        Root::Fixed => free
            .filter(|k| !FREE_ONLY.contains(k) && !BASE_KEYS.contains(k))
            .collect(),
    }
}

/// The base part of a state: pose, twist and twist rate, world frame.
pub(super) struct Base {
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
    pub velocity: Vector3<f64>,
    pub angular_velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub angular_acceleration: Vector3<f64>,
}

/// The planar or fixed root's base from the object's keys; `None` on a
/// free root (the free keys are read by the caller).
pub(super) fn base(
    model: &Model,
    map: &Map<String, Value>,
) -> Result<Option<Base>, StateJsonError> {
    let root = model.root();
    let lacks = |key: &str, takes: &str| {
        field(
            key,
            format!(
                "is not a field of the {root} root's state (it takes {takes}; docs/CONVENTIONS.md, \"Root joint\")"
            ),
        )
    };
    match root {
        Root::Free => {
            if let Some(k) = PLANAR_KEYS.iter().find(|k| map.contains_key(**k)) {
                return Err(lacks(k, "the free base's base_position [x, y, z], base_rotation or base_quaternion, base_velocity, base_angular_velocity, ...; load with --root planar for the planar fields"));
            }
            Ok(None)
        }
        Root::Fixed => {
            if let Some(k) = BASE_KEYS
                .iter()
                .chain(&FREE_ONLY)
                .find(|k| map.contains_key(**k))
            {
                return Err(lacks(
                    k,
                    "no base field: the base is fixed at the world origin",
                ));
            }
            Ok(Some(Base {
                position: Vector3::zeros(),
                orientation: UnitQuaternion::identity(),
                velocity: Vector3::zeros(),
                angular_velocity: Vector3::zeros(),
                acceleration: Vector3::zeros(),
                angular_acceleration: Vector3::zeros(),
            }))
        }
        Root::Planar => {
            const TAKES: &str = "base_position [x, y], base_yaw, base_velocity [ẋ, ẏ], base_yaw_rate, base_acceleration [ẍ, ÿ], base_yaw_acceleration";
            if let Some(k) = FREE_ONLY.iter().find(|k| map.contains_key(**k)) {
                return Err(lacks(k, TAKES));
            }
            let xy = |k: &str| -> Result<Vector3<f64>, StateJsonError> {
                match map.get(k) {
                    None => Ok(Vector3::zeros()),
                    Some(v) => {
                        let a = vector(k, v, 2, None).map_err(|e| match e {
                            StateJsonError::Field { field: f, defect } if f == k => {
                                field(k, format!("{defect} [x, y] (the planar root's plane)"))
                            }
                            other => other,
                        })?;
                        Ok(Vector3::new(a[0], a[1], 0.0))
                    }
                }
            };
            let scalar = |k: &str| map.get(k).map_or(Ok(0.0), |v| number(k, v));
            let about_z = |x: f64| Vector3::new(0.0, 0.0, x);
            Ok(Some(Base {
                position: xy("base_position")?,
                orientation: UnitQuaternion::from_axis_angle(
                    &Vector3::z_axis(),
                    scalar("base_yaw")?,
                ),
                velocity: xy("base_velocity")?,
                angular_velocity: about_z(scalar("base_yaw_rate")?),
                acceleration: xy("base_acceleration")?,
                angular_acceleration: about_z(scalar("base_yaw_acceleration")?),
            }))
        }
    }
}

/// `state` as a STATE.json object for `model`'s root, which [`super::parse`]
/// reads back to the same numbers (shortest round-trip floats): on a free
/// root `base_position`, `base_quaternion`, `q`, `base_velocity`,
/// `base_angular_velocity`, `qd`; on a planar root `base_position` [x, y],
/// `base_yaw` (of A_b), `q`, `base_velocity` [ẋ, ẏ], `base_yaw_rate` (ω_b,z),
/// `qd`; on a fixed root `q` and `qd`. q has n_q entries (joint
/// quaternions as they are), `qd` n_v.
pub fn to_value(model: &Model, state: &spacearm_kinematics::State) -> Value {
    let list = |v: &[f64]| Value::from(v.to_vec());
    let mut map = Map::new();
    let (r, v, w) = (
        &state.base_position,
        &state.base_velocity,
        &state.base_angular_velocity,
    );
    match model.root() {
        Root::Free => {
            let q = state.base_orientation.quaternion();
            map.insert("base_position".into(), list(r.as_slice()));
            map.insert("base_quaternion".into(), list(&[q.w, q.i, q.j, q.k]));
        }
        Root::Planar => {
            let a = state.base_rotation();
            map.insert("base_position".into(), list(&[r.x, r.y]));
            map.insert("base_yaw".into(), Value::from(a[(1, 0)].atan2(a[(0, 0)])));
        }
        Root::Fixed => {}
    }
    map.insert("q".into(), list(state.q.as_slice()));
    match model.root() {
        Root::Free => {
            map.insert("base_velocity".into(), list(v.as_slice()));
            map.insert("base_angular_velocity".into(), list(w.as_slice()));
        }
        Root::Planar => {
            map.insert("base_velocity".into(), list(&[v.x, v.y]));
            map.insert("base_yaw_rate".into(), Value::from(w.z));
        }
        Root::Fixed => {}
    }
    map.insert("qd".into(), list(state.qd.as_slice()));
    Value::Object(map)
}

#[cfg(test)]
mod tests {
    use spacearm_model::{LoadOptions, Model, Root};

    fn model(root: Root) -> Model {
        let path = spacearm_test_support::robots::workspace_root().join("robots/planar_2link.urdf");
        Model::from_urdf_file_with(path, &LoadOptions::default().root(root)).unwrap()
    }

    #[test]
    fn planar_fields_set_the_plane_and_others_are_refused() {
        let m = model(Root::Planar);
        let s = super::super::parse(
            r#"{"base_position": [1, 2], "base_yaw": 0.5, "base_velocity": [0.1, 0.2], "base_yaw_rate": 0.3}"#,
            &m,
        )
        .unwrap();
        assert_eq!(s.state.base_position, nalgebra::Vector3::new(1.0, 2.0, 0.0));
        assert!((s.state.base_orientation.angle() - 0.5).abs() < 1e-15);
        assert_eq!(
            s.state.base_angular_velocity,
            nalgebra::Vector3::new(0.0, 0.0, 0.3)
        );
        for bad in [
            r#"{"base_quaternion": [1, 0, 0, 0]}"#,
            r#"{"base_angular_velocity": [0, 0, 1]}"#,
            r#"{"base_position": [1, 2, 3]}"#,
        ] {
            let e = super::super::parse(bad, &m).unwrap_err().to_string();
            assert!(e.contains("base_") && !e.contains('\n'), "{bad}: {e}");
        }
        let fixed = model(Root::Fixed);
        let e = super::super::parse(r#"{"base_yaw": 1}"#, &fixed)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`base_yaw`") && e.contains("fixed"), "{e}");
        let free = model(Root::Free);
        let e = super::super::parse(r#"{"base_yaw_rate": 1}"#, &free)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`base_yaw_rate`") && e.contains("free"), "{e}");
    }

    #[test]
    fn an_unknown_key_is_answered_with_the_keys_of_the_models_root() {
        let unknown = |root: Root, key: &str| {
            super::super::parse(&format!(r#"{{"{key}": 1}}"#), &model(root))
                .unwrap_err()
                .to_string()
        };
        let e = unknown(Root::Planar, "completely_unrelated_name");
        assert!(
            e.contains("planar root")
                && e.contains("base_yaw_rate")
                && !e.contains("base_quaternion"),
            "{e}"
        );
        let e = unknown(Root::Fixed, "completely_unrelated_name");
        assert!(
            e.contains("fixed root") && e.contains("qdd") && !e.contains("base_"),
            "{e}"
        );
        let e = unknown(Root::Free, "completely_unrelated_name");
        assert!(
            e.contains("base_quaternion") && !e.contains("base_yaw"),
            "{e}"
        );
        // A near miss is matched among the root's own keys.
        let e = unknown(Root::Planar, "base_yaw_rat");
        assert!(e.contains("did you mean `base_yaw_rate`"), "{e}");
    }
}
