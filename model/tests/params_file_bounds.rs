//! A parameter file is read only when it is a regular file of at most 1 MiB (`MAX_PARAMETER_FILE_BYTES`). Before
//! this bound, `params_file = "/dev/zero"` made `GearTrainParams::load` (and so `fmi2ExitInitializationMode`) read
//! until the process ran out of memory, and a FIFO blocked it forever. Each case runs on its own thread with a
//! deadline, so a regression fails the test instead of hanging or exhausting the machine.

use geartrain::params::{GearTrainParams, MAX_PARAMETER_FILE_BYTES, ParamError};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("geartrain-bounds-{}-{name}", std::process::id()))
}

/// `load(path)` on a worker thread; fails the test if it takes longer than 20 s.
fn load_with_deadline(path: &Path) -> Result<GearTrainParams, ParamError> {
    let (tx, rx) = mpsc::channel();
    let owned = path.to_path_buf();
    std::thread::spawn(move || {
        let _ = tx.send(GearTrainParams::load(&owned));
    });
    rx.recv_timeout(Duration::from_secs(20))
        .unwrap_or_else(|_| panic!("GearTrainParams::load({}) did not return", path.display()))
}

/// The error names the path and says why.
fn assert_refused(path: &Path, words: &[&str]) {
    let err = load_with_deadline(path).unwrap_err();
    assert!(matches!(err, ParamError::Io { .. }), "{err:?}");
    let message = err.to_string();
    assert!(message.contains(&path.display().to_string()), "{message}");
    for w in words {
        assert!(message.contains(w), "`{message}` lacks `{w}`");
    }
}

#[test]
fn endless_devices_are_refused_without_reading() {
    assert_refused(
        Path::new("/dev/zero"),
        &["not a regular file", "character device"],
    );
    assert_refused(
        Path::new("/dev/urandom"),
        &["not a regular file", "character device"],
    );
    // The extension does not matter: a link named like a parameter file that points to a device.
    let link = temp_path("zero.toml");
    std::fs::remove_file(&link).ok();
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    assert_refused(&link, &["not a regular file", "character device"]);
    std::fs::remove_file(&link).ok();
}

#[test]
fn fifo_is_refused_without_blocking() {
    let fifo = temp_path("params.toml");
    std::fs::remove_file(&fifo).ok();
    let c_path = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c_path.as_ptr(), 0o600) }, 0, "mkfifo");
    assert_refused(&fifo, &["not a regular file", "FIFO"]);
    std::fs::remove_file(&fifo).ok();
}

#[test]
fn directory_is_refused() {
    let dir = temp_path("dir.toml");
    std::fs::create_dir_all(&dir).unwrap();
    assert_refused(&dir, &["not a regular file", "directory"]);
    std::fs::remove_dir(&dir).ok();
}

#[test]
fn file_over_the_size_cap_is_refused_and_one_at_the_cap_loads() {
    // A valid parameter set padded with a TOML comment to exactly the cap, then one byte more.
    let body = "[operating]\ninput_torque = 10.0\n";
    let at_cap = MAX_PARAMETER_FILE_BYTES as usize;
    let mut text = String::from(body);
    text.push('#');
    text.push_str(&"x".repeat(at_cap - body.len() - 2));
    text.push('\n');
    assert_eq!(text.len(), at_cap);
    let path = temp_path("big.toml");
    std::fs::write(&path, &text).unwrap();
    let p = load_with_deadline(&path).expect("a file of exactly the cap loads");
    assert_eq!(p.operating.input_torque, 10.0);
    text.push('\n');
    std::fs::write(&path, &text).unwrap();
    assert_refused(&path, &["larger than the limit", "1048576 bytes"]);
    // A sparse file of 1 GiB is refused after reading at most cap + 1 bytes.
    let sparse = std::fs::File::create(&path).unwrap();
    sparse.set_len(1 << 30).unwrap();
    assert_refused(&path, &["larger than the limit"]);
    std::fs::remove_file(&path).ok();
}

#[test]
fn missing_file_and_bad_utf8_name_the_path() {
    assert_refused(&temp_path("missing.toml"), &["No such file"]);
    let path = temp_path("latin1.json");
    std::fs::write(&path, b"{\"name\": \"\xe9\"}").unwrap();
    assert_refused(&path, &["not valid UTF-8"]);
    std::fs::remove_file(&path).ok();
}
