//! Campaign machinery with a deterministic synthetic evaluator: thread-count
//! independence, shards + merge = single run, resume after an interruption,
//! nothing looking complete too early, statistics against direct computation.

use std::path::{Path, PathBuf};

use elektrail::campaign::seed::uniform;
use elektrail::campaign::{self, Condition, Evaluator, Options, Outcome, Sample, Scenario, Shard};

/// Margins 1 − |x|/tol with x ~ N(0, (0.3 Hs)²) per criterion (Box–Muller from
/// the sample's seed); a rail criterion from a stop position.
struct Synthetic {
    fail_on: Option<u64>,
}

/// The evaluator of every test (no model error).
const SYN: Synthetic = Synthetic { fail_on: None };

const CRIT: [&str; 3] = ["dx", "sink_rate", "stop_within_rail"];

fn normal(seed: u64, k: u64) -> f64 {
    let u1 = 1.0 - uniform(seed, 2 * k + 100);
    let u2 = uniform(seed, 2 * k + 101);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

impl Evaluator for Synthetic {
    fn criteria(&self) -> Vec<String> {
        CRIT.iter().map(|s| s.to_string()).collect()
    }
    fn rail_criterion(&self) -> Option<String> {
        Some("stop_within_rail".into())
    }
    fn evaluate(&self, c: &Condition, s: &Sample) -> Result<Outcome, String> {
        if Some(s.index) == self.fail_on {
            return Err("synthetic model error".into());
        }
        let sig = 0.3 * c.hs_m + 0.05;
        let m0 = 1.0 - normal(s.seed, 0).abs() * sig;
        let m1 = 1.0 - normal(s.seed, 1).abs() * sig * 0.8;
        let stop = 20.0 + 2.0 * c.hs_m * normal(s.seed, 2).abs() + 0.05 * s.u10_m_s;
        let rail = 24.0;
        let m2 = (rail - stop) / rail;
        let margins = vec![m0, m1, m2];
        let first = margins.iter().position(|&m| m < 0.0);
        Ok(Outcome {
            success: first.is_none(),
            first_failed: first.map(|i| CRIT[i].to_string()),
            margins,
            capture_time_s: 0.2 * uniform(s.seed, 9),
            window_s: 0.1,
            stop_x_m: stop,
            rail_length_m: rail,
            peak_uav_accel_m_s2: 30.0,
            peak_carriage_accel_m_s2: 60.0,
            hold_down_n: 100.0,
        })
    }
}

const SCEN: &str = r#"
name = "synthetic"
master_seed = 42
samples_per_sea_state = 120
chunk_size = 50
rail_heading_deg = 180.0
[wind]
u10_m_s = 6.0
[[sea_state]]
hs_m = 0.5
tp_s = 6.0
probability = 0.5
[[sea_state]]
hs_m = 2.0
tp_s = 8.0
probability = 0.3
[[sea_state]]
hs_m = 3.0
tp_s = 10.0
probability = 0.2
"#;

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("campaign")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn opts(out: &Path) -> Options {
    Options {
        out: out.to_path_buf(),
        threads: Some(1),
        shard: Shard::ALL,
        resume: false,
        progress: false,
        stop_after_chunks: None,
    }
}

fn run(text: &str, o: &Options) -> campaign::Report {
    let s = Scenario::parse(text, "synthetic.toml").unwrap();
    campaign::run(text, &s, &Synthetic { fail_on: None }, o).unwrap()
}

/// Every file of the results (and campaign.json), as bytes.
fn results(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<_> = campaign::store::RESULT_FILES
        .iter()
        .chain(["manifest.json", "campaign.json"].iter())
        .map(|f| {
            (
                f.to_string(),
                std::fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}")),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn bit_identical_for_one_and_two_threads() {
    let (a, b) = (tmp("t1"), tmp("t2"));
    let r1 = run(SCEN, &opts(&a));
    let r2 = run(
        SCEN,
        &Options {
            threads: Some(2),
            ..opts(&b)
        },
    );
    assert!(r1.finished && r2.finished);
    assert_eq!(r1.computed, 360);
    assert_eq!(results(&a), results(&b));
}

#[test]
fn shards_merged_equal_the_single_run() {
    let single = tmp("single");
    run(SCEN, &opts(&single));
    let dirs: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("shard{k}"))).collect();
    for (k, d) in dirs.iter().enumerate() {
        let r = run(
            SCEN,
            &Options {
                shard: Shard {
                    k: k as u64 + 1,
                    n: 3,
                },
                ..opts(d)
            },
        );
        assert!(r.shard_complete && !r.finished);
        assert!(!d.join("manifest.json").exists() && !d.join("samples.csv").exists());
    }
    // a missing shard is refused
    let out = tmp("merged");
    let e = campaign::merge(&dirs[..2], &out, &SYN).unwrap_err();
    assert!(e.message.contains("shard 3/3 is missing"), "{e}");
    let s = campaign::merge(&dirs, &out, &SYN).unwrap();
    assert_eq!(s.samples, 360);
    assert_eq!(results(&single), results(&out));
    // a shard of another campaign is refused
    let other = tmp("other");
    run(
        &SCEN.replace("master_seed = 42", "master_seed = 43"),
        &Options {
            shard: Shard { k: 3, n: 3 },
            ..opts(&other)
        },
    );
    let e = campaign::merge(
        &[dirs[0].clone(), dirs[1].clone(), other],
        &tmp("merged2"),
        &SYN,
    )
    .unwrap_err();
    assert!(e.message.contains("different campaign"), "{e}");
}

#[test]
fn interrupted_run_resumes_without_losing_or_double_counting() {
    let full = tmp("full");
    run(SCEN, &opts(&full));
    let part = tmp("part");
    let r = run(
        SCEN,
        &Options {
            stop_after_chunks: Some(3),
            threads: Some(2),
            ..opts(&part)
        },
    );
    assert!(!r.finished && r.computed == 150);
    // nothing looks complete
    assert!(!part.join("manifest.json").exists());
    for f in campaign::store::RESULT_FILES {
        assert!(
            !part.join(f).exists(),
            "{f} exists before the campaign finished"
        );
    }
    // a left-over partial chunk (as a kill leaves it) is ignored and removed
    std::fs::write(part.join("chunks/00000005.csv.partial"), "garbage").unwrap();
    // without --resume an unfinished run of the same campaign is not overwritten
    let s = Scenario::parse(SCEN, "synthetic.toml").unwrap();
    let e = campaign::run(SCEN, &s, &Synthetic { fail_on: None }, &opts(&part)).unwrap_err();
    assert!(e.message.contains("--resume"), "{e}");
    let r = run(
        SCEN,
        &Options {
            resume: true,
            ..opts(&part)
        },
    );
    assert!(r.finished);
    assert_eq!((r.resumed, r.computed), (150, 210));
    assert!(!part.join("chunks/00000005.csv.partial").exists());
    assert_eq!(results(&full), results(&part));
    // resuming a different scenario is refused
    let e = campaign::run(
        &SCEN.replace("master_seed = 42", "master_seed = 1"),
        &Scenario::parse(&SCEN.replace("master_seed = 42", "master_seed = 1"), "x").unwrap(),
        &Synthetic { fail_on: None },
        &Options {
            resume: true,
            ..opts(&part)
        },
    )
    .unwrap_err();
    assert!(e.message.contains("different campaign"), "{e}");
}

/// A different campaign run into a directory holding an unfinished run,
/// without --resume, is refused (the earlier run's chunks kept), naming the
/// directory, the run it holds and what to do; a finished run is replaced;
/// a merge into an unfinished run of another campaign is refused too.
#[test]
fn an_unfinished_run_of_another_campaign_is_not_overwritten() {
    let other = SCEN
        .replace("name = \"synthetic\"", "name = \"other\"")
        .replace("master_seed = 42", "master_seed = 5");
    let part = tmp("part-other");
    let r = run(
        SCEN,
        &Options {
            stop_after_chunks: Some(2),
            ..opts(&part)
        },
    );
    assert!(!r.finished && r.computed == 100);
    let chunks = |d: &Path| std::fs::read_dir(d.join("chunks")).unwrap().count();
    let before = std::fs::read(part.join("campaign.json")).unwrap();
    let s = Scenario::parse(&other, "other.toml").unwrap();
    let e = campaign::run(&other, &s, &Synthetic { fail_on: None }, &opts(&part)).unwrap_err();
    assert_eq!(e.exit, elektrail::cli::verdict::Exit::Usage, "{e}");
    for want in [
        part.display().to_string().as_str(),
        "unfinished run of another campaign",
        "scenario `synthetic`",
        "2 of 8 chunks",
        "another --out",
        "remove the directory",
    ] {
        assert!(e.message.contains(want), "`{want}` not in: {e}");
    }
    assert_eq!(chunks(&part), 2, "the unfinished run's chunks are kept");
    assert_eq!(std::fs::read(part.join("campaign.json")).unwrap(), before);
    // --resume with the other scenario is refused the same way
    let e = campaign::run(
        &other,
        &s,
        &Synthetic { fail_on: None },
        &Options {
            resume: true,
            ..opts(&part)
        },
    )
    .unwrap_err();
    assert_eq!(e.exit, elektrail::cli::verdict::Exit::Usage, "{e}");
    assert!(e.message.contains("different campaign"), "{e}");
    assert_eq!(chunks(&part), 2);
    assert_eq!(std::fs::read(part.join("campaign.json")).unwrap(), before);
    // a merge into it is refused as well
    let src = tmp("merge-src");
    run(&other, &opts(&src));
    let e = campaign::merge(std::slice::from_ref(&src), &part, &SYN).unwrap_err();
    assert!(
        e.message.contains("unfinished run of another campaign") && e.message.contains("2 of 8"),
        "{e}"
    );
    assert_eq!(chunks(&part), 2);
    // once finished (resumed), another campaign replaces it
    let r = run(
        SCEN,
        &Options {
            resume: true,
            ..opts(&part)
        },
    );
    assert!(r.finished);
    let r = run(&other, &opts(&part));
    assert!(r.finished && r.resumed == 0);
    assert_eq!(results(&part), results(&src));
}

#[test]
fn a_model_error_stops_the_campaign_naming_the_sample() {
    let d = tmp("err");
    let s = Scenario::parse(SCEN, "synthetic.toml").unwrap();
    let e = campaign::run(SCEN, &s, &Synthetic { fail_on: Some(130) }, &opts(&d)).unwrap_err();
    assert!(
        e.message.contains("sample 130")
            && e.message.contains("Hs 2 m")
            && e.message.contains("synthetic model error"),
        "{e}"
    );
    assert_eq!(e.exit, elektrail::cli::verdict::Exit::Failed);
    assert!(!d.join("manifest.json").exists());
}

/// The summary of each sea state equals a direct evaluation of its samples
/// with the same seeds, and samples.csv holds those seeds.
#[test]
fn per_sea_state_results_equal_direct_evaluation() {
    let d = tmp("direct");
    run(SCEN, &opts(&d));
    let s = Scenario::parse(SCEN, "synthetic.toml").unwrap();
    let plan = campaign::Plan::new(&s);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(d.join("samples.csv")).unwrap();
    let ev = Synthetic { fail_on: None };
    for (ci, c) in plan.conditions.iter().enumerate() {
        let mut k = 0;
        for j in 0..plan.samples_per_condition {
            let i = ci as u64 * plan.samples_per_condition + j;
            let smp = plan.sample(i);
            assert_eq!(smp.seed, campaign::seed::sample_seed(42, i));
            let line = csv.lines().nth(i as usize + 1).unwrap();
            assert_eq!(line.split(',').nth(8).unwrap(), smp.seed.to_string());
            k += ev.evaluate(c, &smp).unwrap().success as u64;
        }
        let cs = &summary["conditions"][ci];
        assert_eq!(cs["successes"].as_u64().unwrap(), k);
        let w = campaign::stats::wilson(k as f64, 120.0, campaign::stats::Z95);
        assert_eq!(cs["success"]["lo"].as_f64().unwrap(), w.lo);
        assert_eq!(cs["success"]["hi"].as_f64().unwrap(), w.hi);
    }
    // operability = Σ p_i p̂_i over the list (which covers the whole site)
    let op = &summary["operability"][0];
    let direct: f64 = (0..3)
        .map(|i| {
            summary["conditions"][i]["probability"].as_f64().unwrap()
                * summary["conditions"][i]["success"]["p"].as_f64().unwrap()
        })
        .sum();
    assert!((op["over_simulated"]["p"].as_f64().unwrap() - direct).abs() < 1e-12);
}

/// The success estimate converges: the Wilson interval shrinks as 1/√n and
/// keeps covering the evaluator's true probability (estimated on 20 000 samples).
#[test]
fn success_estimate_converges() {
    let mut widths = Vec::new();
    let mut ps = Vec::new();
    for n in [100u64, 400, 1600, 6400] {
        let text = format!(
            "name = \"conv\"\nmaster_seed = 5\nsamples_per_sea_state = {n}\nchunk_size = 800\n[wind]\nu10_m_s = 0.0\n[[sea_state]]\nhs_m = 2.5\ntp_s = 9.0\n"
        );
        let d = tmp(&format!("conv{n}"));
        run(
            &text,
            &Options {
                threads: None,
                ..opts(&d)
            },
        );
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap())
                .unwrap();
        let c = &v["conditions"][0]["success"];
        let (p, lo, hi) = (
            c["p"].as_f64().unwrap(),
            c["lo"].as_f64().unwrap(),
            c["hi"].as_f64().unwrap(),
        );
        widths.push((n, hi - lo));
        ps.push((p, lo, hi));
        let _ = std::fs::remove_dir_all(&d);
    }
    // reference probability from 20 000 direct samples of a different seed stream
    let s = Scenario::parse("name = \"r\"\nmaster_seed = 999\nsamples_per_sea_state = 20000\n[wind]\nu10_m_s = 0.0\n[[sea_state]]\nhs_m = 2.5\ntp_s = 9.0\n", "r").unwrap();
    let plan = campaign::Plan::new(&s);
    let ev = Synthetic { fail_on: None };
    let p_ref = (0..20000)
        .filter(|&i| {
            ev.evaluate(&plan.conditions[0], &plan.sample(i))
                .unwrap()
                .success
        })
        .count() as f64
        / 20000.0;
    assert!(p_ref > 0.2 && p_ref < 0.95, "{p_ref}");
    for (p, lo, hi) in &ps {
        assert!(
            *lo - 0.01 <= p_ref && p_ref <= *hi + 0.01,
            "p̂ {p} [{lo}, {hi}] vs {p_ref}"
        );
    }
    for w in widths.windows(2) {
        let ratio = w[0].1 / w[1].1; // n ×4 -> width ÷2
        assert!((ratio - 2.0).abs() < 0.35, "{:?}", widths);
    }
}

