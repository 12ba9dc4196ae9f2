#!/usr/bin/env python3
"""Field position, possession and shots of our side (left) from rcssserver .rcg logs.

Usage: scripts/rcg_stats.py RUN_DIR...      (a scripts/run_eval.sh OUT: m01/, m02/, ...)
       scripts/rcg_stats.py FILE.rcg...

One line per argument, summed over its finished matches (incomplete.rcg is skipped):
  goals          for-against, and against per match
  att / def      share of the play_on cycles with the ball in their / our third
                 (|x| > 17.5 m)
  poss/match     our possessions: runs of our kicks in play_on until their kick
                 (a step in which both sides kicked does not end one)
  kicks/poss     our kicks per possession
  reach-att      share of our possessions in which the ball got into their third
  shots          balls of either side heading into the goal mouth (|y| < 7.01 at
                 the goal line, projected with ball_decay 0.94) at > 1 m/cycle
  passes         per match, each side's completed passes (a kick followed, in
                 play_on, by the next kick being a teammate's), how many of
                 them were received in the opponents' third and their mean
                 length (kicker's to receiver's position)
  tackles        per match and third (where the ball was), our tackles that
                 reached the ball (the player's TACKLE flag without
                 TACKLE_FAULT; before session 20: the ball's velocity changed
                 beyond its decay, which a kick of theirs in the same step
                 also did), by who
                 touched it next (a kick or tackle in a later cycle) or
                 whether a restart came first
  corner         per match and side, the possessions with a kick in the by-line
                 corner zone of the goal attacked (x > 30, |y| > 15), the share of
                 them with a later kick in the middle of the penalty area
                 (x > 36, |y| < 15), with a shot, and the goals scored in them;
                 then how the ball came into the corner: a pass (the kick
                 before was a teammate's), a dribble (the kicker's own) or
                 the possession's first kick
  support        per match and side, the play_on steps in which one player
                 alone kicked with the ball in the third he attacks (x > 17.5
                 toward that goal), and per such kick his teammates (not the
                 goalie) within 15 m of him, those with no opponent within
                 3 m ("free"), and his teammates / their players in the
                 penalty area he attacks (session 24: 0.27 of ours within
                 15 m, helios-base 1.18)
  final 30 m     play_on cycles a match with the ball within 30 m of the goal
                 attacked by the side that kicked it last, 15-30 m / within 15 m
                 of the goal line, wide / in front (|y| < 20.16, the penalty
                 area's width)
  kick duels     per match and third, the play_on steps in which players of
                 both sides kicked (the server adds the kicks up), and who
                 won each run of them: the side that touched the ball next
                 alone, or a restart. Before session 20 this script counted
                 such a step as our possession lost to a "steal" (their kick
                 is read after ours), which made the "steal clear" figures of
                 earlier sessions (16-26 a match) mostly duels; possessions
                 per match fell from 54-60 to 33-37 with the fix.

When a match directory holds a world trace (WORLD_TRACE=1: m01/trace/*.jsonl), the
line after it counts how our possessions ended: the opponent's first kick or tackle
after ours came with the ball at one of our players' feet ("steal", within 1.1 m the
cycle before), as a free ball, or after a duel ("duel"), by the on-ball intent of our
last kicker ("tackle" when our last touch was a tackle; before session 19 this script read the move count
where the tackle count is, so tackles were not touches and the figures of earlier
sessions leave them out).
"""
import collections
import glob
import json
import math
import os
import re
import sys

PLAYER = re.compile(
    r'\(\((l|r) (\d+)\) (\d+) (0x[0-9a-f]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)'
    r'[^()]*(?:\([^()]*\)\s*)*?\(c (\d+) (?:\d+ ){7}(\d+)')
BALL = re.compile(r'\(\(b\) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)')
THIRD = 17.5
GOAL_X = 52.5
# The attacking side's by-line corner zones and the middle of the penalty
# area in front of that goal (metres, toward the attacked goal).
CORNER_X = 30.0
CORNER_ABS_Y = 15.0
BOX_X = 36.0
GOAL_HALF = 7.01
# The last 30 m before the goal attacked, split at 15 m from its line and at
# the penalty area's width.
FINAL_X = 30.0
NEAR_X = 15.0
BOX_HALF_WIDTH = 20.16
DECAY = 0.94


def shot_side(bx, by, vx, vy):
    """'us' / 'them' when the ball is heading into their / our goal mouth."""
    if abs(vx) <= 1.0:
        return None
    x, y = bx, by
    for _ in range(50):
        x += vx
        y += vy
        vx *= DECAY
        vy *= DECAY
        if abs(x) > GOAL_X:
            if abs(y) >= GOAL_HALF:
                return None
            return 'us' if x > 0 else 'them'
    return None


