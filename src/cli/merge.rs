//! `elektrail merge DIR... --out DIR`: the shard directories of one campaign
//! into the directory a single run writes (byte for byte); parse, call, print.

use std::path::PathBuf;

use crate::campaign;
use crate::cli::verdict::{CliError, Verdict};
use crate::output::{self, say};
use crate::say;

#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// Shard directories (each from `elektrail campaign --shard K/N`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Print the machine-readable summary (JSON) on stdout (as `campaign --json`);
    /// the report goes to stderr.
    #[arg(long)]
    pub json: bool,
    /// Accepted as `campaign --quiet` is (a merge draws no progress bar, so
    /// it changes nothing): the same flags work for both commands.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(a: &MergeArgs) -> Result<Verdict, CliError> {
    if a.json {
        output::claim_stdout("--json")?;
    }
    let t0 = std::time::Instant::now();
    // this build's evaluator of the recorded scenario: merge recomputes the
    // first row of every chunk with it (chunks of another build are refused)
    let meta = campaign::store::Dir(a.dirs[0].clone())
        .read_meta()?
        .ok_or_else(|| {
            format!(
                "merge: {} holds no campaign (no campaign.json)",
                a.dirs[0].display()
            )
        })?;
    let scenario = campaign::runner::recorded_scenario(&meta)?;
    let eval = campaign::offshore::OffshoreEvaluator::new(&scenario)?;
    let s = campaign::merge(&a.dirs, &a.out, &eval)?;
    say!(
        "merged {} shard directories: {} samples of `{}`",
        a.dirs.len(),
        s.samples,
        s.scenario
    );
    say(campaign::results::report(&s).trim_end());
    say!(
        "results in {}: {}, manifest.json",
        a.out.display(),
        campaign::store::RESULT_FILES.join(", ")
    );
    let v = Verdict::pass(format!(
        "merged: {} samples in {}",
        s.samples,
        a.out.display()
    ));
    if a.json {
        let mut j = campaign::results::json_summary(&s);
        j["shard_dirs"] = serde_json::json!(a.dirs);
        j["out"] = serde_json::json!(a.out);
        j["wall_time_s"] = serde_json::json!(t0.elapsed().as_secs_f64());
        let j = v.json("merge", j);
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(v)
}
