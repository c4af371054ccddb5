<?xml version="1.0"?>
<!-- x' = x^2, x(0) = 1: x = 1 / (1 - t) escapes to infinity at t = 1, so the run fails there
     after logging the rows before. -->
<diagram name="blow_up">
  <simulation solver="rk4" stop="2" step="0.01"/>
  <blocks>
    <block name="square" type="Product" ops="**"/>
    <block name="x" type="Integrator" x0="1"/>
  </blocks>
  <connections>
    <connect from="x.y" to="square.u1"/>
    <connect from="x.y" to="square.u2"/>
    <connect from="square.y" to="x.u"/>
  </connections>
  <log>
    <signal port="x.y" as="x"/>
  </log>
  <figure file="x.png" width="320" height="240">
    <axes>
      <line signal="x"/>
    </axes>
  </figure>
</diagram>
