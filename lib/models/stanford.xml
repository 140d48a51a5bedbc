<?xml version="1.0"?>
<!-- The Stanford arm: the Robotics Toolbox's mdl_stanford (standard DH; joint 3 is prismatic).
     Kinematics: Paul and Kahn; dynamics as the toolbox gives them. -->
<robot name="stanford" manufacturer="Stanford University" format="dynlab-robot" version="1">
  <comment>Stanford arm (mdl_stanford): standard DH, joint 3 prismatic (theta3 = -pi/2 fixed, d3 = q3 in metres, limits 12 to 50 inches). Tool transl(0, 0, 0.263). G = 1, so Jm is the link-side armature. No friction.</comment>
  <tool xyz="0 0 0.263"/>
  <gravity xyz="0 0 9.81"/>
  <link name="link1" joint="revolute">
    <dh convention="standard" theta="0" d="0.412" a="0" alpha="-pi/2"/>
    <limits lower="-170*pi/180" upper="170*pi/180"/>
    <dynamics m="9.29" r="0 0.0175 -0.1105" Jm="0.953" G="1">
      <inertia Ixx="0.276" Iyy="0.255" Izz="0.071"/>
    </dynamics>
  </link>
  <link name="link2" joint="revolute">
    <dh convention="standard" theta="0" d="0.154" a="0" alpha="pi/2"/>
    <limits lower="-170*pi/180" upper="170*pi/180"/>
    <dynamics m="5.01" r="0 -1.054 0" Jm="2.193" G="1">
      <inertia Ixx="0.108" Iyy="0.018" Izz="0.100"/>
    </dynamics>
  </link>
  <link name="link3" joint="prismatic">
    <dh convention="standard" theta="-pi/2" d="0" a="0" alpha="0"/>
    <limits lower="12*0.0254" upper="50*0.0254"/>
    <dynamics m="4.25" r="0 0 -6.447" Jm="0.782" G="1">
      <inertia Ixx="2.51" Iyy="2.51" Izz="0.006"/>
    </dynamics>
  </link>
  <link name="link4" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="-pi/2"/>
    <limits lower="-170*pi/180" upper="170*pi/180"/>
    <dynamics m="1.08" r="0 0.092 -0.054" Jm="0.106" G="1">
      <inertia Ixx="0.002" Iyy="0.001" Izz="0.001"/>
    </dynamics>
  </link>
  <link name="link5" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="pi/2"/>
    <limits lower="-90*pi/180" upper="90*pi/180"/>
    <dynamics m="0.630" r="0 0.566 0.003" Jm="0.097" G="1">
      <inertia Ixx="0.003" Iyy="0.0004" Izz="0"/>
    </dynamics>
  </link>
  <link name="link6" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="0"/>
    <limits lower="-170*pi/180" upper="170*pi/180"/>
    <dynamics m="0.51" r="0 0 1.554" Jm="0.020" G="1">
      <inertia Ixx="0.013" Iyy="0.013" Izz="0.0003"/>
    </dynamics>
  </link>
  <configuration name="qz" q="0 0 0 0 0 0" title="zero angles"/>
</robot>
