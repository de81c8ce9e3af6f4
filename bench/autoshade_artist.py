#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""AutoShade against an artist's own cel shade of the same drawing (issue 18).

For each view of the Morevna head (1920x1080, lines + flats registered with
the artist's shade mask), runs the node through `celfx` and compares its
shade matte (shade.A >= 0.5) with the artist's mask (>= 128) inside the
character (flats alpha >= 0.5). Prints, per view:

  IoU      intersection over union of the two shade areas in the character
  chance   the IoU a random matte of AutoShade's area would score against
           the artist's (independent masks: E|A&B| = pq n, IoU = pq / (p + q - pq))
  area     AutoShade's shade area / the artist's (target: 0.7 .. 1.3)

Views:
  front    tests/data/lineart/morevna_saha_head0 (in the repository), lit from
           the front as the artist lit it: lightDirection=0,0.3,1, all else default
  front*   the same with the defaults (upper-left key light), for reference:
           not the artist's lighting
  3/4      ../shared/data/lineart/morevna_saha_head45 with its artist mask
           head45_artist_shade_mask.png, defaults (upper-left key light); the
           mask is kept out of the repository: skipped, saying so, where absent

Run on demand (a few seconds a view):

    python3 bench/autoshade_artist.py --celfx build/bin/celfx --plugin-path build/OFX/Plugins [-- name=value ...]

Values after `--` are given to every view's node (e.g. surfaces=Colour regions).
Needs Python's OpenImageIO and numpy (scripts/install-deps.sh).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

try:
    import OpenImageIO as oiio
except ImportError:
    sys.exit("autoshade_artist: needs Python's OpenImageIO (python3-openimageio; scripts/install-deps.sh)")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "data", "lineart")

HEAD0 = os.path.join(ROOT, "tests", "data", "lineart", "morevna_saha_head0")
VIEWS = [
    ("front", HEAD0, "head0_flats.png", "head0_lines_only.png", "head0_artist_shade_mask.png",
     ["lightDirection=0,0.3,1"]),
    ("front*", HEAD0, "head0_flats.png", "head0_lines_only.png", "head0_artist_shade_mask.png", []),
    ("3/4", os.path.join(SHARED, "morevna_saha_head45"),
     "head45_flats.png", "head45_lines_only.png", "head45_artist_shade_mask.png", []),
]


def channel(path, name=None, index=None):
    """One channel of an image file as a 2D float array (rows top-down as stored)."""
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise RuntimeError(f"cannot open {path}: {oiio.geterror()}")
    spec = inp.spec()
    c = list(spec.channelnames).index(name) if name is not None else index
    px = inp.read_image(c, c + 1, oiio.FLOAT)
    inp.close()
    return np.asarray(px, dtype=np.float64).reshape(spec.height, spec.width)


def measure(shade, artist, inside):
    a, b = shade & inside, artist & inside
    n = inside.sum()
    p, q = a.sum() / n, b.sum() / n
    union = (a | b).sum()
    iou = (a & b).sum() / union if union else 1.0
    chance = p * q / (p + q - p * q) if p + q > 0 else 0.0
    return iou, chance, (a.sum() / b.sum() if b.sum() else float("inf")), p, q


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--plugin-path", required=True)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--keep", help="folder to keep each view's output EXR in")
    ap.add_argument("params", nargs="*", help="name=value for every view's node (after --)")
    args = ap.parse_args()
    env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)
    env.pop("OCIO", None)
    print(f"{'view':6} {'IoU':>6} {'chance':>7} {'area':>6}   shade/character: AutoShade, artist   params")
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for name, folder, flats, lines, mask, params in VIEWS:
            mask_path = os.path.join(folder, mask)
            if not os.path.exists(mask_path):
                print(f"{name:6} skipped: no artist mask {mask_path} (kept out of the repository)")
                continue
            out = os.path.join(args.keep or tmp, name.replace("/", "_") + ".exr")
            cmd = [args.celfx, "--no-progress", "--threads", str(args.threads), os.path.join(folder, flats),
                   "--fx", "org.celfx.AutoShade", *params, *args.params, "--clip",
                   "Lines=" + os.path.join(folder, lines), "-o", out]
            run = subprocess.run(cmd, env=env, capture_output=True, text=True)
            if run.returncode != 0:
                print(f"{name:6} FAILED: celfx exited {run.returncode}: {run.stderr.strip()}")
                failed = True
                continue
            inside = channel(os.path.join(folder, flats), "A") >= 0.5
            artist = channel(mask_path, index=0) >= 0.5
            shade = channel(out, "shade.A") >= 0.5
            iou, chance, area, p, q = measure(shade, artist, inside)
            print(f"{name:6} {iou:6.3f} {chance:7.3f} {area:6.2f}   {p:.3f}, {q:.3f}   {' '.join(params + args.params)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
