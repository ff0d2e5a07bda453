//! A small XML element tree for the structure-aware fuzzer arm: parse a
//! well-formed document (declaration, comments, elements with quoted
//! attributes, text), mutate it as elements and attributes, print it back.
//! Only what robots/*.urdf use; not a general XML parser.

use proptest::prelude::*;

/// One element: name, attributes in document order, children.
#[derive(Clone, Debug)]
pub struct Element {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
}

/// A child of an element.
#[derive(Clone, Debug)]
pub enum Node {
    Element(Element),
    /// Text or a comment, kept verbatim.
    Raw(String),
}

/// A document: what comes before the root element (declaration, comments)
/// and the root.
#[derive(Clone, Debug)]
pub struct Doc {
    prolog: String,
    root: Element,
}

/// Numbers put in place of an attribute's number: ordinary ones of other
/// sizes and signs, and the bad ones.
const VALUES: &[&str] = &[
    "0", "-0", "1", "-1", "0.5", "1e-9", "-1e-9", "1e6", "-1e6", "1e308", "nan", "inf", "-inf",
    "1e-320", "3.4.5", "", "1 2", "1 2 3 4",
];

/// One structure-aware mutation. Elements are addressed by their index in
/// document order (preorder, the root is 0), taken modulo their number;
/// attributes and siblings likewise.
#[derive(Clone, Debug)]
pub enum TreeMutation {
    /// Remove element `e` (not the root).
    DropElement(usize),
    /// Insert a copy of element `e` right after it.
    DuplicateElement(usize),
    /// Swap element `e` with its sibling `k` places on.
    SwapWithSibling(usize, usize),
    /// Move element `e` into element `to` (as its last child), unless `to`
    /// lies inside `e`.
    MoveInto(usize, usize),
    /// Remove attribute `a` of element `e`.
    DropAttribute(usize, usize),
    /// Repeat attribute `a` of element `e` (a duplicate attribute).
    DuplicateAttribute(usize, usize),
    /// Reverse the attribute order of element `e`.
    ReverseAttributes(usize),
    /// Give attribute `a` of element `e` the value of attribute `b` of
    /// element `f` (another link name, joint type, number…).
    BorrowValue(usize, usize, usize, usize),
    /// Replace the `k`-th number of attribute `a` of element `e` by
    /// `VALUES[v]`, or scale it by −1 and powers of ten (`v` past the list).
    Number(usize, usize, usize, usize),
}

/// A random mutation.
pub fn mutation() -> impl Strategy<Value = TreeMutation> {
    use TreeMutation::*;
    let i = any::<usize>;
    prop_oneof![
        i().prop_map(DropElement),
        i().prop_map(DuplicateElement),
        (i(), 1usize..4).prop_map(|(e, k)| SwapWithSibling(e, k)),
        (i(), i()).prop_map(|(e, t)| MoveInto(e, t)),
        (i(), i()).prop_map(|(e, a)| DropAttribute(e, a)),
        (i(), i()).prop_map(|(e, a)| DuplicateAttribute(e, a)),
        i().prop_map(ReverseAttributes),
        (i(), i(), i(), i()).prop_map(|(e, a, f, b)| BorrowValue(e, a, f, b)),
        (i(), i(), i(), 0..VALUES.len() + 4).prop_map(|(e, a, k, v)| Number(e, a, k, v)),
    ]
}

impl TreeMutation {
    /// One mutation of each kind on element `e` (fixed other indices).
    pub fn one_of_each(e: usize) -> Vec<TreeMutation> {
        use TreeMutation::*;
        vec![
            DropElement(e),
            DuplicateElement(e),
            SwapWithSibling(e, 1),
            MoveInto(e, e * 7 + 3),
            DropAttribute(e, 0),
            DuplicateAttribute(e, 0),
            ReverseAttributes(e),
            BorrowValue(e, 0, e * 5 + 1, 0),
            Number(e, 0, 0, e),
        ]
    }
}

impl Doc {
    /// Parses a well-formed document, or says where it is not.
    pub fn parse(text: &str) -> Result<Doc, String> {
        let start = root_start(text).ok_or("no root element")?;
        let mut p = Parser { s: text, at: start };
        let root = p.element()?;
        Ok(Doc {
            prolog: text[..start].to_string(),
            root,
        })
    }

    /// The document as text.
    pub fn to_xml(&self) -> String {
        let mut out = self.prolog.clone();
        write_element(&self.root, &mut out);
        out.push('\n');
        out
    }

    /// The number of elements (the root included).
    pub fn elements(&self) -> usize {
        count(&self.root)
    }

