//! Reading an input file with a size bound: no input may hang or exhaust
//! memory (`--rao-csv /dev/zero`, a scenario naming a FIFO, a chunk with a
//! 300 MB line). Every file the CLI and the campaign read goes through
//! [`read_text`] (or [`read_text_from`] for stdin), which reads at most
//! `cap + 1` bytes ([`std::io::Read::take`]) and names the file and the cap
//! when there is more, so `/dev/zero` fails after `cap + 1` bytes.

use std::io::Read;
use std::path::Path;

/// The cap in words: `64 MiB` for a multiple of 1 MiB, else `N bytes`.
pub fn shown_cap(cap_bytes: u64) -> String {
    if cap_bytes >= 1 << 20 && cap_bytes.is_multiple_of(1 << 20) {
        format!("{} MiB", cap_bytes >> 20)
    } else {
        format!("{cap_bytes} bytes")
    }
}

/// The text of `reader` (named `name` in messages), at most `cap_bytes`
/// bytes long; `what` says what the file is (`an RAO table`) in the error
/// for a longer one. Errors: `NAME: MESSAGE` for a read error or invalid
/// UTF-8, `NAME: more than CAP: WHAT is at most that (assumed bound)`.
pub fn read_text_from(
    reader: impl Read,
    name: &str,
    cap_bytes: u64,
    what: &str,
) -> Result<String, String> {
    let mut text = String::new();
    reader
        .take(cap_bytes.saturating_add(1))
        .read_to_string(&mut text)
        .map_err(|e| format!("{name}: {e}"))?;
    if text.len() as u64 > cap_bytes {
        return Err(format!(
            "{name}: more than {}: {what} is at most that (assumed bound)",
            shown_cap(cap_bytes)
        ));
    }
    Ok(text)
}

/// The text of the file `path`, at most `cap_bytes` bytes long (see
/// [`read_text_from`]); errors name the file as `path.display()`.
pub fn read_text(path: &Path, cap_bytes: u64, what: &str) -> Result<String, String> {
    let name = path.display().to_string();
    let f = std::fs::File::open(path).map_err(|e| format!("{name}: {e}"))?;
    read_text_from(f, &name, cap_bytes, what)
}

/// [`read_text`], the error's kind kept: `NotFound` lets a caller fall back
/// (e.g. no `campaign.json` = no campaign yet).
pub fn read_text_or_not_found(
    path: &Path,
    cap_bytes: u64,
    what: &str,
) -> Result<Option<String>, String> {
    match std::fs::File::open(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("{}: {e}", path.display())),
        Ok(f) => read_text_from(f, &path.display().to_string(), cap_bytes, what).map(Some),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_within_the_cap_is_read_whole() {
        let t = read_text_from("abc\n".as_bytes(), "x", 4, "a test file").unwrap();
        assert_eq!(t, "abc\n");
    }

    #[test]
    fn one_byte_over_the_cap_is_a_named_error() {
        let e = read_text_from("abcde".as_bytes(), "x.csv", 4, "a test file").unwrap_err();
        assert_eq!(
            e,
            "x.csv: more than 4 bytes: a test file is at most that (assumed bound)"
        );
    }

    #[test]
    fn an_endless_file_fails_after_the_cap() {
        // /dev/zero never ends: read_to_string on it grows without bound
        let p = Path::new("/dev/zero");
        if p.exists() {
            let e = read_text(p, 1 << 20, "a test file").unwrap_err();
            assert!(e.starts_with("/dev/zero: more than 1 MiB"), "{e}");
        }
        let e = read_text_from(std::io::repeat(b'a'), "rep", 1000, "it").unwrap_err();
        assert!(e.contains("more than 1000 bytes"), "{e}");
    }

    #[test]
    fn a_missing_file_is_none_or_a_named_error() {
        let p = Path::new("/nonexistent/elektrail/x.json");
        assert_eq!(read_text_or_not_found(p, 10, "it"), Ok(None));
        assert!(read_text(p, 10, "it")
            .unwrap_err()
            .starts_with("/nonexistent/elektrail/x.json: "));
    }
}
