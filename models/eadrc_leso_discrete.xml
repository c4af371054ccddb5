<?xml version="1.0" encoding="UTF-8"?>
<!-- EADRC-LESO as a drive's microcontroller runs it, sampled every Ts seconds: the same
     structure and parameters as models/eadrc_leso.xml, with the tracking differentiator and the
     observer replaced by their sampled forms (DiscreteSond, DiscreteLeso). The INLSEF and the
     control law are static: fed by the sampled blocks' held outputs they change only at the
     hits, so u is held between them as a DAC or PWM stage holds it. -->
<model name="eadrc_leso_discrete">
  <parameters>
    <parameter name="Ts" value="1e-3" unit="s"/>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="b0" value="1.1882/(0.82*0.2752*3)"/>
    <parameter name="xhat1_0" value="0.5" unit="rad/s"/>
    <!-- SOND -->
    <parameter name="a" value="0.97893"/>
    <parameter name="b" value="5.58718"/>
    <parameter name="c" value="8.38639"/>
    <parameter name="sigma" value="26.5"/>
    <!-- INLSEF -->
    <parameter name="k11" value="1.76353"/>
    <parameter name="k12" value="0.719549"/>
    <parameter name="k21" value="0.762186"/>
    <parameter name="k22" value="3.04664"/>
    <parameter name="mu1" value="8.69763"/>
    <parameter name="mu2" value="2.35869"/>
    <parameter name="alpha1" value="0.688673"/>
    <parameter name="alpha2" value="0.644945"/>
  </parameters>
  <ports>
    <inport name="r"/>
    <inport name="y"/>
    <inport name="u_applied"/>
    <outport name="u"/>
    <outport name="xhat"/>
  </ports>
  <blocks>
    <block name="sond" type="DiscreteSond" period="Ts" a="a" b="b" c="c" sigma="sigma"/>
    <block name="inlsef" type="Inlsef" k11="k11" k12="k12" k21="k21" k22="k22" mu1="mu1" mu2="mu2" alpha1="alpha1" alpha2="alpha2"/>
    <block name="eso" type="DiscreteLeso" period="Ts" order="2" w0="omega0" b0="b0" x0="xhat1_0 0 0"/>
    <block name="law" type="AdrcLaw" order="2" b0="b0"/>
  </blocks>
  <connections>
    <connect from="r" to="sond.r"/>
    <connect from="sond.z1" to="inlsef.z1"/>
    <connect from="sond.z2" to="inlsef.z2"/>
    <connect from="eso.xhat" to="inlsef.xhat"/>
    <connect from="inlsef.u0" to="law.u0"/>
    <connect from="eso.xhat" to="law.xhat"/>
    <connect from="y" to="eso.y"/>
    <connect from="u_applied" to="eso.u"/>
    <connect from="law.u" to="u"/>
    <connect from="eso.xhat" to="xhat"/>
  </connections>
</model>
