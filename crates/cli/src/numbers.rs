//! [`Numbers`], the value type of every comma-separated number option
//! (`--xi 0.1,-0.2,0`, `--target x,y,z`, `--base-body MASS,...`): one parser
//! and one error message for all of them.

use std::ops::Deref;
use std::str::FromStr;

use serde::Deserialize;

/// A list of numbers: on the command line `1,-2.5,3e-3` (commas between
/// the entries, spaces around them allowed), in a TOML parameter file an
/// array `[1, -2.5, 3e-3]`. What the numbers mean (units, frame, length)
/// is the option's; this type only reads them.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(transparent)]
pub struct Numbers(pub Vec<f64>);

impl FromStr for Numbers {
    type Err = String;

    /// Parses `a,b,c`; an entry that is not a number is an error naming
    /// its position (0-based) and text.
    fn from_str(text: &str) -> Result<Self, String> {
        text.split(',')
            .enumerate()
            .map(|(k, x)| {
                x.trim()
                    .parse::<f64>()
                    .map_err(|e| format!("entry {k} ({:?}) is not a number: {e}", x.trim()))
            })
            .collect::<Result<_, _>>()
            .map(Numbers)
    }
}

impl Deref for Numbers {
    type Target = [f64];

    fn deref(&self) -> &[f64] {
        &self.0
    }
}

#[cfg(test)]
mod tests {
    use super::Numbers;

    #[test]
    fn comma_lists_parse_with_signs_exponents_and_spaces() {
        let cases: &[(&str, &[f64])] = &[
            ("1", &[1.0]),
            ("-0.5,2,3e-3", &[-0.5, 2.0, 3e-3]),
            (" 1 , -2 ", &[1.0, -2.0]),
            ("inf,NaN", &[f64::INFINITY, f64::NAN]),
        ];
        for (text, want) in cases {
            let got: Numbers = text.parse().unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!(got.len(), want.len(), "{text:?}");
            for (g, w) in got.iter().zip(want.iter()) {
                assert!(g == w || (g.is_nan() && w.is_nan()), "{text:?}: {g} vs {w}");
            }
        }
    }

    #[test]
    fn a_bad_entry_is_named_by_position_and_text() {
        let cases = [
            ("1,x,3", "entry 1 (\"x\")"),
            ("", "entry 0 (\"\")"),
            ("1,,2", "entry 1 (\"\")"),
            ("0.1;0.2", "entry 0 (\"0.1;0.2\")"),
        ];
        for (text, want) in cases {
            let e = text.parse::<Numbers>().expect_err(text);
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }
}
