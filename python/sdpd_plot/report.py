"""The validation report: `python3 -m sdpd_plot.report DATA_DIR --out docs/validation --set quick|full`.

DATA_DIR holds what the validation tests wrote with SDPD_REPORT_DIR=DATA_DIR (see validation.py);
scripts/validate.sh runs the tests and then this. Writes into OUT:
  README.md     date, git hash, which set, runtime; the table of every checked quantity (measured, reference,
                error, tolerance, pass/fail); one section per test with its figure and caption
  <test>.png    one figure per test (sdpd against its reference)
  checks.csv    all check rows in one file
Earlier *.png, README.md and checks.csv in OUT are removed first. With --junit (the file of
`ctest --output-junit`) each test's CTest status and time are listed too, and a test that failed without
writing checks is reported. The exit code is 0 when the report was written, whatever the checks say.
"""
import argparse
import csv
import datetime
import glob
import math
import os
import subprocess
import sys
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from .validation import plot_curves, read_directory

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def git_hash():
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], cwd=REPO, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


@dataclass
class TestRun:
    status: str  # passed, failed, not run
    seconds: float
    output: str  # what the test printed between gtest's RUN and OK/FAILED lines


def read_junit(path):
    """test name -> TestRun from a CTest JUnit file, in the order CTest lists them."""
    tests = {}
    for case in ET.parse(path).getroot().iter("testcase"):
        if case.find("failure") is not None or case.find("error") is not None or case.get("status") == "fail":
            status = "failed"
        elif case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
            status = "not run"
        else:
            status = "passed"
        out = case.findtext("system-out") or ""
        body = re.search(r"\[ RUN +\] [^\n]*\n(.*?)(?=^\[ +(OK|FAILED) +\])", out, re.S | re.M)
        tests[case.get("name")] = TestRun(status, float(case.get("time", "nan")), body.group(1) if body else out)
    return tests


def significant(x, digits=4):
    if not math.isfinite(x):
        return "–"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def value_texts(c):
    """(measured, reference) as text. The measured value is given ± its standard error (2 significant digits,
    the value to the same decimal place), or, against a non-zero reference, to the second digit of their
    difference; a non-integer reference to the same decimal place."""
    x, se, ref = c.measured, c.standard_error, c.reference
    decimals = None
    if math.isfinite(se) and se > 0:
        decimals = max(0, 1 - math.floor(math.log10(se)))
        measured = f"{x:.{decimals}f} ± {se:.{decimals}f}"
    elif ref and math.isfinite(x) and math.isfinite(ref) and x != ref:
        decimals = min(10, max(0, 1 - math.floor(math.log10(abs(x - ref)))))
        measured = f"{x:.{decimals}f}"
    else:
        measured = significant(x)
    if math.isfinite(ref) and ref == round(ref):
        reference = f"{ref:.0f}"
    else:
        reference = f"{ref:.{decimals}f}" if decimals is not None else significant(ref)
    return measured, reference


def duration(seconds):
    if seconds < 10:
        return f"{seconds:.1f} s"
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.1f} min"


def md(text):
    """Markdown table cell text."""
    return text.replace("|", "\\|")


