#!/usr/bin/python3
"""End-to-end test of the study driver (share/scripts/study.py) on a tiny study.

Writes a study of two groups into a temporary folder: plate_impact at two resolutions (a convergence group) and a
scheme knob (mcsph against conventional) whose mcsph run has the same effective options as the finer resolution run,
all to 0.4 us on short bars. Runs the driver and checks that:
- it exits 0 and writes results.csv, table.md, error_vs_wall.png, error_vs_cpu.png and convergence.png (real PNGs,
  not empty);
- the CSV holds exactly the four runs of the study, in order, each done, with finite positive wall and set-up times,
  the dL of its options, a finite mean error, the errors recomputed from the metrics and references, and the
  per-stage seconds from -log_view (the MCSPH stages for mcsph, the conventional stages for conventional);
- the shared run ran once (one metrics file for the two rows) and the two rows carry the same numbers;
- table.md has a row for every run in its group's section;
- a study file with an undefined reference is refused with exit 2 and a message.

Exit status: 0 pass, 1 fail, 77 skipped (numpy or matplotlib cannot be imported; CTest SKIP_RETURN_CODE 77).
"""

import csv
import math
import os
import subprocess
import sys
import tempfile

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
except ImportError as e:
    print(f"skipped: {e}")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
STUDY = os.path.join(REPO, "share", "scripts", "study.py")

failures = 0


def check(what, ok):
    global failures
    print(f"{what}: {'yes' if ok else 'no'}")
    if not ok:
        failures += 1


SHORT = "-options_file @OPTIONS@/plate_impact.opts -ts_max_time 0.4e-6 -mcsph_plate_impact_flyer_length 3e-3 -mcsph_plate_impact_target_length 4e-3"
TINY = f"""# tiny study for tests/cli/check_study.py
study tiny
base -mcsph_strict
reference plate_exact elastic_speed_m_s 6490 plastic_speed_m_s 5644 plastic_sigma_xx_GPa 3.224
group plate_resolution
  kind convergence
  reference plate_exact
  base {SHORT}
  run dx0.2 -mcsph_dx 0.2e-3
  run dx0.1 -mcsph_dx 0.1e-3
group scheme
  kind knob
  reference plate_exact
  base {SHORT} -mcsph_dx 0.1e-3
  run mcsph
  run conventional -mcsph_scheme conventional
"""
REF = {"elastic_speed_m_s": 6490.0, "plastic_speed_m_s": 5644.0, "plastic_sigma_xx_GPa": 3.224}


def main():
    if len(sys.argv) != 2:
        print("usage: check_study.py MCSPH_EXE", file=sys.stderr)
        return 2
    exe = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="mcsph_study_") as tmp:
        study = os.path.join(tmp, "tiny.study")
        with open(study, "w") as f:
            f.write(TINY)
        out = os.path.join(tmp, "out")
        p = subprocess.run([sys.executable, STUDY, study, "--out", out, "--mcsph", exe], capture_output=True, text=True)
        print(p.stdout[-2000:], p.stderr[-2000:])
        check("driver exits 0", p.returncode == 0)
        for name in ("results.csv", "table.md", "error_vs_wall.png", "error_vs_cpu.png", "convergence.png"):
            check(f"{name} exists", os.path.isfile(os.path.join(out, name)))
        for name in ("error_vs_wall.png", "error_vs_cpu.png", "convergence.png"):
            path = os.path.join(out, name)
            ok = os.path.isfile(path) and os.path.getsize(path) > 10000
            if ok:
                with open(path, "rb") as f:
                    ok = f.read(8) == b"\x89PNG\r\n\x1a\n"
            check(f"{name} is a non-trivial PNG", ok)
        check("no temporary file left", not any(fn.endswith(".tmp") for _, _, fns in os.walk(out) for fn in fns))
        rows = []
        if os.path.isfile(os.path.join(out, "results.csv")):
            with open(os.path.join(out, "results.csv")) as f:
                rows = list(csv.DictReader(f))
        check("CSV holds the four runs in order", [(r["group"], r["label"]) for r in rows] == [("plate_resolution", "dx0.2"), ("plate_resolution", "dx0.1"), ("scheme", "mcsph"), ("scheme", "conventional")])
        for r in rows:
            tag = f"{r['group']}/{r['label']}"
            num = lambda k: float(r.get(k) or "nan")  # noqa: E731
            check(f"{tag} done", r["status"] == "done")
            check(f"{tag} wall, CPU and set-up times finite and positive", num("wall_s") > 0 and num("cpu_s") > 0 and num("setup_s") > 0 and math.isfinite(num("wall_s")))
            check(f"{tag} dL from its options", abs(num("dL_mm") - (0.2 if r["label"] == "dx0.2" else 0.1)) < 1e-9)
            errs = [abs(num(q) - v) / abs(v) for q, v in REF.items()]
            check(f"{tag} errors recomputed from metrics and references", all(abs(num("err_" + q) - e) < 1e-9 for q, e in zip(REF, errs)) and abs(num("mean_error") - sum(errs) / 3) < 1e-9)
            stage = "stage_MCSPHConvMomentum_s" if r["label"] == "conventional" else "stage_MCSPHDeviatoric_s"
            check(f"{tag} stage times from -log_view", num(stage) > 0 and num("stage_TSStep_s") >= num(stage))
        if len(rows) == 4:
            check("shared run has the same numbers in both groups", rows[1]["wall_s"] == rows[2]["wall_s"] and rows[1]["steps"] == rows[2]["steps"])
            check("conventional run differs from mcsph", rows[3]["steps"] != rows[2]["steps"])
        metrics = sorted(fn for fn in os.listdir(os.path.join(out, "runs")) if fn.endswith(".metrics.txt")) if os.path.isdir(os.path.join(out, "runs")) else []
        check("shared run ran once (three metrics files)", len(metrics) == 3)
        table = open(os.path.join(out, "table.md")).read() if os.path.isfile(os.path.join(out, "table.md")) else ""
        sections = table.split("\n## ")
        for group, labels in (("plate_resolution", ("dx0.2", "dx0.1")), ("scheme", ("mcsph", "conventional"))):
            sec = next((s for s in sections if s.startswith(group)), "")
            check(f"table section {group} has its runs", all(f"| {lab} |" in sec for lab in labels))
        check("table reports the observed order", "Observed order" in table)

        bad = os.path.join(tmp, "bad.study")
        with open(bad, "w") as f:
            f.write(TINY.replace("reference plate_exact\n  base", "reference nowhere\n  base", 1))
        p = subprocess.run([sys.executable, STUDY, bad, "--out", os.path.join(tmp, "bad"), "--mcsph", exe], capture_output=True, text=True)
        check("undefined reference: exit 2 with a message", p.returncode == 2 and "refers to reference 'nowhere'" in p.stderr and "Traceback" not in p.stderr)
    print("all checks passed" if not failures else f"{failures} check(s) failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
