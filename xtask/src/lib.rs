//! Project automation behind `cargo xtask` (after rust-analyzer's xtask):
//! `sweep` and `merge` (the campaign commands of `liftsim-campaign`, the
//! same as `liftsim sweep` and `liftsim merge`), [`slurm`] (the end-to-end
//! test of docs/campaigns.md's Slurm recipe on a one-node cluster),
//! [`validate`] (the generated validation report, `docs/validation.md`),
//! [`results`] (the generated tables of the results pages) and [`tidy`]
//! (the repository's structure and doc checks).

pub mod error;
pub mod results;
pub mod slurm;
pub mod tidy;
pub mod validate;

pub use error::{Error, Result};
