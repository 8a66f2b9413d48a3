#!/usr/bin/env bash
# The demo: what ov9d sees in the bundled example objects. (Rendering comes with issue 4.)
set -euo pipefail
ov9d=${1:-build/ov9d}
here=$(cd "$(dirname "$0")" && pwd)
"$ov9d" --version
"$ov9d" info "$here/objects/objectset.json"