def write_report(data_dir, out, which, git, runtime, junit, command):
    checks, curves = read_directory(data_dir)
    tests = read_junit(junit) if junit else {}
    # Alphabetical, with each Full variant next to its quick one.
    names = sorted(set(tests) | set(curves) | {c.test for c in checks}, key=lambda n: (n.replace("Full", ""), n))
    if not names:
        sys.exit(f"{data_dir}: no validation data (*.checks.csv, *.curves.csv); run the tests with SDPD_REPORT_DIR")
    order = {n: i for i, n in enumerate(names)}
    checks.sort(key=lambda c: order[c.test])  # stable: a test's checks stay in the order it made them
    os.makedirs(out, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.png")) + [os.path.join(out, f) for f in ("README.md", "checks.csv")]:
        if os.path.exists(old):
            os.remove(old)

    for name in curves:
        plot_curves(curves[name], os.path.join(out, f"{name}.png"))
    with open(os.path.join(out, "checks.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["test", "quantity", "measured", "standard_error", "reference", "error", "tolerance", "pass"])
        for c in checks:
            w.writerow([c.test, c.quantity, repr(c.measured), repr(c.standard_error), repr(c.reference),
                        repr(c.error), repr(c.tolerance), "true" if c.passed else "false"])

    checked = {c.test for c in checks}
    failed_checks = [c for c in checks if not c.passed]
    failed_tests = [n for n, t in tests.items() if t.status != "passed"]
    date = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    label = {"quick": "quick set (CTest label `quick`: the variants CI runs)",
             "full": "full set (CTest labels `quick` and `validation`: every validation test)"}[which]
    result = f"**{len(checks) - len(failed_checks)} of {len(checks)} checks pass**"
    if tests:
        result += f", {len(tests) - len(failed_tests)} of {len(tests)} tests pass"
    lines = [
        "# sdpd validation report",
        "",
        f"* {label}: {len(names)} tests, generated {date}",
        f"* git `{git}`" + (f", runtime {duration(runtime)} (wall clock)" if runtime is not None else ""),
        f"* command: `{command or 'scripts/validate.sh'}`",
        f"* result: {result}",
        "",
        "Regenerate this page whenever a model changes: `scripts/validate.sh` (full set) or "
        "`scripts/validate.sh --quick`. Every case compares sdpd with an analytic or published reference (named in each caption); the "
        "cases run in reduced (dimensionless) units, stated in each caption. A check passes when its error is "
        "below its tolerance. The error is |measured − reference|, or the measured value itself where it is an "
        "error measure (reference 0), or |measured/reference − 1| for the Taylor–Green rate; ± is one standard "
        "error from independent blocks of the run. The same numbers are in [checks.csv](checks.csv).",
        "",
        "## Checks",
        "",
        "| test | quantity | measured | reference | error | tolerance | pass |",
        "|---|---|---|---|---|---|---|",
    ]
    previous = None
    for c in checks:
        test = f"[{c.test}](#{anchor(c.test)})" if c.test != previous else ""
        previous = c.test
        measured, reference = value_texts(c)
        lines.append(f"| {test} | {md(c.quantity)} | {measured} | {reference} | "
                     f"{significant(c.error, 3)} | {significant(c.tolerance, 3)} | "
                     f"{'pass' if c.passed else '**FAIL**'} |")
    for n in names:
        if n not in checked:
            status = tests[n].status if n in tests else "no data"
            lines.append(f"| {n} | (no checks recorded) | – | – | – | – | **{status.upper()}** |")
    lines += ["", "## Cases", ""]
    for n in names:
        lines += [f"### {n}", ""]
        if n in curves:
            c = curves[n]
            lines += [f"![{md(c.title)}]({n}.png)", "", c.caption, ""]
        else:
            lines += ["(no figure: the test wrote no curves)", ""]
        if n in tests:
            t = tests[n]
            lines += [f"<details><summary>CTest: {t.status}, {duration(t.seconds)}; test output</summary>", "",
                      "```", t.output.rstrip() or "(no output)", "```", "", "</details>", ""]
    with open(os.path.join(out, "README.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    print(f"wrote {os.path.join(out, 'README.md')}: {len(checks)} checks ({len(failed_checks)} failing), "
          f"{len(curves)} figures")


def anchor(heading):
    """The GitHub anchor of a Markdown heading."""
    return "".join(ch for ch in heading.lower() if ch.isalnum() or ch in "-_ ").replace(" ", "-")


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m sdpd_plot.report", description=__doc__.split("\n")[0])
    p.add_argument("data_dir", help="the folder the validation tests wrote into (SDPD_REPORT_DIR)")
    p.add_argument("--out", required=True, help="the report folder (docs/validation)")
    p.add_argument("--set", dest="which", choices=("quick", "full"), required=True, help="which tests were run")
    p.add_argument("--git", default=None, help="git hash of the tested code (default: git describe in the repository)")
    p.add_argument("--runtime", type=float, default=None, help="wall-clock seconds of the test run")
    p.add_argument("--junit", default=None, help="ctest --output-junit file of the run")
    p.add_argument("--command", default=None, help="the command that produced the data, shown in the report")
    a = p.parse_args(argv)
    write_report(a.data_dir, a.out, a.which, a.git or git_hash(), a.runtime, a.junit, a.command)


if __name__ == "__main__":
    main()
