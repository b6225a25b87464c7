//! The FMU's binary platforms: how each one is cross-built, stripped and named inside the archive.
//!
//! | FMI platform | Rust target                            | toolchain (installed by `scripts/toolchains.sh`)      |
//! |--------------|----------------------------------------|-------------------------------------------------------|
//! | `linux64`    | `x86_64-unknown-linux-gnu`, glibc 2.17 | `cargo zigbuild` with zig (PyPI `ziglang`) in `.venv` |
//! | `win64`      | `x86_64-pc-windows-gnu`                | Debian's rustc 1.96 with its std sources (`-Z build-std`, `RUSTC_BOOTSTRAP=1`), mingw-w64 gcc as linker |
//! | `aarch64-linux` | `aarch64-unknown-linux-gnu`, glibc 2.17 | Debian's rustc 1.96 with `-Z build-std`, linked by `cargo zigbuild`; stripped by Debian's `aarch64-linux-gnu-strip` |
//!
//! The FMI 2.0 archives carry `linux64` and `win64` (FMPy looks for an FMI 2.0 binary in `linux64` even on an
//! aarch64 machine); the FMI 3.0 archives carry all three, in the platform-tuple folders `x86_64-linux`,
//! `x86_64-windows` and `aarch64-linux`. One library serves both standards (it exports the `fmi2*` and the `fmi3*`
//! functions), so each platform is built once per FMU.
//!
//! `--native` builds linux64 with this machine's own toolchain instead ([`Linux64Build::Native`]): the plain
//! `cargo build --release` of the workspace's default members (the CLI, the packager and the three cdylibs), so
//! the cdylib shares the CLI's build of the model and its dependencies (`target/release/`) and needs no zig; the binary asks for this machine's glibc (2.34 when built on Debian 12), so it
//! runs here and on Linux machines with that glibc or newer. The main job packages that way.
//!
//! Every build leaves the unstripped library, with its debug info, where cargo put it
//! (`target/<rust target>/release/`, `target/release/` for `--native`); the archive gets a stripped copy.

use std::collections::BTreeSet;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Aarch64Linux,
}

/// How the linux64 library is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linux64Build {
    /// `cargo zigbuild` against glibc 2.17: runs on every Linux of the README's platform table.
    Portable,
    /// This machine's toolchain and C library, in the CLI's target folder (`target/release/`).
    Native,
}

/// One platform's library of one package: the unstripped build output and its stripped copy for the archive.
pub struct Binary {
    pub platform: Platform,
    pub unstripped: PathBuf,
    pub stripped: PathBuf,
    /// The manifest (`Cargo.toml`) of every crate the build compiled, as cargo reported it: where the licence
    /// texts of the binary's crates are read from (`licenses.rs`).
    pub manifests: BTreeSet<PathBuf>,
}

/// What one build reported: the cdylib and the manifests of the crates compiled for it.
struct Built {
    library: PathBuf,
    manifests: BTreeSet<PathBuf>,
}

/// The glibc version the linux64 and aarch64 binaries are linked against (their symbol versions stay at or below it).
pub const GLIBC_FLOOR: &str = "2.17";
/// Debian's rustc that builds the win64 and aarch64 standard libraries from source (packages rustc-web,
/// rust-web-src).
const DEBIAN_RUSTC: &str = "/usr/bin/rustc";
const DEBIAN_CARGO: &str = "/usr/bin/cargo";
const DEBIAN_RUSTC_VERSION: &str = "rustc 1.96.";
const DEBIAN_STD_SOURCES: &str = "/usr/lib/rustlib/src/rust/library/std";
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";
const MINGW_STRIP: &str = "x86_64-w64-mingw32-strip";
const AARCH64_STRIP: &str = "aarch64-linux-gnu-strip";

