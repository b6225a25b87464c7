//! A reproducible `.fmu`: the same inputs give the same archive bytes. Every entry gets the one timestamp of the
//! source (SOURCE_DATE_EPOCH, else the commit date of HEAD), mode 0644, deflate at a fixed level, and the entries
//! are written in the order given (the caller's fixed order), so two builds of one commit are byte-identical.
//! The same timestamp stamps `generationDateAndTime` into the packaged model description.

use std::io::Write;
use std::path::Path;
use std::process::Command;
use zip::write::SimpleFileOptions;

/// The earliest time a zip (MS-DOS) timestamp can hold: 1980-01-01T00:00:00Z.
const ZIP_EPOCH: i64 = 315_532_800;

/// A calendar time in UTC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UtcTime {
    pub year: i64,
    pub month: u32,
    pub day: u32,
    pub hour: u32,
    pub minute: u32,
    pub second: u32,
}

impl UtcTime {
    /// From seconds since 1970-01-01T00:00:00Z (the civil-from-days algorithm of H. Hinnant).
    pub fn from_unix(seconds: i64) -> UtcTime {
        let days = seconds.div_euclid(86_400);
        let rest = seconds.rem_euclid(86_400);
        let z = days + 719_468;
        let era = z.div_euclid(146_097);
        let doe = z.rem_euclid(146_097);
        let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
        let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
        let mp = (5 * doy + 2) / 153;
        let day = (doy - (153 * mp + 2) / 5 + 1) as u32;
        let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
        let year = yoe + era * 400 + i64::from(month <= 2);
        UtcTime {
            year,
            month,
            day,
            hour: (rest / 3600) as u32,
            minute: (rest % 3600 / 60) as u32,
            second: (rest % 60) as u32,
        }
    }

    /// `xs:dateTime` in UTC, as FMI's `generationDateAndTime` wants it: `2024-05-01T12:00:00Z`.
    pub fn xs_date_time(&self) -> String {
        format!(
            "{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z",
            self.year, self.month, self.day, self.hour, self.minute, self.second
        )
    }
}

/// The source time in seconds since 1970: `SOURCE_DATE_EPOCH` if set (reproducible-builds.org), otherwise the
/// committer date of HEAD; without either (a source tarball without git) 1980-01-01.
pub fn source_date_epoch(root: &Path) -> Result<i64, String> {
    if let Ok(text) = std::env::var("SOURCE_DATE_EPOCH") {
        return text.trim().parse::<i64>().map_err(|_| {
            format!("SOURCE_DATE_EPOCH = \"{text}\" is not a whole number of seconds")
        });
    }
    let out = Command::new("git")
        .current_dir(root)
        .args(["log", "-1", "--format=%ct"])
        .output();
    match out {
        Ok(out) if out.status.success() => {
            let text = String::from_utf8_lossy(&out.stdout);
            text.trim()
                .parse::<i64>()
                .map_err(|_| format!("git log -1 --format=%ct printed \"{}\"", text.trim()))
        }
        _ => Ok(ZIP_EPOCH),
    }
}

/// Write `entries` (path inside the archive, bytes) in their order to `path`, all stamped with `epoch`.
pub fn write_zip(path: &Path, entries: &[(String, Vec<u8>)], epoch: i64) -> Result<(), String> {
    let t = UtcTime::from_unix(epoch.max(ZIP_EPOCH));
    let time = zip::DateTime::from_date_and_time(
        u16::try_from(t.year.min(2107)).unwrap_or(2107),
        t.month as u8,
        t.day as u8,
        t.hour as u8,
        t.minute as u8,
        t.second as u8,
    )
    .map_err(|e| format!("zip timestamp {}: {e}", t.xs_date_time()))?;
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(6))
        .last_modified_time(time)
        .unix_permissions(0o644);
    let mut seen = std::collections::BTreeSet::new();
    let mut bytes = Vec::new();
    {
        let mut zip = zip::ZipWriter::new(std::io::Cursor::new(&mut bytes));
        for (name, content) in entries {
            if name.contains('\\') || name.starts_with('/') || name.starts_with("./") {
                return Err(format!(
                    "archive path \"{name}\" must be relative and use '/'"
                ));
            }
            if !seen.insert(name.as_str()) {
                return Err(format!("archive path \"{name}\" is written twice"));
            }
            zip.start_file(name.as_str(), options)
                .map_err(|e| format!("zip {name}: {e}"))?;
            zip.write_all(content)
                .map_err(|e| format!("zip {name}: {e}"))?;
        }
        zip.finish().map_err(|e| format!("zip: {e}"))?;
    }
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unix_times_become_calendar_times() {
        assert_eq!(UtcTime::from_unix(0).xs_date_time(), "1970-01-01T00:00:00Z");
        assert_eq!(
            UtcTime::from_unix(ZIP_EPOCH).xs_date_time(),
            "1980-01-01T00:00:00Z"
        );
        // As `date -u -d @1709251199` prints it: a leap day.
        assert_eq!(
            UtcTime::from_unix(1_709_251_199).xs_date_time(),
            "2024-02-29T23:59:59Z"
        );
        assert_eq!(
            UtcTime::from_unix(1_797_595_600).xs_date_time(),
            "2026-12-18T12:06:40Z"
        );
    }

    #[test]
    fn the_same_entries_give_the_same_bytes() {
        let dir = std::env::temp_dir().join(format!("xtask-archive-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let entries = vec![
            ("b.txt".to_string(), b"second".to_vec()),
            ("a/c.txt".to_string(), vec![7; 1000]),
        ];
        let (one, two) = (dir.join("one.zip"), dir.join("two.zip"));
        write_zip(&one, &entries, 1_700_000_000).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        write_zip(&two, &entries, 1_700_000_000).unwrap();
        assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&two).unwrap());
        let names: Vec<String> = zip::ZipArchive::new(std::fs::File::open(&one).unwrap())
            .unwrap()
            .file_names()
            .map(|n| n.unwrap().into_owned())
            .collect();
        assert_eq!(names, ["b.txt", "a/c.txt"], "the given order");
        assert!(write_zip(&one, &[("a\\b".into(), vec![])], 0).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