#[test]
fn site_scenario_draws_wind_from_the_cell_and_covers_the_grid() {
    let text = r#"
name = "site"
samples_per_sea_state = 10
chunk_size = 100
[site]
model = "li_gao_moan_2013"
hs_edges_m = [0.0, 1.0, 2.0, 3.0]
tp_edges_s = [4.0, 8.0, 12.0, 16.0]
min_probability = 1e-3
"#;
    let s = Scenario::parse(text, "site.toml").unwrap();
    let plan = campaign::Plan::new(&s);
    assert!(!plan.conditions.is_empty());
    let covered: f64 = plan.conditions.iter().map(|c| c.probability.unwrap()).sum();
    let u = plan.unsimulated;
    let total =
        covered + u.outside_grid + u.below_min_probability + u.outside_model_range + u.invalid_fit;
    assert!((total - 1.0).abs() < 2e-3, "{total} {u:?}");
    // wind is higher in the higher sea states (Hs|U grows with U)
    let mean_u = |ci: usize| {
        (0..10)
            .map(|j| plan.sample(ci as u64 * 10 + j).u10_m_s)
            .sum::<f64>()
            / 10.0
    };
    let lo = plan.conditions.iter().position(|c| c.hs_m == 0.5).unwrap();
    let hi = plan.conditions.iter().position(|c| c.hs_m == 2.5).unwrap();
    assert!(mean_u(hi) > mean_u(lo), "{} {}", mean_u(hi), mean_u(lo));
    let d = tmp("site");
    run(text, &opts(&d));
    let op: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("operability.json")).unwrap())
            .unwrap();
    let o = &op[0];
    assert!(o["over_site"]["p"].as_f64().unwrap() <= o["over_simulated"]["p"].as_f64().unwrap());
}

