#!/usr/bin/env python3
"""Writes the seed corpus corpus/riccati/*.bin in the byte layout of
fuzz_riccati.cpp (n, m, flags, then tagged doubles). Run from tests/fuzz/."""
import struct


def small(v):  # tag t < 0x80 encodes the exact value (t - 64) / 8
    t = int(v * 8) + 64
    assert 0 <= t < 128 and (t - 64) / 8 == v
    return bytes([t])


def raw(v):  # tag >= 0x90: the next 8 bytes are the double
    return bytes([0xff]) + struct.pack('<d', v)


def special(i):  # tag 0x80 + i: fuzz_riccati.cpp's kSpecials[i]
    return bytes([0x80 + i])


def seed(name, n, m, flags, entries):
    with open('corpus/riccati/' + name, 'wb') as f:
        f.write(bytes([n - 1, m - 1, flags]) + b''.join(entries))


def column_major(matrix, encode=small):
    return [encode(matrix[r][c]) for c in range(len(matrix[0])) for r in range(len(matrix))]


def diagonal(size, value):
    return [[value if r == c else 0 for c in range(size)] for r in range(size)]


# scalar a = b = q = r = 1, f = 2, tau = 1, raw weights, shift 0
seed('scalar_raw.bin', 1, 1, 0, [small(1), small(1), small(1), small(1), small(2), small(1), small(0)])
# scalar, constructed weights, stiff a = -8, horizon 1e8 (special 13)
seed('scalar_constructed.bin', 1, 1, 7, [small(-8), small(1), small(1), small(0.5), small(1), special(13), small(0.5)])
# double integrator, Q = I, R = 1, F = 0, tau = 5
seed('double_integrator.bin', 2, 1, 0,
     column_major([[0, 1], [0, 0]]) + column_major([[0], [1]]) + column_major(diagonal(2, 1)) + [small(1)] +
     column_major(diagonal(2, 0)) + [small(5), small(0)])
# 6x3 quadrotor-like translation subsystem, constructed weights
A = [[0] * 6 for _ in range(6)]
B = [[0] * 3 for _ in range(6)]
for i in range(3):
    A[i][i + 3], A[i + 3][i + 3], B[i + 3][i] = 1, -0.125, 1
seed('translation_6x3.bin', 6, 3, 7,
     column_major(A) + column_major(B) + column_major(diagonal(6, 1)) + column_major(diagonal(3, 0.5)) +
     column_major(diagonal(6, 2)) + [small(7.875), small(0.125)])
# non-finite, huge and tiny entries
seed('specials.bin', 2, 2, 7, [special(9), special(4), special(11), special(8)] + [special(i % 16) for i in range(20)])
seed('raw_doubles.bin', 3, 1, 2, [raw(1e-310), raw(-3.5), raw(1e154)] * 10)