    /// Applies `m` (a mutation that does not apply, e.g. dropping the root,
    /// leaves the document as it is).
    pub fn apply(&mut self, m: &TreeMutation) {
        use TreeMutation::*;
        let n = self.elements();
        match *m {
            DropElement(e) => {
                self.take(e % n);
            }
            DuplicateElement(e) => {
                if let Some((parent, k)) = self.locate(e % n) {
                    let copy = child_element(self, parent, k).clone();
                    let parent = self.nth_mut(parent);
                    parent.children.insert(k + 1, Node::Element(copy));
                }
            }
            SwapWithSibling(e, step) => {
                if let Some((parent, k)) = self.locate(e % n) {
                    let parent = self.nth_mut(parent);
                    let siblings: Vec<usize> = element_slots(parent);
                    let here = siblings.iter().position(|&s| s == k).unwrap_or(0);
                    let other = siblings[(here + step) % siblings.len()];
                    parent.children.swap(k, other);
                }
            }
            MoveInto(e, to) => {
                let (e, to) = (e % n, to % n);
                let inside = e <= to && to < e + count(self.nth(e));
                if e != 0 && !inside {
                    // Indices after e shift down by its size once it is
                    // taken out.
                    let size = count(self.nth(e));
                    let to = if to > e { to - size } else { to };
                    if let Some(el) = self.take(e) {
                        self.nth_mut(to).children.push(Node::Element(el));
                    }
                }
            }
            DropAttribute(e, a) => {
                let el = self.nth_mut(e % n);
                if !el.attrs.is_empty() {
                    let a = a % el.attrs.len();
                    el.attrs.remove(a);
                }
            }
            DuplicateAttribute(e, a) => {
                let el = self.nth_mut(e % n);
                if !el.attrs.is_empty() {
                    let a = a % el.attrs.len();
                    let copy = el.attrs[a].clone();
                    el.attrs.insert(a + 1, copy);
                }
            }
            ReverseAttributes(e) => self.nth_mut(e % n).attrs.reverse(),
            BorrowValue(e, a, f, b) => {
                let donor = self.nth(f % n);
                if let Some((_, v)) = pick(&donor.attrs, b) {
                    let v = v.clone();
                    let el = self.nth_mut(e % n);
                    let len = el.attrs.len();
                    if len > 0 {
                        el.attrs[a % len].1 = v;
                    }
                }
            }
            Number(e, a, k, v) => {
                let el = self.nth_mut(e % n);
                let len = el.attrs.len();
                if len > 0 {
                    let value = &mut el.attrs[a % len].1;
                    *value = replace_number(value, k, v);
                }
            }
        }
    }

    /// Element `i` in document order.
    fn nth(&self, i: usize) -> &Element {
        nth_in(&self.root, &mut { i }).expect("element index in range")
    }

    fn nth_mut(&mut self, i: usize) -> &mut Element {
        nth_in_mut(&mut self.root, &mut { i }).expect("element index in range")
    }

    /// The parent's index and the child slot of element `i` (None for the
    /// root).
    fn locate(&self, i: usize) -> Option<(usize, usize)> {
        locate_in(&self.root, 0, i)
    }

    /// Removes element `i` (not the root) and returns it.
    fn take(&mut self, i: usize) -> Option<Element> {
        let (parent, k) = self.locate(i)?;
        match self.nth_mut(parent).children.remove(k) {
            Node::Element(e) => Some(e),
            Node::Raw(_) => None,
        }
    }
}

/// Where the root element starts: the first `<` that opens an element
/// (not `<?` or `<!`).
fn root_start(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut i = 0;
    while i + 1 < b.len() {
        if b[i] == b'<' {
            match b[i + 1] {
                b'?' => i += text[i..].find("?>")? + 2,
                b'!' => i += text[i..].find("-->")? + 3,
                _ => return Some(i),
            }
        } else {
            i += 1;
        }
    }
    None
}

struct Parser<'a> {
    s: &'a str,
    at: usize,
}

