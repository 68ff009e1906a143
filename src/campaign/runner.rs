//! Running a campaign (or one shard of it): rayon over the pending chunks
//! (and over the samples inside a chunk), a progress bar, chunk files
//! written whole, resume (the chunks present checked by recomputing their
//! first rows, `check_adopted`), and the final results when every chunk
//! is there.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::evaluator::Evaluator;
use super::plan::Plan;
use super::record::{header, Record};
use super::scenario::Scenario;
use super::store::{is_chunk_name, write_atomic, Dir, Meta, FORMAT};
use crate::cli::verdict::CliError;

/// Shard `k` of `n` (1-based): the chunks `c` with `c % n == k − 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: u64,
    pub n: u64,
}

impl Shard {
    pub const ALL: Shard = Shard { k: 1, n: 1 };
    /// Whether chunk `c` is this shard's.
    pub fn owns(&self, c: u64) -> bool {
        c % self.n == self.k - 1
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let err = || format!("--shard `{s}`: expected K/N with 1 <= K <= N <= 100000, e.g. 2/4");
        let (k, n) = s.split_once('/').ok_or_else(err)?;
        let (k, n): (u64, u64) = (
            k.trim().parse().map_err(|_| err())?,
            n.trim().parse().map_err(|_| err())?,
        );
        if k == 0 || n == 0 || k > n || n > 100_000 {
            return Err(err());
        }
        Ok(Shard { k, n })
    }
}

/// How to run.
#[derive(Debug, Clone)]
pub struct Options {
    pub out: PathBuf,
    /// Worker threads (None = rayon's default: one per core).
    pub threads: Option<usize>,
    pub shard: Shard,
    pub resume: bool,
    /// Draw a progress bar (on a terminal only).
    pub progress: bool,
    /// Stop after this many newly computed chunks, as if interrupted
    /// (for tests and time-boxed runs; the directory is left resumable).
    pub stop_after_chunks: Option<u64>,
}

/// What a run did.
#[derive(Debug, Clone)]
pub struct Report {
    /// Samples computed by this run (attempted or not).
    pub computed: u64,
    /// Of `computed`, the samples judged failed without a landing (or
    /// take-off) attempted ([`Evaluator::attempted`]).
    pub not_attempted: u64,
    /// Samples already on disk (resumed).
    pub resumed: u64,
    /// Samples of this shard.
    pub shard_samples: u64,
    pub elapsed: Duration,
    /// CPU time of the process when the run ended (every thread, start-up
    /// included) [s] ([`super::cpu::process_s`]).
    pub cpu_s: f64,
    /// CPU time spent inside [`Evaluator::evaluate`], summed over threads [s]:
    /// the landings' (or take-offs') own cost; `cpu_s − landing_cpu_s` is
    /// the campaign's overhead.
    pub landing_cpu_s: f64,
    /// The results were written (all chunks present, unsharded run).
    pub finished: bool,
    /// This shard's chunks are all present.
    pub shard_complete: bool,
    /// The results, when written.
    pub summary: Option<super::results::Summary>,
    /// `--resume` found the campaign (or this shard) already complete:
    /// nothing was computed, the results were written again from the chunks.
    pub already_complete: bool,
}

impl Report {
    /// Landings (or take-offs) attempted by this run.
    pub fn attempted(&self) -> u64 {
        self.computed - self.not_attempted
    }
}

/// Samples of `shard` present in complete chunk files in `dir` and the
/// shard's samples: the progress a `--resume` continues from (read from
/// the directory listing, so it can be called at any moment, e.g. by the
/// signal handler's note).
pub fn progress_on_disk(dir: &Path, plan: &Plan, shard: Shard) -> (u64, u64) {
    let size = |c: u64| {
        let r = plan.chunk_range(c);
        r.end - r.start
    };
    let total = (0..plan.n_chunks())
        .filter(|&c| shard.owns(c))
        .map(size)
        .sum();
    let done = std::fs::read_dir(Dir(dir.to_path_buf()).chunks())
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            let c: u64 = n.strip_suffix(".csv")?.parse().ok()?;
            (is_chunk_name(&n) && c < plan.n_chunks() && shard.owns(c)).then(|| size(c))
        })
        .sum();
    (done, total)
}

/// The counters of a run, shared by its threads.
#[derive(Default)]
struct Counters {
    computed: AtomicU64,
    not_attempted: AtomicU64,
    /// CPU time inside the evaluator [ns].
    landing_ns: AtomicU64,
}

