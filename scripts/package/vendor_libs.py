#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Makes one binary of a release self-contained, as auditwheel does for wheels.

    vendor_libs.py BINARY LIB_DIR [--manifest FILE]

Every library BINARY needs (its NEEDED entries, recursively), except the
system's C/C++ runtime and GPU drivers (elf.SYSTEM), is copied into LIB_DIR
under a name no host can have loaded: libfoo.so.3 becomes
libfoo-celfx-<first 8 hex digits of its SHA-256>.so.3, as file name and as
SONAME. Every NEEDED entry (and the symbol-version requirements that name the
library, which patchelf rewrites with them) points at the new names, and each
file finds the others through RUNPATH $ORIGIN (BINARY through $ORIGIN/<path
to LIB_DIR>). A library already in LIB_DIR (a second binary of the same
bundle) is reused. Paths come from ldd on the original files; the checks of
the result (tests/package/check_package.py) read ELF headers only.

--manifest appends one line per library copied: "<new name>\t<original path>",
from which scripts/package.sh collects the copyright files.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from elf import SUFFIX, SYSTEM, dynamic  # noqa: E402


def resolved(path):
    """{NEEDED name: path} for the whole closure of `path`, as the loader finds it here."""
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    out = subprocess.run(["ldd", path], capture_output=True, text=True, env=env).stdout
    found, missing = {}, []
    for line in out.splitlines():
        m = re.match(r"\s*(\S+) => (\S+)", line)
        if not m:
            continue
        if m.group(2) == "not":
            missing.append(m.group(1))
        else:
            found[m.group(1)] = m.group(2)
    if missing:
        sys.exit(f"vendor_libs: {path} needs {', '.join(missing)}, which this system does not have")
    return found


def vendored_name(name, path):
    """libfoo.so.3 -> libfoo-celfx-1a2b3c4d.so.3 (the hash of the file: two
    different builds of one library never share a name)."""
    with open(path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()[:8]
    stem, dot, rest = name.partition(".so")
    return f"{stem}{SUFFIX}{digest}{dot}{rest}"


def patchelf(path, soname=None, rpath=None, replace=()):
    """One patchelf run per kind of change: patchelf 0.14 (Debian 12) given
    --set-soname or --set-rpath together with --replace-needed writes one
    string in place of the other (several --replace-needed are fine)."""
    if soname:
        subprocess.run(["patchelf", "--set-soname", soname, path], check=True)
    if replace:
        subprocess.run(["patchelf", *[a for pair in replace for a in ("--replace-needed", *pair)], path], check=True)
    if rpath:
        subprocess.run(["patchelf", "--set-rpath", rpath, path], check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("lib_dir")
    ap.add_argument("--manifest", help="append '<new name>\\t<original path>' per library copied")
    args = ap.parse_args()
    if shutil.which("patchelf") is None:
        sys.exit("vendor_libs: patchelf is not installed (scripts/install-deps.sh installs it)")
    os.makedirs(args.lib_dir, exist_ok=True)
    where = resolved(args.binary)

    new_names = {}   # original NEEDED name -> vendored file name
    todo = [args.binary]
    order = []       # the libraries to copy, original paths
    while todo:
        needed = dynamic(todo.pop())["needed"]
        for name in needed:
            if name in SYSTEM or name in new_names:
                continue
            if name not in where:
                sys.exit(f"vendor_libs: {name} (needed inside {args.binary}'s closure) not resolved by ldd")
            new_names[name] = vendored_name(name, os.path.realpath(where[name]))
            order.append(name)
            todo.append(os.path.realpath(where[name]))

    copied = []
    for name in order:
        src = os.path.realpath(where[name])
        dst = os.path.join(args.lib_dir, new_names[name])
        if os.path.exists(dst):
            continue  # another binary of this bundle brought it
        shutil.copyfile(src, dst)
        os.chmod(dst, 0o755)
        needed = dynamic(src)["needed"]
        patchelf(dst, soname=new_names[name], rpath="$ORIGIN",
                 replace=[(n, new_names[n]) for n in needed if n in new_names])
        copied.append((new_names[name], src))

    needed = dynamic(args.binary)["needed"]
    rel = os.path.relpath(os.path.abspath(args.lib_dir), os.path.dirname(os.path.abspath(args.binary)))
    patchelf(args.binary, rpath="$ORIGIN" if rel == "." else "$ORIGIN/" + rel,
             replace=[(n, new_names[n]) for n in needed if n in new_names])

    if args.manifest:
        with open(args.manifest, "a") as f:
            for new, src in copied:
                f.write(f"{new}\t{src}\n")
    print(f"vendor_libs: {os.path.basename(args.binary)}: {len(order)} libraries ({len(copied)} copied) in {args.lib_dir}")


if __name__ == "__main__":
    main()
