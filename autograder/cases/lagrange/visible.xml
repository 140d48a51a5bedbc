<?xml version="1.0"?>
<cases assignment="lagrange" set="visible" generator="make-cases" seed="14">
  <case id="twolink-qz" function="two_link_inertia" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0 0" />
    <expected name="M" rows="2" cols="2" matrix="2.5 0.75  0.75 0.25" />
  </case>
  <case id="twolink-qz" function="two_link_gravity" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0 0" />
    <expected name="G" vector="19.62 4.905" />
  </case>
  <case id="twolink-qz" function="two_link_kinetic_energy" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0 0" />
    <input name="theta_dot" vector="1 -0.5" />
    <expected name="k" number="0.90625" />
  </case>
  <case id="twolink-qn" function="two_link_inertia" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0.5235987755982988 -0.5235987755982988" />
    <expected name="M" rows="2" cols="2" matrix="2.366025403784439 0.6830127018922194  0.6830127018922194 0.25" />
  </case>
  <case id="twolink-qn" function="two_link_gravity" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0.5235987755982988 -0.5235987755982988" />
    <expected name="G" vector="17.648563816688014 4.905" />
  </case>
  <case id="twolink-qn" function="two_link_kinetic_energy" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0.5235987755982988 -0.5235987755982988" />
    <input name="theta_dot" vector="1 -0.5" />
    <expected name="k" number="0.8727563509461096" />
  </case>
  <case id="random-1" function="two_link_inertia" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.4618442992112626 1.2516574511324796 1.0744015682634072 0.42614023334723994 0.3726819893522354 0.26529736906193696 0.019788057943672933 9.81" />
    <input name="theta" vector="-2.6300492957661383 -0.025887027639579507" />
    <expected name="M" rows="2" cols="2" matrix="3.352843746374008 0.6946414790685462  0.6946414790685462 0.19363309590734487" />
  </case>
  <case id="random-1" function="two_link_gravity" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.4618442992112626 1.2516574511324796 1.0744015682634072 0.42614023334723994 0.3726819893522354 0.26529736906193696 0.019788057943672933 9.81" />
    <input name="theta" vector="-2.6300492957661383 -0.025887027639579507" />
    <expected name="G" vector="-24.524662771172636 -4.046935664011942" />
  </case>
  <case id="random-1" function="two_link_kinetic_energy" weight="1">
    <input name="parameters" vector="2.4618442992112626 1.2516574511324796 1.0744015682634072 0.42614023334723994 0.3726819893522354 0.26529736906193696 0.019788057943672933 9.81" />
    <input name="theta" vector="-2.6300492957661383 -0.025887027639579507" />
    <input name="theta_dot" vector="-1.5075644522477916 -0.8523545807050437" />
    <expected name="k" number="4.773026846653116" />
  </case>
  <case id="twolink-qn" function="two_link_coriolis" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0.5235987755982988 -0.5235987755982988" />
    <input name="theta_dot" vector="1 -0.5" />
    <expected name="C" rows="2" cols="2" matrix="-0.12499999999999999 0.12499999999999999  -0.24999999999999997 0" />
  </case>
  <case id="twolink-elbow-up" function="two_link_coriolis" weight="1" note="θ₂ = π/2, θ̇ = (0, 1): joint 2 alone, h = −m₂l₁lc₂ and C θ̇ = (h θ̇₂², 0)">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0 1.5707963267948966" />
    <input name="theta_dot" vector="0 1" />
    <expected name="C" rows="2" cols="2" matrix="-0.5 -0.5  0 0" />
  </case>
  <case id="twolink-qn" function="two_link_torque" weight="1" note="mdl_twolink">
    <input name="parameters" vector="1 1 1 0.5 0.5 0 0 9.81" />
    <input name="theta" vector="0.5235987755982988 -0.5235987755982988" />
    <input name="theta_ddot" vector="0.5 1" />
    <input name="theta_dot" vector="1 -0.5" />
    <expected name="tau" vector="19.327089220472452 5.24650635094611" />
  </case>
  <case id="random-1" function="two_link_coriolis" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="1.2163069615720488 4.5227256346456395 1.3952281964148958 0.22074251020957547 0.15263397668470124 0.09770509521988541 0.28205217524640536 9.81" />
    <input name="theta" vector="-0.6681403711834175 0.5193270851587839" />
    <input name="theta_dot" vector="1.4105746020579353 -0.24440541725112278" />
    <expected name="C" rows="2" cols="2" matrix="0.11682838118915169 -0.5574412367204873  0.6742696179096389 0" />
  </case>
  <case id="random-1" function="two_link_torque" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="1.2163069615720488 4.5227256346456395 1.3952281964148958 0.22074251020957547 0.15263397668470124 0.09770509521988541 0.28205217524640536 9.81" />
    <input name="theta" vector="-0.6681403711834175 0.5193270851587839" />
    <input name="theta_ddot" vector="2.749992620316001 2.2536916393126587" />
    <input name="theta_dot" vector="1.4105746020579353 -0.24440541725112278" />
    <expected name="tau" vector="90.72350901334639 11.886290467068614" />
  </case>
  <case id="rp-random-1" function="rp_inertia" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="3.8775744514971957 1.0703756173545882 0.18848504648875666 0.22142650059266597 0.23412478886566387 9.81" />
    <input name="q" vector="-0.7030382652745892 0.3258430886082383" />
    <expected name="M" rows="2" cols="2" matrix="0.7069541347780045 0  0 1.0703756173545882" />
  </case>
  <case id="rp-random-1" function="rp_gravity" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="3.8775744514971957 1.0703756173545882 0.18848504648875666 0.22142650059266597 0.23412478886566387 9.81" />
    <input name="q" vector="-0.7030382652745892 0.3258430886082383" />
    <expected name="G" vector="8.079875943357438 -6.7889030810976" />
  </case>
  <case id="rp-random-1" function="rp_coriolis" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ)">
    <input name="parameters" vector="3.8775744514971957 1.0703756173545882 0.18848504648875666 0.22142650059266597 0.23412478886566387 9.81" />
    <input name="q" vector="-0.7030382652745892 0.3258430886082383" />
    <input name="q_dot" vector="1.929336013778289 0.193878086228235" />
    <expected name="C" rows="2" cols="2" matrix="0.06761973202873461 0.6729031979998754  -0.6729031979998754 0" />
  </case>
  <case id="rp-random-1" function="rp_torque" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ), q̈ = (θ̈, d̈)">
    <input name="parameters" vector="3.8775744514971957 1.0703756173545882 0.18848504648875666 0.22142650059266597 0.23412478886566387 9.81" />
    <input name="q" vector="-0.7030382652745892 0.3258430886082383" />
    <input name="q_ddot" vector="-2.436568795418289 2.135756865266976" />
    <input name="q_dot" vector="1.929336013778289 0.193878086228235" />
    <expected name="tau" vector="6.618255927255566 -5.801097381605903" />
  </case>
  <case id="rp-random-2" function="rp_inertia" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="4.29712015358903 0.500513820743347 0.2543421809573213 0.22083895059624734 0.17665724607540687 9.81" />
    <input name="q" vector="1.0367692465714322 0.8285009183013401" />
    <expected name="M" rows="2" cols="2" matrix="1.019036242573887 0  0 0.500513820743347" />
  </case>
  <case id="rp-random-2" function="rp_gravity" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="4.29712015358903 0.500513820743347 0.2543421809573213 0.22083895059624734 0.17665724607540687 9.81" />
    <input name="q" vector="1.0367692465714322 0.8285009183013401" />
    <expected name="G" vector="7.528015845796289 4.226387430381402" />
  </case>
  <case id="rp-random-2" function="rp_coriolis" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ)">
    <input name="parameters" vector="4.29712015358903 0.500513820743347 0.2543421809573213 0.22083895059624734 0.17665724607540687 9.81" />
    <input name="q" vector="1.0367692465714322 0.8285009183013401" />
    <input name="q_dot" vector="-1.1929046115098705 0.9806021391428754" />
    <expected name="C" rows="2" cols="2" matrix="0.4066323296538264 -0.49466910367648637  0.49466910367648637 0" />
  </case>
  <case id="rp-random-2" function="rp_torque" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ), q̈ = (θ̈, d̈)">
    <input name="parameters" vector="4.29712015358903 0.500513820743347 0.2543421809573213 0.22083895059624734 0.17665724607540687 9.81" />
    <input name="q" vector="1.0367692465714322 0.8285009183013401" />
    <input name="q_ddot" vector="0.8417128566148664 -2.8240959131253787" />
    <input name="q_dot" vector="-1.1929046115098705 0.9806021391428754" />
    <expected name="tau" vector="7.4156045900611325 2.2227953398102125" />
  </case>
</cases>
