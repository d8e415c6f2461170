# Errors and file reading shared by every module: InputError (the one exception for bad
# input) and the YAML and JSON readers' common checks.
cgrasp_add_module(common
  SOURCES src/InputFile.cpp src/JsonReader.cpp src/YamlReader.cpp
  PUBLIC_DEPS yaml-cpp
  PRIVATE_DEPS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
