<?xml version="1.0"?>
<cases assignment="equations-of-motion" set="visible" generator="make-cases" seed="14">
  <case id="puma560-qn" function="inertia_matrix" weight="1" note="the lecture's M(qn) without the motor inertia">
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="robot" string="puma560" />
    <expected name="M" rows="6" cols="6" matrix="2.8753454435107897 -0.4043612460415187 0.1006136477797839 -0.0025169558280306098 1.8973538018496328e-19 -3.3881317890172014e-21  -0.40436124604151874 2.08892708863579 0.35089066495641463 5.955294312056376e-19 0.0023595130678948925 2.449293598294707e-21  0.1006136477797839 0.3508906649564147 0.3609682432770396 5.416849763937597e-19 0.0014801663885198012 2.449293598294707e-21  -0.00251695582803061 5.955294312056377e-19 5.416849763937597e-19 0.0017410799999999999 2.6238095329417384e-20 2.8284271247461902e-05  1.9919307497304573e-19 0.002359513067894893 0.0014801663885198012 2.6238095329417384e-20 0.00064216 2.4492935982947065e-21  -6.66133814775094e-21 2.4492935982947065e-21 2.4492935982947065e-21 2.8284271247461902e-05 2.4492935982947065e-21 4e-05" />
  </case>
  <case id="puma560-qn" function="gravity_torque" weight="1" note="the lecture's gravload(qn)">
    <input name="gravity" vector="0 0 9.81" />
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="robot" string="puma560" />
    <expected name="G" vector="3.552713678800501e-15 31.639880378357116 6.035138023010512 8.347612576538592e-18 0.028252799999999998 0" />
  </case>
  <case id="puma560-qn-e3" function="velocity_torque" weight="1" note="C(qn, e3) e3: the lecture's Coriolis matrix times qd">
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="qd" vector="0 0 1 0 0 0" />
    <input name="robot" string="puma560" />
    <expected name="Cqd" vector="-0.09566114712454397 0.38575564067937507 1.734723475976807e-18 8.524499121748036e-20 0.0009206869702303817 0" />
  </case>
  <case id="twolink-random" function="inertia_matrix" weight="1">
    <input name="q" vector="1.5855708184693889 0.2140460764732195" />
    <input name="robot" string="twolink" />
    <expected name="M" rows="2" cols="2" matrix="2.4771794667976135 0.7385897333988067  0.7385897333988067 0.25" />
  </case>
  <case id="twolink-random" function="gravity_torque" weight="1">
    <input name="gravity" vector="0 9.81 6.006892549817768e-16" />
    <input name="q" vector="1.384859053016065 -1.3827052639260244" />
    <input name="robot" string="twolink" />
    <expected name="G" vector="7.625317313986606 4.9049886233291415" />
  </case>
  <case id="twolink-random" function="velocity_torque" weight="1">
    <input name="q" vector="-2.9063881185799487 -3.0032581702046475" />
    <input name="qd" vector="0.2738297703212762 -1.5199337382124432" />
    <input name="robot" string="twolink" />
    <expected name="Cqd" vector="0.10188912837346582 -0.00516982396721265" />
  </case>
</cases>
