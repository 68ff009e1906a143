//! The campaign directory: what is on disk and when it counts.
//!
//! ```text
//! OUT/campaign.json          what is being run (scenario text, sizes, criteria, shard)
//! OUT/chunks/00000012.csv    the samples of chunk 12, complete (written to .partial, then renamed)
//! OUT/shard-2-of-4.done      a shard finished all its chunks (shard runs only)
//! OUT/samples.csv, summary.*, operability.json, sizing.csv, *.svg   results
//! OUT/manifest.json          written LAST (renamed as the process ends): the results are complete
//! ```
//!
//! A chunk file exists only when all its samples are in it; a killed run
//! leaves at most `.partial` files, which are removed on `--resume`. Results
//! are removed before any new sample runs and `manifest.json` is written
//! after every result, so a directory without `manifest.json` is never a
//! finished campaign.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::cli::verdict::CliError;

/// Format version of the campaign directory.
pub const FORMAT: u32 = 1;

/// Result files (besides `manifest.json`), in the order they are written.
pub const RESULT_FILES: [&str; 9] = [
    "samples.csv",
    "summary.csv",
    "summary.json",
    "operability.json",
    "sizing.csv",
    "success_map.svg",
    "failure_modes.svg",
    "margins.svg",
    "sizing.svg",
];

/// Largest `campaign.json` [bytes]: the scenario and its RAO table, each
/// at its bound, the table's text at most doubled by JSON escaping, and
/// 1 MiB for the rest (**assumed**).
pub const MAX_META_BYTES: u64 =
    crate::cli::campaign::MAX_SCENARIO_BYTES + 2 * crate::cli::sea::MAX_RAO_CSV_BYTES + (1 << 20);

/// Largest field of a chunk row [bytes], **assumed**: a number in Rust's
/// shortest round-trip form is ≤ 24 characters, a criterion name ≤ 32.
pub const MAX_FIELD_BYTES: u64 = 64;

/// `campaign.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Meta {
    pub format: u32,
    pub elektrail_version: String,
    /// The scenario's full text (the embedded default's for no file).
    pub scenario_toml: String,
    /// The files the scenario reads (`rao_csv`), by the path as written in
    /// it → their full text ([`Scenario::files`](super::Scenario::files)):
    /// a changed file is a different campaign, and the results are finalised
    /// from this record, not from the disk. Absent when empty.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub scenario_files: std::collections::BTreeMap<String, String>,
    pub n_conditions: u64,
    pub n_samples: u64,
    pub chunk_size: u64,
    pub n_chunks: u64,
    pub criteria: Vec<String>,
    pub rail_criterion: Option<String>,
    /// [`Evaluator::fixed_ground_stop_m`](super::Evaluator::fixed_ground_stop_m).
    pub fixed_ground_stop_m: Option<f64>,
    /// This directory's shard k of n (1-based).
    pub shard_k: u64,
    pub shard_n: u64,
}

impl Meta {
    /// Same campaign (everything but the shard).
    pub fn same_campaign(&self, o: &Meta) -> bool {
        Meta {
            shard_k: 0,
            shard_n: 0,
            ..self.clone()
        } == Meta {
            shard_k: 0,
            shard_n: 0,
            ..o.clone()
        }
    }
}

/// Paths in a campaign directory.
pub struct Dir(pub PathBuf);

impl Dir {
    pub fn meta(&self) -> PathBuf {
        self.0.join("campaign.json")
    }
    pub fn chunks(&self) -> PathBuf {
        self.0.join("chunks")
    }
    pub fn chunk(&self, c: u64) -> PathBuf {
        self.chunks().join(format!("{c:08}.csv"))
    }
    pub fn manifest(&self) -> PathBuf {
        self.0.join("manifest.json")
    }
    pub fn shard_done(&self, k: u64, n: u64) -> PathBuf {
        self.0.join(format!("shard-{k}-of-{n}.done"))
    }

    /// Read `campaign.json`, if there is one.
    pub fn read_meta(&self) -> Result<Option<Meta>, CliError> {
        let p = self.meta();
        match crate::input::read_text_or_not_found(&p, MAX_META_BYTES, "a campaign.json") {
            Ok(None) => Ok(None),
            Err(e) => Err(CliError::usage(e)),
            Ok(Some(s)) => serde_json::from_str(&s).map(Some).map_err(|e| {
                CliError::usage(format!(
                    "{}: not a campaign of this elektrail version: {e}",
                    p.display()
                ))
            }),
        }
    }

