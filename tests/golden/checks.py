# SPDX-License-Identifier: Apache-2.0
"""Independent facts a golden case checks beside its reference.

A reference pins pixels; it cannot tell a right result from a wrong one that
was recorded. So a case may state, in its case.json, facts that follow from
the method and not from the reference (an analytic value, a symmetry, a
monotonic change against a variant of the same command), and the harness
checks them on every run, --update included:

  "variants": {"nolag": ["lagRepetitions=0"]},   # optional: the case's command
                                                 # again with these values set
                                                 # (written under {out}/nolag/);
                                                 # "--scale" drops an option,
                                                 # "--scale=0.25" sets one,
                                                 # "--no-clip=Objects" a clip
  "checks": [
    {"what": "eq. 4.3: the peak opacity is Iv (1 - d)",
     "expect": "abs(img('hop.1.exr', 'shadow.A').max() - (1 - d1)) < 0.02",
     "let": {"d1": "(foot('hop.0.exr') - foot('hop.1.exr')) / height('hop.0.exr')"}}
  ]

`let` names are evaluated first, in order; `expect` must be true. The names an
expression sees:
  img(file, channel)     a 2D float array over the file's display window
                         (row 0 at the top, zeros outside the data window);
                         file is relative to the case's output folder, or
                         'variant/file' for a variant's output
  data(path, channel)    the same for a file under tests/data (8-bit inputs
                         as stored, 0..1)
  ref(case, file, ch)    a file of another case's ref/ of the same node
  height(file), width(file)    the display window's size
  foot(file, t=0.5, layer="")  the lowest row (largest row index) whose
                         alpha (channel A, or <layer>.A) exceeds t: the
                         character's foot line
  top(file, t=0.5, layer="")   the highest such row
  rows(a, t), cols(a, t) the row / column indices where array a exceeds t
  centroid_x(a)          the a-weighted mean column
  median_x(a, t=0.5)     the median column of the pixels of a above t
  grow(mask, r)          a boolean mask dilated by r pixels (a square)
  total(file, channel)   the sum of a channel over the file's whole data
                         window (img clips to the display window; a blur's
                         region of definition reaches beyond it)
  box(a, k)              array a averaged over k x k blocks (a proxy render
                         at scale 1/k is compared with box(full, k); the
                         last block of a side that k does not divide
                         averages what it has)

Every helper that measures a mask (foot, top, rows, cols, centroid_x,
median_x, grow, outline_distance, and centroid, iou, erode,
neighbour_angle_deg, ray_profiles, local_maxima below) raises on an empty
one, so the check fails
with that reason: a clause about a shape that is not there never holds by
default (a foot of -1 is "above" everything). Say "no shadow" with
img(...).max() == 0 instead.
  exists(file)           whether the case wrote that file (folder as for img)
  json_of(file)          a JSON file the case wrote, parsed
  svg_paths(file)        an SVG file the case wrote: {path id: Nx2 array of
                         its M/L points}
  outline_distance(points, mask)  the symmetric Hausdorff distance between
                         points (Nx2, x right and y down in pixels, as
                         json_of / svg_paths give them) and the centres of
                         the mask's boundary pixels
  np                     numpy
  centroid, argmax_xy, iou, box_down, erode, angle_deg, neighbour_angle_deg,
  ray_profiles, local_maxima, srgb_to_linear, canonical_xy, spot_angle_deg,
  ramp_bilinear, smoothstep
                         surfaces and shading (AutoShade): see their block
                         at the end of this file
"""
import json
import os

import numpy as np

try:
    import OpenImageIO as oiio
except ImportError:  # pragma: no cover - reported by run_checks
    oiio = None


