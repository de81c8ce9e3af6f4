#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Benchmark: celfx's peak resident memory for ShadowCaster over a plate,
against a celfx passthrough of the same frames, at 1920x1080 and 3840x2160.

Per size: two half-float EXR frames of a character (an opaque figure on the
lower third) and two of a noisy plate; then, with `/usr/bin/time -f %M`,
  passthrough   celfx char.####.exr -o pass.####.exr
  ShadowCaster  celfx char.####.exr --fx org.celfx.ShadowCaster
                      --clip Background=plate.####.exr -o shadow.####.exr
Prints both peaks (MB), the difference, and that difference in RGBA float
frames of the size (w h 16 bytes). Issue 20's target: <= 4 frames. Run on
demand:

    python3 bench/shadow_caster_memory.py --celfx build/bin/celfx --plugin-path build/OFX/Plugins [--threads 2]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile


def peak_kb(cmd, env):
    r = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return int(r.stderr.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--plugin-path", required=True)
    ap.add_argument("--oiiotool", default=shutil.which("oiiotool") or "oiiotool")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--sizes", default="1920x1080,3840x2160")
    args = ap.parse_args()
    if not os.path.exists("/usr/bin/time"):
        sys.exit("needs /usr/bin/time (Debian package time)")
    env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path, OCIO="")
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        p = lambda name: os.path.join(tmp, name)  # noqa: E731
        for size in args.sizes.split(","):
            w, h = (int(v) for v in size.split("x"))
            x0, x1, y0, y1 = w * 2 // 5, w * 3 // 5, h // 4, h * 5 // 6
            subprocess.run([args.oiiotool, "--pattern", "constant:color=0,0,0,0", size, "4",
                            "--box:color=0.8,0.5,0.3,1:fill=1", f"{x0},{y0},{x1},{y1}", "-d", "half",
                            "--compression", "zip", "-o", p("char.0001.exr")], check=True)
            subprocess.run([args.oiiotool, "--pattern", "noise:type=uniform:min=0:max=1", size, "4",
                            "-d", "half", "--compression", "zip", "-o", p("plate.0001.exr")], check=True)
            for n in ("char", "plate"):
                shutil.copy(p(f"{n}.0001.exr"), p(f"{n}.0002.exr"))
            base = [args.celfx, "--no-progress", "--threads", str(args.threads), p("char.####.exr"), "--frames", "1-2"]
            passthrough = peak_kb(base + ["-o", p("pass.####.exr")], env)
            shadow = peak_kb(base + ["--fx", "org.celfx.ShadowCaster", "--clip", "Background=" + p("plate.####.exr"),
                                     "-o", p("shadow.####.exr")], env)
            frame_mb = w * h * 16 / 1e6
            extra = (shadow - passthrough) * 1024 / 1e6
            frames = extra / frame_mb
            worst = max(worst, frames)
            print(f"{size}, 2 half frames, {args.threads} threads: passthrough {passthrough * 1024 / 1e6:.0f} MB, "
                  f"ShadowCaster + plate {shadow * 1024 / 1e6:.0f} MB peak resident: +{extra:.0f} MB = "
                  f"{frames:.1f} RGBA float frames ({frame_mb:.1f} MB each; target <= 4)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
