#!/usr/bin/env bash
# Builds the Python module `btcheck` (Release, in build/release) and puts it on the path of a
# Python 3.11 interpreter: a btcheck.pth file in that interpreter's user site-packages names
# build/release/python, so `import btcheck` works from any folder. Needs only Debian's packages
# (tools/install-deps.sh). docs/python.md.
# Usage: tools/install-python.sh [PYTHON]      (default: /usr/bin/python3, Debian's)
set -euo pipefail
cd "$(dirname "$0")/.."
python="${1:-/usr/bin/python3}"
[ -x "$python" ] || python="$(command -v "$python" || true)"
[ -n "$python" ] || { echo "install-python.sh: no interpreter ${1:-/usr/bin/python3}" >&2; exit 2; }
version="$("$python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
if [ "$version" != "3.11" ]; then
  echo "install-python.sh: $python is Python $version; the module is built for 3.11" >&2
  exit 2
fi
# BTCHECK_BUILD_DIR: another build folder (a developer's build/dev, say).
build="$(realpath -m "${BTCHECK_BUILD_DIR:-build/release}")"
# The build's other options are left as they are (quickstart.sh and test.sh configure them).
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBTCHECK_BUILD_PYTHON=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target _btcheck
site="$("$python" -m site --user-site)"
mkdir -p "$site"
echo "$build/python" > "$site/btcheck.pth"
# Checked from another folder, so that the checkout's python/ is not what is imported.
(cd / && "$python" -c 'import btcheck; print("btcheck", btcheck.__version__, "for", __import__("sys").executable, "from", btcheck.__file__)')
