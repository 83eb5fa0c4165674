# vm: values, the instruction set, the bytecode interpreter and the native-function interface.
add_library(vm INTERFACE)
target_link_libraries(vm INTERFACE common)
