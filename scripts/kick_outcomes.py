#!/usr/bin/env python3
"""What came of our kicks: who touched the ball next, by the kicker's intent.

    scripts/kick_outcomes.py [--side l] MATCH_DIR...

MATCH_DIR is one match of scripts/run_match.sh / run_eval.sh (its .rcg, and its
world trace in MATCH_DIR/trace when the run had WORLD_TRACE=1), or a run
directory whose m*/ subdirectories are matches. For each touch of the ball
(a kick, tackle or catch counter that went up in the .rcg's show lines) by a
player of --side during play_on, the next touch is the same player's (self:
a dribble, the first kick of a multi-kick plan, a hold), a teammate's
(mate), an opponent's (opp), or play stopped first (stop). With a world
trace the touch is split by the intent of the kicker's decision that cycle
(the trace's decision.intent: on_ball_pass, on_ball_dribble, on_ball_clear,
...); without one, every touch counts as "all". Also by half (the kicker's
x in our frame: their half is x > 0).

For the touches an opponent took next (losses), with a trace: was the
opponent who took the ball in the kicker's picture at the kick (his number,
or an unnumbered track within 3 m of him), at which pos_count, and how far
from where he truly was.

Figures per match. Standard library only.
"""

import argparse
import collections
import glob
import json
import math
import os
import re
import signal
import sys

PLAYER = re.compile(
    r"\(\((l|r) (\d+)\) \d+ \S+ (\S+) (\S+) (?:[^()]|\((?!c )[^()]*\))*"
    r"\(c (\d+) \d+ \d+ (\d+) \d+ \d+ \d+ \d+ (\d+)")
WHO = ("self", "mate", "opp", "stop")


def match_dirs(paths):
    for path in paths:
        if glob.glob(os.path.join(path, "*.rcg")):
            yield path
        else:
            for sub in sorted(glob.glob(os.path.join(path, "m*"))):
                if os.path.isdir(sub) and glob.glob(os.path.join(sub, "*.rcg")):
                    yield sub


def read_rcg(path):
    """Touches in play_on, in order: (cycle, side, unum); None marks a stop;
    and the players' positions per cycle (global frame)."""
    touches, places, prev, mode = [], {}, {}, ""
    with open(path, errors="ignore") as f:
        for line in f:
            if line.startswith("(playmode"):
                mode = line.split()[2].rstrip(")")
                touches.append(None)
                continue
            if not line.startswith("(show "):
                continue
            cycle = int(line[6:line.index(" ", 6)])
            pos = {}
            for m in PLAYER.finditer(line):
                key = (m.group(1), int(m.group(2)))
                counts = (m.group(5), m.group(6), m.group(7))
                pos[key] = (float(m.group(3)), float(m.group(4)))
                if key in prev and counts != prev[key] and mode == "play_on":
                    touches.append((cycle, key[0], key[1]))
                prev[key] = counts
            places[cycle] = pos
    return touches, places


def read_kicks(trace_dir):
    """(cycle, unum) -> trace line of a kick decision."""
    kicks = {}
    for path in glob.glob(os.path.join(trace_dir, "*.jsonl")):
        with open(path) as f:
            for line in f:
                if '"body":"kick' not in line:
                    continue
                t = json.loads(line)
                kicks[(t["cycle"], t["unum"])] = t
    return kicks


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--side", default="l", choices=["l", "r"], help="our side in the .rcg")
    ap.add_argument("dirs", nargs="+")
    args = ap.parse_args()
    ours, theirs = args.side, ("r" if args.side == "l" else "l")
    flip = -1.0 if ours == "r" else 1.0

    outcomes = collections.Counter()  # (half, intent, who)
    takers = collections.Counter()  # (half, bucket)
    errors = collections.defaultdict(list)  # (half, bucket) -> metres
    matches = 0
    for d in match_dirs(args.dirs):
        matches += 1
        touches, places = read_rcg(glob.glob(os.path.join(d, "*.rcg"))[0])
        trace = os.path.join(d, "trace")
        kicks = read_kicks(trace) if os.path.isdir(trace) else None
        for i, touch in enumerate(touches):
            if touch is None or touch[1] != ours:
                continue
            cycle, _, unum = touch
            nxt = touches[i + 1] if i + 1 < len(touches) else None
            if nxt is None:
                who = "stop"
            elif nxt[1:] == (ours, unum):
                who = "self"
            else:
                who = "mate" if nxt[1] == ours else "opp"
            me = places.get(cycle, {}).get((ours, unum))
            if kicks is None:
                if me is None:
                    continue
                intent, t = "all", None
                half = "their" if flip * me[0] > 0 else "our"
            else:
                # The decision that sent the kick: the cycle before the show
                # that counts it (or that cycle, for a kick in the same step).
                t = kicks.get((cycle - 1, unum)) or kicks.get((cycle, unum))
                if t is None:
                    continue
                intent = t["decision"]["intent"]
                half = "their" if flip * t["self"]["x"] > 0 else "our"
            outcomes[(half, intent, who)] += 1
            if who != "opp" or t is None:
                continue
            truth = places.get(t["cycle"], {}).get((theirs, nxt[2]))
            if truth is None:
                continue
            seen = [p for p in t["players"] if p["side"] == theirs and p["unum"] == nxt[2]]
            if not seen:
                seen = [p for p in t["players"] if p["side"] == theirs and p["unum"] == 0 and
                        math.hypot(p["x"] - truth[0], p["y"] - truth[1]) < 3.0]
            if not seen:
                takers[(half, "missing")] += 1
                continue
            pc = seen[0]["pos_count"]
            bucket = "0" if pc == 0 else "1-2" if pc <= 2 else "3-5" if pc <= 5 else "6+"
            takers[(half, "pos_count " + bucket)] += 1
            errors[(half, bucket)].append(
                math.hypot(seen[0]["x"] - truth[0], seen[0]["y"] - truth[1]))
    if matches == 0:
        sys.exit("kick_outcomes.py: no match directory with a .rcg")
    print(f"{matches} matches; touches by side {ours} in play_on, per match")
    for half in ("their", "our"):
        print(f"{half} half:")
        for intent in sorted({k[1] for k in outcomes if k[0] == half}):
            n = sum(outcomes[(half, intent, w)] for w in WHO)
            shares = "  ".join(f"{w} {100.0 * outcomes[(half, intent, w)] / n:5.1f} %" for w in WHO)
            print(f"  {intent:18s} {n / matches:6.1f}  next: {shares}")
        lost = sum(v for k, v in takers.items() if k[0] == half)
        if lost:
            parts = ", ".join(f"{k[1]} {100.0 * v / lost:.0f} %"
                              for k, v in sorted(takers.items()) if k[0] == half)
            print(f"  the opponent who took it, in the kicker's picture: {parts} (n={lost})")
            for bucket in ("0", "1-2", "3-5", "6+"):
                e = sorted(errors[(half, bucket)])
                if e:
                    print(f"    pos_count {bucket:3s}: {e[len(e) // 2]:.2f} m off (p50)")


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet under | head
    main()
