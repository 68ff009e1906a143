//! `elektrail campaign` and `elektrail merge` as a user (and a cluster) runs
//! them, with real offshore landings: thread-count independence, shards +
//! merge = single run, resume after a killed process, nothing complete too
//! early, bad scenarios named by file/line/field, the per-sea-state results
//! equal to single landings with the same seeds, and the dask example on a
//! 2-worker LocalCluster.

use std::path::{Path, PathBuf};
use std::process::Command;

use elektrail::campaign::offshore::OffshoreEvaluator;
use elektrail::campaign::{store::RESULT_FILES, Evaluator, Plan, Scenario};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

const TINY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/campaign_tiny.toml");

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("campaign_cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn campaign(out: &Path, extra: &[&str]) -> std::process::Output {
    let o = bin()
        .args(["campaign", TINY, "--quiet", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn results(dir: &Path) -> Vec<(String, Vec<u8>)> {
    RESULT_FILES
        .iter()
        .chain(["manifest.json", "campaign.json"].iter())
        .map(|f| {
            (
                f.to_string(),
                std::fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{}/{f}: {e}", dir.display())),
            )
        })
        .collect()
}

#[test]
fn one_and_two_threads_and_shards_give_the_same_bytes() {
    let (a, b) = (tmp("t1"), tmp("t2"));
    let o = campaign(&a, &["--threads", "1"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("ran 48 landings in"), "{text}");
    assert!(text.contains("operability (landing)"), "{text}");
    campaign(&b, &["--threads", "2"]);
    assert_eq!(results(&a), results(&b));
    let shards: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("s{k}"))).collect();
    for (k, d) in shards.iter().enumerate() {
        let o = campaign(d, &["--shard", &format!("{}/3", k + 1)]);
        assert!(String::from_utf8_lossy(&o.stdout).contains("complete"));
        assert!(!d.join("manifest.json").exists());
    }
    let m = tmp("merged");
    let o = bin()
        .arg("merge")
        .args(&shards)
        .arg("--out")
        .arg(&m)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(results(&a), results(&m));
    // a missing shard is an error naming it
    let o = bin()
        .arg("merge")
        .args(&shards[..2])
        .arg("--out")
        .arg(tmp("m2"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("shard 3/3 is missing"));
}

/// Kill a running campaign, resume it: the same bytes as an uninterrupted
/// run, and nothing looked complete while it was stopped.
#[test]
fn a_killed_campaign_resumes_without_losing_or_double_counting() {
    let full = tmp("full");
    campaign(&full, &["--threads", "2"]);
    let d = tmp("killed");
    let mut child = bin()
        .args(["campaign", TINY, "--quiet", "--threads", "1", "--out"])
        .arg(&d)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // wait for the first chunk, then kill
    let t0 = std::time::Instant::now();
    while !d.join("chunks/00000000.csv").exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let chunks = std::fs::read_dir(d.join("chunks"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "csv")
        })
        .count();
    assert!(
        chunks < 6,
        "the campaign finished before it could be killed"
    );
    {
        assert!(!d.join("manifest.json").exists() && !d.join("samples.csv").exists());
        // without --resume the unfinished run is not overwritten
        let o = bin()
            .args(["campaign", TINY, "--quiet", "--out"])
            .arg(&d)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    }
    let o = campaign(&d, &["--resume", "--threads", "2"]);
    let text = String::from_utf8_lossy(&o.stdout);
    let ran: u64 = text
        .split("ran ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let resumed: u64 = text
        .split("; ")
        .find(|s| {
            s.ends_with(&format!("resumed from {}", d.display())) || s.contains(" resumed from ")
        })
        .map(|s| s.split(' ').next().unwrap().parse().unwrap())
        .unwrap_or(0);
    assert_eq!(ran + resumed, 48, "{text}");
    assert_eq!(results(&full), results(&d));
    // --resume of the finished run says so (no rate of nothing), and
    // writes the same results again
    let o = campaign(&d, &["--resume"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains(&format!(
            "nothing to run: {} already held this campaign complete (48 samples)",
            d.display()
        )) && !text.contains("ran 0"),
        "{text}"
    );
    assert_eq!(results(&full), results(&d));
}

/// `TINY` with `from` replaced by `to`, written to `dir/name`.
fn tiny_with(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(TINY).unwrap();
    assert!(text.contains(from), "{from}");
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text.replace(from, to)).unwrap();
    p
}

/// Ctrl-C during a campaign: exit 130, and the message says how many
/// samples are done (those in complete chunk files) and the command that
/// continues it.
#[test]
fn an_interrupted_campaign_says_what_is_done_and_how_to_resume() {
    let d = tmp("sigint");
    let scen = tiny_with(
        &d,
        "long.toml",
        "samples_per_sea_state = 24",
        "samples_per_sea_state = 2000",
    );
    let out = d.join("out");
    let child = bin()
        .arg("campaign")
        .arg(&scen)
        .args(["--quiet", "--threads", "1", "--out"])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !out.join("chunks/00000000.csv").exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    let chunks = std::fs::read_dir(out.join("chunks"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".csv")
        })
        .count();
    assert!(0 < chunks && chunks < 500, "{chunks} chunks");
    for want in [
        format!("interrupted: {} of 4000 samples done", 8 * chunks),
        format!(
            "continue with `elektrail campaign {} --out {} --resume`",
            scen.display(),
            out.display()
        ),
    ] {
        assert!(err.contains(&want), "`{want}` not in: {err}");
    }
}

/// Samples judged failed without a landing (the mean wind over
/// `max_w20_m_s`) are not counted as landings run: the report says how
/// many were not attempted, and `--json` counts them apart.
#[test]
fn samples_not_attempted_are_counted_apart_from_the_landings_run() {
    let d = tmp("not-attempted");
    let scen = tiny_with(
        &d,
        "calm-limit.toml",
        "[wind]\n",
        "[wind]\nmax_w20_m_s = 1.0\n",
    );
    let run = |extra: &[&str]| {
        let o = bin()
            .arg("campaign")
            .arg(&scen)
            .args(["--quiet", "--out"])
            .arg(d.join("out"))
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        o
    };
    let text = String::from_utf8_lossy(&run(&[]).stdout).into_owned();
    assert!(
        text.contains("ran 0 landings (and 48 samples not attempted, counted as failed"),
        "{text}"
    );
    let j: serde_json::Value = serde_json::from_slice(&run(&["--json"]).stdout).unwrap();
    assert_eq!(
        (
            j["landings_run"].as_u64(),
            j["samples_not_attempted"].as_u64()
        ),
        (Some(0), Some(48))
    );
    let csv = std::fs::read_to_string(d.join("out/samples.csv")).unwrap();
    assert_eq!(csv.lines().filter(|l| l.contains(",w20_m_s,")).count(), 48);
}

/// `--out` naming an existing regular file: a usage error (exit 2) naming
/// it, the file untouched.
#[test]
fn out_naming_a_file_is_refused() {
    let d = tmp("out-file");
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join("results.txt");
    std::fs::write(&f, "keep me\n").unwrap();
    let o = bin()
        .args(["campaign", TINY, "--quiet", "--out"])
        .arg(&f)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!(
            "--out {}: is a file, not a directory",
            f.display()
        )),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "keep me\n");
}

