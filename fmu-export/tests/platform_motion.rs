//! PlatformMotion.fmu: the packaged binary against `wave_motion` in-process
//! (bit for bit), FMU-state rollback and serialisation, bad parameters at
//! exitInitializationMode, and a co-simulation of PlatformMotion.fmu with
//! ElektRail.fmu (landing on a moving deck) against the same coupling done
//! in-process with `wave_motion` + `elektrail_model::run::Run`.

use elektrail_fmu::harness::{Fmi2Api, LoadedBinary, Slave, Value};
use elektrail_fmu::models::elektrail::ElektRail;
use elektrail_fmu::models::platform_motion::PlatformMotion;
use elektrail_fmu::models::{self};
use elektrail_fmu::packaging::{build_and_package, Profile};
use elektrail_fmu::sys;
use elektrail_fmu::{Causality, CoSimModel};
use elektrail_model::forces::Environment;
use elektrail_model::run::{default_x_br_i, Inputs, Operation, Run, RunConfig};
use elektrail_model::{EomForm, Parameters, Tolerances};
use std::path::PathBuf;
use std::sync::OnceLock;
use wave_motion::{
    DeckKinematics, Jonswap, PlatformMotionConfig, PlatformPreset, RailConfig, Spectrum,
};

// ---------------------------------------------------------------- helpers
// (copied from tests/common/mod.rs, which belongs to the ElektRail tests)

/// `<target>/fmu-test-<profile>/platform-motion/`.
fn test_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap();
    let target = profile_dir.parent().unwrap();
    target
        .join(format!(
            "fmu-test-{}",
            profile_dir.file_name().unwrap().to_string_lossy()
        ))
        .join("platform-motion")
}

/// Package `<model>.fmu` once per test binary (same profile as the tests).
fn fmu(model: &'static str) -> PathBuf {
    static PM: OnceLock<PathBuf> = OnceLock::new();
    static ER: OnceLock<PathBuf> = OnceLock::new();
    let cell = if model == "PlatformMotion" { &PM } else { &ER };
    cell.get_or_init(|| {
        let entry = models::find(model).unwrap();
        build_and_package(&entry, &Profile::of_current_exe(), &test_dir())
            .unwrap_or_else(|e| panic!("packaging {model}.fmu: {e}"))
    })
    .clone()
}

/// The packaged FMU's shared library, extracted and loaded once.
fn binary(model: &'static str) -> &'static LoadedBinary {
    static PM: OnceLock<LoadedBinary> = OnceLock::new();
    static ER: OnceLock<LoadedBinary> = OnceLock::new();
    let cell = if model == "PlatformMotion" { &PM } else { &ER };
    cell.get_or_init(|| {
        let dir = test_dir().join(format!("extracted-{model}"));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let f = std::fs::File::open(fmu(model)).unwrap();
        zip::ZipArchive::new(f).unwrap().extract(&dir).unwrap();
        let so = dir.join(format!("binaries/linux64/{model}.so"));
        unsafe { Fmi2Api::load(&so) }.unwrap()
    })
}

fn pm_slave<'a>(api: &'a Fmi2Api, name: &str) -> Slave<'a> {
    Slave::instantiate(
        api,
        PlatformMotion::variables(),
        &PlatformMotion::guid(),
        None,
        name,
    )
    .unwrap()
}

fn er_slave<'a>(api: &'a Fmi2Api, name: &str) -> Slave<'a> {
    Slave::instantiate(api, ElektRail::variables(), &ElektRail::guid(), None, name).unwrap()
}

fn ok(st: sys::fmi2Status, what: &str, s: &Slave) {
    assert_eq!(
        st,
        sys::fmi2Status_fmi2OK,
        "{what}: status {st}, log {:?}",
        s.sink.all()
    );
}

fn setup(s: &Slave, start: f64) {
    let st = unsafe { (s.api.setup_experiment.unwrap())(s.c, 0, 0.0, start, 0, 0.0) };
    ok(st, "fmi2SetupExperiment", s);
}

fn enter_init(s: &Slave) {
    let st = unsafe { (s.api.enter_initialization_mode.unwrap())(s.c) };
    ok(st, "fmi2EnterInitializationMode", s);
}

fn exit_init_status(s: &Slave) -> sys::fmi2Status {
    unsafe { (s.api.exit_initialization_mode.unwrap())(s.c) }
}

fn exit_init(s: &Slave) {
    ok(exit_init_status(s), "fmi2ExitInitializationMode", s);
}

/// A parameter set and the wave-motion configuration it must produce,
/// written independently of the model code.
#[derive(Clone, Copy, Debug)]
struct Case {
    hs: f64,
    tp: f64,
    gamma: f64,
    heading: f64,
    seed: i32,
    n: i32,
    preset: i32,
    rail: RailConfig,
}

impl Case {
    /// The FMU's default parameters (the reference experiment's).
    fn defaults() -> Self {
        Case {
            seed: 0,
            rail: RailConfig {
                x_m: 0.0,
                y_m: 0.0,
                z_m: 0.0,
                axis_heading_rad: 0.0,
            },
            ..Case::semisub()
        }
    }

    fn semisub() -> Self {
        Case {
            hs: 2.5,
            tp: 8.0,
            gamma: 0.0,
            heading: 0.0,
            seed: 11,
            n: 200,
            preset: 2,
            rail: RailConfig {
                x_m: 20.0,
                y_m: 0.0,
                z_m: 15.0,
                axis_heading_rad: 0.0,
            },
        }
    }

    fn apply(&self, s: &Slave) {
        for (n, v) in [
            ("sea.Hs", Value::Real(self.hs)),
            ("sea.Tp", Value::Real(self.tp)),
            ("sea.gamma", Value::Real(self.gamma)),
            ("sea.heading", Value::Real(self.heading)),
            ("sea.seed", Value::Integer(self.seed)),
            ("sea.n_components", Value::Integer(self.n)),
            ("platform.preset", Value::Integer(self.preset)),
            ("rail.x", Value::Real(self.rail.x_m)),
            ("rail.y", Value::Real(self.rail.y_m)),
            ("rail.z", Value::Real(self.rail.z_m)),
            ("rail.heading", Value::Real(self.rail.axis_heading_rad)),
        ] {
            s.set(n, &v).unwrap();
        }
    }

    fn motion(&self) -> wave_motion::PlatformMotion {
        let preset = [
            PlatformPreset::Barge,
            PlatformPreset::SemiSub,
            PlatformPreset::Spar,
        ][(self.preset - 1) as usize];
        let mut cfg =
            PlatformMotionConfig::preset(self.hs, self.tp, preset, self.seed as u64).unwrap();
        if self.gamma != 0.0 {
            cfg.sea.spectrum =
                Spectrum::Jonswap(Jonswap::with_gamma(self.hs, self.tp, self.gamma).unwrap());
        }
        cfg.sea.mean_direction_rad = self.heading;
        cfg.synthesis.n_components = self.n as usize;
        cfg.rail = self.rail;
        wave_motion::PlatformMotion::new(cfg).unwrap()
    }
}

type Getter = fn(&DeckKinematics) -> f64;

