#!/usr/bin/env python3
"""Writes the hand-made seeds of fuzz/corpus/kernel_constructors: valid curves of each
constructor, encoded as fuzz_kernel_constructors.cpp decodes bytes (byte_reader.hpp).
Run from the repository root: python3 fuzz/make_kernel_seeds.py"""
import os, struct

OUT = 'fuzz/corpus/kernel_constructors'

class Enc:
    def __init__(self): self.b = bytearray()
    def byte(self, v): self.b.append(v & 0xff); return self
    def flag(self, f): return self.byte(1 if f else 0)
    def integer(self, x, lo): v = x - lo; return self.byte(v >> 8).byte(v)
    def count(self, n): return self.integer(n, 0)
    def real(self, x):
        if float(x).is_integer() and -128 <= x <= 127: return self.byte(0).byte(int(x))
        if float(x * 8).is_integer() and -4096 <= x < 4096: return self.byte(3).integer(int(x * 8), -32768)
        self.byte(7); self.b += struct.pack('>d', x); return self
    def positive(self, x): return self.real(x).byte(1)
    def point(self, p): [self.real(c) for c in p]; return self
    def points(self, ps): [self.point(p) for p in ps]; return self
    def increasing(self, xs):
        self.byte(1).real(xs[0])
        for i, x in enumerate(xs):
            step = xs[i + 1] - x if i + 1 < len(xs) else 0
            if step == 0: self.byte(0)
            else: self.byte(1).positive(step)
        return self
    def weights(self, ws):
        if not ws: return self.byte(0)
        self.byte(4); [self.positive(w) for w in ws]; return self
    def params(self, ts):
        if ts is None: return self.flag(True)
        return self.flag(False).byte(1).increasing(ts)

def which(case, dim): return case | (0x80 if dim == 3 else 0)

def lift(ps, dim): return [list(p) + [0.25 * i] * (dim - 2) for i, p in enumerate(ps)]

