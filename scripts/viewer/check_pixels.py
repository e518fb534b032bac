#!/usr/bin/env python3
"""Checks a screenshot of the replay page against the replay (issue 13's browser test).

  check_pixels.py SHOT.png DOM.html STATE.json GRID.txt

SHOT.png  chromium's screenshot of PAGE.html#t=T
DOM.html  chromium's --dump-dom of PAGE.html#t=T&test=1: the page's layout, colours and the
          robots' cells it decoded (element m2m-test) and its script errors (element m2m-errors)
STATE.json  `m2m replay FILE --at T`: the C++ reader's robots and items at tick T
GRID.txt  `m2m map MAP --grid`: the map's rows

Checks: no script errors; the page shows tick T and decoded the same robot cells as the C++
reader; at each robot's cell centre the colour of its phase; on every station and storage cell
without a robot, the role colour near the corner and, at the centre, the item's SKU colour or the
role colour when empty. Standard library only (PNG decoded with zlib). Exit 0 pass, 1 fail.
"""
import html
import json
import re
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            if depth != 8 or color not in (2, 6) or body[12] != 0:
                raise SystemExit(f"{path}: expected 8-bit RGB(A), non-interlaced")
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, lambda x, y: tuple(rows[y][x * bpp : x * bpp + 3])


def element(dom, ident):
    m = re.search(r'<pre id="' + ident + r'">(.*?)</pre>', dom, re.S)
    return html.unescape(m.group(1)) if m else None


def main():
    shot, dom_path, state_path, grid_path = sys.argv[1:5]
    dom = open(dom_path, encoding="utf-8").read()
    state = json.load(open(state_path))
    grid = [line.rstrip("\n") for line in open(grid_path) if line.strip()]
    problems = []
    errors = element(dom, "m2m-errors")
    if errors is None or errors.strip():
        problems.append(f"script errors on the page: {errors!r}")
    test = element(dom, "m2m-test")
    if not test:
        raise SystemExit("FAIL: the page wrote no test record (did its script run?)\n" + "\n".join(problems))
    page = json.loads(test)
    tick = state["tick"]
    if page["tick"] != tick:
        problems.append(f"the page shows tick {page['tick']}, asked for {tick}")
    robot_cells = [r["cell"] for r in state["robots"]]
    if page["robots"] != robot_cells:
        problems.append(f"the page decoded robot cells {page['robots']}, the replay holds {robot_cells}")
    if page["phases"] != [r["phase"] for r in state["robots"]]:
        problems.append("the page decoded other robot phases than the replay holds")

    width, height, pixel = read_png(shot)
    lay, colors = page["layout"], page["colors"]
    cols = lay["width"]

    def at(cell, fx, fy):
        r, c = divmod(cell, cols)
        x = int(lay["left"] + (c + fx) * lay["scale"])
        y = int(lay["top"] + (r + fy) * lay["scale"])
        if not (0 <= x < width and 0 <= y < height):
            raise SystemExit(f"FAIL: cell {cell} is outside the {width}x{height} screenshot")
        return pixel(x, y)

    def expect(cell, fx, fy, want, what):
        got = at(cell, fx, fy)
        if max(abs(g - w) for g, w in zip(got, want)) > 8:
            r, c = divmod(cell, cols)
            problems.append(f"{what} at cell {cell} (row {r}, col {c}): pixel {got}, expected {tuple(want)}")

    checked = {"robots": 0, "station": 0, "storage": 0, "items": 0}
    for i, r in enumerate(state["robots"]):
        expect(r["cell"], 0.5, 0.5, colors[r["phase"]], f"robot {i} ({r['phase']})")
        checked["robots"] += 1
    items = {cell: sku for cell, sku in state["items"]}
    occupied = set(robot_cells)
    for row, text in enumerate(grid):
        for col, ch in enumerate(text):
            cell = row * cols + col
            if ch not in "es" or cell in occupied:
                continue
            role = "storage" if ch == "e" else "station"
            expect(cell, 0.1, 0.1, colors[role], role)
            checked[role] += 1
            if cell in items:
                expect(cell, 0.5, 0.5, colors["sku"][items[cell]], f"SKU {items[cell]} item")
                checked["items"] += 1
            else:
                expect(cell, 0.5, 0.5, colors[role], f"empty {role}")
    print("check_pixels: tick %d, checked %s" % (tick, ", ".join(f"{v} {k}" for k, v in checked.items())))
    if problems:
        print("FAIL:\n  " + "\n  ".join(problems[:20]) + (f"\n  ... {len(problems)} in all" if len(problems) > 20 else ""))
        return 1
    print("check_pixels: all pixels as expected, no script errors")
    return 0


if __name__ == "__main__":
    sys.exit(main())
