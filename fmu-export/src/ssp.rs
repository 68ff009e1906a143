//! `OffshoreLanding.ssp`: an SSP 1.0 package (Modelica Association, System
//! Structure and Parameterization 1.0; schemas vendored in
//! `fmu-export/schema/ssp1/`, tag v1.0.1) of the shipped FMUs: a
//! `SystemStructure.ssd` with one component per FMU, its connectors (every
//! input, output and parameter, from the variable tables, Real connectors
//! with their unit), the connections, inline parameter bindings and the
//! `ssd:Units` the connectors name (SI base-unit exponents, the same
//! definitions as the FMUs' `UnitDefinitions`), plus `resources/<M>.fmu`.
//!
//! The system is the offshore landing of `elektrail land --seed 11` with
//! the CLI's sea defaults: UavApproach's aircraft (`uav.*`), measured track
//! (`nav.*`) and headwind and PlatformMotion's 6-DOF rigid motion
//! (`platform.*`) drive ElektRail's landing mode (`operation = 3`: the
//! landing's synchronisation controller and capture judgement), whose
//! `wave_off` and step schedule (`landing.planned`, `landing.fine_from`,
//! `landing.window_end`: the aircraft steps on the landing's grid) drive
//! UavApproach's. The bindings make the three FMUs the
//! landing's: the same seed (PlatformMotion through `sea.landing_seed`), the
//! same rail point on both PlatformMotion and ElektRail, the same wind
//! profile on both UavApproach and ElektRail, and `solver.rtol` = the
//! landing's `coupling.rtol`.

