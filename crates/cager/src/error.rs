//! One error type for the library: every variant says which input is at fault and why.

use std::path::PathBuf;

/// Errors of the cager library. Messages name the file, the line or element, and what was expected.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The operating system refused to read or write `path`.
    ///
    /// The OS error is part of the message and deliberately not also a `source()`: reporters
    /// that print the whole chain (anyhow's `{:#}`) would otherwise repeat it.
    #[error("{}: {error}", path.display())]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    /// A text file has a bad line (1-based `line`).
    #[error("{}:{line}: {msg}", path.display())]
    Parse {
        path: PathBuf,
        line: usize,
        msg: String,
    },
    /// A file is malformed as a whole (binary layout, counts, checksums, missing content).
    #[error("{}: {msg}", path.display())]
    File { path: PathBuf, msg: String },
    /// A `.cgz` file refused by the codec's checks ([`crate::codec::CodecError`] names the
    /// section and element; boxed to keep `Error` small).
    #[error("{}: {error}", path.display())]
    Cgz {
        path: PathBuf,
        error: Box<crate::codec::CodecError>,
    },
    /// A `.cager` file refused by the container's checks ([`crate::container::ContainerError`]
    /// names the section and element; boxed to keep `Error` small).
    #[error("{}: {error}", path.display())]
    Container {
        path: PathBuf,
        error: Box<crate::container::ContainerError>,
    },
    /// Input data is well-formed but unusable (e.g. an open cage, a degenerate face).
    #[error("{0}")]
    Invalid(String),
    /// A numerical failure that the input causes (e.g. a cage vertex that influences nothing).
    #[error("{0}")]
    Numerical(String),
    /// Cage coordinates that are not finite at mesh vertex (row of Φ) `vertex`: the cage is
    /// closed and oriented but degenerate. `what` names the coordinates and any context.
    #[error(
        "{what}: the cage gives non-finite coordinates at mesh vertex {vertex} (a degenerate cage)"
    )]
    DegenerateCage { what: String, vertex: usize },
    /// A generated cage refused by its checks: its measurements and every check it fails, so a
    /// caller can show the quality table or try other options.
    #[error(
        "the generated cage ({} vertices, offset {offset}) fails {} check(s): {}",
        .quality.vertices,
        .failures.len(),
        .failures.join("; ")
    )]
    CageRefused {
        /// The measurements of the cage that was built.
        quality: Box<crate::cage::CageQuality>,
        /// The offset asked for, as a fraction of the mesh's bounding-box diagonal.
        offset: f64,
        /// One line per failed check ([`crate::cage::CageQuality::failures`]).
        failures: Vec<String>,
    },
}

/// Result alias used throughout the library.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            error: source,
        }
    }
    /// A parse error at 1-based `line` of `path`.
    pub fn parse(path: impl Into<PathBuf>, line: usize, msg: impl Into<String>) -> Self {
        Error::Parse {
            path: path.into(),
            line,
            msg: msg.into(),
        }
    }
    /// The error with `what` (e.g. the cage and points files) prefixed to a message that names
    /// no file (`Invalid`, `Numerical`); errors that already name their file are returned as is.
    pub fn context(self, what: impl std::fmt::Display) -> Self {
        match self {
            Error::Invalid(m) => Error::Invalid(format!("{what}: {m}")),
            Error::Numerical(m) => Error::Numerical(format!("{what}: {m}")),
            Error::DegenerateCage { what: w, vertex } => Error::DegenerateCage {
                what: format!("{what}: {w}"),
                vertex,
            },
            e => e,
        }
    }
    /// A whole-file error on `path`.
    pub fn file(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        Error::File {
            path: path.into(),
            msg: msg.into(),
        }
    }
}