#[test]
fn bad_scenarios_are_named_by_file_line_and_field() {
    let d = tmp("bad");
    std::fs::create_dir_all(&d).unwrap();
    for (text, line, needle) in [
        (
            "name = \"x\"\nsampels_per_sea_state = 3\n[grid]\nhs_m = [1]\ntp_s = [8]\n",
            2,
            "sampels_per_sea_state",
        ),
        (
            "name = \"x\"\n[[sea_state]]\nhs_m = -1.0\ntp_s = 8.0\n",
            3,
            "sea_state[0].hs_m",
        ),
        (
            "name = \"x\"\n[[sea_state]]\nhs_m = 4.0\ntp_s = 4.0\n",
            4,
            "below the sea-state model's range",
        ),
        (
            "name = \"x\"\n[[sea_state]]\nhs_m = 1.0\ntp_s = 8.0\nprobability = 0.5\n",
            5,
            "sum to 0.5",
        ),
        (
            "name = \"x\"\n[grid]\nhs_m = [1]\ntp_s = [8]\n[tolerances]\ndx_m = 0.3\nbogus = 1\n",
            5,
            "unknown field `bogus`",
        ),
        (
            "name = \"x\"\n[grid]\nhs_m = [1]\ntp_s = [8]\n[tolerances]\ndx_m = -0.3\n",
            5,
            "dx_m",
        ),
    ] {
        let f = d.join("s.toml");
        std::fs::write(&f, text).unwrap();
        let out = d.join("out");
        let o = bin()
            .arg("campaign")
            .arg(&f)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        if line > 0 {
            assert!(err.contains(&format!("{}:{line}:", f.display())), "{err}");
        }
        assert!(err.contains(needle), "{err}");
        assert!(!out.join("manifest.json").exists());
    }
    let o = bin().args(["campaign", "--shard", "3/2"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
}

/// Item 8: the per-sea-state results of the campaign are single landings
/// with the recorded seeds: re-run each sample's landing through the library
/// (the call `elektrail land` makes) and compare every column.
#[test]
fn per_sea_state_results_equal_single_landings_with_the_same_seeds() {
    let d = tmp("replay");
    campaign(&d, &[]);
    let text = std::fs::read_to_string(TINY).unwrap();
    let s = Scenario::parse(&text, TINY).unwrap();
    let plan = Plan::new(&s);
    let ev = OffshoreEvaluator::new(&s).unwrap();
    let csv = std::fs::read_to_string(d.join("samples.csv")).unwrap();
    let criteria = ev.criteria();
    let mut success = vec![0u64; plan.conditions.len()];
    for line in csv.lines().skip(1) {
        let r = elektrail::campaign::record::Record::parse(line, criteria.len()).unwrap();
        let c = &plan.conditions[r.condition];
        let smp = plan.sample(r.index);
        assert_eq!(smp.seed, r.seed);
        let rec = ev.record(c, &smp).unwrap();
        let again = elektrail::campaign::record::Record::new(
            c,
            &smp,
            &elektrail::campaign::offshore::outcome(&rec, &criteria, (15.0 - smp.w20_m_s) / 15.0),
        );
        assert_eq!(again.to_line(), line, "sample {}", r.index);
        assert_eq!(rec.seed, r.seed);
        success[r.condition] += r.success as u64;
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    for (i, k) in success.iter().enumerate() {
        assert_eq!(v["conditions"][i]["successes"].as_u64().unwrap(), *k);
    }
}

/// examples/dask_campaign.py on a 2-worker LocalCluster gives the single
/// run's bytes (needs ELEKTRAIL_PYTHON with dask + distributed; required when
/// ELEKTRAIL_REQUIRE_FMPY is set, as scripts/test-all.sh does).
#[test]
fn dask_local_cluster_equals_the_single_run() {
    let Some(py) = std::env::var_os("ELEKTRAIL_PYTHON") else {
        assert!(
            std::env::var_os("ELEKTRAIL_REQUIRE_FMPY").is_none(),
            "ELEKTRAIL_REQUIRE_FMPY is set but ELEKTRAIL_PYTHON is not"
        );
        eprintln!("skipped: ELEKTRAIL_PYTHON not set");
        return;
    };
    let single = tmp("dask-single");
    campaign(&single, &[]);
    let out = tmp("dask-merged");
    let _ = std::fs::remove_dir_all(out.with_file_name("dask-merged.shards"));
    let o = Command::new(py)
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/dask_campaign.py"
        ))
        .arg(TINY)
        .arg("--out")
        .arg(&out)
        .args([
            "--workers",
            "2",
            "--shards",
            "4",
            "--elektrail",
            env!("CARGO_BIN_EXE_elektrail"),
        ])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("4 shards on 2 dask workers"), "{text}");
    assert_eq!(results(&single), results(&out));
}