use crate::models::ModelEntry;
use crate::variables::{Causality, VarType};
use crate::xml::{base_unit_attributes, escape, fmt_real};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// A parameter value bound in the SSD.
#[derive(Clone, Debug, PartialEq)]
pub enum Bound {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One connection: (start component, output) → (end component, input).
pub type Connection = (&'static str, &'static str, &'static str, &'static str);

/// UavApproach's outputs that ElektRail's landing mode takes, same names.
const UAV_TO_ELEKTRAIL: [&str; 18] = [
    "uav.x",
    "uav.y",
    "uav.z",
    "uav.vx",
    "uav.vy",
    "uav.vz",
    "uav.roll",
    "uav.pitch",
    "uav.yaw",
    "nav.valid",
    "nav.x",
    "nav.y",
    "nav.z",
    "nav.vx",
    "nav.vy",
    "nav.vz",
    "nav.yaw",
    "nav.t_sample",
];

/// PlatformMotion's rigid-motion outputs that ElektRail's landing mode takes.
const PLATFORM_TO_ELEKTRAIL: [&str; 18] = [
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

/// The connections of the offshore-landing system (each output to the
/// input of the same name): UavApproach → ElektRail `uav.*`, `nav.*`,
/// `wind.headwind`; PlatformMotion → ElektRail `platform.*`; ElektRail →
/// UavApproach `wave_off` and the step schedule `landing.planned`,
/// `landing.fine_from`, `landing.window_end` ([`ELEKTRAIL_TO_UAV`]).
pub fn connections() -> Vec<Connection> {
    let mut c: Vec<Connection> = UAV_TO_ELEKTRAIL
        .iter()
        .chain(&["wind.headwind"])
        .map(|n| ("UavApproach", *n, "ElektRail", *n))
        .collect();
    c.extend(
        PLATFORM_TO_ELEKTRAIL
            .iter()
            .map(|n| ("PlatformMotion", *n, "ElektRail", *n)),
    );
    c.extend(
        ELEKTRAIL_TO_UAV
            .iter()
            .map(|n| ("ElektRail", *n, "UavApproach", *n)),
    );
    c
}

/// ElektRail's outputs UavApproach takes: the wave-off command and the
/// landing's step schedule (the aircraft steps on the landing's grid).
pub const ELEKTRAIL_TO_UAV: [&str; 4] = [
    "wave_off",
    "landing.planned",
    "landing.fine_from",
    "landing.window_end",
];

/// The landing seed the system is bound to (`elektrail land --seed`'s default).
pub const SEED: i32 = 11;

/// The parameter bindings: the CLI's sea defaults (Hs 2.5 m, Tp 8 s,
/// semi-submersible, rail point (20, 0, 15) m, on PlatformMotion and on
/// ElektRail), the landing seed [`SEED`] (UavApproach `seed`,
/// PlatformMotion `sea.landing_seed`), the aircraft's height reference over
/// the sea as the landing sets it (rail.z + interface height 1 m = 16 m, on
/// UavApproach and ElektRail), calm air on both, ElektRail's landing mode
/// (`operation` 3) with the landing's carriage tolerance (`solver.rtol` =
/// `Coupling::default().rtol` = 1e-4).
pub fn bindings() -> Vec<(&'static str, Vec<(&'static str, Bound)>)> {
    let rail = [("rail.x", 20.0), ("rail.y", 0.0), ("rail.z", 15.0)];
    let wind = [
        ("wind.origin_height", 16.0),
        ("wind.w20", 0.0),
        ("wind.from", 0.0),
    ];
    let real = |v: &[(&'static str, f64)]| -> Vec<(&'static str, Bound)> {
        v.iter().map(|(n, x)| (*n, Bound::Real(*x))).collect()
    };
    let mut pm = vec![
        ("sea.Hs", Bound::Real(2.5)),
        ("sea.Tp", Bound::Real(8.0)),
        ("sea.landing_seed", Bound::Integer(SEED)),
        ("platform.preset", Bound::Integer(2)),
    ];
    pm.extend(real(&rail));
    let mut er = vec![
        ("operation", Bound::Integer(3)),
        (
            "solver.rtol",
            Bound::Real(elektrail_offshore::Coupling::default().rtol),
        ),
    ];
    er.extend(real(&rail));
    er.extend(real(&wind));
    let mut ua = vec![("seed", Bound::Integer(SEED))];
    ua.extend(real(&wind));
    vec![
        ("PlatformMotion", pm),
        ("ElektRail", er),
        ("UavApproach", ua),
    ]
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// SSD connector kind of an FMI 2.0 causality (SSP 1.0 §5.3.4), None for
/// variables a system does not expose (locals, independent).
fn kind(c: Causality) -> Option<&'static str> {
    match c {
        Causality::Input => Some("input"),
        Causality::Output => Some("output"),
        Causality::Parameter => Some("parameter"),
        Causality::CalculatedParameter => Some("calculatedParameter"),
        _ => None,
    }
}

/// `SystemStructure.ssd` for the given entries (components in this order).
pub fn system_structure(entries: &[ModelEntry]) -> Result<String, String> {
    let find = |m: &str| entries.iter().find(|e| e.model_name == m);
    let var = |m: &str, n: &str| {
        find(m)
            .ok_or_else(|| format!("SSP: no component {m}"))?
            .variables
            .iter()
            .find(|v| v.name == n)
            .ok_or_else(|| format!("SSP: {m} has no variable {n}"))
    };
    // every connection: an output to an input of the same type and unit
    let conns = connections();
    for (a, o, b, i) in &conns {
        let (vo, vi) = (var(a, o)?, var(b, i)?);
        if vo.causality != Causality::Output || vi.causality != Causality::Input {
            return Err(format!("SSP: {a}.{o} → {b}.{i} is not output → input"));
        }
        if vo.ty != vi.ty || vo.unit != vi.unit {
            return Err(format!("SSP: {a}.{o} → {b}.{i}: type or unit differ"));
        }
    }
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<ssd:SystemStructureDescription\n  xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n  xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n  xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n");
    let _ = writeln!(
        x,
        "  version=\"1.0\" name=\"OffshoreLanding\" generationTool=\"elektrail-fmu {}\"\n  description=\"The offshore landing of elektrail land --seed {SEED}: aircraft approach, platform motion, ElektRail's landing mode (synchronisation, capture judgement, carriage)\">",
        env!("CARGO_PKG_VERSION")
    );
    x.push_str("  <ssd:System name=\"OffshoreLanding\">\n    <ssd:Elements>\n");
    let binds = bindings();
    // the units the connectors name, defined once in ssd:Units
    let mut units: Vec<&str> = Vec::new();
    for e in entries {
        let m = e.model_name;
        let _ = writeln!(
            x,
            "      <ssd:Component name=\"{m}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{m}.fmu\">"
        );
        x.push_str("        <ssd:Connectors>\n");
        for v in e.variables {
            let Some(k) = kind(v.causality) else { continue };
            let unit = match v.unit {
                Some(u) if v.ty == VarType::Real => {
                    units.push(u);
                    format!(" unit=\"{}\"", escape(u))
                }
                _ => String::new(),
            };
            let _ = writeln!(
                x,
                "          <ssd:Connector name=\"{}\" kind=\"{k}\"><ssc:{}{unit}/></ssd:Connector>",
                escape(v.name),
                type_name(v.ty)
            );
        }
        x.push_str("        </ssd:Connectors>\n");
        if let Some((_, ps)) = binds.iter().find(|(c, _)| *c == m) {
            x.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
            let _ = writeln!(
                x,
                "              <ssv:ParameterSet version=\"1.0\" name=\"{m}\">\n                <ssv:Parameters>"
            );
            for (n, b) in ps {
                let v = var(m, n)?;
                let val = match (b, v.ty) {
                    (Bound::Real(r), VarType::Real) => {
                        format!("<ssv:Real value=\"{}\"/>", fmt_real(*r))
                    }
                    (Bound::Integer(i), VarType::Integer) => {
                        format!("<ssv:Integer value=\"{i}\"/>")
                    }
                    (Bound::Boolean(b), VarType::Boolean) => {
                        format!("<ssv:Boolean value=\"{b}\"/>")
                    }
                    _ => return Err(format!("SSP: {m}.{n}: bound value of the wrong type")),
                };
                if !matches!(v.causality, Causality::Parameter) {
                    return Err(format!("SSP: {m}.{n} is not a parameter"));
                }
                let _ = writeln!(
                    x,
                    "                  <ssv:Parameter name=\"{}\">{val}</ssv:Parameter>",
                    escape(n)
                );
            }
            x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        }
        x.push_str("      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (a, o, b, i) in &conns {
        let _ = writeln!(
            x,
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{}\" endElement=\"{b}\" endConnector=\"{}\"/>",
            escape(o),
            escape(i)
        );
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    // SSP 1.0 §5.3.1 / SystemStructureCommon.xsd TUnits: each unit with its
    // SI base-unit exponents, the same definitions as the FMUs' UnitDefinitions
    units.sort_unstable();
    units.dedup();
    if !units.is_empty() {
        x.push_str("  <ssd:Units>\n");
        for u in units {
            let attrs = base_unit_attributes(u)
                .ok_or_else(|| format!("SSP: unit `{u}` has no SI definition (xml::base_unit)"))?;
            let _ = writeln!(
                x,
                "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>",
                escape(u)
            );
        }
        x.push_str("  </ssd:Units>\n");
    }
    // the approach from 200 m takes ~8 s, the window and the stop ~2 s more
    // (seed 11: stopped at 9.0 s); 20 s leaves room for a wave-off
    x.push_str("  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"20\"/>\n");
    x.push_str("</ssd:SystemStructureDescription>\n");
    Ok(x)
}

/// Write `<out_dir>/OffshoreLanding.ssp` (zip: `SystemStructure.ssd`,
/// `resources/<M>.fmu`) from the packaged FMUs `fmus` (model name, path).
/// Written to a temporary file and renamed when complete.
pub fn write_ssp(
    entries: &[ModelEntry],
    fmus: &[(&str, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    use zip::write::SimpleFileOptions;
    let ssd = system_structure(entries)?;
    let path = out_dir.join("OffshoreLanding.ssp");
    let tmp = out_dir.join(".OffshoreLanding.ssp.tmp");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let mut add = |name: &str, data: &[u8], o: SimpleFileOptions| -> Result<(), String> {
        zip.start_file(name, o)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("zip {name}: {e}"))
    };
    add("SystemStructure.ssd", ssd.as_bytes(), opts)?;
    for e in entries {
        let m = e.model_name;
        let (_, p) = fmus
            .iter()
            .find(|(n, _)| *n == m)
            .ok_or_else(|| format!("SSP: {m}.fmu was not packaged"))?;
        let data = std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()))?;
        // an .fmu is already deflated
        add(
            &format!("resources/{m}.fmu"),
            &data,
            opts.compression_method(zip::CompressionMethod::Stored),
        )?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("rename: {e}"))?;
    Ok(path)
}
