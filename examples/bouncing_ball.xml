<?xml version="1.0" encoding="UTF-8"?>
<!-- A ball dropped from height h0 bounces with restitution e (parameter restitution):
     h'' = -g, and when h falls through 0 the velocity integrator is reset to -e times its value
     just before the impact. The bounce times t_1 = sqrt(2 h0 / g), t_(k+1) = t_k + 2 e^k t_1
     accumulate at 9 t_1 = 12.85 s (for e = 0.8), so this run stops at 12 s, after twelve
     bounces; run it further and it ends with the Zeno diagnostic naming block 'v'. -->
<diagram name="bouncing_ball">
  <parameters>
    <parameter name="h0" value="10" unit="m"/>
    <parameter name="g" value="9.81" unit="m/s^2"/>
    <parameter name="restitution" value="0.8"/>
  </parameters>
  <simulation stop="12" solver="dopri5" rtol="1e-10" atol="1e-12"/>
  <blocks>
    <block name="gravity" type="Constant" value="-g"/>
    <block name="v" type="Integrator" x0="0" reset="falling" reset_value="input"/>
    <block name="rebound" type="Gain" k="-restitution"/>
    <block name="h" type="Integrator" x0="h0"/>
  </blocks>
  <connections>
    <connect from="gravity.y" to="v.u"/>
    <connect from="v.y" to="h.u"/>
    <connect from="h.y" to="v.reset"/>
    <connect from="v.y" to="rebound.u"/>
    <connect from="rebound.y" to="v.xr"/>
  </connections>
  <log>
    <signal port="h.y" as="h"/>
    <signal port="v.y" as="v"/>
  </log>
</diagram>
