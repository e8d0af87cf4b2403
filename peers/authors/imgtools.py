#!/usr/bin/python3
"""Crude image checks for the peer comparison (no numpy/PIL here).

  imgtools.py png IN OUT.png [flipx] [flipy]     PPM/PFM -> PNG (PFM clamped to [0,1])
  imgtools.py stats IN [IN...]                    size, non-background fraction, mean RGB (0..1)
  imgtools.py cmp A B [flipx] [flipy]             B transformed, then: coverage of each, both,
                                                  mean |A-B| over the union, correlation of luma
Images are handled top row first (PPM order). A PFM is stored bottom row first and is
flipped on reading, so every image here is in file-display order.
"""
import struct, sys, zlib, math


def read_ppm(path):
    data = open(path, 'rb').read()
    # header: P6 w h maxval, whitespace separated, comments allowed
    toks, i = [], 0
    while len(toks) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b'#':
            while data[i:i + 1] not in (b'\n', b''):
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        toks.append(data[i:j])
        i = j
    i += 1
    assert toks[0] == b'P6', toks
    w, h, mx = int(toks[1]), int(toks[2]), int(toks[3])
    px = data[i:i + w * h * 3]
    rows = [[(px[(y * w + x) * 3] / mx, px[(y * w + x) * 3 + 1] / mx, px[(y * w + x) * 3 + 2] / mx)
             for x in range(w)] for y in range(h)]
    return w, h, rows


def read_pfm(path):
    f = open(path, 'rb')
    kind = f.readline().strip()
    assert kind in (b'PF', b'Pf'), kind
    line = f.readline()
    while line.startswith(b'#'):
        line = f.readline()
    w, h = map(int, line.split())
    scale = float(f.readline())
    endian = '<' if scale < 0 else '>'
    ch = 3 if kind == b'PF' else 1
    vals = struct.unpack(endian + 'f' * (w * h * ch), f.read(4 * w * h * ch))
    rows = []
    for y in range(h):  # PFM rows are bottom to top
        r = []
        for x in range(w):
            k = (y * w + x) * ch
            r.append(tuple(vals[k:k + 3]) if ch == 3 else (vals[k],) * 3)
        rows.append(r)
    rows.reverse()
    return w, h, rows


def read(path):
    return read_pfm(path) if path.lower().endswith('.pfm') else read_ppm(path)


def transform(img, flips):
    w, h, rows = img
    if 'flipy' in flips:
        rows = rows[::-1]
    if 'flipx' in flips:
        rows = [r[::-1] for r in rows]
    return w, h, rows


def write_png(path, img):
    w, h, rows = img
    raw = bytearray()
    for r in rows:
        raw.append(0)
        for p in r:
            raw.extend(max(0, min(255, int(round(c * 255)))) for c in p)

    def chunk(t, d):
        c = t + d
        return struct.pack('>I', len(d)) + c + struct.pack('>I', zlib.crc32(c) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(bytes(raw), 6)) + chunk(b'IEND', b'')
    open(path, 'wb').write(png)


THRESH = 1.0 / 255  # a pixel is "covered" when some channel is at least one 8-bit step


def stats(img):
    w, h, rows = img
    n = cov = 0
    s = [0.0, 0.0, 0.0]
    for r in rows:
        for p in r:
            n += 1
            if max(p) >= THRESH:
                cov += 1
            for k in range(3):
                s[k] += min(max(p[k], 0.0), 1.0)
    return {'size': f'{w}x{h}', 'covered': cov / n, 'mean': [round(v / n, 4) for v in s]}


def cmp(a, b):
    wa, ha, ra = a
    wb, hb, rb = b
    assert (wa, ha) == (wb, hb), 'sizes differ'
    onlya = onlyb = both = 0
    dsum = 0.0
    la, lb = [], []
    for y in range(ha):
        for x in range(wa):
            p, q = ra[y][x], rb[y][x]
            ca, cb = max(p) >= THRESH, max(q) >= THRESH
            if ca and cb:
                both += 1
            elif ca:
                onlya += 1
            elif cb:
                onlyb += 1
            if ca or cb:
                dsum += sum(abs(min(p[k], 1) - min(q[k], 1)) for k in range(3)) / 3
            la.append(sum(min(c, 1) for c in p) / 3)
            lb.append(sum(min(c, 1) for c in q) / 3)
    n = len(la)
    ma, mb = sum(la) / n, sum(lb) / n
    cov = sum((u - ma) * (v - mb) for u, v in zip(la, lb))
    va = math.sqrt(sum((u - ma) ** 2 for u in la))
    vb = math.sqrt(sum((v - mb) ** 2 for v in lb))
    union = both + onlya + onlyb
    return {'coveredA': (both + onlya) / n, 'coveredB': (both + onlyb) / n,
            'coverageIoU': both / union if union else 1.0,
            'meanAbsDiffOverUnion': dsum / union if union else 0.0,
            'lumaCorrelation': cov / (va * vb) if va > 0 and vb > 0 else float('nan')}


if __name__ == '__main__':
    cmd = sys.argv[1]
    if cmd == 'png':
        write_png(sys.argv[3], transform(read(sys.argv[2]), sys.argv[4:]))
    elif cmd == 'stats':
        for p in sys.argv[2:]:
            print(p, stats(read(p)))
    elif cmd == 'cmp':
        r = cmp(read(sys.argv[2]), transform(read(sys.argv[3]), sys.argv[4:]))
        print(' '.join(f'{k}={v:.4f}' for k, v in r.items()))
