#!/usr/bin/env bash
# Command 1 of the README: build both FMUs and run the demonstration on the
# built-in defaults (the paper's vertical sweep through fmpy).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build-fmus.sh"
python="$("$root/scripts/venv.sh")"
"$python" "$root/examples/demo.py" "$@"
