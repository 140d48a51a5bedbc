<?xml version="1.0" encoding="UTF-8"?>
<!-- The names scenarios may use, from Lecture 14 ("Ethics in Robotics"). A scenario naming anything
     not listed here is refused on load with file:line:column. <forms> are the words the grader
     accepts as naming a principle (whole words, case-insensitive); keep them to the principle's
     own word family so that naming it means naming it. Format: ethics/README.md. -->
<vocabulary format="dynlab-ethics-vocabulary" version="1">
  <impact-areas>
    <area id="safety" title="Safety">Physical harm to people near or using the robot, and the residual risk accepted.</area>
    <area id="privacy" title="Privacy">What the robot senses, records, keeps and shares about people.</area>
    <area id="employment" title="Employment">Who gains and who loses work, skills and bargaining power when robots arrive.</area>
    <area id="autonomy" title="Autonomy">Which decisions are delegated to the machine, and how much control people keep over their own lives and work.</area>
    <area id="bias" title="Bias">Whether the robot works equally well, and equally safely, for everyone it serves.</area>
  </impact-areas>

  <principles>
    <principle id="transparency" title="Transparency" forms="transparency transparent transparently">People affected can know what the robot does, why, and on what data.</principle>
    <principle id="accountability" title="Accountability" forms="accountability accountable">A named person or organisation answers for the robot's behaviour and its harms.</principle>
    <principle id="privacy" title="Privacy" forms="privacy private privately">Personal information is collected only as needed, protected, and used as people were told.</principle>
    <principle id="fairness" title="Fairness" forms="fairness fair fairly unfair unfairly unfairness">Benefits, burdens and errors are not distributed by who people are.</principle>
    <principle id="beneficence" title="Beneficence" forms="beneficence beneficent">The robot is built and used to do good for people, and its benefits are weighed against its harms.</principle>
  </principles>

  <dilemmas>
    <dilemma id="human-robot-interaction" title="Human-robot interaction">As robots join workplaces and homes: how people and robots share space, trust, responsibility and moral agency.</dilemma>
    <dilemma id="autonomous-weapons" title="Autonomous weapons">Delegating life-and-death decisions to machines, and the regulation needed to prevent misuse.</dilemma>
  </dilemmas>

  <!-- The lecture's "Moving forward". forms: the words by which a question asks about the theme
       (whole words, case-insensitive; ethics/tests/lecture_coverage_test.cpp checks that every
       theme is asked about). -->
  <themes>
    <theme id="collaboration" title="Collaborative approach" forms="collaboration collaborate collaborative together consult consulted involve involved">Engineers, users, affected communities and regulators decide together.</theme>
    <theme id="education" title="Education and awareness" forms="education educate educated aware awareness taught teach teaching trained training">People who build, buy and work beside robots understand their capabilities and limits.</theme>
    <theme id="continuous-evaluation" title="Continuous evaluation" forms="evaluation evaluate evaluated evaluating re-assess re-assessed reassess audit audited">A system is re-assessed after deployment, as its use, data and context change.</theme>
  </themes>

  <!-- Words that make a run of words read as a clause (the principles check's rule 4, "it reads
       as a sentence"): auxiliaries, modals, copulas, contractions and common verbs of argument, in
       several forms each. A closed list keeps the rule explainable to students; add a word here,
       not in code. Whole words, lower case, separated by white space. -->
  <clause-words>
    is are was were be been being am has have had having do does did done can could will would shall
    should may might must ought need needs needed it's that's there's what's who's he's she's
    they're we're you're i'm isn't aren't wasn't weren't doesn't don't didn't can't cannot won't
    wouldn't shouldn't couldn't mustn't hasn't haven't i'd we'd they'd i'll we'll they'll it'll mean
    means meant require requires required protect protects protected harm harms harmed affect
    affects affected depend depends depended ensure ensures ensured allow allows allowed prevent
    prevents prevented make makes made give gives gave given take takes took taken know knows knew
    known decide decides decided bear bears bore borne carry carries carried expect expects expected
    trust trusts trusted explain explains explained tell tells told show shows showed shown lose
    loses lost gain gains gained pay pays paid answer answers answered keep keeps kept put puts push
    pushes pushed apply applies applied demand demands demanded suggest suggests suggested argue
    argues argued matter matters mattered seem seems seemed become becomes became remain remains
    remained stay stays stayed let lets get gets got go goes went gone come comes came see sees saw
    seen say says said think thinks thought believe believes believed feel feels felt want wants
    wanted reduce reduces reduced increase increases increased violate violates violated respect
    respects respected serve serves served treat treats treated fail fails failed cause causes
    caused lead leads led exceed exceeds exceeded comply complies complied share shares shared
    inform informs informed disclose discloses disclosed override overrides overrode overridden
    choose chooses chose chosen select selects selected hold holds held help helps helped hurt hurts
    injure injures injured kill kills killed justify justifies justified weigh weighs weighed
    outweigh outweighs outweighed owe owes owed deserve deserves deserved deny denies denied receive
    receives received provide provides provided support supports supported involve involves involved
    include includes included rely relies relied compare compares compared publish publishes
    published state states stated claim claims claimed accept accepts accepted refuse refuses
    refused limit limits limited stop stops stopped work works worked use uses used design designs
    designed build builds built sell sells sold buy buys bought measure measures measured test tests
    tested monitor monitors monitored record records recorded store stores stored collect collects
    collected watch watches watched consent consents consented change changes changed replace
    replaces replaced lower lowers lowered raise raises raised add adds added remove removes removed
    check checks checked verify verifies verified evaluate evaluates evaluated review reviews
    reviewed report reports reported document documents documented warn warns warned train trains
    trained retrain retrains retrained benefit benefits benefited benefitted suffer suffers suffered
    risk risks risked face faces faced leave leaves left owns own owned decides assume assumes
    assumed agree agrees agreed disagree disagrees happen happens happened occur occurs occurred
    clamp clamps clamped press presses pressed exert exerts exerted move moves moved slow slows
    slowed understand understands understood learn learns learned learnt lie lies lay lain write
    writes wrote written sign signs signed approve approves approved rest rests fall falls fell
    fallen belong belongs belonged try tries tried ask asks asked call calls called offer offers
    offered cost costs save saves saved hire hires hired fired run runs ran find finds found bring
    brings brought begin begins began begun continue continues continued spend spends spent pause
    pauses paused deploy deploys deployed hide hides hid hidden misuse misuses misused discriminate
    discriminates discriminated disadvantage disadvantages disadvantaged favour favours favoured
    favor favors favored exclude excludes excluded delegate delegates delegated regulate regulates
    regulated ban bans banned permit permits permitted forbid forbids forbade forbidden mislead
    misleads misled promise promises promised imply implies implied reveal reveals revealed explain
    handed reach reaches reached grasp grasps grasped lift lifts lifted drop drops dropped detect
    detects detected miss misses missed recognise recognises recognised recognize recognizes
    recognized sees matches matched targeted select confirm confirms confirmed locked release
    releases released ranked paced replace displace displaces displaced lose retain retains retained
    protects prioritise prioritises prioritised prioritize prioritizes prioritized balanced traded
    outweighs minimise minimises minimised minimize minimizes minimized maximise maximises maximised
    maximize maximizes maximized
  </clause-words>

  <!-- Words that tie a principle to what follows for someone (the principles check's rule 8):
       reasons, conditions, modals and verbs of consequence. "Transparency is about the assembler
       and the arm" has none of them, and lists instead of applying. Same format as above. -->
  <consequence-words>
    because since so therefore thus hence if unless otherwise when whenever before until once
    could would might may can cannot can't must should shall need needs needed risk risks risked
    harm harms harmed hurt hurts injure injures injured injury endanger endangers lose loses lost
    protect protects protected prevent prevents prevented ensure ensures ensured mean means meant
    lead leads led cause causes caused allow allows allowed refuse refuses decide decides decided
    answer answers answerable responsible liable blame blamed trust trusts trusted owe owes pay pays
    cost costs depend depends affect affects affected exposes expose exposed knows know told tell
    without instead require requires required deserve deserves lies rests falls safety safe unsafe
    danger dangerous consequence consequences
  </consequence-words>

  <!-- The small words that join nouns into prose (the length and answered checks): a run of
       nouns with a verb-like word among them ("assembler integrator risk gain harm torque ...")
       has almost none of them, a sentence has many. Same format as above. -->
  <function-words>
    a an the of to in on at for with by from into onto about over under between through and or
    but nor that which who whom whose this these those it its it's they them their she her he his
    we our you your i my as than then not no there here what when where why how all each every
  </function-words>

  <!-- The company ethical principles the lecture quotes (Boston Dynamics). -->
  <company-principles source="Boston Dynamics ethical principles, as quoted in Lecture 14">
    <company-principle id="enrich-lives" title="Robots that enrich people's lives">Machines that contribute to everyone's safety, productivity and quality of life.</company-principle>
    <company-principle id="respect" title="Curiosity and respect for humans and animals">Automation aimed at the dangerous, repetitive and physically difficult parts of work.</company-principle>
    <company-principle id="human-element" title="The human element in human-robot partnerships">Robots complement human ingenuity; people keep the judgement and are kept safe.</company-principle>
  </company-principles>
</vocabulary>
