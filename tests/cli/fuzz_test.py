#!/usr/bin/env python3
"""Fuzz-style test of the sdpd executable on bad, overflowing and non-finite inputs.

usage: fuzz_test.py SDPD WORKDIR SOURCE_DIR

Every file in tests/data/broken, and every numeric key of a few resolved cases set (--set) to 1e308,
-1e308, nan, inf, the int64 extremes and an integer that overflows int64, goes through `sdpd check`
and, when check accepts it, a 5-step `sdpd run`. Each must:
  - exit with 0, 1 or 2 (never a signal or an abort),
  - on exit 2 (bad input) print an `error:` line that names the case file or the key that was set,
  - on exit 1 (the run went non-finite) print an `error:` line and leave a thermo.csv of finite rows,
  - on exit 0 have been valid: check and run both accept it and thermo.csv holds finite numbers only.
The known overflows of the time step and of Lees-Edwards must be refused by check (exit 2).
"""
import math
import pathlib
import shutil
import subprocess
import sys
import tomllib

SDPD, WORK, SOURCE = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
FLOATS = ["1e308", "-1e308", "nan", "inf", "-inf"]
INTEGERS = ["9223372036854775807", "-9223372036854775808", "99999999999999999999", "1e308", "nan"]
# Inputs whose derived numbers (|v|, nu = eta/rho, the Lees-Edwards streaming speed) overflow: check
# must refuse them.
OVERFLOWS = [
    ["body_force.acceleration=[1e200,0.0]"],
    ["initial.velocity='uniform'", "initial.value=[1e200,0.0]"],
    ["fluid.shear_viscosity=1e300", "fluid.density=1e-10"],
]
LEES_EDWARDS_OVERFLOWS = [["lees_edwards.shear_rate=1e300"]]
DPD_CASE = f"""[model]
type = "dpd"
[system]
dimension = 3
box = [{4 * 3 ** (-1 / 3)!r}, {4 * 3 ** (-1 / 3)!r}, {4 * 3 ** (-1 / 3)!r}]
[lattice]
type = "cubic"
[dpd]
kT = 1.0
density = 3.0
[initial]
velocity = "maxwell_boltzmann"
"""

failures = []
exit_codes = {}


def sdpd(*args):
    r = subprocess.run([SDPD, *args], capture_output=True, text=True, timeout=60)
    exit_codes[r.returncode] = exit_codes.get(r.returncode, 0) + 1
    return r.returncode, r.stderr


def error_lines(stderr):
    return [line for line in stderr.splitlines() if line.startswith("error")]


def finite_thermo(out):
    """None if thermo.csv (if any) holds finite numbers only, else the first bad cell."""
    path = out / "thermo.csv"
    if not path.exists():
        return None
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    for line in lines[1:]:
        for name, cell in zip(header, line.split(",")):
            if not math.isfinite(float(cell)):
                return f"{name} = {cell} in the row '{line}'"
    return None


def expect(what, rc, stderr, out, names):
    """Checks one invocation's exit code and message; returns rc."""
    if rc not in (0, 1, 2):
        failures.append(f"{what}: exit code {rc} (a signal or an abort)\n{stderr}")
        return rc
    errors = error_lines(stderr)
    if rc != 0 and not errors:
        failures.append(f"{what}: exit code {rc} without an error line\n{stderr}")
    if rc == 2 and not any(n in e for e in errors for n in names):
        failures.append(f"{what}: the error names none of {names}\n{stderr}")
    bad = finite_thermo(out) if out else None
    if bad:
        failures.append(f"{what}: exit code {rc} with a non-finite thermo.csv cell: {bad}")
    return rc


def check_then_run(case, sets, names, must_fail=False):
    """sdpd check, then (when check accepts) a 5-step run in a fresh output directory."""
    over = [a for s in sets for a in ("--set", s)]
    what = f"{case.name} {' '.join(sets)}"
    rc = expect(f"check {what}", *sdpd("check", str(case), *over), None, names)
    if must_fail and rc != 2:
        failures.append(f"check {what}: exit code {rc}, expected 2 (the input overflows)")
    if rc != 0:
        return
    out = WORK / "out"
    shutil.rmtree(out, ignore_errors=True)
    rc = expect(f"run {what}", *sdpd("run", str(case), "--out", str(out), "--no-progress", "--set", "time.steps=5",
                                     *over), out, names)
    if rc == 0 and any(s.split("=", 1)[1].lstrip("-") in ("nan", "inf") for s in sets):
        failures.append(f"run {what}: exit code 0 for a non-finite value")


def numeric_keys(node, path=""):
    """(dotted key path, value) of every number in a resolved case; arrays of numbers as a whole."""
    items = node.items() if isinstance(node, dict) else enumerate(node)
    for k, v in items:
        p = f"{path}.{k}" if path else str(k)
        if isinstance(v, (dict, list)) and not (isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v)):
            yield from numeric_keys(v, p)
        elif isinstance(v, (int, float, list)) and not isinstance(v, bool):
            yield p, v


def toml_value(x):
    return repr(x) if isinstance(x, float) else str(x)


def key_names(path):
    """How an error message may name the key: fluid.kT, walls[1].velocity, or the --set item."""
    parts = path.split(".")
    bracketed = parts[0] + "".join(f"[{p}]" if p.isdigit() else f".{p}" for p in parts[1:])
    return [path, bracketed, "--set"]


def fuzz_keys(case):
    rc = subprocess.run([SDPD, "check", str(case)], capture_output=True, text=True)
    resolved = tomllib.loads(rc.stdout.split("# derived")[0])
    resolved.pop("sdpd", None)  # provenance, not read
    for path, value in numeric_keys(resolved):
        if isinstance(value, list):
            for i in range(len(value)):
                for bad in FLOATS:
                    elements = [toml_value(x) for x in value]
                    elements[i] = bad
                    check_then_run(case, [f"{path}=[{','.join(elements)}]"], key_names(path))
        else:
            for bad in INTEGERS if isinstance(value, int) else FLOATS:
                check_then_run(case, [f"{path}={bad}"], key_names(path))


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    for path in sorted((SOURCE / "tests/data/broken").iterdir()):
        check_then_run(path, [], [path.name])
    poiseuille = SOURCE / "examples/poiseuille_2d/case.toml"
    lees_edwards = SOURCE / "examples/lees_edwards_2d/case.toml"
    dpd = WORK / "dpd.toml"
    dpd.write_text(DPD_CASE)
    for sets in OVERFLOWS:
        check_then_run(poiseuille, sets, [s.split("=")[0] for s in sets], must_fail=True)
    for sets in LEES_EDWARDS_OVERFLOWS:
        check_then_run(lees_edwards, sets, [s.split("=")[0] for s in sets], must_fail=True)
    for case in (poiseuille, lees_edwards, dpd):
        fuzz_keys(case)
    for f in failures:
        print(f"FAIL {f}")
    counts = ", ".join(f"exit {rc}: {n}" for rc, n in sorted(exit_codes.items()))
    print(f"{sum(exit_codes.values())} invocations ({counts}), {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
