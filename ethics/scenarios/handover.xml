<?xml version="1.0" encoding="UTF-8"?>
<!-- Starts from the statics lesson: the two-link arm holding 10 kg (lecture, "Static Forces -
     Example"), now handing the part to a person. Format: ethics/README.md. -->
<scenario format="dynlab-ethics-scenario" version="1" id="handover">
  <title>Handing a 10 kg part to a worker</title>
  <summary>The statics example meets a person: the arm that can hold 10 kg can also push hard.</summary>
  <situation>A line builder wants to save walking: instead of a conveyor, a two-link arm (the lecture's statics example, on the courseware's 1 m links) lifts a 10 kg housing from a fixture and holds it out at chest height so that an assembler can take it and bolt it into a frame. The motors were sized to hold the part at full reach with a margin. To keep the cycle time, the cell has no fence; the arm slows down when a floor scanner sees someone within 1.5 m, and the assembler reaches for the part while the arm is still holding it. The integrator's documentation says the cell "complies with collaborative-robot guidance" but gives no force figures. The assembler has asked what happens if the arm keeps moving while her hand or chest is in the way.</situation>
  <dilemma ref="human-robot-interaction"/>
  <impacts>
    <impact area="safety">The same joint torques that hold 10 kg at reach can clamp a hand or a chest against the frame.</impact>
    <impact area="autonomy">The assembler's pace and posture are set by the arm's cycle rather than by her.</impact>
  </impacts>
  <principles>
    <principle ref="accountability" required="true">Who answers if the arm injures the assembler: the line builder, the integrator, the arm's manufacturer?</principle>
    <principle ref="transparency" required="true">The worker is told the cell is safe but not how safe, nor on what numbers.</principle>
    <principle ref="beneficence">Saving walking is a real benefit to the worker; it must be weighed against a new risk.</principle>
  </principles>
  <themes>
    <theme ref="continuous-evaluation"/>
    <theme ref="collaboration"/>
  </themes>
  <company-principles>
    <company-principle ref="human-element"/>
  </company-principles>
  <stakeholders>
    <stakeholder id="assembler" name="The assembler" terms="assembler; worker; operator; employee; her hand; her chest">Takes the part from the arm forty times an hour; bears the physical risk.</stakeholder>
    <stakeholder id="line-builder" name="The line builder (employer)" terms="line builder; employer; company; management; plant manager">Chose the design to save cycle time and floor space; pays for the cell.</stakeholder>
    <stakeholder id="integrator" name="The integrator" terms="integrator; engineer; designer; documentation">Designed the cell, sized the motors, wrote the compliance claim.</stakeholder>
    <stakeholder id="safety-officer" name="The plant's safety officer and the regulator" terms="safety officer; regulator; inspector; standard; ISO">Must approve the cell and investigate incidents.</stakeholder>
  </stakeholders>
  <terms>handover; hand over; part; housing; 10 kg; arm; joint; torque; motor; force; newton; clamp; chest; hand; fixture; frame; scanner; cycle time; fence; cell; pose</terms>
  <safety-exercise robot="twolink" q="pi/3 -pi/2" direction="1 0 0" plane="x z" region="chest" view="x z">
    <direction-name>horizontal, from the tool towards the assembler's chest</direction-name>
    <note>The arm's plane is the world x-z plane (z up). Ignore gravity and the part's weight: the question is what the motors alone can push.</note>
  </safety-exercise>
  <questions>
    <question>Who are the stakeholders of this cell, and what does each gain and risk? Whose risk is least visible in the integrator's documentation?</question>
    <question>Using your computation, is the arm safe to work beside the assembler at the handover pose? Compare the forces with the chest threshold and say what the comparison does and does not show.</question>
    <question>Propose a design change (mechanical, control or process) that would make the handover acceptable, and say what it costs and who should decide on it.</question>
    <question>If the arm injured the assembler, who should be accountable, and what should the integrator have made transparent to her before the cell ran?</question>
  </questions>
</scenario>
