<?xml version="1.0"?>
<!-- Unimation Puma 560, standard DH: the Robotics Toolbox's mdl_puma560 (release 10.4).
     Kinematics and dynamics: Armstrong, Khatib & Burdick (1986); motor and friction data:
     Corke & Armstrong-Helouvry (1994/95). Format: lib/models/README.md. -->
<robot name="puma560" title="Puma 560" manufacturer="Unimation" format="dynlab-robot" version="1">
  <comment>Puma 560 (standard DH), as mdl_puma560 of the Robotics Toolbox for MATLAB. Kinematics and dynamics: Armstrong, Khatib and Burdick 1986; motor and friction parameters: Corke and Armstrong-Helouvry 1994/95.</comment>
  <gravity xyz="0 0 9.81"/>
  <link name="link1" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="pi/2"/>
    <limits lower="-160*pi/180" upper="160*pi/180"/>
    <dynamics m="0" r="0 0 0" Jm="200e-6" B="1.48e-3" Tc="0.395 -0.435" G="-62.6111">
      <inertia Ixx="0" Iyy="0.35" Izz="0" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <link name="link2" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0.4318" alpha="0"/>
    <limits lower="-45*pi/180" upper="225*pi/180"/>
    <dynamics m="17.4" r="-0.3638 0.006 0.2275" Jm="200e-6" B="0.817e-3" Tc="0.126 -0.071" G="107.815">
      <inertia Ixx="0.13" Iyy="0.524" Izz="0.539" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <link name="link3" joint="revolute">
    <dh convention="standard" theta="0" d="0.15005" a="0.0203" alpha="-pi/2"/>
    <limits lower="-225*pi/180" upper="45*pi/180"/>
    <dynamics m="4.8" r="-0.0203 -0.0141 0.070" Jm="200e-6" B="1.38e-3" Tc="0.132 -0.105" G="-53.7063">
      <inertia Ixx="0.066" Iyy="0.086" Izz="0.0125" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <link name="link4" joint="revolute">
    <dh convention="standard" theta="0" d="0.4318" a="0" alpha="pi/2"/>
    <limits lower="-110*pi/180" upper="170*pi/180"/>
    <dynamics m="0.82" r="0 0.019 0" Jm="33e-6" B="71.2e-6" Tc="11.2e-3 -16.9e-3" G="76.0364">
      <inertia Ixx="1.8e-3" Iyy="1.3e-3" Izz="1.8e-3" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <link name="link5" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="-pi/2"/>
    <limits lower="-100*pi/180" upper="100*pi/180"/>
    <dynamics m="0.34" r="0 0 0" Jm="33e-6" B="82.6e-6" Tc="9.26e-3 -14.5e-3" G="71.923">
      <inertia Ixx="0.3e-3" Iyy="0.4e-3" Izz="0.3e-3" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <link name="link6" joint="revolute">
    <dh convention="standard" theta="0" d="0" a="0" alpha="0"/>
    <limits lower="-266*pi/180" upper="266*pi/180"/>
    <dynamics m="0.09" r="0 0 0.032" Jm="33e-6" B="36.7e-6" Tc="3.96e-3 -10.5e-3" G="76.686">
      <inertia Ixx="0.15e-3" Iyy="0.15e-3" Izz="0.04e-3" Ixy="0" Iyz="0" Ixz="0"/>
    </dynamics>
  </link>
  <configuration name="qz" q="0 0 0 0 0 0" title="zero angles"/>
  <configuration name="qr" q="0 pi/2 -pi/2 0 0 0" title="ready, arm up"/>
  <configuration name="qs" q="0 0 -pi/2 0 0 0" title="stretched"/>
  <configuration name="qn" q="0 pi/4 pi 0 pi/4 0" title="nominal"/>
</robot>
