//! Fuzzing of the URDF loader by mutation (a proptest generator under
//! `cargo test`): every robot in robots/ and every file of the bad- and
//! doubtful-URDF corpora, cut, spliced, with numbers replaced by NaN, inf,
//! huge, tiny or garbage, random bytes inserted and elements duplicated; and,
//! structure-aware, the shipped robots parsed into elements and mutated as
//! `<robot>` documents (elements dropped, duplicated, reordered or moved,
//! attributes dropped, duplicated, reordered or given another value of the
//! document, numbers changed, link references pointed elsewhere), so that
//! most cases pass the XML parser and reach the loader's own checks. The
//! loader must answer `Ok` or a one-line error — never panic — and whatever
//! loads must give finite dynamics or an error at a zero state.
//!
//! The case count follows `PROPTEST_CASES` (default 256 here); `.ci/run`
//! runs a bounded longer campaign.

use proptest::prelude::*;
use spacearm_dynamics::{aba, crba, DynamicsData};
use spacearm_kinematics::State;
use spacearm_model::{Model, ModelError};

#[path = "fuzz_urdf/xml_tree.rs"]
mod xml_tree;
use xml_tree::{Doc, TreeMutation};

fn corpus() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut texts = Vec::new();
    for dir in [
        "robots",
        "tests/bad_urdf",
        "tests/doubtful_urdf",
        "tests/oracle/random_trees",
    ] {
        let Ok(rd) = std::fs::read_dir(root.join(dir)) else {
            continue;
        };
        let mut paths: Vec<_> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for p in paths {
            if p.extension().is_some_and(|e| e == "urdf") {
                if let Ok(bytes) = std::fs::read(&p) {
                    texts.push(String::from_utf8_lossy(&bytes).into_owned());
                }
            }
        }
    }
    assert!(texts.len() >= 10, "fuzz corpus too small: {}", texts.len());
    texts
}

const NUMBERS: &[&str] = &[
    "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "-0", "-1", "abc", "", "1 2",
    "0x10", "1e999", "--1", "3.4.5",
];

#[derive(Debug, Clone)]
enum Mutation {
    Delete(usize, usize),
    Duplicate(usize, usize),
    Number(usize, usize),
    Insert(usize, Vec<u8>),
    Truncate(usize),
    SwapLines(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..200).prop_map(|(a, l)| Mutation::Delete(a, l)),
        (any::<usize>(), 1usize..400).prop_map(|(a, l)| Mutation::Duplicate(a, l)),
        (any::<usize>(), 0..NUMBERS.len()).prop_map(|(a, k)| Mutation::Number(a, k)),
        (
            any::<usize>(),
            proptest::collection::vec(any::<u8>(), 1..12)
        )
            .prop_map(|(a, b)| Mutation::Insert(a, b)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let b = text.as_bytes();
    let n = b.len().max(1);
    let out: Vec<u8> = match m {
        Mutation::Delete(a, l) => {
            let s = a % n;
            let e = (s + l).min(b.len());
            [&b[..s.min(b.len())], &b[e..]].concat()
        }
        Mutation::Duplicate(a, l) => {
            let s = (a % n).min(b.len());
            let e = (s + l).min(b.len());
            [&b[..e], &b[s..e], &b[e..]].concat()
        }
        Mutation::Number(a, k) => {
            // Replace the a-th numeric token.
            let toks: Vec<(usize, usize)> = numeric_tokens(text);
            if toks.is_empty() {
                b.to_vec()
            } else {
                let (s, e) = toks[a % toks.len()];
                [&b[..s], NUMBERS[*k].as_bytes(), &b[e..]].concat()
            }
        }
        Mutation::Insert(a, bytes) => {
            let s = (a % n).min(b.len());
            [&b[..s], bytes.as_slice(), &b[s..]].concat()
        }
        Mutation::Truncate(a) => b[..(a % n).min(b.len())].to_vec(),
        Mutation::SwapLines(x, y) => {
            let mut lines: Vec<&str> = text.lines().collect();
            if lines.len() > 1 {
                let (i, j) = (x % lines.len(), y % lines.len());
                lines.swap(i, j);
            }
            lines.join("\n").into_bytes()
        }
    };
    String::from_utf8_lossy(&out).into_owned()
}

fn numeric_tokens(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut v = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() || (b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_digit()) {
            let s = i;
            i += 1;
            while i < b.len()
                && (b[i].is_ascii_digit() || b[i] == b'.' || b[i] == b'e' || b[i] == b'-')
            {
                i += 1;
            }
            v.push((s, i));
        } else {
            i += 1;
        }
    }
    v
}

