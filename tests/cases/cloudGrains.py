#!/usr/bin/env python3
"""cloudGrains.py DIR...: 'origId x y z' of every grain of the cloud folders
DIR (<time>/lagrangian/demCloud), one a line. The case tests' one reader of
OpenFOAM lists: entries() is imported by the scripts that compare clouds
(tests/cases/decomposedCoupling/compare.py)."""
import re, sys
def entries(path):
    # an OpenFOAM list: 'N ( ... )' on many lines, 'N(...)' on one line
    # (short lists) or 'N{v}' (uniform); the FoamFile header skipped
    text = open(path).read()
    text = text[text.index('}', text.index('FoamFile')) + 1:]
    text = re.sub(r'//.*', '', text)
    m = re.search(r'(\d+)\s*([({])', text)
    n, kind = int(m.group(1)), m.group(2)
    body = text[m.end():]
    if kind == '{':
        return [body[:body.index('}')].strip()]*n
    vals = re.findall(r'\([^()]*\)|[^\s()]+', body[:body.rindex(')')])
    return vals[:n]
if __name__ == '__main__':
    for d in sys.argv[1:]:
        for i, x in zip(entries(d + '/origId'), entries(d + '/demPosition')):
            print(i, x.strip('()'))
