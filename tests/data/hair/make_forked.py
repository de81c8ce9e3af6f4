#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes the HairInbetween forked-lock test key (made by the project, CC0):
# one lock that forks (thesis Fig. 3-11), a stem hanging from a head line
# at the top of a 160x144 frame that splits into two tapered arms, drawn as
# one shape with one dark outline over a brown fill, as make_keys.py draws
# (whose strand(), draw() and render() this uses).
#   forked/key.0001.exr  the stem (16 px wide, 40 px long) and two arms of
#                        58 and 48 px, 0.5 rad either side of straight down
# Run: python3 make_forked.py (needs numpy and OpenImageIO's Python module).
import math
import os

import numpy as np

from make_keys import render, strand

ROOT = (80.0, 12.0)
STEM = 40.0


def main():
    n = 80
    stem_pts = np.array([[ROOT[0], ROOT[1] + STEM * i / n] for i in range(n + 1)])
    stem_hw = np.full(n + 1, 8.0)
    fork = tuple(stem_pts[-1])
    left, left_hw = strand(fork, 0.5, -0.1, length=58, width=13)
    right, right_hw = strand(fork, -0.5, 0.1, length=48, width=12)
    # One shape: the union of the three, one outline round it.
    pts = np.concatenate([stem_pts, left, right])
    hw = np.concatenate([stem_hw, left_hw, right_hw])
    here = os.path.dirname(os.path.abspath(__file__))
    os.chdir(here)
    render([(pts, hw)], "forked/key.0001.exr")


if __name__ == "__main__":
    main()
