#!/usr/bin/env bash
# Match speed in synch mode: plays PAIRS pairs of full matches one after the
# other -- ours vs the opponent, then the opponent vs itself -- with
# scripts/run_match.sh, samples the CPU time of every program during each
# match (scripts/cpu_by_process.py), and prints per match the wall time, the
# load average and the CPU seconds of the server, our brain + proxies and the
# opponent's players, then the ratio ours / opponent-vs-itself.
#
# It only RUNS an installed server and team (nothing is built here):
#   RCSSSERVER=/path/to/rcssserver OPPONENT=/path/to/helios-base/start.sh \
#   [PAIRS=3] [PORT=6600] [OUT=logs/speed] [AGENT_ARGS=...] [BRAIN_ARGS=...] \
#   [SS2D_BIN_DIR=build/bin] scripts/match_speed.sh
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
: "${RCSSSERVER:?set RCSSSERVER to the rcssserver binary}"
: "${OPPONENT:?set OPPONENT to the opponent start script}"
PAIRS=${PAIRS:-3}
PORT=${PORT:-6600}
OUT=${OUT:-$ROOT/logs/speed-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$OUT"

# play NAME [env...]: one match with the CPU sampler beside it.
play() {
  local name=$1
  shift
  python3 "$ROOT/scripts/cpu_by_process.py" "$OUT/$name.cpu.json" &
  local sampler=$!
  env "$@" PORT="$PORT" OUT="$OUT/$name" "$ROOT/scripts/run_match.sh" >"$OUT/$name.log" 2>&1
  kill -TERM "$sampler"
  wait "$sampler"
  grep -E "^(match|wall time|missed cycles)" "$OUT/$name.log" | tr '\n' ' '
  echo
}

for ((i = 1; i <= PAIRS; ++i)); do
  play "ours$i"
  play "self$i" OURS="$OPPONENT" OUR_NAME=SELF
done

python3 - "$OUT" "$PAIRS" <<'EOF'
import json, re, sys
out, pairs = sys.argv[1], int(sys.argv[2])
def wall(name):
    m = re.search(r"wall time: ([0-9.]+) s", open(f"{out}/{name}.log").read())
    return float(m.group(1)) if m else float("nan")
def cpu(name):
    return json.load(open(f"{out}/{name}.cpu.json"))
def prog(c, *names):
    return sum(c["programs"].get(n, {}).get("total_s", 0.0) for n in names)
print("| pair | ours wall s | load | server / brain / proxies / opponent CPU s "
      "| self wall s | load | server / players CPU s | ratio |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
ratios = []
for i in range(1, pairs + 1):
    o, s = f"ours{i}", f"self{i}"
    co, cs = cpu(o), cpu(s)
    r = wall(o) / wall(s)
    ratios.append(r)
    print(f"| {i} | {wall(o):.1f} | {co['load_start'][0]} | {prog(co, 'rcssserver'):.1f} / "
          f"{prog(co, 'ss2d-brain'):.1f} / {prog(co, 'ss2d-agent'):.1f} / "
          f"{prog(co, 'sample_player', 'sample_coach'):.1f} | {wall(s):.1f} | "
          f"{cs['load_start'][0]} | {prog(cs, 'rcssserver'):.1f} / "
          f"{prog(cs, 'sample_player', 'sample_coach'):.1f} | {r:.2f} |")
ratios.sort()
print(f"median ratio ours / opponent-vs-itself: {ratios[len(ratios) // 2]:.2f}")
EOF
