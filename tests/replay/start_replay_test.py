#!/usr/bin/env python3
"""start.sh with no rcssserver on the port replays the shipped recording.

  start_replay_test.py SOURCE_DIR BIN_DIR

Binds a UDP port that never answers (so the goalie's init goes unanswered),
runs client-agent/start.sh against it and checks: the agent's one line on
stderr, start.sh's one line saying that it replays data/recordings, then
ss2d-replay's report on stdout (the count of decisions identical to the
recorded ones, the latency table), and the documented exit code 1. Standard library only.
"""
import os
import re
import socket
import subprocess
import sys


def main():
    source_dir, bin_dir = sys.argv[1], sys.argv[2]
    silent = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent.bind(("127.0.0.1", 0))
    port = silent.getsockname()[1]
    env = dict(os.environ, SS2D_BIN_DIR=bin_dir)
    try:
        run = subprocess.run(
            ["bash", os.path.join(source_dir, "client-agent/start.sh"),
             "-h", "127.0.0.1", "-p", str(port), "-t", "SS2D"],
            env=env, capture_output=True, text=True, timeout=240)
    finally:
        silent.close()
    out, err = run.stdout, run.stderr
    problems = []
    if run.returncode != 1:
        problems.append(f"exit code {run.returncode}, expected 1 (no match was played)")
    if err != f"ss2d-agent: no rcssserver answered at 127.0.0.1:{port}\n":
        problems.append(f"stderr is not the agent's one line: {err!r}")
    said = [line for line in out.splitlines()
            if "no rcssserver answered" in line and "replaying the recorded match" in line]
    if len(said) != 1:
        problems.append("no single line saying that no server answered and that it replays")
    match = re.search(r"identical decisions: (\d+) of (\d+) \(([\d.]+) %\)", out)
    if not match:
        problems.append("no 'identical decisions' line")
    else:
        # How many are identical depends on how far the strategy code has
        # moved since the recording was made (replay_test checks that a
        # recording replays to 100 % with the code that made it).
        total = int(match.group(2))
        if total < 1000:
            problems.append(f"only {total} decisions replayed")
    if not re.search(r"replayed 11 sessions", out):
        problems.append("not all 11 recorded sessions were replayed")
    for stage in ("world_update", "decide", "total"):
        if not re.search(rf"^\s+{stage}\s+[\d.]+\s+[\d.]+\s+[\d.]+\s+[\d.]+$", out, re.M):
            problems.append(f"no latency row for {stage}")
    if problems:
        print("stdout:\n" + out + "\nstderr:\n" + err)
        for p in problems:
            print("FAIL: " + p)
        return 1
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
