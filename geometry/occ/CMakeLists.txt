# geometry_occ: the OpenCASCADE kernel (Debian's OCCT 7.6 packages, see scripts/install-deps).
# The toolkits are found one by one: OCCT's CMake package links TKernel to TBB's
# development library, which the runtime packages do not need.
find_path(OCCT_INCLUDE_DIR Standard_Version.hxx PATHS /usr/include/opencascade REQUIRED)
set(occt_libs)
foreach(tk TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
           TKFillet TKMesh TKOffset TKShHealing TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKXSBase)
  find_library(OCCT_${tk} ${tk} REQUIRED)
  list(APPEND occt_libs ${OCCT_${tk}})
endforeach()
geovm_module(geometry_occ DEPS geometry common ${occt_libs})
target_include_directories(geometry_occ SYSTEM PUBLIC ${OCCT_INCLUDE_DIR})