/// examples/dask_campaign.py `--shards 0` is refused before any cluster is
/// started (exit 2 naming the option); it used to mean the default, 2 ×
/// workers. The check comes before dask is imported: any python3 runs it.
#[test]
fn dask_example_refuses_zero_shards() {
    let py = std::env::var_os("ELEKTRAIL_PYTHON").unwrap_or_else(|| "python3".into());
    let out = tmp("dask-zero");
    let o = match Command::new(&py)
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/dask_campaign.py"
        ))
        .args([TINY, "--shards", "0", "--out"])
        .arg(&out)
        .output()
    {
        Ok(o) => o,
        Err(e) => {
            assert!(
                std::env::var_os("ELEKTRAIL_REQUIRE_FMPY").is_none(),
                "{py:?}: {e}"
            );
            eprintln!("skipped: no {py:?} ({e})");
            return;
        }
    };
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--shards 0: must be >= 1"), "{err}");
    assert!(!out.exists());
}

/// Item 8 through the command line: samples of the campaign re-run one by
/// one as `elektrail land` with the sea state, wind and seed recorded in
/// samples.csv give the same result, first failed criterion, stop position
/// and margins (to 1e-12: see the note in the loop).
#[test]
fn samples_equal_single_elektrail_land_runs() {
    let d = tmp("land-cli");
    campaign(&d, &[]);
    let csv = std::fs::read_to_string(d.join("samples.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    // the first 3 samples of each sea state (24 per sea state in campaign_tiny.toml)
    for line in csv
        .lines()
        .skip(1)
        .filter(|l| l.split(',').next().unwrap().parse::<u64>().unwrap() % 24 < 3)
    {
        let v: Vec<&str> = line.split(',').collect();
        let rec = d.join(format!("land-{}.json", v[0]));
        let o = bin()
            .args([
                "land",
                "--hs",
                v[col("hs_m")],
                "--tp",
                v[col("tp_s")],
                "--platform",
                "semisub",
            ])
            .args(["--rail-heading", "180", "--seed", v[col("seed")]])
            .args([
                "--wind",
                v[col("wind_w20_m_s")],
                "--wind-from",
                v[col("wind_from_deg")],
            ])
            .args(["--turbulence", "--record"])
            .arg(&rec)
            .output()
            .unwrap();
        let r: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(&rec)
                .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&o.stderr))),
        )
        .unwrap();
        let success = v[col("result")] == "success";
        assert_eq!(
            o.status.code(),
            Some(if success { 0 } else { 1 }),
            "sample {}",
            v[0]
        );
        assert_eq!(
            r["result"].as_str().unwrap(),
            v[col("result")],
            "sample {}",
            v[0]
        );
        assert_eq!(
            r["first_failed"].as_str().unwrap_or(""),
            v[col("first_failed")],
            "sample {}",
            v[0]
        );
        assert_eq!(
            r["stop_x_m"].as_f64().unwrap().to_string(),
            v[col("stop_x_m")],
            "sample {}",
            v[0]
        );
        for (k, m) in r["margins"].as_object().unwrap() {
            let c = col(&format!("margin_{k}"));
            if let Some(x) = m.as_f64() {
                // equal to the last few ulps: the JSON record was read back 1 ulp off
                // before serde_json's float_roundtrip (kept as a tolerance)
                let y: f64 = v[c].parse().unwrap();
                assert!(
                    (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                    "sample {} margin {k}: {x} vs {y}",
                    v[0]
                );
            }
        }
    }
}

