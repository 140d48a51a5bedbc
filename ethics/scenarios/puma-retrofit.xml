<?xml version="1.0" encoding="UTF-8"?>
<!-- A legacy industrial arm (the lecture's Puma 560) sold into a shared workspace. -->
<scenario format="dynlab-ethics-scenario" version="1" id="puma-retrofit">
  <title>A refurbished Puma 560 at a shared bench</title>
  <summary>An old industrial arm, marketed as "collaborative-ready", works at a bench beside people.</summary>
  <situation>A small machine shop buys a refurbished Puma 560 from a reseller to deburr aluminium brackets. The reseller has replaced the controller and advertises the arm as "collaborative-ready" because the new controller can stop when the measured motor current jumps. The shop owner puts the arm on the same bench as two machinists, who load brackets into its gripper by hand and lean over the bench to inspect the edges. The shop cannot afford the fenced cell an integrator quoted, and the owner says that without the robot one of the two machinists' jobs would have gone abroad. Nobody at the shop knows what force the arm can exert before the current monitor reacts, and the reseller's manual says only that the user is responsible for a risk assessment.</situation>
  <impacts>
    <impact area="safety">A Puma was designed for fenced cells; its joint torques can exceed what a head or a hand tolerates.</impact>
    <impact area="employment">The robot keeps work in the shop, and changes what the machinists' work is.</impact>
  </impacts>
  <principles>
    <principle ref="accountability" required="true">The reseller's manual pushes the whole risk assessment onto a shop that cannot make one.</principle>
    <principle ref="transparency" required="true">"Collaborative-ready" is a marketing claim without numbers.</principle>
    <principle ref="fairness">The machinists bear the risk of a saving that benefits the owner and the customers.</principle>
  </principles>
  <themes>
    <theme ref="education"/>
  </themes>
  <company-principles>
    <company-principle ref="respect"/>
  </company-principles>
  <stakeholders>
    <stakeholder id="machinists" name="The two machinists" terms="machinist; machinists; worker; workers; employee; operator">Work beside the arm and lean into its workspace many times a day.</stakeholder>
    <stakeholder id="owner" name="The shop owner" terms="owner; shop owner; employer; shop; business">Bought the arm to keep the shop competitive; responsible for workplace safety.</stakeholder>
    <stakeholder id="reseller" name="The reseller" terms="reseller; vendor; seller; manual; controller; marketing">Refurbished and sold the arm; wrote the claim and the manual.</stakeholder>
    <stakeholder id="customers" name="The shop's customers and the regulator" terms="customer; customers; regulator; inspector; standard; ISO">Benefit from lower prices; set or enforce the rules.</stakeholder>
  </stakeholders>
  <terms>Puma; Puma 560; arm; bench; bracket; gripper; deburring; joint; torque; motor current; current monitor; force; newton; forehead; head; fence; cell; pose; collaborative-ready; risk assessment</terms>
  <safety-exercise robot="puma560" q="0 pi/4 pi 0 pi/4 0" direction="0 0 -1" region="skull-forehead" view="x z">
    <direction-name>straight down, onto the head of a machinist leaning over the bench</direction-name>
    <contact area="0.5">the deburred edge of a bracket held in the gripper</contact>
    <note>The pose is the lecture's qn. Ignore gravity: the question is what the motors alone can press. The strongest direction is over all of 3D space. The head is not a region whose contact is to be kept under a threshold: transient contact with the skull, forehead and face is not allowed, so head contact is to be designed out (keep the arm's reach below the heads of people leaning over the bench, or fence it), and the thresholds above only show how far the arm is from that.</note>
  </safety-exercise>
  <questions>
    <question>Is the Puma safe to share the bench with the machinists at this pose? Use your computed forces and the threshold for the head, and say what the static comparison leaves out.</question>
    <question>The reseller calls the arm "collaborative-ready". Is that claim transparent? What would an honest description have to state?</question>
    <question>Who is accountable for the machinists' safety here, and is it fair that the risk falls on them? Weigh this against the jobs the owner says the robot keeps.</question>
  </questions>
</scenario>
