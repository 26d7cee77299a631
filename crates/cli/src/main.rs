//! The `liftsim` binary: parses the command line, runs it, and turns any
//! error into one message on stderr and its exit code (2 for bad input;
//! never a panic).

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use liftsim::commands::{Cli, execute};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version are not errors.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = execute(cli, &mut out).and_then(|()| out.flush().map_err(Into::into));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", liftsim::error::one_line(&e));
            ExitCode::from(e.exit_code())
        }
    }
}