def load_intents(match_dir):
    intents = {}
    for path in glob.glob(os.path.join(match_dir, 'trace', '*.jsonl')):
        with open(path) as f:
            for line in f:
                try:
                    j = json.loads(line)
                except ValueError:
                    continue  # a line cut at the end of the match
                intent = j.get('decision', {}).get('intent', '')
                if intent.startswith('on_ball'):
                    intents[(j['cycle'], j['unum'])] = intent
    return intents


def support_at_kick(kicker, pos, s):
    """The kicker's support when he kicks in the third he attacks."""
    side = kicker[0]
    sign = 1.0 if side == 'l' else -1.0
    kx, ky = pos[kicker]
    if kx * sign <= THIRD:
        return
    s['sup_kicks_' + side] += 1
    for key, (x, y) in pos.items():
        in_box = x * sign > GOAL_X - 16.5 and abs(y) < BOX_HALF_WIDTH
        if key[0] != side:
            s['sup_their_box_' + side] += in_box
            continue
        if key == kicker or key[1] == 1:
            continue
        s['sup_box_' + side] += in_box
        if math.dist((x, y), (kx, ky)) > 15.0:
            continue
        s['sup_near_' + side] += 1
        nearest = min((math.dist((x, y), q) for k, q in pos.items() if k[0] != side), default=99.0)
        s['sup_free_' + side] += nearest > 3.0


