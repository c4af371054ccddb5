<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 2: the peaking test of EADRC-NLESO. A 1 rad/s reference step at t = 0, the motor at
     rest, the observer started at xhat(0) = (0.5, 0, 0); 10 s of rk4 at h = 1e-4. -->
<diagram name="fig2_nleso_peaking">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
  </parameters>
  <simulation stop="10" solver="rk4" step="1e-4" output-step="1e-3"/>
  <blocks>
    <block name="ref" type="Step" time="0" before="0" after="1"/>
    <block name="no_load" type="Constant" value="0"/>
    <block name="ctrl" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0"/>
    <block name="drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae" type="Itae"/>
    <block name="isu" type="Isu"/>
    <block name="isu_unlimited" type="Isu"/>
  </blocks>
  <connections>
    <connect from="ref.y" to="ctrl.r"/>
    <connect from="drive.y_measured" to="ctrl.y"/>
    <connect from="drive.v_applied" to="ctrl.u_applied"/>
    <connect from="ctrl.u" to="drive.v"/>
    <connect from="no_load.y" to="drive.T_ext"/>
    <connect from="ref.y" to="itae.r"/>
    <connect from="drive.y" to="itae.y"/>
    <connect from="drive.v_applied" to="isu.u"/>
    <connect from="ctrl.u" to="isu_unlimited.u"/>
  </connections>
  <log>
    <signal port="ref.y" as="r"/>
    <signal port="drive.y" as="y"/>
    <signal port="drive.x2" as="x2"/>
    <signal port="drive.x3" as="x3"/>
    <signal port="ctrl.xhat" element="0" as="xhat1"/>
    <signal port="ctrl.xhat" element="1" as="xhat2"/>
    <signal port="ctrl.xhat" element="2" as="xhat3"/>
    <signal port="ctrl.u" as="u"/>
    <signal port="drive.v_applied" as="v"/>
  </log>
  <figure file="fig2_nleso_peaking.png" width="1600" height="1200" rows="2" cols="2"
          title="Figure 2: EADRC-NLESO, peaking test (omega0 = 35, xhat(0) = (0.5, 0, 0))">
    <axes row="0" col="0" title="(a) speed x1 = y and its estimate" xlabel="t [s]" ylabel="rad/s">
      <line signal="y" label="x1 (y)"/>
      <line signal="xhat1" label="xhat1" dash="dashed"/>
      <inset xlim="0 0.25" ylim="-0.1 0.6" corner="best"/>
    </axes>
    <axes row="0" col="1" title="(b) acceleration x2 and its estimate" xlabel="t [s]" ylabel="rad/s^2">
      <line signal="x2" label="x2"/>
      <line signal="xhat2" label="xhat2" dash="dashed"/>
      <inset xlim="0 0.25" ylim="-4 4" corner="upper right"/>
    </axes>
    <axes row="1" col="0" title="(c) generalized disturbance x3 and its estimate" xlabel="t [s]" ylabel="rad/s^3">
      <line signal="x3" label="x3"/>
      <line signal="xhat3" label="xhat3" dash="dashed"/>
      <inset xlim="0 0.5" ylim="-22 5" corner="lower right"/>
    </axes>
    <axes row="1" col="1" title="(d) control signal" xlabel="t [s]" ylabel="V">
      <line signal="u" label="u (before the limiter)"/>
      <line signal="v" label="v (after the limiter)" dash="dashed"/>
      <inset xlim="0 0.25" ylim="-2 18" corner="upper right"/>
    </axes>
  </figure>
</diagram>
