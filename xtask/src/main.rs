//! `cargo xtask`: project automation in Rust, after rust-analyzer's xtask.
//! Run with no argument for the list of tasks.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use xtask::sweep::{self, Shard, SweepOptions};
use xtask::validate;

const HELP: &str = "\
cargo xtask <TASK>

Tasks:
  sweep CAMPAIGN.toml [--out DIR] [--jobs N] [--shard I/N] [--resume]
        [--quiet] [--keep-timeseries] [--verbose]
        [--runner sim|process|synthetic] [--liftsim PATH]
              run a sea-state campaign (docs/campaigns.md)
  merge [--out DIR] DIR...
              join the output directories of a campaign's shards
  validate [--out FILE] [--keep-log FILE] [--from-log FILE]
              run the whole test suite and write docs/validation.md
              (every validation check, its tolerance and measured error)
  tidy        check module docs, dependency direction, docs/ARCHITECTURE.md's
              code map, docs without history, results pages' commands
  help        print this help

`cargo xtask <TASK> --help` for a task's options.
";

/// cargo xtask
#[derive(Debug, Parser)]
#[command(name = "cargo xtask", about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

/// Which case runner a sweep uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum RunnerKind {
    /// In-process: crate sim-runner called on the worker threads.
    Sim,
    /// The `liftsim` binary, one process per case-seed.
    Process,
    /// The synthetic stand-in (tests, performance of the machinery).
    Synthetic,
}

#[derive(Debug, Subcommand)]
enum Task {
    /// Run a sea-state campaign (docs/campaigns.md).
    Sweep {
        /// The campaign file.
        campaign: PathBuf,
        /// Output directory [default: out/campaigns/<campaign file stem>].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads [default: all cores].
        #[arg(long)]
        jobs: Option<usize>,
        /// Run only slice I (0-based) of N, e.g. `--shard 2/8`.
        #[arg(long, default_value = "0/1")]
        shard: Shard,
        /// Skip case-seeds already complete in the output directory.
        #[arg(long)]
        resume: bool,
        /// No progress bar and no summary.
        #[arg(long)]
        quiet: bool,
        /// Keep each run's full output under DIR/timeseries/<case-id>/.
        #[arg(long)]
        keep_timeseries: bool,
        /// Print wall time and peak memory at the end.
        #[arg(long)]
        verbose: bool,
        /// The case runner.
        #[arg(long, value_enum, default_value = "sim")]
        runner: RunnerKind,
        /// With `--runner synthetic`: busy-loop iterations per run (a CPU
        /// cost for measuring parallel scaling).
        #[arg(long, default_value_t = 0)]
        synthetic_spin: u64,
        /// With `--runner process`: the `liftsim` executable [default: $LIFTSIM, else next to
        /// this executable, else on the PATH].
        #[arg(long)]
        liftsim: Option<PathBuf>,
    },
    /// Join the output directories of a campaign's shards.
    Merge {
        /// Output directory [default: the first DIR].
        #[arg(long)]
        out: Option<PathBuf>,
        /// The shards' output directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// No summary.
        #[arg(long)]
        quiet: bool,
    },
    /// Run the test suite and write docs/validation.md from its checks.
    Validate {
        /// The document [default: docs/validation.md in the workspace].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Keep the check log (JSON lines) at this path.
        #[arg(long)]
        keep_log: Option<PathBuf>,
        /// Do not run the suite: render this saved log.
        #[arg(long, conflicts_with = "keep_log")]
        from_log: Option<PathBuf>,
    },
    /// Check the repository's structure and docs (xtask/src/tidy.rs).
    Tidy,
}

fn print_reports(dir: &std::path::Path, r: &sweep::reports::ReportSummary) {
    println!(
        "{} case-seed records ({} failed, {} missing) in {}",
        r.records,
        r.failed,
        r.missing,
        dir.display()
    );
    for f in &r.files {
        println!("  {}", dir.join(f).display());
    }
}

fn print_validation(out: &std::path::Path, o: &validate::ValidateOutcome) {
    let failed: Vec<&str> = o
        .checks
        .iter()
        .filter(|c| c.failed > 0)
        .map(|c| c.id.as_str())
        .collect();
    match o.suite_passed {
        Some(true) => println!("test suite passed"),
        Some(false) => println!("test suite FAILED"),
        None => {}
    }
    println!(
        "{} checks ({} evaluations), {} failed{}",
        o.checks.len(),
        o.checks.iter().map(|c| c.count).sum::<usize>(),
        failed.len(),
        if failed.is_empty() {
            String::new()
        } else {
            format!(": {}", failed.join(", "))
        }
    );
    if !o.not_evaluated.is_empty() {
        println!(
            "in the sources but not evaluated: {}",
            o.not_evaluated.join(", ")
        );
    }
    if o.written {
        println!("wrote {}", out.display());
    } else {
        println!("no check was logged: {} left as it was", out.display());
    }
}

