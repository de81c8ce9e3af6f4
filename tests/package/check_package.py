#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Checks an extracted release (scripts/package.sh) against the rules of the
README's "Installing", from ELF headers only (readelf, nm; never ldd, which
would answer with this machine's libraries):

- every ELF file's NEEDED entries are either the system's (elf.SYSTEM) or a
  file of the same bundle, found through its RUNPATH, whose SONAME is that
  name; every RUNPATH entry is $ORIGIN-relative and stays inside the bundle
  (a bundle: each OFX/Plugins/<Node>.ofx.bundle; the runner: bin/ + lib/);
- every carried library's file name is its SONAME, has the celfx infix, and
  no installed Debian package ships a file of that name (dpkg's file lists,
  which dpkg -S reads; the same lists have the original names, so the check
  works here);
- an .ofx exports the OFX entry points and nothing else (nm -D --defined-only);
- the newest glibc and libstdc++ symbol versions referenced (printed per
  bundle) are at most --max-glibc / --max-glibcxx (what the README promises);
- LICENSE, INSTALL, the colour config and the licences of what each bundle
  carries are there.

    check_package.py RELEASE_DIR --max-glibc 2.36 --max-glibcxx 3.4.30
"""
import argparse
import os
import re
import functools
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "package"))
import elf  # noqa: E402

OFX_ENTRY_POINTS = ["OfxGetNumberOfPlugins", "OfxGetPlugin", "OfxSetHost"]
dynamic = functools.lru_cache(maxsize=None)(elf.dynamic)


def bundle_of(path, release):
    """The folder a file must find everything inside: its .ofx.bundle, or the
    release root for the runner."""
    rel = os.path.relpath(path, release).split(os.sep)
    if len(rel) > 2 and rel[0] == "OFX" and rel[1] == "Plugins":
        return os.path.join(release, "OFX", "Plugins", rel[2])
    return release


def inside(path, folder):
    path, folder = os.path.realpath(path), os.path.realpath(folder)
    return path == folder or path.startswith(folder + os.sep)


def debian_file_names(info="/var/lib/dpkg/info"):
    """The file names (no folder) of every file of every installed Debian package."""
    names = set()
    for f in os.listdir(info):
        if f.endswith(".list"):
            with open(os.path.join(info, f), errors="replace") as lst:
                names.update(os.path.basename(line.rstrip("\n")) for line in lst)
    return names


def version_text(v):
    return ".".join(map(str, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("release")
    ap.add_argument("--max-glibc", required=True)
    ap.add_argument("--max-glibcxx", required=True)
    args = ap.parse_args()
    release = os.path.realpath(args.release)
    errors = []

    elfs = sorted(os.path.join(d, f) for d, _, files in os.walk(release) for f in files
                  if not os.path.islink(os.path.join(d, f)) and elf.is_elf(os.path.join(d, f)))
    ofx = [p for p in elfs if p.endswith(".ofx")]
    if len(ofx) < 4 or not os.path.join(release, "bin", "celfx") in elfs:
        errors.append(f"expected bin/celfx and the four .ofx, found {len(ofx)} .ofx in {len(elfs)} ELF files")

    carried = {}   # SONAME -> original name (the infix taken out)
    floors = {}
    for path in elfs:
        name = os.path.relpath(path, release)
        bundle = bundle_of(path, release)
        dyn = dynamic(path)
        dirs = []
        for entry in dyn["runpath"]:
            if not entry.startswith("$ORIGIN"):
                errors.append(f"{name}: RUNPATH entry {entry} is not relative to $ORIGIN")
                continue
            d = os.path.normpath(entry.replace("$ORIGIN", os.path.dirname(path), 1))
            if not inside(d, bundle):
                errors.append(f"{name}: RUNPATH entry {entry} leaves its bundle")
            dirs.append(d)
        for needed in dyn["needed"]:
            if needed in elf.SYSTEM:
                continue
            found = [os.path.join(d, needed) for d in dirs if os.path.isfile(os.path.join(d, needed))]
            if not found:
                errors.append(f"{name}: NEEDED {needed} is neither the system's nor in its bundle")
            elif dynamic(found[0])["soname"] != needed:
                errors.append(f"{name}: NEEDED {needed} is a file whose SONAME is not {needed}")
        if dyn["soname"] and not path.endswith(".ofx"):
            soname = dyn["soname"]
            if soname != os.path.basename(path):
                errors.append(f"{name}: SONAME {soname} is not its file name")
            if elf.SUFFIX not in soname:
                errors.append(f"{name}: SONAME {soname} has no {elf.SUFFIX} infix")
            carried[soname] = re.sub(re.escape(elf.SUFFIX) + r"[0-9a-f]{8}", "", soname)
        if path.endswith(".ofx"):
            names = elf.exported(path)
            if names != OFX_ENTRY_POINTS:
                errors.append(f"{name} exports {names}, not only {OFX_ENTRY_POINTS}")
        part = floors.setdefault(os.path.relpath(bundle, release), {})
        for runtime, v in elf.version_floors(path).items():
            part[runtime] = max(part.get(runtime, v), v)

    # Debian's file lists (every installed package's, as dpkg -S reads them):
    # none of the new names, all of the original ones.
    if carried:
        shipped = debian_file_names()
        for soname in sorted(carried):
            if soname in shipped:
                errors.append(f"a Debian package ships a file named like the carried library {soname}")
        unknown = sorted(n for n in set(carried.values()) if n not in shipped)
        if unknown:
            errors.append(f"Debian's file lists lack the original names {unknown}: the name check cannot be trusted")

    for required in ("LICENSE", "INSTALL", "share/celfx/ocio/config.ocio", "bin/celfx"):
        if not os.path.isfile(os.path.join(release, required)):
            errors.append(f"missing {required}")
    for bundle in sorted({bundle_of(p, release) for p in ofx}):
        lib = os.path.join(bundle, "Contents", "Linux-x86-64", "lib")
        lic = os.path.join(bundle, "Contents", "Resources", "licenses")
        if os.path.isdir(lib) and os.listdir(lib) and not (os.path.isdir(lic) and os.listdir(lic)):
            errors.append(f"{os.path.basename(bundle)} carries libraries but no licences")

    print(f"{len(elfs)} ELF files, {len(carried)} carried libraries (distinct names)")
    print(f"exported by each .ofx: {', '.join(OFX_ENTRY_POINTS)}")
    print("newest symbol versions referenced:")
    limits = {"GLIBC": args.max_glibc, "GLIBCXX": args.max_glibcxx}
    for part, got in sorted(floors.items()):
        name = "bin/celfx + lib/" if part == "." else part
        print(f"  {name}: " + ", ".join(f"{r}_{version_text(v)}" for r, v in sorted(got.items())))
        for runtime, most in limits.items():
            if got.get(runtime, (0,)) > tuple(int(x) for x in most.split(".")):
                errors.append(f"{name} needs {runtime}_{version_text(got[runtime])}, newer than the promised {most}")
    for e in errors:
        print("FAIL:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
