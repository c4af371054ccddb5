<?xml version="1.0"?>
<!-- x' = omega0 (1 - x): a first-order lag whose speed is the parameter omega0. -->
<diagram name="first_order">
  <parameters>
    <parameter name="omega0" value="10"/>
  </parameters>
  <simulation solver="rk4" stop="0.2" step="0.001"/>
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="error" type="Sum" signs="+-"/>
    <block name="gain" type="Gain" k="omega0"/>
    <block name="lag" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="one.y" to="error.u1"/>
    <connect from="lag.y" to="error.u2"/>
    <connect from="error.y" to="gain.u"/>
    <connect from="gain.y" to="lag.u"/>
  </connections>
  <log>
    <signal port="lag.y" as="x"/>
  </log>
</diagram>
