<?xml version="1.0" encoding="UTF-8"?>
<!-- A fuzz seed that reaches every primitive block, a sample time, zero crossings, an
     adaptive solver, vector signals and every figure element. -->
<diagram name="primitives">
  <parameters>
    <parameter name="k" value="2*_pi" unit="rad/s"/>
    <parameter name="p" value="0.01"/>
  </parameters>
  <simulation solver="dopri5" stop="1" step="1e-3" rtol="1e-6" atol="1e-8" max-step="0.01"
              output-step="0.005" event-tolerance="1e-9" seed="7"/>
  <blocks>
    <block name="clock" type="Clock"/>
    <block name="sine" type="Sine" amplitude="1" frequency="k" phase="0" bias="0.1"/>
    <block name="ramp" type="Ramp" start="0.2" slope="2" initial="0"/>
    <block name="step" type="Step" time="0.5" before="0" after="1"/>
    <block name="noise" type="GaussianNoise" mean="0" variance="0.01" period="p"/>
    <block name="c" type="Constant" value="1 -2"/>
    <block name="mux" type="Mux" widths="1 1"/>
    <block name="demux" type="Demux" widths="1 1"/>
    <block name="sum" type="Sum" signs="+-+"/>
    <block name="prod" type="Product" ops="**"/>
    <block name="gain" type="Gain" k="-3"/>
    <block name="int" type="Integrator" x0="0.5"/>
    <block name="tf" type="TransferFunction" numerator="1" denominator="0.1 1"/>
    <block name="ss" type="StateSpace" A="0 1 -4 -0.4" B="0 1" C="1 0" D="0"/>
    <block name="sat" type="Saturation" lower="-0.5" upper="0.5"/>
    <block name="sign" type="Sign"/>
    <block name="zoh" type="ZeroOrderHold" period="p" offset="0"/>
    <block name="iae" type="Iae"/>
  </blocks>
  <connections>
    <connect from="sine.y" to="mux.u1"/>
    <connect from="ramp.y" to="mux.u2"/>
    <connect from="mux.y" to="demux.u"/>
    <connect from="demux.y1" to="sum.u1"/>
    <connect from="step.y" to="sum.u2"/>
    <connect from="noise.y" to="sum.u3"/>
    <connect from="sum.y" to="sign.u"/>
    <connect from="sign.y" to="gain.u"/>
    <connect from="gain.y" to="int.u"/>
    <connect from="int.y" to="prod.u1"/>
    <connect from="demux.y2" to="prod.u2"/>
    <connect from="prod.y" to="sat.u"/>
    <connect from="sat.y" to="tf.u"/>
    <connect from="tf.y" to="ss.u"/>
    <connect from="ss.y" to="zoh.u"/>
    <connect from="zoh.y" to="iae.y"/>
    <connect from="clock.y" to="iae.r"/>
  </connections>
  <log>
    <signal port="mux.y" as="mux"/>
    <signal port="c.y" element="1" as="c1"/>
    <signal port="sat.y"/>
    <signal port="zoh.y" as="held"/>
    <signal port="iae.J" as="J"/>
  </log>
  <figure file="primitives.png" width="640" height="480" rows="2" cols="2" title="seed">
    <axes row="0" col="0" col-span="2" title="held" xlabel="t" ylabel="y" xlim="0 1"
          ylim="-1e308 1e308" legend="upper left">
      <line signal="held" label="zoh" color="#ff0000" width="1.5" dash="dashed"/>
      <line signal="sat.y" color="tab:green" dash="dashdot"/>
      <inset xlim="0.4 0.6" ylim="-1 1" corner="lower left"/>
    </axes>
    <axes row="1" col="0" legend="none">
      <line signal="J" dash="dotted"/>
    </axes>
    <axes row="1" col="1">
      <line signal="c1"/>
    </axes>
  </figure>
</diagram>