/// The synthetic landings with about 30 % of the samples judged without a
/// landing (`w20_m_s`, the campaign's wind limit: no stop, no capture), in
/// the sea states above Hs 1 m about 5 % of the attempted ones waved off
/// (a stop 5 m past the drawn one, no capture), and a calm fixed-ground
/// stop of its own.
struct PartlyAttempted;

const PARTLY_STOP_M: f64 = 23.456;

impl Evaluator for PartlyAttempted {
    fn criteria(&self) -> Vec<String> {
        Synthetic { fail_on: None }.criteria()
    }
    fn rail_criterion(&self) -> Option<String> {
        Some("stop_within_rail".into())
    }
    fn fixed_ground_stop_m(&self) -> Option<f64> {
        Some(PARTLY_STOP_M)
    }
    fn evaluate(&self, c: &Condition, s: &Sample) -> Result<Outcome, String> {
        let mut o = Synthetic { fail_on: None }.evaluate(c, s)?;
        if uniform(s.seed, 50) < 0.3 {
            o.success = false;
            o.first_failed = Some("w20_m_s".into());
            o.margins = vec![f64::NAN; 3];
            o.capture_time_s = f64::NAN;
            o.stop_x_m = f64::NAN;
            o.rail_length_m = f64::NAN;
        } else if c.hs_m > 1.0 && uniform(s.seed, 51) < 0.05 {
            o.success = false;
            o.first_failed = Some("dx".into());
            o.capture_time_s = f64::NAN;
            // the empty carriage's stop, here past every loaded one: a rail
            // over all attempted stops would be a wave-off's (rv10 M1)
            o.stop_x_m += 5.0;
        }
        Ok(o)
    }
}

