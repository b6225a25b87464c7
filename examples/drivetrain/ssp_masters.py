"""The drive train Motor -> GearTrain (speed_torque) -> Load from its SSP 1.0 archives (drivetrain.ssp: healthy.ssv
bound, drivetrain_cracked.ssp: cracked.ssv bound; run.py writes them) in the masters that read SSP themselves:

* libcosim: libcosimpy's `CosimExecution.from_ssp_file` (fixed step);
* FMPy: `fmpy.ssp.simulate_ssp` (fixed step, Jacobi). It reads the bound set (`read_ssd`) but does not apply it;
  it applies only its `parameter_set` argument, whose names carry the component prefix, so the bound set is passed
  there as `gearbox.<name>`;
* Ecos (ecospy): `EcosSimulation(ssp_path=...)`, which applies a parameter set only when `init(parameter_set=...)`
  names it (without a name it applies none and GearTrain stays in coupling = 1);
* a container FMU that fmu-manipulation-toolbox's `fmucontainer` assembly builds from the archive, simulated by
  FMPy's `simulate_fmu`. The assembly reads the SSD's components and connections, not its parameter bindings, so the
  bound set is given to the container as its start values.

Every master runs the SSD's DefaultExperiment (0 to 4.5 s) at run.STEP and records the last second (run.STEADY): the
flange signals and GearTrain's stage-I mesh stiffness k_I, where the crack shows.

    cargo xtask fmu --platform linux64 && scripts/python-env.sh
    .venv/bin/python examples/drivetrain/ssp_masters.py [--out results/drivetrain]

prints per parameter set and master the steady output speed, the efficiency P_out / P_in at the flanges, the
minimum of k_I and, where the master reads them back from the FMU, `coupling` and `crack.length`.
"""

import argparse
import shutil
import time
import zipfile
from pathlib import Path

import numpy as np

import run

# The recorded signals: column -> (component, variable); the columns run.system_figures reads, and k_I.
SIGNALS = {
    "motor_w": ("motor", "shaft.w"),
    "gear_tau_in": ("gearbox", "input_shaft.tau"),
    "gear_w_out": ("gearbox", "output_shaft.w"),
    "load_tau": ("load", "flange.tau"),
    "k_I": ("gearbox", "k_I"),
}
READ_BACK = [("gearbox", "coupling"), ("gearbox", "crack.length")]  # the bound set's parameters, read back
MASTERS = ("libcosim", "fmpy", "ecos", "container")


def stop_time():
    """[s] the DefaultExperiment's stopTime of SystemStructure.ssd."""
    import xml.etree.ElementTree as ET

    return float(ET.parse(run.SSD).getroot().find("ssd:DefaultExperiment", run.SSD_NS).get("stopTime"))


def steps(seconds):
    return round(seconds / run.STEP)


def bound_parameters(ssp):
    """{component: {parameter: (type, value string)}} of the parameter sets the archive's SSD binds, as FMPy's
    read_ssd (with schema validation of the SSD and of every bound .ssv) reads them."""
    from fmpy.ssp.ssd import find_components, read_ssd

    ssd = read_ssd(str(ssp), validate=True)
    bound = {}
    for component in find_components(ssd.system):
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    bound.setdefault(component.name, {})[p.name] = (p.type, p.value)
    return bound


def bound_set_name(ssp):
    """The name of the parameter set the archive's SSD binds (one set per archive)."""
    from fmpy.ssp.ssd import find_components, read_ssd

    names = {
        parameter_set.name
        for component in find_components(read_ssd(str(ssp), validate=False).system)
        for binding in component.parameterBindings
        for parameter_set in binding.parameterValues
    }
    if len(names) != 1:
        raise ValueError(f"{ssp} binds the parameter sets {sorted(names)}, not one")
    return names.pop()


def _window(rows, t):
    out = {column: rows[:, k] for k, column in enumerate(SIGNALS)}
    out["t"] = t
    return out


def run_libcosim_ssp(ssp):
    """libcosimpy from_ssp_file at run.STEP: the steady window and the read-back parameters."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=round(run.STEP * run.NS))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {name: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for name, i in index.items()}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    stop = stop_time()
    assert execution.simulate_until(target_time=round((stop - run.STEADY) * run.NS))
    n = steps(run.STEADY)
    rows = np.empty((n, len(SIGNALS)))
    for i in range(n):
        assert execution.step(step_count=1)
        for k, (component, var) in enumerate(SIGNALS.values()):
            rows[i, k] = observer.last_real_values(index[component], [refs[component][var]])[0]
    out = _window(rows, stop - run.STEADY + run.STEP * np.arange(1, n + 1))
    gearbox = index["gearbox"]
    out["read_back"] = {
        "coupling": observer.last_integer_values(gearbox, [refs["gearbox"]["coupling"]])[0],
        "crack.length": observer.last_real_values(gearbox, [refs["gearbox"]["crack.length"]])[0],
    }
    return out


def run_fmpy_ssp(ssp):
    """FMPy's simulate_ssp at run.STEP with the bound set as its parameter_set: the steady window."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    parameter_set = ParameterSet(name=bound_set_name(ssp))
    for component, parameters in bound_parameters(ssp).items():
        for name, (kind, value) in parameters.items():
            parameter_set.parameters.append(Parameter(name=f"{component}.{name}", type=kind, value=value))
    result = simulate_ssp(str(ssp), stop_time=stop_time(), step_size=run.STEP, parameter_set=parameter_set)
    # A row holds the connectors after the step that starts at its time.
    t = result["time"] + run.STEP
    keep = t > t[-1] - run.STEADY + run.STEP / 2
    rows = np.column_stack([result[f"{c}.{v}"][keep] for c, v in SIGNALS.values()])
    return _window(rows, t[keep])


