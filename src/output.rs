//! Every output file of every command goes through this module.
//!
//! * `-` means stdout (at most one output per command may claim it; the
//!   human-readable report then goes to stderr, see [`say`]).
//! * A special file (`/dev/null`, `/dev/full`, a FIFO, a socket, a device) is
//!   written **in place**; a symlink is followed and its target written (the
//!   link stays a link).
//! * A regular file is written **atomically**: into a hidden temporary file in
//!   the same directory (`.NAME.PID.N.partial`), flushed and `fsync`ed, then
//!   renamed over the target. A failure (full disk, closed pipe, error) or a
//!   signal (SIGINT/SIGTERM/SIGHUP, see [`install_signal_cleanup`]) removes the
//!   temporary file, so nothing half-written is ever left under the target's
//!   name. An existing target keeps its permissions.
//! * In the command-line program (after [`install_signal_cleanup`]) the
//!   renames of a command's committed outputs are **held** and done together
//!   by [`finish`], which ends the process holding the signal handler's lock:
//!   an interrupt either comes before it (every temporary file removed, exit
//!   130, no output in place) or not at all (exit with the command's code,
//!   every output in place) — never exit 130 beside a complete output. What
//!   a run reads back or resumes from (the campaign's chunks and results) is
//!   renamed at once ([`StreamingWriter::commit_now`]); the campaign's
//!   `manifest.json`, its mark of completeness, is held.
//! * Paths and extensions are checked by [`OutputPath::parse`] **before any
//!   computing**: the extension against the allowed list, the directory exists
//!   and a file can be created in it; every message names the argument
//!   (`--out`, `--plot`, `--record`, …).
//!
//! ```no_run
//! use elektrail::output::{OutputPath, CSV};
//! let out = OutputPath::parse("--out", "deck.csv".as_ref(), CSV)?;   // before computing
//! let mut w = out.streaming()?;                                      // rows as computed
//! use std::io::Write;
//! writeln!(w, "t_s,x_m").map_err(|e| out.io_error(e))?;
//! w.commit()?;                                                        // rename into place
//! # Ok::<(), elektrail::cli::verdict::CliError>(())
//! ```

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Mutex;

use crate::cli::verdict::{CliError, Exit};

/// Allowed extensions of a CSV output.
pub const CSV: &[&str] = &["csv"];
/// Allowed extensions of a JSON output.
pub const JSON: &[&str] = &["json"];
/// Allowed extensions of a plot (SVG or PNG, chosen by the extension).
pub const PLOT: &[&str] = &["svg", "png"];

/// Temporary files not yet in place (removed by the signal handler) and the
/// held renames ([`finish`]).
static PENDING: Mutex<Pending> = Mutex::new(Pending {
    temps: Vec::new(),
    held: Vec::new(),
});
/// Commits hold their renames until [`finish`] (set by
/// [`install_signal_cleanup`]).
static HOLD: AtomicBool = AtomicBool::new(false);
/// Some output or `--json` writes to stdout: the report goes to stderr.
static STDOUT_CLAIMED: AtomicBool = AtomicBool::new(false);
static STDOUT_OWNER: Mutex<Option<String>> = Mutex::new(None);
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);
/// What the signal handler prints after its cleanup ([`set_interrupt_note`]).
type Note = Box<dyn Fn() -> String + Send>;
static INTERRUPT_NOTE: Mutex<Option<Note>> = Mutex::new(None);

/// The temporary files not yet in place and the renames held for [`finish`].
struct Pending {
    temps: Vec<PathBuf>,
    /// (temporary, target, `ARG PATH` for messages), in commit order.
    held: Vec<(PathBuf, PathBuf, String)>,
}

impl Pending {
    /// Remove every temporary file (the signal handler's cleanup): no held
    /// output comes into place.
    fn remove_all(&mut self) {
        self.held.clear();
        for f in self.temps.drain(..) {
            let _ = fs::remove_file(f);
        }
    }

