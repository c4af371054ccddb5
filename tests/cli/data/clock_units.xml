<?xml version="1.0"?>
<!-- Signals with and without units: Clock's output is in s, Constant's and Itae's declare none.
     Over [0, 0.02] s at 0.01 s steps the clock reads the time, 0, 0.01, 0.02. -->
<diagram name="clock_units">
  <simulation solver="euler" stop="0.02" step="0.01"/>
  <blocks>
    <block name="clock" type="Clock"/>
    <block name="c" type="Constant" value="3"/>
    <block name="itae" type="Itae"/>
  </blocks>
  <connections>
    <connect from="c.y" to="itae.r"/>
    <connect from="c.y" to="itae.y"/>
  </connections>
  <log>
    <signal port="clock.y" as="t_clock"/>
    <signal port="c.y" as="c"/>
  </log>
</diagram>
