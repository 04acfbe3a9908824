#!/usr/bin/env python3
"""PNG helpers of the material gallery (scripts/make_gallery.sh).

usage: gallery_grid.py grid OUT.png COLUMNS THUMB LABEL=IMAGE.png...
       gallery_grid.py compact IN.png OUT.png

grid: a labelled grid of thumbnails (the gallery's overview picture): box-downscales each image
to THUMB pixels, draws its label under it in a built-in 5x7 pixel font.
compact: rewrites a render as RGB with 6 bits per channel, which compresses to about half the
size (repository weight) with no visible change at gallery sizes.

Python standard library only (zlib): reads 8-bit RGB/RGBA non-interlaced PNGs (what multimat
writes), writes 8-bit RGB PNGs.
"""
import struct
import sys
import zlib

# 5x7 glyphs, one string of 7 rows of 5 bits each; labels are drawn in capitals.
FONT = {
    "A": "01110 10001 10001 11111 10001 10001 10001",
    "B": "11110 10001 10001 11110 10001 10001 11110",
    "C": "01110 10001 10000 10000 10000 10001 01110",
    "D": "11110 10001 10001 10001 10001 10001 11110",
    "E": "11111 10000 10000 11110 10000 10000 11111",
    "F": "11111 10000 10000 11110 10000 10000 10000",
    "G": "01110 10001 10000 10111 10001 10001 01111",
    "H": "10001 10001 10001 11111 10001 10001 10001",
    "I": "01110 00100 00100 00100 00100 00100 01110",
    "J": "00111 00010 00010 00010 00010 10010 01100",
    "K": "10001 10010 10100 11000 10100 10010 10001",
    "L": "10000 10000 10000 10000 10000 10000 11111",
    "M": "10001 11011 10101 10101 10001 10001 10001",
    "N": "10001 10001 11001 10101 10011 10001 10001",
    "O": "01110 10001 10001 10001 10001 10001 01110",
    "P": "11110 10001 10001 11110 10000 10000 10000",
    "Q": "01110 10001 10001 10001 10101 10010 01101",
    "R": "11110 10001 10001 11110 10100 10010 10001",
    "S": "01111 10000 10000 01110 00001 00001 11110",
    "T": "11111 00100 00100 00100 00100 00100 00100",
    "U": "10001 10001 10001 10001 10001 10001 01110",
    "V": "10001 10001 10001 10001 10001 01010 00100",
    "W": "10001 10001 10001 10101 10101 10101 01010",
    "X": "10001 10001 01010 00100 01010 10001 10001",
    "Y": "10001 10001 01010 00100 00100 00100 00100",
    "Z": "11111 00001 00010 00100 01000 10000 11111",
    "0": "01110 10001 10011 10101 11001 10001 01110",
    "1": "00100 01100 00100 00100 00100 00100 01110",
    "2": "01110 10001 00001 00010 00100 01000 11111",
    "3": "11111 00010 00100 00010 00001 10001 01110",
    "4": "00010 00110 01010 10010 11111 00010 00010",
    "5": "11111 10000 11110 00001 00001 10001 01110",
    "6": "00110 01000 10000 11110 10001 10001 01110",
    "7": "11111 00001 00010 00100 01000 01000 01000",
    "8": "01110 10001 10001 01110 10001 10001 01110",
    "9": "01110 10001 10001 01111 00001 00010 01100",
    "_": "00000 00000 00000 00000 00000 00000 11111",
    "-": "00000 00000 00000 11111 00000 00000 00000",
    " ": "00000 00000 00000 00000 00000 00000 00000",
}
BACKGROUND = (32, 33, 36)
TEXT = (225, 225, 225)
PAD = 8
LABEL_H = 22
SCALE = 2  # font pixel size: 2 when every label fits under its thumbnail, else 1


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, hdr = 8, [], None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = hdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise SystemExit(f"{path}: only 8-bit RGB/RGBA non-interlaced PNGs are supported")
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(line)
        prev = line
    # RGB rows
    return w, h, [bytes(r) if bpp == 3 else bytes(b for i, b in enumerate(r) if i % 4 != 3) for r in rows]


def downscale(w, h, rows, size):
    """Box filter to size x size (integer factor) or nearest sampling otherwise."""
    out = []
    if w % size == 0 and h % size == 0:
        fx, fy = w // size, h // size
        n = fx * fy
        for y in range(size):
            line = bytearray(size * 3)
            src = rows[y * fy : (y + 1) * fy]
            for x in range(size):
                for k in range(3):
                    s = 0
                    for r in src:
                        base = x * fx * 3 + k
                        s += sum(r[base + 3 * j] for j in range(fx))
                    line[x * 3 + k] = s // n
            out.append(line)
    else:
        for y in range(size):
            r = rows[y * h // size]
            out.append(bytearray(b"".join(r[(x * w // size) * 3 : (x * w // size) * 3 + 3] for x in range(size))))
    return out


def write_png(path, w, h, canvas):
    raw = b"".join(b"\x00" + bytes(row) for row in canvas)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def draw_text(canvas, x0, y0, text, max_w):
    text = text.upper()
    y0 += (7 * (2 - SCALE)) // 2
    adv = 6 * SCALE
    while text and len(text) * adv > max_w:
        text = text[:-1]
    x0 += (max_w - len(text) * adv) // 2
    for ch in text:
        glyph = FONT.get(ch, FONT[" "]).split()
        for gy, bits in enumerate(glyph):
            for gx, bit in enumerate(bits):
                if bit == "1":
                    for dy in range(SCALE):
                        row = canvas[y0 + gy * SCALE + dy]
                        for dx in range(SCALE):
                            px = (x0 + gx * SCALE + dx) * 3
                            row[px : px + 3] = bytes(TEXT)
        x0 += adv


def compact(src, dst):
    w, h, rows = read_png(src)
    write_png(dst, w, h, [bytearray((b & 0xFC) | (b >> 6) for b in r) for r in rows])


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "compact":
        compact(sys.argv[2], sys.argv[3])
        return
    if len(sys.argv) < 6 or sys.argv[1] != "grid":
        raise SystemExit(__doc__)
    out, cols, thumb = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    items = [a.split("=", 1) for a in sys.argv[5:]]
    global SCALE
    SCALE = 2 if all(len(label) * 12 <= thumb for label, _ in items) else 1
    rows_n = (len(items) + cols - 1) // cols
    cell_w, cell_h = thumb + PAD, thumb + LABEL_H + PAD
    W, H = cols * cell_w + PAD, rows_n * cell_h + PAD
    canvas = [bytearray(bytes(BACKGROUND) * W) for _ in range(H)]
    for i, (label, path) in enumerate(items):
        cx, cy = PAD + (i % cols) * cell_w, PAD + (i // cols) * cell_h
        w, h, rows = read_png(path)
        for y, line in enumerate(downscale(w, h, rows, thumb)):
            canvas[cy + y][cx * 3 : (cx + thumb) * 3] = line
        draw_text(canvas, cx, cy + thumb + 5, label, thumb)
    write_png(out, W, H, canvas)


if __name__ == "__main__":
    main()
