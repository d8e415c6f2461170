# MuJoCo 2.2's exported target names /usr/include/libqhull_r/ among its include folders;
# with libqhull-dev missing CMake would refuse to generate (shared notes). This drops the
# folders that do not exist from the imported target; the build and the installed
# package's config both call it.
function(cgrasp_drop_missing_mujoco_includes)
  get_target_property(includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(existing)
  foreach(dir ${includes})
    if(EXISTS "${dir}")
      list(APPEND existing "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing}")
endfunction()