/// Review rv9 F1/F3: with samples over the wind limit in every sea state,
/// sizing.csv sizes each state over its attempted samples (the
/// ⌈0.99·attempted⌉-th smallest capture time of a direct evaluation; the
/// rail: the ⌈0.99·captured⌉-th smallest stop of the captured landings, the
/// wave-offs' empty carriages' farthest stop beside it, review rv10 M1),
/// reports the not-attempted share beside it, and sizing.svg
/// says so, with the evaluator's calm fixed-ground stop and the paper's
/// L_l as labelled lines. The
/// earlier sizing counted every sample: with 30 % without a stop it was
/// "not reached" (empty) everywhere.
#[test]
fn sizing_is_over_the_attempted_samples_with_the_share_not_attempted() {
    let d = tmp("partly");
    let s = Scenario::parse(SCEN, "synthetic.toml").unwrap();
    campaign::run(SCEN, &s, &PartlyAttempted, &opts(&d)).unwrap();
    let plan = campaign::Plan::new(&s);
    let csv = std::fs::read_to_string(d.join("sizing.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (mut window_unreached, mut not_total, mut past_rail) = (0, 0, 0);
    for (ci, c) in plan.conditions.iter().enumerate() {
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        let (mut stops, mut caps, mut not) = (vec![], vec![], 0u64);
        let mut empty_max = f64::NEG_INFINITY;
        for j in 0..plan.samples_per_condition {
            let o = PartlyAttempted
                .evaluate(c, &plan.sample(ci as u64 * plan.samples_per_condition + j))
                .unwrap();
            if o.first_failed.as_deref() == Some("w20_m_s") {
                not += 1;
            } else if o.capture_time_s.is_finite() {
                stops.push(o.stop_x_m);
                caps.push(o.capture_time_s);
            } else {
                empty_max = empty_max.max(o.stop_x_m);
            }
        }
        let n = plan.samples_per_condition;
        assert!(not > 10 && not < n - 10, "{not} of {n} not attempted");
        stops.sort_by(f64::total_cmp);
        caps.sort_by(f64::total_cmp);
        let attempted = (n - not) as usize;
        let k = (0.99 * attempted as f64).ceil() as usize;
        let num = |name: &str| row[col(name)].parse::<f64>().unwrap();
        // the rail: over the captured landings (rv10 M1)
        let kc = (0.99 * stops.len() as f64).ceil() as usize;
        assert_eq!(num("rail_needed_m"), stops[kc - 1], "condition {ci}");
        assert_eq!(num("captured"), stops.len() as f64);
        if empty_max.is_finite() {
            assert_eq!(num("uncaptured_stop_max_m"), empty_max, "condition {ci}");
            past_rail += usize::from(empty_max > stops[kc - 1]);
        } else {
            assert_eq!(row[col("uncaptured_stop_max_m")], "", "condition {ci}");
        }
        match caps.get(k - 1) {
            Some(&t) => assert_eq!(num("window_needed_s"), t, "condition {ci}"),
            None => {
                assert_eq!(row[col("window_needed_s")], "", "condition {ci}");
                assert_eq!(row[col("window_status")], "not_reached");
                window_unreached += 1;
            }
        }
        not_total += not;
        assert_eq!(num("attempted"), (n - not) as f64);
        assert_eq!(num("not_attempted_fraction"), not as f64 / n as f64);
        assert_eq!(row[col("not_attempted_reasons")], format!("w20_m_s={not}"));
        assert_eq!(row[col("rail_status")], "reached");
        assert_eq!(num("fixed_ground_stop_m"), PARTLY_STOP_M);
    }
    let svg = std::fs::read_to_string(d.join("sizing.svg")).unwrap();
    for text in [
        "of the carriages of the captured landings stop",
        "window capturing 99.0 % of the attempted landings",
        "farthest stop of an empty carriage",
        "paper L_l = 19.3 m",
        "calm fixed-ground landing stops at 23.46 m",
        "rail length needed [m]",
        "samples not attempted",
        &format!("not reached within t_sync: {window_unreached} sea state(s)"),
    ] {
        assert!(svg.contains(text), "sizing.svg lacks `{text}`");
    }
    assert!(window_unreached > 0 && window_unreached < 3);
    // the case a rail over every attempted stop gets wrong is exercised
    assert!(past_rail > 0, "no sea state with a wave-off past the rail");
    // failure_modes.svg's legend names the not-attempted mode with its total
    let svg = std::fs::read_to_string(d.join("failure_modes.svg")).unwrap();
    let w20 = format!("w20_m_s ({not_total}, not attempted)");
    assert!(svg.contains(&w20), "failure_modes.svg lacks `{w20}`");
}

/// SCEN with another name and master seed: a different campaign of the
/// same shape (same chunks, same header).
fn other_scen() -> String {
    SCEN.replace("name = \"synthetic\"", "name = \"other\"")
        .replace("master_seed = 42", "master_seed = 5")
}

fn run_other(
    text: &str,
    o: &Options,
) -> Result<campaign::Report, elektrail::cli::verdict::CliError> {
    let s = Scenario::parse(text, "other.toml").unwrap();
    campaign::run(text, &s, &Synthetic { fail_on: None }, o)
}

fn names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// review rv10 M2: chunks without campaign.json (it was deleted, or the
/// chunks were copied without it) are not adopted by a `--resume` of
/// another campaign (the old code wrote the new campaign.json over the
/// foreign chunks and reported them as its own), nor deleted by a run
/// without `--resume`.
#[test]
fn chunks_without_campaign_json_are_refused_with_or_without_resume() {
    let d = tmp("orphan-chunks");
    run(SCEN, &opts(&d));
    for f in campaign::store::RESULT_FILES
        .iter()
        .chain(["manifest.json", "campaign.json"].iter())
    {
        std::fs::remove_file(d.join(f)).unwrap();
    }
    let before = names(&d.join("chunks"));
    assert_eq!(before.len(), 8);
    for resume in [true, false] {
        let e = run_other(&other_scen(), &Options { resume, ..opts(&d) }).unwrap_err();
        assert_eq!(e.exit, elektrail::cli::verdict::Exit::Usage, "{e}");
        for want in [
            d.display().to_string().as_str(),
            "no campaign.json",
            "chunks/00000000.csv",
            "(8 files)",
            "another --out",
        ] {
            assert!(e.message.contains(want), "`{want}` not in: {e}");
        }
        assert_eq!(e.message.starts_with("--resume: "), resume, "{e}");
        assert_eq!(names(&d.join("chunks")), before, "the chunks are kept");
        assert!(!d.join("campaign.json").exists());
    }
}

/// review rv10 M2: a row whose seed is not the one the campaign draws for
/// its index (a chunk of another campaign copied in) is refused by the
/// finalise, naming the file, line and both seeds (and by a merge, which
/// recomputes the chunk's first row).
#[test]
fn a_chunk_of_another_campaign_is_refused_by_its_seeds() {
    let a = tmp("seeds-a");
    run(SCEN, &opts(&a));
    let b = tmp("seeds-b");
    run_other(&other_scen(), &opts(&b)).unwrap();
    campaign::results::finalise(&b).expect("b's own chunks finalise");
    let dir = campaign::store::Dir(b.clone());
    std::fs::copy(campaign::store::Dir(a.clone()).chunk(3), dir.chunk(3)).unwrap();
    let e = campaign::results::finalise(&b).unwrap_err();
    assert_eq!(e.exit, elektrail::cli::verdict::Exit::Usage, "{e}");
    let expected = campaign::seed::sample_seed(5, 150);
    let found = campaign::seed::sample_seed(42, 150);
    for want in [
        format!("{}:2: sample 150 has seed {found}", dir.chunk(3).display()),
        format!("(master seed 5) is {expected}"),
        "a campaign with another master seed".to_string(),
        "remove it and run --resume to recompute it".to_string(),
    ] {
        assert!(e.message.contains(&want), "`{want}` not in: {e}");
    }
    let m = tmp("seeds-merged");
    // a merge recomputes the chunk's first row before reading the rows
    let e = campaign::merge(std::slice::from_ref(&b), &m, &SYN).unwrap_err();
    assert!(e.message.contains("sample 150, column seed"), "{e}");
}

/// review rv10 L2 and L3: a directory that is not a campaign's (no
/// campaign.json) keeps its files (the old code deleted everything under
/// chunks/ and replaced result-named files); a campaign directory keeps a
/// foreign file under chunks/ when it is replaced; a chunk with an
/// oversized line is refused at its bound, with what to do.
#[test]
fn foreign_files_are_kept_and_oversized_chunks_refused() {
    let d = tmp("foreign");
    std::fs::create_dir_all(d.join("chunks")).unwrap();
    std::fs::write(d.join("chunks/mydata.bin"), "mine\n").unwrap();
    std::fs::write(d.join("summary.csv"), "mine\n").unwrap();
    let e = run_other(SCEN, &opts(&d)).unwrap_err();
    assert!(
        e.message.contains("summary.csv, chunks/mydata.bin") && e.message.contains("refused"),
        "{e}"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("summary.csv")).unwrap(),
        "mine\n"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("chunks/mydata.bin")).unwrap(),
        "mine\n"
    );

    // a campaign directory: its own chunk names are replaced, others kept
    let c = tmp("foreign-in-campaign");
    run(SCEN, &opts(&c));
    std::fs::write(c.join("chunks/mydata.bin"), "mine\n").unwrap();
    let r = run_other(&other_scen(), &opts(&c)).unwrap();
    assert!(r.finished && r.resumed == 0);
    assert_eq!(
        std::fs::read_to_string(c.join("chunks/mydata.bin")).unwrap(),
        "mine\n"
    );
    // a merge into the non-campaign directory is refused the same way
    let e = campaign::merge(std::slice::from_ref(&c), &d, &SYN).unwrap_err();
    assert!(
        e.message.contains("no campaign.json but holds summary.csv"),
        "{e}"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("summary.csv")).unwrap(),
        "mine\n"
    );

    // a 5 MB line appended to a chunk: refused after its bound is read
    let dir = campaign::store::Dir(c.clone());
    let meta = dir.read_meta().unwrap().unwrap();
    let cap = campaign::store::Dir::max_chunk_bytes(&meta);
    assert!(cap < 5 << 20, "{cap}");
    let mut text = std::fs::read_to_string(dir.chunk(2)).unwrap();
    text.push_str(&"9".repeat(5 << 20));
    text.push('\n');
    std::fs::write(dir.chunk(2), text).unwrap();
    let e = campaign::results::finalise(&c).unwrap_err();
    for want in [
        format!(
            "{}: more than {cap} bytes: a chunk file",
            dir.chunk(2).display()
        ),
        "remove it and run --resume to recompute it".to_string(),
    ] {
        assert!(e.message.contains(&want), "`{want}` not in: {e}");
    }
    // the hint is right: removed and resumed, the results are a fresh run's
    std::fs::remove_file(dir.chunk(2)).unwrap();
    let r = run_other(
        &other_scen(),
        &Options {
            resume: true,
            ..opts(&c)
        },
    )
    .unwrap();
    assert!(r.finished && r.computed == 50);
    let fresh = tmp("foreign-fresh");
    run_other(&other_scen(), &opts(&fresh)).unwrap();
    assert_eq!(results(&c), results(&fresh));
}

