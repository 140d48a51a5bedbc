<?xml version="1.0" encoding="UTF-8"?>
<!-- A company's stated principles tested against its practice. The principles are the ones the
     lecture quotes from Boston Dynamics; every passage in double quotes below is the lecture's
     own wording (ethics/tests/lecture_coverage_test.cpp checks it). The company and the sale are
     invented. Format: ethics/README.md. -->
<scenario format="dynlab-ethics-scenario" version="1" id="stated-principles">
  <title>Principles on the website, a contract on the table</title>
  <summary>A legged-robot maker whose principles are the lecture's is asked to sell quadrupeds for crowd control.</summary>
  <situation>A legged-robot maker has put on its website, word for word, the principles the lecture quotes from Boston Dynamics. Its mission is to "imagine and create exceptional robots that enrich people's lives", towards "a future in which humans and machines work together to improve everyone's safety, productivity and quality of life". It says it is "motivated by curiosity and respect for humans and animals", that it wants to "reduce the danger, repetition and physically difficult aspects of work", and that it will "prioritize the human element in human-robot partnerships", because "only people have the intelligence to manage the full complexity and richness of real-world conditions". A national police force now offers a large contract for quadrupeds to patrol protests, carry loudspeakers and cameras, and push back crowds at barriers. A smaller offer would use the same robot to inspect a chemical plant after leaks. The police contract would pay for two years of research. The sales team says the robot is general-purpose and that what a customer mounts is the customer's business; an engineer points out that nothing in the published principles mentions weapons, and asks whether the company will pledge not to weaponise its general-purpose robots.</situation>
  <dilemma ref="autonomous-weapons"/>
  <impacts>
    <impact area="autonomy">A robot pushing back a crowd makes force decisions against people who did not choose to meet it.</impact>
    <impact area="privacy">Cameras on patrol robots record people exercising a right to protest.</impact>
    <impact area="safety">The chemical-plant inspection keeps workers out of a dangerous place; crowd control puts force near people.</impact>
  </impacts>
  <principles>
    <principle ref="transparency" required="true">The public can read the principles but not the contracts, the mounted equipment or how the robots are used.</principle>
    <principle ref="accountability" required="true">"What a customer mounts is the customer's business" hands all responsibility to the buyer.</principle>
    <principle ref="beneficence">Which sale actually reduces danger for people, and for whom?</principle>
    <principle ref="privacy">Patrol cameras record protesters.</principle>
  </principles>
  <themes>
    <theme ref="continuous-evaluation"/>
    <theme ref="collaboration"/>
  </themes>
  <company-principles>
    <company-principle ref="enrich-lives"/>
    <company-principle ref="respect"/>
    <company-principle ref="human-element"/>
  </company-principles>
  <stakeholders>
    <stakeholder id="company" name="The robot maker" terms="company; maker; manufacturer; management; sales team; board">Wrote the principles and must decide on the contract.</stakeholder>
    <stakeholder id="engineer" name="The engineer who asks" terms="engineer; engineers; employee; employees; staff">Builds the robot and asks for a pledge on weapons.</stakeholder>
    <stakeholder id="police" name="The police force" terms="police; police force; customer; buyer; officers">Wants the robots for patrols and crowd control.</stakeholder>
    <stakeholder id="protesters" name="Protesters and the public" terms="protester; protesters; public; citizens; crowd; crowds">Are filmed and pushed by the robots.</stakeholder>
    <stakeholder id="plant-workers" name="The chemical plant's workers" terms="plant workers; chemical plant; inspection; workers">Would be kept out of leaks by the inspection robot.</stakeholder>
  </stakeholders>
  <terms>principles; stated principles; mission; website; practice; contract; sale; quadruped; quadrupeds; legged robot; general-purpose; weapon; weapons; weaponise; weaponize; pledge; patrol; barrier; loudspeaker; camera; cameras; crowd control</terms>
  <questions>
    <question>Take each of the company's stated principles in turn: would the police contract keep it or break it? Quote the words you test, and say what evidence from the company's practice would show which.</question>
    <question>The principles the lecture quotes say nothing about weapons. If the company pledges not to weaponise its general-purpose robots, what exactly should count as a weapon here (is pushing a crowd one?), and how could the public check that the pledge is kept once a customer owns the robot?</question>
    <question>Is "what a customer mounts is the customer's business" compatible with the company's accountability for its robots? What should the company make transparent about its sales and their use?</question>
    <question>Principles are easy to publish once. Who should evaluate, and how often, whether the company's practice still matches them, and whom should the company consult when it decides on sales like this one?</question>
  </questions>
</scenario>
