//! The XML pre-pass: a real XML parse (roxmltree) of the document before
//! urdf-rs sees it, which removes what dynamics does not read and urdf-rs
//! cannot digest — a `<visual>` or `<collision>` with broken geometry, a
//! repeated single element (a second `<axis>` of a joint, ...), a
//! namespaced leftover (`<xacro:...>`), a `<texture>` without file name —
//! and reports each as a
//! [`ModelWarning`].
//!
//! Removed elements are blanked in place: every character of the element
//! becomes a space except line breaks, so every line and column of the
//! remaining text stays where it was and the parser's messages keep the
//! original line numbers. A document type declaration (`<!DOCTYPE`, hence any
//! entity definition, internal or external) is refused before any parsing.

use std::ops::Range;

use crate::error::ModelError;
use crate::warning::ModelWarning;

/// The text handed to urdf-rs and the warnings of the removals.
pub(crate) struct Prepared {
    /// The document with removed elements blanked (same lines and columns,
    /// except for namespace declarations appended to the `<robot` tag).
    pub text: String,
    /// One warning per removed element, in document order.
    pub warnings: Vec<ModelWarning>,
}

/// Line (1-based) of byte offset `pos` in `text`.
fn line_of(text: &str, pos: usize) -> usize {
    1 + text.as_bytes()[..pos.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// Refuses any document type declaration, naming its line: entity expansion
/// (the "billion laughs") and external entities are never wanted in a URDF.
fn refuse_dtd(text: &str) -> Result<(), ModelError> {
    if let Some(pos) = text.find("<!DOCTYPE").or_else(|| text.find("<!ENTITY")) {
        return Err(ModelError::Xml(format!(
            "line {}: a document type declaration (`<!DOCTYPE` / `<!ENTITY`) is refused: \
             entity expansion and external entities are not accepted in a URDF",
            line_of(text, pos)
        )));
    }
    Ok(())
}

/// Singular child elements of each URDF element: urdfdom reads the first
/// and ignores the rest, urdf-rs refuses a repeat, so later ones are removed.
fn singular_children(parent: &str) -> &'static [&'static str] {
    match parent {
        "joint" => &[
            "origin",
            "parent",
            "child",
            "axis",
            "limit",
            "dynamics",
            "mimic",
            "calibration",
            "safety_controller",
        ],
        "link" => &["inertial"],
        "inertial" => &["origin", "mass", "inertia"],
        "visual" | "collision" => &["origin", "geometry"],
        _ => &[],
    }
}

/// The qualified tag name of the element starting at `pos` (`<name ...`).
fn raw_name(text: &str, pos: usize) -> &str {
    let rest = &text[pos + 1..];
    let end = rest
        .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len());
    &rest[..end]
}

/// `Some(reason)` if the attribute `name` of `node` is present and is not
/// `n` finite numbers.
fn bad_numbers(node: roxmltree::Node, name: &str, n: usize) -> Option<String> {
    let v = node.attribute(name)?;
    let parts: Vec<&str> = v.split_whitespace().collect();
    let ok = parts.len() == n && parts.iter().all(|p| p.parse::<f64>().is_ok());
    (!ok).then(|| {
        format!(
            "`{}` attribute `{name}` is {:?}, not {n} numbers",
            node.tag_name().name(),
            v
        )
    })
}

/// Why a `<visual>` or `<collision>` element cannot be read, if it cannot.
fn broken_geometry(el: roxmltree::Node) -> Option<String> {
    for origin in el.children().filter(|c| c.has_tag_name("origin")) {
        if let Some(r) = bad_numbers(origin, "xyz", 3).or_else(|| bad_numbers(origin, "rpy", 3)) {
            return Some(r);
        }
    }
    let Some(geometry) = el.children().find(|c| c.has_tag_name("geometry")) else {
        return Some("no `<geometry>`".into());
    };
    let shapes: Vec<_> = geometry.children().filter(|c| c.is_element()).collect();
    let [shape] = shapes.as_slice() else {
        return Some(format!(
            "`<geometry>` holds {} shapes, not one",
            shapes.len()
        ));
    };
    let need = |attrs: &[&str]| -> Option<String> {
        attrs.iter().find_map(|a| match shape.attribute(*a) {
            None => Some(format!("`<{}>` without `{a}`", shape.tag_name().name())),
            Some(v) if v.trim().parse::<f64>().is_err() => Some(format!(
                "`<{}>` attribute `{a}` is {v:?}, not a number",
                shape.tag_name().name()
            )),
            Some(_) => None,
        })
    };
    match shape.tag_name().name() {
        "box" => match shape.attribute("size") {
            None => Some("`<box>` without `size`".into()),
            Some(_) => bad_numbers(*shape, "size", 3),
        },
        "cylinder" | "capsule" => need(&["radius", "length"]),
        "sphere" => need(&["radius"]),
        "mesh" => match shape.attribute("filename") {
            None => Some("`<mesh>` without `filename`".into()),
            Some(f) if f.trim().is_empty() => Some("`<mesh>` with an empty `filename`".into()),
            Some(_) => bad_numbers(*shape, "scale", 3),
        },
        other => Some(format!("unknown shape `<{other}>`")),
    }
}

/// Why a child of a `<material>` (`<texture>`, `<color>`) cannot be read.
fn broken_material_part(el: roxmltree::Node) -> Option<String> {
    match el.tag_name().name() {
        "texture" => el
            .attribute("filename")
            .is_none()
            .then(|| "`<texture>` without `filename`".to_string()),
        "color" => match el.attribute("rgba") {
            None => Some("`<color>` without `rgba`".into()),
            Some(_) => bad_numbers(el, "rgba", 4),
        },
        _ => None,
    }
}