def match_stats(rcg, intents, s):
    prev = {}
    mode = ''
    # [side, kicks, reached their third, corner, then box, then shot, how the
    # ball came into the corner: 'pass', 'dribble' or 'start']
    cur = None

    def end_possession():
        if cur and cur[3]:
            s['corner_' + cur[0]] += 1
            s['corner_box_' + cur[0]] += cur[4]
            s['corner_shot_' + cur[0]] += cur[5]
            s['corner_%s_%s' % (cur[6], cur[0])] += 1
    in_shot = None
    last_ours = None
    prev_pos = {}
    prev_ball = None
    last_kick = None  # (side, unum, x, y) of the last kick in play_on
    tackle = None  # (third, cycle) of our last successful tackle, until the next touch
    duel = None  # the third of an undecided duel (both sides kicked in one step)
    with open(rcg, errors='ignore') as f:
        for line in f:
            if line.startswith('(playmode'):
                mode = line.split()[2].rstrip(')')
                last_kick = None
                if duel is not None:
                    s['duel_%s_restart' % duel] += 1
                    duel = None
                if tackle:
                    s['tackle_%s_restart' % tackle[0]] += 1
                    tackle = None
                if mode == 'goal_l':
                    s['gf'] += 1
                elif mode == 'goal_r':
                    s['ga'] += 1
                if mode in ('goal_l', 'goal_r') and cur and cur[0] == mode[-1] and cur[3]:
                    s['corner_goal_' + cur[0]] += 1
                    s['corner_goal_%s_%s' % (cur[6], cur[0])] += 1
                continue
            if not line.startswith('(show'):
                continue
            b = BALL.search(line)
            if not b:
                continue
            bx, by, vx, vy = map(float, b.groups())
            play_on = mode == 'play_on'
            if play_on:
                s['cycles'] += 1
                s['att'] += bx > THIRD
                s['def'] += bx < -THIRD
                side = shot_side(bx, by, vx, vy)
                if side and side != in_shot:
                    s['shots_' + side] += 1
                    if cur and cur[0] == ('l' if side == 'us' else 'r'):
                        cur[5] = True
                in_shot = side
            if cur and cur[0] == 'l' and bx > THIRD:
                cur[2] = True
            cycle = int(line.split()[1])
            touch_sides = []
            pos = {}
            rows = []
            for m in PLAYER.finditer(line):
                key = (m.group(1), int(m.group(2)))
                # (c kick dash turn catch move turn_neck change_view say
                # tackle ...): groups 9 and 10 are the kick and tackle counts
                # (the kick count counts kicks that reached the ball only).
                kicks, tackles = int(m.group(9)), int(m.group(10))
                pos[key] = (float(m.group(5)), float(m.group(6)))
                kicked = key in prev and kicks > prev[key][0]
                acted = key in prev and (kicked or tackles > prev[key][1])
                prev[key] = (kicks, tackles)
                # The player's state flags: TACKLE (0x1000) without
                # TACKLE_FAULT (0x2000) is a tackle that reached the ball.
                state = int(m.group(4), 16)
                tackled = acted and not kicked and state & 0x1000 and not state & 0x2000
                rows.append((key, kicked, acted, bool(tackled)))
            third = 'att' if bx > THIRD else 'def' if bx < -THIRD else 'mid'
            # Both sides kicked in this step: the server adds the two kicks
            # up, so neither side lost the ball here; the duel is decided by
            # the next cycle in which one side alone touches it.
            kick_sides = {key[0] for key, kicked, _, _ in rows if kicked}
            duel_now = play_on and len(kick_sides) == 2
            if duel_now:
                s['duel_%s' % third] += 1
                if duel is None:
                    duel = third
            elif play_on and duel is not None and kick_sides:
                s['duel_%s_%s' % (duel, 'ours' if 'l' in kick_sides else 'theirs')] += 1
            kickers = [key for key, kicked, _, _ in rows if kicked]
            if play_on and len(kickers) == 1:
                support_at_kick(kickers[0], pos, s)
            for key, kicked, acted, tackled in rows:
                if not play_on or duel_now:
                    continue
                if acted:
                    won = tackled and key[0] == 'l'
                    if won and tackle is None:
                        tx = prev_ball[0] if prev_ball else bx
                        tackle = ('att' if tx > THIRD else 'def' if tx < -THIRD else 'mid', cycle)
                    elif tackle and cycle > tackle[1]:
                        touch_sides.append(key[0])
                if kicked and (cur is None or cur[0] != key[0]):
                    if cur and cur[0] == 'l':
                        s['poss'] += 1
                        s['poss_kicks'] += cur[1]
                        s['poss_att'] += cur[2]
                    end_possession()
                    cur = [key[0], 0, bx > THIRD, False, False, False, None]
                if kicked:
                    cur[1] += 1
                    kx, ky = pos[key]
                    ax = kx if key[0] == 'l' else -kx  # toward the kicker's attack
                    if ax > CORNER_X and abs(ky) > CORNER_ABS_Y:
                        if not cur[3]:
                            cur[6] = ('start' if cur[1] == 1 else 'dribble'
                                      if last_kick and last_kick[:2] == key else 'pass')
                        cur[3] = True
                    elif cur[3] and ax > BOX_X and abs(ky) < CORNER_ABS_Y:
                        cur[4] = True
                    if last_kick and last_kick[0] == key[0] and last_kick[1] != key[1]:
                        side = 'us' if key[0] == 'l' else 'them'
                        s['pass_' + side] += 1
                        s['pass_len_' + side] += math.dist(last_kick[2:], (kx, ky))
                        s['pass_att_' + side] += (kx > THIRD) if key[0] == 'l' else (kx < -THIRD)
                    last_kick = (key[0], key[1], kx, ky)
                if not acted:
                    continue
                if not kicked and last_kick and last_kick[0] != key[0]:
                    last_kick = None  # their tackle between two of our kicks
                if key[0] == 'l':
                    last_ours = (int(line.split()[1]), key[1], kicked)
                elif last_ours is not None:
                    near = min((math.dist(prev_ball, p) for k, p in prev_pos.items() if k[0] == 'l'),
                               default=99.0) if prev_ball else 99.0
                    how = 'duel' if duel is not None else 'steal' if near < 1.1 else 'free'
                    intent = '?' if last_ours[2] else 'tackle'
                    for c in range(last_ours[0] - 1, last_ours[0] - 4, -1):
                        if (c, last_ours[1]) in intents:
                            intent = intents[(c, last_ours[1])]
                            break
                    s['loss'][(how, intent)] += 1
                    last_ours = None
            if play_on and cur:
                # The ball within FINAL_X of the goal the last kicker attacks.
                ax = bx if cur[0] == 'l' else -bx
                if ax >= GOAL_X - FINAL_X:
                    s['final_%s_%s_%s' % ('near' if ax >= GOAL_X - NEAR_X else 'far',
                                          'front' if abs(by) < BOX_HALF_WIDTH else 'wide',
                                          cur[0])] += 1
            if play_on and not duel_now and kick_sides:
                duel = None
            if tackle and touch_sides:
                s['tackle_%s_%s' % (tackle[0], 'ours' if touch_sides[0] == 'l' else 'theirs')] += 1
                tackle = None
            prev_pos = pos
            prev_ball = (bx, by)
    end_possession()