/// Every output of the FMU and where it comes from in `DeckKinematics`.
const OUTPUTS: &[(&str, Getter)] = &[
    ("sea.eta", |k| k.eta),
    ("platform.surge", |k| k.motion.disp[0]),
    ("platform.sway", |k| k.motion.disp[1]),
    ("platform.heave", |k| k.motion.disp[2]),
    ("platform.roll", |k| k.motion.disp[3]),
    ("platform.pitch", |k| k.motion.disp[4]),
    ("platform.yaw", |k| k.motion.disp[5]),
    ("platform.surge_rate", |k| k.motion.vel[0]),
    ("platform.sway_rate", |k| k.motion.vel[1]),
    ("platform.heave_rate", |k| k.motion.vel[2]),
    ("platform.roll_rate", |k| k.motion.vel[3]),
    ("platform.pitch_rate", |k| k.motion.vel[4]),
    ("platform.yaw_rate", |k| k.motion.vel[5]),
    ("platform.surge_acc", |k| k.motion.acc[0]),
    ("platform.sway_acc", |k| k.motion.acc[1]),
    ("platform.heave_acc", |k| k.motion.acc[2]),
    ("platform.roll_acc", |k| k.motion.acc[3]),
    ("platform.pitch_acc", |k| k.motion.acc[4]),
    ("platform.yaw_acc", |k| k.motion.acc[5]),
    ("rail.disp_x", |k| k.rail.displacement_m[0]),
    ("rail.disp_y", |k| k.rail.displacement_m[1]),
    ("rail.disp_z", |k| k.rail.displacement_m[2]),
    ("rail.vel_x", |k| k.rail.velocity_m_s[0]),
    ("rail.vel_y", |k| k.rail.velocity_m_s[1]),
    ("rail.vel_z", |k| k.rail.velocity_m_s[2]),
    ("rail.acc_x", |k| k.rail.acceleration_m_s2[0]),
    ("rail.acc_y", |k| k.rail.acceleration_m_s2[1]),
    ("rail.acc_z", |k| k.rail.acceleration_m_s2[2]),
    ("rail.roll", |k| k.rail.roll_rad),
    ("rail.pitch_rate", |k| k.rail.pitch_rate_rad_s),
    ("deck.pitch", |k| k.rail.pitch_rad),
    ("deck.accel_along", |k| k.rail.accel_along),
    ("deck.accel_lateral", |k| k.rail.accel_lateral),
    ("deck.accel_normal", |k| k.rail.accel_normal),
];

fn outputs_bits(s: &Slave) -> Vec<u64> {
    OUTPUTS
        .iter()
        .map(|(n, _)| s.get_f64(n).unwrap().to_bits())
        .collect()
}

fn expected_bits(k: &DeckKinematics) -> Vec<u64> {
    OUTPUTS.iter().map(|(_, f)| f(k).to_bits()).collect()
}

// ---------------------------------------------------------------- tests

#[test]
fn output_table_is_complete_and_matches_elektrail_inputs() {
    let outs: Vec<_> = PlatformMotion::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect();
    let listed: Vec<_> = OUTPUTS.iter().map(|(n, _)| *n).collect();
    assert_eq!(outs, listed, "test table out of date");
    // deck.* outputs: same name, unit and (leading) description as ElektRail's inputs.
    for name in ["deck.pitch", "deck.accel_along", "deck.accel_normal"] {
        let er = ElektRail::variables()
            .iter()
            .find(|v| v.name == name)
            .unwrap();
        let pm = PlatformMotion::variables()
            .iter()
            .find(|v| v.name == name)
            .unwrap();
        assert_eq!(er.causality, Causality::Input, "{name}");
        assert_eq!(pm.causality, Causality::Output, "{name}");
        assert_eq!((er.ty, er.unit), (pm.ty, pm.unit), "{name}");
        assert!(
            pm.description.starts_with(er.description),
            "{name}: ElektRail says `{}`, PlatformMotion says `{}`",
            er.description,
            pm.description
        );
    }
    let d = |n: &str| {
        ElektRail::variables()
            .iter()
            .find(|v| v.name == n)
            .unwrap()
            .description
    };
    assert!(d("deck.pitch").contains("positive lowers the +x end"));
    assert!(d("deck.accel_along").contains("gravity excluded"));
    assert!(d("deck.accel_normal").contains("gravity excluded"));
}

/// The archive layout, and the .so exports exactly the 34 FMI 2.0 functions.
#[test]
fn archive_layout_and_dynamic_symbols() {
    let f = std::fs::File::open(fmu("PlatformMotion")).unwrap();
    let mut zip = zip::ZipArchive::new(f).unwrap();
    let mut names: Vec<String> = zip.file_names().map(String::from).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/PlatformMotion.so",
            "documentation/PlatformMotion_ref.csv",
            "documentation/PlatformMotion_ref.opt",
            "documentation/index.html",
            "modelDescription.xml",
        ]
    );
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut xml)
        .unwrap();
    let checked_in = std::fs::read_to_string(
        elektrail_fmu::packaging::workspace_root().join("modelDescription/PlatformMotion.xml"),
    )
    .unwrap();
    assert_eq!(xml, checked_in, "packaged XML = checked-in XML");
    // The symbol table is checked for every registered model in tests/symbols.rs.
}

/// The packaged FMU, loaded with the `fmi` crate, runs the reference experiment
/// and reproduces `wave_motion::PlatformMotion::sample` bit for bit.
#[test]
fn fmi_crate_reference_experiment_matches_wave_motion_bit_for_bit() {
    use fmi::fmi2::import::Fmi2Import;
    use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
    use fmi::traits::{FmiImport, FmiInstance};

    let import: Fmi2Import = fmi::import::from_path(fmu("PlatformMotion")).expect("import");
    assert_eq!(import.model_description().guid, PlatformMotion::guid());
    let mut inst = import.instantiate_cs("fmi-crate", false, false).unwrap();
    let exp = (models::find("PlatformMotion").unwrap().reference.unwrap())();
    FmiInstance::enter_initialization_mode(
        &mut inst,
        Some(exp.rel_tolerance),
        exp.start_time,
        Some(exp.stop_time),
    )
    .unwrap();
    let vr = |n: &str| {
        PlatformMotion::variables()
            .iter()
            .find(|v| v.name == n)
            .unwrap()
            .value_reference
    };
    for (n, v) in &exp.start_values {
        match v {
            Value::Real(x) => inst.set_real(&[vr(n)], &[*x]).map(|_| ()),
            Value::Integer(i) => inst.set_integer(&[vr(n)], &[*i]).map(|_| ()),
            _ => unreachable!(),
        }
        .unwrap();
    }
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();

    let motion = Case::defaults().motion(); // = the reference experiment's parameters
    let get = |inst: &mut InstanceCS| -> Vec<u64> {
        OUTPUTS
            .iter()
            .map(|(n, _)| {
                let mut x = [0.0f64];
                inst.get_real(&[vr(n)], &mut x).unwrap();
                x[0].to_bits()
            })
            .collect()
    };
    let n = ((exp.stop_time - exp.start_time) / exp.step_size).round() as usize;
    let mut t = exp.start_time;
    assert_eq!(get(&mut inst), expected_bits(&motion.sample(t)));
    let mut max_pitch: f64 = 0.0;
    for k in 0..n {
        let next = exp.start_time + (k + 1) as f64 * exp.step_size;
        inst.do_step(t, next - t, true).unwrap();
        let ks = motion.sample(t + (next - t));
        assert_eq!(get(&mut inst), expected_bits(&ks), "t = {next}");
        max_pitch = max_pitch.max(ks.rail.pitch_rad.abs());
        t = next;
    }
    FmiInstance::terminate(&mut inst).unwrap();
    println!(
        "fmi crate: {} communication points bit-identical to wave_motion; max |deck.pitch| = {max_pitch:.3e} rad",
        n + 1
    );
    assert!(max_pitch > 1e-4, "a semi-sub in Hs 2.5 m should pitch");

    // and the in-process reference table (PlatformMotion_ref.csv) is the same run
    let e = models::find("PlatformMotion").unwrap();
    let table = (e.run_in_process)(&exp).unwrap();
    assert_eq!(table.rows.len(), n + 1);
    let col = table.column("deck.pitch").unwrap();
    for (i, x) in col.iter().enumerate() {
        let ti = table.rows[i][0];
        assert!(
            (x - motion.sample(ti).rail.pitch_rad).abs() <= 1e-15,
            "ref table at {ti}"
        );
    }
}

