#!/bin/bash
# start.sh: start one team of ss2d-agent players against rcssserver, in the
# style of helios-base's start script.
#
#   start.sh -h HOST -p PORT -t TEAM [--brain HOST:PORT] [-n N] [--match-id ID]
#            [--fullstate] [--stats-dir DIR] [--world-trace DIR] [--no-replay]
#            [--coach-port PORT] [--no-coach] [-- extra ss2d-agent flags]
#
# - Starts the goalie first, then our online coach (ss2d-coach, on the
#   olcoach port: it gives the players their heterogeneous types before the
#   kick-off), then players 2..N (small sleeps between).
# - The goalie doubles as the probe: when no rcssserver answers it, the one
#   line it prints says so and this script exits non-zero. Before it exits
#   (unless --no-replay), it shows the brain at work anyway: one line says
#   that it replays the recorded match shipped in data/recordings, then
#   ss2d-replay re-runs those sessions through the brain's world model and
#   strategy and prints its report (identical decisions, latency per stage).
# - Without --brain it starts its own ss2d-brain on a free 127.0.0.1 port
#   and stops it (by pid) when the players have ended.
# - Waits for all players; on SIGINT/SIGTERM it stops every child by pid.
# - Binaries: $SS2D_BIN_DIR, else ../build/bin relative to this script.
# - $SS2D_COACH_ARGS: extra ss2d-coach flags (e.g. "--late_subs=false").
set -u

usage() {
  cat <<EOF
usage: $(basename "$0") [options] [-- extra ss2d-agent flags]
  -h, --host HOST       rcssserver host (default 127.0.0.1)
  -p, --port PORT       rcssserver player port (default 6000)
  -t, --team TEAM       team name (default ss2d)
  -n, --number N        number of players, 1..11 (default 11); 1 = the goalie
      --brain HOST:PORT use a running ss2d-brain (default: start a local one)
      --match-id ID     match id shared by the players (default: TEAM-TIME-PID)
      --fullstate       ask the brain to use fullstate when the server sends it
      --stats-dir DIR   each player writes DIR/TEAM-N.json at exit
      --world-trace DIR the local brain writes DIR/TEAM_N.jsonl: one world-model
                        estimate per decision (with --brain: pass the brain's
                        own --world_trace flag instead)
      --no-replay       when no server answers, do not replay the shipped
                        recording (data/recordings) through ss2d-replay
      --coach-port PORT the server's online-coach port (default: PORT + 2)
      --no-coach        do not start ss2d-coach (the server then gives player n
                        type n-1 at the kick-off)
      --help            this text
EOF
}

HOST=127.0.0.1
PORT=6000
TEAM=ss2d
NUMBER=11
BRAIN=""
MATCH_ID=""
FULLSTATE=0
STATS_DIR=""
WORLD_TRACE=""
REPLAY=1
COACH=1
COACH_PORT=""
EXTRA=()

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--host) HOST="${2:?-h needs a host}"; shift 2 ;;
    -p|--port) PORT="${2:?-p needs a port}"; shift 2 ;;
    -t|--team) TEAM="${2:?-t needs a team name}"; shift 2 ;;
    -n|--number) NUMBER="${2:?-n needs a number}"; shift 2 ;;
    --brain) BRAIN="${2:?--brain needs HOST:PORT}"; shift 2 ;;
    --match-id) MATCH_ID="${2:?--match-id needs an id}"; shift 2 ;;
    --fullstate) FULLSTATE=1; shift ;;
    --stats-dir) STATS_DIR="${2:?--stats-dir needs a directory}"; shift 2 ;;
    --world-trace) WORLD_TRACE="${2:?--world-trace needs a directory}"; shift 2 ;;
    --no-replay) REPLAY=0; shift ;;
    --coach-port) COACH_PORT="${2:?--coach-port needs a port}"; shift 2 ;;
    --no-coach) COACH=0; shift ;;
    --help) usage; exit 0 ;;
    --) shift; EXTRA=("$@"); break ;;
    *) echo "start.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

case "$NUMBER" in
  ''|*[!0-9]*) echo "start.sh: -n must be 1..11" >&2; exit 2 ;;
esac
if [ "$NUMBER" -lt 1 ] || [ "$NUMBER" -gt 11 ]; then
  echo "start.sh: -n must be 1..11" >&2
  exit 2
fi

SCRIPT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BIN_DIR="${SS2D_BIN_DIR:-$SCRIPT_DIR/../build/bin}"
AGENT="$BIN_DIR/ss2d-agent"
BRAIN_BIN="$BIN_DIR/ss2d-brain"
COACH_BIN="$BIN_DIR/ss2d-coach"
[ -n "$COACH_PORT" ] || COACH_PORT=$((PORT + 2))
if [ ! -x "$AGENT" ]; then
  echo "start.sh: no ss2d-agent at $AGENT (build it, or set SS2D_BIN_DIR)" >&2
  exit 2
fi
if [ -z "$BRAIN" ] && [ ! -x "$BRAIN_BIN" ]; then
  echo "start.sh: no ss2d-brain at $BRAIN_BIN (build it, set SS2D_BIN_DIR, or pass --brain)" >&2
  exit 2
fi
[ -n "$MATCH_ID" ] || MATCH_ID="$TEAM-$(date +%s)-$$"
if [ -n "$STATS_DIR" ]; then
  mkdir -p "$STATS_DIR" || exit 2
fi

WORK_DIR="$(mktemp -d "${TMPDIR:-/tmp}/ss2d-start.XXXXXX")" || exit 2
PLAYER_PIDS=()
BRAIN_PID=""
COACH_PID=""
REPLAY_PID=""

