<?xml version="1.0"?>
<cases assignment="lagrange" set="hidden" generator="make-cases" seed="14">
  <case id="random-2" function="two_link_inertia" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="0.7155553227990857 2.819839533851617 1.1565249634119166 0.11749931026874348 0.4990991570146569 0.17935565191367622 0.1759785426630595 9.81" />
    <input name="theta" vector="-0.646104615650485 -0.3833576837185011" />
    <expected name="M" rows="2" cols="2" matrix="7.858358479654935 2.3879239733750577  2.3879239733750577 0.8784004818128768" />
  </case>
  <case id="random-2" function="two_link_gravity" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="0.7155553227990857 2.819839533851617 1.1565249634119166 0.11749931026874348 0.4990991570146569 0.17935565191367622 0.1759785426630595 9.81" />
    <input name="theta" vector="-0.646104615650485 -0.3833576837185011" />
    <expected name="G" vector="33.31665391196026 7.11415472457686" />
  </case>
  <case id="random-2" function="two_link_kinetic_energy" weight="1">
    <input name="parameters" vector="0.7155553227990857 2.819839533851617 1.1565249634119166 0.11749931026874348 0.4990991570146569 0.17935565191367622 0.1759785426630595 9.81" />
    <input name="theta" vector="-0.646104615650485 -0.3833576837185011" />
    <input name="theta_dot" vector="-0.986907409333242 0.11902955392359571" />
    <expected name="k" number="3.5526769249592083" />
  </case>
  <case id="random-3" function="two_link_inertia" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.946518552409847 3.8670589796974464 1.2816401980601806 0.36742938624169463 0.44473131386348286 0.21245377514500008 0.07090816046213089 9.81" />
    <input name="theta" vector="0.9816567817311288 2.317923244840072" />
    <expected name="M" rows="2" cols="2" matrix="4.802429308252907 -0.6620482476813724  -0.6620482476813724 0.8357580617164919" />
  </case>
  <case id="random-3" function="two_link_gravity" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.946518552409847 3.8670589796974464 1.2816401980601806 0.36742938624169463 0.44473131386348286 0.21245377514500008 0.07090816046213089 9.81" />
    <input name="theta" vector="0.9816567817311288 2.317923244840072" />
    <expected name="G" vector="16.255749746426662 -16.661143966703744" />
  </case>
  <case id="random-3" function="two_link_kinetic_energy" weight="1">
    <input name="parameters" vector="2.946518552409847 3.8670589796974464 1.2816401980601806 0.36742938624169463 0.44473131386348286 0.21245377514500008 0.07090816046213089 9.81" />
    <input name="theta" vector="0.9816567817311288 2.317923244840072" />
    <input name="theta_dot" vector="1.357325268046345 -0.7022670795234744" />
    <expected name="k" number="5.260991101671186" />
  </case>
  <case id="random-2" function="two_link_coriolis" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.8690519094543436 0.8076649916566282 1.2028217200579987 0.31362659644805546 0.3881628655092272 0.08398068672209683 0.011230189315334238 9.81" />
    <input name="theta" vector="-3.0032581702046475 -1.7211436064507977" />
    <input name="theta_dot" vector="0.6800248481703338 -0.24752485611964206" />
    <expected name="C" rows="2" cols="2" matrix="-0.09228651707936807 0.1612521608089338  -0.25353867788830187 0" />
  </case>
  <case id="random-2" function="two_link_torque" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="2.8690519094543436 0.8076649916566282 1.2028217200579987 0.31362659644805546 0.3881628655092272 0.08398068672209683 0.011230189315334238 9.81" />
    <input name="theta" vector="-3.0032581702046475 -1.7211436064507977" />
    <input name="theta_ddot" vector="1.940013498749794 2.8361282422728955" />
    <input name="theta_dot" vector="0.6800248481703338 -0.24752485611964206" />
    <expected name="tau" vector="-15.014843779675518 0.3898087233198417" />
  </case>
  <case id="random-3" function="two_link_coriolis" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="3.6098886656000317 3.0453065526468843 0.8647066554262715 0.3495946457221474 0.4440620597072814 0.24172502626344677 0.032714533236455276 9.81" />
    <input name="theta" vector="0.9398694888840247 0.8519326066830424" />
    <input name="theta_dot" vector="1.1341017018682373 -0.6102500620461925" />
    <expected name="C" rows="2" cols="2" matrix="0.5370185290125844 -0.46098813344613887  0.9980066624587233 0" />
  </case>
  <case id="random-3" function="two_link_torque" weight="1" note="unequal links with inertia">
    <input name="parameters" vector="3.6098886656000317 3.0453065526468843 0.8647066554262715 0.3495946457221474 0.4440620597072814 0.24172502626344677 0.032714533236455276 9.81" />
    <input name="theta" vector="0.9398694888840247 0.8519326066830424" />
    <input name="theta_ddot" vector="1.1104183249336055 2.6450357984488173" />
    <input name="theta_dot" vector="1.1341017018682373 -0.6102500620461925" />
    <expected name="tau" vector="29.935551693076786 1.4568763602308339" />
  </case>
  <case id="rp-random-3" function="rp_inertia" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="4.315123431764295 4.593918427625464 0.2930777910930752 0.04476597280822281 0.1908920022744803 9.81" />
    <input name="q" vector="0.6123500583326642 0.44044524553090475" />
    <expected name="M" rows="2" cols="2" matrix="1.4974872294502255 0  0 4.593918427625464" />
  </case>
  <case id="rp-random-3" function="rp_gravity" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="4.315123431764295 4.593918427625464 0.2930777910930752 0.04476597280822281 0.1908920022744803 9.81" />
    <input name="q" vector="0.6123500583326642 0.44044524553090475" />
    <expected name="G" vector="26.394770961688163 25.903775946706116" />
  </case>
  <case id="rp-random-3" function="rp_coriolis" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ)">
    <input name="parameters" vector="4.315123431764295 4.593918427625464 0.2930777910930752 0.04476597280822281 0.1908920022744803 9.81" />
    <input name="q" vector="0.6123500583326642 0.44044524553090475" />
    <input name="q_dot" vector="0.6502328125704413 0.9769629914649898" />
    <expected name="C" rows="2" cols="2" matrix="1.9767571486768607 1.3156612602340758  -1.3156612602340758 0" />
  </case>
  <case id="rp-random-3" function="rp_torque" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ), q̈ = (θ̈, d̈)">
    <input name="parameters" vector="4.315123431764295 4.593918427625464 0.2930777910930752 0.04476597280822281 0.1908920022744803 9.81" />
    <input name="q" vector="0.6123500583326642 0.44044524553090475" />
    <input name="q_ddot" vector="-0.5673621668468423 -0.15660319304677106" />
    <input name="q_dot" vector="0.6502328125704413 0.9769629914649898" />
    <expected name="tau" vector="28.11585808346757 24.32886753071159" />
  </case>
  <case id="rp-random-4" function="rp_inertia" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="3.0316444996822227 3.621804562379554 0.47010124165544676 0.2910385695086281 0.14317749248722872 9.81" />
    <input name="q" vector="-1.7791338246546615 0.4558985720576531" />
    <expected name="M" rows="2" cols="2" matrix="1.8569634415856404 0  0 3.621804562379554" />
  </case>
  <case id="rp-random-4" function="rp_gravity" weight="1" note="q = (θ, d)">
    <input name="parameters" vector="3.0316444996822227 3.621804562379554 0.47010124165544676 0.2910385695086281 0.14317749248722872 9.81" />
    <input name="q" vector="-1.7791338246546615 0.4558985720576531" />
    <expected name="G" vector="-6.242041796407127 -34.7616086874874" />
  </case>
  <case id="rp-random-4" function="rp_coriolis" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ)">
    <input name="parameters" vector="3.0316444996822227 3.621804562379554 0.47010124165544676 0.2910385695086281 0.14317749248722872 9.81" />
    <input name="q" vector="-1.7791338246546615 0.4558985720576531" />
    <input name="q_dot" vector="-0.6407410938129805 -0.20981155336184698" />
    <expected name="C" rows="2" cols="2" matrix="-0.3464357024574524 -1.0579760140550072  1.0579760140550072 0" />
  </case>
  <case id="rp-random-4" function="rp_torque" weight="1" note="q = (θ, d), q̇ = (θ̇, ḋ), q̈ = (θ̈, d̈)">
    <input name="parameters" vector="3.0316444996822227 3.621804562379554 0.47010124165544676 0.2910385695086281 0.14317749248722872 9.81" />
    <input name="q" vector="-1.7791338246546615 0.4558985720576531" />
    <input name="q_ddot" vector="-1.5666163235650896 -1.0649764494876284" />
    <input name="q_dot" vector="-0.6407410938129805 -0.20981155336184698" />
    <expected name="tau" vector="-8.707239854401887 -39.29663395954198" />
  </case>
</cases>