    /// Rename the held outputs into place in commit order; the messages of
    /// the renames that failed (their temporary files removed). A temporary
    /// file never committed is removed.
    fn rename_held(&mut self) -> Vec<String> {
        let mut errors = Vec::new();
        for (tmp, dst, label) in self.held.drain(..) {
            if let Err(e) = fs::rename(&tmp, &dst) {
                let _ = fs::remove_file(&tmp);
                errors.push(format!("{label}: {e}"));
            }
            self.temps.retain(|x| x != &tmp);
        }
        for f in self.temps.drain(..) {
            let _ = fs::remove_file(f);
        }
        errors
    }
}

fn pending() -> std::sync::MutexGuard<'static, Pending> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Install the SIGINT/SIGTERM/SIGHUP handler (the `ctrlc` crate): it removes
/// every temporary file not yet in place and exits with code 130. From then
/// on the renames of committed outputs are held until [`finish`], which must
/// end the process (the module docs say why). Call once at start-up; a
/// second call is a no-op.
pub fn install_signal_cleanup() {
    if ctrlc::set_handler(|| {
        // Holding the lock also waits for a rename in progress to finish; and
        // `finish` exits holding it, so from its start on this never runs.
        // The guard is held until the exit: no temporary file is created and
        // no output renamed after the cleanup.
        let mut p = pending();
        p.remove_all();
        eprintln!("interrupted: temporary output files removed");
        if let Some(note) = INTERRUPT_NOTE
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .as_ref()
        {
            eprintln!("{}", note());
        }
        std::process::exit(Exit::Interrupted.code());
    })
    .is_ok()
    {
        HOLD.store(true, Ordering::SeqCst);
    }
}

/// A line the signal handler prints (stderr) after its cleanup, computed
/// when the signal arrives, e.g. the campaign's progress and how to resume
/// it. `note` runs holding the handler's lock: it must not write outputs.
pub fn set_interrupt_note(note: impl Fn() -> String + Send + 'static) {
    *INTERRUPT_NOTE.lock().unwrap_or_else(|e| e.into_inner()) = Some(Box::new(note));
}

/// End the process with `code` [exit code]: the held outputs are renamed
/// into place together under the signal handler's lock, and the process
/// exits still holding it, so an interrupt from here on is not acted on
/// (the outputs are complete). A rename that fails is reported (`error:
/// ARG PATH: …`) and turns a success or failure verdict (0, 1) into exit 3.
pub fn finish(code: i32) -> ! {
    let mut p = pending();
    let errors = p.rename_held();
    let mut code = code;
    for e in &errors {
        eprintln!("error: {e}");
        if code == Exit::Success.code() || code == Exit::Failed.code() {
            code = Exit::Io.code();
        }
    }
    let _ = io::stdout().flush();
    std::process::exit(code);
}

/// Claim stdout for `arg` (an output `-` or `--json`); a second claim is a
/// usage error naming both.
pub fn claim_stdout(arg: &str) -> Result<(), CliError> {
    let mut owner = STDOUT_OWNER.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(o) = owner.as_ref() {
        if o != arg {
            return Err(CliError::usage(format!(
                "{arg}: stdout is already used by {o}; give a file name to one of them"
            )));
        }
    }
    *owner = Some(arg.to_string());
    STDOUT_CLAIMED.store(true, Ordering::SeqCst);
    Ok(())
}

/// Whether stdout carries data (an output `-` or `--json`).
pub fn stdout_claimed() -> bool {
    STDOUT_CLAIMED.load(Ordering::SeqCst)
}

/// Print one line of the human-readable report: to stdout, or to stderr when
/// stdout carries data. A closed pipe (`elektrail paper | head`) is not an
/// error (the command still writes the files it was asked for).
pub fn say(line: &str) {
    let r = if stdout_claimed() {
        writeln!(io::stderr().lock(), "{line}")
    } else {
        let mut o = io::stdout().lock();
        writeln!(o, "{line}").and_then(|_| o.flush())
    };
    match r {
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {}
        Err(e) => eprintln!("error: writing the report: {e}"),
        Ok(()) => {}
    }
}

/// [`say`] with `format!` arguments.
#[macro_export]
macro_rules! say {
    ($($t:tt)*) => { $crate::output::say(&format!($($t)*)) };
}