/// Resume `d` with SCEN and return the error (it must be refused, exit 2).
fn resume_refused(d: &Path) -> elektrail::cli::verdict::CliError {
    let s = Scenario::parse(SCEN, "synthetic.toml").unwrap();
    let o = Options {
        resume: true,
        ..opts(d)
    };
    let e = campaign::run(SCEN, &s, &SYN, &o).unwrap_err();
    assert_eq!(e.exit, elektrail::cli::verdict::Exit::Usage, "{e}");
    e
}

/// review rv11 N1: a chunk whose first row differs from what this build
/// computes (here one digit of a margin edited, as an older model's row
/// would differ) is refused on `--resume`, naming the chunk, the sample
/// and the column, before anything in the directory is removed; the old
/// code adopted it (exit 0).
#[test]
fn a_chunk_of_another_build_is_refused_on_resume() {
    let d = tmp("other-build");
    run(SCEN, &opts(&d));
    let p = campaign::store::Dir(d.clone()).chunk(2);
    let text = std::fs::read_to_string(&p).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut cols: Vec<String> = lines[1].split(',').map(String::from).collect();
    let last = cols.len() - 3; // margin_dx
    let m = &mut cols[last];
    let k = m.rfind(|ch: char| ch.is_ascii_digit()).unwrap();
    let digit = m.as_bytes()[k] - b'0';
    m.replace_range(k..k + 1, &((digit + 1) % 10).to_string());
    lines[1] = cols.join(",");
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    let before = results(&d);
    let e = resume_refused(&d);
    for want in [
        p.display().to_string(),
        "sample 100, column margin_dx".to_string(),
        "another build or another campaign".to_string(),
        format!("remove {}", d.display()),
    ] {
        assert!(e.message.contains(&want), "`{want}` not in: {e}");
    }
    assert_eq!(
        results(&d),
        before,
        "the refused directory is left as it was"
    );
}

