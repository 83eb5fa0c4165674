# post: post-processing views (parsed .pos views, MSH data) and plugins, in subfolders
# by concern (views/, io/, plugins/, render/: pictures through Cairo); independent of lang, vm and stdlib.
file(GLOB post_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
geovm_module(post DEPS common mesh Eigen3::Eigen PkgConfig::CAIRO JPEG::JPEG SOURCES ${post_srcs})
