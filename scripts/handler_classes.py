#!/usr/bin/env python3
"""Classify the play_on cycles in which not exactly one Unison player executes a ball-handling task.

  scripts/handler_classes.py GAME_DIR... [--team Unison] [--show CLASS] [--max N] [--rules]

GAME_DIR: a game folder of scripts/match.sh (rcg, rcl and the team's decision logs) or a run
folder holding 001/, 002/, ... The play_on cycles are counted as unison-passstats counts them
(times whose last show in the rcg is play_on; a cycle counts when the team logged at it).

Every 0-handler and >1-handler cycle gets one class (the first rule that applies, in the order
below) so that the causes can be counted and the biggest fixed first:
  0 handlers: mode_lag (a record still believes another play mode), restart (the first 3 play_on
    cycles), frozen (a player frozen after a tackle / no_operation), after_kick:<action> (a Unison
    player kicked in the last 3 cycles: its action then), goalie (the true nearest teammate to the
    ball is the goalie), declined:<why> (some agent's own assignment names a handler j that does not
    handle: j's view differs (j_view_other: j's view names another, j_view_none: nobody),
    ball_unseen when j's ball age >= 3), no_view (no agent's assignment names a handler), other.
  >1 handlers: after_kick:<action>, both_continue (both handled at t-1), handover (one handled at
    t-1, the newcomer came: incumbent_sees_newcomer / incumbent_blind by the incumbent's own
    assignment), both_new, other.
"""
import argparse
import collections
import glob
import gzip
import json
import os
import re
import sys

HANDLING = {"go2ball", "pass2player", "shoot2goal", "dribble", "clear_ball"}


def open_any(path):
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)


def load_rcg(path, team):
    """-> (play_on times, true ball pos per time, our side char, our players' pos per time)."""
    mode = None
    last = {}  # time -> (mode, ball, players)
    side = "l"
    show_re = re.compile(r"^\(show (\d+) \(\(b\) ([-\d.e]+) ([-\d.e]+)")
    pl_re = re.compile(r"\(\(([lr]) (\d+)\) \d+ (0x[0-9a-f]+) ([-\d.e]+) ([-\d.e]+)")
    with open_any(path) as f:
        for line in f:
            if line.startswith("(playmode"):
                mode = line.split()[2].rstrip(")")
            elif line.startswith("(team"):
                parts = line.split()
                if len(parts) >= 4:
                    side = "l" if parts[2] == team else "r"
            elif line.startswith("(show"):
                m = show_re.match(line)
                if not m:
                    continue
                t = int(m.group(1))
                players = {}
                for pm in pl_re.finditer(line):
                    if pm.group(1) == side:
                        players[int(pm.group(2))] = (float(pm.group(4)), float(pm.group(5)))
                last[t] = (mode, (float(m.group(2)), float(m.group(3))), players)
    play_on = sorted(t for t, v in last.items() if v[0] == "play_on")
    return play_on, last, side


def load_kicks(path, team):
    """-> {time: [(unum, command)]} of the team's kick / tackle / catch commands (rcl)."""
    kicks = collections.defaultdict(list)
    r = re.compile(r"^(\d+),\d+\tRecv " + re.escape(team) + r"_(\d+): (.*)$")
    with open_any(path) as f:
        for line in f:
            m = r.match(line)
            if not m:
                continue
            for cmd in ("kick", "tackle", "catch"):
                if "(" + cmd + " " in m.group(3):
                    kicks[int(m.group(1))].append((int(m.group(2)), cmd))
    return kicks


def load_logs(folder, team):
    logs = {}
    for p in glob.glob(os.path.join(folder, team + "-*.jsonl*")):
        m = re.search(r"-(\d+)\.jsonl", p)
        if not m:
            continue
        recs = {}
        with open_any(p) as f:
            for line in f:
                try:
                    r = json.loads(line)
                except ValueError:
                    continue
                recs[r["t"]] = r  # the last decision of a time (synch: one)
        logs[int(m.group(1))] = recs
    return logs


def view_handlers(r):
    return [a["unum"] for a in (r.get("assignment") or []) if a["task"] in HANDLING]


