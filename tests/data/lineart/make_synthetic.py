#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Makes the synthetic line art of tests/data/lineart/synthetic/ (pure Python,
then oiiotool for the float normals). Deterministic; rerun to regenerate:
    python3 tests/data/lineart/make_synthetic.py
Each drawing is a pair registered pixel for pixel: *_flats.png (flat colours,
alpha = the character) and *_lines.png (black lines in the alpha), 4x4
supersampled for antialiasing."""
import math
import os
import struct
import subprocess
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "synthetic")
SS = 4


def write_png(path, w, h, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def render(path, w, h, shade):
    """shade(x, y) -> (r, g, b, a) in 0..1 for a point (x right, y down, pixels)."""
    rows = []
    for j in range(h):
        row = bytearray()
        for i in range(w):
            acc = [0.0, 0.0, 0.0, 0.0]
            for sj in range(SS):
                for si in range(SS):
                    r, g, b, a = shade(i + (si + 0.5) / SS, j + (sj + 0.5) / SS)
                    acc[0] += r * a
                    acc[1] += g * a
                    acc[2] += b * a
                    acc[3] += a
            n = SS * SS
            a = acc[3] / n
            # PNG is straight (unpremultiplied) colour.
            col = [acc[c] / acc[3] if acc[3] > 0 else 0.0 for c in range(3)]
            row += bytes([round(255 * c) for c in col] + [round(255 * a)])
        rows.append(row)
    write_png(path, w, h, rows)


def ellipse(cx, cy, rx, ry):
    return lambda x, y: ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2


def ring(f, x, y, width_px, scale):
    # |f - 1| in the normalised field, about `width_px` wide.
    return abs(math.sqrt(max(f(x, y), 0.0)) - 1.0) * scale < width_px / 2


def edge(inside_fn, x, y):
    # On the boundary of a region: a 2-pixel wide line centred on it.
    inside = inside_fn(x, y)
    return any(inside_fn(x + dx, y + dy) != inside for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)))


def blob():
    w = h = 128
    e = ellipse(64, 66, 46, 40)

    def flats(x, y):
        return (0.95, 0.62, 0.48, 1.0) if e(x, y) < 1 else (0, 0, 0, 0)

    def lines(x, y):
        return (0, 0, 0, 1.0) if ring(e, x, y, 2.0, 43) else (0, 0, 0, 0)

    render(f"{OUT}/blob_flats.png", w, h, flats)
    render(f"{OUT}/blob_lines.png", w, h, lines)

    # A guide stroke down the middle: red = vectors pointing +x (the surface
    # falls to the right there: a ridge left of centre), alpha = magnitude 1.
    def guides(x, y):
        return (1.0, 0.0, 0.0, 1.0) if abs(x - 58) < 1.5 and 40 < y < 92 else (0, 0, 0, 0)

    render(f"{OUT}/blob_guides.png", w, h, guides)


def tjunction():
    # A disc in front of a rounded slab: the slab's outline stops at the disc's
    # outline in two T-junctions.
    w, h = 192, 128
    disc = ellipse(120, 64, 40, 40)
    slab = lambda x, y: max(abs((x - 70) / 58), abs((y - 66) / 26)) ** 2

    def flats(x, y):
        if disc(x, y) < 1:
            return (0.45, 0.60, 0.90, 1.0)
        if slab(x, y) < 1:
            return (0.85, 0.80, 0.40, 1.0)
        return (0, 0, 0, 0)

    def lines(x, y):
        on_disc = ring(disc, x, y, 2.0, 40)
        on_slab = edge(lambda u, v: slab(u, v) < 1, x, y) and disc(x, y) > 1
        return (0, 0, 0, 1.0) if on_disc or on_slab else (0, 0, 0, 0)

    render(f"{OUT}/tjunction_flats.png", w, h, flats)
    render(f"{OUT}/tjunction_lines.png", w, h, lines)


def hair():
    # A spiky hair shape over a round face; the Hair matte is the hair region.
    w, h = 160, 160
    face = ellipse(80, 96, 44, 50)

    def spikes(x, y):
        # Hair: a cap over the top of the face with five spikes upwards.
        if ellipse(80, 86, 54, 48)(x, y) < 1 and y < 92:
            return True
        for k in range(5):
            bx = 36 + 22 * k
            tip_y = 14 + 10 * abs(k - 2)
            if tip_y < y < 60:
                half = 11 * (y - tip_y) / (60 - tip_y)
                tx = bx + 8 * (k - 2) * (60 - y) / 46
                if abs(x - tx) < half:
                    return True
        return False

    def hair_only(x, y):
        return spikes(x, y)

    def flats(x, y):
        if hair_only(x, y):
            return (0.90, 0.78, 0.35, 1.0)
        if face(x, y) < 1:
            return (0.96, 0.74, 0.62, 1.0)
        return (0, 0, 0, 0)

    def lines(x, y):
        is_face = lambda u, v: face(u, v) < 1 and not hair_only(u, v)
        is_hair = lambda u, v: hair_only(u, v)
        return (0, 0, 0, 1.0) if edge(is_face, x, y) or edge(is_hair, x, y) else (0, 0, 0, 0)

    def matte(x, y):
        return (1, 1, 1, 1.0) if hair_only(x, y) else (0, 0, 0, 0)

    render(f"{OUT}/hair_flats.png", w, h, flats)
    render(f"{OUT}/hair_lines.png", w, h, lines)
    render(f"{OUT}/hair_matte.png", w, h, matte)


def sphere_normals():
    # Unit normals of a sphere (x right, y up, z to the viewer) as a float EXR,
    # with flats of its disc: the relight cases.
    w = h = 96
    cx = cy = 48
    r = 40
    data = bytearray()
    for j in range(h):
        for i in range(w):
            dx, dy = (i + 0.5 - cx) / r, (cy - (j + 0.5)) / r
            d2 = dx * dx + dy * dy
            n = (dx, dy, math.sqrt(1 - d2)) if d2 < 1 else (0.0, 0.0, 1.0)
            for c in n:
                data += struct.pack(">H", round((c + 1) / 2 * 65535))
    ppm = f"{OUT}/sphere_normals.ppm"
    with open(ppm, "wb") as f:
        f.write(b"P6\n%d %d\n65535\n" % (w, h) + data)
    subprocess.run(["oiiotool", ppm, "-d", "float", "--mulc", "2", "--subc", "1", "--ch", "R,G,B,A=1.0",
                    "--compression", "zip", "-o", f"{OUT}/sphere_normals.exr"], check=True)
    os.remove(ppm)
    e = ellipse(cx, cy, r, r)
    render(f"{OUT}/sphere_flats.png", w, h, lambda x, y: (0.55, 0.75, 0.95, 1.0) if e(x, y) < 1 else (0, 0, 0, 0))


def ramp():
    # A 4x2 toon texture: rows t < 0.5 (bottom) dark rim, columns s bands.
    cols = [(0.35, 0.25, 0.5), (0.6, 0.5, 0.8), (0.6, 0.5, 0.8), (1.0, 1.0, 1.0)]
    rows = []
    for j in range(2):
        row = bytearray()
        for c in cols:
            k = 0.5 if j == 1 else 1.0  # file row 1 is the bottom (t low)
            row += bytes([round(255 * v * k) for v in c] + [255])
        rows.append(row)
    write_png(f"{OUT}/ramp_4x2.png", 4, 2, rows)
    # celfx wants every clip in the input's frame (display window): the same
    # texture as the 4x2 data window of a 96x96 frame.
    subprocess.run(["oiiotool", f"{OUT}/ramp_4x2.png", "-d", "half", "--fullsize", "96x96+0+0", "--compression", "zip",
                    "-o", f"{OUT}/ramp_4x2_in96.exr"], check=True)


def surfaces():
    # Surfaces bounded by lines, not by paint (issue 18): one outlined disc
    # with its lower half painted another colour and no line between the
    # halves (one surface); the same with a line along the colour boundary
    # (two surfaces); a face disc with an eye white bounded by its own line.
    w = h = 128
    disc = ellipse(64, 64, 46, 46)
    upper, lower = (0.95, 0.62, 0.48, 1.0), (0.45, 0.60, 0.90, 1.0)

    def two_tone(x, y):
        return (upper if y < 64 else lower) if disc(x, y) < 1 else (0, 0, 0, 0)

    def outline(x, y):
        return ring(disc, x, y, 2.0, 46)

    render(f"{OUT}/two_tone_flats.png", w, h, two_tone)
    render(f"{OUT}/two_tone_lines.png", w, h, lambda x, y: (0, 0, 0, 1.0) if outline(x, y) else (0, 0, 0, 0))
    render(f"{OUT}/two_tone_split_lines.png", w, h,
           lambda x, y: (0, 0, 0, 1.0) if outline(x, y) or (abs(y - 64) < 1 and disc(x, y) < 1) else (0, 0, 0, 0))

    eye = ellipse(46, 52, 15, 9)

    def face(x, y):
        if disc(x, y) >= 1:
            return (0, 0, 0, 0)
        return (0.97, 0.97, 0.95, 1.0) if eye(x, y) < 1 else upper

    render(f"{OUT}/eye_flats.png", w, h, face)
    render(f"{OUT}/eye_lines.png", w, h,
           lambda x, y: (0, 0, 0, 1.0) if outline(x, y) or ring(eye, x, y, 2.0, 12) else (0, 0, 0, 0))


if __name__ == "__main__":
    import sys
    os.makedirs(OUT, exist_ok=True)
    if sys.argv[1:] == ["blob"]:
        blob()
        sys.exit(0)
    if sys.argv[1:] == ["surfaces"]:
        surfaces()
        sys.exit(0)
    blob()
    tjunction()
    hair()
    sphere_normals()
    ramp()
    surfaces()
