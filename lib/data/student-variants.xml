<?xml version="1.0"?>
<!-- The physical ranges of a student's own worked examples (lib/include/dynlab/examples/
     student_variant.hpp). Each parameter is drawn from min, min + step, ..., max by a keyed PRF
     (HMAC-SHA256 of the course secret and the student ID), so that the numbers are ones a student
     can type. A variant is kept only when lib's validation passes and M is well-conditioned at the
     poses used (the <check> bounds); otherwise the next draw is taken. Units are the ones named:
     m, kg, kg m^2, deg (stored in rad). -->
<student-variants format="dynlab-student-variants" version="1">
  <!-- Lecture: "Static Forces - Example". A desk-sized arm and a load a person can lift, held at a
       pose of the student's own (the lecture's is the stretched arm, θ = 0). The shoulder stays
       within 45° of level and the elbow bends one way, 20° to 140°: |sin θ₂| >= sin 20° keeps J
       invertible (the stretched arm is singular), and the load stays out in front. -->
  <example name="statics_arm">
    <parameter name="l1" unit="m" min="0.4" max="1.5" step="0.05"/>
    <parameter name="l2" unit="m" min="0.3" max="1.2" step="0.05"/>
    <parameter name="link_mass" unit="kg" min="0.5" max="3" step="0.1"/>
    <parameter name="load_mass" unit="kg" min="2" max="20" step="0.5"/>
    <parameter name="theta1" unit="deg" min="-45" max="45" step="5"/>
    <parameter name="theta2" unit="deg" min="20" max="140" step="5"/>
  </example>
  <!-- Lecture: "Mass Distribution". A box one hand can hold to one a crane lifts, rotated about z. -->
  <example name="box">
    <parameter name="mass" unit="kg" min="1" max="25" step="0.5"/>
    <parameter name="a" unit="m" min="0.05" max="0.6" step="0.01"/>
    <parameter name="b" unit="m" min="0.05" max="0.6" step="0.01"/>
    <parameter name="c" unit="m" min="0.05" max="0.6" step="0.01"/>
    <parameter name="yaw" unit="deg" min="5" max="85" step="5"/>
  </example>
  <!-- Lecture: "Acceleration of a Rigid Body". The point Q on the turning arm, and how far round
       the arm has turned. -->
  <example name="rotating_body">
    <parameter name="Q_x" unit="m" min="0.2" max="1" step="0.05"/>
    <parameter name="Q_y" unit="m" min="-0.5" max="0.5" step="0.05"/>
    <parameter name="Q_z" unit="m" min="-0.3" max="0.3" step="0.05"/>
    <parameter name="yaw" unit="deg" min="0" max="355" step="5"/>
  </example>
  <!-- Lecture: "The Newton-Euler Formulation". The data-flow figure's pose. -->
  <example name="newton_euler_arm">
    <parameter name="q1" unit="deg" min="-80" max="80" step="5"/>
    <parameter name="q2" unit="deg" min="-120" max="120" step="5"/>
    <parameter name="q3" unit="deg" min="-120" max="120" step="5"/>
  </example>
  <!-- Lecture: the toolbox session's p560.payload(m, [0 0 z]): up to the Puma 560's rated 2.5 kg
       and twice it. -->
  <example name="toolbox_session">
    <parameter name="payload_mass" unit="kg" min="0.5" max="5" step="0.1"/>
    <parameter name="payload_z" unit="m" min="0.02" max="0.2" step="0.01"/>
  </example>
  <!-- Lecture: "Lagrangian Formulation of Manipulator Dynamics", the textbook's planar two-link
       arm (the lecture's set is mdl_twolink's). Links a desk robot could have: lc1 <= 0.4 m stays
       inside the shortest l1, I up to a 2 kg, 1.2 m rod's m l²/12. -->
  <example name="lagrange_arm">
    <parameter name="m1" unit="kg" min="0.5" max="5" step="0.1"/>
    <parameter name="m2" unit="kg" min="0.5" max="5" step="0.1"/>
    <parameter name="l1" unit="m" min="0.4" max="1.5" step="0.05"/>
    <parameter name="lc1" unit="m" min="0.1" max="0.4" step="0.05"/>
    <parameter name="lc2" unit="m" min="0.1" max="0.6" step="0.05"/>
    <parameter name="I1" unit="kg m^2" min="0" max="0.24" step="0.01"/>
    <parameter name="I2" unit="kg m^2" min="0" max="0.24" step="0.01"/>
  </example>
  <!-- The largest condition number (2-norm) of M at the poses used: the statics arm at theta,
       the Newton-Euler arm at q, the Lagrange arm at θ = (0, 0) and qn = (π/6, −π/6). -->
  <check name="max_condition_statics_arm" value="500"/>
  <check name="max_condition_newton_euler_arm" value="500"/>
  <check name="max_condition_lagrange_arm" value="500"/>
</student-variants>
