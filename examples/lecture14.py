#!/usr/bin/env python3
"""The toolbox session of Lecture 14, line by line, with dynlab's Python module.

Each MATLAB command of the lecture is echoed (">> ..."), then the Python that does it, then its
result as the toolbox prints it (dynlab.display: 4 decimals, dynlab's number policy).

    PYTHONPATH=build/python /usr/bin/python3 examples/lecture14.py

Gravity is the MATLAB toolbox's convention, as in the lecture: [0 0 9.81] is the base's upward
acceleration (the Python toolbox writes [0 0 -9.81]).
"""
import numpy as np

import dynlab


def step(matlab, python, name=None, value=None):
    """Echo one command of the session and, if it has one, its result."""
    print(f">> {matlab}")
    print(f"   # {python}")
    if value is not None:
        print(dynlab.display(name, value))


def main():
    step("mdl_puma560", 'p560 = dynlab.load_robot("puma560")')
    p560 = dynlab.load_robot("puma560")
    qz = np.zeros(p560.n)
    qn, qr = p560.configuration("qn"), p560.configuration("qr")

    step("Q = p560.rne(qn, qz, qz)", "Q = p560.rne(qn, qz, qz)", "Q", p560.rne(qn, qz, qz))
    step("Q = p560.rne(qn, qz, qz, 'gravity', [0 0 0])", "Q = p560.rne(qn, qz, qz, gravity=[0, 0, 0])",
         "Q", p560.rne(qn, qz, qz, gravity=[0, 0, 0]))

    q = dynlab.jtraj(qz, qr, 10).q
    step("q = jtraj(qz, qr, 10)", "q = dynlab.jtraj(qz, qr, 10).q", "q", q)
    Q = p560.rne(q, 0 * q, 0 * q)
    step("Q = p560.rne(q, 0*q, 0*q)", "Q = p560.rne(q, 0 * q, 0 * q)", "Q", Q)
    step("about(Q)", "Q.shape, Q.nbytes")
    print(f"Q [double] : {Q.shape[0]}x{Q.shape[1]} ({Q.nbytes} bytes)")
    step("Q(5,:)", "Q[4, :]", "ans", Q[4, :])
    step("p560.rne(qn, [1 0 0 0 0 0], qz, 'gravity', [0 0 0])",
         "p560.rne(qn, [1, 0, 0, 0, 0, 0], qz, gravity=[0, 0, 0])",
         "ans", p560.rne(qn, np.array([1.0, 0, 0, 0, 0, 0]), qz, gravity=[0, 0, 0]))

    step("gravload = p560.gravload(qn)", "gravload = p560.gravload(qn)", "gravload", p560.gravload(qn))
    step("p560.gravity'", "p560.gravity", "ans", p560.gravity)
    step("M = p560.inertia(qn)", "M = p560.inertia(qn)", "M", p560.inertia(qn))
    qd = np.array([0.0, 0, 1, 0, 0, 0])
    step("qd = [0 0 1 0 0 0];", "qd = np.array([0, 0, 1, 0, 0, 0])")
    step("C = p560.coriolis(qn, qd)", "C = p560.coriolis(qn, qd)", "C", p560.coriolis(qn, qd))

    step("p560.payload(2.5, [0 0 0.1]);", "p560.payload(2.5, [0, 0, 0.1])")
    p560.payload(2.5, [0, 0, 0.1])
    step("M_loaded = p560.inertia(qn)", "M_loaded = p560.inertia(qn)", "M_loaded", p560.inertia(qn))
    Q, Wb = p560.rne(qn, qz, qz, base_wrench=True)
    step("[Q,Wb] = p560.rne(qn, qz, qz);", "Q, Wb = p560.rne(qn, qz, qz, base_wrench=True)")
    step("Wb'", "Wb", "ans", Wb)
    step("sum( [p560.links.m] )", "sum(p560.link_masses)", "ans", np.array(sum(p560.link_masses)))


if __name__ == "__main__":
    main()
