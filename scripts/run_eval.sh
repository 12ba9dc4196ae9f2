#!/usr/bin/env bash
# Plays N full matches against an opponent with scripts/run_match.sh and
# prints one line per match and the totals: W/D/L, goals for/against, missed
# cycles, minimum body-command coverage and wall time.
#
# Everything scripts/run_match.sh takes (RCSSSERVER, OPPONENT, SS2D_BIN_DIR,
# AGENT_ARGS, BRAIN_ARGS, SERVER_ARGS, FULLSTATE, ...) is passed through.
#   MATCHES=20        how many matches
#   PARALLEL=1        how many at a time (each uses ports PORT+10*k .. +2)
#   PORT=6700         the first match's server port
#   OUT=logs/eval-<time>   one sub-directory per match (m01, m02, ...)
# It only runs what it is given; it builds nothing.
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
MATCHES=${MATCHES:-20}
PARALLEL=${PARALLEL:-1}
BASE_PORT=${PORT:-6700}
OUT=${OUT:-$ROOT/logs/eval-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)

run_one() {  # index slot
  local i=$1 slot=$2 dir
  dir=$(printf '%s/m%02d' "$OUT" "$i")
  PORT=$((BASE_PORT + 10 * slot)) OUT="$dir" "$ROOT/scripts/run_match.sh" >"$dir.log" 2>&1
}

pids=()
for ((i = 1; i <= MATCHES; i++)); do
  slot=$(((i - 1) % PARALLEL))
  if ((${#pids[@]} >= PARALLEL)); then
    wait "${pids[0]}"
    pids=("${pids[@]:1}")
  fi
  run_one "$i" "$slot" &
  pids+=("$!")
  sleep 2
done
wait

python3 - "$OUT" "${OUR_NAME:-SS2D}" <<'EOF'
import glob, os, re, sys
out, ours = sys.argv[1], sys.argv[2]
w = d = l = gf = ga = missed = 0
cov, walls, rows = [], [], []
for log in sorted(glob.glob(os.path.join(out, "m*.log"))):
    text = open(log).read()
    m = re.search(r"match: \S*?-?([^-\s]+)_(\d+)-vs-([^_\s]+)_(\d+)", text)
    if not m:
        rows.append(f"{os.path.basename(log)[:-4]}  no result")
        continue
    left, lg, right, rg = m.group(1), int(m.group(2)), m.group(3), int(m.group(4))
    f, a = (lg, rg) if left == ours else (rg, lg)
    gf += f; ga += a
    w += f > a; d += f == a; l += f < a
    mc = re.search(r"missed cycles: (\d+)", text)
    missed += int(mc.group(1)) if mc else 0
    wt = re.search(r"wall time: ([\d.]+)", text)
    if wt: walls.append(float(wt.group(1)))
    cv = re.findall(r"([\d.]+) ?%", text)
    if cv: cov.append(min(float(c) for c in cv))
    rows.append(f"{os.path.basename(log)[:-4]}  {ours} {f} - {a}  missed {mc.group(1) if mc else '?'}"
                f"  wall {wt.group(1) if wt else '?'} s")
print("\n".join(rows))
n = w + d + l
print(f"matches {n}: W/D/L {w}/{d}/{l}, goals {gf}-{ga} (per match {gf/max(n,1):.2f}-{ga/max(n,1):.2f}),"
      f" missed cycles {missed}, min coverage {min(cov) if cov else float('nan'):.2f} %,"
      f" wall p50 {sorted(walls)[len(walls)//2] if walls else float('nan'):.1f} s")
EOF
