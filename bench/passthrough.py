#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Benchmark: `celfx in.exr -o out.exr` against `oiiotool in.exr -o out.exr`.

Both copy every layer of a 4K (3840x2160) 16-channel half-float EXR, ZIP
compressed, in the same run on the same file. Prints the median wall time of
each over --runs runs and the ratio celfx / oiiotool (lower is better; the
target is <= 1.5). Run on demand:

    python3 bench/passthrough.py --celfx build/bin/celfx [--runs 5] [--threads 2]
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

CHANNELS = "R,G,B,A,shadow.R,shadow.G,shadow.B,shadow.A,N.X,N.Y,N.Z,P.X,P.Y,P.Z,Z,mask.A"


def timed(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--oiiotool", default=shutil.which("oiiotool") or "oiiotool")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--size", default="3840x2160")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "in.exr")
        subprocess.run([args.oiiotool, "--pattern", "noise:type=uniform:min=0:max=1", args.size, "16",
                        "--chnames", CHANNELS, "-d", "half", "--compression", "zip", "-o", src], check=True)
        peers = {
            "oiiotool": [args.oiiotool, "--threads", str(args.threads), src, "--compression", "zip",
                         "-o", os.path.join(tmp, "oiio.exr")],
            "celfx": [args.celfx, "--no-progress", "--threads", str(args.threads), src, "--compression", "zip",
                      "-o", os.path.join(tmp, "celfx.exr")],
        }
        times = {name: [] for name in peers}
        for _ in range(args.runs):
            for name, cmd in peers.items():  # interleaved, so drift hits both alike
                times[name].append(timed(cmd))
        med = {name: statistics.median(t) for name, t in times.items()}
        size_mb = os.path.getsize(src) / 1e6
        print(f"passthrough of {args.size} x 16 half channels ({size_mb:.0f} MB zip), "
              f"{args.runs} runs, {args.threads} threads")
        for name in peers:
            print(f"  {name:9s} median {med[name] * 1000:8.1f} ms   (min {min(times[name]) * 1000:.1f} ms)")
        print(f"  ratio celfx / oiiotool = {med['celfx'] / med['oiiotool']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
