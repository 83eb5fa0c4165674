# post: post-processing views (parsed .pos views, MSH data) and plugins.
add_library(post INTERFACE)
target_link_libraries(post INTERFACE common mesh)
