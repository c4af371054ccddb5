<?xml version="1.0"?>
<!-- x' = level, x(0) = 0, so x = level t; with level = 2 over [0, 1] s:
     x runs from 0 at t = 0 to 2 at t = 1, and ITAE = int_0^1 t |2 - 2t| dt = 1/3. -->
<diagram name="ramp_integral">
  <parameters>
    <parameter name="level" value="2"/>
  </parameters>
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="source" type="Constant" value="level"/>
    <block name="integral" type="Integrator"/>
    <block name="itae" type="Itae"/>
  </blocks>
  <connections>
    <connect from="source.y" to="integral.u"/>
    <connect from="source.y" to="itae.r"/>
    <connect from="integral.y" to="itae.y"/>
  </connections>
  <log>
    <signal port="integral.y" as="x"/>
    <signal port="source.y" as="r"/>
  </log>
  <figure file="x.png" width="320" height="240">
    <axes title="ramp" xlabel="t [s]" ylabel="x">
      <line signal="x"/>
      <line signal="r" dash="dashed"/>
    </axes>
  </figure>
</diagram>