/// CPU-time figures of a run (`--json`'s `cpu`): process CPU, the
/// landings' share, the overhead, per landing, and landings per CPU-second
/// (= per core, whatever the load of the machine); the per-sample figures
/// are null when nothing was computed.
pub fn cpu_figures(r: &Report) -> serde_json::Value {
    let n = r.computed as f64;
    let per = |x: f64| (r.computed > 0).then(|| x / n);
    serde_json::json!({
        "process_s": r.cpu_s,
        "landings_s": r.landing_cpu_s,
        "overhead_s": r.cpu_s - r.landing_cpu_s,
        "ms_per_landing": per(1e3 * r.cpu_s),
        "landing_ms_per_landing": per(1e3 * r.landing_cpu_s),
        "overhead_ms_per_landing": per(1e3 * (r.cpu_s - r.landing_cpu_s)),
        "landings_per_cpu_s": (r.computed > 0).then(|| n / r.cpu_s.max(1e-9)),
    })
}

/// The meta of a scenario + plan + evaluator.
pub fn meta_for(text: &str, plan: &Plan, eval: &dyn Evaluator, shard: Shard) -> Meta {
    Meta {
        format: FORMAT,
        elektrail_version: env!("CARGO_PKG_VERSION").to_string(),
        scenario_toml: text.to_string(),
        scenario_files: Default::default(),
        n_conditions: plan.conditions.len() as u64,
        n_samples: plan.n_samples(),
        chunk_size: plan.chunk_size,
        n_chunks: plan.n_chunks(),
        criteria: eval.criteria(),
        rail_criterion: eval.rail_criterion(),
        fixed_ground_stop_m: eval.fixed_ground_stop_m(),
        shard_k: shard.k,
        shard_n: shard.n,
    }
}

/// What an earlier run left in a campaign directory: chunks of its shard
/// present (`done` of `mine`), and whether it finished (the results' or the
/// shard's completion mark is there).
struct Earlier {
    done: u64,
    mine: u64,
    finished: bool,
}

fn earlier(dir: &Dir, old: &Meta) -> Earlier {
    let shard = Shard {
        k: old.shard_k.max(1),
        n: old.shard_n.max(1),
    };
    let (mut done, mut mine) = (0, 0);
    for c in (0..old.n_chunks).filter(|&c| shard.owns(c)) {
        mine += 1;
        done += dir.has_chunk(c) as u64;
    }
    let finished = dir.manifest().exists() || dir.shard_done(shard.k, shard.n).is_file();
    Earlier {
        done,
        mine,
        finished,
    }
}

/// The scenario recorded in a campaign's meta (its text and files).
pub fn recorded_scenario(meta: &Meta) -> Result<Scenario, CliError> {
    Scenario::parse_recorded(
        &meta.scenario_toml,
        "campaign.json scenario",
        &meta.scenario_files,
    )
    .map_err(|e| CliError::usage(e.to_string()))
}

/// The scenario name in a campaign's meta (`?` when it does not parse).
fn scenario_name(meta: &Meta) -> String {
    Scenario::parse_recorded(
        &meta.scenario_toml,
        "campaign.json scenario",
        &meta.scenario_files,
    )
    .map(|s| format!("`{}`", s.name))
    .unwrap_or_else(|_| "?".into())
}

/// Create the `--out` directory (and its `chunks/`): an existing file there
/// is a usage error (exit 2), a directory that cannot be created an I/O
/// error (exit 3).
fn make_out_dir(dir: &Dir) -> Result<(), CliError> {
    match std::fs::metadata(&dir.0) {
        Ok(m) if !m.is_dir() => {
            return Err(CliError::usage(format!(
                "--out {}: is a file, not a directory; give a directory (created if missing)",
                dir.0.display()
            )))
        }
        _ => {}
    }
    std::fs::create_dir_all(dir.chunks()).map_err(|e| {
        CliError::io(format!(
            "--out {}: cannot create {}: {e}",
            dir.0.display(),
            dir.chunks().display()
        ))
    })
}