def run_ecos(ssp):
    """Ecos at run.STEP with the bound set named at init: the steady window and the read-back parameters."""
    from ecospy import EcosSimulation

    simulation = EcosSimulation(step_size=run.STEP, ssp_path=str(ssp))
    try:
        simulation.init(parameter_set=bound_set_name(ssp))
        stop = stop_time()
        simulation.step(steps(stop - run.STEADY))
        n = steps(run.STEADY)
        rows = np.empty((n, len(SIGNALS)))
        names = [f"{c}::{v}" for c, v in SIGNALS.values()]
        for i in range(n):
            simulation.step(1)
            rows[i] = [simulation.get_real(name) for name in names]
        out = _window(rows, stop - run.STEADY + run.STEP * np.arange(1, n + 1))
        out["read_back"] = {
            "coupling": simulation.get_integer("gearbox::coupling"),
            "crack.length": simulation.get_real("gearbox::crack.length"),
        }
        simulation.terminate()
    finally:
        simulation.free()
    return out


def container_name(component, variable):
    """The container's name of a recorded signal: its connected variables are locals named <fmu stem, lower case>.
    <variable>; the unconnected k_I is exposed as the output <component>.k_I."""
    if (component, variable) == SIGNALS["k_I"]:
        return f"{component}.{variable}"
    fmu = run.read_ssd()[0][component][0]
    return f"{Path(fmu).stem.lower()}.{variable}"


def build_container(ssp, out_dir):
    """The container FMU of the archive (fmucontainer's Assembly of the .ssp at run.STEP), with the bound set as
    the start values of its components and GearTrain's k_I as an output; returns its path."""
    from fmu_manipulation_toolbox.assembly import Assembly

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    local = out_dir / Path(ssp).name
    if Path(ssp).resolve() != local.resolve():
        shutil.copy(ssp, local)
    assembly = Assembly(local.name, default_step_size=run.STEP, fmu_directory=out_dir)
    components, _ = run.read_ssd()
    for component, parameters in bound_parameters(local).items():
        for name, (_, value) in parameters.items():
            assembly.root.add_start_value(components[component][0], name, value)
    component, variable = SIGNALS["k_I"]
    assembly.root.add_output(components[component][0], variable, container_name(component, variable))
    assembly.make_fmu()
    return out_dir / assembly.root.name


def run_container(fmu):
    """FMPy's simulate_fmu of the container at run.STEP: the steady window."""
    from fmpy import simulate_fmu

    names = [container_name(c, v) for c, v in SIGNALS.values()]
    result = simulate_fmu(
        str(fmu), stop_time=stop_time(), step_size=run.STEP, output_interval=run.STEP, output=names
    )
    t = result["time"]
    keep = t > t[-1] - run.STEADY + run.STEP / 2
    return _window(np.column_stack([result[name][keep] for name in names]), t[keep])


def run_master(master, ssp, work_dir):
    """One master's steady window of the archive `ssp`."""
    if master == "libcosim":
        return run_libcosim_ssp(ssp)
    if master == "fmpy":
        return run_fmpy_ssp(ssp)
    if master == "ecos":
        return run_ecos(ssp)
    if master == "container":
        return run_container(build_container(ssp, Path(work_dir) / f"container_{Path(ssp).stem}"))
    raise ValueError(f"master \"{master}\" is not one of {MASTERS}")


def steady_figures(window):
    """(mean output speed [rad/s], efficiency P_out / P_in at the flanges) of a steady window."""
    efficiency, _ = run.system_figures(window, None)
    return float(np.mean(window["gear_w_out"])), float(efficiency)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(run.REPO / "results" / "drivetrain"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name in run.PARAMETER_SETS:
        ssp = run.write_ssp(out, name)
        with zipfile.ZipFile(ssp) as z:
            print(f"{ssp}: {', '.join(z.namelist())}")
        for master in MASTERS:
            wall = time.perf_counter()
            window = run_master(master, ssp, out)
            speed, efficiency = steady_figures(window)
            back = window.get("read_back")
            print(
                f"{name:8s} {master:9s} output speed {speed:.7f} rad/s, efficiency {efficiency:.6f}, "
                f"min k_I {np.min(window['k_I']):.5e} N/m"
                + (f", read back {back}" if back else "")
                + f" ({time.perf_counter() - wall:.1f} s wall)"
            )


if __name__ == "__main__":
    main()
