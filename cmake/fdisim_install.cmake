# SPDX-License-Identifier: MIT
# `cmake --install`: the algorithm libraries, the component runtime, the generated types, their
# headers under include/fdisim/ (the project's own include paths: "model/aircraft_model.h",
# "fdisim_msgs.h"), the executables under bin/, the IDL files, DDS profiles, aircraft, scenarios,
# campaigns and SFDI weights under share/fdisim/, and the CMake package
# fdisim (find_package(fdisim) -> fdisim::plant, fdisim::smac_fdi, ...). docs/EXTENDING.md, path 3.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FDISIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fdisim)
set(FDISIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fdisim)

# Exported name -> target. fdisim_options is exported only because static libraries name their
# PRIVATE dependencies ($<LINK_ONLY:...>); it carries no usage requirement a consumer sees.
set(fdisim_exported
  options=fdisim_options
  fields=fdisim_fields
  numerics=fdisim_numerics
  model=fdisim_model
  plant=fdisim_plant
  control=fdisim_control
  mrac=fdisim_mrac
  diagnosis_api=fdisim_diagnosis_api
  smac_fdi=fdisim_smac_fdi
  sfdi=fdisim_sfdi
  mmae=fdisim_mmae
  msgs=fdisim_msgs
  msgs_pubsub=fdisim_msgs_pubsub
  run_control=fdisim_run_control
  run_control_pubsub=fdisim_run_control_pubsub
  config=fdisim_config
  runtime=fdisim_runtime
  components=fdisim_components
  record=fdisim_record
  run=fdisim_run
  version=fdisim_version
  harness=fdisim_harness)

set(fdisim_install_targets)
foreach(pair IN LISTS fdisim_exported)
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 export_name)
  list(GET pair 1 target)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  # The libraries name source- and build-tree folders as include directories; in the package
  # every header lives under include/fdisim/, so each path is kept for the build tree only.
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${target} ${property})
    if(dirs)
      set(wrapped)
      foreach(dir IN LISTS dirs)
        if(dir MATCHES "^\\$<")
          list(APPEND wrapped "${dir}")
        else()
          list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
        endif()
      endforeach()
      list(APPEND wrapped "$<INSTALL_INTERFACE:${FDISIM_INSTALL_INCLUDEDIR}>")
      list(REMOVE_DUPLICATES wrapped)
      set_target_properties(${target} PROPERTIES ${property} "${wrapped}")
    endif()
  endforeach()
  list(APPEND fdisim_install_targets ${target})
endforeach()

install(TARGETS ${fdisim_install_targets} EXPORT fdisimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${FDISIM_INSTALL_INCLUDEDIR})

foreach(dir fields numerics model plant control diagnosis runtime config components app)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${FDISIM_INSTALL_INCLUDEDIR}/${dir}
    FILES_MATCHING PATTERN "*.h" PATTERN "*.inl")
endforeach()
# fastddsgen's headers (idl/CMakeLists.txt) and the build facts header.
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/generated/ DESTINATION ${FDISIM_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/generated/app/version.h
  DESTINATION ${FDISIM_INSTALL_INCLUDEDIR}/app)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fdisim/idl
  FILES_MATCHING PATTERN "*.idl")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/dds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fdisim/dds
  FILES_MATCHING PATTERN "*.xml")

# The executables (fdisim launch finds the member executables next to itself) and the data
# they read, under share/fdisim/ with deploy/'s layout so that the files' relative paths
# (a scenario's ../aircraft/..., ../sfdi/weights.txt) still resolve.
install(TARGETS fdisim fdisim-plant fdisim-sensors fdisim-autopilot fdisim-recorder
  fdisim-coordinator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir aircraft scenarios campaigns sfdi)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/${dir}/
    DESTINATION ${CMAKE_INSTALL_DATADIR}/fdisim/${dir})
endforeach()

# The live view's page (docs/VIEW.md) with the uPlot that deploy/setup.sh installed from npm,
# in the same layout: fdisim finds it at PREFIX/share/fdisim/web beside PREFIX/bin.
install(FILES ${PROJECT_SOURCE_DIR}/app/view/web/index.html ${PROJECT_SOURCE_DIR}/app/view/web/view.js
  ${PROJECT_SOURCE_DIR}/app/view/web/view.css DESTINATION ${CMAKE_INSTALL_DATADIR}/fdisim/web)
install(FILES ${PROJECT_SOURCE_DIR}/app/view/web/node_modules/uplot/dist/uPlot.iife.min.js
  ${PROJECT_SOURCE_DIR}/app/view/web/node_modules/uplot/dist/uPlot.min.css
  ${PROJECT_SOURCE_DIR}/app/view/web/node_modules/uplot/LICENSE
  DESTINATION ${CMAKE_INSTALL_DATADIR}/fdisim/web/node_modules/uplot/dist OPTIONAL)

install(EXPORT fdisimTargets NAMESPACE fdisim:: DESTINATION ${FDISIM_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fdisimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fdisimConfig.cmake INSTALL_DESTINATION ${FDISIM_INSTALL_CMAKEDIR})
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fdisimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fdisimConfig.cmake ${PROJECT_BINARY_DIR}/fdisimConfigVersion.cmake
  DESTINATION ${FDISIM_INSTALL_CMAKEDIR})
