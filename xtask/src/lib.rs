//! Project automation behind `cargo xtask` (after rust-analyzer's xtask):
//! sea-state campaigns ([`sweep`]) and the merge of their shards, the
//! generated validation report ([`validate`], `docs/validation.md`), and
//! the repository's structure and doc checks ([`tidy`]).

pub mod error;
pub mod sweep;
pub mod tidy;
pub mod validate;

pub use error::{Error, Result};
