<?xml version="1.0"?>
<cases assignment="inertia-tensors" set="visible" generator="make-cases" seed="14">
  <case id="worked-example-box" function="box_inertia" weight="1" note="the worked example's box (dynlab/examples)">
    <input name="a" number="0.4" />
    <input name="b" number="0.2" />
    <input name="c" number="0.1" />
    <input name="m" number="12" />
    <expected name="I" rows="3" cols="3" matrix="0.05000000000000001 0 0  0 0.17000000000000004 0  0 0 0.20000000000000004" />
  </case>
  <case id="worked-example-box-corner" function="parallel_axis" weight="1" note="the worked example's box about its corner: P_C is the centre seen from the corner">
    <input name="I_C" rows="3" cols="3" matrix="0.05000000000000001 0 0  0 0.17000000000000004 0  0 0 0.20000000000000004" />
    <input name="P_C" vector="0.2 0.1 0.05" />
    <input name="m" number="12" />
    <expected name="I_A" rows="3" cols="3" matrix="0.20000000000000007 -0.24000000000000005 -0.12000000000000002  -0.24000000000000005 0.6800000000000002 -0.06000000000000001  -0.12000000000000002 -0.06000000000000001 0.8000000000000002" />
  </case>
  <case id="box-12kg-1x2x3" function="box_inertia" weight="1" note="diag(13, 10, 5)">
    <input name="a" number="1" />
    <input name="b" number="2" />
    <input name="c" number="3" />
    <input name="m" number="12" />
    <expected name="I" rows="3" cols="3" matrix="13 0 0  0 10 0  0 0 5" />
  </case>
  <case id="cube" function="box_inertia" weight="1">
    <input name="a" number="0.1" />
    <input name="b" number="0.1" />
    <input name="c" number="0.1" />
    <input name="m" number="2" />
    <expected name="I" rows="3" cols="3" matrix="0.003333333333333334 0 0  0 0.003333333333333334 0  0 0 0.003333333333333334" />
  </case>
  <case id="random-1" function="box_inertia" weight="1">
    <input name="a" number="0.34239962838969656" />
    <input name="b" number="1.2942159340368171" />
    <input name="c" number="1.6325476609025185" />
    <input name="m" number="8.775711456512028" />
    <expected name="I" rows="3" cols="3" matrix="3.1740335075933657 0 0  0 2.0348310682572817 0  0 0 1.3106761927255939" />
  </case>
  <case id="puma-link3-about-frame-origin" function="parallel_axis" weight="1" note="the Puma 560's link 3 tensor moved to its frame's origin">
    <input name="I_C" rows="3" cols="3" matrix="0.066 -0 -0  -0 0.086 -0  -0 -0 0.0125" />
    <input name="P_C" vector="-0.0203 -0.0141 0.07" />
    <input name="m" number="4.8" />
    <expected name="I_A" rows="3" cols="3" matrix="0.090474288 -0.0013739039999999998 0.006820799999999999  -0.0013739039999999998 0.111498032 0.0047376  0.006820799999999999 0.0047376 0.015432320000000001" />
  </case>
  <case id="random-1" function="parallel_axis" weight="1" note="a rotated tensor with products of inertia">
    <input name="I_C" rows="3" cols="3" matrix="0.7713587192618143 -0.04805738616898343 0.173701032033526  -0.04805738616898343 0.6541585694660113 -0.05696311328805739  0.17370103203352594 -0.05696311328805739 0.8384583982853595" />
    <input name="P_C" vector="-0.12202654067211771 -0.493453704666621 0.059514776961797855" />
    <input name="m" number="2.2872616549913127" />
    <expected name="I_A" rows="3" cols="3" matrix="1.3364005616106218 -0.18578358544199863 0.19031200071004525  -0.18578358544199863 0.6963184863108239 0.01020870020745153  0.1903120007100452 0.01020870020745153 1.42945715622274" />
  </case>
</cases>
