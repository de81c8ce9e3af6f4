#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Runs one golden-image case through `celfx` and compares its outputs.

A case is a folder plugins/<Node>/cases/<case>/ holding:
  case.json   {"description": "...",
               "args": ["{data}/...", "--fx", "org.celfx.X", "p=1", "-o", "{out}/x.exr"],
               "outputs": ["x.exr"],            # files the command writes under {out}
               "thresholds": {...},             # optional, overrides the defaults below
               "update_without": ["--gpu"],     # optional: arguments left out when
                                                # regenerating (the reference of a GPU
                                                # case is the CPU path's output)
               "expect_log": "...",             # optional: celfx runs with -v and must
                                                # print this (the code path that ran)
               "skip_if_log": "...",            # optional: printed instead, the case is
                                                # skipped (e.g. no EGL device: no GPU path)
               "natron_skip": "..."}            # optional: why Natron is not asked for the
                                                # case (printed; natron.* reports skipped)
  ref/        the reference images, one per output, same file names

{data} expands to tests/data, {case} to the case folder, {out} to the case's
output folder in the build tree (test_output/golden/<Node>/<case>/).

The thresholds every case uses unless its case.json says otherwise are set
here, in one place: DEFAULT_THRESHOLDS. A failing comparison writes
<output>.diff.exr next to the output.

References change only through `--update` (see tests/golden/README.md).

Host modes (--host):
  celfx   (default) the case as written, compared with ref/.
  strict  the same command with CELFX_HOST_STRICT=1: our host's strict mode
          (images only in render and only within the declared RoIs, renders
          split into tiles on several threads). Compared with the same ref/ at
          the same thresholds: a node must give identical pixels in any host.
  natron  the case rendered by a real Natron 2.5 (NatronRenderer, through the
          natron-render script of --natron) and by celfx on the same inputs,
          first converted to EXR by celfx so both hosts read the same linear
          pixels; every output layer of the node is compared (Natron shows one
          layer at a time on the Output clip, chosen by outputLayer). Exits 77
          (CTest: skipped) when Natron is absent or the case uses what Natron
          cannot be asked for from a script (proxy scale, GPU, a chain).
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checks  # noqa: E402

SKIP = 77  # CTest SKIP_RETURN_CODE: reported as skipped, not passed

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
    ap.add_argument("--host", choices=["celfx", "strict", "natron"], default="celfx",
                    help="which host renders the case (see above)")
    ap.add_argument("--natron", default="", help="folder of natron-render (for --host natron)")
    ap.add_argument("--refs-only", action="store_true",
                    help="compare with ref/ only, without the case's checks and variants (tests/package: "
                         "the same pixels from another build of the bundles)")
    args = ap.parse_args()

    with open(os.path.join(args.case, "case.json")) as f:
        case = json.load(f)
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    if args.host == "natron":
        return run_in_natron(args, case)
    subst = {"data": args.data, "case": args.case, "out": args.out}
    case_args = case["args"]
    if args.update:
        case_args = [a for a in case_args if a not in case.get("update_without", [])]
    cmd = [args.celfx] + float_outputs(case_args) + [expand(a, subst) for a in case_args]
    env = celfx_env(args)
    if args.host == "strict":
        env["CELFX_HOST_STRICT"] = "1"
    watch = not args.update and ("expect_log" in case or "skip_if_log" in case)
    if watch:
        cmd.append("-v")
    print("$", " ".join(cmd), flush=True)
    run = subprocess.run(cmd, env=env, capture_output=watch, text=watch)
    if watch:
        print(run.stdout + run.stderr, end="")
    if run.returncode != 0:
        print(f"FAIL: celfx exited with {run.returncode}")
        return 1
    if watch:
        said = run.stdout + run.stderr
        if case.get("skip_if_log") and case["skip_if_log"] in said:
            print(f"SKIP: celfx said '{case['skip_if_log']}': the path this case is about did not run here")
            return SKIP
        if case.get("expect_log") and case["expect_log"] not in said:
            print(f"FAIL: celfx did not say '{case['expect_log']}' (the path this case is about did not run)")
            return 1

    ok = True
    if args.host == "celfx" and not args.refs_only:
        # Facts first (tests/README.md): the case's checks on independent
        # facts run before any reference is compared or written, and a case
        # must state at least one; --update writes nothing when one fails.
        # (--refs-only, for the release package's tests: the same case has
        # run its checks against the build tree.)
        if not case.get("checks"):
            print("FAIL: the case states no check on an independent fact (case.json \"checks\", "
                  "tests/golden/checks.py): a reference alone pins pixels, right or wrong")
            return 1
        if not run_variants(args, case, subst, env) or not checks.run_checks(case, args.out, args.data, args.case):
            if args.update:
                print("FAIL: a check does not hold: no reference written")
                return 1
            ok = False

    thresholds = dict(DEFAULT_THRESHOLDS, **case.get("thresholds", {}))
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
        if not compare(args, thresholds, result, reference):
            ok = False
    return 0 if ok else 1


