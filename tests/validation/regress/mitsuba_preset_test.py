#!/usr/bin/env python3
"""ctest regress_external_mitsuba: `warpbench regress --renderer mitsuba` with
Mitsuba 3's own command-line renderer against the shipped Mitsuba references.

Exits 77 (ctest SKIP_RETURN_CODE: reported as skipped, never as passed) when
the `mitsuba` command is not installed (pip install mitsuba); the tests of
the external-renderer wiring do not need it (test_external_renderer.cpp).

  mitsuba_preset_test.py WARPBENCH SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def main():
    warpbench, source = sys.argv[1], sys.argv[2]
    mitsuba = shutil.which("mitsuba")
    if mitsuba is None or subprocess.run([mitsuba, "--help"], capture_output=True).returncode != 0:
        print("SKIPPED: the mitsuba command is not available (pip install mitsuba)")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "results.json")
        # probe_fov_x: a Mitsuba-referenced case; cbox-nori: Nori XML, which
        # Mitsuba cannot read (skipped); cbox-mats-vs-mis: a cross case (skipped).
        command = [warpbench, "regress", "--quiet", "--suite", os.path.join(source, "scenes/suite.json"),
                   "--renderer", "mitsuba", "--renders", "4", "--without-ours",
                   "--only", "^(probe_fov_x|cbox-nori|cbox-mats-vs-mis)$", "--json", out]
        run = subprocess.run(command, capture_output=True, text=True)
        print(run.stdout + run.stderr)
        if run.returncode != 0:
            print(f"FAIL: exit code {run.returncode}")
            return 1
        cases = {c["name"]: c for c in json.load(open(out))["cases"]}
        problems = []
        probe = cases["probe_fov_x"]
        if probe["verdict"] != "pass":
            problems.append(f"probe_fov_x: {probe['verdict']} ({probe['reason']})")
        if not probe["renderer"]["version"].startswith("3."):
            problems.append(f"no Mitsuba version in {probe['renderer']}")
        if len(probe["renderer"]["renders"]) != 4:
            problems.append("not 4 renders")
        for name in ("cbox-nori", "cbox-mats-vs-mis"):
            if cases[name]["verdict"] != "skipped":
                problems.append(f"{name}: {cases[name]['verdict']}, expected skipped")
        if "reads only Mitsuba 3 XML" not in cases["cbox-nori"]["reason"]:
            problems.append(f"cbox-nori: {cases['cbox-nori']['reason']}")
        for p in problems:
            print("FAIL:", p)
        return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
