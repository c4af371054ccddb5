<?xml version="1.0" encoding="UTF-8"?>
<!-- Unfixed (blocks/adrc/extended_state_observer.cc): an observer order of 1e6 is accepted.
     The default gains take O(order^2) work (Binomial per gain) before the run starts; the
     observer then has a million states. `blocksim run` was still busy after 60 s. -->
<diagram name="observer_order_1e6">
  <simulation stop="0.01" step="1e-3"/>
  <blocks>
    <block name="y" type="Constant" value="1"/>
    <block name="eso" type="Leso" order="1000000" w0="1"/>
  </blocks>
  <connections>
    <connect from="y.y" to="eso.y"/>
    <connect from="y.y" to="eso.u"/>
  </connections>
</diagram>