/// Parses with roxmltree; an undeclared namespace prefix (a xacro leftover
/// without its `xmlns:xacro`) is declared on the `<robot>` tag and the parse
/// retried. Returns the (possibly extended) text.
fn parse_declaring_prefixes(text: &str) -> Result<String, ModelError> {
    let mut text = text.to_string();
    for _ in 0..16 {
        let opts = roxmltree::ParsingOptions {
            allow_dtd: false,
            ..Default::default()
        };
        match roxmltree::Document::parse_with_options(&text, opts) {
            Ok(_) => return Ok(text),
            Err(roxmltree::Error::UnknownNamespace(prefix, _)) => {
                let Some(at) = text.find("<robot").map(|p| p + "<robot".len()) else {
                    break;
                };
                text.insert_str(at, &format!(" xmlns:{prefix}=\"urn:undeclared:{prefix}\""));
            }
            Err(e) => return Err(ModelError::Xml(crate::urdf::one_line(&e.to_string()))),
        }
    }
    Err(ModelError::Xml(
        "too many undeclared namespace prefixes".into(),
    ))
}

/// An XML declaration after leading whitespace (a blank first line): XML
/// allows it only at the very start, urdfdom (TinyXML2) accepts it anywhere
/// before the root. It carries nothing a URDF needs (the text is UTF-8
/// already), so it is blanked in place (line numbers kept), with a warning.
fn blank_late_declaration(text: &str) -> (std::borrow::Cow<'_, str>, Option<ModelWarning>) {
    let body = text.trim_start();
    let lead = text.len() - body.len();
    let end = body.find("?>").map(|e| lead + e + 2);
    match end {
        Some(end) if lead > 0 && body.starts_with("<?xml") => {
            let mut out = String::with_capacity(text.len());
            out.push_str(&text[..lead]);
            out.extend(
                text[lead..end]
                    .chars()
                    .map(|c| if c == '\n' || c == '\r' { c } else { ' ' }),
            );
            out.push_str(&text[end..]);
            let line = line_of(text, lead);
            (out.into(), Some(ModelWarning::LateXmlDeclaration { line }))
        }
        _ => (text.into(), None),
    }
}

/// Runs the pre-pass (see the module documentation).
pub(crate) fn prepare(text: &str) -> Result<Prepared, ModelError> {
    refuse_dtd(text)?;
    let (text, late) = blank_late_declaration(text);
    let text = parse_declaring_prefixes(&text)?;
    let opts = roxmltree::ParsingOptions {
        allow_dtd: false,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(&text, opts)
        .map_err(|e| ModelError::Xml(crate::urdf::one_line(&e.to_string())))?;
    let mut blank: Vec<Range<usize>> = Vec::new();
    let mut warnings: Vec<ModelWarning> = late.into_iter().collect();
    // Explicit stack: depth is bounded by the outline check, but no recursion.
    let mut stack = vec![doc.root_element()];
    while let Some(node) = stack.pop() {
        let mut seen: Vec<&str> = Vec::new();
        let owner = node.attribute("name").unwrap_or("");
        let mut kept = Vec::new();
        for child in node.children().filter(|c| c.is_element()) {
            let range = child.range();
            // Lines only for warnings: text_pos_at scans the text.
            let line_at = |pos: usize| doc.text_pos_at(pos).row as usize;
            let qname = raw_name(&text, range.start);
            let name = child.tag_name().name();
            if qname.contains(':') {
                warnings.push(ModelWarning::IgnoredElement {
                    element: format!("<{qname}>"),
                    line: line_at(range.start),
                    reason: "namespaced element (a xacro leftover?)".into(),
                });
                blank.push(range);
                continue;
            }
            if singular_children(node.tag_name().name()).contains(&name) {
                if seen.contains(&name) {
                    warnings.push(ModelWarning::IgnoredElement {
                        element: format!("<{name}> of <{} {owner:?}>", node.tag_name().name()),
                        line: line_at(range.start),
                        reason: "repeated; the first one is used".into(),
                    });
                    blank.push(range);
                    continue;
                }
                seen.push(name);
            }
            if node.has_tag_name("link") && (name == "visual" || name == "collision") {
                if let Some(reason) = broken_geometry(child) {
                    warnings.push(ModelWarning::BrokenGeometry {
                        link: owner.to_string(),
                        element: if name == "visual" {
                            "visual"
                        } else {
                            "collision"
                        },
                        line: line_at(range.start),
                        reason,
                    });
                    blank.push(range);
                    continue;
                }
            }
            if node.has_tag_name("material") {
                if let Some(reason) = broken_material_part(child) {
                    warnings.push(ModelWarning::IgnoredElement {
                        element: format!("<{name}> of <material {owner:?}>"),
                        line: line_at(range.start),
                        reason,
                    });
                    blank.push(range);
                    continue;
                }
            }
            kept.push(child);
        }
        // Only URDF structure is descended into; other elements (gazebo,
        // transmission, ...) are urdf-rs's to ignore.
        if matches!(
            node.tag_name().name(),
            "robot" | "link" | "joint" | "inertial" | "visual" | "collision" | "material"
        ) {
            stack.extend(kept.into_iter().rev());
        }
    }
    drop(doc);
    let mut bytes = text.into_bytes();
    for r in blank {
        for b in &mut bytes[r] {
            if *b != b'\n' && *b != b'\r' {
                *b = b' ';
            }
        }
    }
    // Whole characters were replaced by ASCII spaces: still UTF-8.
    let text = String::from_utf8(bytes)
        .map_err(|_| ModelError::Xml("internal: the pre-pass broke the UTF-8 text".into()))?;
    warnings.sort_by_key(|w| w.line().unwrap_or(0));
    Ok(Prepared { text, warnings })
}