/// Issue 8's `--json` convention on `campaign` and `merge`: exactly one JSON
/// object on stdout with `command` and `verdict {ok, exit_code, text}`, the
/// operability with its interval, landings run, wall time and output
/// directory; the human report on stderr. The JSON's operability equals
/// operability.json's.
#[test]
fn campaign_and_merge_json_summaries() {
    let d = tmp("json");
    let o = campaign(&d, &["--json", "--threads", "2"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&o.stdout)));
    assert_eq!(j["command"], "campaign");
    assert_eq!(j["verdict"]["ok"], true);
    assert_eq!(j["verdict"]["exit_code"], 0);
    assert!(j["verdict"]["text"]
        .as_str()
        .unwrap()
        .contains("campaign complete: 48 samples (48 landings attempted)"));
    assert_eq!(j["landings_run"], 48);
    assert_eq!(j["threads"], 2);
    assert_eq!(j["complete"], true);
    assert_eq!(j["out"].as_str().unwrap(), d.to_str().unwrap());
    assert!(j["wall_time_s"].as_f64().unwrap() > 0.0);
    // CPU split: the landings' CPU (inside the evaluator, summed over threads)
    // is part of the process's
    let cpu = &j["cpu"];
    let (p, l) = (
        cpu["process_s"].as_f64().unwrap(),
        cpu["landings_s"].as_f64().unwrap(),
    );
    assert!(0.0 < l && l <= p + 1e-3, "{cpu}");
    assert!(cpu["landings_per_cpu_s"].as_f64().unwrap() > 0.0);
    let op = &j["operability"][0];
    assert_eq!(op["operation"], "landing");
    let iv = &op["over_simulated"];
    let (lo, p, hi) = (
        iv["lo"].as_f64().unwrap(),
        iv["p"].as_f64().unwrap(),
        iv["hi"].as_f64().unwrap(),
    );
    assert!(0.0 <= lo && lo <= p && p <= hi && hi <= 1.0, "{iv}");
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("operability.json")).unwrap())
            .unwrap();
    assert_eq!(j["operability"], file);
    assert_eq!(j["conditions"].as_array().unwrap().len(), 2);
    // the rail's n (the captured landings) and the empty carriages' stop are
    // summary.json's (rv10 M1)
    let sj: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    for (c, f) in j["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .zip(sj["conditions"].as_array().unwrap())
    {
        let captured = c["captured"].as_u64().unwrap();
        assert!(captured <= c["attempted"].as_u64().unwrap(), "{c}");
        assert_eq!(c["captured"], f["sizing"]["captured"]);
        assert_eq!(
            c["uncaptured_stop_max_m"],
            f["sizing"]["uncaptured_stop_max_m"]
        );
    }
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("operability (landing)"), "{err}");

    let shards: Vec<PathBuf> = (1..=2).map(|k| tmp(&format!("json-s{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        let o = campaign(s, &["--json", "--shard", &format!("{}/2", k + 1)]);
        let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(j["complete"], false);
        assert_eq!(j["shard_complete"], true);
        assert!(j["operability"].is_null());
        assert_eq!(j["shard"]["n"], 2);
    }
    let m = tmp("json-merged");
    let o = bin()
        .arg("merge")
        .args(&shards)
        .arg("--out")
        .arg(&m)
        .arg("--json")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let jm: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(jm["command"], "merge");
    assert_eq!(jm["verdict"]["exit_code"], 0);
    assert_eq!(jm["samples"], 48);
    assert_eq!(jm["operability"], j["operability"]);
    assert_eq!(jm["conditions"], j["conditions"]);
    // a failing merge with --json: no JSON half-printed, exit 2, error on stderr
    let o = bin()
        .args(["merge", "--json", "--out"])
        .arg(tmp("json-bad"))
        .arg(&shards[0])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(String::from_utf8_lossy(&o.stderr).contains("shard 2/2 is missing"));
}

/// `elektrail campaign SCENARIO --quiet --json --out OUT`: the JSON and stderr.
fn campaign_json(scenario: &Path, out: &Path) -> (serde_json::Value, String) {
    let o = bin()
        .args(["campaign", "--quiet", "--json", "--out"])
        .arg(out)
        .arg(scenario)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{err}");
    (serde_json::from_slice(&o.stdout).unwrap(), err)
}

/// examples/scenarios/small.toml with `operation = "both"`.
fn small_both(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenarios/small.toml"
    ))
    .unwrap();
    assert!(text.contains("operation = \"landing\""));
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join("small_both.toml");
    std::fs::write(
        &p,
        text.replace("operation = \"landing\"", "operation = \"both\""),
    )
    .unwrap();
    p
}

