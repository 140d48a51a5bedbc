<?xml version="1.0"?>
<!-- The planar two-link arm of the lecture's statics example: the Robotics Toolbox's mdl_twolink
     (Spong, Hutchinson & Vidyasagar): 1 m links, 1 kg point masses at their middles. -->
<robot name="twolink" format="dynlab-robot" version="1">
  <comment>Planar 2R arm (mdl_twolink): a1 = a2 = 1 m, point masses of 1 kg at the middle of each link, no link inertia, no motors or friction. base = trotx(pi/2) puts the arm's plane in the world x-z plane, so gravity acts in the plane of motion.</comment>
  <base xyz="0 0 0" rpy="pi/2 0 0"/>
  <gravity xyz="0 0 9.81"/>
  <link name="link1" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="1" alpha="0"/>
    <dynamics m="1" r="-0.5 0 0"/>
  </link>
  <link name="link2" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="1" alpha="0"/>
    <dynamics m="1" r="-0.5 0 0"/>
  </link>
  <configuration name="qz" q="0 0" title="zero angles"/>
  <configuration name="qn" q="pi/6 -pi/6" title="nominal"/>
</robot>
