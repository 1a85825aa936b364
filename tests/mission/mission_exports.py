"""Shared by the mission-file checks: run a scenario with saved paths and
export every trial in the given formats, as a user would from the CLI."""
import pathlib
import subprocess


def run_and_export(sarbench, scenario, tmp, formats):
    """Results in <tmp>/<stem>/r, each format's files in <tmp>/<stem>/<format>;
    returns <tmp>/<stem>."""
    out = pathlib.Path(tmp) / pathlib.Path(scenario).stem
    subprocess.run([sarbench, "run", scenario, "--save-paths", "-q", "-j2", "--force", "--out", str(out / "r")],
                   check=True, stdout=subprocess.DEVNULL)
    for fmt in formats:
        subprocess.run([sarbench, "export", "mission", str(out / "r"), "--all", "--format", fmt,
                        "--out-dir", str(out / fmt)], check=True, stderr=subprocess.DEVNULL)
    return out
