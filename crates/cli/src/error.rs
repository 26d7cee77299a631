//! The CLI's error type. Every crate's error enum is wrapped here with
//! `#[from]`, so `?` carries it up to `main`, which prints it to stderr on
//! one line ([`one_line`]) and exits with [`Error::exit_code`] (2; 1 when
//! the outputs of `liftsim windows` cannot be written or a campaign is
//! incomplete).

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong in a `liftsim` command.
#[derive(Debug, Error)]
pub enum Error {
    /// A command-line value outside its allowed range.
    #[error("argument --{arg}: {source}")]
    Argument {
        /// The argument's long name, without dashes.
        arg: String,
        /// What was wrong with it.
        #[source]
        source: liftsim_core::InvalidParameter,
    },
    /// A parameter outside its allowed range.
    #[error(transparent)]
    Invalid(#[from] liftsim_core::InvalidParameter),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// Writing to standard output failed.
    #[error("writing output: {0}")]
    Output(#[from] std::io::Error),
    /// The wave model rejected a parameter.
    #[error(transparent)]
    Waves(#[from] waves::Error),
    /// An RAO file or vessel-motion input is invalid.
    #[error(transparent)]
    Vessel(#[from] vessel_rao::Error),
    /// A crane geometry or joint value is invalid.
    #[error(transparent)]
    Crane(#[from] crane_kinematics::Error),
    /// A payload shape or hydrodynamic coefficient is invalid.
    #[error(transparent)]
    Hydro(#[from] hydro::Error),
    /// Building or running the engine failed.
    #[error(transparent)]
    Engine(#[from] sim_runner::Error),
    /// A scenario file (or `--set` override) is invalid.
    #[error(transparent)]
    Scenario(#[from] liftsim_scenario::ScenarioError),
    /// Writing a run's files failed.
    #[error(transparent)]
    Files(#[from] liftsim_output::Error),
    /// `liftsim windows`: a bad hindcast, limits table or option, or
    /// outputs that cannot be written.
    #[error(transparent)]
    Windows(#[from] weather_windows::Error),
    /// A campaign (`sweep`, `merge`): a bad campaign file, option or
    /// output directory.
    #[error(transparent)]
    Campaign(#[from] liftsim_campaign::Error),
    /// A campaign ran but some case-seeds failed (each recorded with its
    /// error in cases.csv) or, after a merge, have no record.
    #[error(
        "{failed} case-seeds failed and {missing} are missing (see the status and error \
         columns of cases.csv)"
    )]
    Incomplete {
        /// Failed case-seeds.
        failed: usize,
        /// Case-seeds without a record.
        missing: usize,
    },
    /// Rendering an output failed.
    #[error("rendering {what}: {message}")]
    Render {
        /// The output concerned.
        what: String,
        /// What went wrong.
        message: String,
    },
}

impl Error {
    /// The process's exit code for this error: 2 (bad input or options),
    /// except where the library decides (`liftsim windows`: 1 when its
    /// outputs cannot be written).
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Windows(e) => u8::try_from(e.exit_code()).unwrap_or(2),
            Error::Incomplete { .. } => 1,
            _ => 2,
        }
    }

    /// Attaches the name of the CLI argument an `InvalidParameter` came from.
    pub fn argument(arg: &str, source: liftsim_core::InvalidParameter) -> Self {
        Self::Argument {
            arg: arg.to_string(),
            source,
        }
    }
}

/// An error and its sources on one line, as `liftsim` prints it after
/// `error: `: each source's text is appended after `: ` unless the text
/// so far holds it already.
pub fn one_line(e: &dyn std::error::Error) -> String {
    let mut msg = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let s_text = s.to_string();
        if !msg.contains(&s_text) {
            msg.push_str(&format!(": {s_text}"));
        }
        source = s.source();
    }
    msg
}