/// Every preset, an explicit γ, oblique waves, an offset and turned rail, and
/// variable step sizes: the .so equals `sample(t)` bit for bit at every point.
#[test]
fn packaged_fmu_matches_wave_motion_for_all_presets() {
    let api = &binary("PlatformMotion").api;
    let mut cases = vec![];
    for preset in 1..=3 {
        let mut c = Case::semisub();
        c.preset = preset;
        c.seed = 3 + preset;
        cases.push(c);
    }
    let mut c = Case::semisub();
    c.gamma = 3.3;
    c.heading = 0.6;
    c.n = 57;
    c.rail = RailConfig {
        x_m: -12.0,
        y_m: 7.5,
        z_m: 11.0,
        axis_heading_rad: 0.4,
    };
    cases.push(c);
    let steps = [0.1, 0.01, 0.37, 1.0, 0.003];
    for (i, c) in cases.iter().enumerate() {
        let s = pm_slave(api, &format!("case{i}"));
        setup(&s, 5.0);
        c.apply(&s);
        enter_init(&s);
        exit_init(&s);
        let m = c.motion();
        let mut t = 5.0;
        // the sea's time is sea.t_start (0) + (t - startTime)
        let sea = |t: f64| 0.0 + (t - 5.0);
        assert_eq!(outputs_bits(&s), expected_bits(&m.sample(sea(t))), "{c:?}");
        let mut nonzero_roll = false;
        for j in 0..200 {
            let h = steps[j % steps.len()];
            s.do_step(t, h).unwrap();
            t += h;
            let k = m.sample(sea(t));
            assert_eq!(outputs_bits(&s), expected_bits(&k), "{c:?} t = {t}");
            nonzero_roll |= k.motion.disp[3] != 0.0;
        }
        assert_eq!(
            nonzero_roll,
            c.heading != 0.0,
            "roll only for oblique waves"
        );
    }
}

fn get_state(s: &Slave) -> sys::fmi2FMUstate {
    let mut st: sys::fmi2FMUstate = std::ptr::null_mut();
    ok(
        unsafe { (s.api.get_fmu_state.unwrap())(s.c, &mut st) },
        "get state",
        s,
    );
    st
}

fn serialize(s: &Slave, st: sys::fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    ok(
        unsafe { (s.api.serialized_fmu_state_size.unwrap())(s.c, st, &mut n) },
        "size",
        s,
    );
    let mut buf = vec![0u8; n];
    ok(
        unsafe { (s.api.serialize_fmu_state.unwrap())(s.c, st, buf.as_mut_ptr().cast(), n) },
        "serialize",
        s,
    );
    buf
}

