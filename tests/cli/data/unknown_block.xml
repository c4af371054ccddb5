<?xml version="1.0"?>
<diagram name="unknown_block">
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="c" type="Constant"/>
    <block name="i" type="Integrater"/>
  </blocks>
  <connections>
    <connect from="c.y" to="i.u"/>
  </connections>
</diagram>
