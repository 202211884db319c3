//! `swingsim`: the command-line edge of the simulator, one module per command. Errors are
//! reported here, once, in one line; exit code 2 means bad input, 1 a failure during the run.

use clap::Parser;
use clap::error::ErrorKind;
use std::process::ExitCode;

/// `println!` for the results: a closed pipe or a full disk on stdout ends the run with one
/// line and exit code 1 instead of a panic (every file has been committed by then).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout().lock(), $($arg)*) {
            $crate::stdout_failed(e)
        }
    }};
}

mod args;
mod ball;
mod club;
mod compare;
mod design;
mod execute;
mod fit;
mod flight;
mod optimize;
mod output;
mod report;
mod shaft;
mod simulate;
mod sweep;

use args::{Cli, Command};
use runtime::command::{Failure, one_line, visible};

fn stdout_failed(e: std::io::Error) -> ! {
    eprintln!("error: cannot write the results to stdout: {e}");
    std::process::exit(1)
}

fn main() -> ExitCode {
    output::clean_up_on_interrupt();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version (and the help shown for a bare `swingsim`) print as clap has them.
        Err(e)
            if !e.use_stderr()
                || e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand =>
        {
            e.exit()
        }
        Err(e) => {
            eprintln!("error: {}", visible(&usage_error(&e)));
            return ExitCode::from(2);
        }
    };
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", visible(failure.message()));
            ExitCode::from(if failure.is_input() { 2 } else { 1 })
        }
    }
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Ball(args) => ball::run(args),
        Command::Flight(args) => flight::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Optimize(args) => optimize::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Design(args) => design::run(args),
        Command::Fit(args) => fit::run(args),
        Command::Shaft(args) => shaft::run(args),
        Command::Sweep(args) => sweep::run(args),
    }
}

/// A command-line usage error as one line, like every other error: clap's message and tips
/// without the usage synopsis and the pointer to `--help` that it appends.
fn usage_error(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let kept: Vec<&str> = text
        .split("\n\n")
        .take_while(|p| !p.starts_with("Usage:") && !p.starts_with("For more information"))
        .collect();
    one_line(kept.join("; ").trim_start_matches("error:"))
}
