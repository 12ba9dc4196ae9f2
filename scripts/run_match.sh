#!/usr/bin/env bash
# Plays one full match on 127.0.0.1 in synch mode: our team (11 proxies, one
# brain) against an opponent team, and reports the score, missed cycles and
# our players' body-command coverage (scripts/rcl_report.py).
#
# rcssserver and the opponent are NOT part of this repository: build them by
# hand from their own sources and name them here.
#   RCSSSERVER=/path/to/rcssserver          the server binary (required)
#   OPPONENT="/path/to/helios-base/start.sh" the opponent's start script; it is
#                                           run as  $OPPONENT -h 127.0.0.1 -p PORT -t NAME
#   OPPONENT_NAME=HELIOS                    its team name
#   OUR_NAME=SS2D  OUR_SIDE=left|right      (default left)
#   PORT=6000                               server::port (coach ports PORT+1, PORT+2)
#   OUT=logs/match-<time>                   where logs go
#   FULLSTATE=1                             send our side fullstate (ground truth)
#   COACH=0                                 play without our online coach (ss2d-coach)
#   COACH_ARGS="..."                        extra ss2d-coach flags (e.g. --late_subs=false)
#   AGENT_ARGS="..."                        extra ss2d-agent flags (after --)
#   BRAIN_ARGS="..."                        extra ss2d-brain flags
#   WORLD_TRACE=1                           the brain writes its world-model and decision
#                                           trace to OUT/trace (one .jsonl per player)
#   RECORD=1                                the brain records every session to OUT/rec
#                                           (--record_dir; ss2d-replay re-runs them)
#   KILL_BRAIN_AT=1000 RESTART_AFTER=5      kill the brain at that cycle, restart it after N s
#   BRAIN_ADDRESS=unix:/tmp/brain.sock      where the brain listens and the proxies connect
#                                           (default 127.0.0.1:BRAIN_PORT, BRAIN_PORT=PORT+4000)
#   SERVER_ARGS="..."                       extra server::... settings
#   OURS="/path/to/other/start.sh"          play our side with that start script instead
#                                           (run like OPPONENT; no brain is started) --
#                                           e.g. helios-base vs itself for a wall-time baseline
# Every process it starts is stopped by its pid (process group) at the end.
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${SS2D_BIN_DIR:-$ROOT/build/bin}
: "${RCSSSERVER:?set RCSSSERVER to the rcssserver binary}"
: "${OPPONENT:?set OPPONENT to the opponent start script}"
OPPONENT_NAME=${OPPONENT_NAME:-HELIOS}
OUR_NAME=${OUR_NAME:-SS2D}
OUR_SIDE=${OUR_SIDE:-left}
PORT=${PORT:-6000}
OUT=${OUT:-$ROOT/logs/match-$(date +%Y%m%d-%H%M%S)-p$PORT}
KILL_BRAIN_AT=${KILL_BRAIN_AT:-}
RESTART_AFTER=${RESTART_AFTER:-5}
mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
export RCSS_CONF_DIR=${RCSS_CONF_DIR:-$OUT/rcssconf}
mkdir -p "$RCSS_CONF_DIR"

GROUPS_STARTED=()
stop_all() {
  for g in "${GROUPS_STARTED[@]}"; do kill -TERM -- "-$g" 2>/dev/null; done
  sleep 0.5
  for g in "${GROUPS_STARTED[@]}"; do kill -KILL -- "-$g" 2>/dev/null; done
}
trap stop_all EXIT
trap 'exit 130' INT TERM

fs_arg=""
if [[ "${FULLSTATE:-0}" == 1 ]]; then
  [[ $OUR_SIDE == left ]] && fs_arg="server::fullstate_l=true" || fs_arg="server::fullstate_r=true"
fi

t0=$(date +%s.%N)
# shellcheck disable=SC2086
(cd "$OUT" && exec setsid "$RCSSSERVER" server::port=$PORT server::coach_port=$((PORT + 1)) \
  server::olcoach_port=$((PORT + 2)) server::synch_mode=true server::auto_mode=true \
  server::nr_extra_halfs=0 server::penalty_shoot_outs=false server::game_logging=true \
  server::text_logging=true server::game_log_dir="$OUT" server::text_log_dir="$OUT" \
  server::keepaway_log_dir="$OUT" CSVSaver::save=false $fs_arg ${SERVER_ARGS:-} \
  >"$OUT/server.out" 2>"$OUT/server.err") &
server=$!
GROUPS_STARTED+=("$server")
sleep 1

