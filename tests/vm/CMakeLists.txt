geovm_add_gtest(test_vm SOURCES test_vm.cpp test_stdlib.cpp LIBS vm stdlib)