impl<'a> Parser<'a> {
    fn rest(&self) -> &'a str {
        &self.s[self.at..]
    }

    fn skip_space(&mut self) {
        let r = self.rest();
        self.at += r.len() - r.trim_start().len();
    }

    fn name(&mut self) -> Result<String, String> {
        let r = self.rest();
        let end = r
            .find(|c: char| c.is_whitespace() || c == '/' || c == '>' || c == '=')
            .ok_or("unterminated name")?;
        if end == 0 {
            return Err(format!("a name expected at byte {}", self.at));
        }
        self.at += end;
        Ok(r[..end].to_string())
    }

    /// An element starting at `<`.
    fn element(&mut self) -> Result<Element, String> {
        self.at += 1;
        let name = self.name()?;
        let mut attrs = Vec::new();
        loop {
            self.skip_space();
            let r = self.rest();
            if r.starts_with("/>") {
                self.at += 2;
                return Ok(Element {
                    name,
                    attrs,
                    children: vec![],
                });
            }
            if r.starts_with('>') {
                self.at += 1;
                break;
            }
            let key = self.name()?;
            self.skip_space();
            if !self.rest().starts_with('=') {
                return Err(format!("`=` expected after {key}"));
            }
            self.at += 1;
            self.skip_space();
            let quote = self.rest().chars().next().ok_or("value expected")?;
            if quote != '"' && quote != '\'' {
                return Err(format!("quoted value expected for {key}"));
            }
            let body = &self.rest()[1..];
            let end = body.find(quote).ok_or("unterminated value")?;
            attrs.push((key, body[..end].to_string()));
            self.at += end + 2;
        }
        let mut children = Vec::new();
        loop {
            let r = self.rest();
            if r.starts_with("</") {
                let close = r.find('>').ok_or("unterminated end tag")?;
                if r[2..close].trim() != name {
                    return Err(format!("</{}> closes <{name}>", &r[2..close]));
                }
                self.at += close + 1;
                return Ok(Element {
                    name,
                    attrs,
                    children,
                });
            } else if r.starts_with("<!--") {
                let end = r.find("-->").ok_or("unterminated comment")? + 3;
                children.push(Node::Raw(r[..end].to_string()));
                self.at += end;
            } else if r.starts_with('<') {
                children.push(Node::Element(self.element()?));
            } else {
                let end = r.find('<').ok_or("unterminated element")?;
                children.push(Node::Raw(r[..end].to_string()));
                self.at += end;
            }
        }
    }
}

fn write_element(e: &Element, out: &mut String) {
    out.push('<');
    out.push_str(&e.name);
    for (k, v) in &e.attrs {
        out.push_str(&format!(" {k}=\"{v}\""));
    }
    if e.children.is_empty() {
        out.push_str("/>");
        return;
    }
    out.push('>');
    for c in &e.children {
        match c {
            Node::Element(c) => write_element(c, out),
            Node::Raw(t) => out.push_str(t),
        }
    }
    out.push_str(&format!("</{}>", e.name));
}

fn count(e: &Element) -> usize {
    1 + e
        .children
        .iter()
        .map(|c| match c {
            Node::Element(c) => count(c),
            Node::Raw(_) => 0,
        })
        .sum::<usize>()
}

fn nth_in<'a>(e: &'a Element, i: &mut usize) -> Option<&'a Element> {
    if *i == 0 {
        return Some(e);
    }
    *i -= 1;
    e.children.iter().find_map(|c| match c {
        Node::Element(c) => nth_in(c, i),
        Node::Raw(_) => None,
    })
}

fn nth_in_mut<'a>(e: &'a mut Element, i: &mut usize) -> Option<&'a mut Element> {
    if *i == 0 {
        return Some(e);
    }
    *i -= 1;
    for c in e.children.iter_mut() {
        if let Node::Element(c) = c {
            if let Some(found) = nth_in_mut(c, i) {
                return Some(found);
            }
        }
    }
    None
}

/// (index of the parent, child slot) of element `target`, searching the
/// subtree of `e`, whose own index is `here`.
fn locate_in(e: &Element, here: usize, target: usize) -> Option<(usize, usize)> {
    let mut next = here + 1;
    for (k, c) in e.children.iter().enumerate() {
        if let Node::Element(c) = c {
            if next == target {
                return Some((here, k));
            }
            if let Some(found) = locate_in(c, next, target) {
                return Some(found);
            }
            next += count(c);
        }
    }
    None
}

fn child_element(doc: &Doc, parent: usize, k: usize) -> &Element {
    match &doc.nth(parent).children[k] {
        Node::Element(e) => e,
        Node::Raw(_) => unreachable!("slots from locate hold elements"),
    }
}

/// The child slots of `e` that hold elements.
fn element_slots(e: &Element) -> Vec<usize> {
    (0..e.children.len())
        .filter(|&k| matches!(e.children[k], Node::Element(_)))
        .collect()
}

fn pick<T>(v: &[T], k: usize) -> Option<&T> {
    (!v.is_empty()).then(|| &v[k % v.len()])
}

/// `value` with its `k`-th whitespace-separated word replaced (a number
/// from [`VALUES`], or the word scaled by −1, 10, 1e-3 or 1e3 when `v`
/// is past the list and the word is a number).
fn replace_number(value: &str, k: usize, v: usize) -> String {
    let mut words: Vec<String> = value.split_whitespace().map(str::to_string).collect();
    if words.is_empty() {
        return VALUES[v % VALUES.len()].to_string();
    }
    let k = k % words.len();
    words[k] = match VALUES.get(v) {
        Some(s) => s.to_string(),
        None => match words[k].parse::<f64>() {
            Ok(x) => format!("{}", x * [-1.0, 10.0, 1e-3, 1e3][(v - VALUES.len()) % 4]),
            Err(_) => VALUES[0].to_string(),
        },
    };
    words.join(" ")
}
