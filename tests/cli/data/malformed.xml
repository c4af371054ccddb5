<?xml version="1.0"?>
<diagram name="malformed">
  <simulation solver="rk4" stop="1" step="0.01">
  <blocks>
    <block name="c" type="Constant"/>
  </blocks>
</diagram>
