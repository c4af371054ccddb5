<?xml version="1.0"?>
<!-- x' = omega0 (1 + n - x): a first-order lag tracking a unit step disturbed by Gaussian noise n
     (drawn every 10 ms), with the ISE of the tracking error; 0.1 s of rk4, for fast studies. -->
<diagram name="noisy_lag">
  <parameters>
    <parameter name="omega0" value="10"/>
    <parameter name="variance" value="0.01"/>
    <parameter name="noise_seed" value="1"/>
  </parameters>
  <simulation solver="rk4" stop="0.1" step="0.001"/>
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="noise" type="GaussianNoise" variance="variance" period="0.01" seed="noise_seed"/>
    <block name="error" type="Sum" signs="++-"/>
    <block name="gain" type="Gain" k="omega0"/>
    <block name="lag" type="Integrator"/>
    <block name="ise" type="Ise"/>
  </blocks>
  <connections>
    <connect from="one.y" to="error.u1"/>
    <connect from="noise.y" to="error.u2"/>
    <connect from="lag.y" to="error.u3"/>
    <connect from="error.y" to="gain.u"/>
    <connect from="gain.y" to="lag.u"/>
    <connect from="one.y" to="ise.r"/>
    <connect from="lag.y" to="ise.y"/>
  </connections>
  <log>
    <signal port="lag.y" as="x"/>
    <signal port="noise.y" as="n"/>
  </log>
</diagram>
