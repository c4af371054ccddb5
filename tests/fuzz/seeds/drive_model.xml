<?xml version="1.0" encoding="UTF-8"?>
<!-- A fuzz seed: the project's drive model included from beside the input (fuzz_loader copies
     models/*.xml there), a local model, and the stiff solver. -->
<diagram name="drive_model">
  <simulation solver="rosenbrock4" stop="0.5" step="1e-3"/>
  <blocks>
    <block name="v" type="Step" time="0.1" after="12"/>
    <block name="load" type="Constant" value="0"/>
    <block name="drive" type="model" src="pmdc_drive.xml" noise_variance="1e-4" noise_period="0.01"/>
    <block name="eso" type="model" src="../../models/eadrc_leso.xml" omega0="20"/>
  </blocks>
  <connections>
    <connect from="v.y" to="drive.v"/>
    <connect from="load.y" to="drive.T_ext"/>
    <connect from="v.y" to="eso.r"/>
    <connect from="drive.y_measured" to="eso.y"/>
    <connect from="drive.v_applied" to="eso.u_applied"/>
  </connections>
  <log>
    <signal port="drive.y" as="y"/>
    <signal port="eso.u" as="u"/>
  </log>
</diagram>
