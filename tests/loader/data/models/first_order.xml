<?xml version="1.0" encoding="UTF-8"?>
<!-- A first-order lag with gain k and time constant tau:  tau dy/dt = k r - y. -->
<model name="first_order">
  <parameters>
    <parameter name="tau" unit="s"/>
    <parameter name="k" value="1"/>
  </parameters>
  <ports>
    <inport name="r"/>
    <outport name="y"/>
  </ports>
  <blocks>
    <block name="in"   type="Gain" k="k/tau"/>
    <block name="fb"   type="Gain" k="1/tau"/>
    <block name="err"  type="Sum" signs="+-"/>
    <block name="x"    type="Integrator" x0="0"/>
  </blocks>
  <connections>
    <connect from="r" to="in.u"/>
    <connect from="in.y" to="err.u1"/>
    <connect from="x.y" to="fb.u"/>
    <connect from="fb.y" to="err.u2"/>
    <connect from="err.y" to="x.u"/>
    <connect from="x.y" to="y"/>
  </connections>
</model>
