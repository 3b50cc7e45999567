#!/usr/bin/env python3
"""The tables and the plot of scripts/experiment-comm.sh, from its run folder.

    python3 scripts/comm_table.py RUN_DIR [--team Unison]

Reads RUN_DIR/<condition>/passstats.json (unison-passstats --json) for the conditions full, bd120,
bd60, bd30, none (those present), prints the paper-style table (pass-match %, goals per game, with
95% intervals, beside the paper's figures) and the go2ball table, and writes comm-table.md,
comm-table.csv and comm-plot.svg (plain SVG, standard library only) into RUN_DIR; comm-plot.png as
well when rsvg-convert (Debian librsvg2-bin) is installed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

CONDITIONS = [  # folder, label, breakdowns per minute (for the plot's x axis), paper %, paper goals
    ("full", "full", 0.0, 82.1, 8.1),
    ("bd120", "breakdown each 120 s", 0.5, 76.2, 7.4),
    ("bd60", "breakdown each 60 s", 1.0, 70.1, 6.5),
    ("bd30", "breakdown each 30 s", 2.0, 66.1, 6.1),
    ("none", "no communication", None, 63.9, 5.7),
]
PAPER_GO2BALL = (0.34, 98.64, 1.02, 3.35, 0.25)  # real robots, section 4.2


def load(run, team):
    rows = []
    for key, label, freq, paper_q, paper_g in CONDITIONS:
        path = os.path.join(run, key, "passstats.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            data = json.load(f)
        t = next((x for x in data.get("teams", []) if x["name"] == team), None)
        row = {"key": key, "label": label, "freq": freq, "paper_q": paper_q, "paper_g": paper_g,
               "games": 0, "failed": len(data.get("failed", []))}
        if t is not None:
            row["games"] = t["games"]
            g = t["goals_per_game"]
            row["goals"] = g["mean"]
            if g["n"] >= 2:  # one game has no interval
                row["goals_lo"], row["goals_hi"] = g["ci95"][0], g["ci95"][1]
            c = t["conceded_per_game"]
            row["conceded"] = c["mean"]
            p = t.get("pass")
            if p:
                row["passes"], row["planned"], row["matched"] = p["passes"], p["planned"], p["matched"]
                q = p["quotient_pooled"]
                if p["planned"] > 0:  # no planned pass: no quotient
                    row["q"], row["q_lo"], row["q_hi"] = 100 * q["p"], 100 * q["ci95"][0], 100 * q["ci95"][1]
                pg = p["quotient_per_game"]
                row["q_game_n"] = pg["n"]
                if pg["n"] > 0:
                    row["q_game"], row["q_game_half"] = 100 * pg["mean"], 100 * (pg["ci95"][1] - pg["mean"])
                row["planned_bd"], row["matched_bd"] = p["planned_in_breakdown"], p["matched_in_breakdown"]
            gb = t.get("go2ball")
            if gb:
                row["h0"], row["h1"], row["h2"] = (100 * x for x in gb["handling_share"])
                row["g0"], row["g1"], row["g2"] = (100 * x for x in gb["go2ball_share"])
                row["run_s"], row["go_run_s"] = gb["mean_run_s"], gb["mean_go2ball_run_s"]
                row["stuck"] = 100 * gb["stuck_chosen_share"]
                row["stuck_self"] = 100 * gb["stuck_self_share"]
                row["cycles"] = gb["cycles"]
        rows.append(row)
    return rows


def fmt(v, d=1):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}f}"


def pct(v, d=1):
    return "-" if v is None else f"{v:.{d}f}%"


def interval(lo, hi, d=1, unit=""):
    return "-" if lo is None or hi is None else f"{lo:.{d}f}-{hi:.{d}f}{unit}"


def tables(rows, wall):
    md = ["## Pass matches and goals (paper, section 4.1)", "",
          "| Communication | pass matches | 95% CI | per game | paper | goals per game | 95% CI | paper | games | passes (planned / played) |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append("| {} | {} | {} | {} | {}% | {} | {} | {} | {} | {} / {} |".format(
            r["label"], pct(r.get("q")), interval(r.get("q_lo"), r.get("q_hi"), 1, "%"),
            (fmt(r.get("q_game")) + " +- " + fmt(r.get("q_game_half"))) if r.get("q_game_n", 0) > 1 else fmt(r.get("q_game")),
            r["paper_q"], fmt(r.get("goals"), 2), interval(r.get("goals_lo"), r.get("goals_hi"), 2), r["paper_g"],
            r["games"], r.get("planned", "-"), r.get("passes", "-")))
    md += ["", "## go2ball (paper, section 4.2: real robots)", "",
           "| Communication | ball handlers 0 | 1 | >1 | go2ball 0 | 1 | >1 | mean handling run s | mean go2ball run s | stuck player chosen |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            r["label"], pct(r.get("h0"), 2), pct(r.get("h1"), 2), pct(r.get("h2"), 2), pct(r.get("g0"), 2),
            pct(r.get("g1"), 2), pct(r.get("g2"), 2), fmt(r.get("run_s"), 2), fmt(r.get("go_run_s"), 2),
            pct(r.get("stuck"), 2)))
    p = PAPER_GO2BALL
    md.append(f"| paper (real robots) | - | - | - | {p[0]}% | {p[1]}% | {p[2]}% | {p[3]} | - | {p[4]}% |")
    if wall:
        md += ["", f"Wall time of the experiment: {wall} s."]
    return "\n".join(md) + "\n"


def write_csv(rows, path):
    keys = ["key", "label", "games", "failed", "passes", "planned", "matched", "q", "q_lo", "q_hi", "q_game",
            "q_game_half", "planned_bd", "matched_bd", "paper_q", "goals", "goals_lo", "goals_hi", "conceded",
            "paper_g", "cycles", "h0", "h1", "h2", "g0", "g1", "g2", "run_s", "go_run_s", "stuck", "stuck_self"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([r.get(k, "") for k in keys])


def svg_plot(rows, path):
    """Two panels: pass-match % and goals per game per condition (ours with 95% bars, the paper's)."""
    W, H, pad = 900, 380, 60
    pw = (W - 3 * pad) / 2
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    labels = [r["key"] for r in rows]
    panels = [("pass matches [%]", "q", "q_lo", "q_hi", "paper_q", 0, 100),
              ("goals per game", "goals", "goals_lo", "goals_hi", "paper_g", 0,
               max([10] + [r.get("goals_hi", 0) or 0 for r in rows] + [r["paper_g"] for r in rows]))]
    for i, (title, k, lo, hi, pk, ymin, ymax) in enumerate(panels):
        x0, y0, ph = pad + i * (pw + pad), 40, H - 110
        out.append(f'<text x="{x0 + pw / 2}" y="24" text-anchor="middle" font-size="14">{title}</text>')
        out.append(f'<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>')
        def ys(v):
            return y0 + ph - (v - ymin) / (ymax - ymin) * ph
        for tick in range(6):
            v = ymin + tick * (ymax - ymin) / 5
            out.append(f'<line x1="{x0 - 4}" x2="{x0 + pw}" y1="{ys(v):.1f}" y2="{ys(v):.1f}" stroke="#ddd"/>')
            out.append(f'<text x="{x0 - 8}" y="{ys(v) + 4:.1f}" text-anchor="end">{v:.0f}</text>')
        n = max(1, len(rows))
        xs = [x0 + (j + 0.5) * pw / n for j in range(len(rows))]
        for j, r in enumerate(rows):
            out.append(f'<text x="{xs[j]:.1f}" y="{y0 + ph + 18}" text-anchor="middle">{labels[j]}</text>')
        paper = [(xs[j], ys(r[pk])) for j, r in enumerate(rows)]
        if paper:
            out.append('<polyline fill="none" stroke="#999" stroke-dasharray="5,4" points="' +
                       " ".join(f"{x:.1f},{y:.1f}" for x, y in paper) + '"/>')
            for x, y in paper:
                out.append(f'<rect x="{x - 4:.1f}" y="{y - 4:.1f}" width="8" height="8" fill="#999"/>')
        ours = [(xs[j], ys(r[k])) for j, r in enumerate(rows) if r.get(k) is not None]
        if ours:
            out.append('<polyline fill="none" stroke="#1f5fbf" stroke-width="2" points="' +
                       " ".join(f"{x:.1f},{y:.1f}" for x, y in ours) + '"/>')
        for j, r in enumerate(rows):
            if r.get(k) is None:
                continue
            if r.get(lo) is not None and r.get(hi) is not None:
                out.append(f'<line x1="{xs[j]:.1f}" x2="{xs[j]:.1f}" y1="{ys(r[lo]):.1f}" y2="{ys(r[hi]):.1f}" '
                           'stroke="#1f5fbf"/>')
            out.append(f'<circle cx="{xs[j]:.1f}" cy="{ys(r[k]):.1f}" r="4.5" fill="#1f5fbf"/>')
    ly = H - 30
    out.append(f'<circle cx="{pad}" cy="{ly}" r="4.5" fill="#1f5fbf"/><text x="{pad + 10}" y="{ly + 4}">Unison '
               '(95% interval)</text>')
    out.append(f'<rect x="{pad + 180}" y="{ly - 4}" width="8" height="8" fill="#999"/><text x="{pad + 194}" '
               f'y="{ly + 4}">paper (Buck et al.)</text>')
    out.append(f'<text x="{pad + 340}" y="{ly + 4}">full, breakdown every 120/60/30 s (U[0,30] s), no communication</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    args = sys.argv[1:]
    team = "Unison"
    if "--team" in args:
        i = args.index("--team")
        team = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    run = args[0]
    rows = load(run, team)
    if not rows:
        print(f"comm_table.py: no <condition>/passstats.json in {run}", file=sys.stderr)
        return 1
    wall = None
    if os.path.exists(os.path.join(run, "wall_seconds")):
        wall = open(os.path.join(run, "wall_seconds")).read().strip()
    md = tables(rows, wall)
    print(md)
    with open(os.path.join(run, "comm-table.md"), "w") as f:
        f.write(f"# Communication experiment: {team}\n\n" + md)
    write_csv(rows, os.path.join(run, "comm-table.csv"))
    svg = os.path.join(run, "comm-plot.svg")
    svg_plot(rows, svg)
    written = ["comm-table.md", "comm-table.csv", "comm-plot.svg"]
    png = os.path.join(run, "comm-plot.png")
    for tool in (["rsvg-convert", "-o", png, svg], ["convert", svg, png]):  # librsvg2-bin, imagemagick
        if shutil.which(tool[0]):
            if subprocess.call(tool, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) == 0:
                written.append("comm-plot.png")
            break
    print("comm_table.py: wrote " + ", ".join(os.path.join(run, w) for w in written), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
