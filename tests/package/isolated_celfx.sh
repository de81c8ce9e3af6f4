#!/usr/bin/env bash
# isolated_celfx.sh CELFX HIDE_DIR... -- ARGS...
# Runs CELFX (the released runner) as a user's machine would: LD_LIBRARY_PATH
# unset and, where user namespaces allow it, every HIDE_DIR (the build tree,
# the source tree's share/) covered by an empty read-only folder, so that
# nothing of the build can be found by path. With CELFX_SHIM set (a library
# file), it is loaded into the process before anything else (LD_PRELOAD):
# the isolation test. Given as --celfx to tests/golden/run_golden.py.
set -euo pipefail
celfx="$1"; shift
hide=()
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do hide+=("$1"); shift; done
[ "$#" -gt 0 ] && shift
unset LD_LIBRARY_PATH
preload=()
[ -n "${CELFX_SHIM:-}" ] && preload=(env "LD_PRELOAD=$CELFX_SHIM")
if unshare -rm true 2>/dev/null; then
  mounts=""
  for d in "${hide[@]}"; do mounts+="mount -t tmpfs -o ro,size=4k celfx-hidden '$d' && "; done
  exec unshare -rm sh -c "$mounts exec \"\$@\"" sh "${preload[@]}" "$celfx" "$@"
fi
echo "isolated_celfx: no user namespaces here: the build tree is not hidden (only LD_LIBRARY_PATH is unset)" >&2
exec "${preload[@]}" "$celfx" "$@"