fn check(text: &str) -> Result<(), TestCaseError> {
    match Model::from_urdf_str(text) {
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(!msg.is_empty());
            prop_assert!(!msg.contains('\n'), "multi-line error: {msg}");
        }
        Ok(model) => {
            prop_assert!(model.total_mass() > 0.0 && model.total_mass().is_finite());
            let st = State::zero(&model);
            let mut dd = DynamicsData::new(&model);
            if let Ok(h) = crba(&model, &mut dd, &st) {
                prop_assert!(h.iter().all(|x| x.is_finite()));
            }
            let tau = vec![0.0; model.dof()];
            if let Ok(a) = aba(&model, &mut dd, &st, &tau, &nalgebra::Vector3::zeros(), &[]) {
                prop_assert!(a.iter().all(|x| x.is_finite()));
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(256),
        failure_persistence: None,
        .. ProptestConfig::default()
    })]
    #[test]
    fn mutated_urdfs_never_panic(pick in any::<usize>(), muts in proptest::collection::vec(mutation(), 1..4)) {
        let texts = corpus();
        let mut t = texts[pick % texts.len()].clone();
        for m in &muts {
            t = apply(&t, m);
        }
        check(&t)?;
    }

    #[test]
    fn structurally_mutated_robots_never_panic(
        pick in any::<usize>(),
        muts in proptest::collection::vec(xml_tree::mutation(), 1..4),
    ) {
        let robots = robot_docs();
        let mut doc = robots[pick % robots.len()].clone();
        for m in &muts {
            doc.apply(m);
        }
        check(&doc.to_xml())?;
    }

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..2000)) {
        check(&String::from_utf8_lossy(&bytes))?;
    }
}

/// The shipped robots (robots/*.urdf), parsed into elements.
fn robot_docs() -> Vec<Doc> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("robots/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    paths.sort();
    let docs: Vec<Doc> = paths
        .iter()
        .map(|p| Doc::parse(&std::fs::read_to_string(p).expect("read")).expect("well-formed"))
        .collect();
    assert!(docs.len() >= 5, "robots: {}", docs.len());
    docs
}

/// The structure-aware arm reaches the loader's checks: the unmutated
/// documents print back to what loads as before, and of one mutation of
/// each kind on every element of every robot, most mutated documents are
/// still well-formed XML (their errors, where they fail, are the loader's
/// own, not `ModelError::Xml`), and both outcomes occur. (A duplicated
/// attribute is an XML error by definition: one kind of nine. Measured:
/// 4872 load, 646 refused by the loader, 1736 XML errors.)
#[test]
fn structure_aware_mutations_reach_the_loader() {
    let (mut loaded, mut refused, mut xml) = (0, 0, 0);
    for doc in robot_docs() {
        let original = Model::from_urdf_str(&doc.to_xml()).expect("round trip loads");
        assert!(original.dof() > 0);
        for element in 0..doc.elements() {
            for m in TreeMutation::one_of_each(element) {
                let mut d = doc.clone();
                d.apply(&m);
                match Model::from_urdf_str(&d.to_xml()) {
                    Ok(_) => loaded += 1,
                    Err(ModelError::Xml(_)) => xml += 1,
                    Err(_) => refused += 1,
                }
            }
        }
    }
    println!("structure-aware mutations: {loaded} load, {refused} refused by the loader, {xml} XML errors");
    assert!(
        loaded > 100 && refused > 100,
        "{loaded} load, {refused} refused"
    );
    assert!(xml * 3 < loaded + refused, "{xml} XML errors");
}
