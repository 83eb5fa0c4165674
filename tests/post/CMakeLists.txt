# The post-processing module's own tests (views data, reader, writer, combine).
geovm_add_gtest(test_post SOURCES test_post.cpp LIBS post)
# The picture renderer (post/render): camera, pixels of PNGs read back, SVG structure.
geovm_add_gtest(test_render SOURCES test_render.cpp LIBS post)
