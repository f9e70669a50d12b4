#!/usr/bin/env python3
"""Writes system/blockMeshDict of the EFA flow channel (paper Sec. 4.2).

Rectangular channel L x W x H (x along the flow, z up, bottom wall z = 0)
with a circular specimen patch of diameter D in the bottom wall, centred at
x = xSpecimen, y = W/2. The circle is exact: an O-grid (inner square, two
rings of blocks) around the specimen runs through the channel height.
The bottom wall is split into `bottom`, `bottomWindow` (an upstream window
used to check the shear stress against the Moody chart) and `specimen`.

Usage: python3 makeBlockMeshDict.py [name=value ...] > system/blockMeshDict
The parameters below are the defaults; name=value on the command line
overrides any of them (e.g. cellsAcross=4 nz=12 inletStart=100).
"""
import math
import sys

# --- geometry [mm] (paper Sec. 4.2: 1400 x 50 x 50 mm, specimen 10 mm at 1300 mm)
L, W, H = 1400.0, 50.0, 50.0
xSpecimen, D = 1300.0, 10.0
window = (1150.0, 1250.0)      # upstream bottom-wall window [mm]
box = 20.0                     # side of the square around the specimen [mm]

# --- resolution
cellsAcross = 8                # cells along each side of the O-grid (and box)
ringCells = 3                  # radial cells in each of the two rings
sideCells = 5                  # cells across each side strip in y
nz, zExpansion = 16, 4.0       # height cells; growth from each wall to mid-height
inletStart, windowCell, outletEnd = 60.0, 5.0, 15.0   # cell lengths [mm]

for arg in sys.argv[1:]:
    name, value = arg.split('=')
    if name not in globals():
        sys.exit('makeBlockMeshDict.py: unknown parameter ' + name)
    globals()[name] = type(globals()[name])(value)

sizes = {                      # target cell length [mm] at column ends
    'inletStart': inletStart, 'window': windowCell, 'box': box/cellsAcross,
    'outletEnd': outletEnd}

r = D/2
yc = W/2
xs = [0.0, window[0], window[1], xSpecimen - box/2, xSpecimen + box/2, L]
ys = [0.0, yc - box/2, yc + box/2, W]


def graded(length, first, last):
    """Cell count and blockMesh expansion ratio (last/first) for a geometric
    progression from `first` to `last` over `length`: the smallest count
    whose progression reaches the length."""
    if abs(first - last) < 1e-9*first:
        return max(1, round(length/first)), 1.0
    for n in range(2, 10000):
        q = (last/first)**(1.0/(n - 1))
        if first*(q**n - 1)/(q - 1) >= length:
            return n, last/first
    sys.exit('makeBlockMeshDict.py: no grading for %g mm' % length)


colCells = [None]*5
colGrading = [None]*5
colCells[0], colGrading[0] = graded(xs[1] - xs[0], sizes['inletStart'], sizes['window'])
colCells[1], colGrading[1] = round((xs[2] - xs[1])/sizes['window']), 1.0
colCells[2], colGrading[2] = graded(xs[3] - xs[2], sizes['window'], sizes['box'])
colCells[3], colGrading[3] = cellsAcross, 1.0
colCells[4], colGrading[4] = graded(xs[5] - xs[4], sizes['box'], sizes['outletEnd'])
rowCells = [sideCells, cellsAcross, sideCells]

# --- 2D points
pts = []
index = {}


def point(key, x, y):
    index[key] = len(pts)
    pts.append((x, y))


for i, x in enumerate(xs):
    for j, y in enumerate(ys):
        point(('g', i, j), x, y)
c45 = r/math.sqrt(2.0)
s = 0.5*r                      # half side of the inner square
corners = {'SW': (-1, -1), 'SE': (1, -1), 'NE': (1, 1), 'NW': (-1, 1)}
for k, (sx, sy) in corners.items():
    point(('c', k), xSpecimen + sx*c45, yc + sy*c45)
    point(('i', k), xSpecimen + sx*s, yc + sy*s)
Np = len(pts)

blocks = []      # (quad of 2D indices CCW, cells (n1 n2), grading x1, bottom patch name)


