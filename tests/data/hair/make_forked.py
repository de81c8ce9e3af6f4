#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes the HairInbetween forked-lock test key (made by the project, CC0):
# one lock that forks (thesis Fig. 3-11), a stem hanging from a head line
# at the top of a 160x144 frame that splits into two tapered arms, drawn as
# one shape with one dark outline over a brown fill, as make_keys.py draws
# (whose strand(), draw() and render() this uses).
#   forked/key.0001.exr  the stem (16 px wide, 40 px long) hanging straight
#                        down, two arms of 58 and 48 px 0.5 rad either side
#   forked/key.0013.exr  the same lock swung 0.7 rad towards +x (key B)
# Run: python3 make_forked.py (needs numpy and OpenImageIO's Python module).
import math
import os

import numpy as np

from make_keys import render, strand

ROOT = (80.0, 12.0)
STEM = 40.0


def forked(angle):
    """The lock's centre points and half widths with its stem at `angle`
    (from straight down, positive towards +x) and the arms 0.5 rad either
    side of it: one shape, the union of the three."""
    n = 80
    d = np.array([math.sin(angle), math.cos(angle)])
    stem_pts = np.array([np.array(ROOT) + STEM * d * i / n for i in range(n + 1)])
    stem_hw = np.full(n + 1, 8.0)
    fork = tuple(stem_pts[-1])
    left, left_hw = strand(fork, angle + 0.5, -0.1, length=58, width=13)
    right, right_hw = strand(fork, angle - 0.5, 0.1, length=48, width=12)
    return np.concatenate([stem_pts, left, right]), np.concatenate([stem_hw, left_hw, right_hw])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    os.chdir(here)
    render([forked(0.0)], "forked/key.0001.exr")
    render([forked(0.7)], "forked/key.0013.exr")


if __name__ == "__main__":
    main()