/// Write `s` (a whole document, e.g. `--json`) to stdout; a closed pipe is an
/// I/O error (exit 3) since the data was not delivered.
pub fn emit_stdout(arg: &str, s: &str) -> Result<(), CliError> {
    let mut o = io::stdout().lock();
    o.write_all(s.as_bytes())
        .and_then(|_| o.flush())
        .map_err(|e| CliError::io(format!("{arg} (stdout): {e}")))
}

/// Write model samples as CSV with the unit-suffixed header of
/// [`Sample::COLUMNS`](elektrail_model::segment::Sample::COLUMNS), with a
/// leading `segment` column, through `out`.
pub fn write_samples_csv(
    out: &OutputPath,
    rows: &[(String, elektrail_model::segment::Sample)],
) -> Result<(), CliError> {
    out.write_atomic(|w| {
        let mut c = csv::Writer::from_writer(w);
        let mut header = vec!["segment"];
        header.extend_from_slice(&elektrail_model::segment::Sample::COLUMNS);
        c.write_record(&header)?;
        for (stage, s) in rows {
            let mut rec = vec![stage.clone()];
            rec.extend(s.values().iter().map(|v| format!("{v}")));
            c.write_record(&rec)?;
        }
        c.flush()
    })
}

#[derive(Debug, Clone, PartialEq)]
enum Target {
    Stdout,
    /// Special file (or a symlink to one): opened and written as it is.
    InPlace(PathBuf),
    /// Regular (or not yet existing) file, at this resolved path.
    Atomic(PathBuf),
}

/// A checked output destination (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputPath {
    arg: String,
    shown: String,
    ext: String,
    target: Target,
}

