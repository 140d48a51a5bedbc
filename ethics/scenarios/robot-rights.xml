<?xml version="1.0" encoding="UTF-8"?>
<!-- The lecture's "Human-robot interaction" dilemma: "Questions of robot rights, responsibilities,
     and moral agency challenge traditional ethical frameworks". Format: ethics/README.md. -->
<scenario format="dynlab-ethics-scenario" version="1" id="robot-rights">
  <title>Who is to blame when the learning robot pushes?</title>
  <summary>A hospital porter robot that learned its own route shoves a visitor; its maker says the robot decided.</summary>
  <situation>A hospital leases a wheeled porter robot that carries linen and meals along the corridors. It was not programmed route by route: it learned from months of its own trips how to get through crowds, and it keeps adapting after every shift. One evening it pushes past a visitor on crutches in a narrow corridor; she falls and breaks her wrist. The logs show the robot chose the gap itself, trading a small chance of contact for a shorter delivery time, a trade nobody wrote down. The maker's statement says the robot "made an autonomous decision that no engineer could have foreseen". The staff have given the robot a name, say good night to it, and some object when the maintenance contractor kicks it to reset a stuck wheel. A patients' group asks who answers for the fall; a columnist asks whether a machine that learns and decides could one day deserve rights of its own, or carry moral responsibility the way a person does.</situation>
  <dilemma ref="human-robot-interaction"/>
  <impacts>
    <impact area="safety">A learned trade-off between speed and contact risk injured a visitor, and no person chose that trade-off explicitly.</impact>
    <impact area="autonomy">The robot keeps changing its own behaviour after deployment, out of its operators' direct control.</impact>
  </impacts>
  <principles>
    <principle ref="accountability" required="true">Responsibility may fall into a gap between the maker, the hospital and a robot that cannot be punished or compensate anyone.</principle>
    <principle ref="transparency" required="true">Nobody can read from the learned policy why it chose the gap, or what it trades for time.</principle>
    <principle ref="beneficence">The robot relieves staff of heavy, repetitive trips; the visitor bore a risk she never agreed to.</principle>
  </principles>
  <themes>
    <theme ref="continuous-evaluation"/>
    <theme ref="education"/>
  </themes>
  <stakeholders>
    <stakeholder id="visitor" name="The injured visitor" terms="visitor; patient; patients; patients' group; victim">Fell and broke her wrist; wants someone to answer for it.</stakeholder>
    <stakeholder id="maker" name="The robot's maker" terms="maker; manufacturer; developer; engineer; engineers; company">Built the learning system and says the robot decided on its own.</stakeholder>
    <stakeholder id="hospital" name="The hospital" terms="hospital; management; operator; lessee; staff; nurses">Leased and deployed the robot, chose where and when it runs.</stakeholder>
    <stakeholder id="robot" name="The robot itself" terms="robot; porter robot; machine; the robot itself">The columnist asks whether it could be a bearer of rights or of blame.</stakeholder>
  </stakeholders>
  <terms>robot rights; rights; moral agency; moral agent; responsibility; responsibilities; blame; learned; learning; policy; corridor; crutches; fall; logs; autonomous decision; foreseen; maintenance; kicks; name</terms>
  <questions>
    <question>The maker says the robot "made an autonomous decision". Can a learning robot be a moral agent that is responsible for the fall? Say what moral agency would require, and whether this robot has it.</question>
    <question>If the robot is not responsible, who is: the maker, the hospital, or both? How should accountability work for behaviour that the robot learned after it was deployed, and what should be transparent about it?</question>
    <question>Should a robot like this have any rights, for example not to be kicked or switched off? Separate what we owe the robot from what we owe the staff who have become attached to it.</question>
    <question>The robot changes after every shift. How should the hospital keep evaluating it after deployment, and what should staff and visitors be taught about what it can and cannot do?</question>
  </questions>
</scenario>
