#!/usr/bin/env python3
"""Writes the cut-down STEP seeds of fuzz/corpus/model_reading from the team's real files
(../shared/data/real, sources in its SOURCES.md) and data/samples/carbody.stp: each keeps
the file's header, its product and representation structure and units, but only the first
face of each shell (or the first item of each set), and drops the presentation (styles,
colours, layers). The first byte of a seed picks the reader in fuzz_model_reading.cpp
(even: .stp, odd: .igs; bit 1 set: no healing), so it is prepended here.
Run from the repository root: python3 fuzz/make_model_seeds.py [REAL_DATA_DIR]"""
import os, re, sys

real = sys.argv[1] if len(sys.argv) > 1 else '../shared/data/real'
OUT = 'fuzz/corpus/model_reading'
LIMIT = 20000

ROOTS = ('SHAPE_DEFINITION_REPRESENTATION', 'SHAPE_REPRESENTATION_RELATIONSHIP',
         'REPRESENTATION_RELATIONSHIP', 'NEXT_ASSEMBLY_USAGE_OCCURRENCE',
         'CONTEXT_DEPENDENT_SHAPE_REPRESENTATION')
CUT = ('OPEN_SHELL', 'CLOSED_SHELL', 'SHELL_BASED_SURFACE_MODEL', 'GEOMETRIC_CURVE_SET',
       'GEOMETRIC_SET', 'SHAPE_REPRESENTATION', 'MANIFOLD_SURFACE_SHAPE_REPRESENTATION',
       'ADVANCED_BREP_SHAPE_REPRESENTATION', 'GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION',
       'EDGE_BASED_WIREFRAME_MODEL', 'EDGE_BASED_WIREFRAME_SHAPE_REPRESENTATION', 'CONNECTED_EDGE_SET')

def entities(text):
    data = text[text.index('DATA;') + 5:text.rindex('ENDSEC;')]
    out = {}
    for m in re.finditer(r"#(\d+)\s*=\s*((?:'[^']*'|[^;'])*);", data):
        out[int(m.group(1))] = m.group(2).strip()
    return text[:text.index('DATA;')], out

def type_of(body):
    m = re.match(r'\(?\s*([A-Z_0-9]+)', body)
    return m.group(1) if m else ''

def cut_first_list(body, keep):
    # The first list of references (#a,#b,...) keeps its first `keep` entries.
    def repl(m):
        refs = re.findall(r'#\d+', m.group(0))
        return '(' + ','.join(refs[:keep]) + ')'
    return re.sub(r'\((?:\s*#\d+\s*,)+\s*#\d+\s*\)', repl, body, count=1)

def cut_down(path, keep, tag):
    header, ents = entities(open(path, errors='replace').read())
    for i, body in ents.items():
        if type_of(body) in CUT: ents[i] = cut_first_list(body, keep)
    seen, stack = set(), [i for i, b in ents.items() if type_of(b) in ROOTS or any(r in b[:80] for r in ROOTS)]
    while stack:
        i = stack.pop()
        if i in seen or i not in ents: continue
        seen.add(i)
        stack += [int(r) for r in re.findall(r'#(\d+)', re.sub(r"'[^']*'", '', ents[i]))]
    body = ''.join(f'#{i}={ents[i]};\n' for i in sorted(seen))
    text = header + 'DATA;\n' + body + 'ENDSEC;\nEND-ISO-10303-21;\n'
    name = f'{os.path.basename(path)[:-4]}_{tag}.stp'
    data = b'\x00' + text.encode()
    if len(data) >= LIMIT or not seen:
        print('skipped', name, len(data)); return
    open(os.path.join(OUT, name), 'wb').write(data)
    print('wrote', name, len(data))

os.makedirs(OUT, exist_ok=True)
steps = sorted(os.path.join(real, f) for f in os.listdir(real) if f.endswith('.stp'))
for path in steps + ['data/samples/carbody.stp']:
    for keep, tag in ((1, 'one_face'), (3, 'three_faces')):
        try: cut_down(path, keep, tag)
        except ValueError as e: print('skipped', path, e)

# Whole small files, as they are: IGES (first byte 1), a few unhealed (3 and 2), and the
# bad inputs of tests/bad_inputs.
whole = [(os.path.join(real, f), 1) for f in ('single_bspline_curve.igs', 'igesio_sample_curves.igs',
                                              'rhino_free_curves.igs', 'disc_2d_profile.igs')]
whole += [(os.path.join(real, 'rhino_free_curves.igs'), 3), (os.path.join(OUT, 'fuselage_one_face.stp'), 2)]
whole += [('tests/bad_inputs/' + f, 1 if f.endswith('.igs') else 0)
          for f in ('truncated.igs', 'truncated.stp', 'random_bytes.stp')]
for path, first in whole:
    data = open(path, 'rb').read()
    if path.startswith(OUT): data = data[1:]
    name = os.path.basename(path).rsplit('.', 1)[0] + ('_raw' if first & 2 else '') + ('.igs' if first & 1 else '.stp')
    if path.startswith('tests/'): name = 'bad_' + name
    if len(data) + 1 < LIMIT:
        open(os.path.join(OUT, name), 'wb').write(bytes([first]) + data)
        print('wrote', name, len(data) + 1)
