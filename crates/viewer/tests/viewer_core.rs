//! Mesh decoders on small synthetic files (vertex counts and bounds known
//! analytically), decimation, frame poses against the kinematics crate's
//! own frame poses, and the inertia-equivalent box against its defining
//! formula.

use approx::assert_relative_eq;
use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{Model, RigidInertia};
use spacearm_viewer::mesh::{decode_dae, decode_obj, decode_stl};
use spacearm_viewer::{frame_poses, inertia_box, Animation, Sample, Samples};

/// The 12 triangles of the axis-aligned box [lo, hi] as corner triples.
fn cube_triangles(lo: [f32; 3], hi: [f32; 3]) -> Vec<[[f32; 3]; 3]> {
    let c = |i: usize| {
        [
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    // Faces as quads of corner numbers, outward winding.
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    quads
        .iter()
        .flat_map(|q| [[c(q[0]), c(q[1]), c(q[2])], [c(q[0]), c(q[2]), c(q[3])]])
        .collect()
}

#[test]
fn binary_stl_cube() {
    let tris = cube_triangles([-1.0, -2.0, -3.0], [1.0, 2.0, 3.0]);
    let mut b = vec![0u8; 80];
    b.extend((tris.len() as u32).to_le_bytes());
    for t in &tris {
        b.extend([0u8; 12]);
        for p in t {
            for x in p {
                b.extend(x.to_le_bytes());
            }
        }
        b.extend([0u8; 2]);
    }
    let m = decode_stl(&b).unwrap();
    assert_eq!(m.triangles(), 12);
    assert_eq!(m.bounds(), Some(([-1.0, -2.0, -3.0], [1.0, 2.0, 3.0])));
    let (unique, idx) = m.welded();
    assert_eq!((unique.len(), idx.len()), (8, 36));
    // Outward face normals: each points away from the centre.
    for (p, n) in m.positions.iter().zip(&m.normals) {
        assert!(p[0] * n[0] + p[1] * n[1] + p[2] * n[2] > 0.0);
    }
}

#[test]
fn ascii_stl_cube_and_garbage() {
    let mut s = String::from("solid cube\n");
    for t in cube_triangles([0.0; 3], [0.5, 0.25, 2.0]) {
        s.push_str(" facet normal 0 0 0\n  outer loop\n");
        for p in t {
            s.push_str(&format!("   vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        s.push_str("  endloop\n endfacet\n");
    }
    s.push_str("endsolid cube\n");
    let m = decode_stl(s.as_bytes()).unwrap();
    assert_eq!(m.triangles(), 12);
    assert_eq!(m.bounds(), Some(([0.0; 3], [0.5, 0.25, 2.0])));
    assert!(matches!(
        decode_stl(b"not a mesh"),
        Err(spacearm_viewer::mesh::MeshError(m)) if m.starts_with("STL")
    ));
}

#[test]
fn obj_quads_fan_and_negative_indices() {
    // A unit square pyramid: 4 triangles and one quad base (two triangles).
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 2\nvn 0 0 -1\n\
                f 1//1 4//1 3//1 2//1\nf 1 2 5\nf 2 3 5\nf -3 -2 -1\nf 4 1 5\n";
    let m = decode_obj(text).unwrap();
    assert_eq!(m.triangles(), 6);
    assert_eq!(m.bounds(), Some(([0.0; 3], [1.0, 1.0, 2.0])));
    // The base takes the file's normal.
    assert_eq!(m.normals[0], [0.0, 0.0, -1.0]);
    assert!(matches!(
        decode_obj("f 1 2 3\n"),
        Err(spacearm_viewer::mesh::MeshError(m)) if m.starts_with("OBJ")
    ));
}

/// A Collada square (polylist quad + triangles) in centimetres, Y_UP, placed
/// by a node translate and scale.
const DAE: &str = r##"<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g">
      <mesh>
        <source id="pos"><float_array id="pa" count="12">0 0 0 100 0 0 100 100 0 0 100 0</float_array>
          <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
        <source id="nor"><float_array id="na" count="3">0 0 1</float_array>
          <technique_common><accessor source="#na" count="1" stride="3"/></technique_common></source>
        <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
        <polylist count="1">
          <input semantic="VERTEX" source="#v" offset="0"/>
          <input semantic="NORMAL" source="#nor" offset="1"/>
          <vcount>4</vcount>
          <p>0 0 1 0 2 0 3 0</p>
        </polylist>
        <triangles count="1">
          <input semantic="VERTEX" source="#v" offset="0"/>
          <p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="s">
      <node id="n"><translate>0 0 50</translate><scale>2 1 1</scale>
        <instance_geometry url="#g"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>"##;

#[test]
fn collada_units_up_axis_nodes_and_normals() {
    let m = decode_dae(DAE).unwrap();
    // Quad → 2 triangles, plus 1 triangle.
    assert_eq!(m.triangles(), 3);
    // In the file: x ∈ [0, 200] cm (scaled 2), y ∈ [0, 100] cm, z = 50 cm.
    // Metres, then Y_UP → z-up maps (x, y, z) to (x, −z, y).
    let (lo, hi) = m.bounds().unwrap();
    for (a, b) in lo.iter().zip([0.0, -0.5, 0.0]) {
        assert_relative_eq!(*a, b, epsilon = 1e-6);
    }
    for (a, b) in hi.iter().zip([2.0, -0.5, 1.0]) {
        assert_relative_eq!(*a, b, epsilon = 1e-6);
    }
    // The file's normal (0, 0, 1) through the same maps: (0, −1, 0).
    for k in 0..3 {
        assert_relative_eq!(m.normals[0][k], [0.0, -1.0, 0.0][k], epsilon = 1e-6);
    }
    assert!(matches!(
        decode_dae("<COLLADA><unclosed></COLLADA>"),
        Err(spacearm_viewer::mesh::MeshError(m)) if m.starts_with("Collada")
    ));
}

fn samples(times: &[f64], n: usize) -> Samples {
    Samples {
        samples: times
            .iter()
            .map(|&t| Sample {
                time: t,
                base_position: Vector3::zeros(),
                base_orientation: UnitQuaternion::identity(),
                q: DVector::from_element(n, t),
            })
            .collect(),
    }
}

#[test]
fn decimation_caps_rate_and_count_and_keeps_ends() {
    // 10 s at 1 kHz: 10001 samples.
    let t: Vec<f64> = (0..=10_000).map(|k| k as f64 * 1e-3).collect();
    let s = samples(&t, 1);
    let d = s.decimated(60.0, 2000);
    let n = d.samples.len();
    assert!((590..=601).contains(&n), "{n} samples kept");
    assert_eq!(d.samples[0].time, 0.0);
    assert_eq!(d.samples[n - 1].time, 10.0);
    for w in d.samples.windows(2) {
        assert!(w[1].time > w[0].time);
    }
    // Frame cap: 1000 s at 100 Hz → at most 2000.
    let t: Vec<f64> = (0..=100_000).map(|k| k as f64 * 1e-2).collect();
    assert!(samples(&t, 1).decimated(60.0, 2000).samples.len() <= 2000);
    // Short runs untouched.
    assert_eq!(
        samples(&[0.0, 0.5, 1.0], 1)
            .decimated(60.0, 2000)
            .samples
            .len(),
        3
    );
}

#[test]
fn frame_poses_match_kinematics_frame_pose() {
    let model = Model::from_urdf_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../robots/ets7.urdf"
    ))
    .unwrap();
    let mut state = State::zero(&model);
    state.q = DVector::from_vec(vec![0.3, -0.5, 0.7, 0.2, -0.4, 0.9]);
    state.base_position = Vector3::new(0.1, -0.2, 0.3);
    state.base_orientation = UnitQuaternion::from_euler_angles(0.1, 0.2, -0.3);
    let mut data = KinematicsData::new(&model);
    let poses = frame_poses(
        &model,
        &mut data,
        &state.base_position,
        &state.base_rotation(),
        state.q.as_slice(),
    );
    let mut reference = KinematicsData::new(&model);
    forward_kinematics(&model, &mut reference, &state);
    assert_eq!(poses.len(), model.frames().len());
    for (k, p) in poses.iter().enumerate() {
        let r = reference.frame_pose(&model, spacearm_model::FrameId(k));
        assert_relative_eq!(p.translation, r.translation, epsilon = 1e-12);
        assert_relative_eq!(p.rotation, r.rotation, epsilon = 1e-12);
    }
    // The hand: 0.266 m along link6's y and z from joint 6 (URDF origin).
    let hand = model.frame_id("hand").unwrap().0;
    let l6 = model.frame_id("link6").unwrap().0;
    let d = poses[l6].rotation.transpose() * (poses[hand].translation - poses[l6].translation);
    assert_relative_eq!(d, Vector3::new(0.0, 0.266, 0.266), epsilon = 1e-12);
}

#[test]
fn inertia_box_reproduces_mass_moments() {
    // A 2 × 1 × 0.5 m box of 12 kg, turned about z by 30°, centroid offset.
    let (a, b, c, m) = (2.0, 1.0, 0.5, 12.0);
    let i_box = Matrix3::from_diagonal(&Vector3::new(
        m * (b * b + c * c) / 12.0,
        m * (a * a + c * c) / 12.0,
        m * (a * a + b * b) / 12.0,
    ));
    let r = *UnitQuaternion::from_euler_angles(0.0, 0.0, 0.5)
        .to_rotation_matrix()
        .matrix();
    let inertia = RigidInertia::new(m, Vector3::new(0.1, 0.2, 0.3), r * i_box * r.transpose());
    let (pose, sides) = inertia_box(&inertia).unwrap();
    let mut s = sides;
    s.sort_by(f64::total_cmp);
    assert_relative_eq!(s[0], c, epsilon = 1e-9);
    assert_relative_eq!(s[1], b, epsilon = 1e-9);
    assert_relative_eq!(s[2], a, epsilon = 1e-9);
    assert_relative_eq!(pose.translation, inertia.com, epsilon = 1e-12);
    // Rebuilt inertia in the body frame equals the input.
    let d = Matrix3::from_diagonal(&Vector3::new(
        m * (sides[1].powi(2) + sides[2].powi(2)) / 12.0,
        m * (sides[0].powi(2) + sides[2].powi(2)) / 12.0,
        m * (sides[0].powi(2) + sides[1].powi(2)) / 12.0,
    ));
    assert_relative_eq!(
        pose.rotation * d * pose.rotation.transpose(),
        inertia.inertia,
        epsilon = 1e-9
    );
    assert!(inertia_box(&RigidInertia::new(0.0, Vector3::zeros(), Matrix3::zeros())).is_none());
}

#[test]
fn missing_mesh_is_a_warning_and_a_box() {
    let dir = std::env::temp_dir().join(format!("spacearm_viewer_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("r.urdf");
    std::fs::write(
        &urdf,
        r#"<robot name="r"><link name="a"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
        <visual><geometry><mesh filename="package://nowhere/m.stl"/></geometry></visual></link>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
        <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link></robot>"#,
    )
    .unwrap();
    let model = Model::from_urdf_file(&urdf).unwrap();
    let mut anim = Animation::new(&urdf, &model).unwrap();
    anim.add_trajectory("run", &samples(&[0.0, 1.0], 1));
    let (html, warnings) = anim.to_html().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("m.stl") && w.contains("not found")),
        "{warnings:?}"
    );
    assert!(
        warnings.iter().any(|w| w.contains("1 of 2 bodies")),
        "{warnings:?}"
    );
    assert!(html.contains("\"showSticks\":true"));
    // A trajectory of the wrong width is an error, not a page.
    let mut bad = Animation::new(&urdf, &model).unwrap();
    bad.add_trajectory("bad", &samples(&[0.0], 3));
    assert!(matches!(
        bad.to_html(),
        Err(spacearm_viewer::ViewerError::Trajectory { .. })
    ));
    std::fs::remove_dir_all(&dir).ok();
}

/// The scene JSON of a page.
fn scene_of(html: &str) -> serde_json::Value {
    let start = html.find("type=\"application/json\">").unwrap() + 24;
    let end = start + html[start..].find("</script>").unwrap();
    serde_json::from_str(&html[start..end].replace("<\\/", "</")).unwrap()
}

/// The `key` of every element of the JSON array `list`.
fn each<'a>(list: &'a serde_json::Value, key: &str) -> Vec<&'a serde_json::Value> {
    let items = list.as_array().expect("a JSON array");
    items.iter().map(|x| &x[key]).collect()
}

/// Little-endian f32 values of a base64 string (RFC 4648).
fn f32s(v: &serde_json::Value) -> Vec<f32> {
    let digit = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        _ => 63,
    };
    let text = v.as_str().unwrap().trim_end_matches('=').as_bytes();
    let mut bytes = Vec::new();
    for chunk in text.chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &c)| n | (digit(c) as u32) << (18 - 6 * k));
        bytes.extend(&n.to_be_bytes()[1..chunk.len()]);
    }
    bytes
        .chunks(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

const TWO_LINKS: &str = r#"<robot name="r">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="a"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.2 0.2 0.2"/></geometry><material name="red"/></visual>
    <visual><geometry><sphere radius="0.1"/></geometry><material name="x"><color rgba="0 0 1 0.5"/></material></visual>
  </link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><cylinder radius="0.05" length="0.3"/></geometry></visual></link>
  <joint name="f" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
  <link name="tip"/>
</robot>"#;

#[test]
fn model_visuals_with_material_colours_and_stick_edges() {
    let model = Model::from_urdf_str(TWO_LINKS).unwrap();
    let v = spacearm_viewer::UrdfVisuals::from_model(
        &model,
        &spacearm_viewer::material_colors(TWO_LINKS),
    );
    let colors: Vec<_> = v
        .visuals
        .iter()
        .map(|v| (v.link.as_str(), v.color))
        .collect();
    assert_eq!(
        colors,
        [
            ("a", Some([1.0, 0.0, 0.0, 1.0])),
            ("a", Some([0.0, 0.0, 1.0, 0.5])),
            ("b", None)
        ]
    );
    assert!(
        matches!(v.visuals[2].shape, spacearm_viewer::Shape::Cylinder { radius, length } if radius == 0.05 && length == 0.3)
    );
    // The movable joint, and the fixed-joint link tied to its body's root.
    assert!(v.edges.contains(&("a".into(), "b".into())));
    assert!(v.edges.contains(&("b".into(), "tip".into())));
}

#[test]
fn bodies_robots_and_flexible_base_in_the_scene() {
    use spacearm_model::Pose;
    use spacearm_viewer::{Body, Shape};
    let model = Model::from_urdf_str(TWO_LINKS).unwrap();
    let times = [0.0, 0.5, 1.0];
    // The robot's base translates along y and turns about z: the drawn
    // deflection from a rest pose at the origin is [0, 0.01 t, 0, 0, 0, 0.02 t].
    let run = Samples {
        samples: times
            .iter()
            .map(|&t| Sample {
                time: t,
                base_position: Vector3::new(0.0, 0.01 * t, 0.0),
                base_orientation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.02 * t),
                q: DVector::from_vec(vec![0.1 * t]),
            })
            .collect(),
    };
    let fixed = Samples::from_poses(&[(0.0, Pose::from_translation(Vector3::new(0.0, 0.0, -2.0)))]);
    let target: Vec<(f64, Pose)> = times
        .iter()
        .map(|&t| (t, Pose::from_translation(Vector3::new(3.0, t, 0.0))))
        .collect();
    let body = Body::new().shape(Pose::default(), Shape::Sphere(0.2), None);
    let mut anim = Animation::from_model(&model, std::path::Path::new("."));
    anim.add_body("floor", &Body::new(), &fixed) // before any trajectory: every panel
        .add_trajectory("one", &run)
        .flexible_base(Some(Pose::default()))
        .add_body("target", &body, &Samples::from_poses(&target))
        .add_trajectory("two", &run)
        .exaggerate_base_translation(10.0);
    let (html, _) = anim.to_html().unwrap();
    let scene = scene_of(&html);
    let names: Vec<&str> = each(&scene["figures"], "name")
        .into_iter()
        .map(|name| name.as_str().unwrap())
        .collect();
    assert_eq!(names, ["r", "floor", "target"]);
    let panels = scene["panels"].as_array().unwrap();
    let actors = |p: usize| -> Vec<u64> {
        each(&panels[p]["actors"], "figure")
            .into_iter()
            .map(|figure| figure.as_u64().unwrap())
            .collect()
    };
    assert_eq!(actors(0), [0, 2, 1]);
    assert_eq!(actors(1), [0, 1]);
    // The target's drawn poses are the given ones.
    let tp = f32s(&panels[0]["actors"][1]["poses"]);
    for (k, t) in times.iter().enumerate() {
        assert_relative_eq!(tp[7 * k], 3.0);
        assert_relative_eq!(tp[7 * k + 1], *t as f32);
        assert_relative_eq!(tp[7 * k + 6].abs(), 1.0);
    }
    // Deflection of the flexible run (rest frame), none for the other.
    let d = f32s(&panels[0]["actors"][0]["deflection"]);
    for (k, t) in times.iter().enumerate() {
        let want = [0.0, 0.01 * t, 0.0, 0.0, 0.0, 0.02 * t];
        for i in 0..6 {
            assert!((d[6 * k + i] as f64 - want[i]).abs() < 1e-7, "{d:?}");
        }
    }
    assert!(panels[1]["actors"][0]["deflection"].is_null());
    // Base frame `a` (frame 0) drawn at r(0) + 10 (r − r(0)).
    let rp = f32s(&panels[1]["actors"][0]["poses"]);
    let nframes = scene["figures"][0]["frames"].as_array().unwrap().len();
    for (k, t) in times.iter().enumerate() {
        assert_relative_eq!(rp[7 * nframes * k + 1] as f64, 0.1 * t, epsilon = 1e-6);
    }
    // A body's samples must not carry joints.
    let mut bad = Animation::from_model(&model, std::path::Path::new("."));
    bad.add_trajectory("one", &run).add_body("b", &body, &run);
    assert!(matches!(
        bad.to_html(),
        Err(spacearm_viewer::ViewerError::Trajectory { .. })
    ));
}
