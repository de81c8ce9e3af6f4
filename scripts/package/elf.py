# SPDX-License-Identifier: Apache-2.0
"""What the release rules read from an ELF file, from its headers only
(readelf, nm: never ldd, which answers with this machine's libraries).
Used by vendor_libs.py (making the release) and tests/package (checking it)."""
import os
import re
import subprocess
import sys

# What a release may take from the system: glibc (its libraries keep one
# version per system and must match ld.so), the C++ runtime (README,
# "Installing": the bundled Debian libraries are built against the shared
# libstdc++, so the process has one C++ runtime, the system's), and the
# EGL/GL dispatch libraries, whose drivers only the system has.
SYSTEM = {
    "ld-linux-x86-64.so.2", "libc.so.6", "libm.so.6", "libmvec.so.1", "libpthread.so.0",
    "libdl.so.2", "librt.so.1", "libresolv.so.2", "libutil.so.1",
    "libstdc++.so.6", "libgcc_s.so.1",
    "libEGL.so.1", "libGL.so.1", "libGLESv2.so.2",
    # libGL's own halves under GLVND (OpenCV's core links GLX): a second copy
    # of the dispatch table beside the driver's would not be the one it fills.
    "libGLX.so.0", "libOpenGL.so.0", "libGLdispatch.so.0",
}

# The infix of every library name a release carries: libfoo.so.3 becomes
# libfoo-celfx-<8 hex digits of its SHA-256>.so.3.
SUFFIX = "-celfx-"


def is_elf(path):
    try:
        with open(path, "rb") as f:
            return f.read(4) == b"\x7fELF"
    except OSError:
        return False


def dynamic(path):
    """{"needed": [...], "soname": str or None, "runpath": [...]} of the dynamic section."""
    out = subprocess.run(["readelf", "-d", "-W", path], capture_output=True, text=True, check=True).stdout
    soname = re.search(r"\(SONAME\)\s+Library soname: \[([^\]]+)\]", out)
    paths = re.findall(r"\((?:RUNPATH|RPATH)\)\s+Library r(?:un)?path: \[([^\]]*)\]", out)
    return {"needed": re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out),
            "soname": soname.group(1) if soname else None,
            "runpath": [p for entry in paths for p in entry.split(":") if p]}


def exported(path):
    """The names of the functions and objects the file defines for others (nm -D --defined-only)."""
    out = subprocess.run(["nm", "-D", "--defined-only", path], capture_output=True, text=True, check=True).stdout
    return sorted({line.split()[-1].split("@")[0] for line in out.splitlines() if line.strip()})


def version_floors(path):
    """{"GLIBC": (2, 34), "GLIBCXX": (3, 4, 30), ...}: the newest version of each
    runtime the file's symbol references ask for (readelf -V, .gnu.version_r)."""
    out = subprocess.run(["readelf", "-V", "-W", path], capture_output=True, text=True, check=True).stdout
    floors = {}
    for name, ver in re.findall(r"Name: (GLIBC|GLIBCXX|CXXABI|GCC)_([0-9.]+)", out):
        v = tuple(int(x) for x in ver.split("."))
        floors[name] = max(floors.get(name, v), v)
    return floors


def release_floors(folder):
    """version_floors over every ELF file under `folder`: what the release asks of a system."""
    floors = {}
    for d, _, files in os.walk(folder):
        for f in files:
            path = os.path.join(d, f)
            if not os.path.islink(path) and is_elf(path):
                for runtime, v in version_floors(path).items():
                    floors[runtime] = max(floors.get(runtime, v), v)
    return floors


if __name__ == "__main__":
    # elf.py floors FOLDER: "GLIBC 2.34" and "GLIBCXX 3.4.30" lines (scripts/package.sh).
    if len(sys.argv) == 3 and sys.argv[1] == "floors":
        for runtime, v in sorted(release_floors(sys.argv[2]).items()):
            print(runtime, ".".join(map(str, v)))
    else:
        sys.exit("usage: elf.py floors FOLDER")
