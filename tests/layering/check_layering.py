#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The layering is the build's (cmake/CelfxModule.cmake): a source sees the
headers of its own module and of the modules it links, and no others.

Facts checked on the build tree's compile_commands.json (what the compiler
is really given), not on the CMake files:
  * no compile command has the repository root (or core/, ofx_support/,
    plugins/) as an include directory;
  * preprocessing an #include with a real source's exact command finds the
    headers of what that target links and fails, "No such file", for core
    including ofx_support or a plugin, a core module including one it does
    not link, and a plugin including another plugin.
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile

# (a source of the target, header, whether it must be found)
PROBES = [
    # core/hair links image, skeleton, deform, linkage, algo, files
    ("core/hair/locks.cpp", "core/image/image.h", True),
    ("core/hair/locks.cpp", "core/skeleton/skeleton.h", True),
    ("core/hair/locks.cpp", "core/status.h", True),
    ("core/hair/locks.cpp", "ofx_support/plugin/adapter.h", False),
    ("core/hair/locks.cpp", "ofx_support/host/host.h", False),
    ("core/hair/locks.cpp", "plugins/HairInbetween/schema.h", False),
    ("core/hair/locks.cpp", "core/autoshade/autoshade.h", False),
    ("core/hair/locks.cpp", "core/shadow/shadow_caster.h", False),
    ("core/hair/locks.cpp", "core/motion_clone/torque_file.h", False),  # the module above it
    # the bottom floor sees only itself
    ("core/image/image.cpp", "core/image/roi.h", True),
    ("core/image/image.cpp", "core/algo/over.h", False),
    ("core/image/image.cpp", "core/io/layers.h", False),
    # nodes: the adapter and their own folder, never another node's
    ("plugins/Blur/blur_node.cpp", "ofx_support/plugin/bundle.h", True),
    ("plugins/Blur/blur_node.cpp", "plugins/AutoShade/schema.h", False),
    ("plugins/Blur/blur_node.cpp", "core/shadow/shadow_caster.h", False),
    ("plugins/ShadowCaster/shadow_caster_node.cpp", "plugins/ShadowCaster/schema.h", True),
    ("plugins/ShadowCaster/shadow_caster_node.cpp", "plugins/HairInbetween/schema.h", False),
    ("plugins/ShadowCaster/shadow_caster_node.cpp", "ofx_support/host/host.h", False),
    # the host (celfx, the tests) and the plugin-side adapter are apart
    ("ofx_support/host/loader.cpp", "ofx_support/host/host.h", True),
    ("ofx_support/host/loader.cpp", "ofx_support/plugin/adapter.h", False),
    ("ofx_support/plugin/entry.cpp", "ofx_support/host/host.h", False),
]

FORBIDDEN_ROOTS = ["", "core", "ofx_support", "plugins"]


def command_of(entries, source_dir, rel):
    path = os.path.join(source_dir, rel)
    for e in entries:
        if os.path.realpath(e["file"]) == os.path.realpath(path):
            return e
    return None


def include_dirs(args):
    out = []
    for i, a in enumerate(args):
        for flag in ("-I", "-isystem", "-iquote"):
            if a == flag and i + 1 < len(args):
                out.append(args[i + 1])
            elif a.startswith(flag) and len(a) > len(flag) and flag == "-I":
                out.append(a[2:])
    return out


def preprocess(entry, header, workdir):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    if os.path.basename(args[0]).startswith("ccache"):
        args = args[1:]
    kept = []
    skip = False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or os.path.realpath(os.path.join(entry["directory"], a)) == os.path.realpath(
                entry["file"]):
            continue
        kept.append(a)
    probe = os.path.join(workdir, "probe.cpp")
    with open(probe, "w") as f:
        f.write('#include "%s"\n' % header)
    cmd = kept + ["-E", "-o", os.devnull, probe]
    r = subprocess.run(cmd, cwd=entry["directory"], capture_output=True, text=True)
    return r.returncode, r.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--source", required=True)
    a = ap.parse_args()
    with open(os.path.join(a.build, "compile_commands.json")) as f:
        entries = json.load(f)
    failures = []
    roots = {os.path.realpath(os.path.join(a.source, r)) for r in FORBIDDEN_ROOTS}
    for e in entries:
        args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
        for d in include_dirs(args):
            if os.path.realpath(os.path.join(e["directory"], d)) in roots:
                failures.append("%s is compiled with %s as an include directory" % (e["file"], d))
    with tempfile.TemporaryDirectory() as work:
        for rel, header, found in PROBES:
            e = command_of(entries, a.source, rel)
            if e is None:
                failures.append("%s: no compile command (is it still a source?)" % rel)
                continue
            rc, err = preprocess(e, header, work)
            if found and rc != 0:
                failures.append("%s cannot include %s, which its target links:\n%s" % (rel, header, err.strip()))
            elif not found and rc == 0:
                failures.append("%s can include %s, which its target does not link" % (rel, header))
            elif not found and "No such file" not in err:
                failures.append("%s including %s fails, but not for a missing file:\n%s" % (rel, header, err.strip()))
            else:
                print("ok: %s %s %s" % (rel, "sees" if found else "does not see", header))
    for f in failures:
        print("FAIL: " + f)
    print("%d compile commands, %d probes, %d failures" % (len(entries), len(PROBES), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
