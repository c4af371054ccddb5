<?xml version="1.0" encoding="UTF-8"?>
<!-- Van der Pol's oscillator, x1' = x2, x2' = mu (1 - x1^2) x2 - x1, with its right-hand side
     in one Fcn block: two blocks where primitives take nine. From x(0) = (2, 0) it settles on
     the limit cycle, |x1| peaking near 2. -->
<diagram name="van_der_pol">
  <parameters>
    <parameter name="mu" value="1.5"/>
  </parameters>
  <simulation stop="20" solver="dopri5" rtol="1e-8" atol="1e-10" output-step="0.01"/>
  <blocks>
    <block name="f" type="Fcn" inputs="x" widths="2" constants="mu" values="mu"
           expression="x_2, mu*((1 - x_1*x_1)*x_2) - x_1"/>
    <block name="x" type="Integrator" width="2" x0="2 0"/>
  </blocks>
  <connections>
    <connect from="x.y" to="f.x"/>
    <connect from="f.y" to="x.u"/>
  </connections>
  <log>
    <signal port="x.y" element="0" as="x1"/>
    <signal port="x.y" element="1" as="x2"/>
  </log>
  <figure file="van_der_pol.png" width="1200" height="700" title="Van der Pol, mu = 1.5">
    <axes row="0" col="0" title="x1 and x2 over time" xlabel="t [s]" ylabel="x">
      <line signal="x1" label="x1"/>
      <line signal="x2" label="x2" dash="dashed"/>
    </axes>
  </figure>
</diagram>