impl Platform {
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Aarch64Linux];

    /// The platform's name on the command line (`--platform`): the FMI 2.0 platform folder under `binaries/`
    /// where FMI 2.0 has one, the FMI 3.0 platform tuple for aarch64.
    pub fn fmi_name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// Does the FMI 2.0 archive carry this platform? (aarch64 is in the FMI 3.0 archives only.)
    pub fn in_fmi2(self) -> bool {
        self != Platform::Aarch64Linux
    }

    /// The FMI 3.0 platform tuple: the folder under `binaries/` of an FMI 3.0 archive.
    pub fn fmi3_tuple(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    pub fn parse(name: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.fmi_name() == name)
    }

    /// The shared-library extension, without the dot.
    pub fn library_extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
        }
    }

    pub fn rust_target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-pc-windows-gnu",
            Platform::Aarch64Linux => "aarch64-unknown-linux-gnu",
        }
    }

    /// `binaries/<platform>/<modelIdentifier>.<ext>` (no "lib" prefix) in an FMI 2.0 archive.
    pub fn archive_path(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi_name(),
            self.library_extension()
        )
    }

    /// `binaries/<platform tuple>/<modelIdentifier>.<ext>` in an FMI 3.0 archive.
    pub fn fmi3_archive_path(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi3_tuple(),
            self.library_extension()
        )
    }

    /// What this machine lacks to build the platform (empty when it can).
    pub fn missing_tools(self, root: &Path, linux64: Linux64Build) -> Vec<String> {
        let mut missing = Vec::new();
        match self {
            Platform::Linux64 if linux64 == Linux64Build::Native => {
                if !runs("strip", &["--version"]) {
                    missing.push("strip (Debian binutils)".into());
                }
            }
            Platform::Linux64 | Platform::Aarch64Linux => {
                if self == Platform::Aarch64Linux {
                    missing.extend(debian_rustc_missing());
                    if !runs(AARCH64_STRIP, &["--version"]) {
                        missing.push(format!(
                            "{AARCH64_STRIP} (Debian binutils-aarch64-linux-gnu)"
                        ));
                    }
                }
                if !zigbuild(root).exists() {
                    missing.push(format!(
                        "{} (PyPI cargo-zigbuild)",
                        zigbuild(root).display()
                    ));
                }
                let zig = Command::new(venv_bin(root).join("python"))
                    .args(["-m", "ziglang", "version"])
                    .output();
                if !zig.is_ok_and(|o| o.status.success()) {
                    missing.push("zig in .venv (PyPI ziglang)".into());
                }
                if self == Platform::Linux64 && !runs("strip", &["--version"]) {
                    missing.push("strip (Debian binutils)".into());
                }
            }
            Platform::Win64 => {
                missing.extend(debian_rustc_missing());
                if !runs(MINGW_GCC, &["--version"]) {
                    missing.push(format!("{MINGW_GCC} (Debian gcc-mingw-w64-x86-64)"));
                }
                if !runs(MINGW_STRIP, &["--version"]) {
                    missing.push(format!("{MINGW_STRIP} (Debian binutils-mingw-w64-x86-64)"));
                }
            }
        }
        missing
    }

    /// The cargo command that builds `package`'s cdylib for this platform, with JSON messages on stdout.
    fn build_command(self, root: &Path, package: &str, linux64: Linux64Build) -> Command {
        let mut command = match self {
            // the workspace's default members, as a plain `cargo build --release` builds them (Cargo.toml)
            Platform::Linux64 if linux64 == Linux64Build::Native => {
                let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
                c.arg("build");
                c
            }
            Platform::Linux64 => {
                let mut c = Command::new(zigbuild(root));
                // cargo-zigbuild finds zig as `python3 -m ziglang`: the venv's python3 first on PATH.
                c.env("PATH", prepend_path(&venv_bin(root)))
                    .arg("zigbuild")
                    .arg(format!("--target={}.{GLIBC_FLOOR}", self.rust_target()));
                c
            }
            Platform::Win64 => {
                let mut c = Command::new(DEBIAN_CARGO);
                c.env("RUSTC", DEBIAN_RUSTC)
                    .env_remove("RUSTUP_TOOLCHAIN")
                    // -Z build-std is unstable; Debian's stable rustc takes it with RUSTC_BOOTSTRAP=1.
                    .env("RUSTC_BOOTSTRAP", "1")
                    .env("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", MINGW_GCC)
                    .arg("build")
                    .args(["-Z", "build-std=std,panic_unwind"])
                    .arg(format!("--target={}", self.rust_target()));
                c
            }
            Platform::Aarch64Linux => {
                let mut c = Command::new(zigbuild(root));
                // Debian's cargo and rustc (first on PATH, and RUSTC) compile the standard library for the target;
                // zig, found as the venv's `python3 -m ziglang`, links against glibc 2.17.
                let debian_first = prepend_path(Path::new("/usr/bin"));
                c.env("PATH", prepend_path_to(&venv_bin(root), debian_first))
                    .env("RUSTC", DEBIAN_RUSTC)
                    .env_remove("RUSTUP_TOOLCHAIN")
                    .env("RUSTC_BOOTSTRAP", "1")
                    .arg("zigbuild")
                    .args(["-Z", "build-std=std,panic_unwind"])
                    .arg(format!("--target={}.{GLIBC_FLOOR}", self.rust_target()));
                c
            }
        };
        command.current_dir(root).arg("--release");
        if !(self == Platform::Linux64 && linux64 == Linux64Build::Native) {
            command.args(["--lib", "--package", package]);
        }
        command.arg("--message-format=json-render-diagnostics");
        command
    }

    /// Build `package`'s cdylib for this platform: the path cargo reports for it (unstripped) and the manifests of
    /// the crates compiled for it.
    fn build(self, root: &Path, package: &str, linux64: Linux64Build) -> Result<Built, String> {
        let mut child = self
            .build_command(root, package, linux64)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("{}: cannot run the build: {e}", self.fmi_name()))?;
        let stdout = child.stdout.take().ok_or("the build has no stdout")?;
        let extension = format!(".{}", self.library_extension());
        let mut library = None;
        let mut manifests = BTreeSet::new();
        for line in BufReader::new(stdout).lines() {
            let line = line.map_err(|e| format!("reading cargo's output: {e}"))?;
            let Ok(message) = serde_json::from_str::<serde_json::Value>(&line) else {
                continue;
            };
            if message["reason"] != "compiler-artifact" {
                continue;
            }
            if let Some(manifest) = message["manifest_path"].as_str() {
                manifests.insert(PathBuf::from(manifest));
            }
            let is_cdylib = message["target"]["name"] == package.replace('-', "_")
                && message["target"]["kind"]
                    .as_array()
                    .is_some_and(|k| k.iter().any(|k| k == "cdylib"));
            if is_cdylib {
                let files = message["filenames"].as_array().cloned().unwrap_or_default();
                library = files
                    .iter()
                    .filter_map(|f| f.as_str())
                    .find(|f| f.ends_with(&extension))
                    .map(PathBuf::from);
            }
        }
        let status = child
            .wait()
            .map_err(|e| format!("waiting for the build: {e}"))?;
        if !status.success() {
            return Err(format!("{} build failed ({status})", self.fmi_name()));
        }
        let library = library.ok_or_else(|| {
            format!(
                "{}: cargo reported no cdylib ({extension}) for package {package}",
                self.fmi_name()
            )
        })?;
        Ok(Built { library, manifests })
    }

    /// Write a copy of `library` without debug info and symbol table to `out` (the dynamic exports stay). The PE
    /// header gets the time stamp `epoch` (binutils' strip writes the current time otherwise).
    pub fn strip(self, library: &Path, out: &Path, epoch: i64) -> Result<(), String> {
        let tool = match self {
            Platform::Linux64 => "strip",
            Platform::Win64 => MINGW_STRIP,
            Platform::Aarch64Linux => AARCH64_STRIP,
        };
        if let Some(dir) = out.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        let status = Command::new(tool)
            .env("SOURCE_DATE_EPOCH", epoch.to_string())
            .arg("--strip-all")
            .arg("-o")
            .arg(out)
            .arg(library)
            .status()
            .map_err(|e| format!("cannot run {tool}: {e}"))?;
        if !status.success() {
            return Err(format!("{tool} {} failed ({status})", library.display()));
        }
        Ok(())
    }
}

