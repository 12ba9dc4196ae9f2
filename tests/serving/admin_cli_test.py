#!/usr/bin/env python3
"""ss2d-admin against a real ss2d-brain on 127.0.0.1.

  admin_cli_test.py BIN_DIR REPO

Starts ss2d-brain (port 0, --port_file, a token, --strategy_dir with a copy
of strategies/ plus one variant file), runs every ss2d-admin command and
checks their output and exit codes: refused without a token, unknown
strategy / session, set + active for a team, a reload after an edit, an
invalid edit rejected with FILE:LINE:COL while the old definition stays,
dump and check. The brain is stopped by its pid at the end.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

TOKEN = "cli-test-token"


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    bin_dir, repo = argv[1], argv[2]
    brain_bin = os.path.join(bin_dir, "ss2d-brain")
    admin_bin = os.path.join(bin_dir, "ss2d-admin")
    work = tempfile.mkdtemp(prefix="ss2d_admin_cli_")
    strategies = os.path.join(work, "strategies")
    shutil.copytree(os.path.join(repo, "strategies"), strategies)
    variant = os.path.join(strategies, "rules_v2.textproto")
    with open(variant, "w") as f:
        f.write('name: "rules_v2"\nbase: "rules"\nparams { goalie { max_guard_dist: 7 } }\n')
    port_file = os.path.join(work, "port")
    env = dict(os.environ)
    env.pop("SS2D_ADMIN_TOKEN", None)
    brain = subprocess.Popen(
        [brain_bin, "--listen", "127.0.0.1:0", "--port_file", port_file, "--admin_token", TOKEN,
         "--strategy_dir", strategies, "--strategy_poll", "0", "--workers", "1"],
        stdout=subprocess.DEVNULL, stderr=open(os.path.join(work, "brain.err"), "w"), env=env)
    failures = []

    def check(what, ok, detail=""):
        if not ok:
            failures.append(f"{what}: {detail}")
            print(f"FAIL: {what}: {detail}")

    try:
        for _ in range(600):
            if os.path.exists(port_file) or brain.poll() is not None:
                break
            time.sleep(0.05)
        if not os.path.exists(port_file):
            print("FAIL: the brain did not start:", open(os.path.join(work, "brain.err")).read())
            return 1
        address = f"127.0.0.1:{open(port_file).read().strip()}"

        def admin(*args, token=TOKEN):
            command = [admin_bin, "--brain", address, "--timeout", "20s"]
            if token:
                command += ["--token", token]
            result = subprocess.run(command + list(args), capture_output=True, text=True,
                                    env=env, timeout=60)
            return result.returncode, result.stdout, result.stderr

        code, out, err = admin("strategies", token="")
        check("no token is refused with exit 3", code == 3 and "UNAUTHENTICATED" in err, err)
        code, out, err = admin("strategies", token="wrong")
        check("a wrong token is refused", code == 3, err)

        code, out, err = admin("strategies")
        check("strategies lists files and compiled-in", code == 0 and "rules_v2" in out and
              "chain" in out and strategies in out and "(default)" in out, out + err)

        code, out, err = admin("set", "--match", "m1", "--team", "T", "nope")
        check("unknown strategy: exit 4, NOT_FOUND", code == 4 and "NOT_FOUND" in err and
              "'nope'" in err, err)
        code, out, err = admin("set", "--session", "s99-x-1", "chain")
        check("unknown session: exit 4", code == 4 and "s99-x-1" in err, err)
        code, out, err = admin("set", "chain")
        check("set without a team or session: usage", code == 2, err)

        code, out, err = admin("set", "--match", "m1", "--team", "T", "rules_v2")
        check("set a team", code == 0 and "(none) -> rules_v2" in out, out + err)
        code, out, err = admin("active", "--match", "m1", "--team", "T")
        check("active shows the assignment", code == 0 and "assignment: rules_v2" in out, out + err)
        code, out, err = admin("strategies")
        check("strategies shows the assignment", "match m1 team T -> rules_v2" in out, out)

        # An invalid edit is rejected with its place; the old definition stays.
        with open(variant, "w") as f:
            f.write('name: "rules_v2"\nbase: "rules"\nparams {\n  goalie { max_guard_dist: x }\n}\n')
        code, out, err = admin("reload")
        check("invalid edit: exit 4 with FILE:LINE:COL", code == 4 and
              f"{variant}:4:" in err, out + err)
        code, out, err = admin("strategies")
        check("the old rules_v2 stays", code == 0 and "rules_v2" in out, out)
        # A valid edit loads.
        with open(variant, "w") as f:
            f.write('name: "rules_v2"\nbase: "rules"\nparams { goalie { max_guard_dist: 6.5 } }\n')
        os.utime(variant, (time.time() + 5, time.time() + 5))
        code, out, err = admin("reload")
        check("valid edit reloads", code == 0 and "loaded: rules_v2" in out, out + err)
        code, out, err = admin("strategies", "--spec")
        check("--spec shows the new text", "max_guard_dist: 6.5" in out, out)

        code, out, err = admin("set", "--match", "m1", "--team", "T", "-")
        check("clear", code == 0 and "rules_v2 -> (none)" in out, out + err)
        code, out, err = admin("stats")
        check("stats", code == 0 and "overall" in out, out + err)
        code, out, err = admin("sessions")
        check("sessions", code == 0 and "session" in out, out + err)

        # Local commands.
        code, out, err = admin("dump", "rules")
        check("dump", code == 0 and 'name: "rules"' in out and "max_guard_dist" in out, err)
        dumped = os.path.join(work, "dumped.textproto")
        with open(dumped, "w") as f:
            f.write(out)
        code, out, err = admin("check", dumped, os.path.join(repo, "strategies", "chain.textproto"))
        check("check good files", code == 0 and out.count(": ok:") == 2, out + err)
        bad = os.path.join(work, "bad.textproto")
        with open(bad, "w") as f:
            f.write('name: "b"\nparams { tackle { min_probability: 3 } }\n')
        code, out, err = admin("check", bad)
        check("check a bad file: exit 4 with line and field", code == 4 and
              f"{bad}:2:" in err and "params.tackle.min_probability" in err, err)

        # No brain there: exit 5.
        result = subprocess.run([admin_bin, "--brain", "127.0.0.1:1", "--timeout", "2s", "--token",
                                 TOKEN, "stats"], capture_output=True, text=True, timeout=60)
        check("unreachable brain: exit 5", result.returncode == 5, result.stderr)
    finally:
        brain.terminate()
        try:
            brain.wait(timeout=20)
        except subprocess.TimeoutExpired:
            brain.kill()
            brain.wait()
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        return 1
    print("PASS: ss2d-admin against a real ss2d-brain")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
