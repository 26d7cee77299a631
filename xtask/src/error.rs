//! The one error type of the xtask crate.

use std::path::PathBuf;

/// Everything that can go wrong in an xtask.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read, written or renamed, or a program not
    /// started.
    #[error("{path}: {source}")]
    Io {
        /// The file, directory or program concerned.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A check log line is unreadable.
    #[error("{path}: {message}")]
    Record {
        /// The log file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A command-line argument is malformed.
    #[error("{0}")]
    Usage(String),
    /// A campaign (`sweep`, `merge`).
    #[error(transparent)]
    Campaign(#[from] liftsim_campaign::Error),
    /// A step of `slurm-e2e` failed.
    #[error("slurm-e2e: {step}: {message}")]
    Slurm {
        /// What it was doing.
        step: String,
        /// What went wrong (with the log to look at).
        message: String,
    },
    /// `cargo xtask tidy` could not read the workspace (its manifest or
    /// `cargo metadata`).
    #[error("{path}: {message}")]
    Tidy {
        /// The file concerned.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// `cargo xtask results` could not render a page: a broken marker, an
    /// unknown block, or a CSV without the record or column it needs.
    #[error("{path}: {message}")]
    Results {
        /// The page concerned.
        path: PathBuf,
        /// What went wrong (with the page's line).
        message: String,
    },
}

impl Error {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    /// A failed `slurm-e2e` step.
    pub fn slurm(step: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Slurm {
            step: step.into(),
            message: message.into(),
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
