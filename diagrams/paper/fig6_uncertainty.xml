<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 6: parameter uncertainty. The perturbed plant has J = J(1 - 0.2), b = b(1 - 0.4) and
     R = R(1 - 0.5) (delta = -1, Delta_J = 0.2, Delta_b = 0.4, Delta_R = 0.5); the controllers
     keep the nominal b0 and their gains. Each controller drives a nominal and a perturbed motor.
     No load step here (T_ext = 0); setting T_ext to 2 adds the 5 s step of Figure 4.
     Delta_L, Delta_K (Kt and Kb together) and Delta_Fc perturb the rest of the motor the same
     way; they are 0 here, and studies/paper/plant_uncertainty.xml draws all six. -->
<diagram name="fig6_uncertainty">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="T_ext" value="0" unit="N*m"/>
    <parameter name="t_load" value="5" unit="s"/>
    <parameter name="J_nominal" value="0.2752" unit="kg*m^2"/>
    <parameter name="b_nominal" value="0.3922" unit="N*m*s/rad"/>
    <parameter name="R_nominal" value="0.1557" unit="Ohm"/>
    <parameter name="L_nominal" value="0.82" unit="H"/>
    <parameter name="Kt_nominal" value="1.1882" unit="N*m/A"/>
    <parameter name="Kb_nominal" value="1.185" unit="V*s/rad"/>
    <parameter name="Fc_nominal" value="1" unit="N*m"/>
    <parameter name="Delta_J" value="0.2"/>
    <parameter name="Delta_b" value="0.4"/>
    <parameter name="Delta_R" value="0.5"/>
    <parameter name="Delta_L" value="0"/>
    <parameter name="Delta_K" value="0"/>
    <parameter name="Delta_Fc" value="0"/>
    <parameter name="delta" value="-1"/>
    <parameter name="b0_nominal" value="1.1882/(0.82*J_nominal*3)"/>
  </parameters>
  <simulation stop="10" solver="rk4" step="1e-4" output-step="1e-3"/>
  <blocks>
    <block name="ref" type="Step" time="0" before="0" after="1"/>
    <block name="load" type="Step" time="t_load" before="0" after="T_ext"/>
    <block name="nleso" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0"/>
    <block name="nleso_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="nleso_perturbed" type="model" src="../../models/eadrc_nleso.xml" omega0="omega0"/>
    <block name="nleso_perturbed_drive" type="model" src="../../models/pmdc_drive.xml"
           J="J_nominal*(1 + Delta_J*delta)" b="b_nominal*(1 + Delta_b*delta)" R="R_nominal*(1 + Delta_R*delta)"
           L="L_nominal*(1 + Delta_L*delta)" Kt="Kt_nominal*(1 + Delta_K*delta)" Kb="Kb_nominal*(1 + Delta_K*delta)" Fc="Fc_nominal*(1 + Delta_Fc*delta)" b0="b0_nominal"/>
    <block name="leso" type="model" src="../../models/eadrc_leso.xml" omega0="omega0"/>
    <block name="leso_drive" type="model" src="../../models/pmdc_drive.xml"/>
    <block name="leso_perturbed" type="model" src="../../models/eadrc_leso.xml" omega0="omega0"/>
    <block name="leso_perturbed_drive" type="model" src="../../models/pmdc_drive.xml"
           J="J_nominal*(1 + Delta_J*delta)" b="b_nominal*(1 + Delta_b*delta)" R="R_nominal*(1 + Delta_R*delta)"
           L="L_nominal*(1 + Delta_L*delta)" Kt="Kt_nominal*(1 + Delta_K*delta)" Kb="Kb_nominal*(1 + Delta_K*delta)" Fc="Fc_nominal*(1 + Delta_Fc*delta)" b0="b0_nominal"/>
    <block name="itae_nleso" type="Itae"/>
    <block name="itae_nleso_perturbed" type="Itae"/>
    <block name="itae_leso" type="Itae"/>
    <block name="itae_leso_perturbed" type="Itae"/>
    <block name="isu_nleso_perturbed" type="Isu"/>
    <block name="isu_leso_perturbed" type="Isu"/>
  </blocks>
  <connections>
    <connect from="ref.y" to="nleso.r"/>
    <connect from="nleso_drive.y_measured" to="nleso.y"/>
    <connect from="nleso_drive.v_applied" to="nleso.u_applied"/>
    <connect from="nleso.u" to="nleso_drive.v"/>
    <connect from="load.y" to="nleso_drive.T_ext"/>
    <connect from="ref.y" to="nleso_perturbed.r"/>
    <connect from="nleso_perturbed_drive.y_measured" to="nleso_perturbed.y"/>
    <connect from="nleso_perturbed_drive.v_applied" to="nleso_perturbed.u_applied"/>
    <connect from="nleso_perturbed.u" to="nleso_perturbed_drive.v"/>
    <connect from="load.y" to="nleso_perturbed_drive.T_ext"/>
    <connect from="ref.y" to="leso.r"/>
    <connect from="leso_drive.y_measured" to="leso.y"/>
    <connect from="leso_drive.v_applied" to="leso.u_applied"/>
    <connect from="leso.u" to="leso_drive.v"/>
    <connect from="load.y" to="leso_drive.T_ext"/>
    <connect from="ref.y" to="leso_perturbed.r"/>
    <connect from="leso_perturbed_drive.y_measured" to="leso_perturbed.y"/>
    <connect from="leso_perturbed_drive.v_applied" to="leso_perturbed.u_applied"/>
    <connect from="leso_perturbed.u" to="leso_perturbed_drive.v"/>
    <connect from="load.y" to="leso_perturbed_drive.T_ext"/>
    <connect from="ref.y" to="itae_nleso.r"/>
    <connect from="nleso_drive.y" to="itae_nleso.y"/>
    <connect from="ref.y" to="itae_nleso_perturbed.r"/>
    <connect from="nleso_perturbed_drive.y" to="itae_nleso_perturbed.y"/>
    <connect from="ref.y" to="itae_leso.r"/>
    <connect from="leso_drive.y" to="itae_leso.y"/>
    <connect from="ref.y" to="itae_leso_perturbed.r"/>
    <connect from="leso_perturbed_drive.y" to="itae_leso_perturbed.y"/>
    <connect from="nleso_perturbed_drive.v_applied" to="isu_nleso_perturbed.u"/>
    <connect from="leso_perturbed_drive.v_applied" to="isu_leso_perturbed.u"/>
  </connections>
  <log>
    <signal port="ref.y" as="r"/>
    <signal port="nleso_drive.y" as="y_nleso"/>
    <signal port="nleso_perturbed_drive.y" as="y_nleso_perturbed"/>
    <signal port="leso_drive.y" as="y_leso"/>
    <signal port="leso_perturbed_drive.y" as="y_leso_perturbed"/>
  </log>
  <figure file="fig6_uncertainty.png" width="1600" height="1200" rows="2" cols="1"
          title="Figure 6: angular velocity with parameter uncertainty (J -20 %, b -40 %, R -50 %)">
    <axes row="0" col="0" title="(a) EADRC-LESO" xlabel="t [s]" ylabel="rad/s">
      <line signal="r" label="reference" color="#7f7f7f" dash="dotted"/>
      <line signal="y_leso" label="nominal plant"/>
      <line signal="y_leso_perturbed" label="perturbed plant" dash="dashed"/>
      <inset xlim="0 1.5" ylim="-0.35 0.3" corner="lower right"/>
    </axes>
    <axes row="1" col="0" title="(b) EADRC-NLESO" xlabel="t [s]" ylabel="rad/s">
      <line signal="r" label="reference" color="#7f7f7f" dash="dotted"/>
      <line signal="y_nleso" label="nominal plant"/>
      <line signal="y_nleso_perturbed" label="perturbed plant" dash="dashed"/>
      <inset xlim="0.8 3" ylim="0.9 1.01" corner="lower right"/>
    </axes>
  </figure>
</diagram>
