#!/usr/bin/env python3
"""Renders DIR/report.html in headless Chromium and checks what a reader would see
(issue 3, docs/plots.md).

Usage: check_report.py DIR [--heading TEXT]... [--screenshot OUT.png]

  * Chromium must be installed (Debian package chromium; setup.sh installs it):
    without it the check FAILS, it is not skipped.
  * The DOM after loading (--dump-dom of a copy with a probe script appended; the
    report itself has no script) has every --heading among its <h2> headings, and
    every inlined plot decoded (naturalWidth > 0): as many <img> as DIR has PNG plots.
  * A screenshot of the top of the page (1280 x 5000 px) is not blank: some text, and
    the plots' series colours painted (the page's CSS uses none of them).
Exit 0 when all hold; otherwise prints each failure and exits 1.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngtool  # noqa: E402

SERIES_BLUE = b"\x00\x72\xb2"       # plot_palette() 3
SERIES_VERMILLION = b"\xd5\x5e\x00"  # plot_palette() 4
PROBE = """
<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  var h2 = Array.prototype.map.call(document.querySelectorAll('h2'), function (h) { return h.textContent; });
  var out = document.createElement('pre');
  out.id = 'probe';
  out.textContent = 'IMAGES ' + ok + '/' + imgs.length + '\\nH2 ' + h2.join('|') +
                    '\\nWIDTH ' + document.documentElement.scrollWidth + '\\nHEIGHT ' + document.documentElement.scrollHeight;
  document.body.appendChild(out);
});
</script>
"""

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def run(cmd, timeout=120):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout, text=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--heading", action="append", default=[])
    ap.add_argument("--screenshot", help="keep the screenshot here")
    args = ap.parse_args()
    report = os.path.join(args.dir, "report.html")
    if not os.path.isfile(report):
        fail("%s was not written" % report)
        return 1
    browser = chromium()
    if not browser:
        fail("chromium is not installed, so report.html cannot be rendered: apt-get install chromium "
             "(setup.sh installs it)")
        return 1
    common = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
              "--disable-extensions", "--mute-audio"]
    with tempfile.TemporaryDirectory() as tmp:
        # 1. The DOM as rendered, from a probed copy (data: URIs make the copy complete).
        with open(report, encoding="utf-8") as f:
            html = f.read()
        if "<script" in html:
            fail("report.html carries a script (it should be static)")
        probed = os.path.join(tmp, "probed.html")
        with open(probed, "w", encoding="utf-8") as f:
            f.write(html.replace("</body>", PROBE + "</body>"))
        r = run(common + ["--user-data-dir=" + os.path.join(tmp, "profile1"), "--window-size=1280,2000",
                          "--virtual-time-budget=3000",
                          "--dump-dom", "file://" + probed])
        m = re.search(r"IMAGES (\d+)/(\d+)\s+H2 (.*)\s+WIDTH (\d+)\s+HEIGHT (\d+)", r.stdout)
        if r.returncode != 0 or not m:
            fail("chromium --dump-dom gave no result (exit %d): %s" % (r.returncode, r.stderr[-2000:]))
            return 1
        loaded, total = int(m.group(1)), int(m.group(2))
        headings = m.group(3).split("|")
        pngs = [f for f in os.listdir(args.dir) if f.endswith(".png")]
        if total != len(pngs):
            fail("report.html shows %d images; %s holds %d PNG plots" % (total, args.dir, len(pngs)))
        if loaded != total:
            fail("only %d of %d inlined plots decoded in chromium" % (loaded, total))
        for h in args.heading:
            if h not in headings:
                fail("heading %r not rendered (have %s)" % (h, headings))
        if int(m.group(4)) > 1280 + 1:
            fail("the page is wider than the window: %s px (a table or plot overflows)" % m.group(4))
        print("rendered: %d/%d plots decoded, %d headings, page %s x %s px" %
              (loaded, total, len(headings), m.group(4), m.group(5)))

        # 2. A screenshot of the page itself.
        shot = args.screenshot or os.path.join(tmp, "report.png")
        r = run(common + ["--user-data-dir=" + os.path.join(tmp, "profile2"), "--window-size=1280,5000",
                          "--screenshot=" + shot, "file://" + os.path.abspath(report)])
        if r.returncode != 0 or not os.path.isfile(shot):
            fail("chromium --screenshot failed (exit %d): %s" % (r.returncode, r.stderr[-2000:]))
            return 1
        w, h, rows = pngtool.read_png(shot)
        if (w, h) != (1280, 5000):
            fail("screenshot is %dx%d, expected 1280x5000" % (w, h))
        white = dark = blue = vermillion = 0
        for row in rows:
            for i in range(0, len(row), 3):
                px = row[i:i + 3]
                if px == b"\xff\xff\xff":
                    white += 1
                elif px == SERIES_BLUE:
                    blue += 1
                elif px == SERIES_VERMILLION:
                    vermillion += 1
                elif px[0] < 80 and px[1] < 80 and px[2] < 80:
                    dark += 1
        n = w * h
        print("screenshot: %.1f %% white, %.2f %% dark text, %d blue and %d vermillion plot pixels" %
              (100.0 * white / n, 100.0 * dark / n, blue, vermillion))
        if white > 0.99 * n:
            fail("the rendered page is blank")
        if dark < 0.002 * n:
            fail("hardly any text rendered (%d dark pixels)" % dark)
        if blue < 500 or vermillion < 500:
            fail("the plots are not painted in the screenshot (%d blue, %d vermillion pixels)" % (blue, vermillion))
    if failures:
        print("check_report: %d problems" % len(failures))
        return 1
    print("report.html ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
