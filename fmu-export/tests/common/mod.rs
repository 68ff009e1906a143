//! Shared test helpers: package each FMU (Oscillator, ElektRail, ...) once per
//! test binary.
#![allow(dead_code)]

pub mod bad_calls;

use elektrail_fmu::models;
use elektrail_fmu::packaging::{build_and_package, Profile};
use std::path::PathBuf;
use std::sync::OnceLock;

/// `<target-dir>` of the running test binary (`<target>/<profile>/deps/<exe>`).
pub fn target_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf()
}

/// `<target>/fmu-test-<profile>/`: where the tests package and extract FMUs.
pub fn test_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .file_name()
        .unwrap()
        .to_owned();
    target_dir().join(format!("fmu-test-{}", profile.to_string_lossy()))
}

/// Build (same profile as the tests) and package Oscillator.fmu into
/// [`test_dir`]; returns the .fmu path.
pub fn oscillator_fmu() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let entry = models::find("Oscillator").unwrap();
        let out = test_dir();
        build_and_package(&entry, &Profile::of_current_exe(), &out)
            .expect("packaging Oscillator.fmu")
    })
    .clone()
}

/// Extract the FMU into `<test_dir>/<name>/` and return the directory.
pub fn extracted(name: &str) -> PathBuf {
    use std::collections::HashMap;
    use std::sync::Mutex;
    static DIRS: OnceLock<Mutex<HashMap<String, PathBuf>>> = OnceLock::new();
    let mut dirs = DIRS.get_or_init(Default::default).lock().unwrap();
    if let Some(d) = dirs.get(name) {
        return d.clone();
    }
    let fmu = oscillator_fmu();
    let dir = test_dir().join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let f = std::fs::File::open(&fmu).unwrap();
    zip::ZipArchive::new(f).unwrap().extract(&dir).unwrap();
    dirs.insert(name.to_string(), dir.clone());
    dir
}

pub fn extracted_so(name: &str) -> PathBuf {
    extracted(name).join("binaries/linux64/Oscillator.so")
}

/// Build (same profile as the tests) and package `<model>.fmu` of any registered
/// model into [`test_dir`], once per test binary; returns the .fmu path.
pub fn model_fmu(model: &str) -> PathBuf {
    use std::collections::HashMap;
    use std::sync::Mutex;
    static FMUS: OnceLock<Mutex<HashMap<String, PathBuf>>> = OnceLock::new();
    let mut fmus = FMUS.get_or_init(Default::default).lock().unwrap();
    if let Some(p) = fmus.get(model) {
        return p.clone();
    }
    let entry = models::find(model).unwrap_or_else(|| panic!("{model} is not registered"));
    let p = build_and_package(&entry, &Profile::of_current_exe(), &test_dir())
        .unwrap_or_else(|e| panic!("packaging {model}.fmu: {e}"));
    fmus.insert(model.to_string(), p.clone());
    p
}

/// Extract `<model>.fmu` into `<test_dir>/<dir>/` (once) and return the path of
/// its `binaries/linux64/<model>.so`.
pub fn extracted_model_so(model: &str, dir: &str) -> PathBuf {
    use std::collections::HashMap;
    use std::sync::Mutex;
    static DIRS: OnceLock<Mutex<HashMap<String, PathBuf>>> = OnceLock::new();
    let fmu = model_fmu(model);
    let mut dirs = DIRS.get_or_init(Default::default).lock().unwrap();
    let so = |d: &PathBuf| d.join(format!("binaries/linux64/{model}.so"));
    if let Some(d) = dirs.get(dir) {
        return so(d);
    }
    let d = test_dir().join(dir);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let f = std::fs::File::open(&fmu).unwrap();
    zip::ZipArchive::new(f).unwrap().extract(&d).unwrap();
    dirs.insert(dir.to_string(), d.clone());
    so(&d)
}

/// Run `f` against the generic in-process functions of `M` and against the
/// packaged `<model>.so` (extracted into `<test_dir>/<dir>/`).
pub fn with_both<M: elektrail_fmu::CoSimModel>(
    dir: &str,
    f: impl Fn(&elektrail_fmu::harness::Fmi2Api),
) {
    use elektrail_fmu::harness::Fmi2Api;
    let inproc = Fmi2Api::in_process::<M>();
    f(&inproc);
    let so = extracted_model_so(M::MODEL_NAME, dir);
    let lib = unsafe { Fmi2Api::load(&so) }.unwrap();
    f(&lib.api);
}

/// A fresh instance of `M` named "inst" with a log sink.
pub fn slave<M: elektrail_fmu::CoSimModel>(
    api: &elektrail_fmu::harness::Fmi2Api,
) -> elektrail_fmu::harness::Slave<'_> {
    elektrail_fmu::harness::Slave::instantiate(api, M::variables(), &M::guid(), None, "inst")
        .unwrap()
}