impl OutputPath {
    /// Check `path` for the argument `arg` (e.g. `"--out"`) before computing:
    /// `-` claims stdout; otherwise the extension (case-insensitive) must be
    /// one of `exts`, the path must not be a directory, a symlink must resolve,
    /// and for a regular file a temporary file must be creatable beside it.
    pub fn parse(arg: &str, path: &Path, exts: &[&str]) -> Result<Self, CliError> {
        let shown = path.display().to_string();
        let bad = |m: String| CliError::usage(format!("{arg} {shown}: {m}"));
        if path.as_os_str() == "-" {
            claim_stdout(arg)?;
            return Ok(Self {
                arg: arg.into(),
                shown: "stdout".into(),
                ext: exts.first().copied().unwrap_or("").into(),
                target: Target::Stdout,
            });
        }
        if path.as_os_str().is_empty() {
            return Err(bad("empty path".into()));
        }
        // A symlink: follow to its target (which must exist); the target's
        // type decides in-place vs atomic.
        let resolved = match fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => fs::canonicalize(path)
                .map_err(|e| bad(format!("symlink does not resolve ({e})")))?,
            _ => path.to_path_buf(),
        };
        let meta = fs::metadata(&resolved).ok();
        let special = meta.as_ref().is_some_and(|m| {
            let t = m.file_type();
            t.is_char_device() || t.is_block_device() || t.is_fifo() || t.is_socket()
        });
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(bad("is a directory; give a file name".into()));
        }
        let ext = if special {
            // /dev/null etc. carry no extension: format from the first allowed.
            exts.first().copied().unwrap_or("").to_string()
        } else {
            let e = path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("")
                .to_ascii_lowercase();
            if !exts.is_empty() && !exts.contains(&e.as_str()) {
                let allowed: Vec<String> = exts.iter().map(|x| format!(".{x}")).collect();
                return Err(bad(format!(
                    "unsupported file extension `{}`: use {}",
                    if e.is_empty() {
                        "(none)".into()
                    } else {
                        format!(".{e}")
                    },
                    allowed.join(" or ")
                )));
            }
            e
        };
        let target = if special {
            Target::InPlace(resolved)
        } else {
            let dir = parent_dir(&resolved);
            match fs::metadata(&dir) {
                Ok(m) if m.is_dir() => {}
                Ok(_) => return Err(bad(format!("{} is not a directory", dir.display()))),
                Err(e) => return Err(bad(format!("directory {}: {e}", dir.display()))),
            }
            // Probe: can a file be created there? Created and removed while
            // holding the pending-files lock, so the signal handler (which
            // takes that lock before it exits) never finds it half-done: a
            // SIGINT here cannot leave the probe behind.
            let probe = temp_name(&resolved);
            {
                let _no_signal_exit = pending();
                File::create(&probe)
                    .map_err(|e| bad(format!("cannot create a file in {}: {e}", dir.display())))?;
                let _ = fs::remove_file(&probe);
            }
            Target::Atomic(resolved)
        };
        Ok(Self {
            arg: arg.into(),
            shown,
            ext,
            target,
        })
    }

    /// [`parse`](Self::parse) of an optional argument.
    pub fn parse_opt(
        arg: &str,
        path: Option<&Path>,
        exts: &[&str],
    ) -> Result<Option<Self>, CliError> {
        path.map(|p| Self::parse(arg, p, exts)).transpose()
    }

    /// The argument name, e.g. `--out`.
    pub fn arg(&self) -> &str {
        &self.arg
    }

    /// Lower-case extension (format) without the dot: `csv`, `svg`, `png`, ….
    pub fn extension(&self) -> &str {
        &self.ext
    }

    /// Writes to stdout.
    pub fn is_stdout(&self) -> bool {
        self.target == Target::Stdout
    }

    /// The path as the user gave it (`stdout` for `-`).
    pub fn display(&self) -> &str {
        &self.shown
    }

    /// An I/O error of this output (exit 3), naming the argument.
    pub fn io_error(&self, e: impl std::fmt::Display) -> CliError {
        CliError::io(format!("{} {}: {e}", self.arg, self.shown))
    }

    /// Write the whole output with `f`, atomically for a regular file.
    pub fn write_atomic(
        &self,
        f: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> Result<(), CliError> {
        let mut w = self.streaming()?;
        f(&mut w).map_err(|e| self.io_error(e))?;
        w.commit()
    }

    /// Write `bytes` (a rendered plot, a JSON document) atomically.
    pub fn write_bytes(&self, bytes: &[u8]) -> Result<(), CliError> {
        self.write_atomic(|w| w.write_all(bytes))
    }

    /// [`write_bytes`](Self::write_bytes) renamed into place at once
    /// ([`StreamingWriter::commit_now`]).
    pub fn write_bytes_now(&self, bytes: &[u8]) -> Result<(), CliError> {
        let mut w = self.streaming()?;
        w.write_all(bytes).map_err(|e| self.io_error(e))?;
        w.commit_now()
    }

    /// A writer for long outputs: rows are written as they are computed; for a
    /// regular file into the temporary file, renamed by
    /// [`commit`](StreamingWriter::commit). Dropping it uncommitted (error,
    /// early return, panic) removes the temporary file.
    pub fn streaming(&self) -> Result<StreamingWriter, CliError> {
        let (sink, tmp) = match &self.target {
            Target::Stdout => (Sink::Stdout(io::stdout()), None),
            Target::InPlace(p) => (
                Sink::File(
                    fs::OpenOptions::new()
                        .write(true)
                        .open(p)
                        .map_err(|e| self.io_error(e))?,
                ),
                None,
            ),
            Target::Atomic(p) => {
                let tmp = temp_name(p);
                let file = {
                    // Register before creating, so a signal in between still cleans up.
                    let mut pending = pending();
                    pending.temps.push(tmp.clone());
                    File::create(&tmp)
                };
                let file = match file {
                    Ok(f) => f,
                    Err(e) => {
                        unregister(&tmp);
                        return Err(self.io_error(e));
                    }
                };
                if let Ok(m) = fs::metadata(p) {
                    let _ = fs::set_permissions(&tmp, m.permissions());
                }
                (Sink::File(file), Some((tmp, p.clone())))
            }
        };
        Ok(StreamingWriter {
            w: Some(BufWriter::with_capacity(1 << 16, sink)),
            tmp,
            arg: self.arg.clone(),
            shown: self.shown.clone(),
        })
    }
}

