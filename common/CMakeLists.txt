# Errors and file reading shared by every module: InputError (the one exception for bad
# input) and the YAML readers' common checks.
cgrasp_add_module(common
  SOURCES src/InputFile.cpp src/YamlReader.cpp
  PUBLIC_DEPS yaml-cpp)
