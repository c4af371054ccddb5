<?xml version="1.0" encoding="UTF-8"?>
<!-- The Lorenz system, x' = sigma (y - x), y' = x (rho - z) - y, z' = x y - beta z, at the
     classic chaotic values: one Fcn over three named inputs and three integrators. -->
<diagram name="lorenz">
  <parameters>
    <parameter name="sigma" value="10"/>
    <parameter name="rho" value="28"/>
    <parameter name="beta" value="8/3"/>
  </parameters>
  <simulation stop="30" solver="dopri5" rtol="1e-9" atol="1e-12" output-step="0.005"/>
  <blocks>
    <block name="f" type="Fcn" inputs="x y z" constants="sigma rho beta"
           values="sigma rho beta"
           expression="sigma*(y - x), x*(rho - z) - y, x*y - beta*z"/>
    <block name="split" type="Demux" widths="1 1 1"/>
    <block name="x" type="Integrator" x0="1"/>
    <block name="y" type="Integrator" x0="1"/>
    <block name="z" type="Integrator" x0="1"/>
  </blocks>
  <connections>
    <connect from="x.y" to="f.x"/>
    <connect from="y.y" to="f.y"/>
    <connect from="z.y" to="f.z"/>
    <connect from="f.y" to="split.u"/>
    <connect from="split.y1" to="x.u"/>
    <connect from="split.y2" to="y.u"/>
    <connect from="split.y3" to="z.u"/>
  </connections>
  <log>
    <signal port="x.y" as="x"/>
    <signal port="y.y" as="y"/>
    <signal port="z.y" as="z"/>
  </log>
  <figure file="lorenz.png" width="1200" height="900" rows="2" cols="1"
          title="Lorenz, sigma = 10, rho = 28, beta = 8/3">
    <axes row="0" col="0" title="x and y" xlabel="t [s]" ylabel="x, y">
      <line signal="x" label="x"/>
      <line signal="y" label="y" dash="dashed"/>
    </axes>
    <axes row="1" col="0" title="z" xlabel="t [s]" ylabel="z">
      <line signal="z" label="z"/>
    </axes>
  </figure>
</diagram>