class Images:
    """Reads and caches EXR/PNG channels as display-window arrays."""

    def __init__(self, out_dir, data_dir, case_dir):
        self.out_dir, self.data_dir, self.case_dir = out_dir, data_dir, case_dir
        self.cache = {}

    @staticmethod
    def data_window(path, channel):
        """(spec, the channel over the file's data window as a 2D array)."""
        inp = oiio.ImageInput.open(path)
        if inp is None:
            raise RuntimeError(f"cannot open {path}: {oiio.geterror()}")
        spec = inp.spec()
        names = list(spec.channelnames)
        if channel not in names:
            inp.close()
            raise RuntimeError(f"{path} has no channel {channel} (has {', '.join(names)})")
        c = names.index(channel)
        pixels = inp.read_image(c, c + 1, oiio.FLOAT)
        inp.close()
        return spec, np.asarray(pixels, dtype=np.float64).reshape(spec.height, spec.width)

    def load(self, path, channel):
        key = (path, channel)
        if key in self.cache:
            return self.cache[key]
        spec, px = self.data_window(path, channel)
        a = np.zeros((spec.full_height, spec.full_width), dtype=np.float64)
        y0, x0 = spec.y - spec.full_y, spec.x - spec.full_x
        ys = slice(max(0, y0), min(spec.full_height, y0 + spec.height))
        xs = slice(max(0, x0), min(spec.full_width, x0 + spec.width))
        a[ys, xs] = px[ys.start - y0:ys.stop - y0, xs.start - x0:xs.stop - x0]
        self.cache[key] = a
        return a

    def total(self, path, channel):
        return float(self.data_window(path, channel)[1].sum())

    def out(self, name, channel):
        return self.load(os.path.join(self.out_dir, name), channel)


class EmptyMask(ValueError):
    """A check measured a mask with no pixel in it."""


def nonempty(mask, what):
    if not np.any(mask):
        raise EmptyMask(f"{what}: empty mask (no pixel above the threshold)")
    return mask


def rows(a, t=0.5):
    return np.nonzero(nonempty(np.asarray(a) > t, f"rows(t={t})").any(axis=1))[0]


def cols(a, t=0.5):
    return np.nonzero(nonempty(np.asarray(a) > t, f"cols(t={t})").any(axis=0))[0]


def centroid_x(a):
    a = np.asarray(a, dtype=np.float64)
    nonempty(a != 0, "centroid_x")
    w = a.sum()
    if w <= 0:
        raise EmptyMask(f"centroid_x: total weight {w} <= 0")
    return float((a.sum(axis=0) * np.arange(a.shape[1])).sum() / w)


def median_x(a, t=0.5):
    _, xs = np.nonzero(nonempty(np.asarray(a) > t, f"median_x(t={t})"))
    return float(np.median(xs))