BRAIN_PORT=${BRAIN_PORT:-$((PORT + 4000))}
BRAIN_ADDRESS=${BRAIN_ADDRESS:-127.0.0.1:$BRAIN_PORT}
if [[ -n "${WORLD_TRACE:-}" ]]; then
  mkdir -p "$OUT/trace"
  BRAIN_ARGS="${BRAIN_ARGS:-} --world_trace $OUT/trace"
fi
if [[ -n "${RECORD:-}" ]]; then
  mkdir -p "$OUT/rec"
  BRAIN_ARGS="${BRAIN_ARGS:-} --record_dir $OUT/rec"
fi
start_brain() {
  # shellcheck disable=SC2086
  (exec setsid "$BIN/ss2d-brain" --listen "$BRAIN_ADDRESS" ${BRAIN_ARGS:-} \
    >>"$OUT/brain.out" 2>>"$OUT/brain.err") &
  brain=$!
  GROUPS_STARTED+=("$brain")
}
if [[ -z "${OURS:-}" ]]; then start_brain; sleep 0.5; fi

our_flags=(-h 127.0.0.1 -p "$PORT" -t "$OUR_NAME" --brain "$BRAIN_ADDRESS"
           --match-id "m$PORT" --stats-dir "$OUT/agent-stats")
[[ "${FULLSTATE:-0}" == 1 ]] && our_flags+=(--fullstate)
[[ "${COACH:-1}" == 0 ]] && our_flags+=(--no-coach)
export SS2D_COACH_ARGS="${COACH_ARGS:-}"
start_ours() {
  if [[ -n "${OURS:-}" ]]; then
    (cd "$OUT" && exec setsid "$OURS" -h 127.0.0.1 -p "$PORT" -t "$OUR_NAME" \
      >"$OUT/ours.out" 2>"$OUT/ours.err") &
    GROUPS_STARTED+=("$!")
    return
  fi
  # shellcheck disable=SC2086
  (cd "$OUT" && exec setsid "$ROOT/client-agent/start.sh" "${our_flags[@]}" -- ${AGENT_ARGS:-} \
    >"$OUT/ours.out" 2>"$OUT/ours.err") &
  GROUPS_STARTED+=("$!")
}
start_theirs() {
  (cd "$OUT" && exec setsid "$OPPONENT" -h 127.0.0.1 -p "$PORT" -t "$OPPONENT_NAME" \
    >"$OUT/theirs.out" 2>"$OUT/theirs.err") &
  GROUPS_STARTED+=("$!")
}
if [[ $OUR_SIDE == left ]]; then start_ours; sleep 3; start_theirs; else start_theirs; sleep 3; start_ours; fi

if [[ -n "$KILL_BRAIN_AT" ]]; then
  (
    while sleep 0.2; do
      rcl=$(ls "$OUT"/*.rcl 2>/dev/null | head -1)
      [[ -n "$rcl" ]] || continue
      c=$(tail -n 1 "$rcl" | cut -d, -f1)
      [[ "$c" =~ ^[0-9]+$ ]] && ((c >= KILL_BRAIN_AT)) && break
    done
    echo "killing brain at cycle $c ($(date +%T.%N))" >>"$OUT/brain-restart.log"
    kill -KILL -- "-$brain" 2>/dev/null
    sleep "$RESTART_AFTER"
    # shellcheck disable=SC2086
    setsid "$BIN/ss2d-brain" --listen "$BRAIN_ADDRESS" ${BRAIN_ARGS:-} \
      >>"$OUT/brain.out" 2>>"$OUT/brain.err" &
    echo "restarted brain pid $! ($(date +%T.%N))" >>"$OUT/brain-restart.log"
    echo $! >"$OUT/brain2.pid"
  ) &
  GROUPS_STARTED+=("$!")
fi

wait "$server"
t1=$(date +%s.%N)
[[ -f "$OUT/brain2.pid" ]] && GROUPS_STARTED+=("$(cat "$OUT/brain2.pid")")
sleep 2
stop_all
trap - EXIT

rcg=$(ls "$OUT"/*.rcg 2>/dev/null | head -1)
rcl=$(ls "$OUT"/*.rcl 2>/dev/null | head -1)
echo "match: $(basename "${rcg:-none}" .rcg)"
echo "wall time: $(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}') s"
echo "missed cycles: $(grep -c 'missed a cycle' "$OUT/server.err")"
[[ -n "$rcl" ]] && python3 "$ROOT/scripts/rcl_report.py" "$rcl" "$OUR_NAME" | tail -n 1
[[ -f "$OUT/brain-restart.log" ]] && cat "$OUT/brain-restart.log"
echo "logs: $OUT"
