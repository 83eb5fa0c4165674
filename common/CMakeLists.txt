# common: the logger, source locations, errors and atomic file output shared by every module.
geovm_module(common DEPS fmt::fmt)
