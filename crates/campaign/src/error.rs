//! The one error type of the campaign crate.

use std::path::PathBuf;

/// Everything that can go wrong in a campaign (campaign file, output
/// directory, records, reports). A single case that fails to run is not an
/// `Error`: it is recorded as failed and the campaign goes on.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read, written or renamed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory concerned.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The campaign file is not valid TOML or does not match the format.
    #[error("{path}: {message}")]
    CampaignParse {
        /// The campaign file.
        path: PathBuf,
        /// What the TOML parser said (field and value included).
        message: String,
    },
    /// The campaign file parses but a field holds a value outside what is
    /// allowed.
    #[error("{path}: field `{field}` = {value}: {allowed}")]
    CampaignInvalid {
        /// The campaign file.
        path: PathBuf,
        /// The TOML path of the field.
        field: String,
        /// The offending value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A command-line argument is malformed.
    #[error("{0}")]
    Usage(String),
    /// An output directory holds results that do not belong to this run.
    #[error("{path}: {message}")]
    OutputDir {
        /// The directory.
        path: PathBuf,
        /// What is wrong and what to do.
        message: String,
    },
    /// A stored case record is unreadable or inconsistent.
    #[error("{path}: {message}")]
    Record {
        /// The record file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A CSV report could not be written.
    #[error("{path}: {source}")]
    Csv {
        /// The report file.
        path: PathBuf,
        /// The CSV writer's error.
        source: csv::Error,
    },
    /// A plot could not be drawn.
    #[error("{path}: plot: {message}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// What plotters said.
        message: String,
    },
    /// The HTML report could not be built.
    #[error("report.html: {message}")]
    Report {
        /// What went wrong.
        message: String,
    },
    /// Writing a command's output failed.
    #[error("writing output: {0}")]
    Output(#[from] std::io::Error),
    /// The worker thread pool could not be built.
    #[error("thread pool: {0}")]
    ThreadPool(String),
}

impl Error {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
