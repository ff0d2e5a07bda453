//! `.flex.toml` files: the robots' files load with their documented numbers;
//! every defect is a clear error naming the field.

mod common;

use spacearm_flexible_base::{BaseParameters, DirectionMask, FlexError};

fn err(text: &str) -> String {
    match BaseParameters::from_toml_str(text) {
        Ok(p) => panic!("accepted a bad file:\n{text}\n-> {p:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn robot_files_load() {
    let trep = common::trep_params();
    assert_eq!(trep.mask().names(), vec!["y"]);
    assert_eq!(trep.stiffness()[(1, 1)], 5487.0);
    assert!(trep.rest().is_none());
    let ets7 = BaseParameters::from_toml_file(common::robots_dir().join("ets7.flex.toml"))
        .expect("ets7.flex.toml");
    assert!(ets7.mask().is_full());
    assert!(ets7.stiffness().iter().all(|x| x.is_finite()));
}

#[test]
fn diagonal_full_mask_and_rest_forms() {
    let p = BaseParameters::from_toml_str(
        r#"
        stiffness = [1, 2, 3, 4, 5, 6]
        damping = [[1, 0.5, 0, 0, 0, 0],
                   [0.5, 1, 0, 0, 0, 0],
                   [0, 0, 1, 0, 0, 0],
                   [0, 0, 0, 1, 0, 0],
                   [0, 0, 0, 0, 1, 0],
                   [0, 0, 0, 0, 0, 1]]
        mask = [true, true, false, false, false, true]
        [rest]
        position = [1.0, 2.0, 3.0]
        rpy = [0.0, 0.0, 1.5707963267948966]
        "#,
    )
    .expect("valid");
    assert_eq!(p.stiffness()[(2, 2)], 3.0);
    assert_eq!(p.stiffness()[(0, 1)], 0.0);
    assert_eq!(p.damping()[(1, 0)], 0.5);
    assert_eq!(
        p.mask(),
        DirectionMask::new([true, true, false, false, false, true])
    );
    let rest = p.rest().expect("rest");
    assert_eq!(rest.translation.y, 2.0);
    assert!((rest.rotation[(1, 0)] - 1.0).abs() < 1e-15);
    let names = BaseParameters::from_toml_str(
        "stiffness = [0,0,0,0,0,0]\ndamping = [0,0,0,0,0,0]\nmask = [\"yaw\", \"x\"]\n",
    )
    .expect("valid");
    assert_eq!(names.mask().names(), vec!["x", "yaw"]);
}

#[test]
fn defects_name_the_field() {
    let ok6 = "[0, 0, 0, 0, 0, 0]";
    let cases: Vec<(String, &[&str])> = vec![
        // Unknown keys, at the top and in [rest].
        (format!("stiffness = {ok6}\ndamping = {ok6}\nstifness = 3\n"), &["stifness"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\n[rest]\nyaw = 1\n"), &["yaw"]),
        // Missing field.
        (format!("stiffness = {ok6}\n"), &["damping"]),
        // Shapes.
        (format!("stiffness = [1, 2, 3, 4, 5]\ndamping = {ok6}\n"), &["stiffness", "5"]),
        (format!("stiffness = {ok6}\ndamping = [[1,0,0,0,0,0]]\n"), &["damping", "rows"]),
        (
            format!("stiffness = [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]\ndamping = {ok6}\n"),
            &["stiffness", "row 2"],
        ),
        (format!("stiffness = [1, 2, \"x\", 4, 5, 6]\ndamping = {ok6}\n"), &["stiffness[2]", "string"]),
        (format!("stiffness = 5\ndamping = {ok6}\n"), &["stiffness"]),
        // Not symmetric / not positive semi-definite / not finite.
        (
            format!("stiffness = [[1,0.5,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]\ndamping = {ok6}\n"),
            &["stiffness", "not symmetric", "(0, 1)"],
        ),
        (format!("stiffness = {ok6}\ndamping = [1, 1, -1, 1, 1, 1]\n"), &["damping", "positive semi-definite"]),
        (
            format!("stiffness = [[1,2,0,0,0,0],[2,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]\ndamping = {ok6}\n"),
            &["stiffness", "positive semi-definite", "-1"],
        ),
        (format!("stiffness = [1, 1, nan, 1, 1, 1]\ndamping = {ok6}\n"), &["stiffness[2][2]", "not finite"]),
        // Masks.
        (format!("stiffness = {ok6}\ndamping = {ok6}\nmask = [true, false]\n"), &["mask", "6 booleans", "2"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\nmask = [\"y\", \"twist\"]\n"), &["mask", "twist"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\nmask = [\"y\", \"y\"]\n"), &["mask", "twice"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\nmask = [\"y\", 3]\n"), &["mask[1]"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\nmask = \"y\"\n"), &["mask"]),
        // Rest pose.
        (format!("stiffness = {ok6}\ndamping = {ok6}\n[rest]\nposition = [1, 2]\n"), &["position"]),
        (format!("stiffness = {ok6}\ndamping = {ok6}\n[rest]\nrpy = [0, inf, 0]\n"), &["rest.rpy[1]", "not finite"]),
        // Not TOML.
        ("stiffness = [1, 2\n".to_string(), &["<string>"]),
    ];
    for (text, needles) in &cases {
        let msg = err(text);
        for n in *needles {
            assert!(
                msg.contains(n),
                "error for\n{text}\nis `{msg}`, which lacks `{n}`"
            );
        }
    }
}

#[test]
fn missing_file_and_constructor_errors() {
    let e = BaseParameters::from_toml_file("/nonexistent/x.flex.toml").expect_err("no file");
    assert!(matches!(e, FlexError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/x.flex.toml"));
    // A validation defect in a file names the file and the field.
    let dir = std::env::temp_dir().join(format!("flex-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let f = dir.join("bad.flex.toml");
    std::fs::write(
        &f,
        "stiffness = [1, 1, 1, 1, 1, 1]\ndamping = [1, 1, 1, 1, 1]\n",
    )
    .expect("write");
    let msg = BaseParameters::from_toml_file(&f)
        .expect_err("bad")
        .to_string();
    assert!(
        msg.contains("bad.flex.toml") && msg.contains("`damping`"),
        "{msg}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    let mut k = nalgebra::Matrix6::<f64>::identity();
    k[(3, 4)] = 0.1;
    let e = BaseParameters::new(k, nalgebra::Matrix6::zeros(), DirectionMask::ALL, None)
        .expect_err("asymmetric");
    assert!(
        matches!(e, FlexError::NotSymmetric { row: 3, col: 4, .. }),
        "{e}"
    );
    assert!(matches!(
        DirectionMask::from_slice(&[true; 7]),
        Err(FlexError::MaskLength { got: 7 })
    ));
}
