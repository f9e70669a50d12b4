#!/usr/bin/env python3
"""Grains of the Ottawa 20/30 sieve table (0.60-0.85 mm, D50 0.77 mm; mass
fraction passing linear between the rows) on a jittered square lattice in a
box [0, Lx] x [0, Ly] from z = z0 up, for bench/demCloud/run.

Usage: makeGrains.py N Lx Ly z0 seed particles.dat positions general.dat
writes
  particles.dat : x y z d (demCloud 'initialParticles')
  positions     : OpenFOAM manualInjection positions file
  general.dat   : the number pdf (d pdf) rows for a 'general' distribution
"""
import random
import sys

SIEVE = [(0.60e-3, 0.0), (0.71e-3, 0.25), (0.77e-3, 0.5), (0.85e-3, 1.0)]


def number_pdf(nb=50):
    """Number density of the diameter: mass density / d^3, tabulated."""
    d0, d1 = SIEVE[0][0], SIEVE[-1][0]
    rows = []
    for b in range(nb + 1):
        d = d0 + (d1 - d0) * b / nb
        for k in range(1, len(SIEVE)):
            if d <= SIEVE[k][0] + 1e-15:
                dm = (SIEVE[k][1] - SIEVE[k-1][1]) / (SIEVE[k][0] - SIEVE[k-1][0])
                break
        rows.append((d, dm / d**3))
    return rows


def sampler(rows, rnd):
    cdf = [0.0]
    for k in range(1, len(rows)):
        cdf.append(cdf[-1] + 0.5 * (rows[k][1] + rows[k-1][1]) * (rows[k][0] - rows[k-1][0]))
    tot = cdf[-1]

    def draw():
        u = rnd.random() * tot
        k = 1
        while k < len(cdf) - 1 and cdf[k] < u:
            k += 1
        t = (u - cdf[k-1]) / max(cdf[k] - cdf[k-1], 1e-300)
        return rows[k-1][0] + t * (rows[k][0] - rows[k-1][0])
    return draw


def main():
    n, lx, ly, z0 = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
    rnd = random.Random(int(sys.argv[5]))
    rows = number_pdf()
    draw = sampler(rows, rnd)
    dmax = SIEVE[-1][0]
    a = 1.02 * dmax
    nx, ny = int((lx - dmax) / a) + 1, int((ly - dmax) / a) + 1
    pts = []
    layer = 0
    while len(pts) < n:
        for i in range(nx):
            for j in range(ny):
                if len(pts) < n:
                    jit = 0.01 * dmax
                    pts.append((0.5 * dmax + 0.005 * dmax + i * a + jit * (2 * rnd.random() - 1),
                                0.5 * dmax + 0.005 * dmax + j * a + jit * (2 * rnd.random() - 1),
                                z0 + 0.5 * dmax + layer * a))
        layer += 1
    with open(sys.argv[6], 'w') as f:
        f.write('# x y z d\n')
        for p in pts:
            f.write('%.9e %.9e %.9e %.9e\n' % (p[0], p[1], p[2], draw()))
    with open(sys.argv[7], 'w') as f:
        f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n'
                '    class vectorField;\n    object kinematicCloudPositions;\n}\n')
        f.write('%d\n(\n' % len(pts))
        for p in pts:
            f.write('(%.9e %.9e %.9e)\n' % p)
        f.write(')\n')
    with open(sys.argv[8], 'w') as f:
        for d, y in rows:
            f.write('(%.6e %.6e)\n' % (d, y))
    print('makeGrains: %d grains, %d layers of %d x %d, top %.4g m'
          % (len(pts), layer, nx, ny, z0 + layer * a))


if __name__ == '__main__':
    main()
