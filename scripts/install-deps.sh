#!/usr/bin/env bash
# Installs the Debian 12 packages celfx builds and tests with. Idempotent:
# packages already present are skipped, so re-running is cheap.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopenimageio-dev openimageio-tools
  libopenexr-dev libimath-dev
  libopencolorio-dev
  libopencv-dev
  libeigen3-dev
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libgtest-dev libgmock-dev googletest
  libcli11-dev libfmt-dev nlohmann-json3-dev libpugixml-dev
  libclang-rt-14-dev clang-14
  python3 python3-numpy python3-openimageio python3-venv
  librsvg2-dev libcairo2-dev
  patchelf   # scripts/package.sh: renames the libraries a release bundle carries
  locales    # a decimal-comma locale (de_DE), for the tests that read numbers under a host's locale
)

# The Natron conformance tests (tests/golden, natron.*) run where the headless
# Natron of ../shared/hosts/natron is present: install what it links to (its
# own script, plus libwayland-egl1, which its list misses).
here="$(cd "$(dirname "$0")/.." && pwd)"
natron="$here/../shared/hosts/natron"
if [ -x "$natron/install-runtime.sh" ]; then
  packages+=(libwayland-egl1)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Open Job Description's CLI (openjd check / openjd run), for the farm tests
# (tests/farm) and for running `celfx job` bundles here: a pinned version in a
# project-local virtual environment (git-ignored), which CMake finds
# (CELFX_OPENJD). Re-running keeps it when that version is already there.
openjd_version="0.8.0"
openjd_venv="$here/.venv-openjd"
openjd_cli() {
  if [ "$("$openjd_venv/bin/python" -m pip show openjd-cli 2>/dev/null | sed -n 's/^Version: //p')" = "$openjd_version" ]; then
    echo "install-deps: openjd-cli $openjd_version present ($openjd_venv)"
    return
  fi
  echo "install-deps: installing openjd-cli $openjd_version into $openjd_venv"
  /usr/bin/python3 -m venv "$openjd_venv" &&
    "$openjd_venv/bin/python" -m pip install -q "openjd-cli==$openjd_version" ||
    echo "install-deps: openjd-cli not installed; the farm tests that run openjd will be skipped"
}

# A host may run plugins under a locale whose decimal point is a comma:
# tests/core/io (ParseNumber) checks parameter text under de_DE.UTF-8.
decimal_comma_locale() {
  if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
    $SUDO localedef -i de_DE -f UTF-8 de_DE.UTF-8 ||
      echo "install-deps: de_DE.UTF-8 not generated; ParseNumber's locale test will be skipped"
  fi
}

natron_runtime() {
  if [ -x "$natron/install-runtime.sh" ]; then
    bash "$natron/install-runtime.sh" || echo "install-deps: Natron runtime incomplete; natron.* tests will fail"
  fi
}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all packages present"
  decimal_comma_locale
  natron_runtime
  openjd_cli
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
decimal_comma_locale
natron_runtime
openjd_cli