/// Take-off campaigns (issue 9, item 1: operation = take-off or both):
/// small.toml with both operations gives a landing and a take-off condition
/// per sea state and an operability per operation; its landing rows are the
/// landing-only campaign's (same sample indices, same seeds), with the
/// take-off-only columns empty; its take-off rows replayed one by one as
/// `elektrail launch` with the recorded sea state, wind and seed give the
/// same result, first failed criterion, stop position and margins.
#[test]
fn takeoff_and_both_campaigns_equal_single_launch_runs() {
    let d = tmp("both");
    let scen = small_both(&d);
    let out = d.join("out");
    let (j, err) = campaign_json(&scen, &out);
    assert_eq!(j["landings_run"], 1600);
    let ops: Vec<&str> = j["operability"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["operation"].as_str().unwrap())
        .collect();
    assert_eq!(ops, ["landing", "takeoff"]);
    assert!(err.contains("operability (takeoff)"), "{err}");
    // the rail needed is reported per operation (review 2, finding 5a)
    assert!(
        err.contains(" m (landing), ") && err.contains(" m (takeoff) (the calm"),
        "{err}"
    );
    let conds = j["conditions"].as_array().unwrap();
    assert_eq!(conds.len(), 8);
    assert!(conds[4..].iter().all(|c| c["operation"] == "takeoff"));
    assert!(conds[4..].iter().all(|c| c["window_needed_s"].is_null()));

    let csv = std::fs::read_to_string(out.join("samples.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    // landing rows = the landing-only campaign's, column by column
    let single = tmp("both-landing-only");
    let o = bin()
        .args([
            "campaign",
            "examples/scenarios/small.toml",
            "--quiet",
            "--out",
        ])
        .arg(&single)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lcsv = std::fs::read_to_string(single.join("samples.csv")).unwrap();
    let lheader: Vec<&str> = lcsv.lines().next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 1600);
    for (lrow, row) in lcsv.lines().skip(1).zip(&rows) {
        for (h, v) in lheader.iter().zip(lrow.split(',')) {
            assert_eq!(row[col(h)], v, "sample {} column {h}", row[0]);
        }
        for k in [
            "release_airspeed_m_s",
            "clearance_deck_end_m",
            "clearance_sea_m",
        ] {
            assert_eq!(row[col(&format!("margin_{k}"))], "", "landing row, {k}");
        }
    }
    // take-off rows: no capture, no capture criteria; replayed by `elektrail launch`
    let takeoff: Vec<&Vec<&str>> = rows[800..].iter().collect();
    assert!(takeoff.iter().all(|r| r[col("operation")] == "takeoff"));
    // no take-off succeeds on the paper's parameters (5.10 g > 5 g): the
    // report says so plainly, naming the criterion (review 2, finding 5c)
    let accel = takeoff
        .iter()
        .filter(|r| r[col("first_failed")] == "uav_accel_m_s2")
        .count();
    assert_eq!(accel, takeoff.len(), "every take-off fails uav_accel_m_s2");
    assert!(
        err.contains("! no takeoff succeeded: 800 of 800 samples failed in every sea state (first failed: uav_accel_m_s2 800); takeoff operability is 0"),
        "{err}"
    );
    assert!(!err.contains("! no landing succeeded"), "{err}");
    for r in &takeoff {
        assert_eq!(r[col("capture_time_s")], "");
        assert_eq!(r[col("margin_dx_m")], "");
        assert_ne!(r[col("margin_release_airspeed_m_s")], "");
    }
    for v in takeoff
        .iter()
        .filter(|r| r[0].parse::<u64>().unwrap() % 200 < 3)
    {
        let rec = d.join(format!("launch-{}.json", v[0]));
        let o = bin()
            .args(["launch", "--hs", v[col("hs_m")], "--tp", v[col("tp_s")]])
            .args(["--platform", "semisub", "--rail-heading", "180"])
            .args(["--seed", v[col("seed")], "--wind", v[col("wind_w20_m_s")]])
            .args(["--wind-from", v[col("wind_from_deg")], "--turbulence"])
            .args(["--record"])
            .arg(&rec)
            .output()
            .unwrap();
        let r: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(&rec)
                .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&o.stderr))),
        )
        .unwrap();
        let success = v[col("result")] == "success";
        assert_eq!(o.status.code(), Some(if success { 0 } else { 1 }));
        assert_eq!(
            r["result"].as_str().unwrap(),
            v[col("result")],
            "sample {}",
            v[0]
        );
        assert_eq!(
            r["first_failed"].as_str().unwrap_or(""),
            v[col("first_failed")],
            "sample {}",
            v[0]
        );
        assert_eq!(
            r["stop_x_m"].as_f64().unwrap().to_string(),
            v[col("stop_x_m")],
            "sample {}",
            v[0]
        );
        let margins = r["margins"].as_object().unwrap();
        assert_eq!(margins.len(), 7);
        for (k, m) in margins {
            let x = m.as_f64().unwrap();
            let y: f64 = v[col(&format!("margin_{k}"))].parse().unwrap();
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "sample {} margin {k}: {x} vs {y}",
                v[0]
            );
        }
    }
}