#[test]
fn rollback_and_serialisation_are_bit_identical() {
    let api = &binary("PlatformMotion").api;
    let s = pm_slave(api, "rollback");
    setup(&s, 0.0);
    let mut c = Case::semisub();
    c.heading = 0.3;
    c.apply(&s);
    enter_init(&s);
    exit_init(&s);
    let mut t = 0.0;
    for _ in 0..100 {
        s.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    let t_saved = t;
    let state = get_state(&s);
    let bytes = serialize(&s, state);
    let run = |s: &Slave, mut t: f64| {
        let mut rec = vec![];
        for j in 0..60 {
            let h = if j % 3 == 0 { 0.05 } else { 0.1 };
            s.do_step(t, h).unwrap();
            t += h;
            rec.push(outputs_bits(s));
        }
        rec
    };
    let first = run(&s, t_saved);
    // roll back within the instance
    ok(
        unsafe { (s.api.set_fmu_state.unwrap())(s.c, state) },
        "set state",
        &s,
    );
    let k0 = Case {
        heading: 0.3,
        ..Case::semisub()
    }
    .motion()
    .sample(t_saved);
    assert_eq!(
        outputs_bits(&s),
        expected_bits(&k0),
        "outputs after rollback"
    );
    assert_eq!(run(&s, t_saved), first, "re-stepping after rollback");
    // deserialise into a fresh instance that never saw the parameters
    let other = pm_slave(api, "fresh");
    let mut st2: sys::fmi2FMUstate = std::ptr::null_mut();
    ok(
        unsafe {
            (api.deserialize_fmu_state.unwrap())(
                other.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut st2,
            )
        },
        "deserialize",
        &other,
    );
    ok(
        unsafe { (api.set_fmu_state.unwrap())(other.c, st2) },
        "set state",
        &other,
    );
    assert_eq!(other.get_f64("sea.heading").unwrap(), 0.3);
    assert_eq!(run(&other, t_saved), first, "after deserialisation");
    println!(
        "serialized PlatformMotion state: {} bytes; 60 re-stepped points bit-identical",
        bytes.len()
    );
    let mut st = state;
    unsafe { (api.free_fmu_state.unwrap())(s.c, &mut st) };
    unsafe { (api.free_fmu_state.unwrap())(other.c, &mut st2) };
}

#[test]
fn bad_parameters_fail_at_exit_initialization_naming_the_variable() {
    // Outside the declared [min, max] (issue 7: the declared range is the
    // accepted set): fmi2Set* rejects them, naming the range.
    let at_set: &[(&str, Value)] = &[
        ("sea.Hs", Value::Real(0.0)),
        ("sea.Hs", Value::Real(-1.5)),
        ("sea.Tp", Value::Real(0.0)),
        ("sea.Tp", Value::Real(-8.0)),
        ("platform.preset", Value::Integer(0)),
        ("platform.preset", Value::Integer(4)),
        ("sea.gamma", Value::Real(12.0)),
        ("sea.seed", Value::Integer(-1)),
        ("sea.landing_seed", Value::Integer(-2)),
        ("platform.viscous_damping_roll", Value::Real(-1.5)),
        ("sea.n_components", Value::Integer(0)),
        ("sea.n_components", Value::Integer(100_001)),
        ("sea.t_start", Value::Real(-0.1)),
        ("sea.t_start", Value::Real(1e6 + 1.0)),
    ];
    // Inside the declared range but rejected (the documented exception).
    let cases: &[(&str, Value, &str)] = &[
        ("sea.gamma", Value::Real(0.5), "1 <= sea.gamma <= 10"),
        (
            "platform.viscous_damping_pitch",
            Value::Real(-0.5),
            "-1 (the preset's value) or >= 0",
        ),
    ];
    let in_process = Fmi2Api::in_process::<PlatformMotion>();
    for (label, api) in [
        ("in-process", &in_process),
        ("so", &binary("PlatformMotion").api),
    ] {
        for (name, value) in at_set {
            let s = pm_slave(api, "bad");
            let e = s.set(name, value).unwrap_err();
            assert!(
                e.contains(name) && e.contains("outside ["),
                "{label} {name}: {e}"
            );
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let s = pm_slave(api, "bad");
            let e = s.set("sea.t_start", &Value::Real(x)).unwrap_err();
            assert!(
                e.contains("sea.t_start") && e.contains("not finite"),
                "{label} sea.t_start = {x}: {e}"
            );
        }
        for (name, value, allowed) in cases {
            let s = pm_slave(api, "bad");
            setup(&s, 0.0);
            s.set(name, value)
                .unwrap_or_else(|e| panic!("{label} {name}: set must be accepted: {e}"));
            enter_init(&s);
            let st = exit_init_status(&s);
            assert_eq!(st, sys::fmi2Status_fmi2Error, "{label} {name} = {value:?}");
            let log = s.sink.all();
            let err = log
                .iter()
                .find(|r| r.status == sys::fmi2Status_fmi2Error)
                .unwrap_or_else(|| panic!("{label} {name}: no error logged: {log:?}"));
            assert_eq!(err.category, "logStatusError");
            assert!(
                err.message
                    .contains(&format!("invalid parameter {name} = "))
                    && err.message.contains(allowed),
                "{label} {name}: message `{}` should name the variable and `{allowed}`",
                err.message
            );
            // the instance is in Error: no stepping
            let st = unsafe { (api.do_step.unwrap())(s.c, 0.0, 0.1, 1) };
            assert_eq!(st, sys::fmi2Status_fmi2Error);
        }
        // the defaults are valid
        let s = pm_slave(api, "good");
        setup(&s, 0.0);
        enter_init(&s);
        exit_init(&s);
    }
    let s = pm_slave(&in_process, "msg");
    s.set("sea.gamma", &Value::Real(0.5)).unwrap();
    enter_init(&s);
    exit_init_status(&s);
    println!(
        "example message: {}",
        s.sink
            .all()
            .iter()
            .find(|r| r.status == sys::fmi2Status_fmi2Error)
            .unwrap()
            .message
    );
}

// ------------------------------------------------ rigid motion, landing seed, damping

/// The in-process model with `set` applied, initialised at t = 0.
fn model_at_start(set: &[(u32, Value)]) -> PlatformMotion {
    let mut m = PlatformMotion::new(None);
    for (vr, v) in set {
        match v {
            Value::Real(x) => m.set_real(*vr, *x).unwrap(),
            Value::Integer(i) => m.set_integer(*vr, *i).unwrap(),
            _ => unreachable!(),
        }
    }
    m.exit_initialization(0.0).unwrap();
    m
}

/// `platform.*` are the rigid-body motion at the motion reference point in
/// the documented axes: the rail point's displacement, velocity and
/// acceleration follow from them by u = ξ + θ × r (x forward, y port, z up,
/// roll/pitch/yaw right-handed about x/y/z), and each rate is the time
/// derivative of its displacement (central differences).
#[test]
fn rigid_motion_outputs_follow_the_documented_conventions() {
    use elektrail_fmu::models::platform_motion::vr;
    // barge, oblique waves: all six DOFs move; rail point off every axis
    let (rx, ry, rz) = (12.0, -7.0, 4.0);
    let set = [
        (vr::PRESET, Value::Integer(1)),
        (vr::HEADING, Value::Real(0.7)),
        (vr::SEED, Value::Integer(5)),
        (vr::RAIL_X, Value::Real(rx)),
        (vr::RAIL_Y, Value::Real(ry)),
        (vr::RAIL_Z, Value::Real(rz)),
    ];
    let disp = [vr::SURGE, vr::SWAY, vr::HEAVE, vr::ROLL, vr::PITCH, vr::YAW];
    let rate = [
        vr::SURGE_RATE,
        vr::SWAY_RATE,
        vr::HEAVE_RATE,
        vr::ROLL_RATE,
        vr::PITCH_RATE,
        vr::YAW_RATE,
    ];
    let acc = [
        vr::SURGE_ACC,
        vr::SWAY_ACC,
        vr::HEAVE_ACC,
        vr::ROLL_ACC,
        vr::PITCH_ACC,
        vr::YAW_ACC,
    ];
    let dt = 1e-3;
    // three instances offset by dt, stepped together
    let mut m: Vec<PlatformMotion> = (0..3).map(|_| model_at_start(&set)).collect();
    for (i, mi) in m.iter_mut().enumerate() {
        if i > 0 {
            mi.do_step(0.0, i as f64 * dt).unwrap();
        }
    }
    let get = |m: &PlatformMotion, v: &[u32; 6]| -> [f64; 6] {
        std::array::from_fn(|j| m.get_real(v[j]).unwrap())
    };
    let (mut max_rate_err, mut max_acc_err, mut max_lever_err) = ([0.0f64; 6], [0.0f64; 6], 0.0f64);
    let (mut range, mut acc_range) = ([0.0f64; 6], [0.0f64; 6]);
    let mut t = [0.0, dt, 2.0 * dt];
    for _ in 0..300 {
        for (i, mi) in m.iter_mut().enumerate() {
            mi.do_step(t[i], 0.2).unwrap();
            t[i] += 0.2;
        }
        let (d0, d2) = (get(&m[0], &disp), get(&m[2], &disp));
        let (v0, v1, v2) = (get(&m[0], &rate), get(&m[1], &rate), get(&m[2], &rate));
        let (x, a) = (get(&m[1], &disp), get(&m[1], &acc));
        for j in 0..6 {
            range[j] = range[j].max(v1[j].abs());
            acc_range[j] = acc_range[j].max(a[j].abs());
            max_rate_err[j] = max_rate_err[j].max(((d2[j] - d0[j]) / (2.0 * dt) - v1[j]).abs());
            max_acc_err[j] = max_acc_err[j].max(((v2[j] - v0[j]) / (2.0 * dt) - a[j]).abs());
        }
        // u = ξ + θ × r at the rail point
        let u = [
            x[0] + x[4] * rz - x[5] * ry,
            x[1] + x[5] * rx - x[3] * rz,
            x[2] + x[3] * ry - x[4] * rx,
        ];
        for (k, vrk) in [vr::DISP_X, vr::DISP_Y, vr::DISP_Z].iter().enumerate() {
            max_lever_err = max_lever_err.max((m[1].get_real(*vrk).unwrap() - u[k]).abs());
        }
    }
    let e = |a: &[f64; 6]| a.map(|x| format!("{x:.1e}")).join(", ");
    println!(
        "max |rate| [{}]; central-difference error of the rates [{}], of the accelerations [{}]; lever arm {max_lever_err:.1e} m",
        e(&range),
        e(&max_rate_err),
        e(&max_acc_err)
    );
    for j in 0..6 {
        assert!(range[j] > 1e-5, "DOF {j} does not move: {range:?}");
        // O(ω² dt²/6) relative: < 1e-6 of the range for ω < 2.5 rad/s
        assert!(
            max_rate_err[j] < 1e-5 * range[j],
            "rate {j}: {max_rate_err:?}"
        );
    }
    for j in 0..6 {
        assert!(
            max_acc_err[j] < 1e-5 * acc_range[j],
            "acc {j}: {max_acc_err:?}"
        );
    }
    assert!(
        max_lever_err < 1e-12,
        "rail point vs platform.*: {max_lever_err}"
    );
}

/// The sea of `elektrail land --hs 2.5 --tp 8 --seed S` (the CLI's sea
/// defaults: semisub, 200 components, DNV γ, head seas, rail point
/// (20, 0, 15) m), built as `elektrail::cli::sea::SeaArgs::config` builds it.
fn land_sea() -> PlatformMotionConfig {
    let mut cfg = PlatformMotionConfig::preset(2.5, 8.0, PlatformPreset::SemiSub, 0).unwrap();
    cfg.rail = RailConfig {
        x_m: 20.0,
        y_m: 0.0,
        z_m: 15.0,
        axis_heading_rad: 0.0,
    };
    cfg
}

/// `sea.landing_seed` = S: the FMU's motion is the landing's. (1) Bit for
/// bit the `wave_motion` motion of the landing's sea with the phases of
/// `Seeds::split(S).sea`; (2) the deck pitch recorded by
/// `elektrail_offshore::land_with_trace(.., S)` itself (the landing samples
/// the platform every 0.2 s and interpolates quintically, docs/offshore-landing.md):
/// at every trace row from the release on, within the interpolation error,
/// and far from the sea of `sea.seed = S`.
#[test]
fn landing_seed_gives_the_sea_of_the_landing() {
    use elektrail_offshore::{land_with_trace, LandingInputs, Seeds, TracePhase};
    let api = &binary("PlatformMotion").api;
    for seed in [11u64, 3] {
        let mut cfg = land_sea();
        cfg.synthesis.seed = Seeds::split(seed).sea;
        let reference = wave_motion::PlatformMotion::new(cfg).unwrap();
        let inp = LandingInputs {
            sea: Some(land_sea()),
            ..LandingInputs::default()
        };
        let (record, trace) = land_with_trace(&inp, seed).unwrap();
        let rows: Vec<_> = trace
            .iter()
            .filter(|r| r.phase != TracePhase::Approach)
            .collect();
        assert!(
            rows.len() > 50,
            "seed {seed}: {} rows after the release",
            rows.len()
        );
        for landing_seed in [true, false] {
            let s = pm_slave(api, "landing-seed");
            setup(&s, 0.0);
            for (n, v) in [
                ("sea.Hs", Value::Real(2.5)),
                ("sea.Tp", Value::Real(8.0)),
                ("platform.preset", Value::Integer(2)),
                ("rail.x", Value::Real(20.0)),
                ("rail.z", Value::Real(15.0)),
                ("sea.seed", Value::Integer(seed as i32)),
                (
                    "sea.landing_seed",
                    Value::Integer(if landing_seed { seed as i32 } else { -1 }),
                ),
            ] {
                s.set(n, &v).unwrap();
            }
            enter_init(&s);
            exit_init(&s);
            let mut t = 0.0;
            let (mut max_d, mut max_d_node, mut n_node, mut max_pitch) =
                (0.0f64, 0.0f64, 0, 0.0f64);
            for r in &rows {
                s.do_step(t, r.t_s - t).unwrap();
                t = r.t_s;
                if landing_seed {
                    assert_eq!(
                        outputs_bits(&s),
                        expected_bits(&reference.sample(t)),
                        "seed {seed} t = {t}"
                    );
                }
                let d = (s.get_f64("deck.pitch").unwrap() - r.deck_pitch_rad).abs();
                max_d = max_d.max(d);
                max_pitch = max_pitch.max(r.deck_pitch_rad.abs());
                // rows on a synthesis node (multiples of deck_node_s): no interpolation
                let node = record.inputs.coupling.deck_node_s;
                if ((t / node).round() * node - t).abs() < 1e-9 {
                    n_node += 1;
                    max_d_node = max_d_node.max(d);
                }
            }
            println!(
                "seed {seed} ({:?}, first_failed {:?}), sea.landing_seed {}: {} rows t = {:.3}..{:.3} s, max |deck.pitch - landing| {max_d:.2e} rad ({n_node} node rows: {max_d_node:.2e}), max |pitch| {max_pitch:.2e} rad",
                record.result,
                record.first_failed,
                if landing_seed { seed as i64 } else { -1 },
                rows.len(),
                rows[0].t_s,
                rows[rows.len() - 1].t_s,
            );
            assert!(max_pitch > 1e-3, "the semisub pitches in Hs 2.5 m");
            if landing_seed {
                // quintic Hermite over 0.4 s nodes (the deck unit test asserts
                // < 3e-6 of the range for the motion); rounding at the nodes
                assert!(max_d < 3e-6 * max_pitch, "seed {seed}: {max_d:e}");
                assert!(
                    n_node >= 1 && max_d_node < 1e-15,
                    "seed {seed}: {n_node} nodes {max_d_node:e}"
                );
            } else {
                assert!(
                    max_d > 0.1 * max_pitch,
                    "sea.seed = S is not the landing's sea"
                );
            }
        }
    }
}

/// A campaign's sample seeds (u64, beyond FMI 2.0's 32-bit Integer) through
/// `sea.landing_seed_u64` (decimal text, as in samples.csv): bit for bit
/// the `wave_motion` motion with `Seeds::split(S).sea` and the `deck.pitch`
/// `land_with_trace(.., S)` records from the release on (within its
/// interpolation error, as `landing_seed_gives_the_sea_of_the_landing`),
/// with `sea.landing_seed` left at 5 (the String takes precedence);
/// `sea.landing_seed_u64 = "11"` is `sea.landing_seed = 11` bit for bit; bad
/// text is refused by fmi2SetString, naming the variable.
#[test]
fn campaign_seeds_beyond_32_bits_through_landing_seed_u64() {
    use elektrail_offshore::{land_with_trace, LandingInputs, Seeds, TracePhase};
    let api = &binary("PlatformMotion").api;
    let slave = |seed: &[(&str, Value)]| {
        let s = pm_slave(api, "seed-u64");
        setup(&s, 0.0);
        for (n, v) in [
            ("sea.Hs", Value::Real(2.5)),
            ("sea.Tp", Value::Real(8.0)),
            ("platform.preset", Value::Integer(2)),
            ("rail.x", Value::Real(20.0)),
            ("rail.z", Value::Real(15.0)),
        ]
        .iter()
        .chain(seed)
        {
            s.set(n, v).unwrap();
        }
        enter_init(&s);
        exit_init(&s);
        s
    };
    // samples 0 and 1 of examples/scenarios/small.toml (master_seed 7)
    for i in 0..2 {
        let seed = elektrail::campaign::seed::sample_seed(7, i);
        assert!(seed > u32::MAX as u64, "{seed} needs more than 32 bits");
        let mut cfg = land_sea();
        cfg.synthesis.seed = Seeds::split(seed).sea;
        let reference = wave_motion::PlatformMotion::new(cfg).unwrap();
        let inp = LandingInputs {
            sea: Some(land_sea()),
            ..LandingInputs::default()
        };
        let (record, trace) = land_with_trace(&inp, seed).unwrap();
        let s = slave(&[
            ("sea.landing_seed", Value::Integer(5)),
            ("sea.landing_seed_u64", Value::String(seed.to_string())),
        ]);
        assert_eq!(
            s.get_string("sea.landing_seed_u64").unwrap(),
            seed.to_string()
        );
        let (mut t, mut max_d, mut max_pitch, mut n) = (0.0, 0.0f64, 0.0f64, 0);
        for r in trace.iter().filter(|r| r.phase != TracePhase::Approach) {
            s.do_step(t, r.t_s - t).unwrap();
            t = r.t_s;
            assert_eq!(
                outputs_bits(&s),
                expected_bits(&reference.sample(t)),
                "seed {seed} t = {t}"
            );
            max_d = max_d.max((s.get_f64("deck.pitch").unwrap() - r.deck_pitch_rad).abs());
            max_pitch = max_pitch.max(r.deck_pitch_rad.abs());
            n += 1;
        }
        println!(
            "campaign seed {seed} ({:?}): {n} rows bit-identical to wave_motion, max |deck.pitch - landing| {max_d:.2e} rad (max |pitch| {max_pitch:.2e})",
            record.result
        );
        assert!(
            n > 50 && max_pitch > 1e-4,
            "{n} rows, max pitch {max_pitch:e}"
        );
        // quintic Hermite over 0.4 s nodes (the deck unit test: < 3e-6 of the range)
        assert!(max_d < 3e-6 * max_pitch, "seed {seed}: {max_d:e}");
    }
    // "11" is sea.landing_seed 11; sea.landing_seed 5 alone is another sea
    let a = slave(&[("sea.landing_seed", Value::Integer(11))]);
    let b = slave(&[
        ("sea.landing_seed", Value::Integer(5)),
        ("sea.landing_seed_u64", Value::String("11".into())),
    ]);
    let c = slave(&[("sea.landing_seed", Value::Integer(5))]);
    for k in 0..50 {
        let t = k as f64 * 0.1;
        for s in [&a, &b, &c] {
            s.do_step(t, 0.1).unwrap();
        }
    }
    assert_eq!(outputs_bits(&a), outputs_bits(&b));
    assert_ne!(outputs_bits(&a), outputs_bits(&c));
    for bad in [
        "-1",
        "+5",
        " 5",
        "5 ",
        "0x10",
        "1e9",
        "18446744073709551616",
        "eleven",
    ] {
        let s = pm_slave(api, "bad-seed");
        let e = s
            .set("sea.landing_seed_u64", &Value::String(bad.into()))
            .unwrap_err();
        assert!(
            e.contains("sea.landing_seed_u64") && e.contains("18446744073709551615"),
            "{bad:?}: {e}"
        );
    }
}

/// The 18 `platform.*` outputs in `RigidMotion` order (disp, vel, acc).
const RIGID: [&str; 18] = [
    "platform.surge",
    "platform.sway",
    "platform.heave",
    "platform.roll",
    "platform.pitch",
    "platform.yaw",
    "platform.surge_rate",
    "platform.sway_rate",
    "platform.heave_rate",
    "platform.roll_rate",
    "platform.pitch_rate",
    "platform.yaw_rate",
    "platform.surge_acc",
    "platform.sway_acc",
    "platform.heave_acc",
    "platform.roll_acc",
    "platform.pitch_acc",
    "platform.yaw_acc",
];

fn rigid_of(m: &wave_motion::RigidMotion) -> [f64; 18] {
    let mut x = [0.0; 18];
    x[..6].copy_from_slice(&m.disp);
    x[6..12].copy_from_slice(&m.vel);
    x[12..].copy_from_slice(&m.acc);
    x
}

/// PlatformMotion.fmu for the landing sea (`land_sea`, seed S through
/// `sea.landing_seed`) with `sea.t_start` and startTime `start`, initialised.
fn landing_sea_slave<'a>(api: &'a Fmi2Api, seed: u64, t_start: f64, start: f64) -> Slave<'a> {
    let s = pm_slave(api, "t-sea-start");
    setup(&s, start);
    for (n, v) in [
        ("sea.Hs", Value::Real(2.5)),
        ("sea.Tp", Value::Real(8.0)),
        ("platform.preset", Value::Integer(2)),
        ("rail.x", Value::Real(20.0)),
        ("rail.z", Value::Real(15.0)),
        ("sea.landing_seed", Value::Integer(seed as i32)),
        ("sea.t_start", Value::Real(t_start)),
    ] {
        s.set(n, &v).unwrap();
    }
    enter_init(&s);
    exit_init(&s);
    s
}

