# vm: values, the instruction set (opcodes.def), the bytecode interpreter and the native-function interface.
geovm_module(vm DEPS common)
# The dispatch loop jumps through a table of labels: keep one indirect jump per
# instruction (GCC's GCSE would merge them into one, which predicts worse).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(vm.cpp PROPERTIES COMPILE_OPTIONS "-fno-gcse;-fno-crossjumping")
endif()
