<?xml version="1.0"?>
<!-- Puma 560 in modified (Craig) DH: the Robotics Toolbox's mdl_puma560akb, after Armstrong,
     Khatib & Burdick (1986). Link j stores the alpha and a of the preceding axis. -->
<robot name="puma560akb" manufacturer="Unimation" format="dynlab-robot" version="1">
  <comment>Puma 560, modified DH (mdl_puma560akb): Armstrong, Khatib and Burdick 1986. No friction, no joint limits; motor inertias differ from mdl_puma560.</comment>
  <gravity xyz="0 0 9.81"/>
  <link name="link1" joint="revolute">
    <dh convention="modified" theta="0" d="0" a="0" alpha="0"/>
    <dynamics m="0" r="0 0 0" Jm="291e-6" G="-62.6111">
      <inertia Ixx="0" Iyy="0" Izz="0.35"/>
    </dynamics>
  </link>
  <link name="link2" joint="revolute">
    <dh convention="modified" theta="0" d="0.2435" a="0" alpha="-pi/2"/>
    <dynamics m="17.4" r="0.068 0.006 -0.016" Jm="409e-6" G="107.815">
      <inertia Ixx="0.13" Iyy="0.524" Izz="0.539"/>
    </dynamics>
  </link>
  <link name="link3" joint="revolute">
    <dh convention="modified" theta="0" d="-0.0934" a="0.4318" alpha="0"/>
    <dynamics m="4.8" r="0 -0.070 0.014" Jm="299e-6" G="-53.7063">
      <inertia Ixx="0.066" Iyy="0.0125" Izz="0.066"/>
    </dynamics>
  </link>
  <link name="link4" joint="revolute">
    <dh convention="modified" theta="0" d="0.4331" a="-0.0203" alpha="pi/2"/>
    <dynamics m="0.82" r="0 0 -0.019" Jm="35e-6" G="76.0364">
      <inertia Ixx="1.8e-3" Iyy="1.8e-3" Izz="1.3e-3"/>
    </dynamics>
  </link>
  <link name="link5" joint="revolute">
    <dh convention="modified" theta="0" d="0" a="0" alpha="-pi/2"/>
    <dynamics m="0.34" r="0 0 0" Jm="35e-6" G="71.923">
      <inertia Ixx="0.3e-3" Iyy="0.3e-3" Izz="0.4e-3"/>
    </dynamics>
  </link>
  <link name="link6" joint="revolute">
    <dh convention="modified" theta="0" d="0" a="0" alpha="pi/2"/>
    <dynamics m="0.09" r="0 0 0.032" Jm="35e-6" G="76.686">
      <inertia Ixx="0.15e-3" Iyy="0.15e-3" Izz="0.04e-3"/>
    </dynamics>
  </link>
  <configuration name="qz" q="0 0 0 0 0 0" title="zero angles"/>
  <configuration name="qr" q="0 -pi/2 pi/2 0 0 0" title="ready, arm up"/>
  <configuration name="qstretch" q="0 0 pi/2 0 0 0" title="stretched"/>
</robot>
