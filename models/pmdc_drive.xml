<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's drive (Section 6): a limiter of +-v_max before a permanent-magnet DC motor with
     Coulomb friction (eqs. 38, 40; Appendix A.1), and a speed sensor that adds Gaussian noise of
     the given variance, drawn every noise_period seconds and held (variance 0: a clean sensor);
     drives given the same noise_seed see the same noise sequence.
     Outputs: the true speed y after the gearbox, the measured speed, the voltage the motor
     receives, and the true x2 = y' and x3 = y'' - b0 v (the generalized disturbance an ESO with
     input gain b0 estimates). -->
<model name="pmdc_drive">
  <parameters>
    <parameter name="R" value="0.1557" unit="Ohm"/>
    <parameter name="L" value="0.82" unit="H"/>
    <parameter name="Kb" value="1.185" unit="V*s/rad"/>
    <parameter name="Kt" value="1.1882" unit="N*m/A"/>
    <parameter name="J" value="0.2752" unit="kg*m^2"/>
    <parameter name="b" value="0.3922" unit="N*m*s/rad"/>
    <parameter name="N" value="3"/>
    <parameter name="Fc" value="1" unit="N*m"/>
    <parameter name="b0" value="Kt/(L*J*N)"/>
    <parameter name="v_max" value="12" unit="V"/>
    <parameter name="noise_variance" value="0" unit="(rad/s)^2"/>
    <parameter name="noise_period" value="0.1" unit="s"/>
    <parameter name="noise_seed" value="1"/>
  </parameters>
  <ports>
    <inport name="v"/>
    <inport name="T_ext"/>
    <outport name="y"/>
    <outport name="y_measured"/>
    <outport name="v_applied"/>
    <outport name="x2"/>
    <outport name="x3"/>
  </ports>
  <blocks>
    <block name="limiter" type="Saturation" lower="-v_max" upper="v_max"/>
    <block name="motor" type="PmdcMotor" R="R" L="L" Kb="Kb" Kt="Kt" J="J" b="b" N="N" Fc="Fc" b0="b0"/>
    <block name="noise" type="GaussianNoise" mean="0" variance="noise_variance" period="noise_period" seed="noise_seed"/>
    <block name="sensor" type="Sum" signs="++"/>
  </blocks>
  <connections>
    <connect from="v" to="limiter.u"/>
    <connect from="limiter.y" to="motor.v"/>
    <connect from="T_ext" to="motor.T_ext"/>
    <connect from="motor.y" to="sensor.u1"/>
    <connect from="noise.y" to="sensor.u2"/>
    <connect from="motor.y" to="y"/>
    <connect from="sensor.y" to="y_measured"/>
    <connect from="limiter.y" to="v_applied"/>
    <connect from="motor.dy" to="x2"/>
    <connect from="motor.x3" to="x3"/>
  </connections>
</model>
