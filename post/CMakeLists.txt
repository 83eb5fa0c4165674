# post: post-processing views (parsed .pos views, MSH data) and plugins.
geovm_module(post DEPS common mesh)