def run_variants(args, case, subst, env):
    """Runs each variant of the case (checks.py) into {out}/<variant>/."""
    for name, values in case.get("variants", {}).items():
        vsubst = dict(subst, out=os.path.join(subst["out"], name))
        os.makedirs(vsubst["out"], exist_ok=True)
        cmd = [args.celfx] + float_outputs(case["args"]) + [expand(a, vsubst) for a in checks.variant_args(case["args"], values)]
        print("$", " ".join(cmd), flush=True)
        if subprocess.run(cmd, env=env).returncode != 0:
            print(f"FAIL: variant {name} of the case failed")
            return False
    return True


def float_outputs(case_args):
    """Node layers are written as their descriptions say (half for colour and
    mattes); references compare node outputs at float precision, so a case
    that does not choose a data type writes them float (--node-type)."""
    return [] if "-d" in case_args or "--node-type" in case_args else ["--node-type", "float"]


def celfx_env(args):
    env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)
    env.pop("OCIO", None)  # goldens are made with the shipped config
    return env


def compare(args, thresholds, result, reference):
    """celfx-idiff of two files at `thresholds`; a failure writes <result>.diff.exr."""
    cmp = [args.idiff, "--fail", str(thresholds["fail"]), "--failpercent", str(thresholds["failpercent"]),
           "--hardfail", str(thresholds["hardfail"]), "--warn", str(thresholds["warn"]),
           "--diff", result + ".diff.exr", result, reference]
    if thresholds.get("where"):
        cmp[1:1] = ["--where", thresholds["where"]]
    return subprocess.run(cmp).returncode == 0


# --- Natron -------------------------------------------------------------------

def parse_case_args(argv):
    """The case's celfx command line as {input, frames, plugin, params, clips, output};
    None (with a reason) for what a Natron script cannot be asked for."""
    job = {"input": None, "frames": None, "plugin": None, "params": [], "clips": [], "output": None}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--frames":
            job["frames"] = argv[i + 1]; i += 2
        elif a == "--fx":
            if job["plugin"]:
                return None, "a chain of nodes"
            job["plugin"] = argv[i + 1]; i += 2
            while i < len(argv) and not argv[i].startswith("-"):
                job["params"].append(argv[i]); i += 1
        elif a == "--clip":
            job["clips"].append(argv[i + 1]); i += 2
        elif a == "-o":
            job["output"] = argv[i + 1]; i += 2
        elif a in ("--threads", "-d", "--compression"):
            i += 2
        elif a == "--preview":
            i += 2
        elif a in ("--scale", "--gpu"):
            return None, "option " + a + " (NatronRenderer renders at scale 1, without OpenGL)"
        elif a.startswith("-"):
            return None, "option " + a
        else:
            job["input"] = a; i += 1
    if not job["plugin"]:
        return None, "no --fx node"
    return job, ""


def keyed_value(text):
    """celfx's keyed text ("82,140@1;112,140@13") as [[frame, [values]], ...];
    None for a constant."""
    if not re.search(r"@-?\d", text):
        return None
    keys = []
    for key in text.split(";"):
        value, frame = key.rsplit("@", 1)
        keys.append([float(frame), [float(v) for v in value.split(",")]])
    return keys


def natron_with_keys(render, keys, work):
    """natron-render with keyframes: a folder of links to the shared Natron
    whose graph.py is natron_keys.py (natron-render reads the graph beside
    itself), and the keys in the environment."""
    here = os.path.dirname(os.path.realpath(render))
    host = os.path.join(work, "natron_keyed_host")
    os.makedirs(host, exist_ok=True)
    for name in os.listdir(here):
        link = os.path.join(host, name)
        if name != "graph.py" and not os.path.lexists(link):
            os.symlink(os.path.join(here, name), link)
    graph = os.path.join(host, "graph.py")
    if not os.path.lexists(graph):
        os.symlink(os.path.join(os.path.dirname(os.path.abspath(__file__)), "natron_keys.py"), graph)
    env = {"CELFX_NATRON_GRAPH": os.path.join(here, "graph.py"), "CELFX_NATRON_KEYS": json.dumps(keys)}
    return os.path.join(host, "natron-render"), env


