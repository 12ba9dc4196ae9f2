#!/usr/bin/env python3
"""Generates the strategy-file parameter schema from the C++ Options structs.

Reads the int / double / bool / std::array members (and their comments) of
every Options struct that StrategyConfig and chain::ChainConfig are made of,
and writes
  proto/ss2d/brain/v1/strategy_params.proto   one message per struct
  service/strategy/strategy_fields.inc        SS2D_STRATEGY_FIELD(group,
      field, member) / SS2D_CHAIN_FIELD(...) lines binding each proto field
      to its C++ member (used by service/strategy/strategy_spec.cc)
so a strategy file can set any parameter by name. Run it from the repository
root after changing an Options struct:  scripts/gen_strategy_fields.py
(tests/strategy/strategy_spec_test.cc fails when the two drift apart: every
proto field must be bound and every binding must name a proto field).
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# (message, group field, config kind, C++ member prefix, header, anchors...)
# The anchors are searched in order; the struct body after the last one is
# parsed. Extra (prefix, header, anchors) parts add members of other
# structs to the same message.
GROUPS = [
    ("KickPlannerParams", "models_kick_planner", "STRATEGY", "models.kick_planner",
     "service/physics/kick_planner.h", ["class KickPlanner", "struct Options {"]),
    ("InterceptParams", "models_intercept", "STRATEGY", "models.intercept",
     "service/physics/intercept_table.h", ["class InterceptEstimator", "struct Options {"]),
    ("FormationParams", "formation", "STRATEGY", "formation",
     "service/behavior/team/dynamic_formation.h", ["struct DynamicFormationOptions {"]),
    ("StaminaParams", "stamina", "STRATEGY", "stamina",
     "service/behavior/skills/stamina_policy.h", ["struct StaminaOptions {"]),
    ("KickParams", "kick", "STRATEGY", "kick",
     "service/behavior/skills/kick_executor.h", ["struct KickExecutorOptions {"]),
    ("DribbleParams", "dribble", "STRATEGY", "dribble",
     "service/behavior/skills/dribble_executor.h", ["struct DribbleExecutorOptions {"]),
    ("HoldParams", "hold", "STRATEGY", "hold",
     "service/behavior/skills/hold_ball.h", ["struct HoldBallOptions {"]),
    ("TackleParams", "tackle", "STRATEGY", "tackle",
     "service/behavior/skills/tackle_decision.h", ["struct TackleOptions {"]),
    ("ViewParams", "view", "STRATEGY", "view",
     "service/behavior/skills/view_control.h", ["struct ViewOptions {"]),
    ("SayParams", "say", "STRATEGY", "say",
     "service/behavior/skills/say_policy.h", ["struct SayOptions {"]),
    ("GoalieParams", "goalie", "STRATEGY", "goalie",
     "service/behavior/team/goalie.h", ["struct GoalieOptions {"]),
    ("SetPlayParams", "set_play", "STRATEGY", "set_play",
     "service/behavior/team/set_play.h", ["struct SetPlayOptions {"]),
    ("SupportParams", "support", "STRATEGY", "support",
     "service/behavior/team/off_ball_movement.h", ["struct SupportOptions {"]),
    ("MarkingParams", "marking", "STRATEGY", "marking",
     "service/behavior/team/defensive_assigner.h", ["struct ProximityAssignerOptions {"]),
    ("PressParams", "press", "STRATEGY", "press",
     "service/behavior/team/press_policy.h", ["struct PressOptions {"]),
    ("RulesParams", "rules", "STRATEGY", "rules",
     "service/behavior/team/rule_based_planner.h", ["struct RuleBasedPlannerOptions {"]),
    ("TeamParams", "team", "STRATEGY", "",
     "service/behavior/strategy_config.h", ["struct StrategyConfig {"]),
    ("LookFirstParams", "look_first", "STRATEGY", "look_first",
     "service/behavior/skills/look_first.h", ["struct LookFirstOptions {"]),
    ("ShootGeneratorParams", "shoot", "CHAIN", "shoot",
     "service/chain/shoot_generator.h", ["class ShootGenerator", "struct Options {"]),
    ("PassGeneratorParams", "pass", "CHAIN", "pass",
     "service/chain/pass_generator.h", ["class PassGenerator", "struct Options {"]),
    ("CrossGeneratorParams", "cross", "CHAIN", "cross",
     "service/chain/cross_generator.h", ["class CrossGenerator", "struct Options {"]),
    ("DribbleGeneratorParams", "dribble", "CHAIN", "dribble",
     "service/chain/dribble_generator.h", ["class DribbleGenerator", "struct Options {"]),
    ("ClearGeneratorParams", "clear", "CHAIN", "clear",
     "service/chain/clear_generator.h", ["class ClearGenerator", "struct Options {"]),
    ("HoldGeneratorParams", "hold", "CHAIN", "hold",
     "service/chain/hold_generator.h", ["class HoldGenerator", "struct Options {"]),
    ("EvaluatorParams", "evaluator", "CHAIN", "evaluator",
     "service/chain/field_evaluator.h", ["class DefaultFieldEvaluator", "struct Options {"]),
    ("OpponentParams", "opponents", "CHAIN", "opponents",
     "service/chain/predict_state.h", ["class SimpleOpponentPredictor", "struct Options {"]),
    ("SearchParams", "search", "CHAIN", "search.limits",
     "service/chain/action_chain_search.h", ["struct SearchLimits {"]),
]
# Members of other structs appended to a group's message.
EXTRA = {
    "SearchParams": [("search", "service/chain/action_chain_search.h",
                      ["class ActionChainSearch", "struct Options {"])],
}
# Enum members, written by hand in strategy_spec.cc: proto gets a string.
ENUMS = {("OpponentParams", "mode"): 'one of "stay" (agent2d: opponents never move), "toward_ball"'}

MEMBER = re.compile(r"^\s*(int|double|bool)\s+(\w+)\s*(?:=\s*[^;]+|\{[^;]*\})?;")
ARRAY = re.compile(r"^\s*std::array<(int|double),\s*(\d+)>\s+(\w+)\s*(?:=\s*\{[^;]*\}|\{[^;]*\})?;")
ENUM_MEMBER = re.compile(r"^\s*(\w+)\s+(\w+)\s*=\s*\w+::\w+;")
PROTO_TYPE = {"int": "int32", "double": "double", "bool": "bool"}


def struct_body(header, anchors):
    text = (ROOT / header).read_text()
    pos = 0
    for anchor in anchors:
        pos = text.index(anchor, pos)
    start = text.index("{", pos)
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                return text[start + 1:i]
    raise ValueError(f"{header}: unterminated struct after {anchors}")


def members(header, anchors, message):
    """(kind, type, name, size, comment lines) of the struct's top-level members."""
    out = []
    comment = []
    depth = 0
    for line in struct_body(header, anchors).splitlines():
        stripped = line.strip()
        if depth == 0 and stripped.startswith("//"):
            comment.append(stripped[2:].strip())
            continue
        opening = depth
        depth += line.count("{") - line.count("}")
        if opening != 0:
            continue
        m = MEMBER.match(line)
        a = ARRAY.match(line)
        e = ENUM_MEMBER.match(line)
        trailing = line.split("//", 1)[1].strip() if "//" in line else ""
        if trailing:
            comment.append(trailing)
        if m:
            out.append(("scalar", m.group(1), m.group(2), 0, comment))
        elif a:
            out.append(("array", a.group(1), a.group(3), int(a.group(2)), comment))
        elif e and (message, e.group(2)) in ENUMS:
            out.append(("enum", "string", e.group(2), 0, comment + [ENUMS[(message, e.group(2))]]))
        comment = []
    return out


