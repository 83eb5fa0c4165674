# Tests of the geometry command natives: descriptor decoding, the model state scripts
# leave (attributes the language cannot print), and the -0/-1 output files.
geovm_add_gtest(test_geocmd SOURCES test_geocmd.cpp LIBS lang stdlib mesh geometry)
