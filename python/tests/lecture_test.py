"""The dynlab Python module reproduces the numbers of the lecture's toolbox session.

The expected values are the ones lib's C++ tests check (lib/tests/dynamics/*_test.cpp), as the
lecture prints them: 4 decimals, so each is compared within half a unit of the last printed digit
(absolute 0.5e-4 + 1e-12, relative 0). Run with PYTHONPATH=build/python.
"""
import os
import unittest

import numpy as np

import dynlab

PRINTED = dict(rtol=0, atol=0.5e-4 + 1e-12)  # the lecture's 4 printed decimals
TIGHT = dict(rtol=1e-9, atol=1e-9)  # two computations of the same quantity
QZ = np.zeros(6)

GRAVITY_TORQUE_QN = [-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0]
RNE_ALONG_JTRAJ = [[0, 37.4837, 0.2489, 0, 0, 0],
                   [0.0000, 37.4590, 0.2489, 0, 0, 0],
                   [-0.0000, 37.0931, 0.2489, 0.0000, 0.0000, 0],
                   [0.0000, 35.1470, 0.2489, -0.0000, -0.0000, 0],
                   [0.0000, 29.8883, 0.2489, 0, 0, 0],
                   [0.0000, 21.1462, 0.2489, 0, 0, 0],
                   [-0.0000, 11.3341, 0.2489, 0.0000, 0.0000, 0],
                   [0.0000, 3.6906, 0.2489, -0.0000, -0.0000, 0],
                   [0.0000, -0.1006, 0.2489, 0, 0, 0],
                   [-0.0000, -0.7752, 0.2489, 0, 0, 0]]
INERTIA_QN = [[3.6594, -0.4044, 0.1006, -0.0025, 0.0000, -0.0000],
              [-0.4044, 4.4137, 0.3509, 0.0000, 0.0024, 0.0000],
              [0.1006, 0.3509, 0.9378, 0.0000, 0.0015, 0.0000],
              [-0.0025, 0.0000, 0.0000, 0.1925, 0.0000, 0.0000],
              [0.0000, 0.0024, 0.0015, 0.0000, 0.1713, 0.0000],
              [-0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941]]
INERTIA_QN_LOADED = [[4.8902, -0.3992, 0.2162, -0.1243, 0.0000, -0.0000],
                     [-0.3992, 5.5908, 1.0243, 0.0000, 0.1746, 0.0000],
                     [0.2162, 1.0243, 1.5569, -0.0000, 0.0983, 0.0000],
                     [-0.1243, 0.0000, -0.0000, 0.2050, 0.0000, 0.0000],
                     [0.0000, 0.1746, 0.0983, 0.0000, 0.1963, 0.0000],
                     [-0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941]]
CORIOLIS_QN_QD3 = [[0.3607, -0.0957, -0.0957, 0.0005, -0.0004, 0.0000],
                   [-0.0000, 0.3858, 0.3858, 0, -0.0000, 0],
                   [0, 0, -0.0000, 0.0000, -0.0009, 0],
                   [-0.0000, 0.0000, 0.0000, -0.0000, 0.0000, -0.0000],
                   [0.0000, 0.0009, 0.0009, 0, 0, 0],
                   [0.0000, 0, 0, 0.0000, 0, 0]]


