# SPDX-License-Identifier: MIT
# The example plugin: a MODULE library that fdisim loads at run time. It links no fdisim
# library: the symbols it uses come from the fdisim executable (ENABLE_EXPORTS).
add_library(fdisim_example_residual_threshold MODULE residual_threshold.cpp)
target_include_directories(fdisim_example_residual_threshold PRIVATE
  $<TARGET_PROPERTY:fdisim_config,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fdisim_example_residual_threshold PRIVATE Eigen3::Eigen fdisim_options)
target_compile_definitions(fdisim_example_residual_threshold PRIVATE
  $<TARGET_PROPERTY:fdisim_plant,INTERFACE_COMPILE_DEFINITIONS>)
