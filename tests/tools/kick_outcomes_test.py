#!/usr/bin/env python3
"""scripts/kick_outcomes.py on a constructed match: our #7 passes (his kick,
then #9's), dribbles (his kick, then his own), and loses the ball to their #5,
who was in #7's picture 2 cycles stale and 1.5 m off. Usage:
kick_outcomes_test.py PROJECT_SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile


def player(side, unum, x, y, kicks):
    return (f"(({side} {unum}) 0 0x1 {x} {y} 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
            f"(c {kicks} 0 0 0 0 0 0 0 0 0 0 0))")


def show(cycle, k7, k9, k5):
    return (f"(show {cycle} ((b) 10 0 0 0) " + player("l", 7, 10, 0, k7) + " " +
            player("l", 9, 20, 0, k9) + " " + player("r", 5, 14, 2, k5) + ")\n")


def main():
    script = os.path.join(sys.argv[1], "scripts", "kick_outcomes.py")
    with tempfile.TemporaryDirectory() as d:
        m = os.path.join(d, "m01")
        os.makedirs(os.path.join(m, "trace"))
        # Touches: #7 (c 1), #9 (c 2), #7 (c 3), #7 (c 4), #5 (c 5).
        counts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (2, 1, 0), (3, 1, 0), (3, 1, 1)]
        with open(os.path.join(m, "x.rcg"), "w") as f:
            f.write("ULG6\n(playmode 0 play_on)\n")
            for c, (k7, k9, k5) in enumerate(counts):
                f.write(show(c, k7, k9, k5))
        intents = {0: "on_ball_pass", 2: "on_ball_dribble", 3: "on_ball_dribble"}
        with open(os.path.join(m, "trace", "SS2D_7.jsonl"), "w") as f:
            for c, intent in intents.items():
                f.write(json.dumps({
                    "cycle": c, "side": "l", "unum": 7, "self": {"x": 10, "y": 0},
                    "players": [{"side": "r", "unum": 5, "x": 15.5, "y": 2, "pos_count": 2}],
                    "decision": {"intent": intent, "body": "kick 50 0"}},
                    separators=(",", ":")) + "\n")
        out = subprocess.run([sys.executable, script, d], capture_output=True, text=True,
                             check=True).stdout
    print(out)
    lines = out.splitlines()
    pas = next(l for l in lines if "on_ball_pass" in l)
    dribble = next(l for l in lines if "on_ball_dribble" in l)
    assert "mate 100.0 %" in pas, pas
    # Two dribble kicks: the first kept (self), the second lost (opp).
    assert "self  50.0 %" in dribble and "opp  50.0 %" in dribble, dribble
    assert "pos_count 1-2 100 %" in out, out
    assert "1.50 m off" in out, out
    print("kick_outcomes_test: ok")


if __name__ == "__main__":
    main()