def frame_pattern(path):
    """celfx's frame tokens (####, %04d, @) as Natron's ####; None for a still."""
    if re.search(r"#+|%0?\d*d|@+", path):
        return re.sub(r"#+|%0?\d*d|@+", "####", path, count=1)
    return None


def frame_path(pattern, frame):
    """`pattern` (celfx's frame tokens) with its token replaced by `frame`."""
    def one(m):
        t = m.group()
        if t[0] == "%":
            return t % frame
        return str(frame).zfill(len(t))
    return re.sub(r"#+|%0?\d*d|@+", one, pattern, count=1)


def frames_on_disk(pattern, first, last):
    """The frames of first..last whose file of the sequence `pattern` exists."""
    return [f for f in range(first, last + 1) if os.path.exists(frame_path(pattern, f))]


def exr_layers(path):
    """The layer names of an EXR in file order ("rgba" for R, G, B, A), from oiiotool."""
    info = subprocess.run(["oiiotool", "--info", "-v", path], capture_output=True, text=True).stdout
    m = re.search(r"channel list: (.*)", info)
    layers = []
    for ch in (m.group(1).split(",") if m else []):
        ch = ch.strip().split(" ")[0]
        layer = ch.rsplit(".", 1)[0] if "." in ch else "rgba"
        if layer not in layers:
            layers.append(layer)
    return layers


def json_value(text):
    parts = text.split(",")
    try:
        nums = [float(p) for p in parts]
        nums = [int(n) if n.is_integer() and "." not in p else n for n, p in zip(nums, parts)]
        return nums if len(nums) > 1 else nums[0]
    except ValueError:
        return text


def string_params(args, plugin):
    """The names of the plugin's String parameters, from `celfx info`."""
    info = subprocess.run([args.celfx, "info", plugin], env=celfx_env(args), capture_output=True, text=True).stdout
    return set(re.findall(r"^  (\S+)\s+String\s", info, re.M))


def node_layers(args, plugin):
    """(layer name, its channels, outputLayer label) of every output layer, from `celfx info`."""
    info = subprocess.run([args.celfx, "info", plugin], env=celfx_env(args), capture_output=True, text=True).stdout
    layers = re.findall(r"^  (\S+) \(([^)]*)\)", info.split("Output layers:", 1)[-1], re.M)
    layers = [(name, [c.strip() for c in chans.split(",")]) for name, chans in layers]
    m = re.search(r"^  outputLayer\s+Choice.*options: (.*)$", info, re.M)
    labels = [o.strip() for o in m.group(1).split(",")] if m else []
    if len(labels) != len(layers):
        return [(name, chans, None) for name, chans in layers[:1]]
    return [(name, chans, label) for (name, chans), label in zip(layers, labels)]


def clip_labels(args, plugin):
    info = subprocess.run([args.celfx, "info", plugin], env=celfx_env(args), capture_output=True, text=True).stdout
    block = info.split("Clips:", 1)[-1].split("Parameters:", 1)[0]
    return {m.group(1): m.group(2) for m in re.finditer(r"^  (\S+)\s+(.+?)(?: \(.*\))?$", block, re.M)}


def natron_output_files(cmd):
    """The files a natron-render command line writes: its last argument, one
    per frame of --frames A-B where it is a sequence, but for the frames its
    input (the argument before it) has no file: a Read -> Write of a key
    sequence writes nothing in its gaps ("Cannot load frame"). A node that
    renders there (in-betweens) is still held to every frame: the comparison
    after it reads each one."""
    out, src = cmd[-1], cmd[-2]
    if not frame_pattern(out):
        return [out]
    frames = cmd[cmd.index("--frames") + 1] if "--frames" in cmd else "1-1"
    first, last = (int(f) for f in frames.split("-", 1))
    return [frame_path(out, f) for f in range(first, last + 1)
            if not frame_pattern(src) or os.path.exists(frame_path(src, f))]


def complete_image(path):
    """Whether `path` is an image that reads whole (every pixel decodes:
    oiiotool's statistics read them all; a file cut short fails)."""
    return os.path.exists(path) and subprocess.run(["oiiotool", path, "--printinfo:stats=1"], capture_output=True,
                                                   text=True).returncode == 0