/// `sea.t_start` = `elektrail land --t-sea-start` (LandingInputs
/// `t_sea_start_s`): with 37.5 s the FMU's `platform.*` outputs are the
/// landing's platform motion: (1) bit for bit the landing's own deck sampler
/// at full rate (`DeckSampler` with `full_rate`: `sample(t_sea_start_s + τ)`)
/// for startTime 0, and within 1e-12 for startTime 100 s (the sea's time is
/// `sea.t_start + (t - startTime)`, rounded once more); (2) the sampler the
/// landing actually uses (0.4 s nodes, quintic Hermite): on the nodes within
/// 1e-12, between them within its interpolation error; (3) the `deck.pitch`
/// that `land_with_trace` records at every row from the release, as for
/// `sea.landing_seed` above, and far from it with `sea.t_start` = 0.
#[test]
fn sea_t_start_is_the_landings_t_sea_start() {
    use elektrail_offshore::landing_controller::LandingController;
    use elektrail_offshore::{land_with_trace, LandingInputs, TracePhase};
    let api = &binary("PlatformMotion").api;
    let (seed, t_sea) = (11u64, 37.5);
    let inp = LandingInputs {
        sea: Some(land_sea()),
        t_sea_start_s: t_sea,
        ..LandingInputs::default()
    };
    let mut ctl = LandingController::new(inp.clone(), seed, false).unwrap();
    let mut interpolated = ctl.motion_source_mut().clone();
    let mut full = interpolated.clone();
    full.full_rate = true;
    let (mut max_full_100, mut max_node) = (0.0f64, 0.0f64);
    // per output: the largest |value| and the largest interpolation error
    let (mut range, mut interp) = ([0.0f64; 18], [0.0f64; 18]);
    let (mut n, mut n_node) = (0, 0);
    for start in [0.0, 100.0] {
        let s = landing_sea_slave(api, seed, t_sea, start);
        let h = 0.02;
        let mut t = start;
        for k in 1..=600 {
            s.do_step(t, h).unwrap();
            t += h;
            // landing time τ: for startTime 0 the master time itself
            let tau = if start == 0.0 { t } else { k as f64 * h };
            let got: Vec<f64> = RIGID.iter().map(|n| s.get_f64(n).unwrap()).collect();
            let want = rigid_of(&full.rigid(tau));
            if start == 0.0 {
                for (i, name) in RIGID.iter().enumerate() {
                    assert_eq!(got[i].to_bits(), want[i].to_bits(), "{name} at τ = {tau}");
                }
                let lin = rigid_of(&interpolated.rigid(tau));
                let node = inp.coupling.deck_node_s;
                let on_node = ((tau / node).round() * node - tau).abs() < 1e-9;
                for i in 0..18 {
                    let d = (got[i] - lin[i]).abs();
                    range[i] = range[i].max(want[i].abs());
                    interp[i] = interp[i].max(d);
                    if on_node {
                        max_node = max_node.max(d);
                    }
                }
                n += 1;
                n_node += on_node as usize;
            } else {
                for i in 0..18 {
                    max_full_100 = max_full_100.max((got[i] - want[i]).abs());
                }
            }
        }
    }
    // the largest interpolation error relative to its output's range
    let max_interp = (0..18).map(|i| interp[i] / range[i]).fold(0.0f64, f64::max);
    println!(
        "sea.t_start 37.5 s, seed {seed}: {n} points bit-identical to the landing's sampler at full rate (startTime 0); startTime 100 s: max |Δ| {max_full_100:.2e}; the landing's interpolating sampler: {n_node} nodes max |Δ| {max_node:.2e}, max error / range of its output {max_interp:.2e}"
    );
    assert!(max_full_100 <= 1e-12, "startTime 100: {max_full_100:e}");
    assert!(
        n_node >= 25 && max_node <= 1e-12,
        "{n_node} nodes: {max_node:e}"
    );
    // 0.4 s nodes: measured 3.2e-5 (the acceleration's h⁴; 0.2 s: 2e-6)
    assert!(max_interp < 1e-4, "interpolation: {max_interp:e}");
    // (3) the deck pitch the landing records
    let (record, trace) = land_with_trace(&inp, seed).unwrap();
    let rows: Vec<_> = trace
        .iter()
        .filter(|r| r.phase != TracePhase::Approach)
        .collect();
    assert!(rows.len() > 50, "{} rows after the release", rows.len());
    for t_start in [t_sea, 0.0] {
        let s = landing_sea_slave(api, seed, t_start, 0.0);
        let (mut t, mut max_d, mut max_pitch) = (0.0, 0.0f64, 0.0f64);
        for r in &rows {
            s.do_step(t, r.t_s - t).unwrap();
            t = r.t_s;
            max_d = max_d.max((s.get_f64("deck.pitch").unwrap() - r.deck_pitch_rad).abs());
            max_pitch = max_pitch.max(r.deck_pitch_rad.abs());
        }
        println!(
            "land --t-sea-start {t_sea} --seed {seed} ({:?}): sea.t_start {t_start}: max |deck.pitch - landing| {max_d:.2e} rad over {} rows (max |pitch| {max_pitch:.2e} rad)",
            record.result,
            rows.len()
        );
        assert!(max_pitch > 1e-3);
        if t_start == t_sea {
            assert!(max_d < 1e-7 * max_pitch, "{max_d:e}");
        } else {
            assert!(
                max_d > 0.1 * max_pitch,
                "sea.t_start = 0 is another part of the sea"
            );
        }
    }
}

