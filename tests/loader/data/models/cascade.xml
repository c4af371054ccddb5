<?xml version="1.0" encoding="UTF-8"?>
<!-- Two first-order lags in series; the second is twice as fast and has gain 2. -->
<model name="cascade">
  <parameters>
    <parameter name="tau1" value="1" unit="s"/>
    <parameter name="tau2" value="tau1/2" unit="s"/>
  </parameters>
  <ports>
    <inport name="r"/>
    <outport name="y"/>
  </ports>
  <blocks>
    <block name="stage1" type="model" src="first_order.xml" tau="tau1"/>
    <block name="stage2" type="model" src="first_order.xml" tau="tau2" k="2"/>
  </blocks>
  <connections>
    <connect from="r" to="stage1.r"/>
    <connect from="stage1.y" to="stage2.r"/>
    <connect from="stage2.y" to="y"/>
  </connections>
</model>
