#!/usr/bin/env bash
# make_package.sh SOURCE_DIR BUILD_DIR WORK_DIR SHIM: the package tests' fixture.
# Writes the release of BUILD_DIR with scripts/package.sh into WORK_DIR/dist,
# extracts it into the empty WORK_DIR/root, and writes WORK_DIR/tools/celfx:
# the extracted runner behind tests/package/isolated_celfx.sh (the build tree
# and the source tree's share/ hidden), which the package.* tests run, and a
# copy of the isolation test's SHIM library beside it.
set -euo pipefail
src="$1" build="$2" work="$3" shim="$4"
rm -rf "$work"
mkdir -p "$work/root" "$work/tools"
t0=$(date +%s)
CELFX_PACKAGE_BUILT=1 CELFX_PACKAGE_GZIP=1 bash "$src/scripts/package.sh" "$build" "$work/dist"
tar -C "$work/root" -xzf "$work"/dist/celfx-*-linux-x86_64.tar.gz
release="$(echo "$work"/root/celfx-*-linux-x86_64)"
[ -x "$release/bin/celfx" ] || { echo "make_package: no bin/celfx in the extracted release" >&2; exit 1; }
cat > "$work/tools/celfx" <<WRAP
#!/bin/sh
exec bash "$src/tests/package/isolated_celfx.sh" "$release/bin/celfx" "$build" "$src/share" -- "\$@"
WRAP
chmod +x "$work/tools/celfx"
cp "$shim" "$work/tools/"
ln -sfn "$release" "$work/release"
echo "make_package: $release ($(( $(date +%s) - t0 )) s)"
