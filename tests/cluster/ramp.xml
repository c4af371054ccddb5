<?xml version="1.0" encoding="UTF-8"?>
<!-- x' = rate level, x(0) = 0: a ramp that the ITAE compares with the constant level, over 1 s
     in 100 steps, so that a run takes well under a millisecond. -->
<diagram name="ramp">
  <parameters>
    <parameter name="level" value="1"/>
    <parameter name="rate" value="1"/>
  </parameters>
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="source" type="Constant" value="level"/>
    <block name="gain" type="Gain" k="rate"/>
    <block name="integral" type="Integrator"/>
    <block name="itae" type="Itae"/>
  </blocks>
  <connections>
    <connect from="source.y" to="gain.u"/>
    <connect from="gain.y" to="integral.u"/>
    <connect from="source.y" to="itae.r"/>
    <connect from="integral.y" to="itae.y"/>
  </connections>
  <log>
    <signal port="integral.y" as="x"/>
  </log>
</diagram>
