//! Subcommands of the `elektrail` binary. Handlers only parse, call the
//! library and print; outputs go through [`crate::output`], sea-state options
//! through [`sea`], verdicts and exit codes through [`verdict`].
pub mod campaign;
pub mod land;
pub mod launch;
pub mod merge;
pub mod optimise;
pub mod paper;
pub mod params;
pub mod run;
pub mod sea;
pub mod simulate;
pub mod verdict;
pub mod waves;

use std::path::Path;

use elektrail_model::Parameters;

use verdict::CliError;

/// Largest `--params` / `--tolerances` TOML file [bytes]: 4 MiB, **assumed**
/// (the full parameter set is ≈ 5 kB).
pub const MAX_TOML_BYTES: u64 = 4 << 20;

/// Load parameters from a TOML file, or the paper's defaults.
pub fn load_params(path: Option<&Path>) -> Result<Parameters, CliError> {
    match path {
        None => Ok(Parameters::default()),
        Some(p) => {
            let s = crate::input::read_text(p, MAX_TOML_BYTES, "a parameter file")
                .map_err(|e| CliError::usage(format!("--params {e}")))?;
            Parameters::from_toml_str(&s).map_err(|e| {
                let msg = e.to_string();
                let hint = msg
                    .split("unknown field `")
                    .nth(1)
                    .and_then(|r| r.split('`').next())
                    .and_then(|name| {
                        let table = msg.split("\nin `").nth(1).and_then(|r| r.split('`').next());
                        params::hint_for_unknown(name, table)
                    })
                    .map(|h| format!("\n  hint: {h}"))
                    .unwrap_or_default();
                CliError::usage(format!("--params {}: {msg}{hint}", p.display()))
            })
        }
    }
}