fn parent_dir(p: &Path) -> PathBuf {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn temp_name(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let n = TEMP_COUNTER.fetch_add(1, Ordering::SeqCst);
    parent_dir(target).join(format!(".{name}.{}.{n}.partial", std::process::id()))
}

fn unregister(tmp: &Path) {
    pending().temps.retain(|x| x != tmp);
}

enum Sink {
    Stdout(io::Stdout),
    File(File),
}

impl Write for Sink {
    fn write(&mut self, b: &[u8]) -> io::Result<usize> {
        match self {
            Sink::Stdout(s) => s.write(b),
            Sink::File(f) => f.write(b),
        }
    }
    fn flush(&mut self) -> io::Result<()> {
        match self {
            Sink::Stdout(s) => s.flush(),
            Sink::File(f) => f.flush(),
        }
    }
}

/// Streaming writer of an [`OutputPath`]; see [`OutputPath::streaming`].
pub struct StreamingWriter {
    w: Option<BufWriter<Sink>>,
    /// (temporary, final) for an atomic output.
    tmp: Option<(PathBuf, PathBuf)>,
    arg: String,
    shown: String,
}

impl StreamingWriter {
    fn err(&self, e: impl std::fmt::Display) -> CliError {
        CliError::io(format!("{} {}: {e}", self.arg, self.shown))
    }

    /// Flush, `fsync` and rename into place (regular files; in the
    /// command-line program held until [`finish`]); flush otherwise.
    pub fn commit(self) -> Result<(), CliError> {
        let hold = HOLD.load(Ordering::SeqCst);
        self.commit_with(hold)
    }

    /// [`commit`](Self::commit) renaming at once whatever the program holds:
    /// for files the run reads back or resumes from.
    pub fn commit_now(self) -> Result<(), CliError> {
        self.commit_with(false)
    }

    fn commit_with(mut self, hold: bool) -> Result<(), CliError> {
        let w = self.w.take().expect("writer present until commit");
        let sink = w.into_inner().map_err(|e| self.err(e.error()))?;
        match sink {
            Sink::Stdout(mut s) => s.flush().map_err(|e| self.err(e))?,
            Sink::File(f) => {
                if self.tmp.is_some() {
                    f.sync_all().map_err(|e| self.err(e))?;
                }
            }
        }
        if let Some((tmp, dst)) = self.tmp.take() {
            let mut pending = pending();
            if hold {
                // complete: into place at `finish` (the handler removes it)
                let label = format!("{} {}", self.arg, self.shown);
                pending.held.push((tmp, dst, label));
                return Ok(());
            }
            let r = fs::rename(&tmp, &dst);
            pending.temps.retain(|x| x != &tmp);
            drop(pending);
            if let Err(e) = r {
                let _ = fs::remove_file(&tmp);
                return Err(self.err(e));
            }
        }
        Ok(())
    }
}

impl Write for StreamingWriter {
    fn write(&mut self, b: &[u8]) -> io::Result<usize> {
        self.w.as_mut().expect("not committed").write(b)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.w.as_mut().expect("not committed").flush()
    }
}

impl Drop for StreamingWriter {
    fn drop(&mut self) {
        if let Some((tmp, _)) = self.tmp.take() {
            drop(self.w.take()); // close (a failing flush is irrelevant: it is removed)
            let _ = fs::remove_file(&tmp);
            unregister(&tmp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("elektrail-output-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn leftovers(d: &Path) -> Vec<String> {
        fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".partial"))
            .collect()
    }

    #[test]
    fn extension_and_directory_checked_before_writing() {
        let d = dir("ext");
        let e = OutputPath::parse("--plot", &d.join("fig.pdf"), PLOT).unwrap_err();
        assert_eq!(e.exit, Exit::Usage);
        assert!(
            e.message.starts_with("--plot ") && e.message.contains(".svg or .png"),
            "{}",
            e.message
        );
        let e = OutputPath::parse("--out", &d.join("no/such/dir/x.csv"), CSV).unwrap_err();
        assert!(
            e.message.contains("--out") && e.message.contains("no/such/dir"),
            "{}",
            e.message
        );
        let e = OutputPath::parse("--out", &d, CSV).unwrap_err();
        assert!(e.message.contains("is a directory"));
        let ok = OutputPath::parse("--plot", &d.join("Fig.PNG"), PLOT).unwrap();
        assert_eq!(ok.extension(), "png");
        assert!(leftovers(&d).is_empty(), "the probe is removed");
    }

    #[test]
    fn atomic_write_replaces_only_on_commit() {
        let d = dir("atomic");
        let p = d.join("run.csv");
        fs::write(&p, "old\n").unwrap();
        let out = OutputPath::parse("--out", &p, CSV).unwrap();
        {
            let mut w = out.streaming().unwrap();
            writeln!(w, "new,partial").unwrap();
            w.flush().unwrap();
            assert_eq!(
                fs::read_to_string(&p).unwrap(),
                "old\n",
                "target untouched while streaming"
            );
            assert_eq!(leftovers(&d).len(), 1);
            // dropped without commit: aborted
        }
        assert_eq!(fs::read_to_string(&p).unwrap(), "old\n");
        assert!(leftovers(&d).is_empty(), "abort removes the temporary file");
        let r = out.write_atomic(|w| w.write_all(b"a,b\n1,2\n"));
        r.unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "a,b\n1,2\n");
        assert!(leftovers(&d).is_empty());
        // an error inside the writer leaves the old content
        let e = out
            .write_atomic(|w| {
                w.write_all(b"half")?;
                Err(io::Error::other("disk full"))
            })
            .unwrap_err();
        assert_eq!(e.exit, Exit::Io);
        assert!(e.message.contains("--out") && e.message.contains("disk full"));
        assert_eq!(fs::read_to_string(&p).unwrap(), "a,b\n1,2\n");
        assert!(leftovers(&d).is_empty());
    }

    /// The signal handler takes the pending-files lock and exits holding it:
    /// the path check's probe file is created and removed under that lock,
    /// so while the handler holds it no probe can appear (a SIGINT between
    /// the probe's creation and removal used to leave a `.partial` file).
    #[test]
    fn the_path_probe_waits_for_the_signal_handlers_lock() {
        let d = dir("probe");
        let p = d.join("fig.svg");
        let held = PENDING.lock().unwrap();
        let t = {
            let p = p.clone();
            std::thread::spawn(move || OutputPath::parse("--plot", &p, PLOT).map(|_| ()))
        };
        std::thread::sleep(std::time::Duration::from_millis(100));
        assert!(!t.is_finished(), "the probe ran without the lock");
        assert!(leftovers(&d).is_empty());
        drop(held);
        t.join().unwrap().unwrap();
        assert!(leftovers(&d).is_empty());
    }

    /// This test's entries of the shared pending list, taken out of it (the
    /// other tests of this process run beside it).
    fn take_pending_under(d: &Path) -> Pending {
        let mut p = pending();
        let mine = Pending {
            temps: p
                .temps
                .iter()
                .filter(|t| t.starts_with(d))
                .cloned()
                .collect(),
            held: p
                .held
                .iter()
                .filter(|h| h.0.starts_with(d))
                .cloned()
                .collect(),
        };
        p.temps.retain(|t| !t.starts_with(d));
        p.held.retain(|h| !h.0.starts_with(d));
        mine
    }

    /// The command-line program's held commits (the interrupts test's flake:
    /// a SIGINT right after the last rename exited 130 beside a complete
    /// output): committed outputs stay temporary files until `finish`
    /// renames them all; the signal handler's cleanup before that leaves
    /// neither an output nor a temporary file; a failing rename names the
    /// argument and removes its temporary file.
    #[test]
    fn held_commits_come_into_place_together_or_not_at_all() {
        let d = dir("held");
        let (a, b) = (d.join("a.csv"), d.join("b.svg"));
        for interrupted in [true, false] {
            for (p, bytes) in [(&a, &b"x\n"[..]), (&b, &b"<svg/>\n"[..])] {
                let out = OutputPath::parse("--out", p, &[]).unwrap();
                let mut w = out.streaming().unwrap();
                w.write_all(bytes).unwrap();
                w.commit_with(true).unwrap();
                assert!(!p.exists(), "held: {} not yet in place", p.display());
            }
            assert_eq!(leftovers(&d).len(), 2);
            let mut mine = take_pending_under(&d);
            assert_eq!((mine.temps.len(), mine.held.len()), (2, 2));
            if interrupted {
                mine.remove_all();
                assert!(!a.exists() && !b.exists(), "interrupted: nothing in place");
            } else {
                assert!(mine.rename_held().is_empty());
                assert_eq!(fs::read_to_string(&a).unwrap(), "x\n");
                assert_eq!(fs::read_to_string(&b).unwrap(), "<svg/>\n");
            }
            assert!(leftovers(&d).is_empty());
            assert!(mine.temps.is_empty() && mine.held.is_empty());
        }
        // a rename that fails at the end: named, its temporary file removed
        let c = d.join("c.json");
        let out = OutputPath::parse("--record", &c, JSON).unwrap();
        let mut w = out.streaming().unwrap();
        w.write_all(b"{}").unwrap();
        w.commit_with(true).unwrap();
        fs::create_dir(&c).unwrap();
        fs::write(c.join("occupied"), "").unwrap();
        let errors = take_pending_under(&d).rename_held();
        assert_eq!(errors.len(), 1);
        assert!(
            errors[0].starts_with("--record ") && errors[0].contains("c.json"),
            "{errors:?}"
        );
        assert!(leftovers(&d).is_empty());
        // commit_now renames at once even where commits are held
        let e = d.join("chunk.csv");
        let out = OutputPath::parse("--out", &e, CSV).unwrap();
        out.write_bytes_now(b"1\n").unwrap();
        assert_eq!(fs::read_to_string(&e).unwrap(), "1\n");
        assert!(take_pending_under(&d).temps.is_empty());
    }

    #[test]
    fn symlink_target_written_link_kept() {
        let d = dir("link");
        let real = d.join("real.csv");
        fs::write(&real, "old").unwrap();
        let link = d.join("link.csv");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        OutputPath::parse("--out", &link, CSV)
            .unwrap()
            .write_bytes(b"new")
            .unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        let dangling = d.join("dangling.csv");
        std::os::unix::fs::symlink(d.join("missing/x.csv"), &dangling).unwrap();
        let e = OutputPath::parse("--out", &dangling, CSV).unwrap_err();
        assert!(e.message.contains("symlink"), "{}", e.message);
    }

    #[test]
    fn special_files_written_in_place() {
        let out = OutputPath::parse("--out", Path::new("/dev/null"), CSV).unwrap();
        out.write_bytes(b"x\n").unwrap();
        let m = fs::metadata("/dev/null").unwrap();
        assert!(
            m.file_type().is_char_device(),
            "/dev/null is still a device"
        );
        if Path::new("/dev/full").exists() {
            let e = OutputPath::parse("--out", Path::new("/dev/full"), CSV)
                .unwrap()
                .write_bytes(&vec![b'x'; 1 << 17])
                .unwrap_err();
            assert_eq!(e.exit, Exit::Io);
            assert!(fs::metadata("/dev/full")
                .unwrap()
                .file_type()
                .is_char_device());
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// Any path string: accepted, or rejected with a message that names
        /// the argument; never a panic, never a file left behind.
        #[test]
        fn any_path_is_checked_without_panicking(name in "[a-zA-Z0-9._/ -]{1,40}") {
            let d = std::env::temp_dir().join(format!("elektrail-output-prop-{}", std::process::id()));
            fs::create_dir_all(&d).unwrap();
            let p = d.join(&name);
            if name != "-" {
                if let Err(e) = OutputPath::parse("--out", &p, CSV) {
                    proptest::prop_assert!(e.message.starts_with("--out "), "{}", e.message);
                    proptest::prop_assert_eq!(e.exit, Exit::Usage);
                }
                proptest::prop_assert!(leftovers(&d).is_empty());
            }
        }
    }

    #[test]
    fn permissions_of_an_existing_target_are_kept() {
        use std::os::unix::fs::PermissionsExt;
        let d = dir("perm");
        let p = d.join("x.csv");
        fs::write(&p, "old").unwrap();
        fs::set_permissions(&p, fs::Permissions::from_mode(0o600)).unwrap();
        OutputPath::parse("--out", &p, CSV)
            .unwrap()
            .write_bytes(b"new")
            .unwrap();
        assert_eq!(
            fs::metadata(&p).unwrap().permissions().mode() & 0o777,
            0o600
        );
    }
}
