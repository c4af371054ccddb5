<!-- y = Sign(t - 0.5) and its integral, adaptive: one located event, at t = 0.5, in the Sign. -->
<diagram name="sign_of_clock">
  <simulation solver="dopri5" stop="1"/>
  <blocks>
    <block name="clock" type="Clock"/>
    <block name="half" type="Constant" value="0.5"/>
    <block name="minus" type="Sum" signs="+-"/>
    <block name="sign" type="Sign"/>
    <block name="area" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="clock.y" to="minus.u1"/>
    <connect from="half.y" to="minus.u2"/>
    <connect from="minus.y" to="sign.u"/>
    <connect from="sign.y" to="area.u"/>
  </connections>
  <log><signal port="area.y" as="area"/></log>
</diagram>
