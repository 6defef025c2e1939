#!/usr/bin/env bash
# duet set-up and entry point for a fresh Debian 12 machine.
#
#   bash scripts/bootstrap.sh run    install what is missing, build, run the main job
#   bash scripts/bootstrap.sh test   install what is missing, build, run the test suite, then
#                                    the sanitizer stage (make asan; DUET_SANITIZE_STAGE=0: not)
#   bash scripts/bootstrap.sh deps   only install what is missing
#
# Needs root or sudo for apt-get. Packages already present are skipped; the
# ones it installs are printed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
what="${1:-run}"

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo_cmd=(sudo); else
    echo "bootstrap: need root or sudo to install packages" >&2; exit 1; fi
fi

mapfile -t wanted < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$here/debian-packages.txt")
missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "bootstrap: all ${#wanted[@]} Debian packages present"
fi

cd "$root"
case "$what" in
  deps) ;;
  run)  make run ;;
  test)
    # CI must have the shared benchmark data: the tests that need it fail there
    # without it (elsewhere they are reported as skipped).
    data="${DUET_DATA_DIR:-$root/../shared/data}"
    if [ "${CI:-}" = "true" ] && [ ! -d "$data" ]; then
      echo "bootstrap: CI needs the shared data at $data" >&2
      exit 1
    fi
    make test
    # Then the sanitizer stage (ASan + UBSan, build-asan/); DUET_SANITIZE_STAGE=0 skips it.
    if [ "${DUET_SANITIZE_STAGE:-1}" != 0 ]; then
      start=$(date +%s)
      make asan
      echo "bootstrap: sanitizer stage took $(($(date +%s) - start)) s"
    fi
    ;;
  *) echo "bootstrap: unknown action '$what' (run, test, deps)" >&2; exit 2 ;;
esac