def main():
    proto = [
        "// Generated by scripts/gen_strategy_fields.py from the C++ Options structs",
        "// that StrategyConfig and ChainConfig are made of; do not edit. Each field",
        "// is the C++ member of the same name (units and provenance in its comment);",
        "// an unset field keeps the base strategy's value. Field numbers follow the",
        "// structs' order and may change when a struct changes: strategy files use",
        "// the text format, which names fields, so only names are stable.",
        'syntax = "proto3";',
        "",
        "package ss2d.brain.v1;",
        "",
    ]
    inc = ["// Generated by scripts/gen_strategy_fields.py; do not edit.",
           "// SS2D_<KIND>_FIELD(group, field, member): the proto field `group.field`",
           "// (strategy_params.proto) is the C++ member `member` of StrategyConfig",
           "// (KIND STRATEGY) or chain::ChainConfig (KIND CHAIN)."]
    containers = {"STRATEGY": [], "CHAIN": []}
    for message, group, kind, prefix, header, anchors in GROUPS:
        parts = [(prefix, header, anchors)] + EXTRA.get(message, [])
        fields = []
        for part_prefix, part_header, part_anchors in parts:
            for m in members(part_header, part_anchors, message):
                fields.append((part_prefix, part_header) + m)
        if not fields:
            sys.exit(f"no members found for {message} in {header}")
        proto.append(f"// {header}")
        proto.append(f"message {message} {{")
        for number, (part_prefix, part_header, mkind, ctype, name, size, comment) in enumerate(fields, 1):
            for c in comment:
                proto.append(f"  // {c}" if c else "  //")
            if mkind == "array":
                proto.append(f"  // Exactly {size} values.")
                proto.append(f"  repeated {PROTO_TYPE[ctype]} {name} = {number};")
            else:
                ptype = PROTO_TYPE.get(ctype, ctype)
                proto.append(f"  optional {ptype} {name} = {number};")
            if mkind != "enum":
                member = f"{part_prefix}.{name}" if part_prefix else name
                inc.append(f"SS2D_{kind}_FIELD({group}, {name}, {member})")
        proto.append("}")
        proto.append("")
        containers[kind].append((message, group))
    for kind, name, doc in (("STRATEGY", "StrategyParams", "StrategyConfig (service/behavior/strategy_config.h)"),
                            ("CHAIN", "ChainParams", "chain::ChainConfig (service/chain/chain_config.h)")):
        proto.append(f"// {doc}")
        proto.append(f"message {name} {{")
        for number, (message, group) in enumerate(containers[kind], 1):
            proto.append(f"  {message} {group} = {number};")
        proto.append("}")
        proto.append("")
    (ROOT / "proto/ss2d/brain/v1/strategy_params.proto").write_text("\n".join(proto).rstrip() + "\n")
    (ROOT / "service/strategy/strategy_fields.inc").write_text("\n".join(inc) + "\n")
    print(f"{sum(1 for l in inc if l.startswith('SS2D_'))} bound fields")


if __name__ == "__main__":
    main()
