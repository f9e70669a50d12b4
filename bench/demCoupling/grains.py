#!/usr/bin/env python3
"""Grain tables for bench/demCoupling/run.

  grains.py table CLOUDDIR OUT
      the written demCloud (CLOUDDIR/demPosition, CLOUDDIR/d, ascii) as an
      initialParticles table 'x y z d'
  grains.py subset TABLE OUT DPMOUT RHO
      the grains of TABLE whose centre is inside the channel (z > 0),
      lifted by the smallest dz that leaves none overlapping the bottom
      wall z = 0; written as a table (OUT) and as a kinematicLookupTable-
      Injection list for OpenFOAM (DPMOUT: (x) (U) d rho mDot); prints
      'n dz'
  grains.py lattice N XC YC R ZPISTON SEED OUT
      N grains (Ottawa 20/30 number distribution) on a hexagonal close
      packed lattice (spacing 1.02 d_max) in a tube of radius R about
      (XC, YC), the lowest layer resting on the piston at ZPISTON
  grains.py shift TABLE OUT TOP
      TABLE shifted in z so that the mean top (z + d/2) of the top layer
      (grains within d_max of the highest top) is TOP; prints 'dz n'
"""
import math
import random
import re
import sys

# Ottawa 20/30 (constant/demCloudProperties of efaErosion): diameter [m],
# mass fraction passing
SIEVE = [(0.60e-3, 0.0), (0.71e-3, 0.25), (0.77e-3, 0.5), (0.85e-3, 1.0)]
DMAX = SIEVE[-1][0]


def foam_list(path):
    """The list body of an ascii OpenFOAM field file."""
    s = open(path).read()
    s = re.sub(r'//.*', '', s)
    s = s[s.index('}', s.index('FoamFile')) + 1:]
    m = re.search(r'(\d+)\s*\(', s)
    if not m:
        sys.exit('grains.py: no list in ' + path)
    return int(m.group(1)), s[m.end():]


def read_cloud(cloudDir):
    n, body = foam_list(cloudDir + '/demPosition')
    pos = [tuple(map(float, t.split()))
           for t in re.findall(r'\(([^()]*)\)', body)[:n]]
    n2, body = foam_list(cloudDir + '/d')
    d = [float(x) for x in body.split(')')[0].split()][:n2]
    if len(pos) != n or len(d) != n:
        sys.exit('grains.py: %s: %d positions, %d diameters'
                 % (cloudDir, len(pos), len(d)))
    return [(p[0], p[1], p[2], dd) for p, dd in zip(pos, d)]


def read_table(path):
    g = []
    for line in open(path):
        line = line.split('#')[0].split()
        if len(line) >= 4:
            g.append(tuple(float(v) for v in line[:4]))
    return g


def write_table(path, g, comment):
    with open(path, 'w') as f:
        f.write('# %s\n# x y z d\n' % comment)
        for x, y, z, d in g:
            f.write('%.12e %.12e %.12e %.12e\n' % (x, y, z, d))


def sample_diameter(rnd):
    """Number distribution: the sieve's mass distribution (linear between
    the sieve points) weighted by 1/d^3 (rejection)."""
    dmin = SIEVE[0][0]
    while True:
        u = rnd.random()
        for (d0, p0), (d1, p1) in zip(SIEVE[:-1], SIEVE[1:]):
            if u <= p1:
                d = d0 + (d1 - d0)*(u - p0)/(p1 - p0)
                break
        if rnd.random() <= (dmin/d)**3:
            return d


def main():
    cmd = sys.argv[1]
    a = sys.argv[2:]
    if cmd == 'table':
        g = read_cloud(a[0])
        write_table(a[1], g, 'from %s (%d grains)' % (a[0], len(g)))
        print(len(g))
    elif cmd == 'subset':
        g = [p for p in read_table(a[0]) if p[2] > 0]
        dz = max(0.0, max(p[3]/2 - p[2] for p in g)) + 1e-7
        g = [(x, y, z + dz, d) for x, y, z, d in g]
        write_table(a[1], g, 'grains of %s with z > 0, lifted by %g m'
                    % (a[0], dz))
        rho = float(a[3])
        with open(a[2], 'w') as f:
            f.write('FoamFile { version 2.0; format ascii; '
                    'class GlobalIOList<kinematicParcelInjectionData>; '
                    'object kinematicCloudInjection; }\n')
            f.write('%d\n(\n' % len(g))
            for x, y, z, d in g:
                f.write('(%.12e %.12e %.12e) (0 0 0) %.12e %g 1\n'
                        % (x, y, z, d, rho))
            f.write(')\n')
        print(len(g), '%.4g' % dz)
    elif cmd == 'lattice':
        n, xc, yc, r, zp, seed = (int(a[0]), float(a[1]), float(a[2]),
                                  float(a[3]), float(a[4]), int(a[5]))
        rnd = random.Random(seed)
        s = 1.02*DMAX
        dz = s*math.sqrt(2.0/3.0)
        rIn = r - 0.51*DMAX
        g = []
        layer = 0
        while len(g) < n:
            z = zp + 0.51*DMAX + layer*dz
            ox = (s/2 if layer % 3 == 1 else (0 if layer % 3 == 0 else s))
            oy = (s/(2*math.sqrt(3)))*(layer % 3)
            pts = []
            m = int(r/s) + 2
            for j in range(-2*m, 2*m + 1):
                for i in range(-m - 2, m + 3):
                    x = (i + 0.5*(j % 2))*s + ox
                    y = j*s*math.sqrt(3)/2 + oy
                    if x*x + y*y <= rIn*rIn:
                        pts.append((x, y))
            rnd.shuffle(pts)
            pts.sort(key=lambda p: p[0]*p[0] + p[1]*p[1])
            for x, y in pts:
                if len(g) == n:
                    break
                g.append((xc + x, yc + y, z, sample_diameter(rnd)))
            layer += 1
        write_table(a[6], g, '%d grains, hcp lattice spacing %g m in a tube '
                    'r = %g m, piston z = %g m' % (n, s, r, zp))
        print(len(g), layer)
    elif cmd == 'shift':
        g = read_table(a[0])
        top = max(p[2] + p[3]/2 for p in g)
        tops = [p[2] + p[3]/2 for p in g if p[2] + p[3]/2 > top - DMAX]
        dzs = float(a[2]) - sum(tops)/len(tops)
        g = [(x, y, z + dzs, d) for x, y, z, d in g]
        write_table(a[1], g, 'shifted by %g m: mean top %g m' % (dzs, float(a[2])))
        print('%.9g' % dzs, len(g))
    else:
        sys.exit('grains.py: unknown command ' + cmd)


main()
