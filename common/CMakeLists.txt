# common: the logger, source locations, errors, atomic file output and huge pages shared
# by every module, and the numerics below geometry/ and mesh/ (numerics/: exact
# predicates, the point grid).
file(GLOB numerics_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/numerics/*.cpp)
geovm_module(common DEPS fmt::fmt SOURCES ${numerics_srcs})