/// Refuse to overwrite the unfinished run `old` in `dir` (chunks present,
/// neither results nor the shard's completion mark): with "pass --resume"
/// when it is the campaign `meta` about to run, otherwise naming its
/// scenario and progress and what to do.
fn refuse_unfinished(dir: &Dir, old: &Meta, meta: Option<&Meta>) -> Result<(), CliError> {
    let e = earlier(dir, old);
    if e.finished || e.done == 0 {
        return Ok(());
    }
    let (done, mine) = (e.done, e.mine);
    let shard = if old.shard_n > 1 {
        format!(", shard {}/{}", old.shard_k, old.shard_n)
    } else {
        String::new()
    };
    Err(if meta == Some(old) {
        format!(
            "{} holds an unfinished run of this campaign ({done} of {mine} chunks): pass --resume to continue it, or remove the directory",
            dir.0.display()
        )
    } else {
        format!(
            "{} holds an unfinished run of another campaign (scenario {}{shard}: {done} of {mine} chunks done): refused, its chunks would be lost; use another --out, or remove the directory to discard that run",
            dir.0.display(),
            scenario_name(old)
        )
    }
    .into())
}

/// Refuse a directory without `campaign.json` that holds a campaign's files
/// ([`Dir::campaign_like_files`]): not this program's directory (its files
/// would be deleted), or one whose `campaign.json` was removed (its chunks
/// cannot be checked to be the campaign's: a `--resume` would adopt them).
fn refuse_foreign(dir: &Dir, resume: bool) -> Result<(), CliError> {
    let found = dir.campaign_like_files();
    if found.is_empty() {
        return Ok(());
    }
    let shown = match found.len() {
        n if n > 3 => format!("{}, … ({n} files)", found[..3].join(", ")),
        _ => found.join(", "),
    };
    let d = dir.0.display();
    Err(CliError::usage(if resume {
        format!(
            "--resume: {d} has no campaign.json but holds {shown}: its chunks cannot be checked to be this campaign's, so they are not adopted; remove {d} (or its chunks/ and result files) to start afresh, or use another --out"
        )
    } else {
        format!(
            "{d} has no campaign.json but holds {shown}: not a campaign directory (or its campaign.json was removed); refused, so as not to delete these files: use another --out, or remove them"
        )
    }))
}

/// Say (stderr) that the finished run `old` in `dir`, of another campaign
/// than `meta`, is being replaced: its results are lost (they can be
/// computed again, but that costs the run's time).
fn note_replaced(dir: &Dir, old: &Meta, meta: &Meta) {
    if old.same_campaign(meta) || !earlier(dir, old).finished {
        return;
    }
    let shard = if old.shard_n > 1 {
        format!(" (shard {}/{})", old.shard_k, old.shard_n)
    } else {
        String::new()
    };
    eprintln!(
        "replacing the finished campaign {}{shard} ({} samples) in {}",
        scenario_name(old),
        old.n_samples,
        dir.0.display()
    );
}

/// Prepare `opts.out` for running `meta`: check or start it, remove what could
/// look complete. An unfinished earlier run (chunks present, not finished)
/// is never overwritten without `--resume`: of the same campaign it is
/// refused with "pass --resume", of another campaign with "use another --out
/// or remove the directory"; a finished run is replaced (of another
/// campaign, saying so). A directory without `campaign.json` that holds a
/// campaign's files is refused ([`refuse_foreign`]), with or without
/// `--resume`. On `--resume` of the same campaign, `check` (the check of the
/// chunks present, [`check_adopted`]) runs before anything is removed, so a
/// refused directory keeps its results.
fn prepare(
    dir: &Dir,
    meta: &Meta,
    resume: bool,
    check: &dyn Fn() -> Result<(), CliError>,
) -> Result<(), CliError> {
    make_out_dir(dir)?;
    match dir.read_meta()? {
        Some(old) if resume => {
            if old != *meta {
                return Err(format!(
                    "--resume: {} holds a different campaign (scenario, its RAO file, elektrail version, criteria or shard differ); use another --out",
                    dir.0.display()
                ).into());
            }
            check()?;
            dir.clear(false)?;
        }
        Some(old) => {
            refuse_unfinished(dir, &old, Some(meta))?;
            note_replaced(dir, &old, meta);
            dir.clear(true)?;
        }
        None => {
            refuse_foreign(dir, resume)?;
            dir.clear(true)?;
        }
    }
    let json = serde_json::to_string_pretty(meta).map_err(|e| e.to_string())? + "\n";
    write_atomic(&dir.meta(), json.as_bytes())
}