class LectureSession(unittest.TestCase):
    def setUp(self):
        self.p560 = dynlab.load_robot("puma560")
        self.qn = self.p560.configuration("qn")

    def assertClose(self, actual, expected, tolerance):
        np.testing.assert_allclose(np.asarray(actual), np.asarray(expected, dtype=float), **tolerance)

    def test_rne_at_qn_is_the_gravity_torque(self):
        self.assertClose(dynlab.rne(self.p560, self.qn, QZ, QZ), GRAVITY_TORQUE_QN, PRINTED)
        self.assertClose(self.p560.rne(self.qn, QZ, QZ), GRAVITY_TORQUE_QN, PRINTED)

    def test_rne_without_gravity_is_zero(self):
        self.assertClose(self.p560.rne(self.qn, QZ, QZ, gravity=[0, 0, 0]), np.zeros(6), PRINTED)

    def test_rne_along_jtraj_is_the_lecture_table(self):
        q = dynlab.jtraj(QZ, self.p560.configuration("qr"), 10).q
        self.assertEqual(q.shape, (10, 6))
        Q = self.p560.rne(q, 0 * q, 0 * q)
        self.assertEqual(Q.shape, (10, 6))
        self.assertClose(Q, RNE_ALONG_JTRAJ, PRINTED)
        self.assertClose(Q[4, :], RNE_ALONG_JTRAJ[4], PRINTED)  # the lecture's Q(5,:)

    def test_rne_with_joint_1_moving_is_friction(self):
        qd = np.array([1.0, 0, 0, 0, 0, 0])
        self.assertClose(self.p560.rne(self.qn, qd, QZ, gravity=[0, 0, 0]),
                         [30.5332, 0.6280, -0.3607, -0.0003, -0.0000, 0], PRINTED)
        self.assertClose(self.p560.friction(qd)[0], -30.5332, PRINTED)

    def test_gravload_and_gravity(self):
        self.assertClose(self.p560.gravload(self.qn), GRAVITY_TORQUE_QN, PRINTED)
        self.assertClose(self.p560.gravity, [0, 0, 9.81], TIGHT)

    def test_inertia_and_coriolis(self):
        self.assertClose(self.p560.inertia(self.qn), INERTIA_QN, PRINTED)
        self.assertClose(self.p560.coriolis(self.qn, [0, 0, 1, 0, 0, 0]), CORIOLIS_QN_QD3, PRINTED)

    def test_payload_changes_inertia_and_base_wrench(self):
        _, wb = self.p560.rne(self.qn, QZ, QZ, base_wrench=True)
        self.assertClose(wb, [-0.0000, 0.0000, 230.0445, -48.4024, -31.6399, -0.0000], PRINTED)
        self.p560.payload(2.5, [0, 0, 0.1])
        self.assertClose(self.p560.inertia(self.qn), INERTIA_QN_LOADED, PRINTED)
        Q, wb = self.p560.rne(self.qn, QZ, QZ, base_wrench=True)
        self.assertClose(wb, [-0.0000, 0.0000, 253.6866, -51.9499, -48.1620, -0.0000], PRINTED)
        self.assertClose(sum(self.p560.link_masses), 25.86, TIGHT)
        self.assertClose(wb[2], 25.86 * 9.81, TIGHT)

    def test_the_equations_of_motion_agree(self):
        """Q = M qdd + C qd + F + G, and accel inverts rne (the same model, two algorithms)."""
        qd = np.array([0.1, -0.2, 0.3, 0.1, 0.2, -0.1])
        qdd = np.array([0.5, 0.1, -0.3, 0.2, 0.0, 0.4])
        p = self.p560
        tau = p.rne(self.qn, qd, qdd)
        by_terms = p.inertia(self.qn) @ qdd + p.coriolis(self.qn, qd) @ qd - p.friction(qd) + p.gravload(self.qn)
        self.assertClose(tau, by_terms, TIGHT)
        self.assertClose(p.accel(self.qn, qd, tau), qdd, TIGHT)
        self.assertClose(p.itorque(self.qn, qdd), p.inertia(self.qn) @ qdd, TIGHT)

    def test_kinematics_shapes_and_frames(self):
        T = self.p560.fkine(self.qn)
        self.assertEqual(T.shape, (4, 4))
        self.assertClose(T[3, :], [0, 0, 0, 1], TIGHT)
        J0, Je = self.p560.jacob0(self.qn), self.p560.jacobe(self.qn)
        self.assertEqual(J0.shape, (6, 6))
        R = T[:3, :3]
        self.assertClose(J0[:3, :], R @ Je[:3, :], TIGHT)  # the same velocity in two frames
        self.assertEqual(self.p560.cinertia(self.qn).shape, (6, 6))

    def test_bad_input_is_a_value_error_with_the_calculator_message(self):
        with self.assertRaisesRegex(ValueError, "^q has 3 values; puma560 has 6 joints$"):
            self.p560.inertia([1, 2, 3])
        with self.assertRaisesRegex(ValueError, r"^puma560 has no configuration named 'qx' \(it has: "):
            self.p560.configuration("qx")
        with self.assertRaises(ValueError):
            dynlab.load_robot("no-such-robot")
        with self.assertRaisesRegex(ValueError, "is not one$"):
            dynlab.load_robot("puma560", base="world")

    def test_version(self):
        self.assertRegex(dynlab.__version__, r"^\d+\.\d+\.\d+$")


class LoadingRobots(unittest.TestCase):
    """load_robot takes a shipped name, a dynlab XML file or a URDF cut by base= and tip=."""
    DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "lib", "tests", "data")

    def test_urdf_with_tip(self):
        ur5 = dynlab.load_robot(os.path.join(self.DATA, "ur5.urdf"), tip="tool0")
        self.assertEqual((ur5.name, ur5.n), ("ur5", 6))
        # lib's urdf test: the chain to tool0 weighs 16.9939 kg (masses as written in the file)
        np.testing.assert_allclose(sum(ur5.link_masses), 16.9939, rtol=1e-14, atol=0)
        self.assertEqual(ur5.rne(np.zeros(6), np.zeros(6), np.zeros(6)).shape, (6,))

    def test_urdf_to_a_finger_warns(self):
        arm = dynlab.load_robot(os.path.join(self.DATA, "ur5.urdf"), tip="finger_right")
        self.assertEqual(arm.n, 7)
        self.assertEqual(len(arm.warnings), 1)
        self.assertIn("finger_right", arm.warnings[0])

    def test_robot_xml_file(self):
        ur5 = dynlab.load_robot(os.path.join(self.DATA, "ur5_dh.xml"))
        self.assertEqual(ur5.n, 6)


if __name__ == "__main__":
    unittest.main()
