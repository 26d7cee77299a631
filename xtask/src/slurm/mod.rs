//! `cargo xtask slurm-e2e`.

use std::path::PathBuf;

use crate::{Error, Result};

/// Options of `slurm-e2e`.
#[derive(Debug, Clone, clap::Args)]
pub struct SlurmArgs {
    /// Work directory [default: a fresh temporary directory].
    #[arg(long)]
    pub work: Option<PathBuf>,
    /// Keep the work directory.
    #[arg(long)]
    pub keep: bool,
}

/// Runs the end-to-end test.
pub fn run(_args: &SlurmArgs) -> Result<String> {
    Err(Error::slurm("setup", "not written yet"))
}
