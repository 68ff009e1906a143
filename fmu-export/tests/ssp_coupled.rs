//! The FMUs of `OffshoreLanding.ssp` driven through the `fmi` crate (rust-fmi)
//! as the SSD says (parameter bindings, connections; Jacobi coupling with
//! zero-order hold) at 1 ms and 20 ms communication steps, against
//! `elektrail_offshore::land` for the SSD's sea and seed, and for a
//! failing landing (barge Hs 4, seed 6: the SSD's bindings changed the way a
//! user changes them): the same `result`, `first_failed` and wave-off,
//! margins within the derived coupling tolerance (`coupling_tolerance`,
//! docs/fmi-layer.md "Coupling tolerance"; issue 10, items 2 and 5).
mod common;
mod coupling_tolerance;

use coupling_tolerance::{
    deck_node_error, derived_tolerance, exact_deck, margins_of, sum, worst_ratio, Changes, SERIES,
};

use elektrail_fmu::models::elektrail_landing::{first_failed_code, MARGIN_KEYS};
use elektrail_fmu::models::{self, ModelEntry};
use elektrail_fmu::ssp::{bindings, connections, write_ssp, Bound, SEED};
use elektrail_fmu::variables::VarType;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiInstance;

struct Comp {
    name: &'static str,
    entry: ModelEntry,
    inst: InstanceCS,
}

fn vr_of(e: &ModelEntry, n: &str) -> (u32, VarType) {
    let v = e.variables.iter().find(|v| v.name == n).unwrap();
    (v.value_reference, v.ty)
}

fn get(c: &mut Comp, n: &str) -> f64 {
    let (vr, ty) = vr_of(&c.entry, n);
    match ty {
        VarType::Real => {
            let mut x = [0.0];
            c.inst.get_real(&[vr], &mut x).unwrap();
            x[0]
        }
        VarType::Integer => {
            let mut x = [0];
            c.inst.get_integer(&[vr], &mut x).unwrap();
            x[0] as f64
        }
        _ => {
            let mut x = [0];
            c.inst.get_boolean(&[vr], &mut x).unwrap();
            x[0] as f64
        }
    }
}

/// The three FMUs, extracted from the SSP the library writes, leaked for the test's life.
fn imports() -> Vec<(&'static str, ModelEntry, &'static Fmi2Import)> {
    let entries: Vec<_> = models::registry().into_iter().filter(|e| e.ships).collect();
    let fmus: Vec<_> = entries
        .iter()
        .map(|e| (e.model_name, common::model_fmu(e.model_name)))
        .collect();
    let dir = common::test_dir().join("ssp-coupled");
    std::fs::create_dir_all(&dir).unwrap();
    let ssp = write_ssp(&entries, &fmus, &dir).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap()).unwrap();
    entries
        .into_iter()
        .map(|e| {
            let m = e.model_name;
            let p = dir.join(format!("{m}.fmu"));
            let mut f = zip.by_name(&format!("resources/{m}.fmu")).unwrap();
            let mut out = std::fs::File::create(&p).unwrap();
            std::io::copy(&mut f, &mut out).unwrap();
            let import: Fmi2Import = fmi::import::from_path(&p).unwrap();
            (m, e, &*Box::leak(Box::new(import)))
        })
        .collect()
}

/// The end of a coupled run.
#[derive(Debug)]
struct Outcome {
    result: i32,
    first_failed: i32,
    wave_off: bool,
    stop_x: f64,
    margins: [f64; 12],
    t_end: f64,
    changes: Changes,
}

fn set(c: &mut Comp, n: &str, x: f64) {
    let (vr, ty) = vr_of(&c.entry, n);
    match ty {
        VarType::Real => c.inst.set_real(&[vr], &[x]).unwrap(),
        VarType::Integer => c.inst.set_integer(&[vr], &[x as i32]).unwrap(),
        _ => c.inst.set_boolean(&[vr], &[(x != 0.0) as i32]).unwrap(),
    };
}

