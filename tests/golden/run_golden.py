#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Runs one golden-image case through `celfx` and compares its outputs.

A case is a folder plugins/<Node>/cases/<case>/ holding:
  case.json   {"description": "...",
               "args": ["{data}/...", "--fx", "org.celfx.X", "p=1", "-o", "{out}/x.exr"],
               "outputs": ["x.exr"],            # files the command writes under {out}
               "thresholds": {...},             # optional, overrides the defaults below
               "update_without": ["--gpu"]}     # optional: arguments left out when
                                                # regenerating (the reference of a GPU
                                                # case is the CPU path's output)
  ref/        the reference images, one per output, same file names

{data} expands to tests/data, {case} to the case folder, {out} to the case's
output folder in the build tree (test_output/golden/<Node>/<case>/).

The thresholds every case uses unless its case.json says otherwise are set
here, in one place: DEFAULT_THRESHOLDS. A failing comparison writes
<output>.diff.exr next to the output.

References change only through `--update` (see tests/golden/README.md).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

# The CPU paths are deterministic, so results should match their references
# to float precision; 1e-5 leaves room for a different compiler's rounding
# (FMA contraction) and nothing else. A case that needs more (a GPU path,
# say) says why in its case.json.
DEFAULT_THRESHOLDS = {"fail": 1e-5, "failpercent": 0.0, "hardfail": 1e-3, "warn": 1e-6}


def expand(arg, subst):
    for key, value in subst.items():
        arg = arg.replace("{" + key + "}", value)
    return arg


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True, help="path to the celfx runner")
    ap.add_argument("--idiff", required=True, help="path to celfx-idiff")
    ap.add_argument("--case", required=True, help="case folder")
    ap.add_argument("--data", required=True, help="tests/data folder")
    ap.add_argument("--out", required=True, help="output folder for this case")
    ap.add_argument("--plugin-path", required=True, help="OFX_PLUGIN_PATH for the run")
    ap.add_argument("--update", action="store_true", help="copy outputs over the references")
    args = ap.parse_args()

    with open(os.path.join(args.case, "case.json")) as f:
        case = json.load(f)
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    subst = {"data": args.data, "case": args.case, "out": args.out}
    case_args = case["args"]
    if args.update:
        case_args = [a for a in case_args if a not in case.get("update_without", [])]
    cmd = [args.celfx] + [expand(a, subst) for a in case_args]
    env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)
    env.pop("OCIO", None)  # goldens are made with the shipped config
    print("$", " ".join(cmd), flush=True)
    run = subprocess.run(cmd, env=env)
    if run.returncode != 0:
        print(f"FAIL: celfx exited with {run.returncode}")
        return 1

    thresholds = dict(DEFAULT_THRESHOLDS, **case.get("thresholds", {}))
    ok = True
    for name in case["outputs"]:
        result = os.path.join(args.out, name)
        reference = os.path.join(args.case, "ref", name)
        if args.update:
            os.makedirs(os.path.dirname(reference), exist_ok=True)
            shutil.copyfile(result, reference)
            print(f"updated {reference}")
            continue
        if not os.path.exists(reference):
            print(f"FAIL: no reference {reference} (create it with --update, see tests/golden/README.md)")
            ok = False
            continue
        diff = result + ".diff.exr"
        cmp = [args.idiff, "--fail", str(thresholds["fail"]), "--failpercent", str(thresholds["failpercent"]),
               "--hardfail", str(thresholds["hardfail"]), "--warn", str(thresholds["warn"]),
               "--diff", diff, result, reference]
        if subprocess.run(cmp).returncode != 0:
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
