//! Warnings of model construction: physically doubtful data that still
//! loads (docs/CONVENTIONS.md, "Validity policy"). Every variant names the
//! link, joint or element and the defect.

use std::fmt;

/// A defect of the robot description that does not stop the load.
/// [`Model::warnings`](crate::Model::warnings) lists them; with
/// [`LoadOptions::strict`](crate::LoadOptions::strict) the first defect is an
/// error instead ([`ModelError::Strict`](crate::ModelError::Strict)).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ModelWarning {
    /// The principal moments break the triangle inequality
    /// `I_a + I_b ≥ I_c` by more than the tolerated slack.
    TriangleInequality {
        /// The link.
        link: String,
        /// Principal moments (kg m²), ascending.
        moments: [f64; 3],
        /// Shortfall `I_c − I_a − I_b` as a fraction of the largest moment.
        shortfall: f64,
    },
    /// A link with mass has a zero principal moment, or one negative only by
    /// rounding (at least −1e-9 of the largest): a point mass or a thin rod.
    ZeroMoment {
        /// The link.
        link: String,
        /// Principal moments (kg m²), ascending.
        moments: [f64; 3],
    },
    /// A principal moment truly negative (below −1e-9 of the largest): the
    /// tensor is not physical, yet it loads as written, as in Pinocchio
    /// (H may then be indefinite: ABA still works where its pivots are not
    /// near zero, the Cholesky routes report
    /// `DynamicsError::IndefiniteInertia`). `repair` projects it instead.
    NegativeMoment {
        /// The link.
        link: String,
        /// Principal moments (kg m²), ascending.
        moments: [f64; 3],
    },
    /// A joint's lower position limit is above its upper one; the limits
    /// are taken as the range between the two numbers (lower and upper
    /// swapped).
    ReversedLimits {
        /// The joint.
        joint: String,
        /// The lower limit as written.
        lower: f64,
        /// The upper limit as written.
        upper: f64,
    },
    /// The XML declaration `<?xml ...?>` is not at the very start of the
    /// document (leading whitespace, a blank first line): XML forbids it,
    /// urdfdom accepts it; it is ignored.
    LateXmlDeclaration {
        /// Its line in the file.
        line: usize,
    },
    /// A moving joint carries no mass at all: H is singular along it, so
    /// forward dynamics is undefined (kinematics, H and inverse dynamics are
    /// not affected).
    MasslessSubtree {
        /// The joint.
        joint: String,
        /// Its child link.
        link: String,
    },
    /// The base body (the root link and what is fixed to it) has no mass
    /// while joints move other bodies: H is singular on a free base.
    MasslessBase {
        /// The root link.
        link: String,
    },
    /// A `<mimic>` names no moving joint; the mimic relation is dropped.
    UnknownMimic {
        /// The mimicking joint.
        joint: String,
        /// The joint it names.
        target: String,
    },
    /// A `<visual>` or `<collision>` element that cannot be read; it is
    /// skipped, as urdfdom does.
    BrokenGeometry {
        /// The link it belongs to.
        link: String,
        /// `visual` or `collision`.
        element: &'static str,
        /// Its line in the file.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// An element that was removed before parsing (a repeated single
    /// element, a namespaced leftover).
    IgnoredElement {
        /// The element, e.g. `<axis> of <joint "j1">`.
        element: String,
        /// Its line in the file.
        line: usize,
        /// Why it was removed.
        reason: String,
    },
    /// The massless root link's only child joint is floating (the common
    /// `world → base_link` pattern): that joint is taken as the root
    /// free-flyer, the root link is dropped, and the base (its frame the
    /// base frame) is the joint's child link. Not a defect.
    RootFreeFlyer {
        /// The floating joint.
        joint: String,
        /// The dropped root link.
        link: String,
        /// The child link, now the base.
        base: String,
    },
    /// [`LoadOptions::repair`](crate::LoadOptions::repair) replaced an
    /// inertia by the nearest valid one (not a defect for strict mode: it was
    /// asked for).
    InertiaRepaired {
        /// The link.
        link: String,
        /// Principal moments before (kg m²), ascending.
        before: [f64; 3],
        /// Principal moments after (kg m²), ascending.
        after: [f64; 3],
    },
}

impl ModelWarning {
    /// The line in the file, for the warnings of the XML pre-pass.
    pub fn line(&self) -> Option<usize> {
        match self {
            ModelWarning::BrokenGeometry { line, .. }
            | ModelWarning::IgnoredElement { line, .. }
            | ModelWarning::LateXmlDeclaration { line } => Some(*line),
            _ => None,
        }
    }