def box(a, k):
    """A k x k box average of an image read top row first, each box the mean
    of the pixels it holds. Boxes are counted as a host's proxy counts them:
    from the left column and the BOTTOM row (OFX's canonical origin), so on a
    height no k divides the partial row is the top one."""
    a = np.asarray(a, dtype=np.float64)
    h, w = a.shape
    H, W = -(-h // k), -(-w // k)
    rows = (np.arange(h)[:, None] + (-h) % k) // k
    s = np.zeros((H, W))
    n = np.zeros((H, W))
    np.add.at(s, (rows, np.arange(w)[None, :] // k), a)
    np.add.at(n, (rows, np.arange(w)[None, :] // k), 1)
    return s / n


def grow(mask, r):
    nonempty(mask, "grow")
    out = mask.copy()
    h, w = mask.shape
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            src = mask[max(0, -dy):h - max(0, dy), max(0, -dx):w - max(0, dx)]
            out[max(0, dy):h - max(0, -dy), max(0, dx):w - max(0, -dx)] |= src
    return out


def svg_paths(path):
    import xml.etree.ElementTree as ET
    out = {}
    for el in ET.parse(path).getroot().iter():
        if el.tag.rsplit("}", 1)[-1] != "path":
            continue
        nums = [float(t) for t in el.get("d", "").replace(",", " ").split() if t not in ("M", "L", "Z")]
        out[el.get("id")] = np.array(nums, dtype=np.float64).reshape(-1, 2)
    return out


def outline_distance(points, mask):
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    nonempty(mask, "outline_distance")
    if len(p) == 0:
        raise EmptyMask("outline_distance: no point")
    inner = mask & ~grow(~mask, 1)
    ys, xs = np.nonzero(mask & ~inner)
    b = np.stack([xs + 0.5, ys + 0.5], axis=1)
    if len(p) == 0 or len(b) == 0:
        return float("inf")
    d = np.sqrt(((p[:, None, :] - b[None, :, :]) ** 2).sum(axis=2))
    return float(max(d.min(axis=1).max(), d.min(axis=0).max()))


def namespace(images, node_dir):
    def img(name, channel):
        return images.out(name, channel)

    def alpha_rows(name, t, layer):
        channel = f"{layer}.A" if layer else "A"
        a = img(name, channel)
        if not np.any(a > t):
            raise EmptyMask(f"{name} {channel}: empty mask (no alpha above {t})")
        return rows(a, t)

    def foot(name, t=0.5, layer=""):
        return int(alpha_rows(name, t, layer).max())

    def top(name, t=0.5, layer=""):
        return int(alpha_rows(name, t, layer).min())

    return {
        "np": np, "abs": abs, "min": min, "max": max, "all": all, "any": any, "range": range, "len": len,
        "img": img,
        "data": lambda path, channel: images.load(os.path.join(images.data_dir, path), channel),
        "ref": lambda case, name, channel: images.load(os.path.join(node_dir, case, "ref", name), channel),
        "height": lambda name: img(name, "A").shape[0],
        "width": lambda name: img(name, "A").shape[1],
        "foot": foot, "top": top, "rows": rows, "cols": cols, "centroid_x": centroid_x, "median_x": median_x,
        "grow": grow, "box": box,
        "total": lambda name, channel: images.total(os.path.join(images.out_dir, name), channel),
        "exists": lambda name: os.path.exists(os.path.join(images.out_dir, name)),
        "json_of": lambda name: json.load(open(os.path.join(images.out_dir, name))),
        "svg_paths": lambda name: svg_paths(os.path.join(images.out_dir, name)),
        "outline_distance": outline_distance,
        **SURFACE_HELPERS,
    }


def run_checks(case, out_dir, data_dir, case_dir):
    """Evaluates the case's checks; returns True when every one holds."""
    checks = case.get("checks", [])
    if not checks:
        print("FAIL: the case states no check")
        return False
    if oiio is None:
        print("FAIL: the case states checks but Python's OpenImageIO module is missing "
              "(python3-openimageio; scripts/install-deps.sh installs it)")
        return False
    images = Images(out_dir, data_dir, case_dir)
    ns = namespace(images, os.path.dirname(case_dir))
    ok = True
    for check in checks:
        scope = dict(ns)
        shown = {}
        try:
            for name, expr in check.get("let", {}).items():
                scope[name] = eval(expr, scope)  # noqa: S307 - the project's own case files
                if np.ndim(scope[name]) == 0:
                    shown[name] = scope[name]
            held = bool(eval(check["expect"], scope))  # noqa: S307
        except Exception as e:  # a check that cannot be evaluated fails
            held = False
            shown["error"] = repr(e)
        values = ", ".join(f"{k} = {v:.6g}" if isinstance(v, (int, float, np.floating, np.integer)) else f"{k} = {v}"
                           for k, v in shown.items())
        print(f"{'ok  ' if held else 'FAIL'} check: {check['what']}" + (f" ({values})" if values else ""))
        if not held:
            print(f"     expected: {check['expect']}")
            ok = False
    return ok


def variant_args(case_args, values):
    """The case's command with `values` (name=value) set on its last --fx node."""
    args = list(case_args)
    names = {v.split("=", 1)[0] for v in values}
    fx = max(i for i, a in enumerate(args) if a == "--fx")
    end = fx + 2
    while end < len(args) and not args[end].startswith("-"):
        end += 1
    kept = [a for a in args[fx + 2:end] if a.split("=", 1)[0] not in names]
    removed = [v for v in values if v.startswith("-")]  # "--scale" etc.: options to drop
    head = args[:fx + 2]
    tail = args[end:]
    for v in [v for v in removed if v.startswith("--no-clip=")]:  # drops "--clip NAME=..."
        name = v.split("=", 1)[1]
        for lst in (head, tail):
            for i in range(len(lst) - 1, 0, -1):
                if lst[i - 1] == "--clip" and lst[i].startswith(name + "="):
                    del lst[i - 1:i + 1]
    removed = [v for v in removed if not v.startswith("--no-clip=")]
    for v in [v for v in removed if "=" in v]:  # "--scale=0.25": the option set (replaced or added)
        opt, value = v.split("=", 1)
        for lst in (head, tail):
            if opt in lst:
                del lst[lst.index(opt):lst.index(opt) + 2]
        head[len(head) - 2:len(head) - 2] = [opt, value]  # before the last "--fx NAME"
    removed = [v for v in removed if "=" not in v]
    for opt in removed:
        for lst in (head, tail):
            if opt in lst:
                i = lst.index(opt)
                takes_value = opt in ("--scale", "--threads", "-d", "--compression")
                del lst[i:i + (2 if takes_value else 1)]
    return head + kept + [v for v in values if not v.startswith("-")] + tail


# --- Surfaces and shading (AutoShade's facts) ---------------------------------
# Arrays are display-window rows (row 0 at the top) as img() gives them; a
# point is (x, y) with x the column and y the row, pixel centres at +0.5 in
# neither (the index itself), except where a function says "canonical":
# celfx's pixel frame, x right, y up, pixel centres at (col + 0.5, H - row - 0.5).

def centroid(a):
    """(x, y) of the a-weighted mean column and row."""
    w = float(a.sum())
    if not w > 0:
        raise EmptyMask(f"centroid: total weight {w} <= 0")
    ys, xs = np.indices(a.shape)
    return float((a * xs).sum() / w), float((a * ys).sum() / w)


def argmax_xy(a):
    """(x, y) of a's largest value (the first in row order)."""
    y, x = np.unravel_index(int(np.argmax(a)), a.shape)
    return float(x), float(y)


def iou(a, b, inside=None):
    """Intersection over union of two boolean masks (within `inside` when given)."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    if inside is not None:
        a, b = a & inside, b & inside
    u = (a | b).sum()
    if not u:
        raise EmptyMask("iou: both masks empty")
    return float((a & b).sum() / u)


def box_down(a, f=2):
    """a box-averaged over f x f cells (the size a render at scale 1/f has): box()."""
    return box(a, f)


def erode(mask, r):
    """A boolean mask shrunk by r pixels (a square): the pixels r away from its edge."""
    m = nonempty(np.asarray(mask, bool), "erode")
    return m.copy() if m.all() else ~grow(~m, r)


def angle_deg(ax, ay, az, bx, by, bz):
    """Per pixel, the angle in degrees between the vectors (ax, ay, az) and (bx, by, bz)."""
    dot = ax * bx + ay * by + az * bz
    la = np.sqrt(ax * ax + ay * ay + az * az)
    lb = np.sqrt(bx * bx + by * by + bz * bz)
    return np.degrees(np.arccos(np.clip(dot / np.maximum(la * lb, 1e-12), -1, 1)))


def neighbour_angle_deg(nx, ny, nz, mask):
    """Per pixel of mask, the largest angle (degrees) between its normal and
    that of a 4-neighbour also in mask (0 where it has none)."""
    nonempty(mask, "neighbour_angle_deg")
    out = np.zeros(mask.shape)
    for dy, dx in ((0, 1), (1, 0)):
        h, w = mask.shape
        a = (slice(0, h - dy), slice(0, w - dx))
        b = (slice(dy, h), slice(dx, w))
        both = mask[a] & mask[b]
        ang = np.where(both, angle_deg(nx[a], ny[a], nz[a], nx[b], ny[b], nz[b]), 0.0)
        out[a] = np.maximum(out[a], ang)
        out[b] = np.maximum(out[b], ang)
    return out


def ray_profiles(a, cx, cy, mask, n=16, step=1.0):
    """Values of a sampled (nearest pixel) along n rays from (cx, cy), every
    `step` pixels, each until it leaves mask: a 1D object array of n 1D arrays."""
    nonempty(mask, "ray_profiles")
    out = []
    for k in range(n):
        t = 2 * np.pi * k / n
        vals, r = [], 0.0
        while True:
            x, y = int(round(cx + r * np.cos(t))), int(round(cy + r * np.sin(t)))
            if not (0 <= y < a.shape[0] and 0 <= x < a.shape[1]) or not mask[y, x]:
                break
            vals.append(float(a[y, x]))
            r += step
        out.append(np.array(vals))
    rays = np.empty(n, dtype=object)
    rays[:] = out
    return rays


def local_maxima(a, mask, r=3, floor=0.0):
    """(x, y) of the pixels of mask that hold the largest value of a within r
    pixels (a square, inside mask) and exceed `floor`; a plateau counts once
    per 8-connected piece."""
    nonempty(mask, "local_maxima")
    m = np.where(mask, a, -np.inf)
    best = m.copy()
    h, w = a.shape
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            src = m[max(0, -dy):h - max(0, dy), max(0, -dx):w - max(0, dx)]
            dst = best[max(0, dy):h - max(0, -dy), max(0, dx):w - max(0, -dx)]
            np.maximum(dst, src, out=dst)
    peak = mask & (m >= best) & (a > floor)
    seen, out = np.zeros_like(peak), []
    for y, x in zip(*np.nonzero(peak)):
        if seen[y, x]:
            continue
        stack, px = [(y, x)], []
        seen[y, x] = True
        while stack:
            cy, cx = stack.pop()
            px.append((cx, cy))
            for yy in range(cy - 1, cy + 2):
                for xx in range(cx - 1, cx + 2):
                    if 0 <= yy < h and 0 <= xx < w and peak[yy, xx] and not seen[yy, xx]:
                        seen[yy, xx] = True
                        stack.append((yy, xx))
        out.append(tuple(np.mean(px, axis=0)))
    return out


def srgb_to_linear(v):
    """The sRGB transfer function undone (the PNG inputs' encoding)."""
    v = np.asarray(v, dtype=np.float64)
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def canonical_xy(shape):
    """(x, y) arrays of the canonical pixel centres of an array of `shape`."""
    rows, cols = np.indices(shape)
    return cols + 0.5, shape[0] - rows - 0.5


def spot_angle_deg(shape, position, target):
    """Per pixel, the angle (degrees) at a spot light at `position` (canonical
    x, y, z) between its axis toward `target` and the pixel's centre on the
    picture plane (z = 0): the cone of thesis section 4.1.42."""
    x, y = canonical_xy(shape)
    px, py, pz = position
    tx, ty, tz = target
    return angle_deg(tx - px + 0 * x, ty - py + 0 * x, tz - pz + 0 * x, x - px, y - py, -pz + 0 * x)


def ramp_bilinear(tex, s, t):
    """A toon texture looked up as thesis section 4.1.41 indexes it: tex is
    (rows bottom-up, columns, channels); u = (s + 1) / 2 across, v = t up,
    bilinear between texel centres, clamped at the edges."""
    h, w = tex.shape[:2]
    u = np.clip((np.asarray(s) + 1) / 2, 0, 1) * w - 0.5
    v = np.clip(np.asarray(t), 0, 1) * h - 0.5
    x0, y0 = np.floor(u).astype(int), np.floor(v).astype(int)
    fx, fy = (u - x0)[..., None], (v - y0)[..., None]

    def texel(x, y):
        return tex[np.clip(y, 0, h - 1), np.clip(x, 0, w - 1)]

    return ((texel(x0, y0) * (1 - fx) + texel(x0 + 1, y0) * fx) * (1 - fy) +
            (texel(x0, y0 + 1) * (1 - fx) + texel(x0 + 1, y0 + 1) * fx) * fy)


def smoothstep(e0, e1, x):
    t = np.clip((np.asarray(x, dtype=np.float64) - e0) / (e1 - e0), 0, 1)
    return t * t * (3 - 2 * t)


SURFACE_HELPERS = {
    "centroid": centroid, "argmax_xy": argmax_xy, "iou": iou, "box_down": box_down, "erode": erode,
    "angle_deg": angle_deg, "neighbour_angle_deg": neighbour_angle_deg, "ray_profiles": ray_profiles,
    "local_maxima": local_maxima, "srgb_to_linear": srgb_to_linear, "canonical_xy": canonical_xy,
    "spot_angle_deg": spot_angle_deg, "ramp_bilinear": ramp_bilinear, "smoothstep": smoothstep,
}


if __name__ == "__main__":  # pragma: no cover
    print(json.dumps(variant_args(["in", "--fx", "x", "a=1", "-o", "o"], ["a=2", "b=3"])))