/// Evaluate sample `i` of `plan` with `eval` and format its row (no
/// newline): the one code path that writes a chunk's rows and that
/// [`check_adopted`] repeats. Adds the evaluator's CPU time [ns] and the
/// sample to `n`.
fn sample_row(
    plan: &Plan,
    eval: &dyn Evaluator,
    i: u64,
    criteria: &[String],
    n: &Counters,
) -> Result<String, CliError> {
    let cond = plan.condition_of(i);
    let s = plan.sample(i);
    let t0 = super::cpu::thread_s();
    let o = eval.evaluate(cond, &s);
    n.landing_ns.fetch_add(
        ((super::cpu::thread_s() - t0).max(0.0) * 1e9) as u64,
        Ordering::Relaxed,
    );
    let o = o.map_err(|e| {
        CliError::failed(format!(
            "sample {i} (condition {}: {} Hs {} m Tp {} s, seed {}): {e}",
            cond.id,
            cond.operation.name(),
            cond.hs_m,
            cond.tp_s,
            s.seed
        ))
    })?;
    if o.margins.len() != criteria.len() {
        return Err(format!(
            "sample {i}: {} margins for {} criteria",
            o.margins.len(),
            criteria.len()
        )
        .into());
    }
    n.computed.fetch_add(1, Ordering::Relaxed);
    if !eval.attempted(&o) {
        n.not_attempted.fetch_add(1, Ordering::Relaxed);
    }
    Ok(Record::new(cond, &s, &o).to_line())
}

/// Compute one chunk's CSV text.
fn compute_chunk(
    plan: &Plan,
    eval: &dyn Evaluator,
    c: u64,
    criteria: &[String],
    bar: &indicatif::ProgressBar,
    n: &Counters,
) -> Result<String, CliError> {
    let rows: Vec<String> = plan
        .chunk_range(c)
        .into_par_iter()
        .map(|i| {
            let row = sample_row(plan, eval, i, criteria, n)?;
            bar.inc(1);
            Ok(row)
        })
        .collect::<Result<_, CliError>>()?;
    let mut out = header(criteria);
    out.push('\n');
    for r in rows {
        out.push_str(&r);
        out.push('\n');
    }
    Ok(out)
}

/// Check chunk `c` of `meta` in `dir`, written by an earlier process,
/// before it is adopted: its header must be the campaign's and its first
/// row byte for byte the row this build's `eval` computes for that sample
/// ([`sample_row`], one landing or take-off). A chunk of an older build
/// (other physics, same `elektrail_version`) or of another campaign with
/// the same master seed (another scenario's conditions or wind) is refused
/// (exit 2), naming the chunk, the sample and the first differing column.
/// Rows after the first are checked by the finalise only for their index
/// and seed ([`super::results::read_records`]).
fn check_chunk(
    dir: &Dir,
    meta: &Meta,
    plan: &Plan,
    eval: &dyn Evaluator,
    c: u64,
) -> Result<(), CliError> {
    let p = dir.chunk(c);
    let refuse = |what: String| {
        CliError::usage(format!(
            "{}: {what}: computed by another build or another campaign: remove {} (or that chunk) and run again",
            p.display(),
            dir.0.display()
        ))
    };
    let text = dir.read_chunk(meta, c).map_err(CliError::usage)?;
    let head = header(&meta.criteria);
    let mut lines = text.lines();
    if lines.next() != Some(head.as_str()) {
        return Err(refuse("header differs from the campaign's".into()));
    }
    let i = plan.chunk_range(c).start;
    let stored = lines.next().unwrap_or("");
    let computed = sample_row(plan, eval, i, &meta.criteria, &Counters::default())?;
    if stored == computed {
        return Ok(());
    }
    let (a, b): (Vec<&str>, Vec<&str>) =
        (stored.split(',').collect(), computed.split(',').collect());
    let k = (0..a.len().max(b.len()))
        .find(|&k| a.get(k) != b.get(k))
        .unwrap_or(0);
    let col = head.split(',').nth(k).unwrap_or("(extra column)");
    Err(refuse(format!(
        "sample {i}, column {col}: stored `{}`, this build computes `{}`",
        a.get(k).unwrap_or(&""),
        b.get(k).unwrap_or(&"")
    )))
}