stop_children() {
  local pid
  for pid in "${PLAYER_PIDS[@]}"; do
    kill -TERM "$pid" 2>/dev/null
  done
  for pid in "${PLAYER_PIDS[@]}"; do
    wait "$pid" 2>/dev/null
  done
  PLAYER_PIDS=()
  if [ -n "$COACH_PID" ]; then
    kill -TERM "$COACH_PID" 2>/dev/null
    wait "$COACH_PID" 2>/dev/null
    COACH_PID=""
  fi
  if [ -n "$REPLAY_PID" ]; then
    kill -TERM "$REPLAY_PID" 2>/dev/null
    wait "$REPLAY_PID" 2>/dev/null
    REPLAY_PID=""
  fi
  if [ -n "$BRAIN_PID" ]; then
    kill -TERM "$BRAIN_PID" 2>/dev/null
    wait "$BRAIN_PID" 2>/dev/null
    BRAIN_PID=""
  fi
}

cleanup() {
  stop_children
  rm -rf "$WORK_DIR"
}

on_signal() {  # on_signal EXIT_CODE
  trap - INT TERM
  cleanup
  exit "$1"
}
trap 'on_signal 130' INT
trap 'on_signal 143' TERM

# A local brain unless one was given.
if [ -z "$BRAIN" ]; then
  brain_args=(--listen 127.0.0.1:0 --port_file "$WORK_DIR/brain.port")
  if [ -n "$WORLD_TRACE" ]; then
    mkdir -p "$WORLD_TRACE" || exit 2
    brain_args+=(--world_trace "$(cd "$WORLD_TRACE" && pwd)")
  fi
  "$BRAIN_BIN" "${brain_args[@]}" >"$WORK_DIR/brain.log" 2>&1 &
  BRAIN_PID=$!
  for _ in $(seq 1 100); do
    [ -s "$WORK_DIR/brain.port" ] && break
    if ! kill -0 "$BRAIN_PID" 2>/dev/null; then break; fi
    sleep 0.1
  done
  if [ ! -s "$WORK_DIR/brain.port" ]; then
    echo "start.sh: the local ss2d-brain did not start: $(tail -n 3 "$WORK_DIR/brain.log" | tr '\n' ' ')" >&2
    cleanup
    exit 1
  fi
  BRAIN="127.0.0.1:$(tr -d '[:space:]' <"$WORK_DIR/brain.port")"
  echo "start.sh: started ss2d-brain (pid $BRAIN_PID) on $BRAIN"
fi

# No server: replay the shipped recording through ss2d-replay (stdout only;
# the agent's one line on stderr already said why there is no match).
replay_recording() {
  local recordings="$SCRIPT_DIR/../data/recordings"
  local replay="$BIN_DIR/ss2d-replay"
  [ -d "$recordings" ] && [ -x "$replay" ] || return 0
  echo "start.sh: no rcssserver answered at $HOST:$PORT, so replaying the recorded match in" \
       "data/recordings through ss2d-replay (the brain's world model and strategy, offline):"
  # In the background and waited for, so a signal's trap stops it by pid.
  "$replay" "$recordings" &
  REPLAY_PID=$!
  wait "$REPLAY_PID"
  REPLAY_PID=""
}

start_player() {  # start_player INDEX [--goalie]
  local index="$1"
  shift
  local args=(--host "$HOST" --port "$PORT" --team "$TEAM" --brain "$BRAIN"
              --match_id "$MATCH_ID" --ready_file "$WORK_DIR/ready.$index")
  [ "$FULLSTATE" = 1 ] && args+=(--use_fullstate)
  [ -n "$STATS_DIR" ] && args+=(--stats_file "$STATS_DIR/$TEAM-$index.json")
  "$AGENT" "${args[@]}" "$@" "${EXTRA[@]}" &
  PLAYER_PIDS+=($!)
}

# The goalie first; it is also the probe for a server.
start_player 1 --goalie
GOALIE_PID="${PLAYER_PIDS[0]}"
while [ ! -e "$WORK_DIR/ready.1" ]; do
  if ! kill -0 "$GOALIE_PID" 2>/dev/null; then
    wait "$GOALIE_PID"
    code=$?
    PLAYER_PIDS=()
    # The agent printed why (e.g. "no rcssserver answered at HOST:PORT").
    cleanup
    [ "$code" -ne 0 ] || code=1
    # Exit code 1 = no server answered: show the recorded match instead.
    if [ "$code" -eq 1 ] && [ "$REPLAY" = 1 ]; then
      replay_recording
    fi
    exit "$code"
  fi
  sleep 0.05
done

if [ "$COACH" = 1 ]; then
  if [ -x "$COACH_BIN" ]; then
    # shellcheck disable=SC2086  # SS2D_COACH_ARGS: extra ss2d-coach flags, split on spaces
    "$COACH_BIN" --host "$HOST" --port "$COACH_PORT" --team "$TEAM" --log_level info \
      ${SS2D_COACH_ARGS:-} &
    COACH_PID=$!
  else
    echo "start.sh: no ss2d-coach at $COACH_BIN; playing without a coach" >&2
  fi
fi

for i in $(seq 2 "$NUMBER"); do
  sleep 0.1
  start_player "$i"
done

# Wait for every player (wait returns early when a trapped signal arrives;
# the trap then cleans up and exits).
status=0
for pid in "${PLAYER_PIDS[@]}"; do
  wait "$pid" || status=$?
done
PLAYER_PIDS=()
cleanup
exit "$status"
