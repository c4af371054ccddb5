<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 5: the run of Figure 4 with the measured speed contaminated by zero-mean Gaussian
     noise of variance 36e-6 (rad/s)^2. The paper adds it with Simulink's Random Number block,
     whose sample time defaults to 0.1 s; noise_period makes that choice visible. Both loops see
     the same noise sequence (one noise_seed), so the comparison is fair. -->
<diagram name="fig5_noise">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="T_ext" value="2" unit="N*m"/>
    <parameter name="t_load" value="5" unit="s"/>
    <parameter name="noise_variance" value="36e-6" unit="(rad/s)^2"/>
    <parameter name="noise_period" value="0.1" unit="s"/>
    <parameter name="noise_seed" value="1"/>
  </parameters>
  <simulation stop="10" solver="rk4" step="1e-4" output-step="1e-3"/>
  <blocks>
    <block name="ref" type="Step" time="0" before="0" after="1"/>
    <block name="load" type="Step" time="t_load" before="0" after="T_ext"/>
    <block name="nleso" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0"/>
    <block name="nleso_drive" type="model" src="../../models/pmdc_drive.xml" noise_variance="noise_variance" noise_period="noise_period" noise_seed="noise_seed"/>
    <block name="leso" type="model" src="../../models/eadrc_leso.xml" omega0="omega0"/>
    <block name="leso_drive" type="model" src="../../models/pmdc_drive.xml" noise_variance="noise_variance" noise_period="noise_period" noise_seed="noise_seed"/>
    <block name="itae_nleso" type="Itae"/>
    <block name="itae_leso" type="Itae"/>
    <block name="isu_nleso" type="Isu"/>
    <block name="isu_leso" type="Isu"/>
    <block name="isu_unlimited_nleso" type="Isu"/>
    <block name="isu_unlimited_leso" type="Isu"/>
  </blocks>
  <connections>
    <connect from="ref.y" to="nleso.r"/>
    <connect from="nleso_drive.y_measured" to="nleso.y"/>
    <connect from="nleso_drive.v_applied" to="nleso.u_applied"/>
    <connect from="nleso.u" to="nleso_drive.v"/>
    <connect from="load.y" to="nleso_drive.T_ext"/>
    <connect from="ref.y" to="leso.r"/>
    <connect from="leso_drive.y_measured" to="leso.y"/>
    <connect from="leso_drive.v_applied" to="leso.u_applied"/>
    <connect from="leso.u" to="leso_drive.v"/>
    <connect from="load.y" to="leso_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso.r"/>
    <connect from="nleso_drive.y" to="itae_nleso.y"/>
    <connect from="ref.y" to="itae_leso.r"/>
    <connect from="leso_drive.y" to="itae_leso.y"/>
    <connect from="nleso_drive.v_applied" to="isu_nleso.u"/>
    <connect from="leso_drive.v_applied" to="isu_leso.u"/>
    <connect from="nleso.u" to="isu_unlimited_nleso.u"/>
    <connect from="leso.u" to="isu_unlimited_leso.u"/>
  </connections>
  <log>
    <signal port="ref.y" as="r"/>
    <signal port="nleso_drive.y" as="y_nleso"/>
    <signal port="leso_drive.y" as="y_leso"/>
    <signal port="nleso_drive.y_measured" as="y_measured_nleso"/>
    <signal port="leso_drive.y_measured" as="y_measured_leso"/>
    <signal port="nleso_drive.x2" as="x2_nleso"/>
    <signal port="leso_drive.x2" as="x2_leso"/>
    <signal port="nleso_drive.x3" as="x3_nleso"/>
    <signal port="leso_drive.x3" as="x3_leso"/>
    <signal port="nleso.xhat" element="1" as="xhat2_nleso"/>
    <signal port="leso.xhat" element="1" as="xhat2_leso"/>
    <signal port="nleso.xhat" element="2" as="xhat3_nleso"/>
    <signal port="leso.xhat" element="2" as="xhat3_leso"/>
    <signal port="nleso.u" as="u_nleso"/>
    <signal port="leso.u" as="u_leso"/>
  </log>
  <figure file="fig5_noise.png" width="1600" height="1200" rows="2" cols="2"
          title="Figure 5: measurement noise of variance 36e-6 on the speed (with the 5 s load step)">
    <axes row="0" col="0" title="(a) angular velocity y" xlabel="t [s]" ylabel="rad/s">
      <line signal="y_leso" label="EADRC-LESO"/>
      <line signal="y_nleso" label="EADRC-NLESO"/>
      <inset xlim="6 10" ylim="0.985 1.015" corner="lower right"/>
    </axes>
    <axes row="0" col="1" title="(b) x2 and its estimates" xlabel="t [s]" ylabel="rad/s^2" ylim="-6 4">
      <line signal="xhat2_leso" label="xhat2, LESO"/>
      <line signal="xhat2_nleso" label="xhat2, NLESO"/>
      <line signal="x2_nleso" label="x2 (NLESO loop)" color="#000000" width="1.5" dash="dashed"/>
    </axes>
    <axes row="1" col="0" title="(c) x3 and its estimates" xlabel="t [s]" ylabel="rad/s^3" ylim="-40 20">
      <line signal="xhat3_leso" label="xhat3, LESO"/>
      <line signal="xhat3_nleso" label="xhat3, NLESO"/>
      <line signal="x3_nleso" label="x3 (NLESO loop)" color="#000000" width="1.5" dash="dashed"/>
    </axes>
    <axes row="1" col="1" title="(d) control signal before the limiter" xlabel="t [s]" ylabel="V" ylim="-15 30">
      <line signal="u_leso" label="EADRC-LESO"/>
      <line signal="u_nleso" label="EADRC-NLESO"/>
    </axes>
  </figure>
</diagram>
