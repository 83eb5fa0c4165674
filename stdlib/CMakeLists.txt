# stdlib: the natives (built-in functions and commands) and the option database; the only
# place that translates VM values into geometry, mesh and post calls.
geovm_module(stdlib DEPS common vm geometry mesh post)
