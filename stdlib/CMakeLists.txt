# stdlib: the natives (built-in functions and commands) and the option database; the only
# place that translates VM values into geometry, mesh and post calls.
add_library(stdlib INTERFACE)
target_link_libraries(stdlib INTERFACE common vm geometry mesh post)
