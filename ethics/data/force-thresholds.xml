<?xml version="1.0" encoding="UTF-8"?>
<!-- Body-region force thresholds for collaborative robots, in the style of ISO/TS 15066 power and
     force limiting (PFL). Quasi-static contact: the person is clamped or pinned between the robot
     and something else, so the force builds up and stays.

     CAVEAT: these are the values often quoted in secondary sources (application notes, textbooks,
     papers) for the quasi-static limits of the ISO/TS 15066:2016 body model (Annex A). They were NOT
     checked against the published standard for this courseware. Check them against the standard
     before using them for anything but this exercise. A real risk assessment also needs the
     transient limits, pressure limits (N/cm²), the effective mass and speed, and the rest of
     ISO 10218. -->
<force-thresholds format="dynlab-force-thresholds" version="1" unit="N" pressure-unit="N/cm2" contact="quasi-static" transient-factor="2">
  <source>ISO/TS 15066:2016 Robots and robotic devices - Collaborative robots, Annex A (body model), quasi-static maximum permissible forces and pressures and the transient factor, as often quoted in secondary sources. ISO/TS 15066 is now folded into ISO 10218-2:2025 (verify against the current edition).</source>
  <caveat>Often-quoted values, not checked against the published standard: verify them before any use beyond this exercise. Static force and pressure are only one part of a power-and-force-limiting assessment. ISO/TS 15066 is now part of ISO 10218-2:2025: verify against that edition.</caveat>
  <region id="skull-forehead" title="Skull and forehead" force="130" pressure="130" transient="not-allowed" status="often quoted, verify"/>
  <region id="face" title="Face" force="65" pressure="110" transient="not-allowed" status="often quoted, verify"/>
  <region id="neck" title="Neck" force="150" pressure="140" status="often quoted, verify"/>
  <region id="back-shoulders" title="Back and shoulders" force="210" pressure="210" status="often quoted, verify"/>
  <region id="chest" title="Chest" force="140" pressure="120" status="often quoted, verify"/>
  <region id="abdomen" title="Abdomen" force="110" pressure="140" status="often quoted, verify"/>
  <region id="pelvis" title="Pelvis" force="180" pressure="210" status="often quoted, verify"/>
  <region id="upper-arm-elbow" title="Upper arm and elbow" force="150" pressure="190" status="often quoted, verify"/>
  <region id="lower-arm-wrist" title="Lower arm and wrist" force="160" pressure="180" status="often quoted, verify"/>
  <region id="hand-finger" title="Hand and fingers" force="140" pressure="180" status="often quoted, verify"/>
  <region id="thigh-knee" title="Thigh and knee" force="220" pressure="220" status="often quoted, verify"/>
  <region id="lower-leg" title="Lower leg" force="130" pressure="210" status="often quoted, verify"/>
</force-thresholds>
