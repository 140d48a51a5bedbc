<?xml version="1.0" encoding="UTF-8"?>
<!-- How a reflection is graded. <automatic> lists the checks the program can make honestly (their
     points and parameters); <criterion> elements are graded by the instructor, one level each.
     Format and rationale: ethics/README.md. -->
<rubric format="dynlab-ethics-rubric" version="1" id="ethics-reflection">
  <source>Criteria adapted from ethical-reasoning rubrics such as the AAC&amp;U VALUE rubric for Ethical Reasoning (2009), reduced to the four skills this lecture practises; the descriptors are written for this course.</source>

  <automatic>
    <check id="answered" points="4">Every question has an answer.</check>
    <check id="length" points="4" min-words="60" min-function-share="0.2">Each answer has at least min-words words in sentences; a list of nouns does not count: a sentence has a verb, and at least min-function-share of its words are small joining words such as "the", "of" and "and" (points shared among the questions).</check>
    <check id="principles" points="6" min-sentence-words="6" max-keyword-share="0.5" max-principle-share="0.2">Each principle the scenario requires is named in a sentence that also names a stakeholder or a term of the scenario, reads as a sentence and says what follows for someone, in an answer that is not mostly principle names (points shared among the required principles).</check>
    <check id="safety" points="6" tolerance="0.02">The safety computation: the numbers agree with dynlab's within the tolerance (relative), the limiting joint and the safety verdict are right (points shared among the values).</check>
  </automatic>

  <criterion id="issue-recognition" title="Issue recognition">
    <level points="4" name="exemplary">Identifies the central ethical issues of the scenario, including non-obvious ones, and explains why each is an ethical rather than only a technical question.</level>
    <level points="3" name="proficient">Identifies the main ethical issues and says why they matter; misses a subtler one.</level>
    <level points="2" name="developing">Names some issues but mixes them with technical or legal points without distinguishing them.</level>
    <level points="1" name="beginning">Restates the situation; the ethical issue is implied at best.</level>
    <level points="0" name="missing">No recognisable issue.</level>
  </criterion>

  <criterion id="perspectives" title="Perspectives of the stakeholders">
    <level points="4" name="exemplary">Takes the view of every stakeholder in the scenario, including those with least power, and shows where their interests conflict.</level>
    <level points="3" name="proficient">Considers the main stakeholders fairly; conflicts are noted but not explored.</level>
    <level points="2" name="developing">Considers one or two stakeholders, mostly from the designer's or employer's side.</level>
    <level points="1" name="beginning">A single viewpoint, usually the writer's own.</level>
    <level points="0" name="missing">No stakeholder is considered.</level>
  </criterion>

  <criterion id="application" title="Application of the principles">
    <level points="4" name="exemplary">Applies transparency, accountability, privacy, fairness and beneficence precisely to the facts of the scenario, including where two principles pull in different directions, and uses the computed safety numbers as evidence.</level>
    <level points="3" name="proficient">Applies the relevant principles correctly to the scenario; tensions between them or the numbers are used only in passing.</level>
    <level points="2" name="developing">Names principles with general statements that would fit any scenario.</level>
    <level points="1" name="beginning">Principles appear as labels without application.</level>
    <level points="0" name="missing">No principle is used.</level>
  </criterion>

  <criterion id="consequences" title="Evaluation of consequences and of the proposed change">
    <level points="4" name="exemplary">Weighs the short- and long-term consequences of the options for each stakeholder, proposes a concrete change (design, process or policy), and says how it would be evaluated after deployment and what it costs.</level>
    <level points="3" name="proficient">Weighs the main consequences and proposes a workable change; its evaluation or cost is thin.</level>
    <level points="2" name="developing">Lists consequences without weighing them; the proposed change is vague.</level>
    <level points="1" name="beginning">A conclusion without reasons, or a change that does not address the issue.</level>
    <level points="0" name="missing">No consequence is considered.</level>
  </criterion>
</rubric>
