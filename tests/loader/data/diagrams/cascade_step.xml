<?xml version="1.0" encoding="UTF-8"?>
<!-- A constant input of 1 through two lags in series, with a seeded source on the side.
     The loader tests build the same diagram in C++ and compare the two. -->
<diagram name="cascade_step">
  <parameters>
    <parameter name="tau" value="0.5" unit="s"/>
    <parameter name="level" value="1"/>
  </parameters>
  <simulation solver="rk4" stop="2" step="1e-3" output-step="0.01" seed="42"/>
  <blocks>
    <block name="src"    type="Noise" mean="level"/>
    <block name="plant"  type="model" src="../models/cascade.xml" tau1="tau"/>
    <block name="shape"  type="Polynomial" c="0, 1, -0.5"/>
    <block name="fan"    type="Repeat" n="3"/>
  </blocks>
  <connections>
    <connect from="src.y" to="plant.r"/>
    <connect from="plant.y" to="shape.u"/>
    <connect from="shape.y" to="fan.u"/>
  </connections>
  <log>
    <signal port="plant.y" as="y"/>
    <signal port="plant/stage1/x.y" as="y1"/>
    <signal port="fan.y" element="2" as="shaped"/>
  </log>
  <figure file="cascade_step.png" width="800" height="600" rows="2" cols="1" title="Two lags">
    <axes row="0" col="0" title="Outputs" xlabel="t [s]" ylabel="y" ylim="-0.1 2.2" legend="lower right">
      <line signal="y" label="cascade" color="tab:blue" width="2"/>
      <line signal="y1" label="first stage" color="#ff7f0e" dash="dashed"/>
      <inset xlim="0 0.2" ylim="0 0.5" corner="upper left"/>
    </axes>
    <axes row="1" col="0" xlabel="t [s]" legend="none">
      <line signal="shaped"/>
    </axes>
  </figure>
</diagram>
