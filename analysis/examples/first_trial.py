#!/usr/bin/python3
"""The first trial of a results.csv whose cells match every COLUMN=VALUE.

  first_trial.py RESULTS.csv COLUMN=VALUE...   (prints the trial, or nothing)
"""
import csv
import sys

want = dict(a.split("=", 1) for a in sys.argv[2:])
for row in csv.DictReader(open(sys.argv[1], newline="")):
    if all(row.get(k) == v for k, v in want.items()):
        print(row["trial"])
        break
