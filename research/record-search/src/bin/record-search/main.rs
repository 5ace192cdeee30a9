//! `record-search`: the programs that ran the searches behind the records table, one subcommand
//! each, with one argument parser.
//!
//! ```text
//! cargo run --release -p record-search -- SUBCOMMAND ARGS...
//! record-search --help | record-search SUBCOMMAND --help
//! ```
//!
//! Every subcommand takes its positional arguments in the order the examples they replace did
//! (`N START ITERATIONS SEED [OUT]` for the annealers), and each former `key=value` pair is the
//! option `--key value` (or `--key=value`) of the same name and meaning; switches take `0` or
//! `1`. A start pattern (`START`, `--start`) is parsed by [`start::StartSpec`]. A program prints
//! one result line on standard output, its progress on standard error, and exits with status 1
//! and a message on an error (a bad start, an unreadable file, a parameter out of its range).

#![forbid(unsafe_code)]

mod anneal;
mod bound_anneal;
mod metropolis;
mod midline_fan;
mod minimax;
mod population;
mod schedule;
mod start;
mod symmetric;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// The searches behind edisc's records table (research, not part of the edisc tool).
#[derive(Debug, Parser)]
#[command(name = "record-search", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Threshold accepting on the off-line search's line table; writes the best pattern.
    Anneal(anneal::Args),
    /// Threshold accepting with the branch-and-bound engine's test, for large N.
    #[command(name = "bound_anneal")]
    BoundAnneal(bound_anneal::Args),
    /// Every point moved at once by a linear program over the lines near the maximum.
    Minimax(minimax::Args),
    /// Population annealing: Metropolis chains cooled together and resampled (small N).
    Population(population::Args),
    /// Plain Metropolis annealing over single-point Gaussian moves (small N).
    Metropolis(metropolis::Args),
    /// Threshold accepting over sets invariant under the half-turn or the quarter-turn.
    Symmetric(symmetric::Args),
    /// The fans of the points on a midline, and the shift along it that lowers the largest.
    #[command(name = "midline_fan")]
    MidlineFan(midline_fan::Args),
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Anneal(args) => anneal::run(args),
        Command::BoundAnneal(args) => bound_anneal::run(args),
        Command::Minimax(args) => minimax::run(args),
        Command::Population(args) => population::run(args),
        Command::Metropolis(args) => metropolis::run(args),
        Command::Symmetric(args) => symmetric::run(args),
        Command::MidlineFan(args) => midline_fan::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("record-search: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::{CommandFactory, Parser};

    #[test]
    fn the_parser_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn former_key_value_pairs_are_options_of_the_same_name() {
        let parse = |line: &str| Cli::try_parse_from(line.split_whitespace()).map(|c| c.command);
        // The N = 1024 basin-hopping cycle of docs/records.md, respelled.
        let c = parse(
            "record-search bound_anneal 1024 file:best.txt 20000 3100 a.txt --slack=0.05 \
             --stages=2 --reset=0 --step0=0.05 --step1=0.05 --aimed=0.95 --worst=0.8 \
             --band=0.01 --threads=1",
        )
        .unwrap();
        let super::Command::BoundAnneal(a) = c else {
            panic!("{c:?}")
        };
        assert_eq!(
            format!("{a:?}").matches("reset: Switch(false)").count(),
            1,
            "{a:?}"
        );
        let c = parse(
            "record-search minimax 1024 file:a.txt.last 80 b.txt --level 0.01 --one_sided 1 \
             --ipm_vars 0 --fo_vars 10 --fo_iters 2500 --threads 1",
        );
        assert!(c.is_ok(), "{c:?}");
        for bad in [
            "record-search anneal 16 jittered:x 100 1",
            "record-search anneal 16 nowhere 100 1",
            "record-search anneal 16 lattice:1,2,3 100 1",
            "record-search minimax 16 grid 10 --one_sided 2",
            "record-search anneal 16 grid 100 1 slack=0.1",
            "record-search symmetric 16 c3 100 1",
        ] {
            assert!(parse(bad).is_err(), "{bad}");
        }
    }
}
