"""Checks of the figures roadrig draws with gnuplot, for the CLI tests (plot_cli.py,
report_cli.py): PNG size and ink decoded with zlib alone, and the data of an SVG plot read back
through its own axis tics."""

import re
import struct
import zlib

WHITE = (255, 255, 255)
# gnuplot's colour for the first curve of a plot (linetype 1: dark violet).
FIRST_CURVE_RGB = (148, 0, 211)


def read_png(path):
    """Returns (width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise AssertionError(f'{path}: not a PNG')
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack('>I', data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b'IHDR':
            ihdr = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat.append(body)
    width, height, depth, colour, _, _, interlace = ihdr
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        raise AssertionError(f'{path}: depth {depth}, colour type {colour}, interlace {interlace}')
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(b''.join(idat))
    stride = width * bpp
    prev, rows = bytearray(stride), []
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 1:  # Sub
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif kind == 2:  # Up
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif kind == 3:  # Average
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif kind == 4:  # Paeth
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def _mask(channel, predicate):
    # One byte per pixel, 1 where the channel passes: as one big integer, to AND and OR pixels
    # without a Python loop over them.
    table = bytes(1 if predicate(v) else 0 for v in range(256))
    return int.from_bytes(channel.translate(table), 'big')


def count_pixels(bpp, rows, near=None, tolerance=60):
    """Pixels that differ from white (near=None), or whose every channel is within `tolerance`
    of the colour `near`."""
    pixels = b''.join(rows)
    channels = [pixels[k::bpp] for k in range(3)]
    if near is None:
        masks = [_mask(c, lambda v: v != 255) for c in channels]
        return (masks[0] | masks[1] | masks[2]).bit_count()
    masks = [_mask(c, lambda v, t=t: abs(v - t) <= tolerance) for c, t in zip(channels, near)]
    return (masks[0] & masks[1] & masks[2]).bit_count()


_TIC = re.compile(r"<path stroke='black'\s+d='M([-\d.]+),([-\d.]+) L([-\d.]+),([-\d.]+)[^']*'/>"
                  r"\s*<g transform=\"translate\(([-\d.]+),([-\d.]+)\)\"[^>]*"
                  r"text-anchor=\"(\w+)\">\s*<text>(?:<tspan[^>]*>)?([^<]*)")


def _fit(points):
    """Least-squares value = a * pixel + b over (pixel, value) tic pairs."""
    n = len(points)
    if n < 2:
        raise AssertionError(f'{n} numbered tics on an axis')
    mp = sum(p for p, _ in points) / n
    mv = sum(v for _, v in points) / n
    a = sum((p - mp) * (v - mv) for p, v in points) / sum((p - mp) ** 2 for p, _ in points)
    return a, mv - a * mp


class SvgPlot:
    """One gnuplot SVG: the axes from their numbered tics (x, y, y2 as value = a * pixel + b) and
    the curves (title, list of (x, y) pixels of the data, the key sample left out)."""

    def __init__(self, path):
        text = open(path).read()
        tics = {'x': [], 'y': [], 'y2': []}
        for m in _TIC.finditer(text):
            x1, y1, x2, y2 = (float(v) for v in m.group(1, 2, 3, 4))
            try:
                value = float(m.group(8))
            except ValueError:
                continue
            if x1 == x2:
                tics['x'].append((x1, value))
            elif y1 == y2:
                tics['y' if m.group(7) == 'end' else 'y2'].append((y1, value))
        self.axes = {k: _fit(v) for k, v in tics.items() if v}
        self.spans = {k: max(v for _, v in t) - min(v for _, v in t) for k, t in tics.items() if t}
        self.curves = []
        parts = text.split('<g id="gnuplot_plot_')[1:]
        for part in parts:
            title = re.search(r'<title>(.*?)</title>', part).group(1)
            subpaths = []
            # Only the coloured strokes: the border and the key box that follow the last curve are
            # black.
            for d in re.findall(r"<path stroke='rgb\([^)]*\)'\s+d='([^']*)'", part):
                for sub in re.findall(r'M([^M]*)', d):
                    subpaths.append([tuple(float(c) for c in xy.split(','))
                                     for xy in re.findall(r'[-\d.]+,[-\d.]+', sub)])
            # The first piece is the two-point sample line of the key; the data follows.
            if not subpaths or len(subpaths[0]) != 2:
                raise AssertionError(f'{path}: curve {title!r} has no key sample first')
            self.curves.append((title, [p for s in subpaths[1:] for p in s]))

    def values(self, points, axis):
        """The data values of pixel coordinates on `axis` (x: the first coordinate)."""
        a, b = self.axes[axis]
        k = 0 if axis == 'x' else 1
        return [a * p[k] + b for p in points]
