#!/usr/bin/env python3
"""Plots the gingiva cut's sweep (the table that cut_gingiva prints) as an SVG: the normalised
curvature-variance energy of each admissible plane against its height, the threshold, the chosen
plane and the cut. Standard library only. Usage: cut_gingiva SCAN OUT.ply | plot_sweep_energy.py OUT.svg
"""
import re
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: cut_gingiva SCAN OUT.ply | plot_sweep_energy.py OUT.svg")
    planes, chosen, cut = [], None, None
    for line in sys.stdin:
        fields = line.split()
        if len(fields) >= 6 and re.match(r"^-?\d+(\.\d+)?$", fields[0]):
            height, admissible, energy = float(fields[0]), fields[3] == "yes", fields[5]
            if admissible and energy != "nan":
                planes.append((height, float(energy)))
                if "chosen" in line:
                    chosen = planes[-1]
        m = re.match(r"^cut at (-?\d+(\.\d+)?) mm", line)
        if m:
            cut = float(m.group(1))
    if not planes:
        sys.exit("plot_sweep_energy: no admissible plane in the input")
    w, h, left, right, top, bottom = 640, 360, 60, 20, 20, 50
    lo = min(p[0] for p in planes) - 1
    hi = max(0.0, max(p[0] for p in planes))
    x = lambda v: left + (hi - v) / (hi - lo) * (w - left - right)  # height decreases to the right
    y = lambda e: top + (1 - e) * (h - top - bottom)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (w, h),
           '<rect width="100%" height="100%" fill="white"/>']
    # axes with ticks every 5 mm and every 0.25
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, h - bottom, w - right, h - bottom))
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, top, left, h - bottom))
    t = 0
    while t >= lo:
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="black"/>' % (x(t), h - bottom, x(t), h - bottom + 4))
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (x(t), h - bottom + 18, t))
        t -= 5
    for e in (0, 0.25, 0.5, 0.75, 1):
        out.append('<text x="%d" y="%.1f" text-anchor="end">%.2f</text>' % (left - 6, y(e) + 4, e))
    out.append('<text x="%d" y="%d" text-anchor="middle">plane height above the occlusal plane (mm)</text>'
               % ((left + w - right) / 2, h - 12))
    out.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">normalised energy</text>'
               % ((top + h - bottom) / 2, (top + h - bottom) / 2))
    # the threshold, the cut, the energy curve, the chosen plane
    out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="grey" stroke-dasharray="5,4"/>'
               % (left, y(0.5), w - right, y(0.5)))
    out.append('<text x="%d" y="%.1f" text-anchor="end" fill="grey">threshold 0.5</text>' % (w - right - 4, y(0.5) - 5))
    if cut is not None:
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#c03030" stroke-dasharray="3,3"/>'
                   % (x(cut), top, x(cut), h - bottom))
        out.append('<text x="%.1f" y="%d" fill="#c03030">cut at %g mm</text>' % (x(cut) + 4, top + 12, cut))
    out.append('<polyline fill="none" stroke="#2060c0" stroke-width="2" points="%s"/>'
               % " ".join("%.1f,%.1f" % (x(a), y(e)) for a, e in planes))
    for a, e in planes:
        out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="#2060c0"/>' % (x(a), y(e)))
    if chosen:
        out.append('<circle cx="%.1f" cy="%.1f" r="7" fill="none" stroke="#c03030" stroke-width="2"/>'
                   % (x(chosen[0]), y(chosen[1])))
        out.append('<text x="%.1f" y="%.1f" fill="#c03030">chosen plane</text>' % (x(chosen[0]) + 10, y(chosen[1]) - 10))
    out.append("</svg>")
    with open(sys.argv[1], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
