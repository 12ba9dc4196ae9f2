#!/usr/bin/env python3
"""CPU time per program while a match runs, read from /proc (Linux only).

  [PORT=6600] cpu_by_process.py OUT.json [NAME ...]   (stop it with SIGTERM or SIGINT)

Every 0.5 s it reads utime + stime of every process whose command name
(/proc/PID/comm) is one of NAMEs (default: rcssserver ss2d-brain ss2d-agent
sample_player sample_coach) and, when PORT is set (the match's server
port, as in scripts/run_match.sh), whose command line holds PORT, PORT+1,
PORT+2 or the brain's PORT+4000 as a number -- so other matches on the
same machine are left out -- and keeps the last value seen per pid, so a
process that exits keeps its CPU time up to its last sample (< 0.5 s lost).
At the end it writes OUT.json: per name the number of processes and their
CPU seconds (user, system, total), plus the wall seconds sampled and the
load average at start and end.
"""
import json
import os
import re
import signal
import sys
import time

DEFAULT_NAMES = ["rcssserver", "ss2d-brain", "ss2d-agent", "sample_player", "sample_coach"]


def read_stat(pid):
    """(comm, utime_ticks, stime_ticks) or None when the process is gone."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as f:
            text = f.read()
    except OSError:
        return None
    # comm is in parentheses and may hold spaces; the fields after ")" are
    # state(3) ... utime(14) stime(15).
    close = text.rfind(")")
    comm = text[text.find("(") + 1:close]
    fields = text[close + 2:].split()
    return comm, int(fields[11]), int(fields[12])


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_path = sys.argv[1]
    names = set(sys.argv[2:] or DEFAULT_NAMES)
    ticks = os.sysconf("SC_CLK_TCK")
    port = int(os.environ["PORT"]) if os.environ.get("PORT") else None
    ours = None
    if port is not None:
        ports = "|".join(str(p) for p in (port, port + 1, port + 2, port + 4000))
        ours = re.compile(rf"(?<![0-9])({ports})(?![0-9])")
    ignored = set()
    last = {}  # pid -> (comm, utime, stime)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    load_start = open("/proc/loadavg").read().split()[:3]
    t0 = time.monotonic()
    while not stop:
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            pid = int(entry)
            if pid in ignored:
                continue
            stat = read_stat(entry)
            if not stat or stat[0] not in names:
                continue
            if ours is not None and pid not in last:
                try:
                    with open(f"/proc/{pid}/cmdline", "rb") as f:
                        cmdline = f.read().replace(b"\0", b" ").decode(errors="replace")
                except OSError:
                    continue
                if not ours.search(cmdline):
                    ignored.add(pid)
                    continue
            last[pid] = stat
        time.sleep(0.5)
    result = {"port": port, "wall_s": round(time.monotonic() - t0, 1), "load_start": load_start,
              "load_end": open("/proc/loadavg").read().split()[:3], "programs": {}}
    for comm, utime, stime in last.values():
        p = result["programs"].setdefault(comm, {"processes": 0, "user_s": 0.0, "system_s": 0.0})
        p["processes"] += 1
        p["user_s"] += utime / ticks
        p["system_s"] += stime / ticks
    for p in result["programs"].values():
        p["user_s"] = round(p["user_s"], 2)
        p["system_s"] = round(p["system_s"], 2)
        p["total_s"] = round(p["user_s"] + p["system_s"], 2)
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
