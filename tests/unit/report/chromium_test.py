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

# A check folder with a Pareto curve (multi(Pmax=? [..], Pmax=? [..])) and its report.
check = os.path.join(WORK, "chromium-check")
shutil.rmtree(check, ignore_errors=True)
cases = os.path.join(SRC, "tests", "cli", "cases")
run(["check", os.path.join(cases, "multi.prism"), "--props", os.path.join(cases, "multi.props"),
     "--out", check, "--quiet"])
run(["report", check, "--quiet"])
check_page = os.path.join(check, "report", "index.html")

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
  // The schedule chart's x-axis in clock time: the <text> elements of its SVG, as this
  // browser parses the picture it shows.
  var clock = [], fig = document.getElementById('schedule');
  if (fig) {
    var src = fig.querySelector('img').getAttribute('src');
    var svg = new DOMParser().parseFromString(atob(src.split(',')[1]), 'image/svg+xml');
    var texts = svg.getElementsByTagName('text');
    for (var j = 0; j < texts.length; ++j) {
      var s = texts[j].textContent.trim();
      if (/^[0-2][0-9]:[0-5][0-9]$/.test(s) || /^clock time/.test(s)) clock.push(s);
    }
  }
  document.body.setAttribute('data-clock', clock.join(','));
  document.body.setAttribute('data-probe', 'images ' + ok + '/' + imgs.length +
                             ' errors ' + window.__errors.length + ' ' + window.__errors.join('|'));
});
</script>"""

flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         "--no-first-run", "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
         "--virtual-time-budget=10000"]


def probe_page(page, at_least, what):
    """Opens the page in Chromium: every image decoded, no errors; returns the image count."""
    html = open(page).read()
    images = len(re.findall(r"<img ", html))
    if images < at_least:
        sys.exit(f"FAIL: {page} has {images} images, expected {what}")
    probe = os.path.join(os.path.dirname(page), "probe.html")
    open(probe, "w").write(html.replace("<head>", "<head>\n" + PROBE, 1))
    p = subprocess.run([chromium, *flags, "--dump-dom", "file://" + probe], capture_output=True,
                       text=True, timeout=120)
    m = re.search(r'data-probe="images (\d+)/(\d+) errors (\d+)([^"]*)"', p.stdout)
    if not m:
        sys.exit(f"FAIL: the probe did not run on {page} (exit {p.returncode})\n{p.stderr[-3000:]}")
    ok, total, errors, detail = int(m.group(1)), int(m.group(2)), int(m.group(3)), m.group(4)
    if total != images or ok != total:
        sys.exit(f"FAIL: {page}: {ok} of {total} images decoded ({images} in the page)")
    if errors:
        sys.exit(f"FAIL: {errors} errors in {page}: {detail}")
    console = [l for l in p.stderr.splitlines() if "CONSOLE" in l and "probe" not in l]
    if console:
        sys.exit(f"FAIL: console messages in {page}:\n" + "\n".join(console))
    os.remove(probe)
    return ok, total, p.stdout


ok, total, dom = probe_page(page, 3, "the study, building and schedule")
# The reduced building's period starts at 00:00 with 1 h steps: its chart's x-axis must read
# clock times across the day (every step or every other one), under the label "clock time".
c = re.search(r'data-clock="([^"]*)"', dom)
clock = c.group(1).split(",") if c and c.group(1) else []
times = [x for x in clock if not x.startswith("clock time")]
if not any(x.startswith("clock time") for x in clock) or \
        not {"00:00", "08:00", "12:00", "20:00"} <= set(times):
    sys.exit(f"FAIL: the schedule chart shows no clock time on its x-axis: {clock}")
check_ok, _, _ = probe_page(check_page, 1, "the Pareto curve")
check_html = open(check_page).read()
for needed in ("Pareto curve of result 4", "Pmax=? [ F &quot;A&quot; ]"):
    if needed not in check_html:
        sys.exit(f"FAIL: the check report does not show {needed!r}")
# A robustness folder (issue 16): the school with a failing robot, Monte Carlo so that the
# bars carry intervals; the page must hold both robustness pictures, decoded.
rob = os.path.join(WORK, "chromium-robustness")
shutil.rmtree(rob, ignore_errors=True)
run(["robustness", os.path.join(cases, "robustness_school.yaml"), "--schedule",
     os.path.join(cases, "robustness_school.csv"), "--method", "monte-carlo", "--samples", "2000",
     "--out", rob, "--quiet"])
run(["report", rob, "--quiet"])
rpage = os.path.join(rob, "report", "index.html")
rhtml = open(rpage).read()
for pid in ("robustness-violation", "robustness-fan"):
    if not re.search(r'<figure id="%s">\n<img class="picture"[^>]*src="data:image/svg\+xml;base64,'
                     % pid, rhtml):
        sys.exit(f"FAIL: the robustness page has no picture {pid}")
rimages, _, _ = probe_page(rpage, 2, "the two robustness pictures")
for pid in ("robustness-violation", "robustness-fan"):
    svg = open(os.path.join(rob, "report", pid + ".svg")).read()
    if "<path" not in svg and "<rect" not in svg:
        sys.exit(f"FAIL: {pid}.svg draws nothing")


def screenshot(page, name, height):
    shot = os.path.join(WORK, name)
    if os.path.exists(shot):
        os.remove(shot)
    subprocess.run([chromium, *flags, f"--window-size=1280,{height}", "--screenshot=" + shot,
                    "file://" + page], capture_output=True, text=True, timeout=120)
    if not os.path.exists(shot) or os.path.getsize(shot) < 10000:
        sys.exit(f"FAIL: no screenshot of {page}")
    return shot


shot = screenshot(page, "report-screenshot.png", 3200)
screenshot(check_page, "check-report-screenshot.png", 1100)
screenshot(rpage, "report-robustness-screenshot.png", 3600)
print(f"ok: {ok}/{total} images (check report: {check_ok}, robustness: {rimages}), no errors, "
      f"{len(times)} clock times on the schedule's axis; screenshot {shot}")
