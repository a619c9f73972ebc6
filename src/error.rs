//! The one error type of the core. Every variant names what was wrong and the
//! offending value, so that the CLI, the C API and the FMU can pass the message
//! on unchanged.

use std::fmt;

/// Errors of the drins core. The core never panics on user input: bad
/// configuration, bad truth samples and bad fixes come back as one of these.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration field has an illegal value.
    InvalidConfig { field: String, reason: String },
    /// An input (truth sample, fix, reference velocity) is not usable.
    InvalidInput { field: String, reason: String },
    /// A non-finite number appeared in the navigation state at a tick.
    NonFinite { what: String, at_tick: u64 },
    /// A call made in the wrong order (e.g. time going backwards).
    Sequence { reason: String },
    /// A scenario or CSV file could not be read or parsed.
    Parse { source_name: String, reason: String },
    /// State bytes could not be decoded.
    State { reason: String },
}

impl Error {
    pub fn config(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidConfig {
            field: field.into(),
            reason: reason.into(),
        }
    }
    pub fn input(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidInput {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidConfig { field, reason } => {
                write!(f, "invalid config `{field}`: {reason}")
            }
            Error::InvalidInput { field, reason } => write!(f, "invalid input `{field}`: {reason}"),
            Error::NonFinite { what, at_tick } => write!(f, "non-finite {what} at tick {at_tick}"),
            Error::Sequence { reason } => write!(f, "call sequence: {reason}"),
            Error::Parse {
                source_name,
                reason,
            } => write!(f, "cannot parse {source_name}: {reason}"),
            Error::State { reason } => write!(f, "bad simulator state: {reason}"),
        }
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

/// A number for a message: as `{}` prints it where that is short, in
/// exponent form where it is not (`1e308`, not 309 digits; `1e-300`, not
/// 300 zeros).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (x, a) = (self.0, self.0.abs());
        if x.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
            write!(f, "{x:e}")
        } else {
            write!(f, "{x}")
        }
    }
}

/// Checks that `value` is finite, naming `field` otherwise.
pub fn finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!("must be finite, got {}", Num(value)),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::Num;

    #[test]
    fn numbers_in_messages_are_short() {
        for (x, want) in [
            (1e308, "1e308"),
            (-6e197, "-6e197"),
            (1e-300, "1e-300"),
            (12.5, "12.5"),
            (3600.0, "3600"),
            (0.0, "0"),
            (1e15, "1000000000000000"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Num(x).to_string(), want);
        }
    }
}
