#!/usr/bin/env python3
"""Opens recur report's HTML pages in headless Chromium (Debian's chromium) -- a sweep's, and a
robustness folder's with its two pictures (violation probability per room, fan chart): no
console or load errors, every image decoded, and screenshots saved as test artefacts. Exits 77 (ctest: skipped)
when chromium is not installed.

usage: chromium_test.py RECUR SOURCE_DIR WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

RECUR, SRC, WORK = sys.argv[1:4]
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if not chromium:
    print("SKIP: chromium is not installed (apt-get install chromium)")
    sys.exit(77)

SCENARIO = os.path.join(SRC, "examples", "reduced.yaml")
sweep = os.path.join(WORK, "chromium-sweep")
shutil.rmtree(sweep, ignore_errors=True)


def run(args):
    p = subprocess.run([RECUR] + args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: recur {' '.join(args)}: exit {p.returncode}\n{p.stderr}")


run(["sweep", SCENARIO, "--grid", "2", "--a-bit", "10,316", "--pr", "0.04,0.1", "--out", sweep,
     "--quiet"])
run(["report", sweep, "--quiet"])
folder = os.path.join(sweep, "report")
page = os.path.join(folder, "index.html")
html = open(page).read()
images = len(re.findall(r"<img ", html))
if images < 3:
    sys.exit(f"FAIL: the page has {images} images, expected the study, building and schedule")

# A copy of the page with a probe first in <head>: it records errors (script errors, console
# errors, resources that fail to load) and, after load, how many images decoded.
PROBE = """<script>
window.__errors = [];
window.addEventListener('error', function (e) {
  window.__errors.push((e.target && e.target.tagName ? e.target.tagName + ' ' : '') +
                       (e.message || 'load error'));
}, true);
var __ce = console.error;
console.error = function () { window.__errors.push('console.error ' +
  Array.prototype.join.call(arguments, ' ')); __ce.apply(console, arguments); };
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.body.setAttribute('data-probe', 'images ' + ok + '/' + imgs.length +
                             ' errors ' + window.__errors.length + ' ' + window.__errors.join('|'));
});
</script>"""
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         "--no-first-run", "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
         "--virtual-time-budget=10000"]


def check_page(folder, html, images):
    """Opens the page with the probe; every image must decode, with no error or console line."""
    probe = os.path.join(folder, "probe.html")
    open(probe, "w").write(html.replace("<head>", "<head>\n" + PROBE, 1))
    p = subprocess.run([chromium, *flags, "--dump-dom", "file://" + probe], capture_output=True,
                       text=True, timeout=120)
    m = re.search(r'data-probe="images (\d+)/(\d+) errors (\d+)([^"]*)"', p.stdout)
    if not m:
        sys.exit(f"FAIL: the probe did not run (exit {p.returncode})\n{p.stderr[-3000:]}")
    ok, total, errors, detail = int(m.group(1)), int(m.group(2)), int(m.group(3)), m.group(4)
    if total != images or ok != total:
        sys.exit(f"FAIL: {ok} of {total} images decoded ({images} in the page)")
    if errors:
        sys.exit(f"FAIL: {errors} errors in the page: {detail}")
    console = [l for l in p.stderr.splitlines() if "CONSOLE" in l and "probe" not in l]
    if console:
        sys.exit("FAIL: console messages:\n" + "\n".join(console))
    os.remove(probe)
    return ok, total


ok, total = check_page(folder, html, images)

# A robustness folder (issue 16): the school with a failing robot, Monte Carlo so that the
# bars carry intervals; the page must hold both robustness pictures, decoded.
rob = os.path.join(WORK, "chromium-robustness")
shutil.rmtree(rob, ignore_errors=True)
CASES = os.path.join(SRC, "tests", "cli", "cases")
run(["robustness", os.path.join(CASES, "robustness_school.yaml"), "--schedule",
     os.path.join(CASES, "robustness_school.csv"), "--method", "monte-carlo", "--samples", "2000",
     "--out", rob, "--quiet"])
run(["report", rob, "--quiet"])
rfolder = os.path.join(rob, "report")
rhtml = open(os.path.join(rfolder, "index.html")).read()
for pid in ("robustness-violation", "robustness-fan"):
    if not re.search(r'<figure id="%s">\n<img class="picture"[^>]*src="data:image/svg\+xml;base64,'
                     % pid, rhtml):
        sys.exit(f"FAIL: the robustness page has no picture {pid}")
rimages = len(re.findall(r"<img ", rhtml))
check_page(rfolder, rhtml, rimages)
for pid in ("robustness-violation", "robustness-fan"):
    svg = open(os.path.join(rfolder, pid + ".svg")).read()
    if "<path" not in svg and "<rect" not in svg:
        sys.exit(f"FAIL: {pid}.svg draws nothing")

shot = os.path.join(WORK, "report-screenshot.png")
if os.path.exists(shot):
    os.remove(shot)
subprocess.run([chromium, *flags, "--window-size=1280,3200", "--screenshot=" + shot,
                "file://" + page], capture_output=True, text=True, timeout=120)
if not os.path.exists(shot) or os.path.getsize(shot) < 10000:
    sys.exit("FAIL: no screenshot")
rshot = os.path.join(WORK, "report-robustness-screenshot.png")
subprocess.run([chromium, *flags, "--window-size=1280,3600", "--screenshot=" + rshot,
                "file://" + os.path.join(rfolder, "index.html")], capture_output=True, text=True,
               timeout=120)
if not os.path.exists(rshot) or os.path.getsize(rshot) < 10000:
    sys.exit("FAIL: no screenshot of the robustness page")
print(f"ok: {ok}/{total} images, no errors; screenshot {shot}; robustness page {rimages} images, "
      f"screenshot {rshot}")
