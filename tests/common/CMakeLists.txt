geovm_add_gtest(test_common SOURCES test_log.cpp test_atomic_file.cpp test_parallel_for.cpp LIBS common)
