//! The one quaternion rule (docs/CONVENTIONS.md, "Configuration layout";
//! `spacearm_model::QUATERNION_TOLERANCE`): a joint quaternion within 1e-6
//! of unit norm is accepted everywhere and read normalised; one further
//! off is the one-line error naming the joint everywhere — in STATE.json,
//! in `State::validate` and in the kernels' own input check — never
//! normalised silently.

use spacearm_dynamics::{crba, rnea, DynamicsData, DynamicsError};
use spacearm_experiments::state_json;
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, QUATERNION_TOLERANCE};

fn floating() -> Model {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/multi_dof_urdf/floating_joint.urdf");
    Model::from_urdf_file(p).unwrap()
}

/// q of the floating joint: position, then the quaternion scaled to `norm`.
fn q_with_norm(norm: f64) -> Vec<f64> {
    let (c, s) = (0.3f64.cos(), 0.3f64.sin());
    let u = [c, s * 0.6, 0.0, s * 0.8];
    let mut q = vec![0.1, -0.2, 0.3];
    q.extend(u.iter().map(|x| x * norm));
    q
}

fn json_state(q: &[f64]) -> String {
    let q: Vec<String> = q.iter().map(|x| format!("{x:e}")).collect();
    format!("{{\"q\": [{}]}}", q.join(", "))
}

#[test]
fn the_same_bound_holds_in_state_json_the_state_and_the_kernels() {
    let m = floating();
    assert_eq!(m.nq(), 7);
    let g = nalgebra::Vector3::new(0.0, 0.0, -9.81);
    let mut dd = DynamicsData::new(&m);
    let acc = Acceleration::zero(&m);
    let mut unit = State::zero(&m);
    unit.q.copy_from_slice(&q_with_norm(1.0));
    let h_unit = crba(&m, &mut dd, &unit).unwrap().clone();
    let f_unit = rnea(&m, &mut dd, &unit, &acc, &g, &[]).unwrap().clone();
    for (norm, accepted) in [
        (1.0 + 0.5 * QUATERNION_TOLERANCE, true),
        (1.0 - 0.5 * QUATERNION_TOLERANCE, true),
        (1.0 + 10.0 * QUATERNION_TOLERANCE, false),
        (0.9, false),
        (1.5, false),
    ] {
        let q = q_with_norm(norm);
        // STATE.json.
        let parsed = state_json::parse(&json_state(&q), &m);
        assert_eq!(parsed.is_ok(), accepted, "|Q| = {norm}: {:?}", parsed.err());
        if let Err(e) = parsed {
            let text = e.to_string();
            assert!(text.contains("slider") && !text.contains('\n'), "{text}");
        }
        // The API: the state's check and the kernels' own.
        let mut s = State::zero(&m);
        s.q.copy_from_slice(&q);
        assert_eq!(s.validate(&m).is_ok(), accepted, "|Q| = {norm}");
        match crba(&m, &mut dd, &s) {
            Ok(h) => {
                assert!(accepted, "|Q| = {norm} accepted by CRBA");
                // Read normalised: the unit quaternion's H to rounding.
                assert!(
                    (h - &h_unit).norm() <= 1e-12 * h_unit.norm(),
                    "|Q| = {norm}"
                );
                let f = rnea(&m, &mut dd, &s, &acc, &g, &[]).unwrap();
                assert!((f - &f_unit).norm() <= 1e-12 * f_unit.norm().max(1.0));
            }
            Err(e) => {
                assert!(!accepted, "|Q| = {norm}: {e}");
                assert!(
                    matches!(&e, DynamicsError::NotUnitJointQuaternion { joint, .. } if joint == "slider"),
                    "{e}"
                );
            }
        }
        assert_eq!(
            m.non_unit_quaternion(&q).is_none(),
            accepted,
            "|Q| = {norm}"
        );
    }
}
