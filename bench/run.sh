#!/usr/bin/env bash
# bench/run.sh RECUR [options] [EXAMPLE.yaml ...]: see bench/README.md (a wrapper of run.py).
set -euo pipefail
recur="${1:?usage: bench/run.sh path/to/recur [--grids 1,2,3,4] [--limit S] [EXAMPLE.yaml ...]}"
shift
exec python3 "$(dirname "$0")/run.py" --recur "$recur" "$@"
