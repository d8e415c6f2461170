# The whole operation as a library call (runGrasp), above perception, planning and the
# hardware layer; `cgrasp run` is its command line.
cgrasp_add_module(pipeline
  SOURCES src/GraspPipeline.cpp
  PUBLIC_DEPS cgrasp::perception cgrasp::planners cgrasp::hw)