/// The SSD's system, its bindings changed by `changes` ((component,
/// parameter, value); a user's edit of the SSD), at communication step `h`
/// until ElektRail's `landing.result` is set (or 30 s).
fn run(h: f64, edits: &[(&str, &str, Bound)]) -> Outcome {
    let mut comps: Vec<Comp> = imports()
        .into_iter()
        .map(|(name, entry, import)| {
            let mut inst = import.instantiate_cs(name, false, false).unwrap();
            for (c, ps) in bindings() {
                if c != name {
                    continue;
                }
                let mut ps = ps;
                for (ec, en, eb) in edits {
                    if *ec == c {
                        let slot = ps
                            .iter_mut()
                            .find(|p| p.0 == *en)
                            .expect("a bound parameter");
                        slot.1 = eb.clone();
                    }
                }
                for (n, b) in ps {
                    let (vr, _) = vr_of(&entry, n);
                    match b {
                        Bound::Real(x) => inst.set_real(&[vr], &[x]).unwrap(),
                        Bound::Integer(i) => inst.set_integer(&[vr], &[i]).unwrap(),
                        Bound::Boolean(v) => inst.set_boolean(&[vr], &[v as i32]).unwrap(),
                    };
                }
            }
            FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
            FmiInstance::exit_initialization_mode(&mut inst).unwrap();
            Comp { name, entry, inst }
        })
        .collect();
    let idx = |n: &str, comps: &[Comp]| comps.iter().position(|c| c.name == n).unwrap();
    let er = idx("ElektRail", &comps);
    let (ua, pm) = (idx("UavApproach", &comps), idx("PlatformMotion", &comps));
    let mut changes = Changes::new(h);
    let conns: Vec<_> = connections()
        .into_iter()
        .map(|(a, o, b, i)| (idx(a, &comps), o, idx(b, &comps), i))
        .collect();
    // the platform's accelerations the tolerance needs: the connected
    // `platform.*_acc` outputs, in the SSD's (surge … yaw) order
    let acc_names: Vec<&str> = connections()
        .into_iter()
        .filter(|c| c.0 == "PlatformMotion" && c.1.ends_with("_acc"))
        .map(|c| c.1)
        .collect();
    assert_eq!(acc_names.len(), 6, "{acc_names:?}");
    let n = (30.0 / h).round() as u64;
    let mut t_end = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        // outputs at t -> connected inputs (Jacobi), then every FMU steps
        let vals: Vec<_> = conns
            .iter()
            .map(|&(a, o, b, i)| (b, i, get(&mut comps[a], o)))
            .collect();
        for (b, i, x) in vals {
            set(&mut comps[b], i, x);
        }
        let row = SERIES.map(|n| get(&mut comps[ua], n));
        let acc: [f64; 6] = std::array::from_fn(|i| get(&mut comps[pm], acc_names[i]));
        let valid = get(&mut comps[ua], "nav.valid") == 1.0;
        let (ff, we) = (
            get(&mut comps[er], "landing.fine_from"),
            get(&mut comps[er], "landing.window_end"),
        );
        changes.note(t, ff, we, valid, row, acc);
        let next = (k + 1) as f64 * h;
        for c in comps.iter_mut() {
            c.inst.do_step(t, next - t, true).unwrap();
        }
        t_end = next;
        if get(&mut comps[er], "landing.result") != 0.0 {
            break;
        }
    }
    let e = &mut comps[er];
    let mut margins = [0.0; 12];
    for (m, c) in margins.iter_mut().zip(MARGIN_KEYS) {
        *m = get(e, &format!("landing.margin.{}", c.key()));
    }
    Outcome {
        result: get(e, "landing.result") as i32,
        first_failed: get(e, "landing.first_failed") as i32,
        wave_off: get(e, "wave_off") != 0.0,
        stop_x: get(e, "landing.stop_x"),
        margins,
        t_end,
        changes,
    }
}

/// The landing the SSD describes, in-process: `elektrail land --hs 2.5
/// --tp 8 --seed 11` (semisub, rail point (20, 0, 15) m, the CLI's sea), or
/// with the given sea, rail height and seed; and the same landing on the
/// platform's exact motion (`coupling_tolerance::exact_deck`).
fn the_landing(
    hs: f64,
    preset: wave_motion::PlatformPreset,
    rail: (f64, f64),
    seed: u64,
) -> (
    elektrail_offshore::LandingRecord,
    elektrail_offshore::LandingRecord,
) {
    use wave_motion::{PlatformMotionConfig, RailConfig};
    let mut sea = PlatformMotionConfig::preset(hs, 8.0, preset, 0).unwrap();
    sea.rail = RailConfig {
        x_m: rail.0,
        y_m: 0.0,
        z_m: rail.1,
        axis_heading_rad: 0.0,
    };
    let inp = elektrail_offshore::LandingInputs {
        sea: Some(sea),
        ..Default::default()
    };
    (
        elektrail_offshore::land(&inp, seed).unwrap(),
        elektrail_offshore::land(&exact_deck(&inp), seed).unwrap(),
    )
}

fn max_diff(a: &[f64; 12], b: &[f64; 12]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| if x == y { 0.0 } else { (x - y).abs() })
        .fold(0.0, f64::max)
}