/// review rv11 N2: a chunk of another scenario with the same master seed
/// and chunk size (another wind; the seeds agree) is refused by `--resume`
/// and by `merge`; the old code adopted it.
#[test]
fn a_chunk_of_another_campaign_with_the_same_seed_is_refused() {
    let other = SCEN.replace("u10_m_s = 6.0", "u10_m_s = 7.0");
    let a = tmp("same-seed-a");
    run(&other, &opts(&a));
    let b = tmp("same-seed-b");
    run(SCEN, &opts(&b));
    let db = campaign::store::Dir(b.clone());
    std::fs::copy(campaign::store::Dir(a.clone()).chunk(1), db.chunk(1)).unwrap();
    let e = resume_refused(&b);
    let want = format!("{}: sample 50, column wind_u10_m_s", db.chunk(1).display());
    assert!(e.message.contains(&want), "`{want}` not in: {e}");
    let e = campaign::merge(std::slice::from_ref(&b), &tmp("same-seed-m"), &SYN).unwrap_err();
    assert!(e.message.contains("column wind_u10_m_s"), "{e}");
}

/// A killed run (chunks and manifest.json gone, as after SIGKILL) resumed
/// gives byte for byte the results of an uninterrupted run: the check of
/// the chunks kept refuses none of this build's own.
#[test]
fn a_killed_run_resumes_byte_identically() {
    let full = tmp("kill-full");
    run(SCEN, &opts(&full));
    let d = tmp("kill-part");
    run(SCEN, &opts(&d));
    for f in [
        "manifest.json",
        "summary.csv",
        "chunks/00000002.csv",
        "chunks/00000005.csv",
    ] {
        std::fs::remove_file(d.join(f)).unwrap();
    }
    let r = run(
        SCEN,
        &Options {
            resume: true,
            threads: Some(2),
            ..opts(&d)
        },
    );
    assert!(r.finished);
    assert_eq!((r.resumed, r.computed), (260, 100));
    assert_eq!(results(&full), results(&d));
}
