# cgrasp_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per module folder: headers under <folder>/include/cgrasp/<folder>/,
# exported as cgrasp::<NAME>.
function(cgrasp_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(cgrasp_${name} ${ARG_SOURCES})
  add_library(cgrasp::${name} ALIAS cgrasp_${name})
  set_target_properties(cgrasp_${name} PROPERTIES
    EXPORT_NAME ${name}
    OUTPUT_NAME cgrasp_${name}
    POSITION_INDEPENDENT_CODE ON)
  target_compile_features(cgrasp_${name} PUBLIC cxx_std_17)
  target_include_directories(cgrasp_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(cgrasp_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(cgrasp_${name} PRIVATE ${CGRASP_WARNING_FLAGS} ${CGRASP_CODEGEN_FLAGS})
  install(TARGETS cgrasp_${name} EXPORT cgraspTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY CGRASP_MODULES cgrasp_${name})
endfunction()
