# common: the logger, source locations, errors and atomic file output shared by every module.
add_library(common STATIC log.cpp atomic_file.cpp)
target_include_directories(common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(common PUBLIC fmt::fmt)
