#!/usr/bin/env python3
"""bondAll.py TIMEDIR CHI: mark every grain pair of TIMEDIR's contact
history (uniform/demCloud/contactPairs) whose grains overlap now
(lagrangian/demCloud demPosition, d) as an intact cemented bond of cohesion
energy density CHI [J/m3] (contactBond 1, contactBondChi CHI); prints the
number of bonds made."""
import re
import sys


def read(path):
    text = open(path).read()
    head = text[:text.index('}', text.index('FoamFile')) + 1]
    body = re.sub(r'//.*', '', text[len(head):])
    m = re.search(r'(\d+)\s*([({])', body)
    n, kind = int(m.group(1)), m.group(2)
    rest = body[m.end():]
    if kind == '{':
        return head, [rest[:rest.index('}')].strip()] * n
    vals = re.findall(r'\([^()]*\)|[^\s()]+', rest[:rest.rindex(')')])
    return head, vals[:n]


def write(path, head, vals):
    with open(path, 'w') as f:
        f.write(head + '\n\n%d\n(\n' % len(vals))
        f.write('\n'.join(vals))
        f.write('\n)\n')


t, chi = sys.argv[1], sys.argv[2]
g = t + '/lagrangian/demCloud/'
u = t + '/uniform/demCloud/'
_, ids = read(g + 'demId')
_, pos = read(g + 'demPosition')
_, dia = read(g + 'd')
x = {int(i): [float(c) for c in p.strip('()').split()] for i, p in zip(ids, pos)}
d = {int(i): float(v) for i, v in zip(ids, dia)}
_, pairs = read(u + 'contactPairs')
hb, bond = read(u + 'contactBond')
hc, bchi = read(u + 'contactBondChi')
n = 0
for s in range(len(bond)):
    a, b = int(pairs[2*s]), int(pairs[2*s + 1])
    r = sum((x[a][k] - x[b][k])**2 for k in range(3))**0.5
    if r < 0.5*(d[a] + d[b]):
        bond[s], bchi[s] = '1', chi
        n += 1
write(u + 'contactBond', hb, bond)
write(u + 'contactBondChi', hc, bchi)
print(n)
