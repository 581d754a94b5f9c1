//! A contact as the command line gives it (`--contact EDGE:S[:MODEL[:MU]]`) and the models'
//! names.

use super::SceneError;

/// A contact before it is placed: where it came from (for messages), and what it says.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSpec {
    /// Where the contact came from: `contacts[1]` or `--contact 0:0.5`.
    pub origin: String,
    /// The edge.
    pub edge: usize,
    /// The edge parameter.
    pub s: f64,
    /// `Some(true)` frictional, `Some(false)` frictionless, `None` the default (frictional).
    pub frictional: Option<bool>,
    /// The contact's own coefficient.
    pub mu: Option<f64>,
}

/// Reads a model name: `frictional` or `frictionless`, or with `prefixes` any unique prefix of one.
pub fn parse_model(text: &str, prefixes: bool) -> Result<bool, String> {
    let names = [("frictional", true), ("frictionless", false)];
    if let Some(&(_, f)) = names.iter().find(|(n, _)| *n == text) {
        return Ok(f);
    }
    if prefixes && !text.is_empty() {
        let hits: Vec<_> = names.iter().filter(|(n, _)| n.starts_with(text)).collect();
        match hits.as_slice() {
            [(_, f)] => return Ok(*f),
            [_, _] => {
                return Err(format!(
                    "model '{text}' is ambiguous: frictional or frictionless"
                ))
            }
            _ => {}
        }
    }
    Err(format!(
        "unknown model '{text}' (frictional or frictionless)"
    ))
}

impl ContactSpec {
    /// Reads a `--contact EDGE:S[:MODEL[:MU]]` flag (MODEL `frictional` or `frictionless`, unique
    /// prefixes accepted; MU the contact's own coefficient).
    pub fn parse_flag(text: &str) -> Result<ContactSpec, SceneError> {
        let origin = format!("--contact {text}");
        let bad = |m: String| SceneError::new(origin.clone(), m);
        let parts: Vec<&str> = text.split(':').collect();
        if !(2..=4).contains(&parts.len()) {
            return Err(bad(
                "expected EDGE:S[:MODEL[:MU]], e.g. 0:0.5:frictionless".into()
            ));
        }
        let edge = parts[0].trim().parse::<usize>().map_err(|_| {
            bad(format!(
                "EDGE must be a whole number >= 0, got '{}'",
                parts[0]
            ))
        })?;
        let s = parts[1]
            .trim()
            .parse::<f64>()
            .map_err(|_| bad(format!("S must be a number, got '{}'", parts[1])))?;
        let frictional = match parts.get(2) {
            Some(m) => Some(parse_model(m.trim(), true).map_err(bad)?),
            None => None,
        };
        let mu = match parts.get(3) {
            Some(m) => Some(
                m.trim()
                    .parse::<f64>()
                    .map_err(|_| bad(format!("MU must be a number, got '{m}'")))?,
            ),
            None => None,
        };
        if frictional == Some(false) && mu.is_some() {
            return Err(bad("a frictionless contact takes no MU".into()));
        }
        Ok(ContactSpec {
            origin,
            edge,
            s,
            frictional,
            mu,
        })
    }
}
