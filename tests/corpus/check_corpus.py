#!/usr/bin/env python3
"""Runs ../shared/tools/run-corpus.py over the PRISM corpus and fails if any case gives a wrong
answer or the pass count drops below the floor recorded in floor.txt. Exit 77 (ctest: skipped)
when the corpus is not beside the repository."""
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
tool, shared = sys.argv[1], sys.argv[2]
runner = os.path.join(shared, "tools", "run-corpus.py")
manifest = os.path.join(shared, "prism-corpus", "MANIFEST.tsv")
if not os.path.exists(runner) or not os.path.exists(manifest):
    print("check_corpus: skipped: needs ../shared/prism-corpus and ../shared/tools (not in a clone): "
          "no corpus at %s" % shared)
    sys.exit(77)
floor = int(open(os.path.join(here, "floor.txt")).read().split()[0])
p = subprocess.run([sys.executable, runner, "--tool", tool, "--manifest", manifest,
                    "--root", os.path.join(shared, "prism-corpus"), "--jobs", "2", "--timeout", "120"],
                   capture_output=True, text=True)
sys.stdout.write(p.stdout)
sys.stderr.write(p.stderr)
m = re.search(r"corpus: (\d+) passed, (\d+) failed, (\d+) skipped", p.stdout)
if not m:
    print("check_corpus: no summary line from run-corpus.py")
    sys.exit(1)
passed, failed = int(m.group(1)), int(m.group(2))
if failed:
    print("check_corpus: %d wrong answer(s): the bar is zero" % failed)
    sys.exit(1)
if passed < floor:
    print("check_corpus: %d passed, below the floor of %d (tests/corpus/floor.txt)" % (passed, floor))
    sys.exit(1)
print("check_corpus: %d passed (floor %d), 0 failed" % (passed, floor))
