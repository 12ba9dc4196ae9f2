#!/usr/bin/env python3
"""Summarizes an rcssserver .rcl message log for one team.

For every player of TEAM it counts the play_on cycles in which the server
received at least one body command (dash, turn, kick, tackle, catch, move)
from that player. A play_on cycle is a cycle (lines "CYCLE,0") that starts in
play_on and has no referee call of its own: a referee call is logged in the
middle of a cycle (a foul is called when the tackle arrives), so in such a
transition cycle some players' commands fall before and some after it.

usage: rcl_report.py LOG.rcl TEAM [--json]
Prints one line per player and a summary line
  "TEAM: play_on cycles N, min body-command coverage X% (player U)".
Exit status 0; 1 when the log has no play_on cycle.
"""
import json
import re
import sys
from collections import defaultdict

BODY = re.compile(r"\((dash|turn|kick|tackle|catch|move)[ )]")
LINE = re.compile(r"^(\d+),(\d+)\t(.*)$")


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    path, team = sys.argv[1], sys.argv[2]
    as_json = "--json" in sys.argv[3:]
    mode = "before_kick_off"
    play_on_cycles = set()
    transition_cycles = set()  # cycles with a referee call
    body = defaultdict(set)       # unum -> cycles with a body command
    commands = defaultdict(int)   # unum -> lines received
    prefix = "Recv %s_" % team
    with open(path, errors="replace") as f:
        for raw in f:
            m = LINE.match(raw.rstrip("\n"))
            if not m:
                continue
            cycle, stopped, rest = int(m.group(1)), int(m.group(2)), m.group(3)
            if rest.startswith("(referee "):
                transition_cycles.add(cycle)
                word = rest[len("(referee "):-1]
                if not re.match(r"(goal_[lr]_\d+|yellow_card|red_card|foul_[lr]$|half_time|time_up)", word):
                    mode = word
                elif word.startswith("goal_"):
                    mode = "goal"
                continue
            if stopped == 0 and mode == "play_on":
                play_on_cycles.add(cycle)
            if rest.startswith(prefix):
                who, _, text = rest[len(prefix):].partition(": ")
                if not who.isdigit():
                    continue  # the coach
                unum = int(who)
                commands[unum] += 1
                if stopped == 0 and BODY.search(text):
                    body[unum].add(cycle)
    play_on_cycles -= transition_cycles
    n = len(play_on_cycles)
    if n == 0:
        print("%s: no play_on cycle in %s" % (team, path))
        return 1
    rows = []
    for unum in sorted(set(commands) | set(body)):
        covered = len(body[unum] & play_on_cycles)
        rows.append({"unum": unum, "play_on_cycles": n, "with_body_command": covered,
                     "coverage": covered / n})
    if as_json:
        print(json.dumps({"team": team, "play_on_cycles": n, "players": rows}))
        return 0
    for r in rows:
        print("%s %2d: %5d / %5d play_on cycles with a body command (%.2f%%)"
              % (team, r["unum"], r["with_body_command"], n, 100 * r["coverage"]))
    worst = min(rows, key=lambda r: r["coverage"]) if rows else None
    if worst:
        print("%s: play_on cycles %d, players %d, min body-command coverage %.2f%% (player %d)"
              % (team, n, len(rows), 100 * worst["coverage"], worst["unum"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
