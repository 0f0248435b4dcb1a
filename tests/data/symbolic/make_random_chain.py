#!/usr/bin/env python3
"""Writes a random serial chain as URDF (docs/derive.md, the 10-DoF figure):
python3 make_random_chain.py N SEED > chain.urdf

Like a real arm's: joint axes along +-x, +-y or +-z of the link frame, joint origins turned by
multiples of pi/2 (rpy), offsets, masses, centres of mass and inertias random with 3 decimals
(each inertia diagonal and physical). Every number is printed as written, so that eldyn's
exact rationals are the file's decimals.
"""
import random
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10
seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1
rng = random.Random(seed)
r3 = lambda lo, hi: round(rng.uniform(lo, hi), 3)
halfpi = "1.5707963267948966"
print('<?xml version="1.0"?>')
print(f'<!-- random {n}-joint chain, seed {seed}: tests/data/symbolic/make_random_chain.py -->')
print(f'<robot name="random_chain_{n}">')
print('  <link name="base"/>')
for i in range(1, n + 1):
    a, b = r3(0.01, 0.3), r3(0.01, 0.3)
    c = round(rng.uniform(abs(a - b) + 0.001, a + b - 0.001), 3)
    print(f'  <link name="link{i}">')
    print(f'    <inertial><origin xyz="{r3(-0.2, 0.2)} {r3(-0.2, 0.2)} {r3(-0.2, 0.2)}" rpy="0 0 0"/>'
          f'<mass value="{r3(0.5, 5)}"/>'
          f'<inertia ixx="{a}" ixy="0" ixz="0" iyy="{b}" iyz="0" izz="{c}"/></inertial>')
    print('  </link>')
    rpy = " ".join(rng.choice(["0", halfpi, "-" + halfpi]) for _ in range(3))
    axis = [0, 0, 0]
    axis[rng.randrange(3)] = rng.choice([1, -1])
    print(f'  <joint name="joint{i}" type="revolute"><parent link="{"base" if i == 1 else f"link{i-1}"}"/>'
          f'<child link="link{i}"/><origin xyz="{r3(-0.4, 0.4)} {r3(-0.4, 0.4)} {r3(-0.4, 0.4)}" rpy="{rpy}"/>'
          f'<axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>'
          f'<limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>')
print('</robot>')
