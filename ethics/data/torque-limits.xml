<?xml version="1.0" encoding="UTF-8"?>
<!-- Joint torque limits for the safety exercise: |τ_i| ≤ max (N·m), symmetric. One <robot> per
     shipped model (lib/models), joints in chain order. Every set says where it comes from. -->
<torque-limits format="dynlab-torque-limits" version="1" unit="N·m">
  <robot model="twolink" basis="design assumption">
    <source>Not a real robot's data. The courseware's two-link arm for the lecture's statics example (l₁ = l₂ = 1 m and 1 kg links are the courseware's choice; the lecture leaves the lengths symbolic), with motors sized for the example: each limit is about 1.5 times the torque that holds the lecture's 10 kg part at full reach together with the links' own weight (the ethics test "the torque limits are what their sources say" works both out with lib).</source>
    <joint index="1" max="320"/>
    <joint index="2" max="150"/>
  </robot>
  <robot model="puma560" basis="assumption, verify">
    <source>ASSUMPTION. Peak joint torques of the order used for the Puma 560 in trajectory-optimisation studies; their original source was not verified for this courseware and they are not Unimation datasheet values. The lecture's gravity torques at qn (dynlab gravload --robot puma560 --q qn) lie well inside them, at most half of each (checked by the same test). Replace them with measured or datasheet values for any real assessment.</source>
    <joint index="1" max="97.6"/>
    <joint index="2" max="186.4"/>
    <joint index="3" max="89.4"/>
    <joint index="4" max="24.2"/>
    <joint index="5" max="20.1"/>
    <joint index="6" max="21.3"/>
  </robot>
</torque-limits>
