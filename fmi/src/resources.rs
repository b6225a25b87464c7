//! `fmuResourceLocation` (FMI 2.0 §2.1.5) → a directory path. The location is a percent-encoded `file` URI:
//! `file:///abs/path`, `file:/abs/path` or `file://localhost/abs/path`; NULL or empty means "no resources".

use std::path::PathBuf;

/// Decode `%XX` escapes; an incomplete or non-hex escape is an error.
fn percent_decode(text: &str) -> Result<Vec<u8>, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .ok_or_else(|| format!("incomplete escape at byte {i}"))?;
            let hex = std::str::from_utf8(hex).map_err(|_| format!("bad escape at byte {i}"))?;
            out.push(
                u8::from_str_radix(hex, 16)
                    .map_err(|_| format!("bad escape \"%{hex}\" at byte {i}"))?,
            );
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// The directory a resource location names, `Ok(None)` when there is none.
pub fn resource_directory(location: Option<&str>) -> Result<Option<PathBuf>, String> {
    let Some(location) = location.map(str::trim).filter(|s| !s.is_empty()) else {
        return Ok(None);
    };
    let rest = location
        .strip_prefix("file:")
        .ok_or_else(|| format!("fmuResourceLocation \"{location}\" is not a file URI"))?;
    // An authority names the host: the local one (empty or "localhost"), or on Windows a file server.
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => after.split_at(after.find('/').unwrap_or(after.len())),
        None => ("", rest),
    };
    let remote = !(host.is_empty() || host.eq_ignore_ascii_case("localhost"));
    if !path.starts_with('/') && !remote {
        return Err(format!(
            "fmuResourceLocation \"{location}\" is not an absolute file URI"
        ));
    }
    let decoded =
        percent_decode(path).map_err(|e| format!("fmuResourceLocation \"{location}\": {e}"))?;
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        if remote {
            return Err(format!(
                "fmuResourceLocation \"{location}\" names the remote host \"{host}\""
            ));
        }
        Ok(Some(PathBuf::from(std::ffi::OsString::from_vec(decoded))))
    }
    #[cfg(not(unix))]
    {
        let text = String::from_utf8(decoded)
            .map_err(|_| format!("fmuResourceLocation \"{location}\" is not UTF-8"))?;
        let path = if remote {
            // file://server/share/dir → \\server\share\dir (UNC)
            format!("//{host}{text}")
        } else {
            // file:///C:/dir → C:/dir; a path without a drive letter stays rooted on the current drive
            text.strip_prefix('/')
                .filter(|t| t.as_bytes().get(1) == Some(&b':'))
                .unwrap_or(&text)
                .to_string()
        };
        Ok(Some(PathBuf::from(path.replace('/', "\\"))))
    }
}

/// [`resource_directory`], and the directory must exist: a location that names a missing folder (an archive
/// extracted without its `resources/`, a moved directory) is an error at instantiation, not later at a parameter file.
pub fn existing_resource_directory(location: Option<&str>) -> Result<Option<PathBuf>, String> {
    let directory = resource_directory(location)?;
    if let Some(dir) = &directory
        && !dir.is_dir()
    {
        return Err(format!(
            "the resources folder {} named by fmuResourceLocation \"{}\" does not exist; extract the whole FMU \
             archive (it contains resources/) and pass the location of its resources folder",
            dir.display(),
            location.unwrap_or_default().trim()
        ));
    }
    Ok(directory)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(location: &str) -> PathBuf {
        resource_directory(Some(location)).unwrap().unwrap()
    }

    #[test]
    #[cfg(unix)]
    fn resource_locations_work() {
        assert_eq!(
            p("file:///tmp/a%20b/resources"),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(p("file:/tmp/x"), PathBuf::from("/tmp/x"));
        assert_eq!(p("file://localhost/tmp/x%25y"), PathBuf::from("/tmp/x%y"));
        assert_eq!(resource_directory(None).unwrap(), None);
        assert_eq!(resource_directory(Some("")).unwrap(), None);
        assert!(
            resource_directory(Some("file://server/share"))
                .unwrap_err()
                .contains("remote host \"server\"")
        );
    }

    #[test]
    #[cfg(windows)]
    fn windows_resource_locations_work() {
        // Drive letters, as FMPy and Windows importers write them (pathlib's as_uri).
        assert_eq!(
            p("file:///C:/Users/a%20b/resources"),
            PathBuf::from(r"C:\Users\a b\resources")
        );
        assert_eq!(p("file:/D:/x"), PathBuf::from(r"D:\x"));
        assert_eq!(p("file://localhost/C:/x%25y"), PathBuf::from(r"C:\x%y"));
        // UNC: a file server's share.
        assert_eq!(
            p("file://server/share/fmu%20dir/resources"),
            PathBuf::from(r"\\server\share\fmu dir\resources")
        );
        let unc = p("file://server/share/x");
        assert!(matches!(
            unc.components().next(),
            Some(std::path::Component::Prefix(prefix))
                if matches!(prefix.kind(), std::path::Prefix::UNC(..))
        ));
        assert!(p("file:///C:/x").is_absolute());
        assert_eq!(resource_directory(None).unwrap(), None);
    }

    #[test]
    fn resource_locations_capture_errors() {
        assert!(
            resource_directory(Some("http://x/y"))
                .unwrap_err()
                .contains("not a file URI")
        );
        assert!(
            resource_directory(Some("file:///a%2"))
                .unwrap_err()
                .contains("incomplete escape")
        );
        assert!(
            resource_directory(Some("file:///a%zz"))
                .unwrap_err()
                .contains("bad escape")
        );
    }
}
