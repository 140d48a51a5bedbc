<?xml version="1.0"?>
<cases assignment="rigid-body-acceleration" set="visible" generator="make-cases" seed="14">
  <case id="worked-example" function="point_acceleration" weight="1" note="the worked example (dynlab/examples): Q on an arm that turns and speeds up on a moving cart">
    <input name="A_R_B" rows="3" cols="3" matrix="0.8660254037844387 -0.49999999999999994 0  0.49999999999999994 0.8660254037844387 0  0 0 1" />
    <input name="A_omega_B" vector="0 0 2" />
    <input name="A_omegadot_B" vector="0 0 1" />
    <input name="A_vdot_BORG" vector="0.3 0 0" />
    <input name="B_Q" vector="0.5 0 0" />
    <expected name="A_vdot_Q" vector="-1.6820508075688774 -0.5669872981077806 0" />
  </case>
  <case id="worked-example" function="angular_acceleration" weight="1" note="the worked example (dynlab/examples): the wheel {C} spinning on the arm {B}">
    <input name="A_R_B" rows="3" cols="3" matrix="0.8660254037844387 -0.49999999999999994 0  0.49999999999999994 0.8660254037844387 0  0 0 1" />
    <input name="A_omega_B" vector="0 0 2" />
    <input name="A_omegadot_B" vector="0 0 1" />
    <input name="B_omega_C" vector="3 0 0" />
    <input name="B_omegadot_C" vector="0.5 0 0" />
    <expected name="A_omegadot_C" vector="-2.5669872981077804 5.446152422706632 1" />
  </case>
  <case id="disc-centripetal" function="point_acceleration" weight="1" note="a disc spinning at 2 rad/s: only the centripetal term">
    <input name="A_R_B" rows="3" cols="3" matrix="1 0 0  0 1 0  0 0 1" />
    <input name="A_omega_B" vector="0 0 2" />
    <input name="A_omegadot_B" vector="0 0 0" />
    <input name="A_vdot_BORG" vector="0 0 0" />
    <input name="B_Q" vector="1 0 0" />
    <expected name="A_vdot_Q" vector="-4 0 0" />
  </case>
  <case id="disc-speeding-up" function="point_acceleration" weight="1" note="origin, tangential and centripetal terms together">
    <input name="A_R_B" rows="3" cols="3" matrix="0.955336489125606 -0.29552020666133955 0  0.29552020666133955 0.955336489125606 0  0 0 1" />
    <input name="A_omega_B" vector="0 0 2" />
    <input name="A_omegadot_B" vector="0 0 1" />
    <input name="A_vdot_BORG" vector="0.5 0 0" />
    <input name="B_Q" vector="0.5 0 0" />
    <expected name="A_vdot_Q" vector="-1.5584330815818817 -0.1133721687598761 0" />
  </case>
  <case id="random-1" function="point_acceleration" weight="1">
    <input name="A_R_B" rows="3" cols="3" matrix="-0.5610417250481619 -0.7988652977640001 -0.2169018644074282  -0.547864840011489 0.554773493229556 -0.6261553228146042  0.6205451634121147 -0.2324663572182249 -0.7489212862027094" />
    <input name="A_omega_B" vector="1.8921035002085986 1.0902298402835315 2.305947381238739" />
    <input name="A_omegadot_B" vector="-2.6042388411265414 -2.511512075979235 -0.02472029046477342" />
    <input name="A_vdot_BORG" vector="-0.25613840070109983 -1.3318600434377958 0.5813385608780242" />
    <input name="B_Q" vector="0.031039792822940893 0.42754160568652777 -0.9125034486562826" />
    <expected name="A_vdot_Q" vector="3.5609780777729783 -5.615202645204019 -3.473927467232489" />
  </case>
  <case id="spinning-wheel-on-turntable" function="angular_acceleration" weight="1" note="the cross term alone: z × 2y = -2x">
    <input name="A_R_B" rows="3" cols="3" matrix="1 0 0  0 1 0  0 0 1" />
    <input name="A_omega_B" vector="0 0 1" />
    <input name="A_omegadot_B" vector="0 0 0" />
    <input name="B_omega_C" vector="0 2 0" />
    <input name="B_omegadot_C" vector="0 0 0" />
    <expected name="A_omegadot_C" vector="-2 0 0" />
  </case>
  <case id="random-1" function="angular_acceleration" weight="1">
    <input name="A_R_B" rows="3" cols="3" matrix="0.3771149465773044 -0.5025148879355262 -0.7779865708809777  0.5162173222930422 0.8114732776047775 -0.2739174983420395  0.7689629335882181 -0.29831176164627726 0.5654255915953013" />
    <input name="A_omega_B" vector="0.3937420701958456 -0.17646672286864273 0.7439196858322106" />
    <input name="A_omegadot_B" vector="2.16093089560922 1.8345005252689353 -2.3457093352708944" />
    <input name="B_omega_C" vector="2.32300074455431 1.1104183249336055 2.6450357984488173" />
    <input name="B_omegadot_C" vector="1.503432601996261 -2.2394991768605492 -1.93817944213492" />
    <expected name="A_omegadot_C" vector="3.8170405655260646 -1.1318238383195756 -1.3827820944032347" />
  </case>
</cases>
