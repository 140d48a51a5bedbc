<?xml version="1.0"?>
<cases assignment="toolbox-dynamics" set="visible" generator="make-cases" seed="14">
  <case id="puma560-joint1" function="friction_torque" weight="1" note="q̇ = e1: viscous and Tc+ of joint 1 through its gear ratio G = -62.6111">
    <input name="qd" vector="1 0 0 0 0 0" />
    <input name="robot" string="puma560" />
    <expected name="tau_f" vector="-30.5332062679508 0 0 0 0 0" />
  </case>
  <case id="puma560-mixed" function="friction_torque" weight="1" note="both signs, and joint 3 at rest">
    <input name="qd" vector="0.25613840070109983 -1.3318600434377958 0 1.261402333472399 0.7268198935223542 1.5372982541591593" />
    <input name="robot" string="puma560" />
    <expected name="tau_f" vector="-26.21745384879575 20.303364881824084 0 -1.370857933302769 -0.9765647797801773 -0.6354612704638406" />
  </case>
  <case id="puma560-lecture" function="payload" weight="1" note="the lecture's p560.payload(2.5, [0 0 0.1])">
    <input name="m" number="2.5" />
    <input name="p" vector="0 0 0.1" />
    <input name="robot" string="puma560" />
    <expected name="m" vector="0 17.4 4.8 0.82 0.34 2.5" />
    <expected name="r" rows="6" cols="3" matrix="0 0 0  -0.3638 0.006 0.2275  -0.0203 -0.0141 0.07  0 0.019 0  0 0 0  0 0 0.1" />
  </case>
  <case id="puma560-qn" function="base_wrench_at_rest" weight="1" note="Wb before the payload">
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="robot" string="puma560" />
    <expected name="f" vector="0 0 230.04449999999997" />
    <expected name="n" vector="-48.40236832499999 -31.639880378357127 0" />
  </case>
  <case id="puma560-qn-payload" function="base_wrench_at_rest" weight="1" note="the lecture's [Q, Wb] = p560.rne(qn, qz, qz), after p560.payload(2.5, [0 0 0.1])">
    <input name="payload_m" number="2.5" />
    <input name="payload_p" vector="0 0 0.1" />
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="robot" string="puma560" />
    <expected name="f" vector="0 0 253.68659999999997" />
    <expected name="n" vector="-51.949865429999996 -48.16198624727305 0" />
  </case>
  <case id="puma560-qn" function="external_wrench_torque" weight="1" note="what rne(qn, qz, qz, 'fext', W) adds to τ: Jₑᵀ W">
    <input name="W" vector="2.738297703212762 -15.199337382124432 -13.531344843761968 12.933423324998621 18.907521615152632 7.643454805333615" />
    <input name="q" vector="0 0.7853981633974483 3.141592653589793 0 0.7853981633974483 0" />
    <input name="robot" string="puma560" />
    <expected name="tau" vector="-24.027214356013758 -20.73460970297427 -24.03003684303704 14.550050061607088 -18.907521615152632 7.6434548053336115" />
  </case>
  <case id="puma560-random" function="external_wrench_torque" weight="1">
    <input name="W" vector="5.983395000685828 -11.169078293071323 -3.0906212835136735 15.486671630362068 7.402788832890703 17.633571989658783" />
    <input name="q" vector="0.3665117615219273 1.4321996867530982 -0.9865231718270717 2.283648863966001 1.0672691431836119 -3.6300444726450265" />
    <input name="robot" string="puma560" />
    <expected name="tau" vector="-0.18774196853885958 27.0093722026902 23.288245690691895 -6.512488484085331 -0.730155123627787 17.63357198965878" />
  </case>
  <case id="puma560" function="motor_inertia" weight="1" note="G² Jm of every joint">
    <input name="robot" string="puma560" />
    <expected name="Jm_link" vector="0.784029968642 2.324814845 0.576873331938 0.19079062612368 0.17070629165700002 0.19406450566800004" />
  </case>
  <case id="puma560-qn" function="inertial_torque" weight="1" note="M = p560.inertia(qn) without the motors; itorque(qn, qdd)">
    <input name="M" rows="6" cols="6" matrix="2.8753454435107897 -0.4043612460415187 0.10061364777978393 -0.002516955828030607 1.8973538018496328e-19 -3.3881317890172014e-21  -0.4043612460415187 2.08892708863579 0.3508906649564147 5.955294312056375e-19 0.0023595130678948925 2.449293598294707e-21  0.10061364777978393 0.3508906649564147 0.36096824327703964 5.4168497639375965e-19 0.0014801663885198012 2.449293598294707e-21  -0.002516955828030607 5.955294312056375e-19 5.4168497639375965e-19 0.0017410799999999964 2.6238095329417384e-20 2.8284271247461902e-05  1.8973538018496328e-19 0.0023595130678948925 0.0014801663885198012 2.6238095329417384e-20 0.00064216 2.4492935982947065e-21  -3.3881317890172014e-21 2.449293598294707e-21 2.449293598294707e-21 2.8284271247461902e-05 2.4492935982947065e-21 4e-05" />
    <input name="qdd" vector="-1.9995432704503582 -0.7652625523414298 0.9445193412832977 0.35542994767209146 0.6600278017500139 -0.06615102061126121" />
    <input name="robot" string="puma560" />
    <expected name="tau" vector="-6.9135000253611025 -2.236153245206788 0.4170816296269815 0.07346242528730723 0.11268714067009244 -0.012830158078133112" />
  </case>
</cases>