    /// `true` for a defect of the data (every variant but
    /// [`ModelWarning::InertiaRepaired`] and [`ModelWarning::RootFreeFlyer`]):
    /// what strict mode refuses.
    pub fn is_defect(&self) -> bool {
        !matches!(
            self,
            ModelWarning::InertiaRepaired { .. } | ModelWarning::RootFreeFlyer { .. }
        )
    }

    /// A short machine-readable kind (`triangle_inequality`, ...), as in
    /// `spacearm info --json`.
    pub fn kind(&self) -> &'static str {
        match self {
            ModelWarning::TriangleInequality { .. } => "triangle_inequality",
            ModelWarning::ZeroMoment { .. } => "zero_moment",
            ModelWarning::NegativeMoment { .. } => "negative_moment",
            ModelWarning::ReversedLimits { .. } => "reversed_limits",
            ModelWarning::LateXmlDeclaration { .. } => "xml_declaration",
            ModelWarning::MasslessSubtree { .. } => "massless_subtree",
            ModelWarning::MasslessBase { .. } => "massless_base",
            ModelWarning::UnknownMimic { .. } => "unknown_mimic",
            ModelWarning::BrokenGeometry { .. } => "broken_geometry",
            ModelWarning::IgnoredElement { .. } => "ignored_element",
            ModelWarning::InertiaRepaired { .. } => "inertia_repaired",
            ModelWarning::RootFreeFlyer { .. } => "root_free_flyer",
        }
    }
}

fn moments(m: &[f64; 3]) -> String {
    format!("{:.6e}, {:.6e}, {:.6e}", m[0], m[1], m[2])
}

impl fmt::Display for ModelWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelWarning::TriangleInequality {
                link,
                moments: m,
                shortfall,
            } => write!(
                f,
                "link `{link}`: principal moments {} break the triangle inequality ({:.1} % short)",
                moments(m),
                100.0 * shortfall
            ),
            ModelWarning::ZeroMoment { link, moments: m } => write!(
                f,
                "link `{link}`: zero principal moment (principal moments {}): a point mass or thin rod",
                moments(m)
            ),
            ModelWarning::NegativeMoment { link, moments: m } => write!(
                f,
                "link `{link}`: negative principal moment (principal moments {}): not a physical inertia, loaded as written as Pinocchio does (H may be indefinite; `--repair` projects it onto the nearest valid inertia)",
                moments(m)
            ),
            ModelWarning::ReversedLimits {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "joint `{joint}`: lower limit {lower} above upper limit {upper}: taken as the range [{upper}, {lower}] between them"
            ),
            ModelWarning::LateXmlDeclaration { line } => write!(
                f,
                "the XML declaration `<?xml ...?>` on line {line} is not at the start of the file (leading whitespace): ignored, as urdfdom does"
            ),
            ModelWarning::MasslessSubtree { joint, link } => write!(
                f,
                "joint `{joint}` moves a subtree with no mass (child link `{link}`): forward dynamics is undefined along it"
            ),
            ModelWarning::MasslessBase { link } => write!(
                f,
                "root link `{link}` is massless: on a free base H is singular; give the base a body (`--base-body MASS[,COM,INERTIA]`, LoadOptions::base_body)"
            ),
            ModelWarning::UnknownMimic { joint, target } => write!(
                f,
                "joint `{joint}`: mimic refers to unknown or fixed joint `{target}` (mimic ignored)"
            ),
            ModelWarning::BrokenGeometry {
                link,
                element,
                line,
                reason,
            } => write!(
                f,
                "link `{link}`: <{element}> on line {line} skipped: {reason}"
            ),
            ModelWarning::IgnoredElement {
                element,
                line,
                reason,
            } => write!(f, "{element} on line {line} ignored: {reason}"),
            ModelWarning::RootFreeFlyer { joint, link, base } => write!(
                f,
                "floating joint `{joint}` from the massless root link `{link}` taken as the free base: the base is link `{base}` (its frame the base frame), `{link}` is dropped"
            ),
            ModelWarning::InertiaRepaired {
                link,
                before,
                after,
            } => write!(
                f,
                "link `{link}`: inertia repaired, principal moments {} -> {}",
                moments(before),
                moments(after)
            ),
        }
    }
}
