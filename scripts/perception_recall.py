#!/usr/bin/env python3
"""How many true opponents our players' world models miss, from world traces and the .rcg.

Usage: scripts/perception_recall.py [--trace SUBDIR] MATCH_DIR...
       (a scripts/run_eval.sh OUT's m01/, m02/, ... played with WORLD_TRACE=1; --trace
       names another trace directory inside each, e.g. one ss2d-replay --world_trace wrote)

For every decision line of a left-side player at a cycle with a single (show) in the .rcg,
the true opponents near the player's TRUE position are looked up in its estimated world:
  holder    on-ball decisions (intent on_ball_*): true opponents within 5 m;
            missed when no estimated opponent is within 3 m of the true one
  defender  the player is at true x < -15 and positioning (intent position / block):
            true opponents within 15 m; missed when none is within 5 m
  all       every decision: true opponents within 20 m; missed when none is within 5 m
It prints, per group, how many (player, opponent) pairs there were, the share missed and the
mean error of the nearest estimate for the rest. docs/TEAM.md "Session 10" has the figures.
"""
import collections
import glob
import json
import math
import os
import re
import sys

PLAYER = re.compile(r'\(\((l|r) (\d+)\) (\d+) (0x[0-9a-f]+) ([-\d.e]+) ([-\d.e]+)')
GROUPS = {'holder': (5.0, 3.0), 'defender': (15.0, 5.0), 'all': (20.0, 5.0)}


def load_truth(path):
    """cycle -> {(side, unum): (x, y)}, for cycles with exactly one show."""
    shows = collections.defaultdict(list)
    with open(path, errors='ignore') as f:
        for line in f:
            if not line.startswith('(show'):
                continue
            pos = {(m.group(1), int(m.group(2))): (float(m.group(5)), float(m.group(6)))
                   for m in PLAYER.finditer(line)}
            shows[int(line.split()[1])].append(pos)
    return {c: v[0] for c, v in shows.items() if len(v) == 1}


def score(match_dir, trace, tot):
    rcgs = [p for p in glob.glob(os.path.join(match_dir, '*.rcg')) if 'incomplete' not in p]
    if not rcgs:
        return
    truth = load_truth(rcgs[0])
    for path in glob.glob(os.path.join(match_dir, trace, '*.jsonl')):
        with open(path) as f:
            for line in f:
                try:
                    t = json.loads(line)
                except ValueError:
                    continue
                if t.get('side') != 'l':
                    continue
                pos = truth.get(t['cycle'])
                me = pos.get(('l', t['unum'])) if pos else None
                if me is None:
                    continue
                est = [(p['x'], p['y']) for p in t['players'] if p['side'] == 'r']
                intent = t.get('decision', {}).get('intent', '')
                groups = ['all']
                if intent.startswith('on_ball_'):
                    groups.append('holder')
                if me[0] < -15 and intent in ('position', 'block'):
                    groups.append('defender')
                for key, p in pos.items():
                    if key[0] != 'r':
                        continue
                    d_self = math.dist(me, p)
                    err = min((math.dist(p, e) for e in est), default=99.0)
                    for g in groups:
                        radius, miss = GROUPS[g]
                        if d_self > radius:
                            continue
                        tot[g, 'n'] += 1
                        if err > miss:
                            tot[g, 'missed'] += 1
                        else:
                            tot[g, 'err'] += err


def main(argv):
    trace = 'trace'
    if len(argv) >= 2 and argv[0] == '--trace':
        trace, argv = argv[1], argv[2:]
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    tot = collections.Counter()
    for d in argv:
        score(d, trace, tot)
    for g in GROUPS:
        n = tot[g, 'n']
        if n:
            kept = n - tot[g, 'missed']
            print(f"{g:9s} pairs {n:8d}  missed {100.0 * tot[g, 'missed'] / n:5.1f} %  "
                  f"mean error of the rest {tot[g, 'err'] / max(1, kept):.2f} m")
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
