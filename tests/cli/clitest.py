"""What the end-to-end tests of this folder share: the list of failed checks, recur run with its
standard output read as JSON, and the exit code that ctest reads."""
import json
import subprocess
import sys

failures = []


def check(cond, what):
    """Records (and prints at once, for the ctest log) a check that failed; the test goes on."""
    if not cond:
        failures.append(what)
        print("FAIL:", what)
    return cond


def run_json(recur, *args):
    """recur's exit code, its standard output as JSON (None if it is not JSON) and its stderr."""
    p = subprocess.run([recur, *args], capture_output=True, text=True)
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError:
        doc = None
    return p.returncode, doc, p.stderr


def finish(name):
    """Prints the verdict and exits 1 if any check failed."""
    print(f"{name}:", "ok" if not failures else f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)
