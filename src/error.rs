//! The one error type of the project: every failure names the file, the line
//! (1-based, where there is one) and the offending value, so a user can find
//! and fix their input. Binaries print it and exit with status 1.

use std::fmt;
use std::path::Path;

/// An error with the place it happened.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// File the error is about (`<stdin>` for the generator's case file).
    pub file: String,
    /// 1-based line number in that file, when it has one.
    pub line: Option<usize>,
    /// What went wrong, with the offending value quoted.
    pub message: String,
    /// Set when the run stopped on a signal (its number): the binaries exit
    /// 128 + signal instead of 1.
    pub signal: Option<i32>,
}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An error at a known line of a file.
    pub fn at(file: impl Into<String>, line: usize, message: impl Into<String>) -> Self {
        Error {
            file: file.into(),
            line: Some(line),
            message: message.into(),
            signal: None,
        }
    }

    /// An error about a whole file (missing, unreadable, ...).
    pub fn file(file: impl Into<String>, message: impl Into<String>) -> Self {
        Error {
            file: file.into(),
            line: None,
            message: message.into(),
            signal: None,
        }
    }

    /// A TOML file's parse error (`text` the file's text, `name` for the
    /// message): at the line where the error starts, when it has one.
    pub fn toml(name: &str, text: &str, e: &toml::de::Error) -> Self {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
        let msg = e.message().to_string();
        match line {
            Some(l) => Error::at(name, l, msg),
            None => Error::file(name, msg),
        }
    }

    /// Wrap an I/O error about `path`.
    pub fn io(path: impl AsRef<Path>, err: std::io::Error) -> Self {
        Error::file(path.as_ref().display().to_string(), err.to_string())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{}: {}", self.file, l, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for Error {}