#[test]
fn the_ssd_system_is_the_landing_at_1_and_20_ms() {
    use wave_motion::PlatformPreset;
    // the SSD as written, and a failing landing: barge Hs 4 with the rail
    // point (0, 0, 5) m, seed 6 (elektrail land --platform barge --hs 4
    // --tp 8 --rail-x 0 --rail-z 5 --seed 6 fails on the sink rate; seed 4
    // did at the 40 ms approach step, before 24 Dec 2026 session 7)
    let failing: Vec<(&str, &str, Bound)> = vec![
        ("PlatformMotion", "sea.Hs", Bound::Real(4.0)),
        ("PlatformMotion", "platform.preset", Bound::Integer(1)),
        ("PlatformMotion", "sea.landing_seed", Bound::Integer(6)),
        ("PlatformMotion", "rail.x", Bound::Real(0.0)),
        ("PlatformMotion", "rail.z", Bound::Real(5.0)),
        ("ElektRail", "rail.x", Bound::Real(0.0)),
        ("ElektRail", "rail.z", Bound::Real(5.0)),
        ("ElektRail", "wind.origin_height", Bound::Real(6.0)),
        ("UavApproach", "wind.origin_height", Bound::Real(6.0)),
        ("UavApproach", "seed", Bound::Integer(6)),
    ];
    let cases = [
        (
            "the SSD (semisub Hs 2.5, seed 11)",
            vec![],
            the_landing(2.5, PlatformPreset::SemiSub, (20.0, 15.0), SEED as u64),
        ),
        (
            "barge Hs 4, seed 6",
            failing,
            the_landing(4.0, PlatformPreset::Barge, (0.0, 5.0), 6),
        ),
    ];
    let mut failed = 0;
    for (name, edits, (rec, exact)) in &cases {
        let want = margins_of(rec);
        // land's own deck-node error (coupling_tolerance)
        let node = deck_node_error(rec, exact);
        println!(
            "{name}: land's deck nodes ({} s) against the exact deck: max |Δ margin| {:.2e}, |Δ stop| {:.2e} m",
            rec.inputs.coupling.deck_node_s,
            node.iter().fold(0.0f64, |a, &b| a.max(b)),
            (rec.stop_x_m - exact.stop_x_m).abs()
        );
        let result = match rec.result {
            elektrail_offshore::Outcome::Success => 1,
            elektrail_offshore::Outcome::Failed => 2,
        };
        failed += (result == 2) as usize;
        let runs: Vec<Outcome> = [0.001, 0.02].into_iter().map(|h| run(h, edits)).collect();
        let tols: Vec<[f64; 12]> = runs
            .iter()
            .map(|o| derived_tolerance(&o.changes, rec))
            .collect();
        for (o, tol) in runs.iter().zip(&tols) {
            let h = o.changes.h;
            // against the landing on the exact deck: the derived tolerance alone
            let (ratio, key) = worst_ratio(&o.margins, &margins_of(exact), tol);
            println!("{name}, H = {h} s: worst |Δ|/derived tolerance against land on the exact deck {ratio:.3} ({key})");
            assert!(
                ratio <= 1.0,
                "{name} H {h}: {key} at {ratio} of its tolerance against land on the exact deck"
            );
            // against land's record: plus its deck-node error
            let tol = &sum(tol, &node);
            let (dm, ds) = (max_diff(&o.margins, &want), (o.stop_x - rec.stop_x_m).abs());
            let (ratio, key) = worst_ratio(&o.margins, &want, tol);
            println!(
                "{name}, H = {h} s: FMUs result {} first_failed {} wave_off {} stop {:.6} m at t = {:.3} s; land {:?} {:?} stop {:.6} m; max |Δ margin| {dm:.2e}, |Δ stop| {ds:.2e} m; worst |Δ|/derived tolerance {ratio:.3} ({key})",
                o.result, o.first_failed, o.wave_off, o.stop_x, o.t_end, rec.result, rec.first_failed, rec.stop_x_m
            );
            assert_eq!(o.result, result, "{name} H {h}: result");
            assert_eq!(
                o.first_failed,
                first_failed_code(rec.first_failed.as_deref()),
                "{name} H {h}: first_failed"
            );
            assert_eq!(o.wave_off, rec.wave_off, "{name} H {h}: wave_off");
            assert!(
                ratio <= 1.0,
                "{name} H {h}: {key} at {ratio} of its tolerance"
            );
        }
        let (a, b) = (&runs[0], &runs[1]);
        let (ratio, key) = worst_ratio(&a.margins, &b.margins, &sum(&tols[0], &tols[1]));
        println!(
            "{name}, 1 ms vs 20 ms: max |Δ margin| {:.2e}, |Δ stop| {:.2e} m; worst |Δ|/tolerance {ratio:.3} ({key})",
            max_diff(&a.margins, &b.margins),
            (a.stop_x - b.stop_x).abs()
        );
        assert_eq!((a.result, a.first_failed), (b.result, b.first_failed));
        assert!(ratio <= 1.0, "{name}: 1 ms vs 20 ms {key} at {ratio}");
    }
    assert_eq!(failed, 1, "one failing landing");
}
