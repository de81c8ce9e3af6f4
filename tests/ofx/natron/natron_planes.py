#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Multi-plane in a real Natron 2.5 (docs/multiplane.md), one check per run.

  shadow      natron-render --plugin org.celfx.ShadowCaster --write-layer shadow:
              Natron asks the node for its `shadow` plane; the pixels must be
              celfx's `shadow` layer of the same input.
  read-layer  a node reading a named layer of a multi-layer EXR through a Read
              node: the adapter test probe (tests/ofx/adapter/probe.h) outputs
              Source's `Lines` layer on its rgba layer when the host offers
              it; Natron's output must be that layer, not the RGBA.

Inputs go through celfx (to linear EXR) and a Natron Read -> Write round trip
first, so both hosts feed the node the same pixels (as run_golden.py's natron
mode does). Exits 77 (CTest: skipped) when natron-render is absent.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

SKIP = 77


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "golden"))
from run_golden import run_natron  # noqa: E402  (Natron's teardown race, handled once)


def run(cmd, env=None):
    print("$", " ".join(cmd), flush=True)
    if os.path.basename(cmd[0]) == "natron-render":
        if not run_natron(cmd, env)[0]:
            raise RuntimeError(f"Natron failed: {' '.join(cmd)}")
        return None
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise RuntimeError(f"exit {r.returncode}: {cmd[0]}")
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("check", choices=["shadow", "read-layer"])
    ap.add_argument("--natron", required=True)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--idiff", required=True)
    ap.add_argument("--plugin-path", required=True)  # the real bundles
    ap.add_argument("--test-bundle", required=True)  # CelfxAdapterTest.ofx.bundle
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if args.natron == "sanitized-build":
        print("SKIP: a sanitized build's bundles cannot load into an uninstrumented Natron")
        return SKIP
    render = os.path.join(args.natron, "natron-render")
    if not os.access(render, os.X_OK):
        print(f"SKIP: no natron-render in {args.natron}")
        return SKIP
    if not shutil.which("oiiotool"):
        print("SKIP: no oiiotool")
        return SKIP
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    out = lambda name: os.path.join(args.out, name)  # noqa: E731
    cel_env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path, OCIO="")

    run([args.celfx, "--no-progress", os.path.join(args.data, "characters/tux_small/walk-0.png"), "-o", out("in.exr")],
        cel_env)
    run([render, out("in.exr"), out("in.natron_read.exr")])
    src = out("in.natron_read.exr")

    if args.check == "shadow":
        nat_env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)
        run([render, "--plugin", "org.celfx.ShadowCaster", "--write-layer", "shadow", src, out("natron.exr")], nat_env)
        run([args.celfx, "--no-progress", "--node-type", "float", src, "--fx", "org.celfx.ShadowCaster", "-o",
             out("celfx.exr")], cel_env)
        run(["oiiotool", out("celfx.exr"), "--ch", "shadow.R,shadow.G,shadow.B,shadow.A", "--chnames", "R,G,B,A",
             "-o", out("expected.exr")])
    else:
        # Only the probe's bundle on Natron's path (the test plugin folder
        # also holds plugins that misbehave on purpose).
        os.makedirs(out("plugins"))
        os.symlink(args.test_bundle, os.path.join(out("plugins"), os.path.basename(args.test_bundle)))
        nat_env = dict(os.environ, OFX_PLUGIN_PATH=out("plugins"))
        run(["oiiotool", src, "--dup", "--mulc", "0.5", "--addc", "0.125", "--chnames",
             "Lines.R,Lines.G,Lines.B,Lines.A", "--chappend", "-o", out("multi.exr")])
        run([render, "--plugin", "org.celfx.test.AdapterProbe", "--param", json.dumps({"outputLayer": "rgba"}),
             out("multi.exr"), out("natron.exr")], nat_env)
        run(["oiiotool", out("multi.exr"), "--ch", "Lines.R,Lines.G,Lines.B,Lines.A", "--chnames", "R,G,B,A", "-o",
             out("expected.exr")])
    # Natron names the plane's channels after it and may append a subimage:
    # the first one, as R,G,B,A.
    run(["oiiotool", out("natron.exr"), "--subimage", "0", "--chnames", "R,G,B,A", "-o", out("natron_rgba.exr")])
    r = subprocess.run([args.idiff, "--fail", "1e-5", "--failpercent", "0", "--hardfail", "1e-3",
                        out("natron_rgba.exr"), out("expected.exr")], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    return 0 if r.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