def run(arg):
    if os.path.isdir(arg):
        rcgs = [r for r in sorted(glob.glob(os.path.join(arg, 'm*', '*.rcg')))
                if not r.endswith('incomplete.rcg')]
        if not rcgs:
            rcgs = [r for r in glob.glob(os.path.join(arg, '*.rcg'))
                    if not r.endswith('incomplete.rcg')]
    else:
        rcgs = [arg]
    s = collections.Counter()
    s['loss'] = collections.Counter()
    traced = False
    for rcg in rcgs:
        intents = load_intents(os.path.dirname(rcg))
        traced = traced or bool(intents)
        match_stats(rcg, intents, s)
    n = max(len(rcgs), 1)
    print('%-24s %2d matches  goals %d-%d (%.2f against)  att %.1f%% def %.1f%%  '
          'poss/match %.0f kicks/poss %.2f reach-att %.1f%%  shots us %.1f them %.1f /match' % (
              os.path.basename(arg.rstrip('/')), len(rcgs), s['gf'], s['ga'], s['ga'] / n,
              100 * s['att'] / max(s['cycles'], 1), 100 * s['def'] / max(s['cycles'], 1),
              s['poss'] / n, s['poss_kicks'] / max(s['poss'], 1),
              100 * s['poss_att'] / max(s['poss'], 1), s['shots_us'] / n, s['shots_them'] / n))
    print('  passes/match us %.1f (%.1f in their third, %.1f m) them %.1f (%.1f in our third, %.1f m)' % (
        s['pass_us'] / n, s['pass_att_us'] / n, s['pass_len_us'] / max(s['pass_us'], 1),
        s['pass_them'] / n, s['pass_att_them'] / n, s['pass_len_them'] / max(s['pass_them'], 1)))
    print('  our won tackles/match (next touch ours / theirs / a restart): ' + ', '.join(
        '%s %.1f / %.1f / %.1f' % (third, s['tackle_%s_ours' % third] / n,
                                   s['tackle_%s_theirs' % third] / n,
                                   s['tackle_%s_restart' % third] / n)
        for third in ('def', 'mid', 'att')))
    print('  kick duels/match (steps in which both sides kicked; won by ours / theirs / a restart): ' +
          ', '.join('%s %.1f (%.1f / %.1f / %.1f)' % (
              third, s['duel_%s' % third] / n, s['duel_%s_ours' % third] / n,
              s['duel_%s_theirs' % third] / n, s['duel_%s_restart' % third] / n)
              for third in ('def', 'mid', 'att')))
    print('  possessions with a kick in the by-line corner (x > 30, |y| > 15 toward the goal '
          'attacked)/match, then a kick at x > 36, |y| < 15 / a shot / goals: us %.1f (%.0f%% / %.0f%% / %d) '
          'them %.1f (%.0f%% / %.0f%% / %d)' % tuple(
              v for side in 'lr' for v in (
                  s['corner_' + side] / n,
                  100 * s['corner_box_' + side] / max(s['corner_' + side], 1),
                  100 * s['corner_shot_' + side] / max(s['corner_' + side], 1),
                  s['corner_goal_' + side])))
    print('  ... the ball came into that corner by a pass / a dribble / in the kick that won it '
          '(goals): us ' + ' / '.join('%.1f (%d)' % (s['corner_%s_l' % k] / n, s['corner_goal_%s_l' % k])
                                      for k in ('pass', 'dribble', 'start')) +
          ', them ' + ' / '.join('%.1f (%d)' % (s['corner_%s_r' % k] / n, s['corner_goal_%s_r' % k])
                                 for k in ('pass', 'dribble', 'start')))
    print('  support at kicks in the attacked third (x > 17.5), kicks/match, then per kick the '
          "kicker's teammates within 15 m (free: no opponent within 3 m), teammates / opponents in "
          'the penalty area attacked: ' + ', '.join(
              '%s %.0f, %.2f (%.2f), %.2f / %.2f' % (
                  name, s['sup_kicks_' + side] / n,
                  s['sup_near_' + side] / max(s['sup_kicks_' + side], 1),
                  s['sup_free_' + side] / max(s['sup_kicks_' + side], 1),
                  s['sup_box_' + side] / max(s['sup_kicks_' + side], 1),
                  s['sup_their_box_' + side] / max(s['sup_kicks_' + side], 1))
              for name, side in (('us', 'l'), ('them', 'r'))))
    print('  the ball after our / their kick within 30 m of the goal attacked, cycles/match: '
          '15-30 m wide %.0f / %.0f, in front %.0f / %.0f; within 15 m wide %.0f / %.0f, '
          'in front %.0f / %.0f' % tuple(
              s['final_%s_%s_%s' % (band, zone, side)] / n
              for band in ('far', 'near') for zone in ('wide', 'front') for side in 'lr'))
    if traced:
        losses = sorted(s['loss'].items(), key=lambda kv: -kv[1])
        print('  possessions lost per match: ' + ', '.join(
            '%s %s %.1f' % (how, intent.replace('on_ball_', ''), v / n)
            for (how, intent), v in losses[:8]))


def main(argv):
    if len(argv) < 2 or argv[1] in ('-h', '--help'):
        print(__doc__.strip())
        return 0 if len(argv) >= 2 else 2
    for arg in argv[1:]:
        run(arg)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