/// `platform.viscous_damping_*`: -1 keeps the preset's value (bit-identical
/// to the default table), a value goes through
/// `PlatformPreset::response_with_damping` (bit-identical to the table built
/// there with the other DOFs at the preset's values), and more pitch damping
/// gives less pitch (barge, head seas Hs 2 m, Tp 8 s, significant pitch
/// 2√m0 over 0..600 s).
#[test]
fn viscous_damping_parameters_reach_the_table() {
    let api = &binary("PlatformMotion").api;
    let barge = PlatformPreset::Barge;
    let b0 = barge.hydro_db().unwrap().viscous_damping;
    let motion_with = |b_v: Option<[f64; 6]>| {
        let mut cfg = PlatformMotionConfig::preset(2.0, 8.0, barge, 7).unwrap();
        if let Some(b) = b_v {
            cfg.response = barge.response_with_damping(&b).unwrap();
        }
        wave_motion::PlatformMotion::new(cfg).unwrap()
    };
    let run = |damping: &[(&str, f64)], reference: &wave_motion::PlatformMotion| -> f64 {
        let s = pm_slave(api, "damping");
        setup(&s, 0.0);
        for (n, v) in [
            ("sea.Hs", Value::Real(2.0)),
            ("sea.Tp", Value::Real(8.0)),
            ("platform.preset", Value::Integer(1)),
            ("sea.seed", Value::Integer(7)),
        ] {
            s.set(n, &v).unwrap();
        }
        for (n, v) in damping {
            s.set(n, &Value::Real(*v)).unwrap();
        }
        enter_init(&s);
        for (n, v) in damping {
            assert_eq!(s.get_f64(n).unwrap(), *v, "{n} reads back");
        }
        exit_init(&s);
        let (mut t, mut sum2, mut n) = (0.0, 0.0, 0);
        for _ in 0..1200 {
            s.do_step(t, 0.5).unwrap();
            t += 0.5;
            assert_eq!(
                outputs_bits(&s),
                expected_bits(&reference.sample(t)),
                "t = {t}"
            );
            let p = s.get_f64("platform.pitch").unwrap();
            sum2 += p * p;
            n += 1;
        }
        4.0 * (sum2 / n as f64).sqrt()
    };
    let default = run(&[], &motion_with(None));
    let unset = run(
        &[("platform.viscous_damping_pitch", -1.0)],
        &motion_with(None),
    );
    assert_eq!(default, unset);
    let explicit: Vec<(&str, f64)> = [
        "platform.viscous_damping_surge",
        "platform.viscous_damping_sway",
        "platform.viscous_damping_heave",
        "platform.viscous_damping_roll",
        "platform.viscous_damping_pitch",
        "platform.viscous_damping_yaw",
    ]
    .into_iter()
    .zip(b0)
    .collect();
    assert_eq!(
        run(&explicit, &motion_with(Some(b0))),
        default,
        "the preset's values set explicitly"
    );
    let mut b = b0;
    let mut pitch = vec![];
    for f in [0.0, 2.0, 4.0] {
        b[4] = f * b0[4];
        pitch.push(run(
            &[("platform.viscous_damping_pitch", b[4])],
            &motion_with(Some(b)),
        ));
    }
    println!(
        "barge Hs 2 m Tp 8 s head seas, significant pitch: B_v,pitch 0 / 1 / 2 / 4 x the preset's {:.3e} N m s/rad: {:.3} / {:.3} / {:.3} / {:.3} deg",
        b0[4],
        pitch[0].to_degrees(),
        default.to_degrees(),
        pitch[1].to_degrees(),
        pitch[2].to_degrees()
    );
    assert!(
        pitch[0] > default && default > pitch[1] && pitch[1] > pitch[2],
        "{pitch:?} vs {default}"
    );
}

