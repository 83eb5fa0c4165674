# The post-processing module's own tests (views data, reader, writer, combine).
geovm_add_gtest(test_post SOURCES test_post.cpp LIBS post)
