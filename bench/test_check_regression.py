#!/usr/bin/python3
"""Tests of check_regression.py on synthetic google-benchmark JSON (no
benchmark is run, no wall-clock time is asserted)."""

import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_regression as cr  # noqa: E402


def gbench(times_us, calibration_us=50.0, repetitions=3, jitter=0.0):
    """A google-benchmark JSON document with median aggregates (and the
    repetitions around them) for the given cpu times in microseconds."""
    benchmarks = []
    for name, t in dict(times_us, BM_Calibration=calibration_us).items():
        for r in range(repetitions):
            rt = t * (1 + jitter * (r - 1))
            benchmarks.append({"name": name, "run_name": name, "run_type": "iteration", "iterations": 100,
                               "real_time": rt, "cpu_time": rt, "time_unit": "us"})
        benchmarks.append({"name": name + "_median", "run_name": name, "run_type": "aggregate",
                           "aggregate_name": "median", "iterations": repetitions,
                           "real_time": t, "cpu_time": t, "time_unit": "us"})
    return {"context": {"host_name": "test", "num_cpus": 2}, "benchmarks": benchmarks}


BASE = {"BM_A": 10.0, "BM_B": 200.0, "BM_C": 3.0}


class CompareTest(unittest.TestCase):
    def run_compare(self, base_doc, new_doc):
        with tempfile.TemporaryDirectory() as tmp:
            paths = []
            for i, doc in enumerate((base_doc, new_doc)):
                paths.append(os.path.join(tmp, f"{i}.json"))
                with open(paths[-1], "w") as f:
                    json.dump(doc, f)
            proc = subprocess.run([sys.executable, os.path.join(HERE, "check_regression.py"), "compare", *paths],
                                  capture_output=True, text=True)
        return proc.returncode, proc.stdout + proc.stderr

    def test_twofold_slowdown_fails(self):
        code, out = self.run_compare(gbench(BASE), gbench(dict(BASE, BM_B=400.0)))
        self.assertEqual(code, 1, out)
        self.assertIn("REGRESSION  BM_B", out)
        self.assertNotIn("REGRESSION  BM_A", out)

    def test_ten_percent_noise_passes(self):
        for factor in (0.9, 1.1):
            noisy = {k: v * (factor if i % 2 else 2 - factor) for i, (k, v) in enumerate(BASE.items())}
            code, out = self.run_compare(gbench(BASE), gbench(noisy, calibration_us=50.0 * factor, jitter=0.1))
            self.assertEqual(code, 0, out)
            self.assertIn("PASS", out)

    def test_uniformly_slower_machine_passes(self):
        # Everything, calibration included, twice as slow: normalised figures unchanged.
        slow = {k: 2 * v for k, v in BASE.items()}
        code, out = self.run_compare(gbench(BASE), gbench(slow, calibration_us=100.0))
        self.assertEqual(code, 0, out)

    def test_missing_benchmark_is_reported_and_fails(self):
        new = dict(BASE)
        del new["BM_C"]
        code, out = self.run_compare(gbench(BASE), gbench(new))
        self.assertEqual(code, 1, out)
        self.assertIn("MISSING     BM_C", out)

    def test_new_benchmark_is_information_only(self):
        code, out = self.run_compare(gbench(BASE), gbench(dict(BASE, BM_D=1.0)))
        self.assertEqual(code, 0, out)
        self.assertIn("new         BM_D", out)

    def test_no_calibration_is_bad_input(self):
        doc = gbench(BASE)
        doc["benchmarks"] = [b for b in doc["benchmarks"] if b["run_name"] != "BM_Calibration"]
        code, out = self.run_compare(gbench(BASE), doc)
        self.assertEqual(code, 2, out)

    def test_baseline_file_against_run_output(self):
        with tempfile.TemporaryDirectory() as tmp:
            baseline = os.path.join(tmp, "baseline.json")
            cr.write_baseline(baseline, cr.normalise(gbench(BASE), "synthetic"), {"p": {"host_name": "t"}})
            code = cr.compare(cr.load_figures(baseline), cr.normalise(gbench(BASE), "synthetic"), 0.3,
                              out=io.StringIO())
            self.assertEqual(code, 0)
            figures = cr.load_figures(baseline)
            self.assertAlmostEqual(figures["BM_B"], 200.0 / 50.0)

    def test_units_and_iteration_fallback(self):
        # Without aggregates the median of the repetitions is used; units convert.
        doc = {"benchmarks": [
            {"name": "BM_Calibration", "run_type": "iteration", "cpu_time": 1.0, "time_unit": "ms"},
            {"name": "BM_X", "run_type": "iteration", "cpu_time": 400.0, "time_unit": "us"},
            {"name": "BM_X", "run_type": "iteration", "cpu_time": 500.0, "time_unit": "us"},
            {"name": "BM_X", "run_type": "iteration", "cpu_time": 9000.0, "time_unit": "us"},
        ]}
        self.assertAlmostEqual(cr.normalise(doc, "x")["BM_X"], 0.5)


class LoopCountsTest(unittest.TestCase):
    """The instruction metric reads callgrind's profile parts: only a part
    that ended where a benchmark loop ended is a loop's count."""

    def test_loop_parts_only(self):
        parts = [("Trigger: --dump-after=" + cr.LOOP_START, 4000000),
                 ("Trigger: --dump-before=" + cr.LOOP_END, 56000),
                 ("Trigger: --dump-after=" + cr.LOOP_START, 9000),
                 ("Trigger: --dump-before=" + cr.LOOP_END, 32400),
                 ("Trigger: Program termination", 200000)]
        with tempfile.TemporaryDirectory() as tmp:
            paths = []
            for i, (trigger, total) in enumerate(parts):
                paths.append(os.path.join(tmp, f"callgrind.out.{i + 1}"))
                with open(paths[-1], "w") as f:
                    f.write(f"# callgrind format\nversion: 1\ndesc: {trigger}\nevents: Ir\nfn=main\n0 {total}\n"
                            f"summary: {total}\ntotals: {total}\n")
            self.assertEqual(cr.loop_counts(paths), [56000, 32400])


class CommittedBaselineTest(unittest.TestCase):
    """The committed baseline and the selection `run` measures agree, so that
    a benchmark swapped in the selection cannot fail CI as MISSING or go
    unchecked."""

    def test_baseline_covers_exactly_the_selection(self):
        for name in cr.BASELINE_FILES.values():
            with self.subTest(baseline=name):
                self.check_baseline(name)

    def check_baseline(self, file_name):
        import re
        with open(os.path.join(HERE, file_name), encoding="utf-8") as f:
            doc = json.load(f)
        self.assertEqual(doc["selection"], cr.SELECTION)
        patterns = [re.compile(r) for r in cr.SELECTION.values()]
        for name in doc["benchmarks"]:
            self.assertTrue(any(p.match(name) for p in patterns), f"{name} is in no selection filter")
        # Every alternative of every filter (but the calibration) has a figure.
        for regex in cr.SELECTION.values():
            for alternative in regex[2:-2].split("|"):
                if alternative == cr.CALIBRATION:
                    continue
                alt = re.compile(alternative + "$")
                self.assertTrue(any(alt.match(n) for n in doc["benchmarks"]),
                                f"selection entry {alternative} has no baseline figure")


if __name__ == "__main__":
    unittest.main(verbosity=2)
