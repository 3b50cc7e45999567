#!/usr/bin/env python3
"""scripts/comm_table.py on a run folder made here: two conditions with known figures (the JSON
form unison-passstats --json writes), one without planned passes; checks the Markdown rows, the
CSV values and that the SVG is well-formed XML with one marker per condition and value."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import xml.dom.minidom

root = sys.argv[1]


def team(goals, n, planned, matched, shares):
    return {"name": "Unison", "games": n, "goals_per_game": {"n": n, "mean": goals, "sd": 1.0, "ci95": [goals - 1, goals + 1]},
            "conceded_per_game": {"n": n, "mean": 0.5, "sd": 0.5, "ci95": [0, 1]},
            "pass": {"passes": planned + 3, "planned": planned, "matched": matched, "planned_in_breakdown": 0,
                     "matched_in_breakdown": 0,
                     "quotient_pooled": {"p": matched / planned if planned else 0, "ci95": [0.5, 0.9] if planned else [0, 0]},
                     "quotient_per_game": {"n": n if planned else 0, "mean": matched / planned if planned else 0, "sd": 0,
                                           "ci95": [0.6, 0.8] if planned else [0, 0]}},
            "go2ball": {"cycles": 1000, "handling_share": shares, "go2ball_share": shares, "mean_run_s": 2.5,
                        "mean_go2ball_run_s": 2.0, "stuck_chosen_share": 0.001, "stuck_self_share": 0.0}}


with tempfile.TemporaryDirectory() as run:
    for key, t in (("full", team(6.0, 10, 100, 70, [0.01, 0.98, 0.01])), ("none", team(4.0, 10, 0, 0, [0.2, 0.7, 0.1]))):
        os.makedirs(os.path.join(run, key))
        with open(os.path.join(run, key, "passstats.json"), "w") as f:
            json.dump({"teams": [t], "games": [], "failed": []}, f)
    out = subprocess.run([sys.executable, os.path.join(root, "scripts", "comm_table.py"), run], capture_output=True,
                         text=True, check=True).stdout
    print(out)
    assert "| full | 70.0% | 50.0-90.0% | 70.0 +- 10.0 | 82.1% | 6.00 | 5.00-7.00 | 8.1 | 10 | 100 / 103 |" in out, out
    assert "| no communication | - | - | - | 63.9% | 4.00 | 3.00-5.00 | 5.7 | 10 | 0 / 3 |" in out, out
    assert "| full | 1.00% | 98.00% | 1.00% | 1.00% | 98.00% | 1.00% | 2.50 | 2.00 | 0.10% |" in out, out
    rows = list(csv.DictReader(open(os.path.join(run, "comm-table.csv"))))
    assert [r["key"] for r in rows] == ["full", "none"], rows
    assert float(rows[0]["q"]) == 70.0 and rows[1]["q"] == "", rows
    svg = xml.dom.minidom.parse(os.path.join(run, "comm-plot.svg"))
    circles = svg.getElementsByTagName("circle")
    # pass-match panel: 1 (none has no quotient), goals panel: 2, legend: 1
    assert len(circles) == 4, len(circles)
    print("comm_table_test: 2 conditions, markdown/csv/svg checked")