def run_natron(cmd, env):
    """Runs natron-render; True when Natron rendered. NatronRenderer 2.5 now and
    then aborts while quitting, after "Rendering finished", with "QThread:
    Destroyed while thread is still running" (exit 134, SIGABRT): its own
    teardown race, seen in Read -> Write graphs without any plugin. That exit
    counts as rendered only when every frame's file it was asked for exists
    and reads whole, and the output names the abort; any other failure (a
    crash in a render: 139) fails."""
    run = subprocess.run(cmd, env=env, capture_output=True, text=True)
    said = run.stdout + run.stderr
    if run.returncode == 0:
        return True, said
    if "exited 134" in said and "Rendering finished" in said:
        files = natron_output_files(cmd)
        broken = [f for f in files if not complete_image(f)]
        if not broken:
            print(f"note: NatronRenderer aborted (exit 134, SIGABRT) while quitting after it had rendered; "
                  f"all {len(files)} frame file(s) it was asked for are complete, so the render counts")
            return True, said
        print(said)
        print(f"FAIL: NatronRenderer aborted (exit 134, SIGABRT) and left {len(broken)} of {len(files)} frame "
              f"file(s) missing or incomplete: {', '.join(broken[:4])}")
        return False, said
    print(said)
    return False, said


def run_in_natron(args, case):
    if args.natron == "sanitized-build":
        print("SKIP: a sanitized build's bundles cannot load into an uninstrumented Natron "
              "(the natron.* tests run in the Release build)")
        return SKIP
    render = os.path.join(args.natron, "natron-render") if args.natron else ""
    if not render or not os.access(render, os.X_OK):
        print(f"SKIP: no Natron (natron-render not found in '{args.natron}'); the case runs in Natron where "
              "shared/hosts/natron is present")
        return SKIP
    if case.get("natron_skip"):
        print("SKIP: Natron is not asked for this case: " + case["natron_skip"])
        return SKIP
    subst = {"data": args.data, "case": args.case, "out": args.out}
    job, why = parse_case_args([expand(a, subst) for a in case["args"]])
    if job is None:
        print(f"SKIP: Natron is not asked for this case: {why}")
        return SKIP
    env = celfx_env(args)
    frames = [int(f) for f in re.findall(r"\d+", job["frames"] or "1")]  # "0-2", "0,4", "3"
    first, last = min(frames), max(frames)  # a list (0,4) is rendered as its whole range

    def to_exr(path, name):
        """Converts one input (still or sequence) to linear EXR with celfx; a
        one-frame sequence becomes a still (Natron reads a lone file as one).
        A sequence with gaps (key drawings) converts the frames it has, and
        keeps its gaps (celfx stops at a missing file of its input)."""
        pattern = frame_pattern(path) if first != last else None
        if frame_pattern(path) and first == last:
            path = frame_path(path, first)
        out = os.path.join(args.out, name + (".####.exr" if pattern else ".exr"))
        frames_arg = []
        if pattern:
            have = frames_on_disk(path, first, last)
            if not have:
                raise RuntimeError("no file of " + path + " in frames " + f"{first}-{last}")
            frames_arg = ["--frames", f"{first}-{last}" if len(have) == last - first + 1 else ",".join(map(str, have))]
        cmd = [args.celfx, path] + frames_arg + ["-o", out]
        if subprocess.run(cmd, env=env).returncode != 0:
            raise RuntimeError("celfx could not convert " + path)
        return out

    source = to_exr(job["input"], "in")
    clips = []
    for spec in job["clips"]:
        name, path = spec.split("=", 1)
        if re.search(r":[A-Za-z]\w*$", path) and not os.path.exists(path):
            print("SKIP: Natron is not asked for this case: a --clip with a layer")
            return SKIP
        clips.append((name, to_exr(path, "clip_" + name)))
    still = frame_pattern(source) is None
    if still:
        first = last = 1  # Natron's Read of a still gives it at frame 1
    fr = ["--frames", f"{first}-{last}"]
    natron_env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)

    def as_natron_reads(path):
        """What Natron's Read hands a plugin: its Read unpremultiplies and
        premultiplies again (RGB moves by ~1e-5 where alpha < 1), so celfx gets
        the pixels of a Read -> Write round trip and both hosts feed the node
        the same values."""
        out = path.replace(".exr", ".natron_read.exr")
        seq = frame_pattern(path) is not None
        cmd = [render] + (fr if seq else []) + [path, out]
        if not run_natron(cmd, natron_env)[0]:
            raise RuntimeError("Natron could not read " + path)
        # Natron's Write takes one plane: every other layer of the input
        # goes through its own Read -> Write (--read-layer) and is put back
        # beside the colour, so celfx gets every layer Natron's Read offers.
        frames = frames_on_disk(path, first, last) if seq else [None]
        first_file = frame_path(path, frames[0]) if seq else path
        for layer in [l for l in exr_layers(first_file) if l != "rgba"]:
            lout = path.replace(".exr", ".natron_read_" + re.sub(r"[^\w]", "_", layer) + ".exr")
            # Natron offers an RGBA layer as "<layer>.RGBA" (a dotted name
            # such as fringe.left is not found by its first part alone).
            if not run_natron([render] + (fr if seq else []) + ["--read-layer", layer + ".RGBA", path, lout],
                              natron_env)[0]:
                raise RuntimeError("Natron could not read layer " + layer + " of " + path)
            for f in frames:
                main, lf = (frame_path(out, f), frame_path(lout, f)) if seq else (out, lout)
                if not os.path.exists(lf):
                    continue  # a later frame without the layer
                names = ",".join(f"{layer}.{c}" for c in "RGBA")
                merge = ["oiiotool", main, lf, "--ch", "R,G,B,A", "--chnames", names, "--chappend", "-o", main]
                if subprocess.run(merge).returncode != 0:
                    raise RuntimeError("oiiotool could not merge layer " + layer + " into " + main)
        return out

    cmd = [args.celfx, "--node-type", "float", as_natron_reads(source)] + ([] if still else fr) + ["--fx", job["plugin"]] + job["params"]
    for name, path in clips:
        cmd += ["--clip", f"{name}={as_natron_reads(path)}"]
    cel_out = os.path.join(args.out, "celfx" + (".exr" if still else ".####.exr"))
    cmd += ["-o", cel_out]
    print("$", " ".join(cmd), flush=True)
    if subprocess.run(cmd, env=env).returncode != 0:
        print("FAIL: celfx failed on the converted inputs")
        return 1

    params, keys = {}, {}
    strings = string_params(args, job["plugin"])
    for p in job["params"]:
        k, v = p.split("=", 1)
        # A String parameter keeps its text ("keyFrames=1" is not the number 1).
        if k not in strings and keyed_value(v) is not None:
            keys[k] = keyed_value(v)  # set as Natron keyframes (natron_keys.py)
        else:
            params[k] = v if k in strings else json_value(v)
    render_env = natron_env
    if keys:
        render, extra = natron_with_keys(render, keys, args.out)
        render_env = dict(natron_env, **extra)
    labels = clip_labels(args, job["plugin"])
    thresholds = dict(DEFAULT_THRESHOLDS, **case.get("thresholds", {}))
    ok = True
    layers = node_layers(args, job["plugin"])
    if not layers:
        print(f"FAIL: no output layer of {job['plugin']} parsed from `celfx info` (nothing would be compared)")
        return 1
    compared = 0
    for layer, channels, label in layers:
        nat_out = os.path.join(args.out, "natron_" + layer + (".exr" if still else ".####.exr"))
        p = dict(params)
        if label:
            p["outputLayer"] = label
        cmd = [render, "--plugin", job["plugin"], "--param", json.dumps(p)] + fr
        for name, path in clips:
            cmd += ["--clip", f"{labels.get(name, name)}={path}"]
        cmd += [source, nat_out]
        print("$", " ".join(cmd), flush=True)
        rendered, said = run_natron(cmd, render_env)
        if not rendered:
            print(f"FAIL: Natron did not render layer {layer}")
            ok = False
            continue
        for frame in range(first, last + 1):
            nat = nat_out.replace("####", f"{frame:04d}")
            cel = cel_out.replace("####", f"{frame:04d}")
            mine = os.path.join(args.out, f"celfx_{layer}.{frame:04d}.exr")
            theirs = os.path.join(args.out, f"natron_{layer}_only.{frame:04d}.exr")
            # Natron's Output clip carries a layer of n channels in the first n
            # of RGBA (the rest is filler): compare those n.
            n = len(channels)
            rgba = ",".join("RGBA"[:n])
            chans = ",".join(f"{layer}.{c}" for c in channels) if layer != "rgba" else rgba
            if subprocess.run(["oiiotool", cel, "--ch", chans, "--chnames", rgba, "-o", mine]).returncode != 0 or \
                    subprocess.run(["oiiotool", nat, "--ch", rgba, "-o", theirs]).returncode != 0:
                print(f"FAIL: no layer {layer} ({chans}) in {cel}, or no {rgba} in {nat}")
                ok = False
                continue
            print(f"compare {layer} frame {frame}: Natron {theirs} vs celfx {mine}")
            compared += 1
            if not compare(args, thresholds, theirs, mine):
                ok = False
    # A broken parse or an early `continue` must not pass by comparing less.
    expected = len(layers) * (last - first + 1)
    if compared != expected:
        print(f"FAIL: compared {compared} images, expected {len(layers)} layer(s) x {last - first + 1} frame(s) "
              f"= {expected}")
        ok = False
    else:
        print(f"compared {compared} images: {len(layers)} layer(s) x {last - first + 1} frame(s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
