#!/usr/bin/env python3
"""Prints proto field declarations for the (name value) lists of a recorded
server_param / player_param / player_type message.

Used once to write proto/ss2d/brain/v1/params.proto from a transcript of a
real rcssserver (tests/data/...). Booleans are named explicitly because the
server prints them as 0/1; strings are quoted; every other value is a double.

usage: gen_param_fields.py TRANSCRIPT server_param|player_param|player_type
"""
import re
import sys

BOOLS = {
    "auto_mode", "back_passes", "coach", "coach_w_referee", "forbid_kick_off_offside",
    "free_kick_faults", "fullstate_l", "fullstate_r", "game_log_dated", "game_log_fixed",
    "game_logging", "golden_goal", "keepaway", "keepaway_log_dated", "keepaway_log_fixed",
    "keepaway_logging", "log_times", "old_coach_hear", "pen_allow_mult_kicks",
    "pen_coach_moves_players", "pen_random_winner", "penalty_shoot_outs", "profile",
    "proper_goal_kicks", "record_messages", "send_comms", "synch_mode", "synch_micro_sleep",
    "team_actuator_noise", "text_log_dated", "text_log_fixed", "text_logging", "use_offside",
    "verbose", "wind_none", "wind_random", "allow_mult_default_type",
}

def main():
    path, head = sys.argv[1], sys.argv[2]
    with open(path) as f:
        line = next(l for l in f if l.startswith("(" + head + " "))
    n = 1
    for name, value in re.findall(r"\(([a-z_0-9]+) ([^()]*)\)", line):
        if value.startswith('"'):
            kind = "string"
        elif name in BOOLS:
            kind = "bool"
        elif name == "id":
            kind = "int32"
        else:
            kind = "double"
        print(f"  {kind} {name} = {n};")
        n += 1

if __name__ == "__main__":
    main()
