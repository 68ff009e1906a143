//! `elektrail campaign`: a Monte Carlo landing-success campaign over a
//! scenario's sea states (the library: [`crate::campaign`]); parse, call,
//! print.

use std::path::PathBuf;

use crate::campaign::scenario::{Scenario, DEFAULT_LABEL, DEFAULT_SCENARIO};
use crate::campaign::{self, Options, Shard};
use crate::cli::verdict::{CliError, Verdict};
use crate::output::{self, say};
use crate::say;

#[derive(clap::Args, Debug)]
pub struct CampaignArgs {
    /// Scenario file (TOML); none = the built-in default (examples/scenarios/norway5.toml).
    pub scenario: Option<PathBuf>,
    /// Output directory (created; results appear only when the campaign is complete).
    #[arg(long, default_value = "campaign-out")]
    pub out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only shard K of N (chunks c with c mod N = K − 1); merge with `elektrail merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Continue an interrupted run in --out (samples already on disk are kept, none counted twice).
    #[arg(long)]
    pub resume: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print the machine-readable summary (JSON) on stdout: verdict, operability
    /// per operation with its Wilson 95 % interval, landings run, wall time,
    /// output directory; the report goes to stderr.
    #[arg(long)]
    pub json: bool,
    /// Print sample INDEX (a row's `index` in samples.csv) as a replay file
    /// on stdout instead of running the campaign: its seed and the inputs the
    /// campaign ran; `elektrail land --inputs FILE` (a landing row) or
    /// `elektrail launch --inputs FILE` (a take-off row) re-runs it, giving
    /// the row's result, first_failed and margins.
    #[arg(long, value_name = "INDEX", conflicts_with_all = ["json", "shard", "resume"])]
    pub sample_inputs: Option<u64>,
}

/// Largest scenario file [bytes]: 4 MiB, **assumed** (the shipped
/// scenarios are ≤ 10 kB; the text is recorded in campaign.json).
pub const MAX_SCENARIO_BYTES: u64 = 4 << 20;

/// Read the scenario text and its label.
pub fn load(path: Option<&std::path::Path>) -> Result<(String, String), CliError> {
    match path {
        None => Ok((DEFAULT_SCENARIO.to_string(), DEFAULT_LABEL.to_string())),
        Some(p) => {
            let text = crate::input::read_text(p, MAX_SCENARIO_BYTES, "a scenario file")?;
            Ok((text, p.display().to_string()))
        }
    }
}

/// The report's line on what the run computed: the landings (take-offs)
/// attempted, the samples not attempted (counted as failed), time and CPU
/// per sample, the samples resumed; or that `--resume` found nothing to run.
fn ran_line(r: &campaign::Report, what: &str, a: &CampaignArgs) -> String {
    if r.already_complete {
        return format!(
            "nothing to run: {} already held this {} complete ({} samples); results written again from its chunks",
            a.out.display(),
            if a.shard.is_some_and(|s| s.n > 1) { "shard" } else { "campaign" },
            r.shard_samples
        );
    }
    let secs = r.elapsed.as_secs_f64();
    let n = r.computed.max(1) as f64;
    format!(
        "ran {} {what}{} in {:.2} s ({:.0} samples/s on {} threads); CPU {:.2} s = {:.3} ms per sample ({:.0}/s per core): landings {:.3} ms, campaign overhead {:.3} ms{}",
        r.attempted(),
        if r.not_attempted > 0 {
            format!(
                " (and {} samples not attempted, counted as failed: the wind over the scenario's limit or the approach/take-off refused, see first_failed)",
                r.not_attempted
            )
        } else {
            String::new()
        },
        secs,
        r.computed as f64 / secs.max(1e-9),
        a.threads.unwrap_or_else(rayon::current_num_threads),
        r.cpu_s,
        1e3 * r.cpu_s / n,
        n / r.cpu_s.max(1e-9),
        1e3 * r.landing_cpu_s / n,
        1e3 * (r.cpu_s - r.landing_cpu_s) / n,
        if r.resumed > 0 {
            format!("; {} resumed from {}", r.resumed, a.out.display())
        } else {
            String::new()
        }
    )
}

pub fn run(a: &CampaignArgs) -> Result<Verdict, CliError> {
    if let Some(t) = a.threads {
        if !(1..=1024).contains(&t) {
            return Err(CliError::usage(format!(
                "--threads {t}: allowed 1 ..= 1024"
            )));
        }
    }
    if a.json {
        output::claim_stdout("--json")?;
    }
    let (text, label) = load(a.scenario.as_deref())?;
    // --resume: a table file the scenario names that is gone is taken from
    // the record of the campaign in --out (the same scenario text only)
    let recorded = match a.resume {
        true => campaign::store::Dir(a.out.clone())
            .read_meta()?
            .filter(|m| m.scenario_toml == text),
        false => None,
    };
    let scenario = match &recorded {
        Some(m) => Scenario::parse_resuming(&text, &label, &m.scenario_files),
        None => Scenario::parse(&text, &label),
    }
    .map_err(|e| e.to_string())?;
    for w in &scenario.warnings {
        eprintln!("warning: {w}");
    }
    let eval = campaign::offshore::OffshoreEvaluator::new(&scenario)?;
    let plan = campaign::Plan::new(&scenario);
    if let Some(i) = a.sample_inputs {
        output::claim_stdout("--sample-inputs")?;
        let v = eval.sample_replay(&plan, i).map_err(CliError::usage)?;
        if let Some(why) = v["not_attempted"].as_str() {
            eprintln!(
                "warning: the campaign did not run sample {i} ({why}); a replay runs it (or is refused as the campaign's was)"
            );
        }
        let text = serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?;
        output::emit_stdout("--sample-inputs", &format!("{text}\n"))?;
        return Ok(Verdict::pass(format!(
            "sample {i}: {} seed {}",
            v["operation"].as_str().unwrap_or("?"),
            v["seed"]
        )));
    }
    let shard = a.shard.unwrap_or(Shard::ALL);
    use crate::campaign::Operation;
    let what = match scenario.operations.as_slice() {
        [Operation::Landing] => "landings",
        [Operation::Takeoff] => "take-offs",
        _ => "landings and take-offs",
    };
    say!("scenario: {} ({label})", scenario.name);
    say!(
        "  {} conditions × {} samples = {} {what} in {} chunks of {}; master seed {}{}",
        plan.conditions.len(),
        plan.samples_per_condition,
        plan.n_samples(),
        plan.n_chunks(),
        plan.chunk_size,
        plan.master_seed,
        if shard.n > 1 {
            format!("; shard {}/{}", shard.k, shard.n)
        } else {
            String::new()
        }
    );
    let u = plan.unsimulated;
    if plan.has_occurrence
        && (u.outside_grid + u.below_min_probability + u.outside_model_range + u.invalid_fit) > 0.0
    {
        say!(
            "  occurrence not simulated (counted as not operable): outside the grid {:.4}, below min_probability {:.4}, outside the sea-state model's range {:.4}, invalid fit {:.1e}",
            u.outside_grid, u.below_min_probability, u.outside_model_range, u.invalid_fit
        );
    }
    let flagged: Vec<_> = plan
        .conditions
        .iter()
        .filter(|c| !c.validity.is_empty())
        .collect();
    if let Some(c) = flagged.first() {
        eprintln!(
            "warning: {} condition(s) outside the range the sea-state/platform model is recommended for: simulated and flagged in the summary (`validity_warning`); first: Hs {} m, Tp {} s: {}",
            flagged.len(),
            c.hs_m,
            c.tp_s,
            c.validity[0].message
        );
    }
    let opts = Options {
        out: a.out.clone(),
        threads: a.threads,
        shard,
        resume: a.resume,
        progress: !a.quiet,
        stop_after_chunks: None,
    };
    let resume_cmd = format!(
        "elektrail campaign {}--out {}{} --resume",
        a.scenario
            .as_ref()
            .map(|p| format!("{} ", p.display()))
            .unwrap_or_default(),
        a.out.display(),
        if shard.n > 1 {
            format!(" --shard {}/{}", shard.k, shard.n)
        } else {
            String::new()
        }
    );
    {
        let (out, plan) = (a.out.clone(), plan.clone());
        let cmd = resume_cmd.clone();
        output::set_interrupt_note(move || {
            let (done, total) = campaign::runner::progress_on_disk(&out, &plan, shard);
            format!("interrupted: {done} of {total} samples done (in complete chunks, kept in {}); continue with `{cmd}`", out.display())
        });
    }
    let r = campaign::run(&text, &scenario, &eval, &opts)?;
    say(&ran_line(&r, what, a));
    if let Some(s) = &r.summary {
        say(campaign::results::report(s).trim_end());
        say!(
            "results in {}: {}, manifest.json",
            a.out.display(),
            campaign::store::RESULT_FILES.join(", ")
        );
    }
    let text = if let Some(s) = &r.summary {
        // samples, and of them the landings (take-offs) attempted over the
        // whole campaign (resumed ones included): the sum of the sizing's n
        let attempted: u64 = s.conditions.iter().map(|c| c.sizing.attempted).sum();
        format!(
            "campaign complete: {} samples ({attempted} {what} attempted), results in {}",
            r.shard_samples,
            a.out.display()
        )
    } else if r.shard_complete {
        format!(
            "shard {}/{} complete in {}; merge all shards with `elektrail merge DIR... --out DIR`",
            shard.k,
            shard.n,
            a.out.display()
        )
    } else {
        format!("campaign stopped before completion; continue with `{resume_cmd}`")
    };
    say(&text);
    let v = Verdict::pass(text);
    if a.json {
        let threads = a.threads.unwrap_or_else(rayon::current_num_threads);
        let j = v.json(
            "campaign",
            campaign::results::json_report(
                &r,
                &scenario.name,
                &label,
                &a.out,
                threads,
                shard,
                &scenario.warnings,
            ),
        );
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(v)
}