    /// What of a campaign's own files (results, `manifest.json`, shard
    /// marks, anything under `chunks/`) `dir` holds, by name (at most a
    /// few): a directory without `campaign.json` that holds any is not
    /// this program's to write into.
    pub fn campaign_like_files(&self) -> Vec<String> {
        let mut found: Vec<String> = std::iter::once("manifest.json")
            .chain(RESULT_FILES)
            .filter(|f| self.0.join(f).exists())
            .map(String::from)
            .collect();
        let names = |d: &Path| -> Vec<String> {
            std::fs::read_dir(d)
                .into_iter()
                .flatten()
                .flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        };
        found.extend(
            names(&self.0)
                .into_iter()
                .filter(|n| n.starts_with("shard-") && n.ends_with(".done")),
        );
        let mut chunks = names(&self.chunks());
        chunks.sort();
        found.extend(chunks.into_iter().map(|n| format!("chunks/{n}")));
        found
    }

    /// Remove results, markers and (when `chunks`) the chunk files: only
    /// the program's own names (`NNNNNNNN.csv`, `.partial` temporaries),
    /// never another file under `chunks/`.
    pub fn clear(&self, chunks: bool) -> Result<(), CliError> {
        let rm = |p: &Path| match std::fs::remove_file(p) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                Err(CliError::io(format!("cannot remove {}: {e}", p.display())))
            }
            _ => Ok(()),
        };
        rm(&self.manifest())?;
        for f in RESULT_FILES {
            rm(&self.0.join(f))?;
        }
        if let Ok(rd) = std::fs::read_dir(&self.0) {
            for e in rd.flatten() {
                let n = e.file_name().to_string_lossy().to_string();
                if n.starts_with("shard-") && n.ends_with(".done") {
                    rm(&e.path())?;
                }
            }
        }
        if let Ok(rd) = std::fs::read_dir(self.chunks()) {
            for e in rd.flatten() {
                let n = e.file_name().to_string_lossy().to_string();
                if (chunks && is_chunk_name(&n)) || n.ends_with(".partial") {
                    rm(&e.path())?;
                }
            }
        }
        Ok(())
    }

    /// Largest chunk file of `meta` [bytes]: its header and `chunk_size`
    /// rows of [`MAX_FIELD_BYTES`] per column (a chunk row is ≈ 500 bytes
    /// for 25 columns, the bound 1.6 kB).
    pub fn max_chunk_bytes(meta: &Meta) -> u64 {
        let columns = super::record::header(&meta.criteria).split(',').count() as u64;
        (meta.chunk_size + 1).saturating_mul(columns.saturating_mul(MAX_FIELD_BYTES))
    }

    /// The text of chunk `c` of `meta`, at most [`Self::max_chunk_bytes`]
    /// (a chunk with a 300 MB line fails after reading that many bytes).
    pub fn read_chunk(&self, meta: &Meta, c: u64) -> Result<String, String> {
        crate::input::read_text(&self.chunk(c), Self::max_chunk_bytes(meta), "a chunk file")
    }

    /// Chunks present.
    pub fn has_chunk(&self, c: u64) -> bool {
        self.chunk(c).is_file()
    }
}

/// Whether `name` is a chunk file's (`NNNNNNNN.csv`, [`Dir::chunk`]).
pub fn is_chunk_name(name: &str) -> bool {
    name.len() == 12
        && name.ends_with(".csv")
        && name.as_bytes()[..8].iter().all(u8::is_ascii_digit)
}

/// Write `bytes` to `path` through the one output module
/// ([`crate::output`]): a hidden `.partial` temporary file, fsynced, renamed
/// over the target at once (removed on failure or a signal): the run reads
/// its chunks back and a `--resume` continues from them.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    crate::output::OutputPath::parse("--out", path, &[])?.write_bytes_now(bytes)
}

/// Write `manifest.json` (`bytes` to `path`) as [`write_atomic`] does, its
/// rename held in the command-line program until the process ends
/// ([`crate::output::finish`]): an interrupted campaign (exit 130) never has
/// one.
pub fn write_manifest(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    crate::output::OutputPath::parse("--out", path, &[])?.write_bytes(bytes)
}
