#!/usr/bin/env python3
"""scripts/decision_agreement.py on two constructed traces of one player:
the same dash, a dash 20 power apart (differs), a turn 5 degrees apart
(within the turn tolerance), another intent (differs). Usage:
decision_agreement_test.py PROJECT_SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile


def write(d, decisions):
    os.makedirs(d)
    with open(os.path.join(d, "SS2D_7.jsonl"), "w") as f:
        for i, (intent, body) in enumerate(decisions):
            f.write(json.dumps({"cycle": i, "decision": {"intent": intent, "body": body}}) + "\n")


def main():
    script = os.path.join(sys.argv[1], "scripts", "decision_agreement.py")
    with tempfile.TemporaryDirectory() as d:
        write(os.path.join(d, "a"), [("position", "dash 100 0"), ("position", "dash 80 0"),
                                     ("position", "turn 30.0"), ("intercept", "dash 100 0")])
        write(os.path.join(d, "b"), [("position", "dash 100 0"), ("position", "dash 100 0"),
                                     ("position", "turn 35.0"), ("block", "dash 100 0")])
        out = subprocess.run([sys.executable, script, os.path.join(d, "a"), os.path.join(d, "b")],
                             capture_output=True, text=True, check=True).stdout
    print(out)
    assert "decisions 4, differing 2 (50.00 %)" in out, out
    assert "position                 3  differing      1" in out, out
    assert "intercept                1  differing      1" in out, out
    print("decision_agreement_test: ok")


if __name__ == "__main__":
    main()
