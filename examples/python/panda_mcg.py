#!/usr/bin/env python3
"""Loads the Panda and prints M(q), C(q, qd) and g(q) at one state, and checks them against
the inverse dynamics: tau = M qdd + C qd + g + tau_f(qd) (the bundled Panda has joint
friction)."""
import os

import numpy as np

import eldyn

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
model = eldyn.load(os.path.join(ROOT, "models", "panda.urdf"))
q = np.array([0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.5])      # rad
qd = np.array([0.5, -0.3, 0.2, 0.4, -0.6, 0.1, 0.8])     # rad/s
qdd = np.array([1.0, 0.5, -0.5, 0.2, 0.0, -1.0, 0.3])    # rad/s^2

np.set_printoptions(precision=4, suppress=True, linewidth=120)
print(model, "\njoints:", model.joint_names)
M = eldyn.crba(model, q)                  # (7, 7) kg m^2
C = eldyn.coriolis_matrix(model, q, qd)   # (7, 7), C_kj = sum_i c_ijk qd_i
g = eldyn.gravity(model, q)               # (7,) N m
print("M(q) =\n", M, "\nC(q, qd) =\n", C, "\ng(q) =", g)
tau = eldyn.rnea(model, q, qd, qdd)
print("tau = M qdd + C qd + g + tau_f:", tau)
print("max |difference|:", np.abs(M @ qdd + C @ qd + g + eldyn.friction_torque(model, qd) - tau).max())
