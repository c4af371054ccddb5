<?xml version="1.0" encoding="UTF-8"?>
<!-- Unfixed (blocks/parameter_checks.cc CheckWidth, core/parameters.cc GetInteger): a port
     width may be up to 1e9. Width 1e8 took 1.9 GB and 22 s before failing with std::bad_alloc
     under a 4 GB limit; 1e9 asks for 8 GB per vector. -->
<diagram name="integrator_width_1e8">
  <simulation stop="0.01" step="1e-3"/>
  <blocks>
    <block name="c" type="Constant" value="1"/>
    <block name="g" type="Integrator" width="100000000"/>
  </blocks>
  <connections>
    <connect from="c.y" to="g.u"/>
  </connections>
</diagram>