fn run(task: Task) -> Result<ExitCode, xtask::Error> {
    match task {
        Task::Sweep {
            campaign,
            out,
            jobs,
            shard,
            resume,
            quiet,
            keep_timeseries,
            verbose,
            runner,
            synthetic_spin,
            liftsim,
        } => {
            let start = Instant::now();
            let stem = campaign
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "campaign".to_owned());
            let out = out.unwrap_or_else(|| PathBuf::from("out/campaigns").join(stem));
            let opts = SweepOptions {
                campaign: campaign.clone(),
                out: out.clone(),
                jobs,
                shard,
                resume,
                quiet,
                keep_timeseries,
            };
            let outcome = match runner {
                RunnerKind::Synthetic => {
                    let r = sweep::SyntheticRunner {
                        spin: synthetic_spin,
                        ..Default::default()
                    };
                    sweep::sweep(&opts, &r)?
                }
                RunnerKind::Sim => {
                    if cfg!(debug_assertions) && !quiet {
                        eprintln!(
                            "warning: this xtask is a debug build; the in-process simulator \
                             runs ~24x slower than in release. For real campaigns use \
                             `cargo run --release -p xtask -- sweep ...` (or target/release/xtask)."
                        );
                    }
                    let c = sweep::Campaign::load(&campaign)?;
                    let r = sweep::SimRunner::new(c.file.paths.seed.clone());
                    sweep::sweep(&opts, &r)?
                }
                RunnerKind::Process => {
                    let c = sweep::Campaign::load(&campaign)?;
                    let program = liftsim.unwrap_or_else(sweep::ProcessRunner::default_program);
                    let r = sweep::ProcessRunner::new(program, c.file.paths.seed.clone());
                    sweep::sweep(&opts, &r)?
                }
            };
            if !quiet {
                println!(
                    "shard {}/{}: {} case-seeds, {} run ({} failed), {} already complete",
                    shard.index,
                    shard.count,
                    outcome.shard_units,
                    outcome.ran,
                    outcome.failed_now,
                    outcome.skipped
                );
                print_reports(&out, &outcome.reports);
            }
            if verbose {
                let peak = sweep::memory::peak_rss_kib().map_or_else(
                    || "unknown".to_owned(),
                    |k| format!("{:.1} MiB", k as f64 / 1024.0),
                );
                eprintln!(
                    "wall time {:.2} s, peak memory (VmHWM) {peak}",
                    start.elapsed().as_secs_f64()
                );
            }
            Ok(if outcome.reports.failed > 0 {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
        Task::Merge { out, dirs, quiet } => {
            let out = match (out, dirs.first()) {
                (Some(o), _) => o,
                (None, Some(d)) => d.clone(),
                (None, None) => return Err(xtask::Error::Usage("merge: no directory".into())),
            };
            let m = sweep::merge(&out, &dirs)?;
            if !quiet {
                println!("copied {} records", m.copied);
                print_reports(&out, &m.reports);
            }
            Ok(if m.reports.failed > 0 || m.reports.missing > 0 {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
        Task::Validate {
            out,
            keep_log,
            from_log,
        } => {
            let root = validate::workspace_root();
            let out = out.unwrap_or_else(|| root.join("docs/validation.md"));
            let o = validate::validate(&validate::ValidateOptions {
                root,
                out: out.clone(),
                from_log,
                keep_log,
            })?;
            print_validation(&out, &o);
            Ok(if o.ok() {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Task::Tidy => {
            let failures = xtask::tidy::tidy(&validate::workspace_root())?;
            for f in &failures {
                println!("{f}");
            }
            if failures.is_empty() {
                println!("tidy: clean");
                Ok(ExitCode::SUCCESS)
            } else {
                println!("tidy: {} failures", failures.len());
                Ok(ExitCode::FAILURE)
            }
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None | Some("help" | "--help" | "-h") => {
            print!("{HELP}");
            return ExitCode::SUCCESS;
        }
        Some("sweep" | "merge" | "validate" | "tidy") => {}
        Some(other) => {
            eprintln!("error: unknown task `{other}`\n\n{HELP}");
            return ExitCode::from(2);
        }
    }
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match run(cli.task) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
