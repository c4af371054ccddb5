<?xml version="1.0" encoding="UTF-8"?>
<!-- A fuzz seed: signals at the ends of the doubles, plotted (autoscaled limits, ticks and the
     pixel map near overflow), and a subnormal inset. -->
<diagram name="extremes">
  <simulation stop="1" step="0.1"/>
  <blocks>
    <block name="a" type="Constant" value="1.7976931348623157e308"/>
    <block name="b" type="Constant" value="-1e308"/>
    <block name="c" type="Constant" value="5e-324"/>
  </blocks>
  <log>
    <signal port="a.y" as="a"/>
    <signal port="b.y" as="b"/>
    <signal port="c.y" as="c"/>
  </log>
  <figure file="extremes.png" width="320" height="240" cols="2">
    <axes>
      <line signal="a"/>
      <line signal="b"/>
    </axes>
    <axes col="1" ylim="0 1e-320">
      <line signal="c"/>
      <inset xlim="0 1e-310" ylim="0 5e-324" corner="best"/>
    </axes>
  </figure>
</diagram>