/// [`check_chunk`] for each of `chunks`, chunk `c` in the directory
/// `dir_of(c)` (in parallel; the error of the first bad chunk in `chunks`).
fn check_adopted(
    dir_of: impl Fn(u64) -> Dir + Sync,
    meta: &Meta,
    plan: &Plan,
    eval: &dyn Evaluator,
    chunks: &[u64],
) -> Result<(), CliError> {
    let res: Vec<Result<(), CliError>> = chunks
        .par_iter()
        .map(|&c| check_chunk(&dir_of(c), meta, plan, eval, c))
        .collect();
    res.into_iter().collect()
}

/// Run (a shard of) the campaign of `scenario` (its text `text`) with `eval`.
/// An unsharded run that completes writes the results
/// ([`super::results::finalise`]).
pub fn run(
    text: &str,
    scenario: &Scenario,
    eval: &dyn Evaluator,
    opts: &Options,
) -> Result<Report, CliError> {
    let t0 = Instant::now();
    let plan = Plan::new(scenario);
    if plan.conditions.is_empty() {
        return Err("the scenario has no sea state to simulate (all cells below min_probability or outside the model range)".into());
    }
    let meta = Meta {
        scenario_files: scenario.files(),
        ..meta_for(text, &plan, eval, opts.shard)
    };
    let dir = Dir(opts.out.clone());
    // complete before: results (unsharded) or the shard's mark; prepare
    // checks that it is this campaign
    let already_complete = opts.resume
        && if opts.shard.n == 1 {
            dir.manifest().is_file()
        } else {
            dir.shard_done(opts.shard.k, opts.shard.n).is_file()
        };
    let pool = opts
        .threads
        .map(|n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| CliError::from(format!("--threads {n}: {e}")))
        })
        .transpose()?;
    let in_pool = |f: &(dyn Fn() -> Result<(), CliError> + Sync)| match &pool {
        None => f(),
        Some(p) => p.install(f),
    };
    let mine: Vec<u64> = (0..plan.n_chunks())
        .filter(|&c| opts.shard.owns(c))
        .collect();
    // chunks of an earlier process (--resume): their first rows recomputed
    let present: Vec<u64> = mine.iter().copied().filter(|&c| dir.has_chunk(c)).collect();
    prepare(&dir, &meta, opts.resume, &|| {
        in_pool(&|| check_adopted(|_| Dir(dir.0.clone()), &meta, &plan, eval, &present))
    })?;
    let shard_samples: u64 = mine
        .iter()
        .map(|&c| plan.chunk_range(c).end - plan.chunk_range(c).start)
        .sum();
    let mut pending: Vec<u64> = mine
        .iter()
        .copied()
        .filter(|&c| !dir.has_chunk(c))
        .collect();
    let resumed = shard_samples
        - pending
            .iter()
            .map(|&c| plan.chunk_range(c).end - plan.chunk_range(c).start)
            .sum::<u64>();
    if let Some(m) = opts.stop_after_chunks {
        pending.truncate(m as usize);
    }
    let todo: u64 = pending
        .iter()
        .map(|&c| plan.chunk_range(c).end - plan.chunk_range(c).start)
        .sum();
    let bar = if opts.progress {
        let b = indicatif::ProgressBar::with_draw_target(
            Some(todo),
            indicatif::ProgressDrawTarget::stderr(),
        );
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} landings  {per_sec}  ETA {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let counters = Counters::default();
    let criteria = meta.criteria.clone();
    let work = || -> Result<(), CliError> {
        pending.par_iter().try_for_each(|&c| {
            let csv = compute_chunk(&plan, eval, c, &criteria, &bar, &counters)?;
            write_atomic(&dir.chunk(c), csv.as_bytes())
        })
    };
    let res = in_pool(&work);
    bar.finish_and_clear();
    res?;
    let shard_complete = mine.iter().all(|&c| dir.has_chunk(c));
    let mut finished = false;
    let mut summary = None;
    if shard_complete {
        if opts.shard.n == 1 {
            summary = Some(super::results::finalise(&dir.0)?);
            finished = true;
        } else {
            let done = format!(
                "{{\"shard_k\": {}, \"shard_n\": {}, \"samples\": {shard_samples}}}\n",
                opts.shard.k, opts.shard.n
            );
            write_atomic(&dir.shard_done(opts.shard.k, opts.shard.n), done.as_bytes())?;
        }
    }
    Ok(Report {
        computed: counters.computed.load(Ordering::Relaxed),
        not_attempted: counters.not_attempted.load(Ordering::Relaxed),
        resumed,
        shard_samples,
        elapsed: t0.elapsed(),
        cpu_s: super::cpu::process_s(),
        landing_cpu_s: counters.landing_ns.load(Ordering::Relaxed) as f64 * 1e-9,
        finished,
        shard_complete,
        summary,
        already_complete,
    })
}

