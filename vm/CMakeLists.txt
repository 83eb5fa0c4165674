# vm: values, the instruction set (opcodes.def), the bytecode interpreter and the native-function interface.
geovm_module(vm DEPS common)
