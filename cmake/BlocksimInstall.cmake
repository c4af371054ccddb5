# Installs the libraries, their headers and a CMake package, so that an outside project can do
#   find_package(blocksim REQUIRED)
#   target_link_libraries(app PRIVATE blocksim::blocks)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(exported GLOBAL PROPERTY BLOCKSIM_EXPORTED_TARGETS)
install(TARGETS ${exported} EXPORT blocksimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Public headers only: the engine's internals (steppers, compilation passes) stay inside.
foreach(dir core blocks renderer)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/blocksim/${dir}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "stepper.h" EXCLUDE
          PATTERN "flat_diagram.h" EXCLUDE
          PATTERN "connection_resolver.h" EXCLUDE
          PATTERN "execution_order.h" EXCLUDE
          PATTERN "examples" EXCLUDE)
endforeach()
install(EXPORT blocksimTargets NAMESPACE blocksim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/blocksimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/blocksimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/blocksimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/blocksimConfig.cmake ${PROJECT_BINARY_DIR}/blocksimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
