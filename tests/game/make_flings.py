#!/usr/bin/env python3
"""Writes the input script of a jelly game recording to stdout: 0.5 s settling on the start
platform, then for each pull (PULL_X PULL_Y, m, from the jelly's centre back and down) a press on
the jelly, the pull over 10 frames, the release and 2 s of flight and landing (2.5 s after the
last). The jelly's centre at each press is the one the game reaches with the pulls before: the
committed recordings were checked to land (tests/game/game_test.cpp). The recording itself
(hexadecimal floats and the end line with the final state's hash) is made by replaying the
script while recording:

    tests/game/make_flings.py 0.3 0.4 > /tmp/fling.script
    build/bin/ressort-jelly-game --no-render --replay /tmp/fling.script \\
        --record tests/game/fling_landing.rec
    tests/game/make_flings.py 0.3 0.4 0.4 0.35 0.3 0.4 0.3 0.3 > /tmp/full.script
    build/bin/ressort-jelly-game --no-render --replay /tmp/full.script \\
        --record tests/game/full_run.rec
"""
import sys

pulls = [float(a) for a in sys.argv[1:]] or [0.3, 0.4]
frame = "frame 0x1.1111111111111p-6"  # 1/60 s exactly as the game writes it
# Where the jelly rests before each fling, seen from +z (m): on the start, the rising platform,
# the one behind the curtain and the sliding one.
centres = [(0.0, 0.25), (1.615, 0.5), (3.294, 0.35), (4.735, 0.6)]
lines = ["ressort-jelly-game-input 1"]
lines += [frame] * 30
for k in range(len(pulls) // 2):
    pull_x, pull_y = pulls[2 * k], pulls[2 * k + 1]
    x, y = centres[k]
    lines.append(f"press {x} {y} 5 0 0 -1")
    for step in range(1, 11):
        lines.append(f"drag {x - pull_x * step / 10} {y - pull_y * step / 10} 5 0 0 -1")
        lines.append(frame)
    lines.append("release")
    lines += [frame] * (150 if 2 * k + 2 == len(pulls) else 110)
print("\n".join(lines))