/// One rule for every command (`wave_motion::validity`): a sea state steeper
/// than DNV-RP-C205's limiting steepness but below breaking (Hs 4 m, Tp 5 s:
/// 2πHs/(gTp²) = 0.103 > 1/15) is a warning for `elektrail land` and so for
/// the campaign: it is simulated, the warning printed and recorded per
/// condition (summary.csv `validity_warning`, summary.json, --json); a
/// breaking sea (Tp 4 s: 0.160 > 1/7) is rejected by both, naming the line.
#[test]
fn dnv_steep_sea_states_are_simulated_and_flagged_breaking_ones_rejected() {
    let d = tmp("steep");
    std::fs::create_dir_all(&d).unwrap();
    let scen = d.join("steep.toml");
    let text = "name = \"steep\"\nmaster_seed = 1\nsamples_per_sea_state = 4\nchunk_size = 4\nrail_heading_deg = 180.0\n\
[wind]\nu10_m_s = 6.0\n\
[[sea_state]]\nhs_m = 4.0\ntp_s = 5.0\nprobability = 0.5\n\
[[sea_state]]\nhs_m = 1.0\ntp_s = 8.0\nprobability = 0.5\n";
    std::fs::write(&scen, text).unwrap();
    let land = bin()
        .args(["land", "--hs", "4", "--tp", "5", "--platform", "semisub"])
        .output()
        .unwrap();
    let land_err = String::from_utf8_lossy(&land.stderr);
    assert!(land_err.contains("DNV-RP-C205"), "{land_err}");
    let out = d.join("out");
    let (j, err) = campaign_json(&scen, &out);
    assert!(
        err.contains("warning:") && err.contains("sea_state[0]") && err.contains("DNV-RP-C205"),
        "{err}"
    );
    assert_eq!(j["landings_run"], 8);
    let w = j["conditions"][0]["validity_warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1);
    assert!(w[0].as_str().unwrap().starts_with("steepness: "));
    assert!(j["conditions"][1]["validity_warnings"]
        .as_array()
        .unwrap()
        .is_empty());
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut lines = csv.lines();
    let h: Vec<&str> = lines.next().unwrap().split(',').collect();
    let c = h.iter().position(|x| *x == "validity_warning").unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!((rows[0][c], rows[1][c]), ("steepness", ""));

    std::fs::write(&scen, text.replace("tp_s = 5.0", "tp_s = 4.0")).unwrap();
    let o = bin()
        .args(["campaign", "--quiet", "--out"])
        .arg(d.join("out2"))
        .arg(&scen)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("steep.toml:10") && err.contains("sea_state[0].tp_s") && err.contains("1/7"),
        "{err}"
    );
    let land = bin()
        .args(["land", "--hs", "4", "--tp", "4", "--platform", "semisub"])
        .output()
        .unwrap();
    assert_eq!(land.status.code(), Some(2), "land rejects it too");
}