// ---------------------------------------------------------------- coupling

const H: f64 = 0.01;
const T_END: f64 = 4.0;

/// One communication point of a coupled run.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Row {
    t: f64,
    pitch: f64,
    accel_along: f64,
    accel_normal: f64,
    x: f64,
    v: f64,
    a: f64,
    phase: i32,
}

/// Master over the two packaged FMUs: at each communication point t_n read
/// PlatformMotion's deck.* outputs, set them as ElektRail's inputs (held over
/// the step: zero-order hold), then step both from t_n to t_{n+1}.
/// `deck = None`: ElektRail alone on fixed ground.
fn co_simulate(deck: Option<Case>) -> Vec<Row> {
    let er_api = &binary("ElektRail").api;
    let pm_api = &binary("PlatformMotion").api;
    let er = er_slave(er_api, "carriage");
    let pm = deck.map(|c| {
        let s = pm_slave(pm_api, "deck");
        setup(&s, 0.0);
        c.apply(&s);
        enter_init(&s);
        s
    });
    setup(&er, 0.0);
    er.set("operation", &Value::Integer(1)).unwrap();
    enter_init(&er);
    if let Some(pm) = &pm {
        exit_init(pm);
    }
    let connect = |er: &Slave| -> [f64; 3] {
        let mut d = [0.0; 3];
        if let Some(pm) = &pm {
            for (i, n) in ["deck.pitch", "deck.accel_along", "deck.accel_normal"]
                .iter()
                .enumerate()
            {
                d[i] = pm.get_f64(n).unwrap();
                er.set(n, &Value::Real(d[i])).unwrap();
            }
        }
        d
    };
    connect(&er);
    exit_init(&er);
    let n = (T_END / H).round() as usize;
    let mut rows = vec![];
    let mut t = 0.0;
    for k in 0..n {
        let d = connect(&er);
        let next = (k + 1) as f64 * H;
        er.do_step(t, next - t).unwrap();
        if let Some(pm) = &pm {
            pm.do_step(t, next - t).unwrap();
        }
        t = next;
        rows.push(Row {
            t,
            pitch: d[0],
            accel_along: d[1],
            accel_normal: d[2],
            x: er.get_f64("carriage.x").unwrap(),
            v: er.get_f64("carriage.v").unwrap(),
            a: er.get_f64("carriage.a").unwrap(),
            phase: er.get_f64("phase").unwrap() as i32,
        });
    }
    rows
}