/// Build and strip `package` for each platform, after checking that every toolchain is there: a missing one fails
/// the whole command before anything is built, naming what is missing.
pub fn build_all(
    root: &Path,
    package: &str,
    platforms: &[Platform],
    linux64: Linux64Build,
    stripped_dir: &Path,
    epoch: i64,
) -> Result<Vec<Binary>, String> {
    let missing: Vec<String> = platforms
        .iter()
        .flat_map(|p| {
            p.missing_tools(root, linux64)
                .into_iter()
                .map(move |tool| format!("  {}: {tool}", p.fmi_name()))
        })
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "cannot build every platform, missing:\n{}\nInstall them with scripts/toolchains.sh, or package only \
             the platforms this machine can build with --platform NAME (one of {}).",
            missing.join("\n"),
            Platform::ALL.map(Platform::fmi_name).join(", ")
        ));
    }
    let mut binaries = Vec::new();
    for &platform in platforms {
        let Built {
            library: unstripped,
            manifests,
        } = platform.build(root, package, linux64)?;
        let name = unstripped
            .file_name()
            .ok_or("the library path has no file name")?;
        let stripped = stripped_dir.join(platform.fmi_name()).join(name);
        platform.strip(&unstripped, &stripped, epoch)?;
        binaries.push(Binary {
            platform,
            unstripped,
            stripped,
            manifests,
        });
    }
    Ok(binaries)
}

/// What this machine lacks of Debian's rustc that builds a standard library from source (win64, aarch64).
fn debian_rustc_missing() -> Vec<String> {
    let mut missing = Vec::new();
    let version = Command::new(DEBIAN_RUSTC).arg("--version").output();
    match version {
        Ok(o) if String::from_utf8_lossy(&o.stdout).starts_with(DEBIAN_RUSTC_VERSION) => {}
        _ => missing.push(format!("{DEBIAN_RUSTC} 1.96 (Debian rustc-web)")),
    }
    if !Path::new(DEBIAN_CARGO).exists() {
        missing.push(format!("{DEBIAN_CARGO} (Debian cargo-web)"));
    }
    if !Path::new(DEBIAN_STD_SOURCES).exists() {
        missing.push(format!("{DEBIAN_STD_SOURCES} (Debian rust-web-src)"));
    }
    missing
}

fn venv_bin(root: &Path) -> PathBuf {
    root.join(".venv").join("bin")
}

fn zigbuild(root: &Path) -> PathBuf {
    venv_bin(root).join("cargo-zigbuild")
}

fn prepend_path(dir: &Path) -> std::ffi::OsString {
    prepend_path_to(dir, std::env::var_os("PATH").unwrap_or_default())
}

fn prepend_path_to(dir: &Path, path: std::ffi::OsString) -> std::ffi::OsString {
    let mut paths = vec![dir.to_path_buf()];
    paths.extend(std::env::split_paths(&path));
    std::env::join_paths(paths).unwrap_or_default()
}

fn runs(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}
