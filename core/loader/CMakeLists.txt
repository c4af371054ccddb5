# The diagram loader: XML text -> neutral spec -> Diagram. Only this library sees pugixml and
# muParser.
blocksim_library(NAME loader
  SOURCES
    block_builder.cc
    compile_loaded.cc
    diagram_builder.cc
    diagram_loader.cc
    diagram_source.cc
    element_rules.cc
    expression.cc
    figure_parser.cc
    output_names.cc
    parameter_scope.cc
    port_reference.cc
    seed.cc
    simulation_settings.cc
    spec_parser.cc
    study_parser.cc
    study_spec.cc
    xml_source.cc
    xml_tree.cc
  DEPS blocksim::core blocksim::study
  PRIVATE_DEPS pugixml::pugixml PkgConfig::MUPARSER)
