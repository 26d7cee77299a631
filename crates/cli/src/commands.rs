//! The `liftsim` command line: one module per subcommand, each with its
//! clap `Args` struct and a `run` function writing to a `Write`.

use std::io::Write;

use clap::{Parser, Subcommand};

use crate::Error;

pub mod campaign;
pub mod check;
pub mod dnv_splash;
pub mod modes;
pub mod rao;
pub mod realise;
pub mod run;
pub mod scenarios;
pub mod spectrum;
pub mod windows;

/// liftsim: offshore crane lifts in waves, with motion compensation.
#[derive(Debug, Parser)]
#[command(
    name = "liftsim",
    version,
    about = "liftsim: offshore crane lifts in waves, with motion compensation",
    long_about = "liftsim: offshore crane lifts in waves, with motion compensation.\n\n\
                  Without a command it runs the bundled reference comparison (the thesis's \
                  sea state 5 over-the-side lowering with none, wave-sync and blended \
                  control) and writes it under out/reference/."
)]
pub struct Cli {
    /// The subcommand; without one, the bundled reference comparison runs.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Runs a scenario and writes timeseries.csv, summary.json and plots/.
    Run(run::RunArgs),
    /// Validates a scenario file without running it and prints it resolved.
    Check(check::CheckArgs),
    /// Natural periods of the crane-wire-payload system at each wire
    /// length (vertical and pendulum), and the depth where the first
    /// vertical period meets the sea's peak period.
    Modes(modes::ModesArgs),
    /// Lists the bundled scenarios.
    Scenarios(scenarios::ScenariosArgs),
    /// Prints a wave spectrum S(omega) as CSV (omega_rad_s,s_m2s_rad).
    Spectrum(spectrum::SpectrumArgs),
    /// Prints a seeded wave elevation record at the origin as CSV
    /// (t_s,elevation_up_m); sample Hm0 and target Hs on stderr.
    Realise(realise::RealiseArgs),
    /// Prints a vessel's motion RAOs (liftsim convention) as CSV: at one
    /// frequency with --omega, else the whole curve; --point adds a hull
    /// point's upward motion; --info prints what was used to read the file
    /// and what the table covers.
    Rao(rao::RaoArgs),
    /// DNV-RP-H103 simplified splash-zone method for a scenario, beside the
    /// time-domain result of the same scenario.
    DnvSplash(dnv_splash::DnvSplashArgs),
    /// Weather windows and waiting time from a hindcast and a campaign's
    /// operability table (or a fixed Hs limit): workability per month,
    /// window counts, operation lengths with downtime.
    Windows(windows::WindowsArgs),
    /// Runs a sea-state campaign (docs/campaigns.md): cases.csv,
    /// stats.csv, operability.csv, plots/ and report.html; exit 1 when a
    /// case-seed failed (recorded, the others ran).
    Sweep(liftsim_campaign::command::SweepArgs),
    /// Joins the output directories of a campaign's shards into the files
    /// one sweep writes; exit 1 when a case-seed failed or is missing.
    Merge(liftsim_campaign::command::MergeArgs),
}

/// Prints what loading noted about a scenario (e.g. a `--set` replacing
/// another field, a generalized mode skipped by an RAO import) on stderr,
/// one `note:` line each.
pub fn print_notes(s: &liftsim_scenario::Scenario) {
    for note in &s.notes {
        eprintln!("note: {note}");
    }
    for import in &s.imports {
        for note in &import.provenance.notes {
            eprintln!("note: {}.rao_file: {note}", import.section);
        }
    }
}

/// Runs one parsed command line, writing its normal output to `out`.
pub fn execute(cli: Cli, out: &mut dyn Write) -> Result<(), Error> {
    match cli.command {
        None => run::reference(std::path::Path::new("out"), false, out),
        Some(command) => match command {
            Command::Run(a) => run::run(&a, out),
            Command::Check(a) => check::run(&a, out),
            Command::Modes(a) => modes::run(&a, out),
            Command::Scenarios(a) => scenarios::run(&a, out),
            Command::Spectrum(a) => spectrum::run(&a, out),
            Command::Realise(a) => realise::run(&a, out),
            Command::Rao(a) => rao::run(&a, out),
            Command::DnvSplash(a) => dnv_splash::run(&a, out),
            Command::Windows(a) => windows::run(&a, out),
            Command::Sweep(a) => campaign::sweep(&a, out),
            Command::Merge(a) => campaign::merge(&a, out),
        },
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// clap checks its definitions (conflicts, names) only in debug
    /// builds; this runs those checks in every build.
    #[test]
    fn the_command_line_definition_is_consistent() {
        super::Cli::command().debug_assert();
    }
}
