<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 4: an external torque step of T_ext = 2 N m after the gearbox (2/3 N m at the rotor)
     at t = 5 s, on top of the peaking test. Both controllers, each driving its own motor, so
     one figure overlays them; ITAE and ISU are the paper's indices for this run. -->
<diagram name="fig4_disturbance">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="T_ext" value="2" unit="N*m"/>
    <parameter name="t_load" value="5" unit="s"/>
    <!-- The SOND's weight of its tanh term; 0 turns it into the linear tracking differentiator
         z2' = -sigma^2 (z1 - r) - sigma z2 (the sensitivity study in docs/reproduction.md). -->
    <parameter name="sond_a" value="0.97893"/>
  </parameters>
  <simulation stop="10" solver="rk4" step="1e-4" output-step="1e-3"/>
  <blocks>
    <block name="ref" type="Step" time="0" before="0" after="1"/>
    <block name="load" type="Step" time="t_load" before="0" after="T_ext"/>
    <block name="nleso" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0" a="sond_a"/>
    <block name="nleso_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="leso" type="model" src="../../models/eadrc_leso.xml" omega0="omega0" a="sond_a"/>
    <block name="leso_drive" type="model" src="../../models/pmdc_drive.xml"/>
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
    <signal port="nleso.u" as="u_nleso"/>
    <signal port="leso.u" as="u_leso"/>
    <signal port="nleso_drive.v_applied" as="v_nleso"/>
    <signal port="leso_drive.v_applied" as="v_leso"/>
    <signal port="nleso_drive.x3" as="x3_nleso"/>
    <signal port="leso_drive.x3" as="x3_leso"/>
    <signal port="nleso.xhat" element="2" as="xhat3_nleso"/>
    <signal port="leso.xhat" element="2" as="xhat3_leso"/>
  </log>
  <figure file="fig4_disturbance.png" width="1600" height="1200" rows="2" cols="1"
          title="Figure 4: external step disturbance of 2 N m at t = 5 s">
    <axes row="0" col="0" title="(a) angular velocity y" xlabel="t [s]" ylabel="rad/s">
      <line signal="r" label="reference" color="#7f7f7f" dash="dotted"/>
      <line signal="y_leso" label="EADRC-LESO"/>
      <line signal="y_nleso" label="EADRC-NLESO"/>
      <inset xlim="4.9 6.5" ylim="0.9 1.03" corner="lower right"/>
    </axes>
    <axes row="1" col="0" title="(b) control signal before the limiter" xlabel="t [s]" ylabel="V">
      <line signal="u_leso" label="EADRC-LESO"/>
      <line signal="u_nleso" label="EADRC-NLESO"/>
      <inset xlim="4.9 6.5" ylim="2 10" corner="upper right"/>
    </axes>
  </figure>
</diagram>
