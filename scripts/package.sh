#!/usr/bin/env bash
# The release: scripts/package.sh [BUILD_DIR] [OUT_DIR] (defaults: build, dist)
# writes OUT_DIR/celfx-<version>-linux-x86_64.tar.gz from a Release build tree
# (also `cmake --build BUILD_DIR --target package`):
#   celfx-<version>-linux-x86_64/
#     OFX/Plugins/<Node>.ofx.bundle/   the four bundles, each self-contained:
#         Contents/Linux-x86-64/<Node>.ofx        RUNPATH $ORIGIN/lib
#         Contents/Linux-x86-64/lib/              what it needs, renamed (scripts/package/vendor_libs.py)
#         Contents/Resources/licenses/            the copyright files of those libraries
#     bin/celfx, lib/                  the runner (finds the bundles at ../OFX/Plugins)
#     share/celfx/ocio/                the colour config celfx ships
#     example/                         the suite's example (example.sh) and its inputs
#     LICENSE, INSTALL, licenses/      celfx's licence, how to install, every bundled library's
# Nothing but glibc, libstdc++/libgcc_s and libEGL/libGL/libGLESv2 comes from
# the system (tests/package checks it on the result).
set -euo pipefail
cd "$(dirname "$0")/.."
src="$PWD"
build="$(cd "${1:-build}" && pwd)"
out="${2:-dist}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

version="$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")"
build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")"
[ -n "$version" ] || { echo "package: $build is not a configured celfx build tree" >&2; exit 2; }
case "$build_type" in
  Release|RelWithDebInfo) ;;
  *) echo "package: $build is a $build_type build; a release is made from a Release build" >&2; exit 2 ;;
esac
for tool in patchelf readelf strip dpkg-query; do
  command -v "$tool" >/dev/null || { echo "package: $tool not found (scripts/install-deps.sh)" >&2; exit 2; }
done

# The CMake target calls this with everything built; alone, build what ships.
if [ -z "${CELFX_PACKAGE_BUILT:-}" ]; then
  nodes=()
  for d in plugins/*/; do [ -f "$d/CMakeLists.txt" ] && nodes+=("celfx_plugin_$(basename "$d")"); done
  cmake --build "$build" --target celfx "${nodes[@]}"
fi

name="celfx-$version-linux-x86_64"
stage="$(mktemp -d "$out/.stage.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
root="$stage/$name"
mkdir -p "$root/bin" "$root/lib" "$root/OFX/Plugins" "$root/share/celfx" "$root/licenses"

# Our own binaries without their symbol tables (the dynamic symbols stay).
install -m 755 "$build/bin/celfx" "$root/bin/celfx"
strip --strip-unneeded "$root/bin/celfx"
cp -r share/ocio "$root/share/celfx/ocio"
manifest="$stage/celfx.libs"
python3 scripts/package/vendor_libs.py "$root/bin/celfx" "$root/lib" --manifest "$manifest"
for bundle in "$build"/OFX/Plugins/*.ofx.bundle; do
  node="$(basename "$bundle" .ofx.bundle)"
  dst="$root/OFX/Plugins/$node.ofx.bundle"
  cp -r "$bundle" "$dst"
  ofx="$dst/Contents/Linux-x86-64/$node.ofx"
  strip --strip-unneeded "$ofx"
  python3 scripts/package/vendor_libs.py "$ofx" "$dst/Contents/Linux-x86-64/lib" --manifest "$stage/$node.libs"
done

# The copyright file of the Debian package of every library copied, per bundle
# and all together, with the common licence texts they refer to.
copyrights() {  # copyrights MANIFEST DEST_DIR
  mkdir -p "$2"
  [ -s "$1" ] || return 0
  local libs owners lib pkg text
  mapfile -t libs < <(cut -f2 "$1")
  # One query for all (Debian 12 lists some libraries under /lib, some under /usr/lib).
  owners="$(dpkg-query -S "${libs[@]}" "${libs[@]#/usr}" 2>/dev/null || true)"
  for lib in "${libs[@]}"; do
    grep -qE ": (/usr)?${lib#/usr}\$" <<<"$owners" ||
      { echo "package: no Debian package owns $lib (its licence is unknown)" >&2; return 1; }
  done
  for pkg in $(sed 's/[:,].*//' <<<"$owners" | sort -u); do
    cp "/usr/share/doc/$pkg/copyright" "$2/$pkg.copyright"
    for text in $(grep -ho '/usr/share/common-licenses/[A-Za-z0-9.+-]*[A-Za-z0-9+-]' "$2/$pkg.copyright" | sort -u); do
      if [ -f "$text" ]; then cp "$text" "$2/common-$(basename "$text")"; fi
    done
  done
}
copyrights "$manifest" "$root/licenses"
for libs in "$stage"/*.libs; do
  node="$(basename "$libs" .libs)"
  [ "$node" = celfx ] && continue
  copyrights "$libs" "$root/OFX/Plugins/$node.ofx.bundle/Contents/Resources/licenses"
  cp -n "$root/OFX/Plugins/$node.ofx.bundle/Contents/Resources/licenses/"* "$root/licenses/" 2>/dev/null || true
done
cp LICENSE "$root/LICENSE"
floors="$(python3 scripts/package/elf.py floors "$root")"
glibc="$(sed -n 's/^GLIBC //p' <<<"$floors")" glibcxx="$(sed -n 's/^GLIBCXX //p' <<<"$floors")"
sed -e "s/@VERSION@/$version/g" -e "s/@GLIBC@/$glibc/g" -e "s/@GLIBCXX@/$glibcxx/g" \
  scripts/package/INSTALL.in > "$root/INSTALL"
mkdir -p "$root/example/data"
install -m 755 scripts/example_run.sh "$root/example/example.sh"
bash scripts/example_run.sh --inputs | while read -r f; do
  install -D -m 644 "tests/data/$f" "$root/example/data/$f"
done

# CELFX_PACKAGE_GZIP: gzip's level (default 6; the tests take 1, for time).
tar -C "$stage" -cf - --owner=0 --group=0 "$name" | gzip "-${CELFX_PACKAGE_GZIP:-6}" > "$out/$name.tar.gz"
echo "package: $out/$name.tar.gz ($(du -h "$out/$name.tar.gz" | cut -f1)); needs glibc $glibc, GLIBCXX_$glibcxx"
echo "  $(du -sch "$root/bin" "$root/lib" | tail -1 | cut -f1)  bin/celfx + lib/"
for d in "$root"/OFX/Plugins/*.ofx.bundle; do
  echo "  $(du -sh "$d" | cut -f1)  ${d#"$root/"}"
done