def classify_game(folder, team):
    rcgs = [p for p in glob.glob(os.path.join(folder, "*.rcg*")) if "incomplete" not in p]
    rcls = [p for p in glob.glob(os.path.join(folder, "*.rcl*")) if "incomplete" not in p]
    if not rcgs:
        return None
    play_on, shows, _ = load_rcg(rcgs[0], team)
    kicks = load_kicks(rcls[0], team) if rcls else {}
    logs = load_logs(folder, team)
    counts = collections.Counter()
    classes = collections.Counter()
    details = collections.defaultdict(list)
    rules = collections.Counter()
    po = set(play_on)
    for t in play_on:
        recs = {u: l.get(t) for u, l in logs.items()}
        if not any(recs.values()):
            continue
        counts["cycles"] += 1
        hs = [u for u, r in recs.items() if r and r["task"] in HANDLING]
        n = min(len(hs), 2)
        counts[n] += 1
        if n == 1:
            continue
        prev = {u: l.get(t - 1) for u, l in logs.items()}
        prev_hs = [u for u, r in prev.items() if r and r["task"] in HANDLING]
        # Our kicks in the last 3 cycles (t-3..t-1) and the kicker's action then.
        recent = []
        for dt in (1, 2, 3):
            for u, cmd in kicks.get(t - dt, []):
                pr = logs.get(u, {}).get(t - dt)
                recent.append((dt, u, cmd, pr["action"] if pr else "?"))
        start = t
        while start - 1 in po:
            start -= 1
        cls = "other"
        info = {"t": t, "hs": hs, "prev_hs": prev_hs, "kicks": recent}
        if n == 0:
            ball, players = shows[t][1], shows[t][2]
            nearest = min(players, key=lambda u: (players[u][0] - ball[0]) ** 2 + (players[u][1] - ball[1]) ** 2,
                          default=None)
            named = collections.Counter()
            for u, r in recs.items():
                if r:
                    for j in view_handlers(r):
                        named[j] += 1
            info.update(nearest=nearest, named=dict(named),
                        prev_now={u: (recs[u]["task"], recs[u]["action"], (recs[u].get("ball") or {}).get("age"),
                                      view_handlers(recs[u])) for u in prev_hs if recs.get(u)})
            if any(r and r["mode"] != "play_on" for r in recs.values()):
                cls = "mode_lag"
            elif t - start < 3:
                cls = "restart"
            elif any(r and (r["task"] == "no_operation" or r["action"] == "frozen") for r in recs.values()):
                cls = "frozen"
            elif recent:
                cls = "after_kick:" + recent[0][3]
            elif nearest and recs.get(nearest) and recs[nearest]["task"] == "goalie":
                cls = "goalie"
            elif named:
                j = named.most_common(1)[0][0]
                rj = recs.get(j)
                if not rj:
                    cls = "declined:no_record"
                else:
                    age = (rj.get("ball") or {}).get("age")
                    vh = view_handlers(rj)
                    if age is not None and age >= 3:
                        cls = "declined:ball_unseen"
                    elif vh and j not in vh:
                        cls = "declined:j_view_other"
                    elif not vh:
                        cls = "declined:j_view_none"
                    else:
                        cls = "declined:j_view_self"
                info["j"] = j
            else:
                cls = "no_view"
        else:
            info.update(now={u: (recs[u]["task"], recs[u]["action"], (recs[u].get("ball") or {}).get("age"),
                                 view_handlers(recs[u])) for u in hs})
            # Which claim rule put each handler on the ball (the decision log's `rule` without the claimants).
            rules[" | ".join(sorted(f"{recs[u]['task']}:{(recs[u].get('rule') or '').split(' c:')[0] or '-'}"
                                    for u in hs))] += 1
            mine = [k for k in recent if k[1] in hs]
            if mine:
                cls = "after_kick:" + mine[0][3]
            else:
                cont = [u for u in hs if u in prev_hs]
                if len(cont) >= 2:
                    cls = "both_continue"
                elif len(cont) == 1:
                    inc = cont[0]
                    new = [u for u in hs if u != inc]
                    cls = "handover:" + ("incumbent_sees_newcomer" if any(x in view_handlers(recs[inc])
                                                                        for x in new) else "incumbent_blind")
                else:
                    cls = "both_new"
        classes[(n, cls)] += 1
        details[(n, cls)].append(info)
    return counts, classes, details, rules


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--team", default="Unison")
    ap.add_argument("--show", default=None, help="print the cycles of classes containing this text")
    ap.add_argument("--max", type=int, default=15)
    ap.add_argument("--rules", action="store_true",
                    help="also count, for the >1 cycles, the claim rules (decision log `rule`) of the handlers")
    a = ap.parse_args()
    folders = []
    for d in a.dirs:
        subs = sorted(glob.glob(os.path.join(d, "[0-9][0-9][0-9]")))
        folders += subs if subs else [d]
    tc, tcl = collections.Counter(), collections.Counter()
    tdet = collections.defaultdict(list)
    trules = collections.Counter()
    for f in folders:
        r = classify_game(f, a.team)
        if not r:
            print(f"{f}: no rcg", file=sys.stderr)
            continue
        c, cl, det, rl = r
        tc.update(c)
        trules.update(rl)
        tcl.update(cl)
        for k, v in det.items():
            tdet[k] += [dict(x, game=os.path.basename(f)) for x in v]
        print(f"{f}: cycles {c['cycles']}  0/1/>1 = {100 * c[0] / max(1, c['cycles']):.2f} / "
              f"{100 * c[1] / max(1, c['cycles']):.2f} / {100 * c[2] / max(1, c['cycles']):.2f} %")
    n = max(1, tc["cycles"])
    print(f"total: cycles {tc['cycles']}  0/1/>1 = {100 * tc[0] / n:.2f} / {100 * tc[1] / n:.2f} / "
          f"{100 * tc[2] / n:.2f} %")
    for k in (0, 2):
        print(f"  {'0' if k == 0 else '>1'} handlers:")
        for (kk, cls), v in sorted(tcl.items(), key=lambda x: -x[1]):
            if kk == k:
                print(f"    {cls:<40} {v:>5}  ({100 * v / n:.2f}% of play_on)")
    if a.rules:
        print("  >1 handlers by the handlers' claim rules (task:rule, - = the own view's part):")
        for combo, v in trules.most_common():
            print(f"    {v:>5}  ({100 * v / n:.2f}%)  {combo}")
    if a.show:
        for (kk, cls), v in tdet.items():
            if a.show in cls:
                print(f"--- {kk} {cls}")
                for x in v[: a.max]:
                    print("   ", x)


if __name__ == "__main__":
    main()
