# app: the geovm executable (command line and driver that wires lang, vm, stdlib and the modules).
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)
add_library(app STATIC cli.cpp driver.cpp)
target_include_directories(app PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(app PUBLIC common lang vm stdlib repl)
add_executable(geovm main.cpp)
target_link_libraries(geovm PRIVATE app)
# `cmake --install build --prefix DIR` puts the executable in DIR/bin.
install(TARGETS geovm RUNTIME DESTINATION bin)
