//! The options of the threshold-accepting schedule that `anneal` and `bound_anneal` share
//! ([`record_search::AnnealParams`] and [`record_search::BoundAnnealParams`] have the same
//! fields for it), each with the defaults of the search it is given to.
//!
//! One macro writes the options struct for each parameter type: clap's `default_value_t` keeps
//! its rendered default in a static of the generated function, which a generic struct would
//! share between its instances.
use crate::start::Switch;
use record_search::{AnnealParams, BoundAnnealParams};

/// `$name`: the schedule's options with the defaults of `$params`, and `apply`, which sets them.
macro_rules! schedule_args {
    ($name:ident, $params:ident) => {
        /// The schedule's options, with the defaults of the search's parameters. A subcommand
        /// words the help of `--aimed` for its own aimed moves (`mut_arg`).
        #[derive(Debug, clap::Args)]
        pub struct $name {
            /// Stages of the schedule (`stages`).
            #[arg(long, default_value_t = $params::default().stages)]
            stages: u32,
            /// The first stage's slack, in units of 1/N (`slack_start`).
            #[arg(long, default_value_t = $params::default().slack_start)]
            slack: f64,
            /// The first stage's step, in units of 1/sqrt(N) (`step_start`).
            #[arg(long, default_value_t = $params::default().step_start)]
            step0: f64,
            /// The last stage's step, in units of 1/sqrt(N) (`step_end`).
            #[arg(long, default_value_t = $params::default().step_end)]
            step1: f64,
            /// The fraction of moves aimed at a line (`aimed_fraction`).
            #[arg(long, default_value_t = $params::default().aimed_fraction)]
            aimed: f64,
            /// New coordinates are multiples of 2^-bits (`grid_bits`).
            #[arg(long, default_value_t = $params::default().grid_bits)]
            bits: u32,
            /// 1: start every stage from the best pattern so far (`reset_to_best`).
            #[arg(long, value_name = "0|1")]
            #[arg(default_value_t = Switch($params::default().reset_to_best))]
            reset: Switch,
        }

        impl $name {
            /// `params` with the schedule given on the command line.
            pub fn apply(&self, params: $params) -> $params {
                $params {
                    stages: self.stages,
                    slack_start: self.slack,
                    step_start: self.step0,
                    step_end: self.step1,
                    aimed_fraction: self.aimed,
                    grid_bits: self.bits,
                    reset_to_best: self.reset.0,
                    ..params
                }
            }
        }
    };
}

schedule_args!(AnnealSchedule, AnnealParams);
schedule_args!(BoundAnnealSchedule, BoundAnnealParams);
