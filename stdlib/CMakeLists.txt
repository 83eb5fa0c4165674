# stdlib: the natives (built-in functions and commands) and the option database; the only
# place that translates VM values into geometry, mesh and post calls.
# The option and color tables are generated into the build tree from the shared option
# list (spec/options-gmsh-4.8.4.txt), view_options.txt, newer_options.txt (options of the
# 4.12 manual that 4.8.4 lacks) and x11_colors.txt.
set(gen ${CMAKE_BINARY_DIR}/generated/stdlib)
set(spec_options ${GEOVM_SHARED_DIR}/spec/options-gmsh-4.8.4.txt)
add_custom_command(
  OUTPUT ${gen}/options_table.inc ${gen}/colors_table.inc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_options.py
          ${gen}/options_table.inc ${gen}/colors_table.inc
          ${CMAKE_CURRENT_SOURCE_DIR}/x11_colors.txt ${spec_options}
          ${CMAKE_CURRENT_SOURCE_DIR}/view_options.txt ${CMAKE_CURRENT_SOURCE_DIR}/newer_options.txt
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_options.py ${spec_options}
          ${CMAKE_CURRENT_SOURCE_DIR}/view_options.txt ${CMAKE_CURRENT_SOURCE_DIR}/x11_colors.txt
          ${CMAKE_CURRENT_SOURCE_DIR}/newer_options.txt
  COMMENT "Generating the option and color tables")
geovm_module(stdlib DEPS common vm geometry geometry_occ mesh post
  SOURCES ${gen}/options_table.inc ${gen}/colors_table.inc)