/// Merge the shard directories `dirs` into `out`: check they are the shards
/// 1..N of one campaign, each complete, and that the first row of every
/// chunk is the one `eval` (this build's evaluator of the recorded
/// scenario, built by `elektrail merge` from the first shard's
/// `campaign.json`) computes (`check_chunk`), then write
/// exactly the directory a single run would have written.
pub fn merge(
    dirs: &[PathBuf],
    out: &Path,
    eval: &dyn Evaluator,
) -> Result<super::results::Summary, CliError> {
    if dirs.is_empty() {
        return Err("merge: give at least one shard directory".into());
    }
    let out_c = out.canonicalize().ok();
    let mut metas = Vec::new();
    for d in dirs {
        if out_c.is_some() && d.canonicalize().ok() == out_c {
            return Err(format!(
                "merge: --out {} is one of the inputs; choose a new directory",
                out.display()
            )
            .into());
        }
        let m = Dir(d.clone()).read_meta()?.ok_or_else(|| {
            format!(
                "merge: {} holds no campaign (no campaign.json)",
                d.display()
            )
        })?;
        metas.push(m);
    }
    let n = metas[0].shard_n;
    let mut by_k: Vec<Option<&PathBuf>> = vec![None; n as usize];
    for (d, m) in dirs.iter().zip(&metas) {
        if !m.same_campaign(&metas[0]) || m.shard_n != n {
            return Err(format!(
                "merge: {} is a shard of a different campaign than {}",
                d.display(),
                dirs[0].display()
            )
            .into());
        }
        let slot = &mut by_k[(m.shard_k - 1) as usize];
        if slot.is_some() {
            return Err(format!(
                "merge: shard {}/{n} given twice ({} and {})",
                m.shard_k,
                slot.unwrap().display(),
                d.display()
            )
            .into());
        }
        *slot = Some(d);
        let dd = Dir(d.clone());
        if n > 1 && !dd.shard_done(m.shard_k, n).is_file() {
            return Err(format!(
                "merge: shard {}/{n} in {} is not complete (no {})",
                m.shard_k,
                d.display(),
                dd.shard_done(m.shard_k, n).display()
            )
            .into());
        }
    }
    if let Some(k) = by_k.iter().position(|x| x.is_none()) {
        return Err(format!("merge: shard {}/{n} is missing", k + 1).into());
    }
    let meta = Meta {
        shard_k: 1,
        shard_n: 1,
        ..metas[0].clone()
    };
    let scenario = recorded_scenario(&meta)?;
    let plan = Plan::new(&scenario);
    if (
        eval.criteria(),
        eval.rail_criterion(),
        eval.fixed_ground_stop_m(),
    ) != (
        meta.criteria.clone(),
        meta.rail_criterion.clone(),
        meta.fixed_ground_stop_m,
    ) {
        return Err(CliError::usage(format!(
            "merge: {}: its criteria differ from this build's: computed by another build; run the campaign again with this one",
            dirs[0].display()
        )));
    }
    let all: Vec<u64> = (0..meta.n_chunks).collect();
    check_adopted(
        |c| Dir(by_k[(c % n) as usize].unwrap().clone()),
        &meta,
        &plan,
        eval,
        &all,
    )?;
    let od = Dir(out.to_path_buf());
    make_out_dir(&od)?;
    // an unfinished run of another campaign there is not overwritten; one of
    // this campaign (an interrupted merge) is: the merge writes its chunks again
    match od.read_meta()? {
        Some(old) if old != meta => {
            refuse_unfinished(&od, &old, None)?;
            note_replaced(&od, &old, &meta);
        }
        Some(_) => {}
        None => refuse_foreign(&od, false)?,
    }
    od.clear(true)?;
    let json = serde_json::to_string_pretty(&meta).map_err(|e| e.to_string())? + "\n";
    write_atomic(&od.meta(), json.as_bytes())?;
    for c in 0..meta.n_chunks {
        let text = Dir(by_k[(c % n) as usize].unwrap().clone())
            .read_chunk(&meta, c)
            .map_err(|e| format!("merge: chunk {c}: {e}"))?;
        write_atomic(&od.chunk(c), text.as_bytes())?;
    }
    super::results::finalise(out)
}
