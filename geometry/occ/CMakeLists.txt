# geometry_occ: the OpenCASCADE kernel (Debian's OCCT 7.6 packages, see scripts/install-deps),
# in two parts (README.md): the static library geometry_occ, the executables' side
# (kernel.cpp), and the module libgeovm_occ.so (every other source), which links OCCT and
# is loaded with dlopen only when a script uses the kernel. The module's references to
# the project's own code (Log, AtomicFile, geo::Kernel) are resolved from the executable,
# whose symbols are exported for that (-rdynamic, set on geometry_occ's users).
# The toolkits are found one by one: OCCT's CMake package links TKernel to TBB's
# development library, which the runtime packages do not need.
find_path(OCCT_INCLUDE_DIR Standard_Version.hxx PATHS /usr/include/opencascade REQUIRED)
set(occt_libs)
# The data exchange toolkits (STEP, IGES) go to a module of their own, libgeovm_occ_io.so
# (exchange.h), loaded by the kernel's module on the first STEP or IGES file.
set(occt_io_libs)
foreach(tk TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
           TKFillet TKMesh TKOffset TKShHealing TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKXSBase)
  find_library(OCCT_${tk} ${tk} REQUIRED)
  if(tk MATCHES "^TK(STEP|IGES|XSBase)")
    list(APPEND occt_io_libs ${OCCT_${tk}})
  else()
    list(APPEND occt_libs ${OCCT_${tk}})
  endif()
endforeach()

# occ_module(NAME SOURCES... LIBS...): a dlopen'ed module beside the executables (where
# kernel.cpp and query.cpp look for them), installed in lib/geovm.
function(occ_module name)
  cmake_parse_arguments(M "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${M_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_include_directories(${name} SYSTEM PRIVATE ${OCCT_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE ${M_LIBS} fmt::fmt Eigen3::Eigen)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  install(TARGETS ${name} LIBRARY DESTINATION lib/geovm)
endfunction()
occ_module(geovm_occ SOURCES build.cpp heal.cpp kernel_interface.cpp ops.cpp query.cpp tags.cpp
           LIBS ${occt_libs} ${CMAKE_DL_LIBS})
occ_module(geovm_occ_io SOURCES exchange.cpp LIBS ${occt_io_libs} ${occt_libs})

add_library(geometry_occ STATIC kernel.cpp)
target_include_directories(geometry_occ PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(geometry_occ PUBLIC geometry common ${CMAKE_DL_LIBS})
target_link_options(geometry_occ INTERFACE -rdynamic)
add_dependencies(geometry_occ geovm_occ geovm_occ_io)
