<?xml version="1.0"?>
<!-- The integrator's input is left open: a compile error, reported at the block. -->
<diagram name="unconnected">
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="i" type="Integrator"/>
  </blocks>
  <log>
    <signal port="i.y" as="x"/>
  </log>
</diagram>