def bottomPatch(i):
    return 'bottomWindow' if i == 1 else 'bottom'


for i in range(5):
    for j in range(3):
        if i == 3 and j == 1:
            continue           # the O-grid
        q = [index[('g', i, j)], index[('g', i + 1, j)],
             index[('g', i + 1, j + 1)], index[('g', i, j + 1)]]
        blocks.append((q, (colCells[i], rowCells[j]), colGrading[i], bottomPatch(i), (i, j)))

outer = {'SW': index[('g', 3, 1)], 'SE': index[('g', 4, 1)],
         'NE': index[('g', 4, 2)], 'NW': index[('g', 3, 2)]}
order = ['SW', 'SE', 'NE', 'NW']
for n in range(4):
    a, b = order[n], order[(n + 1) % 4]
    blocks.append(([outer[a], outer[b], index[('c', b)], index[('c', a)]],
                   (cellsAcross, ringCells), 1.0, 'bottom', None))
    blocks.append(([index[('c', a)], index[('c', b)], index[('i', b)], index[('i', a)]],
                   (cellsAcross, ringCells), 1.0, 'specimen', None))
blocks.append(([index[('i', k)] for k in order], (cellsAcross, cellsAcross), 1.0, 'specimen', None))

zGrading = "((0.5 0.5 %g) (0.5 0.5 %g))" % (zExpansion, 1.0/zExpansion)

out = []
w = out.append
w("""/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\\\    /   O peration     | Version:  v1912
    \\\\  /    A nd           | Website:  www.openfoam.com
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}
// Generated by makeBlockMeshDict.py %s: edit or rerun that script, not this file.
// EFA channel %g x %g x %g mm, specimen D = %g mm at x = %g mm.

convertToMeters 0.001;

vertices
(""" % (" ".join(sys.argv[1:]), L, W, H, D, xSpecimen))
for z in (0.0, H):
    for k, (x, y) in enumerate(pts):
        w("    (%.6f %.6f %.6f)" % (x, y, z))
w(");\n\nblocks\n(")
for q, (n1, n2), gx, _, _ in blocks:
    hexv = q + [v + Np for v in q]
    w("    hex (%s) (%d %d %d) simpleGrading (%g 1 %s)"
      % (" ".join(map(str, hexv)), n1, n2, nz, gx, zGrading))
w(");\n\nedges\n(")
for n in range(4):
    a, b = order[n], order[(n + 1) % 4]
    ang = math.radians(-90 + 90*n)
    mx, my = xSpecimen + r*math.cos(ang), yc + r*math.sin(ang)
    for z, off in ((0.0, 0), (H, Np)):
        w("    arc %d %d (%.6f %.6f %.6f)" % (index[('c', a)] + off, index[('c', b)] + off, mx, my, z))
w(");\n\nboundary\n(")

patches = {'inlet': [], 'outlet': [], 'top': [], 'sides': [],
           'bottom': [], 'bottomWindow': [], 'specimen': []}
for q, _, _, bot, ij in blocks:
    p0, p1, p2, p3 = q
    patches[bot].append((p0, p3, p2, p1))
    patches['top'].append(tuple(v + Np for v in q))
    if ij is None:
        continue
    i, j = ij
    if i == 0:
        patches['inlet'].append((p3, p0, p0 + Np, p3 + Np))
    if i == 4:
        patches['outlet'].append((p1, p2, p2 + Np, p1 + Np))
    if j == 0:
        patches['sides'].append((p0, p1, p1 + Np, p0 + Np))
    if j == 2:
        patches['sides'].append((p2, p3, p3 + Np, p2 + Np))
types = {'inlet': 'patch', 'outlet': 'patch'}
for name in ['inlet', 'outlet', 'top', 'sides', 'bottom', 'bottomWindow', 'specimen']:
    w("    %s\n    {\n        type %s;\n        faces\n        (" % (name, types.get(name, 'wall')))
    for f in patches[name]:
        w("            (%s)" % " ".join(map(str, f)))
    w("        );\n    }")
w(");\n\nmergePatchPairs\n(\n);\n\n"
  "// ************************************************************************* //")
print("\n".join(out))
