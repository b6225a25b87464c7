"""Binary hygiene of the packaged binaries: binaries/linux64/GearTrain.so exports only fmi2* and fmi3* symbols,
needs only the C runtime and no glibc symbol version above 2.17; binaries/win64/GearTrain.dll exports exactly the
same functions and imports only Windows system DLLs; both are stripped and the whole FMU stays within 3 MB."""

import re
import shutil
import subprocess
import zipfile

import pytest

GLIBC_FLOOR = (2, 17)
FMU_SIZE_LIMIT = 3 * 1024 * 1024  # bytes, both platforms
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"
# The DLLs every Windows (10 and later) ships in System32; api-ms-win-* are its API sets.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "bcryptprimitives.dll", "msvcrt.dll", "advapi32.dll",
                       "ws2_32.dll", "userenv.dll", "user32.dll", "shell32.dll", "ole32.dll"}


@pytest.fixture(scope="module")
def shared_object(unzipdir):
    return unzipdir / "binaries" / "linux64" / "GearTrain.so"


@pytest.fixture(scope="module")
def dll(unzipdir):
    assert shutil.which(MINGW_OBJDUMP), f"{MINGW_OBJDUMP} is missing: scripts/toolchains.sh installs it"
    path = unzipdir / "binaries" / "win64" / "GearTrain.dll"
    assert path.exists(), "the FMU has no win64 binary (scripts/toolchains.sh, then cargo xtask fmu)"
    return path


def run(*command):
    return subprocess.run(command, check=True, capture_output=True, text=True).stdout


def exported_symbols(shared_object):
    out = run("nm", "-D", "--defined-only", str(shared_object))
    return sorted(line.split()[-1] for line in out.splitlines() if line.strip())


@pytest.mark.skipif(shutil.which("nm") is None, reason="binutils nm is not installed")
def test_only_fmi_symbols_are_exported(shared_object):
    """The 34 functions of FMI 2.0 Co-Simulation (25 common + 9) and the 75 of fmi3Functions.h: one library serves
    GearTrain.fmu and GearTrain-fmi3.fmu."""
    symbols = exported_symbols(shared_object)
    fmi2 = [s for s in symbols if s.startswith("fmi2")]
    fmi3 = [s for s in symbols if s.startswith("fmi3")]
    assert len(fmi2) == 34 and len(fmi3) == 75, symbols
    assert len(symbols) == len(fmi2) + len(fmi3), [s for s in symbols if not s.startswith(("fmi2", "fmi3"))]


@pytest.mark.skipif(shutil.which("ldd") is None, reason="ldd is not available")
def test_needs_only_the_c_runtime(shared_object):
    out = run("ldd", str(shared_object))
    libraries = {re.split(r"\s", line.strip())[0] for line in out.splitlines() if line.strip()}
    allowed = re.compile(r"^(linux-vdso\.so\.1|/lib64/ld-linux-x86-64\.so\.2|lib(c|m|gcc_s|pthread|dl)\.so\.\d+)$")
    assert all(allowed.match(lib) for lib in libraries), libraries


def glibc_versions(shared_object):
    """Every GLIBC_x.y version the dynamic symbols of the library require."""
    out = run("objdump", "-T", str(shared_object))
    found = {tuple(int(p) for p in m.split(".")) for m in re.findall(r"\bGLIBC_(\d+(?:\.\d+)+)\b", out)}
    assert found, "no GLIBC symbol version found: objdump -T output changed?\n" + out[:2000]
    return found


def test_glibc_floor_is_2_17(shared_object):
    newest = max(glibc_versions(shared_object))
    assert newest <= GLIBC_FLOOR, f"the .so needs GLIBC_{'.'.join(map(str, newest))}, more than 2.17"


def dll_tables(dll):
    """(exported names, imported DLL names) of a PE file, from mingw objdump's private headers."""
    out = run(MINGW_OBJDUMP, "-p", str(dll))
    imports = {m.lower() for m in re.findall(r"^\s*DLL Name: (\S+)", out, re.MULTILINE)}
    table = out.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "no export name table in objdump -p"
    section = table[1].split("\n\n", 1)[0]
    exports = sorted(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)", section, re.MULTILINE))
    return exports, imports


def test_dll_exports_exactly_the_fmi_functions_of_the_so(dll, shared_object):
    exports, _ = dll_tables(dll)
    assert exports == exported_symbols(shared_object)


def test_dll_imports_only_windows_system_dlls(dll):
    _, imports = dll_tables(dll)
    foreign = {d for d in imports if d not in WINDOWS_SYSTEM_DLLS and not d.startswith("api-ms-win-")}
    assert not foreign, f"the DLL needs non-system DLLs {foreign} (imports: {sorted(imports)})"


def section_names(objdump, binary):
    out = run(objdump, "-h", str(binary))
    return set(re.findall(r"^\s*\d+\s+(\S+)", out, re.MULTILINE))


def test_so_is_stripped(shared_object):
    out = run("readelf", "-S", "-W", str(shared_object))
    sections = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)", out, re.MULTILINE))
    assert ".dynsym" in sections, sections
    assert not {s for s in sections if s.startswith(".debug") or s == ".symtab"}, sections


def test_dll_is_stripped(dll):
    sections = section_names(MINGW_OBJDUMP, dll)
    assert ".edata" in sections, sections
    assert not {s for s in sections if s.startswith(".debug")}, sections


def test_fmu_with_both_platforms_is_at_most_3_mb(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
    assert {"binaries/linux64/GearTrain.so", "binaries/win64/GearTrain.dll"} <= set(names), names
    assert fmu_path.stat().st_size <= FMU_SIZE_LIMIT, fmu_path.stat().st_size
