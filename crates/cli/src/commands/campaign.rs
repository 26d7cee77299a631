//! `liftsim sweep` and `liftsim merge`: the campaign commands of
//! `liftsim-campaign` (the same as `cargo xtask sweep` and `merge`); a
//! campaign that ends with failed or missing case-seeds is
//! [`Error::Incomplete`] (exit 1).

use std::io::Write;

use liftsim_campaign::command::{self, MergeArgs, Outcome, SweepArgs};

use crate::Error;

fn check(o: Outcome) -> Result<(), Error> {
    match o {
        Outcome::Complete => Ok(()),
        Outcome::Incomplete { failed, missing } => Err(Error::Incomplete { failed, missing }),
    }
}

/// Runs `liftsim sweep`.
pub fn sweep(args: &SweepArgs, out: &mut dyn Write) -> Result<(), Error> {
    check(command::sweep(args, out)?)
}

/// Runs `liftsim merge`.
pub fn merge(args: &MergeArgs, out: &mut dyn Write) -> Result<(), Error> {
    check(command::merge(args, out)?)
}