/// The same coupling in-process: `wave_motion::PlatformMotion::sample` at the
/// communication points, held over each step, driving `elektrail_model::Run`
/// configured like ElektRail.fmu's defaults.
fn couple_in_process(c: Case) -> Vec<Row> {
    let motion = c.motion();
    let params = Parameters {
        eom_form: EomForm::Consistent,
        ..Parameters::default()
    };
    params.validate().unwrap();
    let cfg = RunConfig {
        x_br_i: default_x_br_i(&params).unwrap(),
        params,
        operation: Operation::Landing,
        tol: Tolerances {
            rtol: 1e-10,
            atol: 1e-10,
            ..Tolerances::default()
        },
    };
    let mut run = Run::new(cfg).unwrap();
    let n = (T_END / H).round() as usize;
    let mut rows = vec![];
    let mut t_deck = 0.0; // PlatformMotion's latest communication point
    let mut t = 0.0;
    for k in 0..n {
        let s = motion.sample(t_deck);
        let inputs = Inputs {
            env: Environment {
                pitch: s.rail.pitch_rad,
                accel_along: s.rail.accel_along,
                accel_normal: s.rail.accel_normal,
                headwind: 0.0,
            },
            motor_external: false,
            motor_force_cmd: 0.0,
        };
        let next = (k + 1) as f64 * H;
        run.advance(run.t + (next - t), &inputs).unwrap();
        t_deck = t + (next - t);
        t = next;
        let o = run.outputs(&inputs);
        rows.push(Row {
            t,
            pitch: inputs.env.pitch,
            accel_along: inputs.env.accel_along,
            accel_normal: inputs.env.accel_normal,
            x: o.x,
            v: o.v,
            a: o.a,
            phase: o.phase,
        });
    }
    rows
}

fn stop_time(rows: &[Row]) -> f64 {
    rows.iter().find(|r| r.phase == 6).expect("landing stops").t
}

#[test]
fn coupled_landing_on_a_moving_deck() {
    let case = Case::semisub();
    let moving = co_simulate(Some(case));
    let fixed = co_simulate(None);
    let last = moving.last().unwrap();
    assert_eq!(last.phase, 6, "the landing completes on the moving deck");
    assert_eq!(fixed.last().unwrap().phase, 6);
    assert!(
        moving.iter().all(|r| r.phase != 7),
        "no failed phase on the way"
    );

    // 1. the FMU coupling equals the in-process coupling
    let reference = couple_in_process(case);
    let mut worst: f64 = 0.0;
    for (a, b) in moving.iter().zip(&reference) {
        assert_eq!(a.t, b.t);
        assert_eq!(a.phase, b.phase, "phase at t = {}", a.t);
        for (p, q) in [
            (a.pitch, b.pitch),
            (a.accel_along, b.accel_along),
            (a.accel_normal, b.accel_normal),
            (a.x, b.x),
            (a.v, b.v),
            (a.a, b.a),
        ] {
            worst = worst.max((p - q).abs());
        }
    }
    assert!(worst <= 1e-9, "FMUs vs in-process coupling: {worst:e}");

    // 2. the deck changes the landing by a plausible small amount. The deck adds
    // at most a_deck = g|sin pitch| + |accel_along| + mu (|accel_normal|) per unit
    // mass to the carriage's acceleration; over the run (duration T) that moves
    // the stopping point by at most about a_deck T^2 / 2.
    let (g, mu) = (9.81, 0.1);
    let a_deck = moving
        .iter()
        .map(|r| g * r.pitch.sin().abs() + r.accel_along.abs() + mu * r.accel_normal.abs())
        .fold(0.0, f64::max);
    let t_stop = stop_time(&moving);
    let dx = last.x - fixed.last().unwrap().x;
    let dv_max = moving
        .iter()
        .zip(&fixed)
        .map(|(a, b)| (a.v - b.v).abs())
        .fold(0.0, f64::max);
    let bound = 0.5 * a_deck * t_stop * t_stop;
    println!(
        "moving deck: max |deck.pitch| = {:.3e} rad, max |accel_along| = {:.3e}, max |accel_normal| = {:.3e} m/s2 (a_deck <= {a_deck:.3e})",
        moving.iter().map(|r| r.pitch.abs()).fold(0.0, f64::max),
        moving.iter().map(|r| r.accel_along.abs()).fold(0.0, f64::max),
        moving.iter().map(|r| r.accel_normal.abs()).fold(0.0, f64::max),
    );
    println!(
        "stop at x = {:.6} m, t = {t_stop:.2} s (fixed ground: x = {:.6} m, t = {:.2} s); dx = {dx:.3e} m (bound {bound:.3e}), max |dv| = {dv_max:.3e} m/s; FMUs vs in-process max |diff| = {worst:e}",
        last.x,
        fixed.last().unwrap().x,
        stop_time(&fixed)
    );
    assert!(dx.abs() > 1e-6, "the deck motion must change the landing");
    assert!(dx.abs() <= bound, "dx = {dx} exceeds {bound}");
    assert!(dv_max <= a_deck * t_stop, "dv = {dv_max}");
}

/// fmpy cross-check (when `ELEKTRAIL_PYTHON` points to a Python with fmpy
/// 0.3.22; skipped otherwise, `ELEKTRAIL_REQUIRE_FMPY=1` makes that a failure):
/// `validate_fmu` reports nothing for PlatformMotion.fmu, and
/// `examples/coupled_landing.py` (fmpy's FMU2Slave master) writes the same
/// coupled landing as the Rust master above.
#[test]
fn fmpy_coupled_landing_example_matches_rust_master() {
    let Some(py) = std::env::var_os("ELEKTRAIL_PYTHON") else {
        assert!(
            std::env::var_os("ELEKTRAIL_REQUIRE_FMPY").is_none(),
            "ELEKTRAIL_REQUIRE_FMPY is set but ELEKTRAIL_PYTHON is not"
        );
        eprintln!("skipped: ELEKTRAIL_PYTHON not set");
        return;
    };
    let pm = fmu("PlatformMotion");
    let dir = fmu("ElektRail").parent().unwrap().to_path_buf();
    let run = |args: &[&std::ffi::OsStr]| {
        let out = std::process::Command::new(&py)
            .args(args)
            .output()
            .expect("running python");
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.status.success(), "{args:?} failed:\n{text}");
        text
    };
    let v = run(&[
        "-c".as_ref(),
        "import sys; from fmpy.validation import validate_fmu; p = validate_fmu(sys.argv[1]); print(p); sys.exit(1 if p else 0)".as_ref(),
        pm.as_os_str(),
    ]);
    assert_eq!(v.trim(), "[]", "validate_fmu: {v}");
    let script = elektrail_fmu::packaging::workspace_root().join("examples/coupled_landing.py");
    let csv_path = test_dir().join("coupled_landing.csv");
    let text = run(&[
        script.as_os_str(),
        "--fmu-dir".as_ref(),
        dir.as_os_str(),
        "--csv".as_ref(),
        csv_path.as_os_str(),
    ]);
    println!("{text}");
    let rust = co_simulate(Some(Case::semisub()));
    let mut rdr = csv::Reader::from_path(&csv_path).unwrap();
    let mut n = 0;
    for (rec, r) in rdr.records().zip(&rust) {
        let f: Vec<f64> = rec.unwrap().iter().map(|s| s.parse().unwrap()).collect();
        let expect = [
            r.t,
            r.pitch,
            r.accel_along,
            r.accel_normal,
            r.x,
            r.v,
            r.a,
            r.phase as f64,
        ];
        for (j, (a, b)) in f.iter().zip(expect).enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "column {j} at t = {}", r.t);
        }
        n += 1;
    }
    assert_eq!(n, rust.len());
}
