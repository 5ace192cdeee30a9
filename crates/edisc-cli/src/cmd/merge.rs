//! `edisc merge`: shard results read from files and combined by [`edisc::merge()`].

use super::Failure;
use std::path::PathBuf;

/// The arguments of `edisc merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The shard results (JSON files).
    #[arg(required = true)]
    shards: Vec<PathBuf>,
}

/// Runs `edisc merge`: the merged result's JSON.
pub fn run(args: &MergeArgs) -> Result<String, Failure> {
    let mut texts = Vec::new();
    for path in &args.shards {
        texts.push((path.display().to_string(), edisc::input::read_text(path)?));
    }
    Ok(edisc::certjson::to_text(&edisc::merge(&texts)?))
}