seeds = {}
square = [(0, 0), (2, 0), (2, 2), (0, 2)]
wave = [(0, 0), (1, 2), (2, -1), (3, 1), (4, 0), (5, 1.5)]
for dim in (2, 3):
    P = lift(wave, dim)
    # 0 BSpline: clamped cubic, rational quadratic, periodic quadratic
    e = Enc().byte(which(0, dim)).integer(3, -1).count(6).byte(1)
    e.increasing([0, 0, 0, 0, 1, 2, 3, 3, 3, 3]).points(P).weights([]).byte(1)
    seeds[f'bspline_clamped_{dim}d'] = e
    e = Enc().byte(which(0, dim)).integer(2, -1).count(6).byte(1)
    e.increasing([0, 0, 0, 0.5, 0.5, 0.75, 1, 1, 1]).points(P).weights([1, 0.5, 2, 1, 0.25, 1]).byte(1)
    seeds[f'bspline_rational_{dim}d'] = e
    ring = lift(square, dim); ring += ring[:2]
    e = Enc().byte(which(0, dim)).integer(2, -1).count(6).byte(1)
    e.increasing(list(range(9))).points(ring).weights([]).byte(0)
    seeds[f'bspline_periodic_{dim}d'] = e
    # 1 Bezier: cubic, rational quadratic (a quarter circle)
    seeds[f'bezier_cubic_{dim}d'] = Enc().byte(which(1, dim)).count(4).points(P[:4]).weights([])
    seeds[f'bezier_rational_{dim}d'] = Enc().byte(which(1, dim)).count(3).points(lift([(1, 0), (1, 1), (0, 1)], dim)).weights([1, 0.7071067811865476, 1])
    # 2 Hermite: with params, with a parametrization, one segment
    T = lift([(1, 0), (0, 1), (-1, 0), (0, -1)], dim)
    seeds[f'hermite_params_{dim}d'] = Enc().byte(which(2, dim)).count(4).points(P[:4]).byte(1).points(T).byte(0).params([0, 1, 2.5, 3])
    seeds[f'hermite_chord_{dim}d'] = Enc().byte(which(2, dim)).count(4).points(P[:4]).byte(1).points(T).byte(1).byte(1)
    seeds[f'hermite_segment_{dim}d'] = Enc().byte(which(2, dim)).count(0).byte(1).byte(2).points(P[:2] + T[:2])
    # 3 Lagrange
    seeds[f'lagrange_{dim}d'] = Enc().byte(which(3, dim)).count(5).byte(0).increasing([0, 0.5, 1, 2, 4]).byte(1).points(P[:5])
    # 4 natural cubic: each end condition
    for end, name in enumerate(['natural', 'clamped', 'not_a_knot', 'periodic']):
        pts = lift(square + square[:1], dim) if name == 'periodic' else P
        e = Enc().byte(which(4, dim)).count(len(pts)).points(pts).byte(end)
        if name == 'periodic': e.byte(1)  # points.back() = points.front() again
        e.flag(name == 'clamped')
        if name == 'clamped': e.point(T[0])
        e.flag(name == 'clamped')
        if name == 'clamped': e.point(T[1])
        e.flag(True).byte(end % 3)  # a parametrization
        seeds[f'natural_cubic_{name}_{dim}d'] = e
    # 5 cardinal and Catmull-Rom
    seeds[f'cardinal_{dim}d'] = Enc().byte(which(5, dim)).count(6).points(P).real(0.25).real(0.5).flag(False).flag(True)
    seeds[f'catmull_rom_closed_{dim}d'] = Enc().byte(which(5, dim)).count(4).points(lift(square, dim)).real(0).real(0.5).flag(True).flag(False)
    # 6 Kochanek-Bartels: one tension, per-point bias
    e = Enc().byte(which(6, dim)).count(5).points(P[:5])
    e.byte(1).real(0.5).byte(0).byte(2).b += Enc().real(0).real(0.5).real(-0.5).real(0).real(1).b
    e.flag(False)
    seeds[f'kochanek_bartels_{dim}d'] = e
    # 7 Beta-spline, open and closed
    seeds[f'beta_spline_{dim}d'] = Enc().byte(which(7, dim)).count(6).points(P).real(1.5).real(2).flag(False)
    seeds[f'beta_spline_closed_{dim}d'] = Enc().byte(which(7, dim)).count(4).points(lift(square, dim)).real(1).real(0).flag(True)
    # 8 the uniform families
    seeds[f'uniform_bspline_{dim}d'] = Enc().byte(which(8, dim)).integer(3, -1).count(6).points(P).byte(0)
    seeds[f'periodic_bspline_{dim}d'] = Enc().byte(which(8, dim)).integer(3, -1).count(4).points(lift(square, dim)).byte(1).weights([1, 2, 1, 0.5])
    seeds[f'open_uniform_bspline_{dim}d'] = Enc().byte(which(8, dim)).integer(2, -1).count(6).points(P).byte(2).weights([])
    # 9 cubic Bezier chains and Bezier splines
    chain = lift([(0, 0), (1, 1), (2, 1), (3, 0), (4, -1), (5, -1), (6, 0)], dim)
    seeds[f'cubic_bezier_chain_{dim}d'] = Enc().byte(which(9, dim)).flag(True).count(2).byte(1).points(chain).flag(False).byte(1).increasing([0, 1, 3])
    for c, name in enumerate(['c1', 'g1', 'c2']):
        seeds[f'bezier_spline_{name}_{dim}d'] = Enc().byte(which(9, dim)).flag(False).count(6).points(P).byte(c).params(None)
    # 10 polyline
    seeds[f'polyline_{dim}d'] = Enc().byte(which(10, dim)).count(6).points(P).flag(False).byte(1).increasing([0, 1, 2, 4, 8, 9])
    seeds[f'polyline_centripetal_{dim}d'] = Enc().byte(which(10, dim)).count(6).points(P).flag(True).byte(2)

os.makedirs(OUT, exist_ok=True)
for name, e in seeds.items():
    with open(os.path.join(OUT, name + '.bin'), 'wb') as f: f.write(bytes(e.b))
print(len(seeds), 'seeds in', OUT)
