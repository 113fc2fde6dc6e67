#!/usr/bin/env bash
# Static analysis over recur's sources; warnings are errors, false positives are listed with
# their reasons in tools/cppcheck-suppressions.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
cppcheck --std=c++20 --enable=warning,performance,portability --error-exitcode=1 --inline-suppr -q \
  --suppressions-list=tools/cppcheck-suppressions.txt -I src src/recur src/cli
echo "cppcheck: no findings"
