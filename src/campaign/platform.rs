//! The platform of a campaign scenario: a preset (`platform = "semisub"`)
//! or an RAO table file (`rao_csv = "FILE"`, `rao_mirror = true`: the shared
//! sea options' `--rao-csv FILE [--rao-mirror]`, src/cli/sea.rs), read once,
//! its text recorded in campaign.json (`scenario_files`) so that a campaign
//! is finalised, merged and resumed from the record, bit for bit.

use std::collections::BTreeMap;
use std::path::Path;

/// Largest RAO table file a scenario may name (its text is recorded in
/// campaign.json): the shared sea options' bound.
pub use crate::cli::sea::MAX_RAO_CSV_BYTES;

/// The platform of a scenario: a preset (`platform`), or an RAO table CSV
/// (`rao_csv`, `rao_mirror`: the shared sea options' `--rao-csv FILE
/// [--rao-mirror]`).
#[derive(Debug, Clone, PartialEq)]
pub enum Platform {
    Preset(wave_motion::PlatformPreset),
    RaoCsv(Box<RaoCsv>),
}

/// An RAO table CSV named by a scenario, read once: the path as written
/// (relative to the scenario file), its text (recorded in campaign.json, so
/// `--resume` and `merge` refuse a changed file and `finalise` needs no file),
/// and the table parsed by [`crate::cli::sea::rao_csv_response`].
#[derive(Debug, Clone, PartialEq)]
pub struct RaoCsv {
    /// `rao_csv` as written in the scenario.
    pub path: String,
    /// The file's text.
    pub text: String,
    /// `rao_mirror`: the table is completed by β → −β.
    pub mirror: bool,
    /// The parsed table.
    pub response: wave_motion::ResponseModel,
    /// The table's period range [s]: 2π/ω over the frequencies every DOF
    /// table given covers (the largest first ω … the smallest last ω); a
    /// sea state's Tp must lie in it
    /// ([`check_sea_state`](super::scenario::check_sea_state)).
    pub period_range_s: (f64, f64),
    /// Hash of (text, mirror), this process only: the memo key of
    /// [`check_sea_state`](super::scenario::check_sea_state).
    key: u64,
}

impl Platform {
    /// `semisub`, …, or `RAO table PATH` (` (mirrored)`).
    pub fn name(&self) -> String {
        match self {
            Platform::Preset(p) => p.name().to_string(),
            Platform::RaoCsv(t) => format!(
                "RAO table {}{}",
                t.path,
                if t.mirror { " (mirrored)" } else { "" }
            ),
        }
    }

    /// The files the platform reads, by the path as written in the scenario
    /// → their text (campaign.json's `scenario_files`).
    pub fn files(&self) -> BTreeMap<String, String> {
        match self {
            Platform::Preset(_) => Default::default(),
            Platform::RaoCsv(t) => [(t.path.clone(), t.text.clone())].into(),
        }
    }

    /// The memo key of a platform (this process only).
    pub(super) fn key(&self) -> PlatformKey {
        match self {
            Platform::Preset(p) => PlatformKey::Preset(*p),
            Platform::RaoCsv(t) => PlatformKey::Table(t.key),
        }
    }
}

/// [`Platform::key`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum PlatformKey {
    Preset(wave_motion::PlatformPreset),
    Table(u64),
}

impl RaoCsv {
    /// Parse `text` (the file `path` as written; `shown` names it in errors).
    pub(super) fn new(
        path: &str,
        shown: &str,
        text: String,
        mirror: bool,
    ) -> Result<RaoCsv, String> {
        let response = crate::cli::sea::rao_csv_response(&text, shown, mirror).map_err(|e| {
            if !mirror && e.contains("headings cover only") {
                format!("{e} (in a scenario: `rao_mirror = true`)")
            } else {
                e
            }
        })?;
        let wave_motion::ResponseModel::Table(set) = &response else {
            unreachable!("rao_csv_response gives a table")
        };
        // the frequencies every DOF table covers (the parser refuses an empty table)
        let (mut w_lo, mut w_hi) = (0.0_f64, f64::INFINITY);
        for t in wave_motion::Dof::ALL.iter().filter_map(|&d| set.get(d)) {
            w_lo = w_lo.max(t.omegas()[0]);
            w_hi = w_hi.min(t.omega_max());
        }
        if !(w_lo <= w_hi && w_hi.is_finite()) {
            return Err(format!(
                "{shown}: the DOF tables share no frequency (they cover omega {w_lo} … {w_hi} rad/s together): no sea state's peak period lies in every table"
            ));
        }
        let two_pi = 2.0 * std::f64::consts::PI;
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        (&text, mirror).hash(&mut h);
        Ok(RaoCsv {
            path: path.to_string(),
            text,
            mirror,
            response,
            period_range_s: (two_pi / w_hi, two_pi / w_lo),
            key: h.finish(),
        })
    }
}

/// Where a scenario's files (`rao_csv`) come from.
#[derive(Clone, Copy)]
pub(super) enum Files<'a> {
    /// Read relative to the scenario file's directory.
    Disk,
    /// Recorded (campaign.json's `scenario_files`): path as written → text.
    Recorded(&'a BTreeMap<String, String>),
    /// From the disk, or, where the file does not exist, recorded (`--resume`
    /// of a campaign whose table file is gone).
    DiskElseRecorded(&'a BTreeMap<String, String>),
}

/// A file the scenario names: `path` as written, relative to the scenario
/// `file`'s directory, taken from `files`. Returns the name to show in
/// errors, the text, and a warning when a recorded text replaced a missing
/// file.
pub(super) fn read(
    path: &str,
    file: &str,
    files: Files,
) -> Result<(String, String, Option<String>), String> {
    if path.trim().is_empty() {
        return Err("empty path".into());
    }
    let recorded = |m: &BTreeMap<String, String>| {
        m.get(path)
            .cloned()
            .ok_or_else(|| format!("{path}: not among the recorded scenario files"))
    };
    let disk = match files {
        Files::Recorded(m) => return Ok((path.to_string(), recorded(m)?, None)),
        Files::Disk | Files::DiskElseRecorded(_) => {
            Path::new(file).parent().unwrap_or(Path::new("")).join(path)
        }
    };
    let shown = disk.display().to_string();
    if let Files::DiskElseRecorded(m) = files {
        if m.contains_key(path) && !disk.exists() {
            let w = format!(
                "{shown} does not exist: the table recorded in the campaign's campaign.json is used"
            );
            return Ok((path.to_string(), recorded(m)?, Some(w)));
        }
    }
    // bounded: `rao_csv = "/dev/zero"` must fail, not exhaust memory
    Ok((shown, crate::cli::sea::read_rao_csv(&disk)?, None))
}
