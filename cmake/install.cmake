# Installation of shipman (included by the top CMakeLists.txt; docs/library.md):
#   lib/libshipman_engine.a, lib/libshipman_plots.a
#   include/shipman/...                  the public headers
#   bin/shipman                          the command-line program
#   share/shipman/ships/*.toml           the bundled ship files
#   lib/cmake/shipman/                   find_package(shipman CONFIG), targets shipman::engine,
#                                        shipman::plots, shipman::shipman; components engine, plots
#   lib/pkgconfig/shipman-engine.pc      pkg-config, one file per library
#   lib/pkgconfig/shipman-plots.pc
# Everything is relocatable: `cmake --install build --prefix DIR` works for any DIR.
include(CMakePackageConfigHelpers)

set(SHIPMAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shipman)

install(TARGETS shipman_engine EXPORT shipmanEngineTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS shipman_plots shipman EXPORT shipmanPlotsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/shipman DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS shipman_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ships DESTINATION ${CMAKE_INSTALL_DATADIR}/shipman)

# Two export sets, so that find_package(shipman COMPONENTS engine) neither defines
# shipman::plots nor looks for PLplot.
install(EXPORT shipmanEngineTargets NAMESPACE shipman:: DESTINATION ${SHIPMAN_CMAKE_DIR})
install(EXPORT shipmanPlotsTargets NAMESPACE shipman:: DESTINATION ${SHIPMAN_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/shipmanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shipmanConfig.cmake INSTALL_DESTINATION ${SHIPMAN_CMAKE_DIR})
# 0.x: a minor version may change the API, so 0.1 accepts 0.1.z only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shipmanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shipmanConfig.cmake ${PROJECT_BINARY_DIR}/shipmanConfigVersion.cmake
        DESTINATION ${SHIPMAN_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so the
# files stay right under `cmake --install --prefix`. LIBDIR/pkgconfig -> prefix.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(SHIPMAN_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(SHIPMAN_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  string(REGEX REPLACE "[^/]+" ".." _shipman_up "${CMAKE_INSTALL_LIBDIR}")
  set(SHIPMAN_PC_PREFIX "\${pcfiledir}/../${_shipman_up}")
  set(SHIPMAN_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(SHIPMAN_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(SHIPMAN_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
foreach(pc shipman-engine shipman-plots)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