/// review rv10 L1 and L8: a finished run of another campaign replaced in
/// --out is named on stderr (a rerun of the same campaign says nothing of
/// it); `merge` accepts `--quiet` as `campaign` does.
#[test]
fn replacing_another_finished_campaign_is_said_and_merge_takes_quiet() {
    let d = tmp("replace");
    campaign(&d, &[]);
    let again = campaign(&d, &[]);
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(!err.contains("replacing"), "{err}");
    let other = tiny_with(
        &tmp("replace-scen"),
        "other.toml",
        "master_seed = 3",
        "master_seed = 4",
    );
    let o = bin()
        .arg("campaign")
        .arg(&other)
        .args(["--quiet", "--out"])
        .arg(&d)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(&format!(
            "replacing the finished campaign `tiny` (48 samples) in {}",
            d.display()
        )),
        "{err}"
    );
    let m = tmp("replace-merged");
    let o = bin()
        .arg("merge")
        .arg(&d)
        .args(["--quiet", "--out"])
        .arg(&m)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(results(&m), results(&d));
}

/// Change the last digit of column `col` in the first row of `chunk`.
fn tamper_first_row(chunk: &Path, col: usize) {
    let text = std::fs::read_to_string(chunk).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut cols: Vec<String> = lines[1].split(',').map(String::from).collect();
    let f = &mut cols[col];
    let k = f.rfind(|c: char| c.is_ascii_digit()).unwrap();
    let d = (f.as_bytes()[k] - b'0' + 1) % 10;
    f.replace_range(k..k + 1, &d.to_string());
    lines[1] = cols.join(",");
    std::fs::write(chunk, lines.join("\n") + "\n").unwrap();
}

/// review rv11 N1 through the program (the offshore evaluator): a shard
/// chunk whose first row is not what this build computes is refused by
/// `merge` and by `campaign --resume` (exit 2, naming chunk, sample and
/// column); untouched shards merge as before.
#[test]
fn merge_and_resume_refuse_a_chunk_this_build_does_not_compute() {
    let shards: Vec<PathBuf> = (1..=2).map(|k| tmp(&format!("chk{k}"))).collect();
    for (k, d) in shards.iter().enumerate() {
        campaign(d, &["--shard", &format!("{}/2", k + 1)]);
    }
    let chunk = shards[1].join("chunks/00000001.csv");
    tamper_first_row(&chunk, 13); // stop_x_m
    let o = bin()
        .arg("merge")
        .args(&shards)
        .arg("--out")
        .arg(tmp("chk-m"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let want = format!("{}: sample ", chunk.display());
    assert!(
        err.contains(&want) && err.contains("column stop_x_m"),
        "{err}"
    );
    let o = bin()
        .args([
            "campaign", TINY, "--quiet", "--resume", "--shard", "2/2", "--out",
        ])
        .arg(&shards[1])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("another build or another campaign"), "{err}");
}
