<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's Figure 4 loop (diagrams/paper/fig4_disturbance.xml: a 2 N m load step at t = 5 s
     on top of the start-up) with each controller run as a drive's microcontroller runs it,
     sampled at 1, 5 and 20 kHz (models/eadrc_*_discrete.xml), beside the continuous controller.
     Every loop drives its own motor. The 20 kHz hits cut the rk4 steps to 50 us for every loop,
     so the continuous loops here are integrated more finely than in the paper's diagram; the
     comparison is within this diagram. The figure shows how far each sampled loop's speed is
     from the continuous loop's, and the control, whose start-up spike the sampling changes most. -->
<diagram name="fig4_sampled">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="T_ext" value="2" unit="N*m"/>
    <parameter name="t_load" value="5" unit="s"/>
    <!-- The three sample times (1, 5 and 20 kHz); the figure's labels and the index names
         (itae_leso_1k, ...) name these defaults. -->
    <parameter name="T1" value="1e-3" unit="s"/>
    <parameter name="T2" value="2e-4" unit="s"/>
    <parameter name="T3" value="5e-5" unit="s"/>
  </parameters>
  <simulation stop="10" solver="rk4" step="1e-4" output-step="1e-3"/>
  <blocks>
    <block name="ref" type="Step" time="0" before="0" after="1"/>
    <block name="load" type="Step" time="t_load" before="0" after="T_ext"/>
    <block name="leso" type="model" src="../../models/eadrc_leso.xml" omega0="omega0"/>
    <block name="leso_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_leso" type="Itae"/>
    <block name="isu_leso" type="Isu"/>
    <block name="leso_1k" type="model" src="../../models/eadrc_leso_discrete.xml" omega0="omega0" Ts="T1"/>
    <block name="leso_1k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_leso_1k" type="Itae"/>
    <block name="isu_leso_1k" type="Isu"/>
    <block name="leso_5k" type="model" src="../../models/eadrc_leso_discrete.xml" omega0="omega0" Ts="T2"/>
    <block name="leso_5k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_leso_5k" type="Itae"/>
    <block name="isu_leso_5k" type="Isu"/>
    <block name="leso_20k" type="model" src="../../models/eadrc_leso_discrete.xml" omega0="omega0" Ts="T3"/>
    <block name="leso_20k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_leso_20k" type="Itae"/>
    <block name="isu_leso_20k" type="Isu"/>
    <block name="nleso" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0"/>
    <block name="nleso_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_nleso" type="Itae"/>
    <block name="isu_nleso" type="Isu"/>
    <block name="nleso_1k" type="model" src="../../models/eadrc_nleso_discrete.xml" omega0="omega0" Ts="T1"/>
    <block name="nleso_1k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_nleso_1k" type="Itae"/>
    <block name="isu_nleso_1k" type="Isu"/>
    <block name="nleso_5k" type="model" src="../../models/eadrc_nleso_discrete.xml" omega0="omega0" Ts="T2"/>
    <block name="nleso_5k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_nleso_5k" type="Itae"/>
    <block name="isu_nleso_5k" type="Isu"/>
    <block name="nleso_20k" type="model" src="../../models/eadrc_nleso_discrete.xml" omega0="omega0" Ts="T3"/>
    <block name="nleso_20k_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="itae_nleso_20k" type="Itae"/>
    <block name="isu_nleso_20k" type="Isu"/>
    <block name="dy_leso_1k" type="Sum" signs="+-"/>
    <block name="dy_leso_5k" type="Sum" signs="+-"/>
    <block name="dy_leso_20k" type="Sum" signs="+-"/>
    <block name="dy_nleso_1k" type="Sum" signs="+-"/>
    <block name="dy_nleso_5k" type="Sum" signs="+-"/>
    <block name="dy_nleso_20k" type="Sum" signs="+-"/>
  </blocks>
  <connections>
    <connect from="ref.y" to="leso.r"/>
    <connect from="leso_drive.y_measured" to="leso.y"/>
    <connect from="leso_drive.v_applied" to="leso.u_applied"/>
    <connect from="leso.u" to="leso_drive.v"/>
    <connect from="load.y" to="leso_drive.T_ext"/>
    <connect from="ref.y" to="itae_leso.r"/>
    <connect from="leso_drive.y" to="itae_leso.y"/>
    <connect from="leso_drive.v_applied" to="isu_leso.u"/>
    <connect from="ref.y" to="leso_1k.r"/>
    <connect from="leso_1k_drive.y_measured" to="leso_1k.y"/>
    <connect from="leso_1k_drive.v_applied" to="leso_1k.u_applied"/>
    <connect from="leso_1k.u" to="leso_1k_drive.v"/>
    <connect from="load.y" to="leso_1k_drive.T_ext"/>
    <connect from="ref.y" to="itae_leso_1k.r"/>
    <connect from="leso_1k_drive.y" to="itae_leso_1k.y"/>
    <connect from="leso_1k_drive.v_applied" to="isu_leso_1k.u"/>
    <connect from="ref.y" to="leso_5k.r"/>
    <connect from="leso_5k_drive.y_measured" to="leso_5k.y"/>
    <connect from="leso_5k_drive.v_applied" to="leso_5k.u_applied"/>
    <connect from="leso_5k.u" to="leso_5k_drive.v"/>
    <connect from="load.y" to="leso_5k_drive.T_ext"/>
    <connect from="ref.y" to="itae_leso_5k.r"/>
    <connect from="leso_5k_drive.y" to="itae_leso_5k.y"/>
    <connect from="leso_5k_drive.v_applied" to="isu_leso_5k.u"/>
    <connect from="ref.y" to="leso_20k.r"/>
    <connect from="leso_20k_drive.y_measured" to="leso_20k.y"/>
    <connect from="leso_20k_drive.v_applied" to="leso_20k.u_applied"/>
    <connect from="leso_20k.u" to="leso_20k_drive.v"/>
    <connect from="load.y" to="leso_20k_drive.T_ext"/>
    <connect from="ref.y" to="itae_leso_20k.r"/>
    <connect from="leso_20k_drive.y" to="itae_leso_20k.y"/>
    <connect from="leso_20k_drive.v_applied" to="isu_leso_20k.u"/>
    <connect from="ref.y" to="nleso.r"/>
    <connect from="nleso_drive.y_measured" to="nleso.y"/>
    <connect from="nleso_drive.v_applied" to="nleso.u_applied"/>
    <connect from="nleso.u" to="nleso_drive.v"/>
    <connect from="load.y" to="nleso_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso.r"/>
    <connect from="nleso_drive.y" to="itae_nleso.y"/>
    <connect from="nleso_drive.v_applied" to="isu_nleso.u"/>
    <connect from="ref.y" to="nleso_1k.r"/>
    <connect from="nleso_1k_drive.y_measured" to="nleso_1k.y"/>
    <connect from="nleso_1k_drive.v_applied" to="nleso_1k.u_applied"/>
    <connect from="nleso_1k.u" to="nleso_1k_drive.v"/>
    <connect from="load.y" to="nleso_1k_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso_1k.r"/>
    <connect from="nleso_1k_drive.y" to="itae_nleso_1k.y"/>
    <connect from="nleso_1k_drive.v_applied" to="isu_nleso_1k.u"/>
    <connect from="ref.y" to="nleso_5k.r"/>
    <connect from="nleso_5k_drive.y_measured" to="nleso_5k.y"/>
    <connect from="nleso_5k_drive.v_applied" to="nleso_5k.u_applied"/>
    <connect from="nleso_5k.u" to="nleso_5k_drive.v"/>
    <connect from="load.y" to="nleso_5k_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso_5k.r"/>
    <connect from="nleso_5k_drive.y" to="itae_nleso_5k.y"/>
    <connect from="nleso_5k_drive.v_applied" to="isu_nleso_5k.u"/>
    <connect from="ref.y" to="nleso_20k.r"/>
    <connect from="nleso_20k_drive.y_measured" to="nleso_20k.y"/>
    <connect from="nleso_20k_drive.v_applied" to="nleso_20k.u_applied"/>
    <connect from="nleso_20k.u" to="nleso_20k_drive.v"/>
    <connect from="load.y" to="nleso_20k_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso_20k.r"/>
    <connect from="nleso_20k_drive.y" to="itae_nleso_20k.y"/>
    <connect from="nleso_20k_drive.v_applied" to="isu_nleso_20k.u"/>
    <connect from="leso_1k_drive.y" to="dy_leso_1k.u1"/>
    <connect from="leso_drive.y" to="dy_leso_1k.u2"/>
    <connect from="leso_5k_drive.y" to="dy_leso_5k.u1"/>
    <connect from="leso_drive.y" to="dy_leso_5k.u2"/>
    <connect from="leso_20k_drive.y" to="dy_leso_20k.u1"/>
    <connect from="leso_drive.y" to="dy_leso_20k.u2"/>
    <connect from="nleso_1k_drive.y" to="dy_nleso_1k.u1"/>
    <connect from="nleso_drive.y" to="dy_nleso_1k.u2"/>
    <connect from="nleso_5k_drive.y" to="dy_nleso_5k.u1"/>
    <connect from="nleso_drive.y" to="dy_nleso_5k.u2"/>
    <connect from="nleso_20k_drive.y" to="dy_nleso_20k.u1"/>
    <connect from="nleso_drive.y" to="dy_nleso_20k.u2"/>
  </connections>
  <log>
    <signal port="ref.y" as="r"/>
    <signal port="leso_drive.y" as="y_leso"/>
    <signal port="leso.u" as="u_leso"/>
    <signal port="leso_1k_drive.y" as="y_leso_1k"/>
    <signal port="leso_1k.u" as="u_leso_1k"/>
    <signal port="leso_5k_drive.y" as="y_leso_5k"/>
    <signal port="leso_5k.u" as="u_leso_5k"/>
    <signal port="leso_20k_drive.y" as="y_leso_20k"/>
    <signal port="leso_20k.u" as="u_leso_20k"/>
    <signal port="nleso_drive.y" as="y_nleso"/>
    <signal port="nleso.u" as="u_nleso"/>
    <signal port="nleso_1k_drive.y" as="y_nleso_1k"/>
    <signal port="nleso_1k.u" as="u_nleso_1k"/>
    <signal port="nleso_5k_drive.y" as="y_nleso_5k"/>
    <signal port="nleso_5k.u" as="u_nleso_5k"/>
    <signal port="nleso_20k_drive.y" as="y_nleso_20k"/>
    <signal port="nleso_20k.u" as="u_nleso_20k"/>
    <signal port="dy_leso_1k.y" as="dy_leso_1k"/>
    <signal port="dy_leso_5k.y" as="dy_leso_5k"/>
    <signal port="dy_leso_20k.y" as="dy_leso_20k"/>
    <signal port="dy_nleso_1k.y" as="dy_nleso_1k"/>
    <signal port="dy_nleso_5k.y" as="dy_nleso_5k"/>
    <signal port="dy_nleso_20k.y" as="dy_nleso_20k"/>
  </log>
  <figure file="fig4_sampled.png" width="1600" height="1200" rows="2" cols="2"
          title="Figure 4 with the controller sampled at 1, 5 and 20 kHz">
    <axes row="0" col="0" title="(a) speed of the sampled loop minus the continuous loop, EADRC-LESO" xlabel="t [s]" ylabel="rad/s">
      <line signal="dy_leso_1k" label="1 kHz"/>
      <line signal="dy_leso_5k" label="5 kHz"/>
      <line signal="dy_leso_20k" label="20 kHz"/>
    </axes>
    <axes row="0" col="1" title="(b) speed of the sampled loop minus the continuous loop, EADRC-NLESO" xlabel="t [s]" ylabel="rad/s">
      <line signal="dy_nleso_1k" label="1 kHz"/>
      <line signal="dy_nleso_5k" label="5 kHz"/>
      <line signal="dy_nleso_20k" label="20 kHz"/>
    </axes>
    <axes row="1" col="0" title="(c) control before the limiter, EADRC-LESO" xlabel="t [s]" ylabel="V">
      <line signal="u_leso" label="continuous" dash="dashed"/>
      <line signal="u_leso_1k" label="1 kHz"/>
      <line signal="u_leso_5k" label="5 kHz"/>
      <line signal="u_leso_20k" label="20 kHz"/>
      <inset xlim="0 0.15" ylim="-25 90" corner="upper right"/>
    </axes>
    <axes row="1" col="1" title="(d) control before the limiter, EADRC-NLESO" xlabel="t [s]" ylabel="V">
      <line signal="u_nleso" label="continuous" dash="dashed"/>
      <line signal="u_nleso_1k" label="1 kHz"/>
      <line signal="u_nleso_5k" label="5 kHz"/>
      <line signal="u_nleso_20k" label="20 kHz"/>
      <inset xlim="0 0.15" ylim="-2 17" corner="upper right"/>
    </axes>
  </figure>
</diagram>
