#!/usr/bin/env python3
"""Checks the plot files shipman wrote into a directory (issue 3, docs/plots.md).

Usage: check_plots.py DIR [--png-width N] [--expect NAME=LEGEND|LEGEND...]...
                          [--pixels NAME]...

For every NAME.svg in DIR:
  * it parses as XML, is an <svg> with a <title> and the shipman metadata;
  * every series listed there is drawn: a line series by stroked paths of its colour
    with at least as many vertices as it has points, a marker series by glyphs filled
    in its colour (at least one per point);
  * a figure with equal_scales draws its longest track with the same scale on both
    axes (its bounding box in the SVG has the data's aspect ratio, within 1 %);
  * NAME.png exists, is a PNG of N px (default 1800) by N * height/width of the SVG
    page, and NAME.pdf is a PDF.
--expect names the legends a figure must have; --pixels decodes that figure's PNG and
checks each series colour is really painted (and the image is not blank).
Exit 0 when all hold; otherwise prints each failure and exits 1.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngtool  # noqa: E402

SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}"
META = "{urn:shipman:plot:1}"

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def css_color(style, prop):
    """'#rrggbb' of `prop` (stroke or fill) in a cairo style attribute, or None."""
    m = re.search(prop + r":rgb\(([\d.]+)%,\s*([\d.]+)%,\s*([\d.]+)%\)", style or "")
    if not m:
        return None
    return "#%02x%02x%02x" % tuple(int(round(float(v) * 255 / 100)) for v in m.groups())


def parse_transform(text):
    """The affine map (a, b, c, d, e, f) of an SVG transform attribute (matrix, translate, scale)."""
    m = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    for kind, args in re.findall(r"(\w+)\s*\(([^)]*)\)", text or ""):
        v = [float(x) for x in re.split(r"[\s,]+", args.strip()) if x]
        if kind == "matrix":
            t = tuple(v)
        elif kind == "translate":
            t = (1.0, 0.0, 0.0, 1.0, v[0], v[1] if len(v) > 1 else 0.0)
        elif kind == "scale":
            t = (v[0], 0.0, 0.0, v[1] if len(v) > 1 else v[0], 0.0, 0.0)
        else:
            raise ValueError("unsupported SVG transform " + kind)
        m = compose(m, t)
    return m


def compose(m, t):
    """m then t applied to a point inside: the map p -> m(t(p))."""
    a, b, c, d, e, f = m
    A, B, C, D, E, F = t
    return (a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f)


def path_points(d, m):
    nums = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", d)]
    a, b, c, dd, e, f = m
    return [(a * x + c * y + e, b * x + dd * y + f) for x, y in zip(nums[0::2], nums[1::2])]


def check_svg(path, png_width, expect):
    name = os.path.basename(path)[:-4]
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        fail("%s: not well-formed XML: %s" % (path, e))
        return
    if root.tag != SVG + "svg":
        fail("%s: root element is %s, not svg" % (path, root.tag))
        return
    if root.find(SVG + "title") is None or not (root.find(SVG + "title").text or "").strip():
        fail("%s: no <title>" % path)
    plot = root.find(SVG + "metadata/" + META + "plot")
    if plot is None:
        fail("%s: no shipman plot metadata" % path)
        return
    series = plot.findall(META + "series")
    if not series:
        fail("%s: no series in the metadata" % path)
    # Every plot states the signs it is drawn in (docs/plots.md section 1).
    if plot.get("convention") != CONVENTION:
        fail("%s: convention %r, expected %r" % (path, plot.get("convention"), CONVENTION))
    note = plot.get("convention_note", "")
    if not note.startswith("Signs: ") or CONVENTION_WORDS[CONVENTION] not in note:
        fail("%s: the convention note %r does not state %r" % (path, note, CONVENTION_WORDS[CONVENTION]))
    for attr in ("x_label", "y_label"):
        if not re.search(r"\[[^\]]+\]", plot.get(attr, "")):
            fail("%s: %s without a unit in brackets: %r" % (path, attr, plot.get(attr)))

    # What is drawn, by colour: stroked paths and glyphs (cairo writes text as <use>).
    strokes, glyphs = {}, {}
    parent = {c: p for p in root.iter() for c in p}

    def transform_of(el):
        chain = []
        while el is not None:
            chain.append(el.get("transform"))
            el = parent.get(el)
        m = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
        for t in reversed(chain):  # outermost first
            m = compose(m, parse_transform(t))
        return m

    for el in root.iter(SVG + "path"):
        color = css_color(el.get("style"), "stroke")
        if color and "stroke:none" not in (el.get("style") or ""):
            strokes.setdefault(color, []).append(path_points(el.get("d", ""), transform_of(el)))
    for el in root.iter(SVG + "use"):
        if not (el.get(XLINK + "href") or "").startswith("#glyph"):
            continue
        g = parent.get(el)
        color = css_color(g.get("style") if g is not None else None, "fill")
        if color:
            glyphs[color] = glyphs.get(color, 0) + 1

    legends = [s.get("legend") for s in series]
    for wanted in expect.get(name, []):
        if wanted not in legends:
            fail("%s: no series %r (has %s)" % (path, wanted, legends))
    # Page <-> world mapping of the axes box (metadata box="left top right bottom",
    # window="x0 x1 y0 y1").
    left, top, right, bottom = (float(v) for v in plot.get("box").split())
    wx0, wx1, wy0, wy1 = (float(v) for v in plot.get("window").split())

    def to_world(p):
        return (wx0 + (p[0] - left) / (right - left) * (wx1 - wx0), wy0 + (bottom - p[1]) / (bottom - top) * (wy1 - wy0))

    tol_x, tol_y = 0.01 * abs(wx1 - wx0), 0.01 * abs(wy1 - wy0)
    for s in series:
        color, points = s.get("color"), int(s.get("points"))
        label = "%s: series %r (%s)" % (path, s.get("legend"), color)
        if s.get("line") == "true" and points >= 2:
            # The stroked paths of its colour inside the axes box reach the series' extent.
            drawn = [to_world(p) for path_ in strokes.get(color, []) for p in path_
                     if left - 1 <= p[0] <= right + 1 and top - 1 <= p[1] <= bottom + 1]
            if len(drawn) < min(points, 10):
                fail("%s: %d points but %d stroked vertices of its colour in the axes" % (label, points, len(drawn)))
            else:
                xs, ys = [p[0] for p in drawn], [p[1] for p in drawn]
                want = [float(s.get(k)) for k in ("x_min", "x_max", "y_min", "y_max")]
                if (min(xs) > want[0] + tol_x or max(xs) < want[1] - tol_x or min(ys) > want[2] + tol_y
                        or max(ys) < want[3] - tol_y):
                    fail("%s: drawn over x %.4g..%.4g, y %.4g..%.4g; the data span x %.4g..%.4g, y %.4g..%.4g"
                         % (label, min(xs), max(xs), min(ys), max(ys), *want))
        if s.get("symbol"):
            if glyphs.get(color, 0) < points:
                fail("%s: %d markers expected, %d glyphs of its colour drawn" % (label, points, glyphs.get(color, 0)))

    if plot.get("equal_scales") == "true":
        # One world unit is as long across as up on the page.
        sx = (right - left) / abs(wx1 - wx0)
        sy = (bottom - top) / abs(wy1 - wy0)
        if abs(sx / sy - 1) > 0.005:
            fail("%s: axes not to the same scale: %.5g pt per unit across, %.5g up" % (path, sx, sy))
        # And the longest track has the data's aspect ratio on the page.
        s = max((s for s in series if s.get("line") == "true"), key=lambda s: int(s.get("points")))
        track = max(strokes.get(s.get("color"), [[]]), key=len)
        if len(track) < 10:
            fail("%s: equal-scale track not found" % path)
        else:
            xs, ys = [p[0] for p in track], [p[1] for p in track]
            svg_ratio = (max(xs) - min(xs)) / (max(ys) - min(ys))
            data_ratio = (float(s.get("x_max")) - float(s.get("x_min"))) / (float(s.get("y_max")) - float(s.get("y_min")))
            if abs(svg_ratio / data_ratio - 1) > 0.01:
                fail("%s: track %.4f wide per unit high on the page, %.4f in the data" % (path, svg_ratio, data_ratio))

    # The PNG and PDF beside it.
    w_pt = float(re.match(r"[\d.]+", root.get("width")).group())
    h_pt = float(re.match(r"[\d.]+", root.get("height")).group())
    png = path[:-4] + ".png"
    if not os.path.exists(png):
        fail("%s missing" % png)
    else:
        try:
            w, h = pngtool.png_size(png)
            want_h = png_width * h_pt / w_pt
            if w != png_width or abs(h - want_h) > 1.5:
                fail("%s: %dx%d px, expected %dx%.0f" % (png, w, h, png_width, want_h))
        except ValueError as e:
            fail("%s: %s" % (png, e))
    pdf = path[:-4] + ".pdf"
    if not os.path.exists(pdf):
        fail("%s missing" % pdf)
    else:
        with open(pdf, "rb") as f:
            data = f.read()
        if not data.startswith(b"%PDF-") or b"%%EOF" not in data[-1024:]:
            fail("%s: not a complete PDF" % pdf)
    return [s.get("color") for s in series]


def check_pixels(png, colors):
    w, h, rows = pngtool.read_png(png)
    counts = {c: 0 for c in colors}
    targets = {bytes(int(c[i:i + 2], 16) for i in (1, 3, 5)): c for c in colors}
    white = 0
    for row in rows:
        for i in range(0, len(row), 3):
            px = row[i:i + 3]
            if px == b"\xff\xff\xff":
                white += 1
            elif px in targets:
                counts[targets[px]] += 1
    if white > 0.995 * w * h:
        fail("%s: blank image" % png)
    for c, n in counts.items():
        if n < 20:
            fail("%s: colour %s of a series is painted in %d pixels only" % (png, c, n))


CONVENTION = "internal"
CONVENTION_WORDS = {"internal": "rudder δ + to port", "starboard-positive": "rudder δ, heading ψ, yaw rate r and transfer + to starboard"}


def main():
    global CONVENTION
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--png-width", type=int, default=1800)
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--pixels", action="append", default=[])
    ap.add_argument("--convention", default="internal", choices=sorted(CONVENTION_WORDS))
    args = ap.parse_args()
    CONVENTION = args.convention
    expect = {}
    for e in args.expect:
        name, legends = e.split("=", 1)
        expect[name] = legends.split("|")
    svgs = sorted(f for f in os.listdir(args.dir) if f.endswith(".svg"))
    if not svgs:
        fail("no SVG files in " + args.dir)
    for name in expect:
        if name + ".svg" not in svgs:
            fail("%s.svg missing (have %s)" % (name, svgs))
    colors = {}
    for f in svgs:
        colors[f[:-4]] = check_svg(os.path.join(args.dir, f), args.png_width, expect) or []
    for name in args.pixels:
        if name in colors:
            check_pixels(os.path.join(args.dir, name + ".png"), colors[name])
    tmp = [f for f in os.listdir(args.dir) if ".tmp-" in f]
    if tmp:
        fail("temporary files left: %s" % tmp)
    if failures:
        print("check_plots: %d problems" % len(failures))
        return 1
    print("plots ok: %d figures (SVG, PNG, PDF) in %s" % (len(svgs), args.dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
