#!/usr/bin/env python3
"""How many decisions two world traces of the same recording disagree on.

    scripts/decision_agreement.py TRACE_A TRACE_B [--turn_tol 10] [--tol 15]

TRACE_A and TRACE_B are world-trace directories (one <team>_<unum>.jsonl
per player) written by two replays of the same recording, e.g.

    ss2d-replay ... --world_trace A REC                     # perceived
    ss2d-replay ... --truth_rcg M.rcg --decide_on_truth=PARTS --world_trace B REC

Line i of a player's file in A and in B is the same decision point, so the
decisions can be compared one by one. A decision differs when the intent
differs, the body command kind differs (dash, turn, kick, ...), or a
parameter differs by more than --turn_tol (turn moments, degrees) or --tol
(dash and kick power and direction). Printed per intent of A: decisions,
differing ones and their share.

One use: score a change offline by how much closer it brings the decisions
on the perceived picture to the decisions on the truth (B fixed, A with and
without the change; docs/TEAM.md "Session 30").
"""

import argparse
import collections
import json
import os
import signal
import sys


def differs(a, b, turn_tol, tol):
    if a["intent"] != b["intent"]:
        return True
    x, y = a["body"].split(), b["body"].split()
    if not x or not y or x[0] != y[0] or len(x) != len(y):
        return x != y
    limit = turn_tol if x[0] == "turn" else tol
    try:
        return any(abs(float(p) - float(q)) > limit for p, q in zip(x[1:], y[1:]))
    except ValueError:
        return x != y


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--turn_tol", type=float, default=10.0)
    ap.add_argument("--tol", type=float, default=15.0)
    args = ap.parse_args()
    total, changed = collections.Counter(), collections.Counter()
    files = sorted(f for f in os.listdir(args.a) if f.endswith(".jsonl"))
    if not files:
        sys.exit(f"decision_agreement.py: no .jsonl files in {args.a}")
    for name in files:
        other = os.path.join(args.b, name)
        if not os.path.exists(other):
            sys.exit(f"decision_agreement.py: {other} is missing")
        with open(os.path.join(args.a, name)) as fa, open(other) as fb:
            for la, lb in zip(fa, fb):
                a = json.loads(la)["decision"]
                b = json.loads(lb)["decision"]
                total[a["intent"]] += 1
                if differs(a, b, args.turn_tol, args.tol):
                    changed[a["intent"]] += 1
    n, c = sum(total.values()), sum(changed.values())
    print(f"decisions {n}, differing {c} ({100.0 * c / max(n, 1):.2f} %)")
    for intent in sorted(total, key=lambda k: -total[k]):
        print(f"  {intent:18s} {total[intent]:7d}  differing {changed[intent]:6d} "
              f"({100.0 * changed[intent] / total[intent]:5.1f} %)")


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet under | head
    main()
